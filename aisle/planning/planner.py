"""Trajectory-level planning: all T slots at once (issue 8; beyond the paper).

The paper optimises one slot at a time: a slot sees only its 20 m ball, and near an IRS the
reflected gain (proportional to 1/d_UR^2) of a user alone on it makes staying the best local move,
so the per-slot greedy optimum (the paper's "upper bound") can stall there for the rest of the
flight (docs/model.md). :func:`plan_trajectory` maximises the total EE, sum_t EE_t, over the whole
trajectory. It alternates

(a) **positions, all T at once**: the per-slot P2 restriction (the tangent plane of the convex gain,
    the tangent of each rate in H, the speed slack of eqs. 30-32 or Zeng's exact-model slack) for
    every slot, coupled by C4 between consecutive slots, with C6, and the sum of ratios handled by
    the quadratic transform (Shen and Yu, IEEE TSP 2018): maximise
    sum_t 2 y_t sqrt(R_t) - y_t^2 P_t with y_t = sqrt(R_t) / P_t at the current point. For fixed y
    the surrogate is concave, it lower-bounds sum_t R_t / P_t everywhere and equals it at the
    current point, so each step raises the true total; a step is kept only if the true total EE
    (recomputed from the model) rises. One slot's restriction is a DPP problem compiled once
    (:class:`~aisle.solvers.CompiledConic`); :class:`_Chain` applies its recorded data map to every
    slot and chains the T blocks into one Clarabel problem, in memory linear in T.
(b) **per slot, the best association and P3** at the new positions (penalty SCA, warm-started from
    the slot's current solution when the association is unchanged). Associations are tried in
    the order of their capacity bound log2(1 + max_i gamma_i), an upper bound of any power split's
    sum rate, and those whose bound cannot beat the best found are skipped.

Starts: the greedy run (the traversal from L0, :mod:`aisle.schemes`' upper bound) and, for each
user, a fly-to-the-user-and-circle plan; each is improved and the best kept, so the result is never
worse than its best start.
"""

from __future__ import annotations

import dataclasses
import math
import time
from functools import lru_cache

import cvxpy as cp
import numpy as np

from ..model.associations import all_associations
from ..model.channel import composite_gain, gain_coefficients, link_distances
from ..config import PlanningConfig, Scenario
from ..model.energy import flight_power, min_power_speed
from ..model.noma import order_by_gain, rates
from ..slot.power import ZETAS, solve_p3
from ..model.episode import Episode
from ..solvers.compiled import CachedProblem, CompiledConic, SolveStats, clarabel_status, solve
from ..slot.position import LENGTH_SCALE_M, _gain_tangent

__all__ = ["Plan", "PlanningConfig", "plan_trajectory", "circle_start", "evaluate", "improve", "to_episode"]

LN2 = math.log(2.0)
#: Users with a power share below this carry no rate term in the position step (their rate is ~0).
_ACTIVE_Q = 1e-6
#: C4 is imposed with this relative margin (2e-5 m, above Clarabel's feasibility tolerance in the
#: problem's 100 m units); a step that still breaks it is rejected.
_C4_MARGIN = 1e-6


@dataclasses.dataclass
class Plan:
    """A whole trajectory with its per-slot association, order and powers.

    Attributes
    ----------
    positions : ndarray, shape (T+1, 3)
        L[0] (the start) and every slot's position (m).
    assoc, order : int ndarray, shape (T, N)
    powers_w : ndarray, shape (T, N)
    total_ee : float
        Sum of the slot EEs (bit/J/Hz).
    history : list of float
        Total EE after each accepted step (non-decreasing).
    """

    positions: np.ndarray
    assoc: np.ndarray
    order: np.ndarray
    powers_w: np.ndarray
    total_ee: float = 0.0
    history: list = dataclasses.field(default_factory=list)

    def copy(self) -> "Plan":
        return Plan(self.positions.copy(), self.assoc.copy(), self.order.copy(), self.powers_w.copy(),
                    self.total_ee, list(self.history))


def _later(q: np.ndarray, order: np.ndarray) -> np.ndarray:
    """Per slot, the summed power share of the users after each user in its order, (T, N)."""
    q_o = np.take_along_axis(q, order, axis=1)
    tail = q_o.sum(axis=1, keepdims=True) - np.cumsum(q_o, axis=1)
    out = np.empty_like(tail)
    np.put_along_axis(out, order, tail, axis=1)
    return out


def evaluate(scenario: Scenario, positions: np.ndarray, assoc: np.ndarray, order: np.ndarray,
             powers_w: np.ndarray) -> dict[str, np.ndarray]:
    """The model's numbers of a whole plan (eqs. 12, 13, 15, 16), per slot.

    Returns
    -------
    dict
        ``gains_w``, ``rates_bps_hz`` (T, N); ``sum_rate``, ``flight_power_w``, ``transmit_power_w``,
        ``ee`` (T,).
    """
    pos = np.asarray(positions, float)
    gains = composite_gain(scenario, pos[1:], assoc)
    r = rates(gains, powers_w, order, scenario.noise_w)
    vel = np.diff(pos, axis=0)[:, :2] / scenario.slot_s
    p_fly = flight_power(scenario, vel)
    p_comm = scenario.eta * np.sum(powers_w, axis=1)
    sr = r.sum(axis=1)
    return {"gains_w": gains, "rates_bps_hz": r, "sum_rate": sr, "flight_power_w": p_fly,
            "transmit_power_w": p_comm, "ee": sr / (p_fly + p_comm)}


def to_episode(scenario: Scenario, plan: Plan, solver_failures: int = 0) -> Episode:
    """The plan as an :class:`~aisle.results.Episode` (the result files' arrays)."""
    ev = evaluate(scenario, plan.positions, plan.assoc, plan.order, plan.powers_w)
    return Episode(positions=plan.positions.copy(), assoc=plan.assoc.copy(), order=plan.order.copy(),
                   powers_w=plan.powers_w.copy(), gains_w=ev["gains_w"], rates_bps_hz=ev["rates_bps_hz"],
                   flight_power_w=ev["flight_power_w"], transmit_power_w=ev["transmit_power_w"], ee=ev["ee"],
                   solver_failures=solver_failures)


# ------------------------------------------------------------------------------------------
# (a) positions: one convex restriction of the whole trajectory
# ------------------------------------------------------------------------------------------
class _PlanProblem:
    """max sum_t 2 y_t s_t - (flight-power upper bound)_t y_t^2, s_t^2 <= rate lower bound_t."""

    def __init__(self, t_slots: int, n: int, model: str):
        T = t_slots
        P = cp.Parameter
        L = cp.Variable((T, 3), name="L")
        v = cp.Variable((T, 2), name="v")
        G = cp.Variable((T, n), name="G")
        R = cp.Variable((T, n), name="R")
        H = cp.Variable((T, n), name="H")
        s = cp.Variable(T, name="s")
        L0 = P((1, 3), name="L0")
        users = [P((1, 3), name=f"user{i}") for i in range(n)]
        irs = [P((T, 3), name=f"irs{i}") for i in range(n)]       # user i's IRS, slot by slot
        step = P(nonneg=True, name="step")
        zmin, zmax = P(name="zmin"), P(name="zmax")
        tau_l = P(nonneg=True, name="tau_l")
        kB, fG, fR = P((T, n), name="kB"), P((T, n), nonpos=True, name="fG"), P((T, n), nonpos=True, name="fR")
        interf = P((T, n), nonneg=True, name="interf")
        slope = P((T, n), nonneg=True, name="slope")
        c0 = P(T, name="c0")
        y2 = P(T, nonneg=True, name="y2")                          # 2 y_t
        cq, cc, ci = P(T, nonneg=True, name="cq"), P(T, nonneg=True, name="cc"), P(T, nonneg=True, name="ci")
        prev = cp.vstack([L0, L[:-1]])
        cons = [tau_l * v == L[:, :2] - prev[:, :2],
                cp.norm(L - prev, 2, axis=1) <= step,                # C4
                L[:, 2] >= zmin, L[:, 2] <= zmax,                    # C6
                H >= interf + cp.inv_pos(kB + cp.multiply(fG, G) + cp.multiply(fR, R)),
                s >= 0,
                cp.square(s) <= c0 - cp.sum(cp.multiply(slope, H), axis=1)]
        for i in range(n):
            cons += [cp.norm(L - np.ones((T, 1)) @ users[i], 2, axis=1) <= G[:, i],
                     cp.norm(L - irs[i], 2, axis=1) <= R[:, i]]
        speed = cp.norm(v, 2, axis=1)
        cost = cq @ cp.square(speed) + cc @ cp.power(speed, 3)
        if model == "paper":
            V = cp.Variable(T, name="V")
            vmin = P(nonneg=True, name="vmin")
            v0 = P((T, 2), name="v0")                          # 2 v_t at the current point
            v0sq = P(T, nonneg=True, name="v0sq")
            cons += [V >= vmin, cp.square(V) <= cp.sum(cp.multiply(v0, v), axis=1) - v0sq]
            cost = cost + ci @ cp.inv_pos(V)
        else:
            yv = cp.Variable(T, name="y")
            two_y0, y0sq = P(T, nonneg=True, name="two_y0"), P(T, nonneg=True, name="y0sq")
            vlin, vsq = P((T, 2), name="vlin"), P(T, nonneg=True, name="vsq")
            cons += [yv >= 0, cp.power(yv, -2) <= cp.multiply(two_y0, yv) - y0sq
                     + cp.sum(cp.multiply(vlin, v), axis=1) - vsq]
            cost = cost + ci @ yv
        self.problem = CachedProblem(cp.Problem(cp.Maximize(y2 @ s - cost), cons), {"L": L})


@lru_cache(maxsize=8)
def _plan_problem(t_slots: int, n: int, model: str) -> _PlanProblem:
    """The whole-trajectory problem built by cvxpy (the reference for :class:`_Chain`; its DPP
    canonicalisation needs memory quadratic in T, 4.8 GB at T = 200)."""
    return _PlanProblem(t_slots, n, model)


class _SlotBlock:
    """One slot of the whole-trajectory restriction, with the last slot's position Lp a variable
    too, as a DPP problem compiled once (:class:`~aisle.solvers.CompiledConic`)."""

    def __init__(self, n: int, model: str):
        P = cp.Parameter
        Lp, L = cp.Variable(3, name="Lp"), cp.Variable(3, name="L")
        v = cp.Variable(2, name="v")
        G, R, H = cp.Variable(n, name="G"), cp.Variable(n, name="R"), cp.Variable(n, name="H")
        s = cp.Variable(1, name="s")
        users, irs = P((n, 3), name="users"), P((n, 3), name="irs")
        step, tau_l = P(nonneg=True, name="step"), P(nonneg=True, name="tau_l")
        zmin, zmax = P(name="zmin"), P(name="zmax")
        kB, fG, fR = P(n, name="kB"), P(n, nonpos=True, name="fG"), P(n, nonpos=True, name="fR")
        interf, slope = P(n, nonneg=True, name="interf"), P(n, nonneg=True, name="slope")
        c0, y2 = P(name="c0"), P(nonneg=True, name="y2")
        cq, cc, ci = P(nonneg=True, name="cq"), P(nonneg=True, name="cc"), P(nonneg=True, name="ci")
        cons = [tau_l * v == L[:2] - Lp[:2],
                cp.norm(L - Lp) <= step,                                     # C4
                L[2] >= zmin, L[2] <= zmax,                                  # C6
                cp.norm(L[None, :] - users, 2, axis=1) <= G,
                cp.norm(L[None, :] - irs, 2, axis=1) <= R,
                H >= interf + cp.inv_pos(kB + cp.multiply(fG, G) + cp.multiply(fR, R)),
                s >= 0, cp.square(s) <= c0 - slope @ H]
        speed = cp.norm(v)
        cost = cq * cp.square(speed) + cc * cp.power(speed, 3)
        if model == "paper":
            V = cp.Variable(1, name="V")
            vmin, v0, v0sq = P(nonneg=True, name="vmin"), P(2, name="v0"), P(nonneg=True, name="v0sq")
            cons += [V >= vmin, cp.square(V) <= v0 @ v - v0sq]
            cost = cost + ci * cp.inv_pos(V)
        else:
            y = cp.Variable(1, name="y")
            two_y0, y0sq = P(nonneg=True, name="two_y0"), P(nonneg=True, name="y0sq")
            vlin, vsq = P(2, name="vlin"), P(nonneg=True, name="vsq")
            cons += [y >= 0, cp.power(y, -2) <= two_y0 * y - y0sq + vlin @ v - vsq]
            cost = cost + ci * y
        self.compiled = CompiledConic(cp.Problem(cp.Maximize(y2 * cp.sum(s) - cost), cons), {"L": L, "Lp": Lp})
        rng = np.random.default_rng(0)                     # any valid values: the map is affine
        for name, par in self.compiled.params.items():
            val = rng.uniform(0.5, 1.5, par.shape)
            self.compiled.set(**{name: -val if par.attributes.get("nonpos") else val})


@lru_cache(maxsize=4)
def _slot_block(n: int, model: str) -> _SlotBlock:
    return _SlotBlock(n, model)


class _Chain:
    """T copies of :class:`_SlotBlock`, block t's Lp being block t-1's L (block 0's the fixed L0),
    assembled as one Clarabel problem. Its data come from the block's recorded affine map applied
    to every slot's parameters at once, into a sparsity pattern fixed per T: memory and time linear
    in T. Same interface as :class:`~aisle.solvers.CompiledConic` for :func:`aisle.solvers.solve`:
    :meth:`set` takes every parameter with a leading slot axis (T, ...)."""

    def __init__(self, t_slots: int, n: int, model: str):
        import clarabel

        self._clarabel = clarabel
        dm = _slot_block(n, model).compiled.data_map()
        self.dm, self.T = dm, t_slots
        T = t_slots
        n_cols = dm["mq"].shape[0]
        m_rows = dm["mb"].shape[0]
        lp_c, _, _ = dm["var_cols"]["Lp"]
        l_c, _, _ = dm["var_cols"]["L"]
        lp = np.zeros(n_cols, bool)
        lp[lp_c:lp_c + 3] = True
        free = np.flatnonzero(~lp)
        nf = free.size
        local = np.full(n_cols, -1)
        local[free] = np.arange(nf)
        colmap = np.empty((T, n_cols), dtype=np.int64)          # block column -> global column (-1: L0)
        colmap[:, free] = np.arange(T)[:, None] * nf + local[free][None, :]
        colmap[0, lp] = -1
        colmap[1:, lp] = (np.arange(T - 1)[:, None] * nf + local[l_c:l_c + 3][None, :])
        self.colmap, self.lp_cols, self.n_global = colmap, np.flatnonzero(lp), T * nf
        self.l_global = colmap[:, l_c:l_c + 3]                    # (T, 3)

        def pattern(mat, rows_offset):
            coo = mat.tocoo()
            # entries in the CSC order the recorded map uses
            order = np.lexsort((coo.row, coo.col))
            r, c = coo.row[order], coo.col[order]
            k = np.arange(r.size)
            rows = (np.arange(T)[:, None] * rows_offset + r[None, :]).ravel() if rows_offset else None
            cols = colmap[:, c].ravel()
            kk = np.tile(k, T)
            tt = np.repeat(np.arange(T), r.size)
            return r, c, rows, cols, kk, tt

        ar, ac, rows, cols, kk, tt = pattern(dm["a_pattern"], m_rows)
        keep = cols >= 0
        self.a_lp = np.isin(ac, self.lp_cols)                     # block-0 entries moved to b
        order = np.lexsort((rows[keep], cols[keep]))
        self.a_k, self.a_t = kk[keep][order], tt[keep][order]
        a_rows, a_cols = rows[keep][order], cols[keep][order]
        self.a_indices = a_rows.astype(np.int64)
        self.a_indptr = np.concatenate([[0], np.cumsum(np.bincount(a_cols, minlength=self.n_global))])
        self.a_block_rc = (ar, ac)
        pr, pc = dm["p_pattern"].tocoo().row, dm["p_pattern"].tocoo().col
        if np.isin(pr, self.lp_cols).any() or np.isin(pc, self.lp_cols).any():
            raise RuntimeError("the slot block's objective depends on the last position")
        pcoo = dm["p_pattern"].tocoo()
        porder = np.lexsort((pcoo.row, pcoo.col))
        pr, pc = pcoo.row[porder], pcoo.col[porder]
        prow = colmap[:, pr].ravel()
        pcol = colmap[:, pc].ravel()
        pk, pt = np.tile(np.arange(pr.size), T), np.repeat(np.arange(T), pr.size)
        order = np.lexsort((prow, pcol))
        self.p_k, self.p_t = pk[order], pt[order]
        self.p_indices = prow[order].astype(np.int64)
        self.p_indptr = np.concatenate([[0], np.cumsum(np.bincount(pcol[order], minlength=self.n_global))])
        self.cones = list(dm["cones"]) * T
        self.theta = np.zeros((dm["n_theta"], T))
        self.theta[dm["const_col"]] = 1.0
        self.L0 = np.zeros(3)
        self.values: dict[str, np.ndarray] = {}
        self.solve_time_s = 0.0

    def set(self, **values) -> None:
        """Parameters of every slot: ``name=array of shape (T, *shape)`` (or scalars, for all)."""
        for name, value in values.items():
            if name == "L0":
                self.L0 = np.asarray(value, float).reshape(3)
                continue
            c, size = self.dm["cols"][name]
            v = np.asarray(value, float)
            if v.ndim == 0:
                v = np.full((self.T,), float(v))
            if v.shape[0] != self.T or int(np.prod(v.shape[1:])) != size:
                raise ValueError(f"parameter {name!r}: shape {v.shape} for T = {self.T} and size {size}")
            axes = tuple(range(v.ndim - 1, 0, -1)) + (0,)          # Fortran order of each slot's value
            self.theta[c:c + size] = np.transpose(v, axes).reshape(size, self.T)

    def run(self) -> str:
        import scipy.sparse as sp

        dm, T = self.dm, self.T
        a_vals = dm["ma"] @ self.theta                            # (nnz_A of a block, T)
        b = dm["mb"] @ self.theta                                  # (rows, T)
        q_blk = dm["mq"] @ self.theta                              # (cols, T)
        p_vals = dm["mp"] @ self.theta
        ar, ac = self.a_block_rc
        lp_entries = np.flatnonzero(self.a_lp)                      # block 0: Lp = L0, to the right side
        b0 = b[:, 0].copy()
        np.subtract.at(b0, ar[lp_entries], a_vals[lp_entries, 0] * self.L0[ac[lp_entries] - self.lp_cols[0]])
        b[:, 0] = b0
        q = np.zeros(self.n_global)
        free_cols = self.colmap >= 0
        np.add.at(q, self.colmap[free_cols], q_blk.T[free_cols])
        A = sp.csc_matrix((a_vals[self.a_k, self.a_t], self.a_indices, self.a_indptr),
                          shape=(b.size, self.n_global))
        Pm = sp.csc_matrix((p_vals[self.p_k, self.p_t], self.p_indices, self.p_indptr),
                           shape=(self.n_global, self.n_global))
        solver = self._clarabel.DefaultSolver(Pm, q, A, b.T.ravel(), self.cones, dm["settings"])
        t0 = time.perf_counter()
        sol = solver.solve()
        self.solve_time_s = time.perf_counter() - t0
        status = clarabel_status(sol)
        if status != cp.OPTIMAL:
            return status
        x = np.asarray(sol.x, float)
        self.values = {"L": x[self.l_global]}
        self.objective = -float(sol.obj_val)      # the blocks' objective has no constant: max f = -min(-f)
        return cp.OPTIMAL

    def solve_with_cvxpy(self, rebuild: bool = False) -> str:    # for solvers.PATH modes other than fast
        return self.run()


@lru_cache(maxsize=4)
def _chain(t_slots: int, n: int, model: str) -> _Chain:
    return _Chain(t_slots, n, model)


def _position_step(scenario: Scenario, plan: Plan, stats: SolveStats, max_iter: int, tol: float,
                   chained: bool = True) -> Plan:
    """SCA on all positions at fixed associations, orders and powers; returns the improved plan.

    ``chained=False`` solves the same restriction built whole by cvxpy (the tests' reference)."""
    T, n = plan.assoc.shape
    model = scenario.energy_model
    ell, tau = LENGTH_SCALE_M, scenario.slot_s
    snr = scenario.p_max_w / scenario.noise_w
    p_ref = scenario.p0_w + scenario.pi_w
    q = plan.powers_w / scenario.p_max_w
    active = q >= _ACTIVE_Q
    interf = _later(q, plan.order)
    coef = gain_coefficients(scenario, plan.assoc)
    cc = _chain(T, n, model) if chained else _plan_problem(T, n, model).problem
    users = scenario.users_xyz / ell
    irs = scenario.irs_xyz[plan.assoc] / ell                                   # (T, N, 3)
    if chained:
        cc.set(L0=plan.positions[0] / ell, users=np.broadcast_to(users, (T, n, 3)), irs=irs,
               step=scenario.max_step_m * (1 - _C4_MARGIN) / ell, zmin=scenario.z_min_m / ell,
               zmax=scenario.z_max_m / ell, tau_l=tau / ell, interf=interf)
    else:
        cc.set(L0=plan.positions[:1] / ell, step=scenario.max_step_m * (1 - _C4_MARGIN) / ell,
               zmin=scenario.z_min_m / ell, zmax=scenario.z_max_m / ell, tau_l=tau / ell, interf=interf)
        for i in range(n):
            cc.set(**{f"user{i}": users[i][None], f"irs{i}": irs[:, i]})
    c_quad = 3 * scenario.p0_w / scenario.u_tip_mps ** 2 / p_ref
    c_cube = 0.5 * scenario.d0 * scenario.rho_kgpm3 * scenario.solidity * scenario.rotor_area_m2 / p_ref
    c_ind = scenario.pi_w * (scenario.v0_mps if model == "paper" else 1.0) / p_ref
    if model == "paper":
        cc.set(vmin=scenario.v_min_mps)
    cur = plan.copy()
    ev = evaluate(scenario, cur.positions, cur.assoc, cur.order, cur.powers_w)
    cur.total_ee = float(ev["ee"].sum())
    for _ in range(max_iter):
        pos = cur.positions
        d_ug, d_ur = link_distances(scenario, pos[1:], cur.assoc)
        g0, dg, dr = _gain_tangent(coef, d_ug, d_ur, snr)
        h0 = interf + 1.0 / g0
        slope = np.where(active, q / (h0 * (h0 + q)), 0.0)
        c0 = np.sum(np.where(active, np.log1p(q / h0) + slope * h0, 0.0), axis=1)
        kB = np.where(active, g0 - dg * d_ug / ell - dr * d_ur / ell, 1.0)
        fG, fR = np.where(active, np.minimum(dg, 0.0), 0.0), np.where(active, np.minimum(dr, 0.0), 0.0)
        r_nats = ev["sum_rate"] * LN2
        p_norm = (ev["flight_power_w"] + ev["transmit_power_w"]) / p_ref
        y = np.sqrt(r_nats) / p_norm
        vel = np.diff(pos, axis=0)[:, :2] / tau
        v0sq = np.sum(vel ** 2, axis=1)
        cc.set(kB=kB, fG=fG, fR=fR, slope=slope, c0=np.maximum(c0, 0.0), y2=2 * y, cq=y ** 2 * c_quad,
               cc=y ** 2 * c_cube, ci=y ** 2 * c_ind)
        if model == "paper":
            cc.set(v0=2 * vel, v0sq=v0sq)
        else:
            r = v0sq / (2 * scenario.v0_mps ** 2)
            y0 = np.sqrt(1.0 / (np.sqrt(1 + r * r) + r))
            cc.set(two_y0=2 * y0, y0sq=y0 ** 2, vlin=2 * vel / scenario.v0_mps ** 2, vsq=v0sq / scenario.v0_mps ** 2)
        sol = solve(cc, stats)
        if sol is None:
            break
        new_pos = np.vstack([pos[:1], sol["L"] * ell])
        new_pos[1:, 2] = np.clip(new_pos[1:, 2], scenario.z_min_m, scenario.z_max_m)
        if np.linalg.norm(np.diff(new_pos, axis=0), axis=1).max() > scenario.max_step_m:
            stats.reject("c4_roundoff")                  # the solver's tolerance broke C4: keep the last plan
            break
        new_ev = evaluate(scenario, new_pos, cur.assoc, cur.order, cur.powers_w)
        total = float(new_ev["ee"].sum())
        if not total >= cur.total_ee:
            stats.reject("no_ascent")
            break
        gain = total - cur.total_ee
        cur.positions, cur.total_ee, ev = new_pos, total, new_ev
        cur.history.append(total)
        if gain <= tol * total:
            break
    return cur


# ------------------------------------------------------------------------------------------
# (b) per slot: the best association, order and powers at fixed positions
# ------------------------------------------------------------------------------------------
def _association_step(scenario: Scenario, plan: Plan, stats: SolveStats) -> Plan:
    """Each slot's best (association, order, powers) by sum rate at its position (P3, penalty SCA)."""
    assocs = all_associations(scenario)
    pos = plan.positions[1:]
    T = pos.shape[0]
    gains_all = composite_gain(scenario, pos[:, None, :], assocs[None, :, :])        # (T, K, N)
    bound = np.log2(1.0 + gains_all.max(axis=2) * scenario.p_max_w / scenario.noise_w)
    cur_rates = rates(composite_gain(scenario, pos, plan.assoc), plan.powers_w, plan.order, scenario.noise_w)
    out = plan.copy()
    for t in range(T):
        best_sr = float(cur_rates[t].sum())
        for k in np.argsort(-bound[t], kind="stable"):
            if bound[t, k] <= best_sr:
                break                                     # no power split of this or any later one can win
            same = np.array_equal(assocs[k], plan.assoc[t])
            p3 = solve_p3(scenario, gains_all[t, k], "penalty_sca",
                          init=(plan.order[t], plan.powers_w[t]) if same else None,
                          zetas=ZETAS[-1:] if same else ZETAS)
            stats.merge(p3.stats)
            if p3.sum_rate > best_sr:
                best_sr = p3.sum_rate
                out.assoc[t], out.order[t], out.powers_w[t] = assocs[k], p3.order, p3.powers_w
    out.total_ee = float(evaluate(scenario, out.positions, out.assoc, out.order, out.powers_w)["ee"].sum())
    if out.total_ee >= plan.total_ee:
        out.history.append(out.total_ee)
        return out
    return plan


def improve(scenario: Scenario, plan: Plan, stats: SolveStats, rounds: int = 8, max_iter: int = 40,
            tol: float = 1e-4) -> Plan:
    """Alternate (b) and (a) from ``plan`` until a round gains less than ``tol`` (relative)."""
    cur = plan.copy()
    cur.total_ee = float(evaluate(scenario, cur.positions, cur.assoc, cur.order, cur.powers_w)["ee"].sum())
    cur.history = [cur.total_ee]
    for _ in range(rounds):
        before = cur.total_ee
        cur = _association_step(scenario, cur, stats)
        cur = _position_step(scenario, cur, stats, max_iter, tol * 0.1)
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
            h_max = math.sqrt(step ** 2 - dz ** 2) * (1 - 1e-9)
            if dist - radius_m > h_max:                          # still far: straight at the circle
                nxt = np.r_[p[:2] - rel / dist * h_max, p[2] + dz]
            else:                                                 # join the circle ~v* tau ahead
                base = math.atan2(rel[1], rel[0])
                cands = base + np.linspace(-math.pi, math.pi, 721)
                pts = centre + radius_m * np.column_stack([np.cos(cands), np.sin(cands)])
                hor = np.linalg.norm(pts - p[:2], axis=1)
                ok = (hor <= h_max) & (hor >= scenario.v_min_mps * tau)
                k = int(np.argmin(np.where(ok, np.abs(hor - v_star * tau), np.inf)))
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


def _initial_allocation(scenario: Scenario, positions: np.ndarray, stats: SolveStats) -> Plan:
    """Associations, orders and powers for given positions: (b) from nothing."""
    T, n = scenario.slots, scenario.n_users
    first = all_associations(scenario)[0]
    assoc = np.tile(first, (T, 1))
    gains = composite_gain(scenario, positions[1:], assoc)
    order = order_by_gain(gains)
    powers = np.full((T, n), scenario.p_max_w / n)
    plan = Plan(np.asarray(positions, float), assoc, order, powers)
    plan.total_ee = float(evaluate(scenario, plan.positions, assoc, order, powers)["ee"].sum())
    return _association_step(scenario, plan, stats)


def plan_trajectory(scenario: Scenario, greedy: Episode | None = None, radius_m: float = 32.0,
                    explore_iter: int = 12, rounds: int = 8, max_iter: int = 40, tol: float = 1e-4,
                    progress: bool = False) -> tuple[Plan, dict]:
    """The best trajectory found from every start.

    Every start gets one round (association step, then at most ``explore_iter`` position steps);
    the best of them then alternates to convergence (``rounds`` rounds of at most ``max_iter``
    position steps, until a round gains less than ``tol``). The result is at least as good as every
    start.

    Parameters
    ----------
    scenario : Scenario
    greedy : Episode, optional
        The greedy run (the upper bound) to start from; without it only the circle starts are used.
    radius_m : float
        Radius of the circle starts (m).
    explore_iter, rounds, max_iter, tol :
        See above.

    Returns
    -------
    plan : Plan
    info : dict
        ``starts``: name -> [total EE of the start, after its first round]; ``best_start``;
        ``stats``: SolveStats of every subproblem; ``wall_s``.
    """
    from tqdm.auto import tqdm

    t0 = time.perf_counter()
    stats = SolveStats()
    starts: list[tuple[str, Plan]] = []
    if greedy is not None:
        g = Plan(greedy.positions.copy(), greedy.assoc.copy(), greedy.order.copy(), greedy.powers_w.copy())
        starts.append(("greedy", g))
    for i in range(scenario.n_users):
        starts.append((f"circle_user{i}", _initial_allocation(scenario, circle_start(scenario, i, radius_m), stats)))
    results, best, best_name = {}, None, None
    bar = tqdm(total=len(starts) + 1, desc="plan", unit="step", disable=not progress, leave=False)
    for name, start in starts:
        start_ee = float(evaluate(scenario, start.positions, start.assoc, start.order, start.powers_w)["ee"].sum())
        explored = improve(scenario, start, stats, rounds=1, max_iter=explore_iter, tol=tol)
        results[name] = [start_ee, explored.total_ee]
        if best is None or explored.total_ee > best.total_ee:
            best, best_name = explored, name
        bar.update(1)
    final = improve(scenario, best, stats, rounds=rounds, max_iter=max_iter, tol=tol)
    final.history = best.history[:-1] + final.history
    bar.update(1)
    bar.close()
    return final, {"starts": results, "best_start": best_name, "stats": stats, "wall_s": time.perf_counter() - t0}
