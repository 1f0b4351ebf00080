"""P2: the UAV's position for one slot (eqs. 19-32, SPEC §5), and a dense-search oracle.

From L[t], with the association, powers and order fixed, choose the slot's position L within
C4-C6 to maximise the slot's EE, sum_i R_i(L) / (P_M + P_Y(v)), v = (L - L[t])_xy / tau.

Dinkelbach (eqs. 20-23) around SCA (eqs. 24-32), as the paper's Algorithm 2 does it: after each
convex step varpi is updated to the EE of the new point. Each step solves a true convex
restriction, so the EE never decreases:

- G_i >= ||L - L_i||, R_i >= ||L - L_s(i)|| (C12-C13, convex as they stand);
- the gain a/G^xi + b/R^2 + d/(G^(xi/2) R) is convex in (G, R); its tangent plane B_i is a global
  lower bound, and H_i >= I_i + 1/B_i is convex (SNR units);
- log(1 + q_i/H_i) is convex in H_i; its tangent (eq. 27) is a global lower bound;
- paper model: V <= ||v|| through V^2 <= ||v0||^2 + 2 v0^T (v - v0) (eqs. 30-32), V >= V_min;
  exact model: induced power Pi y with 1/y^2 <= y^2 + ||v||^2/v0^2, its right side linearised.

The convex subproblem is built once per (N, energy model) as a DPP cvxpy problem with every number
a Parameter (lengths in units of 100 m, gains in SNR at full power, power in units of P0 + Pi),
and re-solved by Clarabel.
"""

from __future__ import annotations

import dataclasses
import math
from functools import lru_cache

import cvxpy as cp
import numpy as np

from ..model.channel import GainCoefficients, composite_gain, gain_coefficients, link_distances
from ..config import Scenario
from ..model.energy import flight_power, min_power_speed, transmit_power
from ..model.noma import later_power, rates
from ..solvers.compiled import CompiledConic, SolveStats, solve

__all__ = ["P2Result", "solve_p2", "slot_ee", "dense_search", "LENGTH_SCALE_M"]

#: Lengths inside the solver are in units of this (m).
LENGTH_SCALE_M = 100.0
LN2 = math.log(2.0)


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


def slot_ee(scenario: Scenario, uav_xyz: np.ndarray, positions: np.ndarray, assoc: np.ndarray,
            powers_w: np.ndarray, order: np.ndarray,
            coef: GainCoefficients | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """True slot EE at candidate positions, batched (eqs. 12, 13, 15, 16).

    Parameters
    ----------
    uav_xyz : ndarray, shape (3,)
        L[t], where the slot starts.
    positions : ndarray, shape (..., 3)
        Candidate slot positions L.
    assoc, powers_w, order : ndarray, shape (N,)
    coef : GainCoefficients, optional
        :func:`aisle.channel.gain_coefficients` of ``assoc``, if already at hand.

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


class _TrajectoryProblem:
    """The convex restriction P2'''' (eq. 32), all data as Parameters."""

    def __init__(self, n: int, model: str):
        self.n, self.model = n, model
        L = cp.Variable(3, name="L")
        v = cp.Variable(2, name="v")                       # m/s
        G = cp.Variable(n, name="G")
        R = cp.Variable(n, name="R")
        H = cp.Variable(n, name="H")
        P = cp.Parameter
        Lt = P(3, name="Lt")
        users = P((n, 3), name="users")
        irs = P((n, 3), name="irs")                   # each user's IRS
        step = P(nonneg=True, name="step")
        zmin = P(name="zmin")
        zmax = P(name="zmax")
        tau_l = P(nonneg=True, name="tau_l")          # tau / length scale
        kB = P(n, name="kB")                          # tangent plane of the gain
        fG = P(n, nonpos=True, name="fG")
        fR = P(n, nonpos=True, name="fR")
        interf = P(n, nonneg=True, name="interf")
        slope = P(n, nonneg=True, name="slope")       # -d(rate)/dH at H0, nats
        w_quad = P(nonneg=True, name="w_quad")        # varpi * 3 P0 / U^2 (normalised)
        w_cube = P(nonneg=True, name="w_cube")        # varpi * d0 rho s A / 2
        w_ind = P(nonneg=True, name="w_ind")          # varpi * Pi v0 (paper) or varpi * Pi (exact)
        gain_lb = kB + cp.multiply(fG, G) + cp.multiply(fR, R)
        cons = [
            tau_l * v == L[:2] - Lt[:2],
            cp.norm(L - Lt) <= step,                       # C4
            L[2] >= zmin, L[2] <= zmax,                    # C6
            cp.norm(L[None, :] - users, axis=1) <= G,           # C12
            cp.norm(L[None, :] - irs, axis=1) <= R,             # C13
            H >= interf + cp.inv_pos(gain_lb),                  # C16 with H's definition
        ]
        speed_cost = w_quad * cp.sum_squares(v) + w_cube * cp.power(cp.norm(v), 3)
        if model == "paper":
            V = cp.Variable(name="V")
            vmin = P(nonneg=True, name="vmin")
            v0 = P(2, name="v0")                      # 2 v0 (linearisation of ||v||^2)
            v0sq = P(nonneg=True, name="v0sq")
            cons += [V >= vmin, cp.square(V) <= v0 @ v - v0sq]     # C18
            induced = w_ind * cp.inv_pos(V)
        else:
            y = cp.Variable(name="y")
            two_y0 = P(nonneg=True, name="two_y0")
            y0sq = P(nonneg=True, name="y0sq")
            vlin = P(2, name="vlin")                  # 2 v0 / v_h^2
            vsq = P(nonneg=True, name="vsq")          # ||v0||^2 / v_h^2
            cons += [y >= 0, cp.power(y, -2) <= two_y0 * y - y0sq + vlin @ v - vsq]
            induced = w_ind * y
        obj = -slope @ H - speed_cost - induced
        self.compiled = CompiledConic(cp.Problem(cp.Maximize(obj), cons), {"L": L})


@lru_cache(maxsize=None)
def _trajectory_problem(n: int, model: str) -> _TrajectoryProblem:
    return _TrajectoryProblem(n, model)


def _gain_tangent(coef, g_dist, r_dist, scale):
    """Gain (SNR units) and its partial derivatives in G, R (per length unit) at (G, R)."""
    a, b, d, xi = coef
    g_val = a / g_dist ** xi + b / r_dist ** 2 + d / (g_dist ** (xi / 2) * r_dist)
    d_g = -xi * a / g_dist ** (xi + 1) - (xi / 2) * d / (g_dist ** (xi / 2 + 1) * r_dist)
    d_r = -2 * b / r_dist ** 3 - d / (g_dist ** (xi / 2) * r_dist ** 2)
    return g_val * scale, d_g * scale * LENGTH_SCALE_M, d_r * scale * LENGTH_SCALE_M


def _initial_points(scenario, uav, prev_velocity):
    """Candidate starting points: the last slot's velocity continued, and 16 headings at the
    power-minimising speed with the altitude kept, raised or lowered as far as C4 allows."""
    model = scenario.energy_model
    v_star = min_power_speed(scenario, model)
    tau, step = scenario.slot_s, scenario.max_step_m
    v_lo = scenario.v_min_mps if model == "paper" else 0.0
    heads = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    rho = min(v_star * tau, step)
    dz = math.sqrt(max(step ** 2 - rho ** 2, 0.0)) * (1 - 1e-9)
    ring = np.column_stack([uav[0] + rho * np.cos(heads), uav[1] + rho * np.sin(heads)])   # (16, 2)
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


def solve_p2(scenario: Scenario, uav_xyz: np.ndarray, prev_velocity: np.ndarray | None,
             assoc: np.ndarray, powers_w: np.ndarray, order: np.ndarray,
             max_iter: int = 30, tol: float = 1e-4, warm_xyz: np.ndarray | None = None,
             coef: GainCoefficients | None = None) -> P2Result:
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
        :func:`aisle.channel.gain_coefficients` of ``assoc``, if already at hand.

    Returns
    -------
    P2Result
    """
    uav = np.asarray(uav_xyz, dtype=float)
    assoc = np.asarray(assoc)
    powers = np.asarray(powers_w, dtype=float)
    order = np.asarray(order)
    n, model = scenario.n_users, scenario.energy_model
    stats = SolveStats()
    coef = gain_coefficients(scenario, assoc) if coef is None else coef
    cands = _initial_points(scenario, uav, prev_velocity)
    if warm_xyz is not None:
        cands = np.vstack([np.asarray(warm_xyz, dtype=float)[None, :], cands])
    ee_c, _, _ = slot_ee(scenario, uav, cands, assoc, powers, order, coef)
    L = cands[int(np.argmax(ee_c))]
    ee, sr, pf = (float(x) for x in slot_ee(scenario, uav, L, assoc, powers, order, coef))
    history = [ee]

    prob = _trajectory_problem(n, model)
    ell = LENGTH_SCALE_M
    snr = scenario.p_max_w / scenario.noise_w
    q = powers / scenario.p_max_w
    interf = later_power(q, order)
    p_ref = scenario.p0_w + scenario.pi_w
    cc = prob.compiled
    cc.set(Lt=uav / ell, users=scenario.users_xyz / ell, irs=scenario.irs_xyz[assoc] / ell,
           step=scenario.max_step_m / ell, zmin=scenario.z_min_m / ell, zmax=scenario.z_max_m / ell,
           tau_l=scenario.slot_s / ell, interf=interf)
    c_quad = 3 * scenario.p0_w / scenario.u_tip_mps ** 2 / p_ref
    c_cube = 0.5 * scenario.d0 * scenario.rho_kgpm3 * scenario.solidity * scenario.rotor_area_m2 / p_ref
    vh2 = scenario.v0_mps ** 2
    c_ind = scenario.pi_w * (scenario.v0_mps if model == "paper" else 1.0) / p_ref
    if model == "paper":
        cc.set(vmin=scenario.v_min_mps)

    for _ in range(max_iter):
        varpi = ee * LN2 * p_ref                                  # nats per unit of P_ref
        d_ug, d_ur = link_distances(scenario, L, assoc)
        g0, dg, dr = _gain_tangent(coef, d_ug, d_ur, snr)
        h0 = interf + 1.0 / g0
        v0 = (L[:2] - uav[:2]) / scenario.slot_s
        v0sq = float(v0 @ v0)
        cc.set(kB=g0 - dg * d_ug / ell - dr * d_ur / ell, fG=np.minimum(dg, 0.0), fR=np.minimum(dr, 0.0),
               slope=q / (h0 * (h0 + q)), w_quad=varpi * c_quad, w_cube=varpi * c_cube, w_ind=varpi * c_ind)
        if model == "paper":
            cc.set(v0=2 * v0, v0sq=v0sq)
        else:
            r = v0sq / (2 * vh2)
            y0 = math.sqrt(1.0 / (math.sqrt(1 + r * r) + r))
            cc.set(two_y0=2 * y0, y0sq=y0 * y0, vlin=2 * v0 / vh2, vsq=v0sq / vh2)
        sol = solve(prob.compiled, stats)
        if sol is None:
            break
        L_new = _project(scenario, uav, sol["L"] * ell)
        ee_new, sr_new, pf_new = (float(x) for x in slot_ee(scenario, uav, L_new, assoc, powers, order, coef))
        if not ee_new >= ee - 1e-12 * max(ee, 1e-300):
            stats.reject("no_ascent")    # round-off pushed the true EE down: keep the last point
            break
        gain = ee_new - ee
        L, ee, sr, pf = L_new, ee_new, sr_new, pf_new
        history.append(ee)
        if gain <= tol * ee:
            break
    return P2Result(position=L, velocity_xy=(L[:2] - uav[:2]) / scenario.slot_s, ee=ee, sum_rate=sr,
                    flight_power_w=pf, history=history, stats=stats)


def dense_search(scenario: Scenario, uav_xyz: np.ndarray, assoc: np.ndarray, powers_w: np.ndarray,
                 order: np.ndarray, n_radius: int = 60, n_heading: int = 120, n_z: int = 21,
                 zoom: int = 4) -> tuple[np.ndarray, float]:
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
        dz_max = np.sqrt(np.maximum(step ** 2 - r_g ** 2, 0.0))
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
