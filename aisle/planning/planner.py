"""Trajectory-level planning: all T slots at once (beyond the paper).

The paper optimises one slot at a time: a slot sees only its 20 m ball, and near an IRS the
reflected gain (proportional to 1/d_UR^2) of a user alone on it makes staying the best local move,
so the per-slot greedy optimum (the paper's "upper bound") can stall there for the rest of the
flight (docs/model.md). :func:`plan_trajectory` maximises the total EE, sum_t EE_t, over the whole
trajectory. It alternates

(a) **positions, all T at once** (:func:`position_step`): the per-slot P2 restriction
    (:func:`aisle.slot.position.restriction`) for every slot, coupled by C4 between consecutive
    slots, with C6, and the sum of ratios handled by the quadratic transform (Shen and Yu, IEEE TSP
    2018): maximise sum_t 2 y_t sqrt(R_t) - y_t^2 P_t with y_t = sqrt(R_t) / P_t at the current
    point. For fixed y the surrogate is concave, it lower-bounds sum_t R_t / P_t everywhere and
    equals it at the current point, so each step raises the true total; a step is kept only if the
    true total EE (recomputed from the model) rises, else it is rejected and counted. By default
    (``solver_mode="fast"``) :class:`aisle.planning.kernels.ChainKernel` solves the chained
    restriction by a compiled block-tridiagonal barrier method; otherwise the one-slot block is
    compiled once and :class:`aisle.solvers.chain.Chain` chains T copies into one Clarabel problem,
    in memory linear in T.
(b) **per slot, the best association and P3** at the new positions (:func:`association_step`;
    ``noma.p3_method``: the closed form without a rate floor, else the penalty SCA, warm-started
    from the slot's current solution when the association is unchanged).
    Associations are tried in the order of their capacity bound log2(1 + max_i gamma_i), an upper
    bound of any power split's sum rate, and those whose bound cannot beat the best found are
    skipped.

Starts: the greedy run (the traversal from L0, :mod:`aisle.schemes`' upper bound) and, for each
user, a fly-to-the-user-and-circle plan; each is improved and the best kept, so the result is never
worse than its best start. A plan is an :class:`~aisle.model.episode.Episode` throughout.
"""

from __future__ import annotations

import math
import time
from functools import lru_cache

import numpy as np

from ..config import PlanningConfig, Scenario
from ..model.associations import all_associations
from ..model.channel import composite_gain, gain_coefficients
from ..model.decide import DOWN, STEP_RTOL, TIE_RTOL, UP, argmin_tied, ascending, better, step_outcome
from ..model.energy import min_power_speed
from ..model.episode import Episode
from ..model.noma import LN2, later_power, order_by_gain, rates
from ..slot.position import (
    LENGTH_SCALE_M,
    chain_block,
    rotor_weights,
    speed_values,
    tangent_values,
    whole_trajectory_problem,
)
from ..slot.power import ZETAS, solve_p3
from ..slot.traversal import coordinate_ascent, search_kind, single_irs_starts
from ..solvers.chain import Chain
from ..solvers.compiled import SolveStats, default_mode, solve
from .kernels import ChainKernel

__all__ = [
    "plan_trajectory",
    "improve",
    "position_step",
    "association_step",
    "initial_allocation",
    "circle_start",
    "position_chain",
]

#: Users with a power share below this carry no rate term in the position step (their rate is ~0).
_ACTIVE_Q = 1e-6
#: C4 is imposed with this relative margin (2e-5 m, above Clarabel's feasibility tolerance in the
#: problem's 100 m units); a step that still breaks it is rejected.
_C4_MARGIN = 1e-6


@lru_cache(maxsize=4)
def position_chain(t_slots: int, n: int, model: str) -> Chain:
    """T one-slot position blocks (:func:`aisle.slot.position.chain_block`) chained into one problem."""
    return Chain(chain_block(n, model), t_slots, link=("Lp", "L"))


# ------------------------------------------------------------------------------------------
# (a) positions: one convex restriction of the whole trajectory
# ------------------------------------------------------------------------------------------
def position_step(
    scenario: Scenario,
    plan: Episode,
    stats: SolveStats,
    max_iter: int,
    tol: float,
    chained: bool = True,
    solver_mode: str | None = None,
) -> Episode:
    """SCA on all positions at fixed associations, orders and powers; returns the improved plan.

    ``chained=False`` solves the same restriction built whole by cvxpy (the tests' reference)."""
    T, n = plan.assoc.shape
    ell, tau = LENGTH_SCALE_M, scenario.slot_s
    q = plan.powers_w / scenario.p_max_w
    active = q >= _ACTIVE_Q
    interf = later_power(q, plan.order)
    coef = gain_coefficients(scenario, plan.assoc)
    c_quad, c_cube, c_ind, p_ref = rotor_weights(scenario)
    fixed = {
        "users": np.broadcast_to(scenario.users_xyz / ell, (T, n, 3)),
        "irs": scenario.irs_xyz[plan.assoc] / ell,
        "step": np.full(T, scenario.max_step_m * (1 - _C4_MARGIN) / ell),
        "zmin": np.full(T, scenario.z_min_m / ell),
        "zmax": np.full(T, scenario.z_max_m / ell),
        "tau_l": np.full(T, tau / ell),
        "interf": interf,
    }
    if scenario.energy_model == "paper":
        fixed["vmin"] = np.full(T, scenario.v_min_mps)
    mode = default_mode() if solver_mode is None else solver_mode
    if chained and mode == "fast":
        problem = ChainKernel(T, scenario.energy_model == "exact")
        problem.set_start(plan.positions[0] / ell)

        def set_all(values: dict) -> None:
            problem.set(**values)
    elif chained:
        problem = position_chain(T, n, scenario.energy_model)
        problem.set_start(plan.positions[0] / ell)

        def set_all(values: dict) -> None:
            problem.set(**values)
    else:
        problem = whole_trajectory_problem(T, n, scenario.energy_model)
        problem.set(Lp_0=plan.positions[0] / ell)

        def set_all(values: dict) -> None:
            problem.set(**{f"{k}_{t}": v[t] for k, v in values.items() for t in range(T)})

    set_all(fixed)
    cur = plan
    for _ in range(max_iter):
        pos = cur.positions
        if isinstance(problem, ChainKernel):
            problem.set_plan(pos[1:] / ell)
        tv = tangent_values(scenario, coef, pos[1:], assoc=cur.assoc, interf=interf, q=q, active=active)
        y = np.sqrt(cur.sum_rate * LN2) / ((cur.flight_power_w + cur.transmit_power_w) / p_ref)
        set_all(
            {
                "kB": tv["kB"],
                "fG": tv["fG"],
                "fR": tv["fR"],
                "slope": tv["slope"],
                "c0": np.maximum(tv["c0"], 0.0),
                "y2": 2 * y,
                "w_quad": y**2 * c_quad,
                "w_cube": y**2 * c_cube,
                "w_ind": y**2 * c_ind,
                **speed_values(scenario, np.diff(pos, axis=0)[:, :2] / tau),
            }
        )
        sol = solve(problem, stats, mode)
        if sol is None:
            break
        new_l = sol["L"] if chained else np.array([sol[f"L_{t}"] for t in range(T)])
        new_pos = np.vstack([pos[:1], new_l * ell])
        new_pos[1:, 2] = np.clip(new_pos[1:, 2], scenario.z_min_m, scenario.z_max_m)
        if np.linalg.norm(np.diff(new_pos, axis=0), axis=1).max() > scenario.max_step_m:
            stats.reject("c4_roundoff")  # the solver's tolerance broke C4: keep the last plan
            break
        new = Episode.evaluate(scenario, new_pos, cur.assoc, cur.order, cur.powers_w, history=cur.history)
        outcome = step_outcome(new.total_ee, cur.total_ee, STEP_RTOL)
        if outcome != UP:
            if outcome == DOWN:
                stats.reject("no_ascent")  # the true total fell beyond round-off: keep the last plan
            break  # settled: keep the last plan
        gain = new.total_ee - cur.total_ee
        new.history = cur.history + [new.total_ee]
        cur = new
        if gain <= tol * cur.total_ee:
            break
    return cur


# ------------------------------------------------------------------------------------------
# (b) per slot: the best association, order and powers at fixed positions
# ------------------------------------------------------------------------------------------
def association_step(scenario: Scenario, plan: Episode, stats: SolveStats, solver_mode: str | None = None) -> Episode:
    """Each slot's best (association, order, powers) by sum rate at its position (P3 by
    ``noma.p3_method``); the plan itself if that does not raise the total EE. The associations
    of a slot are searched as ``traversal.search`` says (:func:`aisle.slot.traversal.search_kind`):
    all of them, or a coordinate ascent from the slot's current one and the single-IRS ones."""
    if search_kind(scenario) == "local":
        return _local_association_step(scenario, plan, stats, solver_mode)
    assocs = all_associations(scenario)
    pos = plan.positions[1:]
    gains_all = composite_gain(scenario, pos[:, None, :], assocs[None, :, :])  # (T, K, N)
    bound = np.log2(1.0 + gains_all.max(axis=2) * scenario.p_max_w / scenario.noise_w)
    cur_rates = rates(composite_gain(scenario, pos, plan.assoc), plan.powers_w, plan.order, scenario.noise_w)
    assoc, order, powers = plan.assoc.copy(), plan.order.copy(), plan.powers_w.copy()
    for t in range(pos.shape[0]):
        best_sr = float(cur_rates[t].sum())
        for k in ascending(-bound[t], TIE_RTOL):  # bounds within the tie band: by index
            if not better(bound[t, k], best_sr):
                break  # no power split of this or any later one can win beyond the tie band
            same = np.array_equal(assocs[k], plan.assoc[t])
            p3 = solve_p3(
                scenario,
                gains_all[t, k],
                None,
                init=(plan.order[t], plan.powers_w[t]) if same else None,
                zetas=ZETAS[-1:] if same else ZETAS,
                solver_mode=solver_mode,
            )
            stats.merge(p3.stats)
            if better(p3.sum_rate, best_sr, TIE_RTOL):  # ties: the slot's current association
                best_sr = p3.sum_rate
                assoc[t], order[t], powers[t] = assocs[k], p3.order, p3.powers_w
    return _if_better(scenario, plan, assoc, order, powers)


def _if_better(scenario: Scenario, plan: Episode, assoc, order, powers) -> Episode:
    out = Episode.evaluate(scenario, plan.positions, assoc, order, powers)
    if step_outcome(out.total_ee, plan.total_ee, STEP_RTOL) == UP:
        out.history = plan.history + [out.total_ee]
        return out
    return plan


def _local_association_step(scenario: Scenario, plan: Episode, stats: SolveStats, solver_mode: str | None) -> Episode:
    """:func:`association_step` by coordinate ascent (:func:`aisle.slot.traversal.coordinate_ascent`)
    per slot: the slot's current association first among the starts (it wins ties, and its P3
    starts from its current split at the last penalty level, as in :func:`association_step`), every
    candidate's P3 at the slot's position, by sum rate; a candidate whose capacity bound cannot beat
    the best found so far gets its bound (which loses) instead of a P3 solve."""
    pos = plan.positions[1:]
    cur_rates = rates(composite_gain(scenario, pos, plan.assoc), plan.powers_w, plan.order, scenario.noise_w)
    assoc, order, powers = plan.assoc.copy(), plan.order.copy(), plan.powers_w.copy()
    singles = single_irs_starts(scenario.n_users, scenario.n_irs)
    for t in range(pos.shape[0]):
        found: dict[bytes, object] = {}
        best = [float(cur_rates[t].sum())]

        def evaluate(cands, t=t, found=found, best=best):
            gains = composite_gain(scenario, pos[t], cands)  # (K, N)
            bound = np.log2(1.0 + gains.max(axis=1) * scenario.p_max_w / scenario.noise_w)
            out = []
            for a, g, b in zip(cands, gains, bound, strict=True):
                same = np.array_equal(a, plan.assoc[t])
                if not better(b, best[0]):
                    # cannot beat the best found beyond the tie band (the slot's own: its current split)
                    out.append((float(cur_rates[t].sum()) if same else float(b), True))
                    continue
                p3 = solve_p3(  # as association_step: the slot's own association from its current split
                    scenario,
                    g,
                    None,
                    init=(plan.order[t], plan.powers_w[t]) if same else None,
                    zetas=ZETAS[-1:] if same else ZETAS,
                    solver_mode=solver_mode,
                )
                stats.merge(p3.stats)
                if same and not better(p3.sum_rate, float(cur_rates[t].sum()), TIE_RTOL):
                    out.append((float(cur_rates[t].sum()), True))  # no gain: the slot keeps its split
                    continue
                found[a.tobytes()] = p3
                best[0] = max(best[0], p3.sum_rate)
                out.append((p3.sum_rate, True))
            return out

        got = coordinate_ascent(evaluate, scenario.n_irs, np.vstack([plan.assoc[t][None, :], singles]))
        if not np.array_equal(got.assoc, plan.assoc[t]) or got.assoc.tobytes() in found:
            p3 = found.get(got.assoc.tobytes())
            if p3 is None:  # won on its bound within the tie band of the best: solve it now
                g = composite_gain(scenario, pos[t], got.assoc)
                p3 = solve_p3(scenario, g, None, init=None, zetas=ZETAS, solver_mode=solver_mode)
                stats.merge(p3.stats)
            if better(p3.sum_rate, float(cur_rates[t].sum()), TIE_RTOL):
                assoc[t], order[t], powers[t] = got.assoc, p3.order, p3.powers_w
    return _if_better(scenario, plan, assoc, order, powers)


def improve(
    scenario: Scenario,
    plan: Episode,
    stats: SolveStats,
    rounds: int = 8,
    max_iter: int = 40,
    tol: float = 1e-4,
    solver_mode: str | None = None,
) -> Episode:
    """Alternate (b) and (a) from ``plan`` until a round gains less than ``tol`` (relative)."""
    cur = Episode.evaluate(scenario, plan.positions, plan.assoc, plan.order, plan.powers_w)
    cur.history = [cur.total_ee]
    for _ in range(rounds):
        before = cur.total_ee
        cur = association_step(scenario, cur, stats, solver_mode)
        cur = position_step(scenario, cur, stats, max_iter, tol * 0.1, solver_mode=solver_mode)
        if cur.total_ee - before <= tol * cur.total_ee:
            break
    return cur


# ------------------------------------------------------------------------------------------
# starts
# ------------------------------------------------------------------------------------------
def circle_start(scenario: Scenario, user: int, radius_m: float) -> np.ndarray:
    """Positions (T+1, 3): fly from L0 towards user ``user`` while descending to Z_min, as fast as
    C4 allows (V_max), then circle above it at radius ``radius_m`` and about the power-minimising
    speed. Every move's horizontal speed lies in [V_min, V_max] (the paper model's floor is never
    needed)."""
    T, tau, step = scenario.slots, scenario.slot_s, scenario.max_step_m
    v_star = min_power_speed(scenario)
    centre = scenario.users_xyz[user, :2]
    z_target = scenario.z_min_m
    pos = [np.asarray(scenario.start_xyz, float)]
    on_circle, angle = False, 0.0
    d_theta = 2.0 * math.asin(min(1.0, v_star * tau / (2.0 * radius_m)))
    for _ in range(T):
        p = pos[-1]
        rel = p[:2] - centre
        dist = float(np.hypot(*rel))
        if not on_circle:
            dz = float(np.clip(z_target - p[2], -0.6 * step, 0.6 * step))
            h_max = math.sqrt(step**2 - dz**2) * (1 - 1e-9)
            if dist - radius_m > h_max:  # still far: straight at the circle
                nxt = np.r_[p[:2] - rel / dist * h_max, p[2] + dz]
            else:  # join the circle ~v* tau ahead
                base = math.atan2(rel[1], rel[0])
                cands = base + np.linspace(-math.pi, math.pi, 721)
                pts = centre + radius_m * np.column_stack([np.cos(cands), np.sin(cands)])
                hor = np.linalg.norm(pts - p[:2], axis=1)
                ok = (hor <= h_max) & (hor >= scenario.v_min_mps * tau)
                # the two joins symmetric about the line to the centre are exact ties: the first wins
                k = argmin_tied(np.where(ok, np.abs(hor - v_star * tau), np.inf), TIE_RTOL, 1e-9)
                angle = float(cands[k])
                nxt = np.r_[pts[k], p[2] + dz]
                on_circle = True
        else:
            angle += d_theta
            dz = float(np.clip(z_target - p[2], -0.3 * step, 0.3 * step))
            nxt = np.r_[centre + radius_m * np.array([math.cos(angle), math.sin(angle)]), p[2] + dz]
        nxt[2] = min(max(nxt[2], scenario.z_min_m), scenario.z_max_m)
        pos.append(nxt)
    return np.array(pos)


def initial_allocation(
    scenario: Scenario, positions: np.ndarray, stats: SolveStats, solver_mode: str | None = None
) -> Episode:
    """Associations, orders and powers for given positions: (b) from the first association, the
    ascending-gain order and equal powers."""
    T, n = scenario.slots, scenario.n_users
    assoc = np.zeros((T, n), dtype=int)  # the first association: every user on IRS 0
    positions = np.asarray(positions, float)
    order = order_by_gain(composite_gain(scenario, positions[1:], assoc))
    plan = Episode.evaluate(scenario, positions, assoc, order, np.full((T, n), scenario.p_max_w / n))
    return association_step(scenario, plan, stats, solver_mode)


def plan_trajectory(
    scenario: Scenario,
    greedy: Episode | None = None,
    config: PlanningConfig | None = None,
    progress: bool = False,
    solver_mode: str | None = None,
) -> tuple[Episode, dict]:
    """The best trajectory found from every start.

    Every start gets one round (association step, then at most ``config.explore_iter`` position
    steps); the best of them then alternates to convergence (``config.rounds`` rounds of at most
    ``config.max_iter`` position steps, until a round gains less than ``config.tol``). The result is
    at least as good as every start.

    Parameters
    ----------
    scenario : Scenario
    greedy : Episode, optional
        The greedy run (the upper bound) to start from; without it only the circle starts are used.
    config : PlanningConfig, optional
        ``planning:`` of params.yaml (the circle starts' radius, the steps and rounds, the tolerance);
        default: its documented defaults.
    progress : bool
        A tqdm bar over the starts.

    Returns
    -------
    plan : Episode
        Its ``history``: the total EE after each accepted step (non-decreasing).
    info : dict
        ``starts``: name -> [total EE of the start, after its first round]; ``best_start``;
        ``stats``: SolveStats of every subproblem; ``wall_s``.
    """
    from tqdm.auto import tqdm

    config = PlanningConfig() if config is None else config
    t0 = time.perf_counter()
    stats = SolveStats()
    starts: list[tuple[str, Episode]] = []
    if greedy is not None:
        starts.append(("greedy", greedy))
    for i in range(scenario.n_users):
        positions = circle_start(scenario, i, config.radius_m)
        starts.append((f"circle_user{i}", initial_allocation(scenario, positions, stats, solver_mode)))
    results, best, best_name = {}, None, None
    bar = tqdm(total=len(starts) + 1, desc="plan", unit="step", disable=not progress, leave=False)
    for name, start in starts:
        explored = improve(
            scenario, start, stats, rounds=1, max_iter=config.explore_iter, tol=config.tol, solver_mode=solver_mode
        )
        results[name] = [
            Episode.evaluate(scenario, start.positions, start.assoc, start.order, start.powers_w).total_ee,
            explored.total_ee,
        ]
        if best is None or better(explored.total_ee, best.total_ee, TIE_RTOL):  # ties: the earlier start
            best, best_name = explored, name
        bar.update(1)
    final = improve(
        scenario, best, stats, rounds=config.rounds, max_iter=config.max_iter, tol=config.tol, solver_mode=solver_mode
    )
    final.history = best.history[:-1] + final.history
    final.solver_failures = stats.rejected
    bar.update(1)
    bar.close()
    return final, {"starts": results, "best_start": best_name, "stats": stats, "wall_s": time.perf_counter() - t0}
