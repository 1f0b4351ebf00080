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
# # Fig. 9: total EE from each UAV start
#
# The trained agents are those trained from `scenario.start_xyz_m` (the paper: "overfitted on
# coordinate (0, 0)"), evaluated from each start of `figures.fig9_start`. One greedy evaluation episode per scheme and seed. Lines and the
# table's first columns: the mean over the seeds every point has; the default point has more training
# seeds (`default_seeds`), whose mean, min and max (the error bar) are the table's last columns.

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
from aisle.experiments import figures as F

runs = F.runs_path(params_path, profile, runs_dir)
print(F.describe(runs, reading))

# %%
df = F.sweep_outputs(runs, "fig9_start", out_dir, reading=reading)
F.sweep_table(df)
