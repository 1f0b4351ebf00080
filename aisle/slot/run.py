"""One slot end to end: P2 and P3 alternating for a given association (docs/model.md, one slot; Theorem 4).

Start from the paper's initial point (order by ascending gain at L[t], equal powers), then
alternate P2 (position) and P3 (order and powers, warm-started from the current ones; after the
first round the penalty method starts at its last level, its w being binary already) until the
slot's EE gains less than ``tol``, P3 returns its input unchanged (a fixed point of the
alternation), or ``rounds`` rounds have run. Each half-step never lowers the
EE, so neither does the whole. Every scheme of the project is built on :func:`run_slot`.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from ..config import Scenario
from ..model.channel import composite_gain, gain_coefficients
from ..model.decide import STEP_RTOL, UP, step_outcome
from ..model.energy import flight_power, transmit_power
from ..model.noma import order_by_gain
from ..solvers.compiled import SolveStats
from .position import solve_p2
from .power import ZETAS, solve_p3

__all__ = ["SlotRecord", "run_slot", "run_fixed_slot"]


@dataclasses.dataclass
class SlotRecord:
    """Everything one slot produced. Units: m, m/s, W, bit/s/Hz, bit/J/Hz, s.

    Attributes
    ----------
    position : ndarray, shape (3,)
        The slot's UAV position L[t+1].
    velocity_xy : ndarray, shape (2,)
    assoc : int ndarray, shape (N,)
    order : int ndarray, shape (N,)
    powers_w : ndarray, shape (N,)
    gains_w : ndarray, shape (N,)
        |Q_i|^2 at ``position``.
    rates_bps_hz : ndarray, shape (N,)
    sum_rate : float
    flight_power_w, transmit_power_w : float
    ee : float
        sum_rate / (flight + transmit power).
    rounds : int
        P2/P3 rounds run.
    p2_solves, p3_solves : int
        Convex subproblems solved.
    rejected : int
        Subproblem steps rejected (solver trouble); the last feasible point was kept.
    statuses : dict
        Outcome counts of all subproblem solves.
    min_rate_met : bool
    wall_s : float
        Wall time of the slot (s).
    solve_wall_s, clarabel_s : float
        Of which inside the subproblem solve calls, and inside Clarabel itself (s).
    """

    position: np.ndarray
    velocity_xy: np.ndarray
    assoc: np.ndarray
    order: np.ndarray
    powers_w: np.ndarray
    gains_w: np.ndarray
    rates_bps_hz: np.ndarray
    sum_rate: float
    flight_power_w: float
    transmit_power_w: float
    ee: float
    rounds: int
    p2_solves: int
    p3_solves: int
    rejected: int
    statuses: dict
    min_rate_met: bool
    wall_s: float
    solve_wall_s: float
    clarabel_s: float


def run_slot(
    scenario: Scenario,
    uav_xyz: np.ndarray,
    prev_velocity: np.ndarray | None,
    assoc: np.ndarray,
    p3_method: str | None = None,
    order: np.ndarray | None = None,
    rounds: int = 3,
    tol: float = 1e-4,
    start: tuple | None = None,
    solver_mode: str | None = None,
) -> SlotRecord:
    """Run one slot for a fixed association.

    Parameters
    ----------
    scenario : Scenario
    uav_xyz : ndarray, shape (3,)
        L[t] (m).
    prev_velocity : ndarray, shape (2,), or None
        The last slot's horizontal velocity (m/s), a starting candidate for P2.
    assoc : int ndarray, shape (N,)
    p3_method : {"optimal", "penalty_sca", "fixed_order", "exact"}, optional
        Default ``scenario.p3_method`` (:func:`aisle.slot.power.solve_p3`).
    order : int ndarray, shape (N,), optional
        A decoding order to keep (FSD); with ``p3_method="fixed_order"`` only powers change.
    rounds : int
        Most P2/P3 rounds.
    tol : float
        Stop when a round gains less than ``tol`` relative EE.
    start : (order, powers_w), optional
        Start from this order and these powers instead of the paper's initial point (a warm start,
        e.g. the last slot's solution); P3 then runs its last penalty level only (w is binary).
        ``learning.warm_start`` (on by default) makes every scheme pass it after an episode's
        first slot; benchmarks/bench_warmstart.py measures what it changes.
    solver_mode : {"fast", "compiled", "cvxpy", "rebuild"}, optional
        How every convex step is solved (:func:`aisle.solvers.compiled.solve`).

    Returns
    -------
    SlotRecord
    """
    t0 = time.perf_counter()
    uav = np.asarray(uav_xyz, dtype=float)
    assoc = np.asarray(assoc)
    n = scenario.n_users
    coef = gain_coefficients(scenario, assoc)
    cur_order = order_by_gain(composite_gain(scenario, uav, assoc, coef)) if order is None else np.asarray(order)
    powers = np.full(n, scenario.p_max_w / n)
    p3_method = scenario.p3_method if p3_method is None else p3_method
    if start is not None and p3_method in ("penalty_sca", "optimal"):
        cur_order, powers = np.asarray(start[0]), np.asarray(start[1], float)
    p2_stats, p3_stats = SolveStats(), SolveStats()
    position, ee, met, done = None, -np.inf, True, 0
    p_fly = None
    for done in range(1, rounds + 1):
        # the first round's powers are provisional: a coarse P2 is enough there
        p2 = solve_p2(
            scenario,
            uav,
            prev_velocity,
            assoc,
            powers,
            cur_order,
            warm_xyz=position,
            tol=max(tol, 1e-3) if done == 1 and rounds > 1 else tol,
            coef=coef,
            solver_mode=solver_mode,
        )
        p2_stats.merge(p2.stats)
        gains = composite_gain(scenario, p2.position, assoc, coef)
        p3 = solve_p3(
            scenario,
            gains,
            p3_method,
            order=cur_order if p3_method == "fixed_order" else None,
            init=(cur_order, powers),
            zetas=ZETAS if done == 1 and start is None else ZETAS[-1:],
            solver_mode=solver_mode,
        )
        p3_stats.merge(p3.stats)
        new_ee = p3.sum_rate / (p2.flight_power_w + float(transmit_power(scenario, p3.powers_w)))
        if position is not None and step_outcome(new_ee, ee, STEP_RTOL) != UP:  # (the first round: always kept)
            break  # no gain beyond round-off (a drop cannot happen in exact arithmetic): keep the last point
        gain = new_ee - ee
        settled = (
            np.array_equal(p3.order, cur_order) and np.max(np.abs(p3.powers_w - powers)) <= 1e-6 * scenario.p_max_w
        )
        position, p_fly, ee, met = p2.position, p2.flight_power_w, new_ee, p3.min_rate_met
        cur_order, powers, slot_gains, slot_rates = p3.order, p3.powers_w, gains, p3.rates_bps_hz
        if gain <= tol * ee or settled:  # settled: P3 kept its input, so P2 would too
            break
    statuses = dict(p2_stats.statuses + p3_stats.statuses)
    return SlotRecord(
        position=position,
        velocity_xy=(position[:2] - uav[:2]) / scenario.slot_s,
        assoc=assoc.copy(),
        order=np.asarray(cur_order).copy(),
        powers_w=powers.copy(),
        gains_w=slot_gains,
        rates_bps_hz=slot_rates,
        sum_rate=float(slot_rates.sum()),
        flight_power_w=float(p_fly),
        transmit_power_w=float(transmit_power(scenario, powers)),
        ee=float(ee),
        rounds=done,
        p2_solves=p2_stats.solves,
        p3_solves=p3_stats.solves,
        rejected=p2_stats.rejected + p3_stats.rejected,
        statuses=statuses,
        min_rate_met=bool(met),
        wall_s=time.perf_counter() - t0,
        solve_wall_s=p2_stats.wall_s + p3_stats.wall_s,
        clarabel_s=p2_stats.solver_s + p3_stats.solver_s,
    )


def run_fixed_slot(
    scenario: Scenario,
    uav_xyz: np.ndarray,
    position_xyz: np.ndarray,
    assoc: np.ndarray,
    p3_method: str | None = None,
    order: np.ndarray | None = None,
    start: tuple | None = None,
    solver_mode: str | None = None,
) -> SlotRecord:
    """One slot whose position is given (a move chosen by a learned policy, or hover): P3 alone.

    P3 starts from the paper's initial point (order by ascending gain at the slot's position, equal
    powers), or from ``start`` when given; the flight power comes from v = (position - L[t])_xy / tau
    under the scenario's energy
    model (at zero speed: the V_min floor under ``paper``, P0 + Pi under ``exact``).

    Parameters
    ----------
    scenario : Scenario
    uav_xyz : ndarray, shape (3,)
        L[t] (m).
    position_xyz : ndarray, shape (3,)
        The slot's position L[t+1] (m); the caller keeps C4-C6.
    assoc : int ndarray, shape (N,)
    p3_method : {"optimal", "penalty_sca", "fixed_order", "exact"}, optional
        Default ``scenario.p3_method`` (:func:`aisle.slot.power.solve_p3`).
    order : int ndarray, shape (N,), optional
        The order to keep with ``p3_method="fixed_order"``.
    start : (order, powers_w), optional
        Warm start of the penalty SCA (its last level only), as in :func:`run_slot`.
    solver_mode : {"fast", "compiled", "cvxpy", "rebuild"}, optional

    Returns
    -------
    SlotRecord
        ``rounds`` is 1 and ``p2_solves`` 0.
    """
    t0 = time.perf_counter()
    uav = np.asarray(uav_xyz, dtype=float)
    position = np.asarray(position_xyz, dtype=float).copy()
    assoc = np.asarray(assoc)
    gains = composite_gain(scenario, position, assoc)
    p3_method = scenario.p3_method if p3_method is None else p3_method
    warm = start is not None and p3_method in ("penalty_sca", "optimal")
    p3 = solve_p3(
        scenario,
        gains,
        p3_method,
        order=order if p3_method == "fixed_order" else None,
        init=(np.asarray(start[0]), np.asarray(start[1], float)) if warm else None,
        zetas=ZETAS[-1:] if warm else ZETAS,
        solver_mode=solver_mode,
    )
    velocity = (position[:2] - uav[:2]) / scenario.slot_s
    p_fly = float(flight_power(scenario, velocity))
    p_comm = float(transmit_power(scenario, p3.powers_w))
    st = p3.stats
    return SlotRecord(
        position=position,
        velocity_xy=velocity,
        assoc=assoc.copy(),
        order=p3.order.copy(),
        powers_w=p3.powers_w.copy(),
        gains_w=gains,
        rates_bps_hz=p3.rates_bps_hz,
        sum_rate=float(p3.sum_rate),
        flight_power_w=p_fly,
        transmit_power_w=p_comm,
        ee=float(p3.sum_rate / (p_fly + p_comm)),
        rounds=1,
        p2_solves=0,
        p3_solves=st.solves,
        rejected=st.rejected,
        statuses=dict(st.statuses),
        min_rate_met=bool(p3.min_rate_met),
        wall_s=time.perf_counter() - t0,
        solve_wall_s=st.wall_s,
        clarabel_s=st.solver_s,
    )
