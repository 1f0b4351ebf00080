"""Solver studies behind the exploration notebooks: oracle gaps and convergence traces.

Each function draws its random states from an explicit seed and returns a pandas DataFrame (or a
small dict), so a notebook only calls and plots.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..config import Scenario
from ..model.channel import composite_gain
from ..model.noma import order_by_gain
from ..slot.position import dense_search, solve_p2
from ..slot.power import solve_p3

__all__ = ["random_p2_state", "p2_trace", "p2_gap_study", "p3_gap_study", "min_rate_sweep"]


def random_p2_state(scenario: Scenario, rng: np.random.Generator):
    """A random P2 input: position, last velocity, association, powers non-increasing along the
    ascending-gain order (equal, degenerate or random), and that order."""
    n = scenario.n_users
    uav = np.array(
        [
            rng.uniform(0, scenario.area_m[0]),
            rng.uniform(0, scenario.area_m[1]),
            rng.uniform(scenario.z_min_m, scenario.z_max_m),
        ]
    )
    assoc = rng.integers(0, scenario.n_irs, n)
    order = order_by_gain(composite_gain(scenario, uav, assoc))
    kind = int(rng.integers(3))
    powers = np.full(n, scenario.p_max_w / n)
    if kind == 1:
        powers = np.zeros(n)
        powers[order[0]] = scenario.p_max_w
    elif kind == 2:
        powers = np.empty(n)
        powers[order] = np.sort(rng.dirichlet(np.ones(n)))[::-1] * scenario.p_max_w
    return uav, rng.uniform(-scenario.v_max_mps, scenario.v_max_mps, 2), assoc, powers, order


def p2_trace(scenario: Scenario, uav, prev_velocity, assoc, powers, order) -> dict:
    """P2's EE after each convex step (tight tolerance) and the dense-search optimum."""
    res = solve_p2(scenario, uav, prev_velocity, assoc, powers, order, tol=1e-9)
    pos, ee = dense_search(scenario, uav, assoc, powers, order)
    return dict(history=np.array(res.history), dense_ee=ee, dense_position=pos, result=res)


def p2_gap_study(scenario: Scenario, n_states: int, seed: int) -> pd.DataFrame:
    """P2 (default tolerance) against the dense search at random states, both energy models."""
    rng = np.random.default_rng(seed)
    rows = []
    for k in range(n_states):
        s = scenario.replace(energy_model=("paper", "exact")[k % 2])
        uav, vel, assoc, powers, order = random_p2_state(s, rng)
        res = solve_p2(s, uav, vel, assoc, powers, order)
        _, ee = dense_search(s, uav, assoc, powers, order)
        rows.append(
            dict(
                model=s.energy_model,
                ee=res.ee,
                dense_ee=ee,
                gap=(ee - res.ee) / ee,
                solves=res.stats.solves,
                rejected=res.stats.rejected,
            )
        )
    return pd.DataFrame(rows)


def p3_gap_study(
    scenario: Scenario, n_states: int, seed: int, users=(2, 3, 4), log10_gain=(-12.5, -9.5), min_rate: float = 0.0
) -> pd.DataFrame:
    """The penalty SCA against the exact oracle at random gain vectors (uniform in log gain)."""
    rng = np.random.default_rng(seed)
    rows = []
    for k in range(n_states):
        n = users[k % len(users)]
        s = scenario.replace(users_xyz=np.column_stack([rng.uniform(0, 500, (n, 2)), np.zeros(n)]))
        g = 10 ** rng.uniform(*log10_gain, n)
        sca = solve_p3(s, g, "penalty_sca", min_rate=min_rate)
        exact = solve_p3(s, g, "exact", min_rate=min_rate)
        rows.append(
            dict(
                n_users=n,
                sca=sca.sum_rate,
                exact=exact.sum_rate,
                gap=1 - sca.sum_rate / exact.sum_rate,
                sca_solves=sca.stats.solves,
                sca_degenerate=int(np.sum(sca.powers_w > 1e-6 * s.p_max_w) == 1),
                floor_met=exact.min_rate_met,
            )
        )
    return pd.DataFrame(rows)


def min_rate_sweep(scenario: Scenario, gains_w: np.ndarray, floors) -> pd.DataFrame:
    """Exact and penalty-SCA P3 at one gain vector for a range of rate floors."""
    rows = []
    for r in floors:
        for method in ("exact", "penalty_sca"):
            res = solve_p3(scenario, gains_w, method, min_rate=float(r))
            row = dict(
                min_rate=float(r),
                method=method,
                sum_rate=res.sum_rate,
                floor_met=res.min_rate_met,
                order=str(res.order.tolist()),
            )
            row.update({f"rate_{i}": v for i, v in enumerate(res.rates_bps_hz)})
            row.update({f"p_{i}_frac": v / scenario.p_max_w for i, v in enumerate(res.powers_w)})
            rows.append(row)
    return pd.DataFrame(rows)
