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
# # Where each scheme flies (beyond the paper)
#
# Every scheme's evaluation episode at the default point: its path on the area map with the users
# and IRSs, its altitude, the user it serves (the one with the highest rate) and its slot EE.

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
from aisle.analysis import plots
from aisle.experiments import figures as F
from aisle.experiments.points import load

raw = load(params_path)
runs = F.runs_path(params_path, profile, runs_dir)
print(F.describe(runs, reading))

# %%
import pandas as pd

from aisle.experiments.points import figure_points, resolve

default = resolve(raw, profile, figure_points(raw, profile, "trajectories", reading)[0]).scenario
# the episodes as drawn, and per scheme its total EE, last position and the horizontal distance from there
# to the nearest user or IRS (the planner's starts beside `planned`'s)
table, metrics = F.trajectories_view(runs, default, reading)
fig = plots.trajectories_figure(default, table, {name: m["total_ee"] for name, m in metrics.items()})
F.write_outputs(out_dir, "trajectories", fig, table, metrics, reading=reading, profile=F.store_profile(runs))
pd.DataFrame(metrics).T
