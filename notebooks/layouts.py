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
# # The default point across user layouts
#
# The paper's users are "randomly distributed"; the figures use one draw (`scenario.users_seed` 7).
# Here every scheme runs the default point for each users seed of `figures.layouts` (each layout with
# its own expert data and trainings), and each ordering claim of the paper is counted: the layouts in
# which it holds, with a 95 % Wilson interval (`aisle/experiments/layouts.py` states each test).

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# shows the results of `profile` and writes nothing. Without that profile's run store (a fresh clone
# has none) it draws the profile's committed tables (its figures' CSVs) and says so.
params_path = "../params.yaml"
profile = "paper"  # whose results: "paper" (make repro) or "quick" (make quick)
reading = "free-space"  # which constants (experiments.readings): "as-printed" or "free-space"
runs_dir = None  # default: ../results/<profile>/runs
out_dir = None  # where to write layouts.png/.pdf/.csv/.json; None: write nothing

# %%
from aisle.analysis import plots
from aisle.experiments import figures as F
from aisle.experiments import layouts as L
from aisle.experiments.points import load

runs = F.runs_path(params_path, profile, runs_dir)
print(F.describe(runs, reading))

# %%
df = F.sweep_data(runs, "layouts", reading)
claims = L.layout_claims(df)
fig = plots.layouts_figure(df, default_x=load(params_path)["scenario"]["users_seed"])
metrics = {
    "total_ee": F.figure_metrics(df),
    "claims": {
        r.claim: {"holds": r.holds, "layouts": r.layouts, "low": r.low, "high": r.high} for r in claims.itertuples()
    },
}
F.write_outputs(out_dir, "layouts", fig, df, metrics, {"claims": claims}, reading=reading, profile=F.store_profile(runs))
claims
