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
# # Calibration: which constants did the paper run?
#
# The paper prints β = 10⁻⁵ (the path gain at 1 m), yet its own numbers need a higher SNR
# (docs/model.md, readings). The per-slot greedy upper bound over a grid of β, σ² and Z_min
# (`figures.calibration`): in every cell the paper's claims the upper bound can be held to (+55.6 %
# EE from 20 to 30 dBm, +49.9 % from 100² to 250² elements, throughput steps of 1.4 and
# 0.9 bit/s/Hz, 0.035 bit/J/Hz a settled slot), and one distance to the paper's numbers, fixed
# before the numbers were read: the RMS of the relative errors (`aisle/experiments/calibration.py`).
# The last panel: the whole-trajectory plan over the per-slot greedy run, over β × elements; above 1
# the greedy UAV is held beside an IRS (the trap).

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook reads params.yaml,
# shows the results of `profile` and writes nothing. Without that profile's run store (a fresh clone
# has none) it draws the profile's committed tables (its figures' CSVs) and says so.
params_path = "../params.yaml"
profile = "paper"  # whose results: "paper" (make repro) or "quick" (make quick)
runs_dir = None  # default: ../results/<profile>/calibration
out_dir = None  # where to write calibration.png/.pdf/.csv/.json; None: write nothing

# %%
import aisle  # noqa: F401  (first: the numeric mode, aisle/numeric.py)

# isort: split
import numpy as np

from aisle.analysis import plots
from aisle.config import load_configs
from aisle.experiments import calibration as C
from aisle.experiments import figures as F
from aisle.experiments.points import load, readings

runs = F.runs_path(params_path, profile, runs_dir, store="calibration")
print(F.describe(runs))
raw = load(params_path)
sc = load_configs(raw, raw["experiments"]["profiles"][profile] or {}).raw

# %%
claims, trap = C.calibration_tables(runs, int(sc["scenario"]["rows"]), raw["figures"]["calibration"]["trap"])
defaults = {
    "beta": sc["channel"]["beta"],
    "noise_dbm": sc["scenario"]["noise_dbm"],
    "z_min_m": sc["scenario"]["z_min_m"],
}
ranked = C.best_reading(claims, readings(raw), defaults)
best = claims.sort_values("distance").iloc[0]
print(
    f"nearest cell: beta {best.beta:g}, sigma^2 {best.noise_dbm:g} dBm, Z_min {best.z_min_m:g} m "
    f"(distance {best.distance:.3f}); nearest reading: {ranked['best']}"
)
ranked

# %%
fig = plots.calibration_figure(
    claims,
    trap,
    C.PAPER,
    {n: r["beta"] for n, r in ranked["readings"].items()},
    own=(defaults["noise_dbm"], defaults["z_min_m"]),
)
metrics = {
    "rule": "distance = RMS over the claims of (ours - paper) / paper",
    "paper": C.PAPER,
    "nearest_cell": {k: (bool(v) if isinstance(v, (bool, np.bool_)) else float(v)) for k, v in best.items()},
    "readings": ranked["readings"],
    "nearest_reading": ranked["best"],
    "trap": [{k: float(v) for k, v in r.items()} for r in trap.to_dict("records")],
}
F.write_outputs(out_dir, "calibration", fig, claims, metrics, {"trap": trap}, profile=F.store_profile(runs))
claims.sort_values("distance")
