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
# # The tuning search: the same budget for every learned scheme (issue 25)
#
# Each learned scheme (AISLE, FSD, TDQ, TDQ-DDPG, TPS) tries the configurations of
# `figures.tuning.search` (`default`, first, is params.yaml's own) at the figures' episode budget
# (`learning.episodes`), on tuning layouts no figure reports (`users_seeds`) with every training
# seed, each scored by the greedy evaluation that follows. The rule, written before the search ran
# (`aisle/experiments/tuning.py`, docs/model.md): the highest mean total EE wins; within 1 % of it is
# a tie, and a tie goes to the configuration listed first. The winners go to `learning.tuned` in
# params.yaml by hand. Its own pipeline: `make tune` (`tuning/dvc.yaml`), not part of `dvc repro`.

# %% tags=["parameters"]
# Parameters. The pipeline (tuning/dvc.yaml) passes every one; run by hand, the notebook reads
# params.yaml, shows the search's results and writes nothing (`make tune` makes them, about an hour).
params_path = "../params.yaml"
profile = "paper"  # whose grid of figures.tuning: "paper" (make tune) or "quick"
runs_dir = None  # default: ../results/<profile>/tuning
out_dir = None  # where to write tuning.png/.pdf/.csv/.json; None: write nothing

# %%
import aisle  # noqa: F401  (first: the numeric mode, aisle/numeric.py)

# isort: split
from aisle.analysis import plots
from aisle.experiments import figures as F
from aisle.experiments import tuning as T
from aisle.experiments.points import experiments_config, load

raw = load(params_path)
spec = experiments_config(raw).tuning
runs = F.runs_path(params_path, profile, runs_dir, store="tuning")
print(F.describe(runs, spec.reading))

# %%
runs_df = T.tuning_data(runs, spec.reading)
table = T.search_table(runs_df, spec.search)
fig = plots.tuning_figure(runs_df, table)
won = T.winners(table)
metrics = {
    s: {"winner": c, "mean_total_ee": float(table[(table.scheme == s) & (table.config == c)].mean_total_ee.iloc[0])}
    for s, c in won.items()
}
F.write_outputs(out_dir, "tuning", fig, table, metrics, {"runs": runs_df}, reading=spec.reading, profile=F.store_profile(runs))
table
