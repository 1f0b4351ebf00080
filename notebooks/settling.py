# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     notebook_metadata_filter: -jupytext.text_representation.jupytext_version,-jupytext.text_representation.format_version
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Trained until settled
#
# Every figure trains each learned scheme for a fixed count (`learning.episodes`, the paper's 100).
# A comparison with a baseline that has not settled is not a comparison, so here each trained scheme
# runs the default point again: its greedy policy is evaluated every `learning.settle_every` (10)
# training episodes, and it trains on past the fixed count until its last `settle_window` (5)
# evaluations lie within `learning.settle_tol` (1 %) of their mean, or to the cap of
# `figures.settling` (`max_episodes`; docs/model.md). The figure shows the evaluations over the
# training curves, the episodes each needed, and the greedy evaluation after the fixed count and
# after settling; a hatched bar marks a training whose evaluations had not settled when it stopped.
# The rule reads greedy evaluations, not the training curve: TDQ's and TPS's behaviour keeps ε = 0.05
# to the end and DDPG's its noise, so their training curves stay noisier than a 1 % band whatever
# their greedy policy does.

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# shows the results of `profile` and writes nothing. Without that profile's run store (a fresh clone
# has none) it draws the profile's committed tables (its figures' CSVs) and says so.
params_path = "../params.yaml"
profile = "paper"  # whose results: "paper" (make repro) or "quick" (make quick)
reading = "free-space"  # which constants (experiments.readings): "as-printed" or "free-space"
runs_dir = None  # default: ../results/<profile>/runs
out_dir = None  # where to write settling.png/.pdf/.csv/.json; None: write nothing

# %%
from aisle.analysis import plots
from aisle.experiments import figures as F
from aisle.experiments.points import figure_points, load, resolve

raw = load(params_path)
runs = F.runs_path(params_path, profile, runs_dir)
print(F.describe(runs, reading))
points_of = figure_points(raw, profile, "settling", reading)  # the default point's, then each cap's
capped = [p for p in points_of if p.x is not None]
assert capped, "figures.settling: give at least one cap in max_episodes"
lcfg = resolve(raw, profile, capped[0]).lcfg
fixed = resolve(raw, profile, points_of[0]).lcfg.episodes
print(
    f"fixed count {fixed}; settled: {lcfg.settle_window} greedy evaluations (one every {lcfg.settle_every} "
    f"episodes) within {lcfg.settle_tol:g}, cap {lcfg.max_episodes}"
)

# %%
curves, points = F.settling_data(runs, lcfg.settle_window, lcfg.settle_tol, reading)
fig = plots.settling_figure(curves, points, fixed)
metrics = {
    f"{r.scheme}.{r.run}": {"total_ee": r.total_ee, "training_episodes": r.training_episodes, "settled": r.settled}
    for r in points.groupby(["scheme", "run"], sort=False)
    .agg(total_ee=("total_ee", "mean"), training_episodes=("training_episodes", "max"), settled=("settled", "all"))
    .reset_index()
    .itertuples()
}
F.write_outputs(out_dir, "settling", fig, points, metrics, {"curves": curves}, reading=reading, profile=F.store_profile(runs))
points
