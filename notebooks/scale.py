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
# # Beyond the paper's 3 users and 2 IRSs
#
# The paper studies N = 3 users and S = 2 IRSs. Here AISLE, the upper bound, `planned`, FSD and
# random run at every size [N, S] of `figures.scale` (the documented IRS sites of S, users drawn as
# the paper's from each users seed), with the association searched locally where S^N > 64
# (`traversal.search: auto`) and the agents' heads factored there (`learning.heads: auto`). Beside
# the runs, two tables computed from the model as counts: the local search's gap to the exhaustive
# one where S^N ≤ 729, and what an expert slot and a training cost, with their fitted growth in N·S
# (wall times: `benchmarks/search.json`). `aisle/experiments/scale.py` defines each.

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# shows the results of `profile` and writes nothing. Without that profile's scale store (a fresh
# clone has none) it draws the profile's committed tables (the figure's CSVs) and says so.
params_path = "../params.yaml"
profile = "paper"  # whose results: "paper" (make repro) or "quick" (make quick)
reading = "free-space"  # which constants (experiments.readings): "as-printed" or "free-space"
runs_dir = None  # default: ../results/<profile>/scale
out_dir = None  # where to write scale.png/.pdf/.csv/.json and the gap, cost and claims tables; None: nothing

# %%
from aisle.analysis import plots
from aisle.experiments import figures as F
from aisle.experiments import scale as S

runs = F.runs_path(params_path, profile, runs_dir, store="scale")
print(F.describe(runs, reading))

# %%
df = S.scale_data(runs, reading)
gap, cost = S.scale_tables(runs, params_path, profile, reading)
growth = S.growth_table(cost)
claims = S.scale_claims(df)
fig = plots.scale_figure(df, gap, cost, growth, within=S.WITHIN)
metrics = {**S.scale_metrics(df, gap, cost, growth), "claims": claims.set_index("claim").to_dict("index")}
tables = {"gap": gap, "cost": cost, "growth": growth, "claims": claims}
F.write_outputs(out_dir, "scale", fig, df, metrics, tables, reading=reading, profile=F.store_profile(runs))
claims
