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
# # The scenario: area, channel landscape and flight power
#
# The system model of the paper (eqs. 1-16) on the scenario of `params.yaml`: where the users and the
# IRSs are, what sum rate the best IRS-user association gives at each UAV position (equal powers,
# weakest user decoded first), how much of each user's gain the IRS brings, and what flying costs under
# the paper's energy model (eq. 15) and the exact rotary-wing model. The model lives in `aisle/`; this
# notebook only calls it. Modelling choices: `docs/model.md`.

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook takes its sizes
# from params.yaml (notebooks.scenario) and writes nothing (it shows its figure).
params_path = "../params.yaml"
overrides = {}            # dotted keys, e.g. {"scenario.p_max_dbm": 30}
grid_n = None             # heat-map points per axis (None: params.yaml)
altitude_m = None         # heat-map altitude, m (None: params.yaml)
out_png = None            # where to write the figure (None: nowhere)

# %%
import aisle  # noqa: F401  (first: the numeric mode, aisle/numeric.py)

# isort: split
import numpy as np
import pandas as pd

from aisle import Scenario
from aisle.analysis.maps import best_association_map
from aisle.analysis.plots import scenario_figure
from aisle.analysis.style import save_figure
from aisle.config import load_params
from aisle.experiments.points import reading_of
from aisle.model.associations import all_associations
from aisle.model.channel import gain_parts
from aisle.model.energy import flight_power, min_power_speed

defaults = load_params(params_path)["notebooks"]["scenario"]
grid_n = defaults["grid_n"] if grid_n is None else grid_n
altitude_m = defaults["altitude_m"] if altitude_m is None else altitude_m
scenario = Scenario.from_yaml(params_path, overrides)
print(scenario.summary())

# %% [markdown]
# ## Users and IRSs

# %%
pd.DataFrame(
    [("user", i, *xyz) for i, xyz in enumerate(scenario.users_xyz)]
    + [("IRS", s, *xyz) for s, xyz in enumerate(scenario.irs_xyz)],
    columns=["site", "index", "x_m", "y_m", "z_m"])

# %% [markdown]
# ## Gains at the start, for every association
#
# Each row is one association (entry i = the IRS serving user i). The three terms of eq. (12): the
# direct link, the reflected link and their cross term, in dB, with the user's share owed to the IRS.

# %%
assoc = all_associations(scenario)
direct, reflected, cross = gain_parts(scenario, scenario.start_xyz, assoc)
rows = []
for k, a in enumerate(assoc):
    for i in range(scenario.n_users):
        total = direct[k, i] + reflected[k, i] + cross[k, i]
        rows.append(dict(assoc=str(a.tolist()), user=i, irs=int(a[i]), gain_db=10 * np.log10(total),
                         direct_db=10 * np.log10(direct[k, i]), irs_share=1 - direct[k, i] / total,
                         snr_db_all_power=10 * np.log10(total * scenario.p_max_w / scenario.noise_w)))
pd.DataFrame(rows).round(3)

# %% [markdown]
# ## Landscape at one altitude and flight power

# %%
amap = best_association_map(scenario, grid_n, altitude_m)
fig = scenario_figure(scenario, amap)
save_figure(fig, out_png, "scenario", stamp=f"reading {reading_of(load_params(params_path))}")
i_best = np.unravel_index(np.argmax(amap.sum_rate), amap.sum_rate.shape)
print(f"best sum rate {amap.sum_rate.max():.3f} bit/s/Hz at {amap.positions[i_best].tolist()} m, "
      f"worst {amap.sum_rate.min():.3f}; IRS share {amap.irs_share.min():.2f}-{amap.irs_share.max():.2f}")
for model in ("paper", "exact"):
    v = min_power_speed(scenario, model)
    print(f"{model}: power-minimising speed {v:.2f} m/s, {float(flight_power(scenario, np.array([v, 0.0]), model)):.2f} W; "
          f"at V_max {float(flight_power(scenario, np.array([scenario.v_max_mps, 0.0]), model)):.2f} W")

# %% [markdown]
# Notes. Flight power (about 126-178 W) dwarfs the transmit power (0.1 W at 20 dBm), so the energy
# efficiency is, in effect, sum rate over flight power. The exact model is finite at hover
# (P0 + Pi); eq. (15) is not, so it is evaluated with the speed floor `energy.v_min_mps`.
