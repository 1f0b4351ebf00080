"""P3: SIC decoding order and power allocation at a fixed UAV position (eqs. 33-38, docs/model.md, P3).

P3 maximises the sum rate (its denominator is fixed by C10). Three methods:

``penalty_sca``
    The paper's method: w relaxed to [0, 1], a penalty zeta (w - w^2) drives it to binary; each
    step solves a convex restriction (DC split of each rate, the subtracted logarithm linearised;
    z = w p handled exactly by McCormick bounds; w^2 linearised), so the penalised objective never
    decreases. Transitivity cuts w_ij + w_jk + w_ki <= 2 keep w a total order.
``fixed_order``
    Powers for a given order (DC programming), started from the best vertex of the feasible
    polytope; used by FSD and by the oracle.
``exact``
    Every order, each with its fixed-order optimum: the oracle. With ``min_rate = 0`` it returns the
    degraded-broadcast optimum, all power to the strongest user (placed first in the order).

Inside, gains are in SNR units at full power (gamma_i = g_i p_max / sigma^2) and powers are
fractions of p_max (q = p / p_max), so every solver sees numbers of order one.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from functools import cache

import cvxpy as cp
import numpy as np

from ..config import Scenario
from ..model.decide import STEP_RTOL, TIE_RTOL, UP, argmax_tied, ascending, better, better_met, step_outcome
from ..model.noma import LN2, later_power, order_by_gain, order_to_w, rates
from ..solvers.compiled import CompiledConic, SolveStats, solve

__all__ = [
    "P3Result",
    "solve_p3",
    "broadcast_optimum",
    "project_to_order",
    "ZETAS",
    "penalty_problem",
    "fixed_order_problem",
]

#: Penalty schedule of the paper's method (docs/model.md, P3).
ZETAS = (0.0, 0.01, 0.1, 1.0, 10.0)
#: Clarabel's tolerances for P3's steps, 100 times tighter than the other subproblems': the penalty
#: step's optimum is flat in some directions (w and z at a binary w), and at 1e-7 a 1e-12 change of
#: the gains moved its powers by 3e-6 and every candidate's slot EE by 3e-7, which a rate floor's
#: slot-to-slot warm starts compounded into other associations within 30 slots (docs/model.md,
#: decisions); at 1e-9 they move by 1e-8 in the first slot and by at most 4e-7 over 40 slots.
P3_OPTIONS = {"tol_gap_abs": 1e-9, "tol_gap_rel": 1e-9, "tol_feas": 1e-9}


@dataclasses.dataclass
class P3Result:
    """Outcome of :func:`solve_p3`.

    Attributes
    ----------
    powers_w : ndarray, shape (N,)
        Transmit powers p_i (W); they sum to p_max and do not increase along ``order`` (C9-C11).
    order : int ndarray, shape (N,)
        Decoding order (see :mod:`aisle.model.noma`).
    rates_bps_hz : ndarray, shape (N,)
        Rates of eq. (13) (bit/s/Hz).
    sum_rate : float
        Their sum (bit/s/Hz).
    method : str
    min_rate_bps_hz : float
        The floor asked for.
    min_rate_met : bool
        False when no power split met the floor: the result is then the best split without it.
    stats : SolveStats
        Subproblem solves, rejections, time.
    history : list of float
        The method's objective after each accepted step, in nats (penalised for penalty_sca, the
        sum rate for fixed_order); never decreasing within one penalty level.
    history_zeta : list of float
        The penalty level of each history entry (penalty_sca only).
    """

    powers_w: np.ndarray
    order: np.ndarray
    rates_bps_hz: np.ndarray
    sum_rate: float
    method: str
    min_rate_bps_hz: float
    min_rate_met: bool
    stats: SolveStats
    history: list = dataclasses.field(default_factory=list)
    history_zeta: list = dataclasses.field(default_factory=list)


# ------------------------------------------------------------------------------------------
# helpers
# ------------------------------------------------------------------------------------------
def _pava_nonincreasing(y: np.ndarray) -> np.ndarray:
    """Euclidean projection onto nonincreasing sequences (pool adjacent violators); keeps the sum."""
    blocks: list[list[float]] = []  # [sum, count]
    for v in y:
        blocks.append([float(v), 1.0])
        while len(blocks) > 1 and blocks[-2][0] / blocks[-2][1] < blocks[-1][0] / blocks[-1][1]:
            s, c = blocks.pop()
            blocks[-1][0] += s
            blocks[-1][1] += c
    return np.concatenate([np.full(int(c), s / c) for s, c in blocks])


def project_to_order(q: np.ndarray, order: np.ndarray) -> np.ndarray:
    """Nearest power split (fractions summing to 1, >= 0) that does not increase along ``order``."""
    q_o = _pava_nonincreasing(np.maximum(np.asarray(q, float)[order], 0.0))
    q_o = np.maximum(q_o, 0.0)
    q_o /= q_o.sum()
    out = np.empty_like(q_o)
    out[order] = q_o
    return out


def _sum_rate_nats(gam: np.ndarray, q: np.ndarray, order: np.ndarray) -> float:
    return float(rates(gam, q, order, 1.0).sum() * LN2)


def _meets_min_rate(gam, q, order, r_min, slack=1e-7) -> bool:
    return r_min <= 0 or bool(np.all(rates(gam, q, order, 1.0) >= r_min - slack))


def _ordered_vertices(gam_o: np.ndarray, r_min: float) -> np.ndarray:
    """Vertices of {q >= 0, sum q = 1, q nonincreasing, rate floors} in order positions.

    Inequalities (rows of A q >= b): q_k - q_{k+1} >= 0 (k < N), q_N >= 0, and for r_min > 0 the
    floors gamma_k S_k + 1 >= 2^r (gamma_k S_{k+1} + 1), linear in the tail sums S.
    """
    n = gam_o.size
    rows, rhs = [], []
    for k in range(n - 1):
        a = np.zeros(n)
        a[k], a[k + 1] = 1.0, -1.0
        rows.append(a)
        rhs.append(0.0)
    a = np.zeros(n)
    a[-1] = 1.0
    rows.append(a)
    rhs.append(0.0)
    if r_min > 0:
        f = 2.0**r_min
        for k in range(n):
            a = np.zeros(n)
            a[k:] += gam_o[k]  # gamma_k S_k
            a[k + 1 :] -= f * gam_o[k]  # - f gamma_k S_{k+1}
            rows.append(a)
            rhs.append(f - 1.0)
    a_mat, b = np.array(rows), np.array(rhs)
    combos = np.array(list(itertools.combinations(range(len(rows)), n - 1)), dtype=int).reshape(-1, n - 1)
    systems = np.concatenate([a_mat[combos], np.ones((len(combos), 1, n))], axis=1)  # (C, n, n)
    rhs_all = np.concatenate([b[combos], np.ones((len(combos), 1))], axis=1)
    det = np.linalg.det(systems)
    ok = np.abs(det) > 1e-12
    if not np.any(ok):
        return np.zeros((0, n))
    verts = np.linalg.solve(systems[ok], rhs_all[ok][..., None])[..., 0]
    feasible = np.all(verts @ a_mat.T >= b - 1e-9, axis=1)
    return verts[feasible]


# ------------------------------------------------------------------------------------------
# fixed order: DC programming over tail sums, one compiled problem per N
# ------------------------------------------------------------------------------------------
class _FixedOrderProblem:
    """max sum_k log(gam_k S_k + 1) - sum_k log(gam_k S_{k+1} + 1), the second sum linearised.

    Variables are the powers q in order positions; S = U q are tail sums.
    """

    def __init__(self, n: int, with_floor: bool):
        self.n = n
        q = cp.Variable(n, name="q")
        upper = np.triu(np.ones((n, n)))
        s = upper @ q
        s_next = upper[1:] @ q  # S_2 .. S_N
        gam = cp.Parameter(n, nonneg=True, name="gam")
        slope = cp.Parameter(n - 1, nonneg=True, name="slope")
        obj = cp.sum(cp.log(cp.multiply(gam, s) + 1.0)) - slope @ s_next
        cons = [cp.sum(q) == 1.0, q[:-1] >= q[1:], q[-1] >= 0]
        if with_floor:
            f = cp.Parameter(nonneg=True, name="f")
            fgam = cp.Parameter(n, nonneg=True, name="fgam")
            s_after = cp.hstack([s_next, np.zeros(1)])
            cons.append(cp.multiply(gam, s) + 1.0 >= cp.multiply(fgam, s_after) + f)
        self.compiled = CompiledConic(cp.Problem(cp.Maximize(obj), cons), {"q": q}, P3_OPTIONS)

    def run(self, gam_o, q0_o, r_min, stats, max_iter=20, tol=1e-9, solver_mode=None):
        """DC iterations from the feasible q0 (order positions). Returns (q, history in nats)."""
        order = np.arange(self.n)
        cc = self.compiled
        cc.set(gam=gam_o)
        if r_min > 0:
            f = 2.0**r_min
            cc.set(f=f, fgam=f * gam_o)
        q = q0_o
        best = _sum_rate_nats(gam_o, q, order)
        history = [best]
        for _ in range(max_iter):
            s_next = later_power(q, order)[:-1]  # tail sums S_2 .. S_N
            cc.set(slope=gam_o[:-1] / (gam_o[:-1] * s_next + 1.0))
            sol = solve(cc, stats, solver_mode)
            if sol is None:
                break
            cand = np.clip(sol["q"], 0.0, None)
            cand = project_to_order(cand, order)
            if r_min > 0 and not _meets_min_rate(gam_o, cand, order, r_min):
                break
            val = _sum_rate_nats(gam_o, cand, order)
            if step_outcome(val, best, STEP_RTOL) != UP:
                break  # settled (or round-off lowered the true value): keep the last point
            gain = val - best
            q, best = cand, val
            history.append(best)
            if gain <= tol * max(1.0, abs(best)):
                break
        return q, history


@cache
def _fixed_order_problem(n: int, with_floor: bool) -> _FixedOrderProblem:
    return _FixedOrderProblem(n, with_floor)


def fixed_order_problem(n: int, with_floor: bool = False) -> CompiledConic:
    """The fixed-order DC step for N users (with the rate floor's constraints or not), compiled once."""
    return _fixed_order_problem(n, with_floor).compiled


def _fixed_order(gam, order, r_min, stats, solver_mode=None):
    """Best power split for one order. Returns (q, met_floor, history)."""
    n = gam.size
    gam_o = gam[order]
    if n == 1:
        q = np.ones(1)
        return q, _meets_min_rate(gam, q, order, r_min), [_sum_rate_nats(gam, q, order)]
    verts = _ordered_vertices(gam_o, r_min)
    met = True
    if len(verts) == 0:  # the floor cannot be met with this order
        met, r_min = False, 0.0
        verts = _ordered_vertices(gam_o, 0.0)
    values = np.array([_sum_rate_nats(gam_o, v, np.arange(n)) for v in verts])
    q0 = verts[argmax_tied(values, TIE_RTOL)]  # the best vertex; ties to the first
    q_o, history = _fixed_order_problem(n, r_min > 0).run(gam_o, q0, r_min, stats, solver_mode=solver_mode)
    q = np.empty(n)
    q[order] = q_o
    return q, met, history


# ------------------------------------------------------------------------------------------
# penalty SCA over (p, w), one compiled problem per N (and per floor on/off)
# ------------------------------------------------------------------------------------------
class _PenaltyProblem:
    """One convex restriction of P3'' (eq. 36) at an expansion point (docs/model.md, P3).

    z[j, i] stands for w[j, i] p_j (McCormick, exact at binary w); interference at i is
    sum_j z[j, i]; C9 reads p_j >= z[i, j].
    """

    def __init__(self, n: int, with_floor: bool):
        self.n = n
        p = cp.Variable(n, name="p")
        w = cp.Variable((n, n), name="w")
        z = cp.Variable((n, n), name="z")
        eye = np.eye(n)
        ones_row = np.ones((1, n))
        p_rows = cp.reshape(p, (n, 1), order="C") @ ones_row  # [j, i] -> p_j
        p_cols = p_rows.T  # [i, j] -> p_j
        interference = cp.sum(z, axis=0)  # I_i = sum_j z[j, i]
        gam = cp.Parameter(n, nonneg=True, name="gam")
        slope = cp.Parameter(n, nonneg=True, name="slope")  # gam_i / (gam_i I0_i + 1)
        pen = cp.Parameter((n, n), name="pen")  # zeta (1 - 2 w0)
        useful = cp.log(cp.multiply(gam, interference + p) + 1.0)
        obj = cp.sum(useful) - slope @ interference - cp.sum(cp.multiply(pen, w))
        cons = [
            cp.sum(p) == 1.0,
            p >= 0,
            z >= 0,
            w >= 0,
            w <= 1 - eye,
            w + w.T == 1 - eye,  # C19, C8 (diagonal 0)
            z <= w,
            z <= p_rows,
            z >= p_rows + w - 1.0,  # McCormick, p in [0, 1]
            cp.multiply(eye, z) == 0,
            p_cols >= z,  # C9: p_j >= w_ij p_i
        ]
        for i, j, k in itertools.permutations(range(n), 3):
            if i < j and i < k:  # each 3-cycle once per direction
                cons.append(w[i, j] + w[j, k] + w[k, i] <= 2.0)
        if with_floor:
            floor = cp.Parameter(n, name="floor")  # r ln2 + log(gam I0 + 1) - slope I0
            cons.append(useful >= cp.multiply(slope, interference) + floor)
        self.compiled = CompiledConic(cp.Problem(cp.Maximize(obj), cons), {"p": p, "w": w, "z": z}, P3_OPTIONS)


@cache
def _penalty_problem(n: int, with_floor: bool) -> _PenaltyProblem:
    return _PenaltyProblem(n, with_floor)


def penalty_problem(n: int, with_floor: bool = False) -> CompiledConic:
    """The penalty SCA step for N users (with the rate floor's constraints or not), compiled once."""
    return _penalty_problem(n, with_floor).compiled


def _penalised_objective(gam, p, w, z, zeta) -> float:
    """P3'' in the lifted variables (interference from z), nats."""
    off = ~np.eye(gam.size, dtype=bool)
    interference = z.sum(axis=0)
    rate = np.log(gam * (interference + p) + 1.0) - np.log(gam * interference + 1.0)
    return float(rate.sum() - zeta * np.sum((w - w**2)[off]))


def _order_from_w(w: np.ndarray) -> np.ndarray:
    """Order from a (near-)binary w: users sorted by how many users they come after."""
    off = ~np.eye(w.shape[0], dtype=bool)
    position = (np.clip(w, 0.0, 1.0) * off).sum(axis=1)  # row j: users j comes after
    return ascending(position, 0.0, 1e-6)  # positions within 1e-6 (a w not yet binary) tie by index


def _penalty_sca(gam, order0, q0, r_min, stats, zetas=ZETAS, max_inner=8, tol=1e-4, solver_mode=None):
    n = gam.size
    w = order_to_w(order0).astype(float)
    p = q0.copy()
    z = w * p[:, None]
    floor_on = r_min > 0
    prob = _penalty_problem(n, floor_on)
    cc = prob.compiled
    cc.set(gam=gam)
    history, history_zeta = [], []
    for zeta in zetas:
        current = _penalised_objective(gam, p, w, z, zeta)
        history.append(current)
        history_zeta.append(zeta)
        for _ in range(max_inner):
            interference = z.sum(axis=0)
            slope = gam / (gam * interference + 1.0)
            cc.set(slope=slope, pen=zeta * (1.0 - 2.0 * w))
            if floor_on:
                cc.set(floor=r_min * LN2 + np.log(gam * interference + 1.0) - slope * interference)
            sol = solve(cc, stats, solver_mode)
            if sol is None:
                break
            p_new, w_new, z_new = np.clip(sol["p"], 0, None), np.clip(sol["w"], 0, 1), np.clip(sol["z"], 0, None)
            val = _penalised_objective(gam, p_new, w_new, z_new, zeta)
            if step_outcome(val, current, STEP_RTOL) != UP:
                break  # settled, or no ascent: keep the last point
            gain = val - current
            p, w, z, current = p_new, w_new, z_new, val
            history.append(current)
            history_zeta.append(zeta)
            if gain <= tol * max(1.0, abs(current)):
                break
        off = ~np.eye(n, dtype=bool)
        if zeta > 0 and np.max(np.abs(w - np.rint(w))[off], initial=0.0) < 1e-6:
            break  # binary: higher penalties change nothing
    order = _order_from_w(w)
    return order, project_to_order(p, order), history, history_zeta


# ------------------------------------------------------------------------------------------
# public entry point
# ------------------------------------------------------------------------------------------
def solve_p3(
    scenario: Scenario,
    gains_w: np.ndarray,
    method: str | None = None,
    order: np.ndarray | None = None,
    min_rate: float | None = None,
    init: tuple[np.ndarray, np.ndarray] | None = None,
    zetas: tuple = ZETAS,
    solver_mode: str | None = None,
) -> P3Result:
    """Solve P3 at one UAV position.

    Parameters
    ----------
    scenario : Scenario
        ``p_max_w``, ``noise_w`` and the default rate floor ``min_rate_bps_hz``.
    gains_w : ndarray, shape (N,)
        Channel power gains |Q_i|^2 (W/W).
    method : {"optimal", "penalty_sca", "fixed_order", "exact"}, optional
        Default ``scenario.p3_method``. ``optimal``: the global optimum in closed form where it is
        known (no rate floor: all power to the strongest user, :func:`broadcast_optimum`), the
        penalty SCA otherwise.
    order : int ndarray, shape (N,), optional
        The order for ``fixed_order`` (default: ascending gains).
    min_rate : float, optional
        Per-user rate floor (bit/s/Hz); default ``scenario.min_rate_bps_hz``.
    init : (order, powers_w), optional
        Starting point of ``penalty_sca`` (default: the paper's, ascending gains, equal powers).
    zetas : tuple of float
        Penalty levels of ``penalty_sca``. From a binary warm start, the last level alone keeps w
        binary and re-optimises the powers (what :func:`aisle.slot.run.run_slot` does after its
        first round).
    solver_mode : {"fast", "compiled", "cvxpy", "rebuild"}, optional
        How each convex step is solved (:func:`aisle.solvers.compiled.solve`).

    Returns
    -------
    P3Result
    """
    gains = np.asarray(gains_w, dtype=float)
    n = gains.size
    if gains.ndim != 1 or n == 0 or not np.all(np.isfinite(gains)) or np.any(gains <= 0):
        raise ValueError(f"gains_w: must be a 1-D array of positive finite gains (got {gains!r})")
    r_min = scenario.min_rate_bps_hz if min_rate is None else float(min_rate)
    if r_min < 0 or not math.isfinite(r_min):
        raise ValueError(f"min_rate: must be >= 0 (got {min_rate!r})")
    if init is not None and sorted(np.asarray(init[0]).tolist()) != list(range(n)):
        raise ValueError(f"init: order must be a permutation of 0..{n - 1} (got {np.asarray(init[0]).tolist()})")
    gam = gains * scenario.p_max_w / scenario.noise_w
    stats = SolveStats()
    history, history_zeta = [], []
    method = scenario.p3_method if method is None else method
    if method == "optimal" and r_min <= 0:
        order, q = broadcast_optimum(gam)
        met = True
    elif method == "fixed_order":
        order = order_by_gain(gains) if order is None else np.asarray(order, dtype=int)
        if sorted(order.tolist()) != list(range(n)):
            raise ValueError(f"order: must be a permutation of 0..{n - 1} (got {order.tolist()})")
        q, met, history = _fixed_order(gam, order, r_min, stats, solver_mode)
    elif method == "exact":
        best = None
        for perm in itertools.permutations(range(n)):
            perm = np.array(perm)
            q_k, met_k, _ = _fixed_order(gam, perm, r_min, stats, solver_mode)
            key = (met_k, _sum_rate_nats(gam, q_k, perm))
            if best is None or better_met(key, best[0]):
                best = (key, perm, q_k)
        (met, _), order, q = best
    elif method in ("penalty_sca", "optimal"):
        if init is None:
            order0, q0 = order_by_gain(gains), np.full(n, 1.0 / n)
        else:
            order0 = np.asarray(init[0], dtype=int)
            if sorted(order0.tolist()) != list(range(n)):
                raise ValueError(f"init: order must be a permutation of 0..{n - 1} (got {order0.tolist()})")
            q0 = project_to_order(np.asarray(init[1], float) / scenario.p_max_w, order0)
        met = _meets_min_rate(gam, q0, order0, r_min)
        if not met:  # phase 1: start from a split that meets the floor, if any
            start = _floor_start(gam, r_min)
            if start is not None:
                (order0, q0), met = start, True
        order, q, history, history_zeta = _penalty_sca(
            gam, order0, q0, r_min if met else 0.0, stats, zetas, solver_mode=solver_mode
        )
        # never return worse than the starting point (which is feasible): the start only if it meets
        # the floor where the result does not, or beats it beyond the tie band
        result = (_meets_min_rate(gam, q, order, r_min), _sum_rate_nats(gam, q, order))
        start = (_meets_min_rate(gam, q0, order0, r_min), _sum_rate_nats(gam, q0, order0))
        order, q, met = (order0, q0, start[0]) if better_met(start, result) else (order, q, result[0])
    else:
        raise ValueError(f"method: unknown P3 method {method!r}; choose optimal, penalty_sca, fixed_order or exact")
    r = rates(gam, q, order, 1.0)
    return P3Result(
        powers_w=q * scenario.p_max_w,
        order=np.asarray(order, dtype=int),
        rates_bps_hz=r,
        sum_rate=float(r.sum()),
        method=method,
        min_rate_bps_hz=r_min,
        min_rate_met=bool(met and _meets_min_rate(gam, q, order, r_min)),
        stats=stats,
        history=history,
        history_zeta=history_zeta,
    )


def broadcast_optimum(gam: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """P3's global optimum without a rate floor: the sum capacity of the degraded broadcast channel.

    For any order and split the sum rate telescopes to at most log2(1 + max_i gamma_i): every
    user's rate is bounded by the best channel's share of the total. All power on the strongest
    user (the lowest index among equals) reaches it; placed first in the order, it suffers the
    others' signals, which carry no power, so C9 holds. The others follow by descending gain.

    Returns
    -------
    order : int ndarray, shape (N,)
    q : ndarray, shape (N,)
        Power fractions of p_max.
    """
    gam = np.asarray(gam, dtype=float)
    k = argmax_tied(gam, TIE_RTOL)  # gains within the tie band: the lowest index
    rest = [int(i) for i in ascending(-gam, TIE_RTOL) if i != k]
    q = np.zeros(gam.size)
    q[k] = 1.0
    return np.array([k] + rest), q


#: Up to this many users the rate-floor start tries every order (N! <= 720); beyond, a swap search.
FLOOR_ORDERS_EXHAUSTIVE_N = 6


def _floor_start(gam: np.ndarray, r_min: float):
    """Best (order, q) among the vertices that meet the floor, or None: over every order while
    N <= :data:`FLOOR_ORDERS_EXHAUSTIVE_N` (each order's vertices against one running best, ties to
    the first order and vertex), else the orders a swap search visits (:func:`_swap_search`). The
    start of the penalty SCA, which then moves the order itself."""
    if gam.size > FLOOR_ORDERS_EXHAUSTIVE_N:
        return _swap_search(gam, r_min)
    best = None
    for perm in itertools.permutations(range(gam.size)):
        perm = np.array(perm)
        for v in _ordered_vertices(gam[perm], r_min):
            q = np.empty_like(v)
            q[perm] = v
            val = _sum_rate_nats(gam, q, perm)
            if best is None or better(val, best[0]):  # ties to the first order and vertex
                best = (val, perm, q)
    return None if best is None else (best[1], best[2])


def _min_power_point(gam: np.ndarray, r_min: float, perm: np.ndarray):
    """The split of ``perm``'s floor polytope that gives every user but the first exactly the floor
    and the first the rest (docs/model.md, P3 past 3 users).

    Backwards along the order, user k needs q_k = (2^r - 1)(S_{k+1} + 1/gamma_k) (its rate, eq. (7)
    with SIC in ``perm``, sees the later users' tail sum S_{k+1} as interference); the first user's
    extra power interferes with no one. A vertex of the polytope when it exists.

    Parameters
    ----------
    gam : ndarray, shape (N,)
        SNRs at full power.
    r_min : float
        The floor (bit/s/Hz).
    perm : int ndarray, shape (N,)
        The decoding order.

    Returns
    -------
    (float, ndarray of shape (N,)) or None
        Sum rate (nats) and power fractions, or None where the floor or C9 (q nonincreasing along
        the order) cannot hold this way.
    """
    f = 2.0**r_min - 1.0
    g = gam[perm]
    q_o = np.zeros(g.size)
    tail = 0.0
    for k in range(g.size - 1, 0, -1):
        q_o[k] = f * (tail + 1.0 / g[k])
        tail += q_o[k]
    q_o[0] = 1.0 - tail
    if q_o[0] < f * (tail + 1.0 / g[0]) or np.any(np.diff(q_o) > 1e-12):
        return None
    q = np.empty_like(q_o)
    q[perm] = q_o
    return _sum_rate_nats(gam, q, perm), q


def _swap_search(gam: np.ndarray, r_min: float):
    """The floor start past :data:`FLOOR_ORDERS_EXHAUSTIVE_N` users, polynomial in N.

    From the descending- and from the ascending-gain order: scan the N - 1 adjacent swaps in turn,
    taking each that beats the current order beyond the tie band (first improvement), until a scan
    takes none; each order is worth its :func:`_min_power_point` (-inf where there is none), O(N).
    The better of the two ends wins (ties: the descending start's).

    Returns
    -------
    (order, q) or None
        As :func:`_floor_start`.
    """
    seen: dict[bytes, tuple] = {}

    def value(perm):
        key = perm.tobytes()
        if key not in seen:
            got = _min_power_point(gam, r_min, perm)
            seen[key] = (-math.inf, None) if got is None else got
        return seen[key]

    asc = order_by_gain(gam)
    best = None
    for perm in (asc[::-1].copy(), asc):
        val, q = value(perm)
        moved = True
        while moved:
            moved = False
            for k in range(perm.size - 1):
                nxt = perm.copy()
                nxt[k], nxt[k + 1] = nxt[k + 1], nxt[k]
                v2, q2 = value(nxt)
                if better(v2, val):
                    perm, val, q, moved = nxt, v2, q2, True
        if q is not None and (best is None or better(val, best[0])):
            best = (val, perm, q)
    return None if best is None else (best[1], best[2])
