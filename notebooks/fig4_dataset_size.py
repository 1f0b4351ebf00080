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
# # Fig. 4: convergence with the expert dataset size
#
# Every trained scheme (AISLE, FSD, TDQ, TPS) trained with each expert dataset size of
# `figures.fig4_dataset_size` (the first pairs of one expert set: `aisle/learning/expert.py`). Panels
# (a)-(e): the total EE of each training episode (the behaviour policy's: IQ-Learn's soft policy,
# DQN's epsilon-greedy), the paper's upper bound (the traversal from L0, the per-slot greedy optimum)
# as a dashed line. Last panel: the first episode after which every episode stays within 1 % of the
# mean of the last five; a hollow marker is a scheme that never settled by that definition, drawn at
# its whole training. The paper's panel (f) is wall time; episodes are what a rerun reproduces (the
# wall times are measurements of the machine: docs/benchmarks.md).

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# shows the results of `profile` and writes nothing. Without that profile's run store (a fresh clone
# has none) it draws the profile's committed tables (its figures' CSVs) and says so.
params_path = "../params.yaml"
profile = "paper"            # whose results: "paper" (make repro) or "quick" (make quick)
reading = "free-space"       # which constants (experiments.readings): "as-printed" or "free-space"
runs_dir = None              # default: ../results/<profile>/runs
out_dir = None               # where to write <name>.png/.pdf/.csv/.json; None: write nothing

# %%
import pandas as pd

from aisle.analysis import plots
from aisle.experiments import figures as F
from aisle.experiments.points import load

raw = load(params_path)
runs = F.runs_path(params_path, profile, runs_dir)
print(F.describe(runs, reading))

# %%
curves, points = F.fig4_data(runs, reading)
line = raw["figures"]["fig4_dataset_size"]["line"]
fig = plots.fig4_figure(curves, points, line)
ub = points[points.scheme == line].total_ee.mean()
metrics = {"upper_bound_total_ee": float(ub), "by_size": {}}
# the headline numbers on the seeds every size has (the default size's extra seeds are its band)
for (scheme, size), g in plots.common_seeds(points[points.expert_pairs.notna()], "expert_pairs").groupby(
        ["scheme", "expert_pairs"]):
    metrics["by_size"].setdefault(scheme, {})[str(int(size))] = {
        "total_ee": float(g.total_ee.mean()), "gap_to_upper_bound_pct": float(100 * (ub - g.total_ee.mean()) / ub),
        "converge_episode": None if g.converge_episode.isna().all() else float(g.converge_episode.mean()),
        "training_episodes": int(g.training_episodes.max())}
table = pd.concat([curves.assign(kind="curve"), points.assign(kind="point")], ignore_index=True)  # curves, then points
F.write_outputs(out_dir, "fig4_dataset_size", fig, table, metrics, reading=reading, profile=F.store_profile(runs))
points
