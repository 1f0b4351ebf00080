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
# # What fairness costs (beyond the paper)
#
# Without a per-user rate floor P3 gives all power to the strongest user (docs/model.md), so the
# paper's schemes serve one user at a time. With `noma.min_rate_bps_hz` every user must get at least
# that rate: the traversal keeps the best association among those whose P3 meets it, and where none
# can (far from the users the SNR is too low), the best split without it. AISLE (trained with expert
# data made at each floor) and the upper bound, at each floor of `figures.qos`: total EE, the mean
# rate of the worst-served user, and the share of slots in which every user gets the floor. The
# floors are small because the SNR here is low: where the per-slot greedy UAV settles, beside IRS 1,
# no split gives every user more than about 0.04 bit/s/Hz (docs/model.md).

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

runs = F.runs_path(params_path, profile, runs_dir)
print(F.describe(runs, reading))

# %%
df = F.qos_data(runs, reading)
fig = plots.qos_figure(df)
metrics = {s: {str(r.min_rate_bps_hz): {"total_ee": r.total_ee, "weakest_user_mean_rate": r.weakest_user_mean_rate,
                                         "slots_floor_met": r.slots_floor_met}
               for r in g.itertuples()} for s, g in df.groupby("scheme")}
F.write_outputs(out_dir, "qos", fig, df, metrics, reading=reading, profile=F.store_profile(runs))
df
