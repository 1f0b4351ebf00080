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
# # Rician fading around the designs (beyond the paper; beside Fig. 5)
#
# Every scheme designs on the LoS channel (eq. 9), as the paper does. Here each scheme's designed
# trajectory, associations, decoding orders and powers at each element count of Fig. 5 are kept,
# and the channel is drawn with its Rician NLoS parts (eqs. 1 and 4, at the scenario's K-factors,
# γ = 10 dB): the mean total EE with its 5-95 % band, and the share of served user-slots (those the design
# gives power; without a rate floor P3 serves one user a slot) whose rate falls
# below R_min (the outage), each against the LoS design (dotted). `aisle/model/fading.py` has the
# law of the faded channel.

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# shows the results of `profile` and writes nothing. Without that profile's run store (a fresh clone
# has none) it draws the profile's committed tables (its figures' CSVs) and says so.
params_path = "../params.yaml"
profile = "paper"            # whose results: "paper" (make repro) or "quick" (make quick)
reading = "free-space"       # which constants (experiments.readings): "as-printed" or "free-space"
runs_dir = None              # default: ../results/<profile>/runs
out_dir = None               # where to write fading.png/.pdf/.csv/.json; None: write nothing

# %%
from aisle.analysis import plots
from aisle.experiments import figures as F
from aisle.experiments.points import load

runs = F.runs_path(params_path, profile, runs_dir)
raw = load(params_path)
cfg = raw["notebooks"]["fading"]
print(F.describe(runs, reading))

# %%
df = F.fading_data(runs, reading, draws=cfg["draws"], seed=cfg["seed"])
print(f"{sorted(set(df.draws))} draws per design")  # the committed tables' own, when drawn from them
fig = plots.fading_figure(df, r_min_bps_hz=raw["metrics"]["r_min_bps_hz"])
metrics = {
    s: {str(r.x): {"los_total_ee": r.los_total_ee, "faded_mean_total_ee": r.faded_mean_total_ee,
                   "faded_p05_total_ee": r.faded_p05_total_ee, "faded_p95_total_ee": r.faded_p95_total_ee,
                   "faded_outage": r.faded_outage, "los_outage": r.los_outage}
        for r in g.itertuples()}
    for s, g in df.groupby("scheme", sort=False)
}
F.write_outputs(out_dir, "fading", fig, df, metrics, reading=reading, profile=F.store_profile(runs))
df
