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
# # Per-slot solvers: P2 (trajectory) and P3 (SIC order and power) against their oracles
#
# One slot of the paper's alternating scheme. **P2** moves the UAV within reach (C4-C6) to maximise the
# slot's energy efficiency by Dinkelbach + SCA, every step a convex restriction, so the EE climbs
# monotonically; a dense search over the reachable set is its oracle. **P3** chooses the SIC order and
# powers by the paper's penalty SCA from the paper's initial point (weakest user first, equal powers);
# enumerating every order with its optimal power split is its oracle.
#
# **P3 without a rate floor is degenerate.** Its denominator is fixed, so it maximises the sum rate,
# and the sum capacity of a degraded broadcast channel is reached by giving *all* power to the
# strongest user (placed first in the order, so C9 holds) and none to the others. The exact oracle
# returns exactly that, and the paper's method, as implemented here, reaches it. A per-user floor
# `noma.min_rate_bps_hz` restores fairness at a price in sum rate, shown below. Modelling choices:
# `docs/model.md`; speed: `docs/benchmarks.md`.

# %% tags=["parameters"]
# Parameters. The pipeline (dvc.yaml) passes every one; run by hand, the notebook takes its sizes
# from params.yaml (notebooks.slot_solvers) and writes nothing (it shows its figure).
params_path = "../params.yaml"
overrides = {}
seed = None               # None: params.yaml
n_p2_states = None        # random states for the P2 gap study (None: params.yaml)
n_p3_states = None        # random gain vectors for the P3 gap study (None: params.yaml)
out_png = None            # where to write the figure (None: nowhere)
out_csv = None            # where to write its numbers (None: nowhere)

# %%
import aisle  # noqa: F401  (first: the numeric mode, aisle/numeric.py)

# isort: split
import numpy as np
import pandas as pd

from aisle import Scenario
from aisle.analysis.plots import slot_solvers_figure
from aisle.analysis.studies import min_rate_sweep, p2_gap_study, p2_trace, p3_gap_study
from aisle.analysis.style import save_figure
from aisle.config import load_params
from aisle.experiments.points import reading_of
from aisle.model.channel import composite_gain
from aisle.model.noma import order_by_gain, rates
from aisle.slot.power import solve_p3
from aisle.slot.traversal import traverse

defaults = load_params(params_path)["notebooks"]["slot_solvers"]
seed = defaults["seed"] if seed is None else seed
n_p2_states = defaults["n_p2_states"] if n_p2_states is None else n_p2_states
n_p3_states = defaults["n_p3_states"] if n_p3_states is None else n_p3_states
scenario = Scenario.from_yaml(params_path, overrides)
print(scenario.summary())

# %% [markdown]
# ## One slot from the start
#
# The association is the traversal's best at L0; powers are equal and the order ascending (the paper's
# initial point), as in the first P2 of a slot.

# %%
uav = scenario.start_xyz
assoc = traverse(scenario, uav, None).best_assoc
order = order_by_gain(composite_gain(scenario, uav, assoc))
powers = np.full(scenario.n_users, scenario.p_max_w / scenario.n_users)
traces = {m: p2_trace(scenario.replace(energy_model=m), uav, None, assoc, powers, order) for m in ("paper", "exact")}
for m, tr in traces.items():
    r = tr["result"]
    print(f"{m}: EE {r.ee * 1e3:.5f} mbit/J/Hz after {r.stats.solves} convex steps; dense search {tr['dense_ee'] * 1e3:.5f}; "
          f"gap {(tr['dense_ee'] - r.ee) / tr['dense_ee']:.2e}; position {np.round(r.position, 2).tolist()} m, "
          f"speed {np.linalg.norm(r.velocity_xy):.2f} m/s")

# %% [markdown]
# ## P3 at the slot's position

# %%
gains = composite_gain(scenario, traces["paper"]["result"].position, assoc)
p3_run = solve_p3(scenario, gains, "penalty_sca")
p3_exact = solve_p3(scenario, gains, "exact")
equal = rates(gains, powers, order, scenario.noise_w).sum()
pd.DataFrame([
    dict(method="paper's initial point", order=str(order.tolist()), powers_frac=str(np.round(powers / scenario.p_max_w, 4).tolist()), sum_rate=equal),
    dict(method="penalty SCA", order=str(p3_run.order.tolist()), powers_frac=str(np.round(p3_run.powers_w / scenario.p_max_w, 4).tolist()), sum_rate=p3_run.sum_rate),
    dict(method="exact (every order)", order=str(p3_exact.order.tolist()), powers_frac=str(np.round(p3_exact.powers_w / scenario.p_max_w, 4).tolist()), sum_rate=p3_exact.sum_rate),
    dict(method="all power to the strongest", order="-", powers_frac="-", sum_rate=float(np.log2(1 + gains.max() * scenario.p_max_w / scenario.noise_w))),
])

# %% [markdown]
# ## What a rate floor changes
#
# Floors from 0 to three times what equal powers give the weakest-served user; the exact oracle reports a floor no
# split can meet (marked) and falls back to the best split without it.

# %%
r_equal = rates(gains, powers, order, scenario.noise_w).min()
floors = np.linspace(0.0, 3.0 * r_equal, 9)
sweep = min_rate_sweep(scenario, gains, floors)
sweep.round(5)

# %% [markdown]
# ## Gaps over random states

# %%
p2_gaps = p2_gap_study(scenario, n_p2_states, seed)
p3_gaps = p3_gap_study(scenario, n_p3_states, seed + 1)
for name, d in (("P2 vs dense search", p2_gaps), ("P3 SCA vs exact", p3_gaps)):
    print(f"{name}: median gap {d.gap.median():.2e}, p90 {d.gap.quantile(0.9):.2e}, worst {d.gap.max():.2e} over {len(d)}")
print(f"P3 SCA solutions with a single served user: {p3_gaps.sca_degenerate.mean():.0%}")
table = pd.concat([p2_gaps.assign(study="p2_vs_dense"), p3_gaps.assign(study="p3_sca_vs_exact")], ignore_index=True)
fig = slot_solvers_figure(traces, p3_run, p3_exact, sweep, p2_gaps, p3_gaps)
save_figure(fig, out_png, "slot_solvers", table, out_csv, stamp=f"reading {reading_of(load_params(params_path))}")
