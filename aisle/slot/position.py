"""P2: the UAV's position for one slot (eqs. 19-32), its convex restriction, and a dense-search oracle.

From L[t], with the association, powers and order fixed, choose the slot's position L within
C4-C6 to maximise the slot's EE, sum_i R_i(L) / (P_M + P_Y(v)), v = (L - L[t])_xy / tau.

Dinkelbach (eqs. 20-23) around SCA (eqs. 24-32), as the paper's Algorithm 2 does it: after each
convex step varpi is updated to the EE of the new point. Each step solves a true convex
restriction (docs/model.md, P2), so the EE never decreases:

- G_i >= ||L - L_i||, R_i >= ||L - L_s(i)|| (C12-C13, convex as they stand);
- the gain a/G^xi + b/R^2 + d/(G^(xi/2) R) is convex in (G, R); its tangent plane B_i is a global
  lower bound, and H_i >= I_i + 1/B_i is convex (SNR units);
- log(1 + q_i/H_i) is convex in H_i; its tangent (eq. 27) is a global lower bound;
- paper model: V <= ||v|| through V^2 <= ||v0||^2 + 2 v0^T (v - v0) (eqs. 30-32), V >= V_min;
  exact model: induced power Pi y with 1/y^2 <= y^2 + ||v||^2/v0^2, its right side linearised.

One builder, :func:`restriction`, writes this restriction for one slot, with the previous position
a Parameter (the per-slot P2 here) or a Variable (a block that :class:`aisle.solvers.chain.Chain`
chains over T slots for the trajectory-level planner), and with either objective: Dinkelbach's
(rates minus varpi times the flight power) or the quadratic transform's for a sum of ratios
(:mod:`aisle.planning`). :func:`tangent_values` and :func:`speed_values` compute the restriction's
expansion data, vectorised over slots, for both. Every number is a Parameter (lengths in units of
100 m, gains in SNR at full power, power in units of P0 + Pi); each problem is compiled once per
(N, energy model) and re-solved by Clarabel. By default (``solver_mode="fast"``) :func:`solve_p2`
runs the same algorithm compiled to machine code instead (:mod:`aisle.slot.kernels`, each step by
a barrier method); the cvxpy problem stays its reference.
"""

from __future__ import annotations

import dataclasses
import math
from functools import cache, lru_cache

import cvxpy as cp
import numpy as np

from ..config import Scenario
from ..model.channel import GainCoefficients, composite_gain, gain_coefficients, gain_tangent, link_distances
from ..model.decide import DOWN, STEP_RTOL, TIE_RTOL, UP, argmax_tied, step_outcome
from ..model.energy import flight_power, min_power_speed, transmit_power
from ..model.noma import LN2, later_power, rates
from ..solvers.compiled import CachedProblem, CompiledConic, SolveStats, default_mode, solve

__all__ = [
    "P2Result",
    "solve_p2",
    "slot_ee",
    "dense_search",
    "LENGTH_SCALE_M",
    "restriction",
    "position_problem",
    "chain_block",
    "whole_trajectory_problem",
    "tangent_values",
    "speed_values",
    "rotor_weights",
]

#: Lengths inside the solver are in units of this (m).
LENGTH_SCALE_M = 100.0


@dataclasses.dataclass
class P2Result:
    """Outcome of :func:`solve_p2`.

    Attributes
    ----------
    position : ndarray, shape (3,)
        The slot's UAV position L (m).
    velocity_xy : ndarray, shape (2,)
        (L - L[t])_xy / tau (m/s).
    ee : float
        Slot EE at ``position`` (bit/J/Hz).
    sum_rate : float
        bit/s/Hz.
    flight_power_w : float
        P_Y (W).
    history : list of float
        EE of the starting point and after each accepted step (bit/J/Hz), non-decreasing.
    stats : SolveStats
    """

    position: np.ndarray
    velocity_xy: np.ndarray
    ee: float
    sum_rate: float
    flight_power_w: float
    history: list
    stats: SolveStats


def slot_ee(
    scenario: Scenario,
    uav_xyz: np.ndarray,
    positions: np.ndarray,
    assoc: np.ndarray,
    powers_w: np.ndarray,
    order: np.ndarray,
    coef: GainCoefficients | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """True slot EE at candidate positions, batched (eqs. 12, 13, 15, 16).

    Parameters
    ----------
    uav_xyz : ndarray, shape (3,)
        L[t], where the slot starts.
    positions : ndarray, shape (..., 3)
        Candidate slot positions L.
    assoc, powers_w, order : ndarray, shape (N,)
    coef : GainCoefficients, optional
        :func:`aisle.model.channel.gain_coefficients` of ``assoc``, if already at hand.

    Returns
    -------
    ee, sum_rate, flight_power_w : ndarray, shape (...)
    """
    positions = np.asarray(positions, float)
    gains = composite_gain(scenario, positions, assoc, coef)
    sr = rates(gains, powers_w, order, scenario.noise_w).sum(axis=-1)
    vel = (positions[..., :2] - np.asarray(uav_xyz, float)[:2]) / scenario.slot_s
    p_fly = flight_power(scenario, vel)
    return sr / (p_fly + transmit_power(scenario, powers_w)), sr, p_fly


# ------------------------------------------------------------------------------------------
# the convex restriction, one builder
# ------------------------------------------------------------------------------------------
def restriction(n: int, model: str, objective: str, prev: cp.Expression | None = None, name: str = ""):
    """One slot's convex restriction of P2 as cvxpy objects, every number a Parameter.

    Parameters
    ----------
    n : int
        N, the number of users.
    model : {"paper", "exact"}
        The energy model (its speed slack, eqs. 30-32, or Zeng's).
    objective : {"dinkelbach", "quadratic"}
        ``dinkelbach``: maximise sum_i tangent-rate_i(H_i) - (flight power bound), the rates'
        tangents written ``-slope @ H`` (constant parts left out) and the flight-power terms weighted
        ``w_quad``, ``w_cube``, ``w_ind`` (varpi times each coefficient). ``quadratic``: maximise
        ``y2 s - (flight power bound)`` with ``s^2 <= c0 - slope @ H`` (the quadratic transform of
        one ratio of a sum; the weights are y^2 times each coefficient).
    prev : cvxpy Variable of shape (3,), optional
        The previous position as a variable (a chained block); default a Parameter ``Lp``.
    name : str
        Suffix of every Variable and Parameter name (to stack copies in one cvxpy problem).

    Returns
    -------
    objective : cvxpy Expression (to maximise)
    constraints : list
    variables : dict of name -> Variable (``L``, and ``Lp`` when ``prev`` is given)
    """
    par = lambda shape, pname, **kw: cp.Parameter(shape, name=pname + name, **kw)  # noqa: E731
    L = cp.Variable(3, name="L" + name)
    Lp = par(3, "Lp") if prev is None else prev
    v = cp.Variable(2, name="v" + name)  # m/s
    G, R, H = (cp.Variable(n, name=k + name) for k in ("G", "R", "H"))
    s = cp.Variable(1, name="s" + name) if objective == "quadratic" else None
    users, irs = par((n, 3), "users"), par((n, 3), "irs")  # each user's IRS
    step, tau_l = par((), "step", nonneg=True), par((), "tau_l", nonneg=True)  # tau / length scale
    zmin, zmax = par((), "zmin"), par((), "zmax")
    kB, fG, fR = par(n, "kB"), par(n, "fG", nonpos=True), par(n, "fR", nonpos=True)  # tangent plane of the gain
    interf, slope = par(n, "interf", nonneg=True), par(n, "slope", nonneg=True)  # -d(rate)/dH at H0, nats
    w_quad, w_cube = par((), "w_quad", nonneg=True), par((), "w_cube", nonneg=True)
    w_ind = par((), "w_ind", nonneg=True)  # x Pi v0 (paper) or x Pi (exact)
    cons = [
        tau_l * v == L[:2] - Lp[:2],
        cp.norm(L - Lp) <= step,  # C4
        L[2] >= zmin,
        L[2] <= zmax,  # C6
        cp.norm(L[None, :] - users, axis=1) <= G,  # C12
        cp.norm(L[None, :] - irs, axis=1) <= R,  # C13
        H >= interf + cp.inv_pos(kB + cp.multiply(fG, G) + cp.multiply(fR, R)),
    ]  # C16, H's definition
    if objective == "quadratic":
        c0, y2 = par((), "c0"), par((), "y2", nonneg=True)
        cons += [s >= 0, cp.square(s) <= c0 - slope @ H]
    if model == "paper":
        V = cp.Variable(name="V" + name)
        vmin, v0, v0sq = (
            par((), "vmin", nonneg=True),
            par(2, "v0"),
            par((), "v0sq", nonneg=True),
        )  # v0: 2 v at the point
        cons += [V >= vmin, cp.square(V) <= v0 @ v - v0sq]  # C18
        induced = w_ind * cp.inv_pos(V)
    else:
        y = cp.Variable(name="y" + name)
        two_y0, y0sq = par((), "two_y0", nonneg=True), par((), "y0sq", nonneg=True)
        vlin, vsq = par(2, "vlin"), par((), "vsq", nonneg=True)  # 2 v0 / v_h^2, ||v0||^2 / v_h^2
        cons += [y >= 0, cp.power(y, -2) <= two_y0 * y - y0sq + vlin @ v - vsq]
        induced = w_ind * y
    if objective == "dinkelbach":
        obj = -slope @ H - w_quad * cp.sum_squares(v) - w_cube * cp.power(cp.norm(v), 3) - induced
    elif objective == "quadratic":
        speed = cp.norm(v)
        obj = y2 * cp.sum(s) - (w_quad * cp.square(speed) + w_cube * cp.power(speed, 3) + induced)
    else:
        raise ValueError(f"objective: must be 'dinkelbach' or 'quadratic' (got {objective!r})")
    variables = {"L": L} if prev is None else {"L": L, "Lp": prev}
    return obj, cons, variables


@cache
def position_problem(n: int, model: str) -> CompiledConic:
    """The per-slot P2 restriction (Dinkelbach's objective, the previous position a Parameter),
    compiled once per (N, energy model)."""
    obj, cons, variables = restriction(n, model, "dinkelbach")
    return CompiledConic(cp.Problem(cp.Maximize(obj), cons), variables)


@cache
def chain_block(n: int, model: str) -> CompiledConic:
    """One slot of the whole-trajectory restriction (the quadratic transform's objective, the
    previous position a Variable ``Lp``), compiled once: the block :class:`aisle.solvers.chain.Chain`
    chains over T slots."""
    obj, cons, variables = restriction(n, model, "quadratic", prev=cp.Variable(3, name="Lp"))
    block = CompiledConic(cp.Problem(cp.Maximize(obj), cons), variables)
    rng = np.random.default_rng(0)  # any valid values: the map is affine
    for pname, p in block.params.items():
        val = rng.uniform(0.5, 1.5, p.shape)
        block.set(**{pname: -val if p.attributes.get("nonpos") else val})
    return block


@lru_cache(maxsize=4)
def whole_trajectory_problem(t_slots: int, n: int, model: str) -> CachedProblem:
    """The same whole-trajectory restriction built by cvxpy at once from T copies of
    :func:`restriction` (the tests' reference for the chain; its canonicalisation needs memory
    quadratic in T). Parameters are named ``<name>_<t>``; ``Lp_0`` is the fixed start."""
    objective, constraints, positions = 0, [], []
    prev = None
    for t in range(t_slots):
        obj, cons, variables = restriction(n, model, "quadratic", prev=prev, name=f"_{t}")
        objective, constraints = objective + obj, constraints + cons
        prev = variables["L"]
        positions.append(prev)
    return CachedProblem(
        cp.Problem(cp.Maximize(objective), constraints), {f"L_{t}": L for t, L in enumerate(positions)}
    )


# ------------------------------------------------------------------------------------------
# the restriction's data at an expansion point, vectorised over slots
# ------------------------------------------------------------------------------------------
def rotor_weights(scenario: Scenario) -> tuple[float, float, float, float]:
    """The flight-power coefficients of the restriction, in units of P_ref = P0 + Pi: (c_quad,
    c_cube, c_ind, P_ref) with P_Y = P_ref (c_quad ||v||^2 + c_cube ||v||^3 + c_ind / V) + P0
    under the paper model (c_ind y instead of c_ind / V under the exact one)."""
    p_ref = scenario.p0_w + scenario.pi_w
    c_quad = 3 * scenario.p0_w / scenario.u_tip_mps**2 / p_ref
    c_cube = 0.5 * scenario.d0 * scenario.rho_kgpm3 * scenario.solidity * scenario.rotor_area_m2 / p_ref
    c_ind = scenario.pi_w * (scenario.v0_mps if scenario.energy_model == "paper" else 1.0) / p_ref
    return c_quad, c_cube, c_ind, p_ref


def tangent_values(
    scenario: Scenario,
    coef: GainCoefficients,
    positions: np.ndarray,
    *,
    assoc: np.ndarray,
    interf: np.ndarray,
    q: np.ndarray,
    active: np.ndarray | None = None,
) -> dict:
    """The gain's tangent plane and each rate's tangent in H at ``positions`` (eqs. 24-28).

    Parameters
    ----------
    scenario : Scenario
    coef : GainCoefficients
        Of ``assoc``, shape (..., N).
    positions : ndarray, shape (..., 3)
        The expansion points (m).
    assoc : int ndarray, shape (..., N)
    interf, q : ndarray, shape (..., N)
        Each user's interference and own power share (fractions of p_max).
    active : bool ndarray, shape (..., N), optional
        Users whose rate enters the step; the others get a neutral constraint (kB = 1, fG = fR = 0)
        and no rate term. None: every user.

    Returns
    -------
    dict
        ``kB``, ``fG``, ``fR``, ``slope``: the restriction's Parameters; ``h0``: H at the point;
        ``c0``: the rates' tangent constants summed over users (nats, for the quadratic transform).
    """
    ell = LENGTH_SCALE_M
    d_ug, d_ur = link_distances(scenario, positions, assoc)
    snr = scenario.p_max_w / scenario.noise_w
    g0, dg, dr = gain_tangent(coef, d_ug, d_ur)
    g0, dg, dr = g0 * snr, dg * snr * ell, dr * snr * ell  # SNR units, per length unit
    h0 = interf + 1.0 / g0
    slope = q / (h0 * (h0 + q))
    kB, fG, fR = g0 - dg * d_ug / ell - dr * d_ur / ell, np.minimum(dg, 0.0), np.minimum(dr, 0.0)
    terms = np.log1p(q / h0) + slope * h0
    if active is not None:
        slope, terms = np.where(active, slope, 0.0), np.where(active, terms, 0.0)
        kB, fG, fR = np.where(active, kB, 1.0), np.where(active, fG, 0.0), np.where(active, fR, 0.0)
    c0 = terms.sum(axis=-1)
    return {"kB": kB, "fG": fG, "fR": fR, "slope": slope, "h0": h0, "c0": c0}


def speed_values(scenario: Scenario, velocity_xy: np.ndarray) -> dict:
    """The speed slack's expansion at horizontal velocities (..., 2) (m/s): ``v0``, ``v0sq``
    (eqs. 30-32, paper model) or ``two_y0``, ``y0sq``, ``vlin``, ``vsq`` (Zeng's slack, exact model)."""
    vel = np.asarray(velocity_xy, float)
    v0sq = float(vel @ vel) if vel.ndim == 1 else np.sum(vel**2, axis=-1)
    if scenario.energy_model == "paper":
        return {"v0": 2 * vel, "v0sq": v0sq}
    vh2 = scenario.v0_mps**2
    r = v0sq / (2 * vh2)
    y0 = np.sqrt(1.0 / (np.sqrt(1 + r * r) + r))
    return {"two_y0": 2 * y0, "y0sq": y0**2, "vlin": 2 * vel / vh2, "vsq": v0sq / vh2}


# ------------------------------------------------------------------------------------------
# P2 for one slot
# ------------------------------------------------------------------------------------------
def _initial_points(scenario, uav, prev_velocity):
    """Candidate starting points: the last slot's velocity continued, and 16 headings at the
    power-minimising speed with the altitude kept, raised or lowered as far as C4 allows."""
    model = scenario.energy_model
    v_star = min_power_speed(scenario, model)
    tau, step = scenario.slot_s, scenario.max_step_m
    v_lo = scenario.v_min_mps if model == "paper" else 0.0
    heads = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    rho = min(v_star * tau, step)
    dz = math.sqrt(max(step**2 - rho**2, 0.0)) * (1 - 1e-9)
    ring = np.column_stack([uav[0] + rho * np.cos(heads), uav[1] + rho * np.sin(heads)])  # (16, 2)
    cands = np.concatenate([np.column_stack([ring, np.full(16, uav[2] + d)]) for d in (-dz, 0.0, dz)])
    pv = np.zeros(2) if prev_velocity is None else np.asarray(prev_velocity, float)
    speed = float(np.hypot(pv[0], pv[1]))
    if speed > 0:
        pv = pv * min(max(speed, v_lo), scenario.v_max_mps) / speed
        cands = np.vstack([np.r_[uav[:2] + tau * pv, uav[2]], cands])
    cands[:, 2] = np.clip(cands[:, 2], scenario.z_min_m, scenario.z_max_m)
    return cands


def _project(scenario, uav, L):
    """Remove solver round-off: clip the altitude, shorten the move to tau V_max."""
    L = L.copy()
    L[2] = min(max(L[2], scenario.z_min_m), scenario.z_max_m)
    move = L - uav
    dist = float(np.linalg.norm(move))
    if dist > scenario.max_step_m:
        L = uav + move * (scenario.max_step_m / dist)
    return L


def solve_p2(
    scenario: Scenario,
    uav_xyz: np.ndarray,
    prev_velocity: np.ndarray | None,
    assoc: np.ndarray,
    powers_w: np.ndarray,
    order: np.ndarray,
    max_iter: int = 30,
    tol: float = 1e-4,
    warm_xyz: np.ndarray | None = None,
    coef: GainCoefficients | None = None,
    solver_mode: str | None = None,
) -> P2Result:
    """Solve P2 for one slot.

    Parameters
    ----------
    scenario : Scenario
    uav_xyz : ndarray, shape (3,)
        L[t] (m).
    prev_velocity : ndarray, shape (2,), or None
        The last slot's horizontal velocity (m/s): a starting candidate.
    assoc, powers_w, order : ndarray, shape (N,)
        Fixed association, powers (W) and decoding order.
    max_iter : int
        Convex steps at most.
    tol : float
        Stop when a step gains less than ``tol`` relative EE.
    warm_xyz : ndarray, shape (3,), optional
        A feasible slot position to add to the starting candidates (e.g. the last round's), so
        the result is at least as good as it.
    coef : GainCoefficients, optional
        :func:`aisle.model.channel.gain_coefficients` of ``assoc``, if already at hand.
    solver_mode : {"fast", "compiled", "cvxpy", "rebuild"}, optional
        How each convex step is solved: ``fast`` (the default) runs the whole of P2 compiled to
        machine code, each step by a barrier method (:mod:`aisle.slot.kernels`); the others build
        each step as the DPP problem :func:`restriction` and solve it by Clarabel
        (:func:`aisle.solvers.compiled.solve`: ``compiled`` through the recorded data map,
        ``cvxpy`` and ``rebuild`` through cvxpy, the reference).

    Returns
    -------
    P2Result
    """
    mode = default_mode() if solver_mode is None else solver_mode
    if mode == "fast":
        return _solve_p2_kernel(scenario, uav_xyz, prev_velocity, assoc, powers_w, order, max_iter, tol, warm_xyz, coef)
    uav = np.asarray(uav_xyz, dtype=float)
    assoc = np.asarray(assoc)
    powers = np.asarray(powers_w, dtype=float)
    order = np.asarray(order)
    stats = SolveStats()
    coef = gain_coefficients(scenario, assoc) if coef is None else coef
    cands = _initial_points(scenario, uav, prev_velocity)
    if warm_xyz is not None:
        cands = np.vstack([np.asarray(warm_xyz, dtype=float)[None, :], cands])
    ee_c, _, _ = slot_ee(scenario, uav, cands, assoc, powers, order, coef)
    L = cands[argmax_tied(ee_c, TIE_RTOL)]
    ee, sr, pf = (float(x) for x in slot_ee(scenario, uav, L, assoc, powers, order, coef))
    history = [ee]

    problem = position_problem(scenario.n_users, scenario.energy_model)
    ell = LENGTH_SCALE_M
    q = powers / scenario.p_max_w
    interf = later_power(q, order)
    c_quad, c_cube, c_ind, p_ref = rotor_weights(scenario)
    problem.set(
        Lp=uav / ell,
        users=scenario.users_xyz / ell,
        irs=scenario.irs_xyz[assoc] / ell,
        step=scenario.max_step_m / ell,
        zmin=scenario.z_min_m / ell,
        zmax=scenario.z_max_m / ell,
        tau_l=scenario.slot_s / ell,
        interf=interf,
    )
    if scenario.energy_model == "paper":
        problem.set(vmin=scenario.v_min_mps)
    for _ in range(max_iter):
        varpi = ee * LN2 * p_ref  # nats per unit of P_ref
        tv = tangent_values(scenario, coef, L, assoc=assoc, interf=interf, q=q)
        problem.set(
            kB=tv["kB"],
            fG=tv["fG"],
            fR=tv["fR"],
            slope=tv["slope"],
            w_quad=varpi * c_quad,
            w_cube=varpi * c_cube,
            w_ind=varpi * c_ind,
            **speed_values(scenario, (L[:2] - uav[:2]) / scenario.slot_s),
        )
        sol = solve(problem, stats, mode)
        if sol is None:
            break
        L_new = _project(scenario, uav, sol["L"] * ell)
        ee_new, sr_new, pf_new = (float(x) for x in slot_ee(scenario, uav, L_new, assoc, powers, order, coef))
        outcome = step_outcome(ee_new, ee, STEP_RTOL)
        if outcome != UP:
            if outcome == DOWN:
                stats.reject("no_ascent")  # round-off pushed the true EE down: keep the last point
            break  # settled: no gain beyond round-off
        gain = ee_new - ee
        L, ee, sr, pf = L_new, ee_new, sr_new, pf_new
        history.append(ee)
        if gain <= tol * ee:
            break
    return P2Result(
        position=L,
        velocity_xy=(L[:2] - uav[:2]) / scenario.slot_s,
        ee=ee,
        sum_rate=sr,
        flight_power_w=pf,
        history=history,
        stats=stats,
    )


# ------------------------------------------------------------------------------------------
# the same P2 compiled to machine code
# ------------------------------------------------------------------------------------------
#: What a rejected kernel step is counted as (:mod:`aisle.slot.kernels` status codes).
_KERNEL_REJECT = {0: "no_ascent", 1: "kernel:no_interior", 2: "kernel:no_convergence", 3: "kernel:bad_step"}


@lru_cache(maxsize=64)
def _kernel_base(scenario: Scenario) -> np.ndarray:
    """The kernel's scalar parameters that depend on the scenario alone (:class:`aisle.slot.kernels.P`)."""
    from .kernels import N_PARAMS, P

    prm = np.zeros(N_PARAMS)
    s = scenario
    prm[P.P_MAX], prm[P.NOISE], prm[P.SLOT_S], prm[P.STEP] = s.p_max_w, s.noise_w, s.slot_s, s.max_step_m
    prm[P.Z_MIN], prm[P.Z_MAX], prm[P.V_MAX] = s.z_min_m, s.z_max_m, s.v_max_mps
    prm[P.V_LO] = s.v_min_mps if s.energy_model == "paper" else 0.0
    prm[P.V_STAR] = min_power_speed(s, s.energy_model)
    prm[P.EXACT] = 1.0 if s.energy_model == "exact" else 0.0
    prm[P.P0], prm[P.PI], prm[P.U_TIP], prm[P.V0H] = s.p0_w, s.pi_w, s.u_tip_mps, s.v0_mps
    prm[P.K_CUBE] = 0.5 * s.d0 * s.rho_kgpm3 * s.solidity * s.rotor_area_m2
    prm[P.V_MIN], prm[P.ELL], prm[P.XI] = s.v_min_mps, LENGTH_SCALE_M, s.pathloss_exp_ug
    prm[P.TIE], prm[P.STEP_BAND] = TIE_RTOL, STEP_RTOL
    return prm


def _solve_p2_kernel(scenario, uav_xyz, prev_velocity, assoc, powers_w, order, max_iter, tol, warm_xyz, coef):
    """:func:`solve_p2` by :func:`aisle.slot.kernels.p2_kernel`: the same algorithm, compiled."""
    import time

    from .kernels import P, p2_kernel

    uav = np.asarray(uav_xyz, dtype=float)
    assoc = np.asarray(assoc)
    powers = np.asarray(powers_w, dtype=float)
    order = np.asarray(order)
    coef = gain_coefficients(scenario, assoc) if coef is None else coef
    prm = _kernel_base(scenario).copy()
    prm[P.P_COMM] = float(transmit_power(scenario, powers))
    prm[P.MAX_ITER], prm[P.TOL] = max_iter, tol
    q = powers / scenario.p_max_w
    pv = np.zeros(2) if prev_velocity is None else np.asarray(prev_velocity, dtype=float)
    warm = np.zeros(3) if warm_xyz is None else np.asarray(warm_xyz, dtype=float)
    history = np.empty(max_iter + 1)
    pos = np.empty(3)
    t0 = time.perf_counter()
    try:
        n_hist, ee, sr, pf, solves, reject = p2_kernel(
            uav,
            pv,
            prev_velocity is not None,
            warm,
            warm_xyz is not None,
            scenario.users_xyz,
            np.ascontiguousarray(scenario.irs_xyz[assoc]),
            np.ascontiguousarray(coef.a, dtype=float),
            np.ascontiguousarray(coef.b, dtype=float),
            np.ascontiguousarray(coef.d, dtype=float),
            powers,
            later_power(powers, order),
            q,
            later_power(q, order),
            prm,
            history,
            pos,
        )
        trouble = None if np.all(np.isfinite(pos)) and np.isfinite(ee) and np.isfinite(pf) else "kernel:nan"
    except Exception as exc:  # solver trouble never crashes a run: solve this slot the reference way
        trouble = f"kernel:exception:{type(exc).__name__}"
    if trouble is not None:
        res = solve_p2(scenario, uav, prev_velocity, assoc, powers, order, max_iter, tol, warm_xyz, coef, "compiled")
        res.stats.reject(trouble)
        return res
    wall = time.perf_counter() - t0
    stats = SolveStats(solves=int(solves), wall_s=wall, solver_s=wall)
    accepted = int(solves) - (1 if reject >= 0 else 0)
    if accepted:
        stats.statuses["optimal"] += accepted
    if reject >= 0:
        stats.reject(_KERNEL_REJECT[int(reject)])
    return P2Result(
        position=pos,
        velocity_xy=(pos[:2] - uav[:2]) / scenario.slot_s,
        ee=float(ee),
        sum_rate=float(sr),
        flight_power_w=float(pf),
        history=history[:n_hist].tolist(),
        stats=stats,
    )


def dense_search(
    scenario: Scenario,
    uav_xyz: np.ndarray,
    assoc: np.ndarray,
    powers_w: np.ndarray,
    order: np.ndarray,
    n_radius: int = 60,
    n_heading: int = 120,
    n_z: int = 21,
    zoom: int = 4,
) -> tuple[np.ndarray, float]:
    """Oracle for P2: the best EE over a dense grid of the reachable set, then zoomed grids.

    The reachable set is ||L - L[t]|| <= tau V_max with Z_min <= z <= Z_max (C4, C6), and
    horizontal speed >= V_min under the paper model (as :func:`solve_p2` keeps it).

    Returns
    -------
    position : ndarray, shape (3,)
    ee : float
    """
    uav = np.asarray(uav_xyz, dtype=float)
    step, tau = scenario.max_step_m, scenario.slot_s
    rho_lo = scenario.v_min_mps * tau if scenario.energy_model == "paper" else 0.0
    lo = np.array([rho_lo, 0.0, 0.0])
    hi = np.array([step, 2 * np.pi, 1.0])
    best_pos, best_ee = None, -np.inf
    span = hi - lo
    center = None
    for level in range(zoom + 1):
        if level == 0:
            rr = np.linspace(lo[0], hi[0], n_radius)
            hh = np.linspace(0, 2 * np.pi, n_heading, endpoint=False)
            zz = np.linspace(0.0, 1.0, n_z)
        else:
            span = span / 6.0
            rr = np.clip(np.linspace(center[0] - span[0], center[0] + span[0], 21), lo[0], hi[0])
            hh = np.linspace(center[1] - span[1], center[1] + span[1], 21)
            zz = np.clip(np.linspace(center[2] - span[2], center[2] + span[2], 21), 0.0, 1.0)
        r_g, h_g, z_g = np.meshgrid(rr, hh, zz, indexing="ij")
        dz_max = np.sqrt(np.maximum(step**2 - r_g**2, 0.0))
        z_lo = np.maximum(scenario.z_min_m, uav[2] - dz_max)
        z_hi = np.minimum(scenario.z_max_m, uav[2] + dz_max)
        z_abs = z_lo + z_g * (z_hi - z_lo)
        pos = np.stack([uav[0] + r_g * np.cos(h_g), uav[1] + r_g * np.sin(h_g), z_abs], axis=-1)
        ee, _, _ = slot_ee(scenario, uav, pos, assoc, powers_w, order)
        ok = z_hi >= z_lo
        ee = np.where(ok, ee, -np.inf)
        k = np.unravel_index(int(np.argmax(ee)), ee.shape)
        if ee[k] > best_ee:
            best_ee, best_pos = float(ee[k]), pos[k]
            center = np.array([r_g[k], h_g[k], z_g[k]])
    return best_pos, best_ee
