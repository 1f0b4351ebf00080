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
# # Fig. 8: total EE against the number of slots
#
# The trained agents are those of the profile's T (the state holds no time, `learning.time_feature`
# off), evaluated over each T of `figures.fig8_slots`; the untrained schemes run over each T. The
# paper's axes (total EE against T, left) put the schemes near the upper bound on one line; the right
# panel divides each by the upper bound's total EE at that T, where they come apart. One greedy
# evaluation episode per scheme and seed. Lines and the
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
df = F.sweep_outputs(runs, "fig8_slots", out_dir, panels=("total_ee", "vs_upper_bound"), reading=reading)
F.sweep_table(df)
