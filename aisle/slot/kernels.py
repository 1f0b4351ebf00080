"""P2 compiled to machine code (numba): the same Dinkelbach + SCA, each convex step solved by a
barrier method written for its structure.

:func:`aisle.slot.position.solve_p2` runs the paper's Algorithm 2: start from the best of a few
candidate points, then repeat one convex restriction (docs/model.md, P2) until a step gains less
than ``tol`` relative EE. The restriction has three position variables and one speed slack once
the other slacks are eliminated (each is tight at the optimum: G_i = ||L - L_i||, R_i = ||L - L_s||,
H_i = I_i + 1/B_i):

    minimise   sum_i slope_i / B_i(x) + w_quad |v|^2 + w_cube |v|^3 + w_ind phi(s)
    subject to |x - x_p|^2 <= step^2, z_min <= x_z <= z_max, B_i(x) > 0,
               paper model: s >= V_min, s^2 <= v0 . v - |v_c|^2        (phi = 1/s; eqs. 30-32)
               exact model: s >= 0, 1/s^2 <= 2 y0 s - y0^2 + vlin . v - vsq   (phi = s)

with v = (x - x_p)_xy / tau_l and B_i the tangent plane of user i's gain. It is convex (every
constraint function concave, the objective convex), so a log-barrier method (Boyd and
Vandenberghe, ch. 11: centring by damped Newton steps, t raised 20-fold until the duality gap m/t
is below 1e-10 of the objective) solves it from a strictly feasible point built from the current
point. Same steps, acceptance rule and stopping rule as the reference path; each step's optimum is
computed about 1000 times more tightly than Clarabel's 1e-7 tolerance, so the two paths agree to
Clarabel's accuracy (``tests/test_kernels.py``: the slot EE against the cvxpy path at random
states). Everything is in the restriction's units: lengths in 100 m, gains in SNR at full power,
power in units of P0 + Pi.

The kernels are compiled on first use and cached on disk (``cache=True``): a fresh checkout pays
the compilation once (seconds), later processes load it.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["p2_kernel", "flight_power_kernel", "N_PARAMS", "P"]

LN2 = math.log(2.0)


# Indices of the scalar parameter vector ``prm`` the kernels take (numba reads module constants).
P_MAX = 0
NOISE = 1
P_COMM = 2
SLOT_S = 3
STEP = 4
Z_MIN = 5
Z_MAX = 6
V_MAX = 7
V_LO = 8
V_STAR = 9
EXACT = 10
P0 = 11
PI = 12
U_TIP = 13
V0H = 14
K_CUBE = 15
V_MIN = 16
ELL = 17
MAX_ITER = 18
TOL = 19
XI = 20
TIE = 21  # aisle.model.decide.TIE_RTOL: candidate starts within it of the best are ties (first wins)
STEP_BAND = 22  # aisle.model.decide.STEP_RTOL: a step within it of the current EE is no step


class P:
    """The indices above by name, for the code that fills ``prm`` (:func:`aisle.slot.position.solve_p2`)."""

    P_MAX = P_MAX
    NOISE = NOISE
    P_COMM = P_COMM
    SLOT_S = SLOT_S
    STEP = STEP
    Z_MIN = Z_MIN
    Z_MAX = Z_MAX
    V_MAX = V_MAX
    V_LO = V_LO
    V_STAR = V_STAR
    EXACT = EXACT
    P0 = P0
    PI = PI
    U_TIP = U_TIP
    V0H = V0H
    K_CUBE = K_CUBE
    V_MIN = V_MIN
    ELL = ELL
    MAX_ITER = MAX_ITER
    TOL = TOL
    XI = XI
    TIE = TIE
    STEP_BAND = STEP_BAND


N_PARAMS = 23
# kernel status codes (the reason a step was rejected)
OK, NO_INTERIOR, NO_CONVERGENCE, BAD_STEP = 0, 1, 2, 3
#: Round-off bands of the barrier method's decisions (docs/model.md, decisions); numba freezes them
#: into the cached code, so they live in this file. A Newton decrement (nonnegative in exact
#: arithmetic) below zero by no more than this fraction of the barrier objective is the centre, not
#: a bad step.
_DEC_BAND = 1e-10
#: A Newton system too ill-conditioned to solve at a late barrier weight (the Hessian of a barrier
#: whose constraint is nearly active grows as t^2 along it), or a centring that runs out of
#: iterations: if the last centre's duality gap was within this fraction of the objective already
#: (Clarabel's own gap tolerance, 1e-7, the accuracy every other path of the project accepts), that
#: centre is the solution, not a failed step.
_GAP_ACCEPT = 1e-7


@njit(cache=True)
def flight_power_kernel(vx, vy, prm):
    """Eq. (15) (paper model, induced term floored at V_min) or Zeng's exact model, at (vx, vy) (W)."""
    s = math.sqrt(vx * vx + vy * vy)
    base = prm[P0] * (1.0 + 3.0 * s * s / (prm[U_TIP] * prm[U_TIP])) + prm[K_CUBE] * s * s * s
    if prm[EXACT] > 0.5:
        r = s * s / (2.0 * prm[V0H] * prm[V0H])
        return base + prm[PI] * math.sqrt(1.0 / (math.sqrt(1.0 + r * r) + r))
    return base + prm[PI] * prm[V0H] / max(s, prm[V_MIN])


@njit(cache=True)
def _true_ee(pos, uav, users, irs_u, ca, cb, cd, powers, interf_w, prm):
    """The slot's true EE, sum rate and flight power at ``pos`` (eqs. 12, 13, 15, 16)."""
    xi = prm[XI]
    sr = 0.0
    for i in range(users.shape[0]):
        gx, gy, gz = pos[0] - users[i, 0], pos[1] - users[i, 1], pos[2] - users[i, 2]
        rx, ry, rz = pos[0] - irs_u[i, 0], pos[1] - irs_u[i, 1], pos[2] - irs_u[i, 2]
        d_ug = math.sqrt(gx * gx + gy * gy + gz * gz)
        d_ur = math.sqrt(rx * rx + ry * ry + rz * rz)
        g = ca[i] / d_ug**xi + cb[i] / d_ur**2 + cd[i] / (d_ug ** (xi / 2.0) * d_ur)
        sr += math.log2(1.0 + powers[i] * g / (g * interf_w[i] + prm[NOISE]))
    tau = prm[SLOT_S]
    pf = flight_power_kernel((pos[0] - uav[0]) / tau, (pos[1] - uav[1]) / tau, prm)
    return sr / (pf + prm[P_COMM]), sr, pf


# ------------------------------------------------------------------------------------------
# the restriction: value, gradient and Hessian of the barrier function
# ------------------------------------------------------------------------------------------
@njit(cache=True)
def _barrier(z, t, xp, users, irs_u, kB, fG, fR, slope, w, lin, prm, want, g, H):
    """phi_t(z) = t F(z) - sum_j log c_j(z); with ``want`` also its gradient ``g`` (4,) and Hessian
    ``H`` (4, 4), filled in place. Returns (phi_t, F); phi_t = inf outside the domain.

    ``w`` = (w_quad, w_cube, w_ind, step_l, zmin_l, zmax_l, tau_l); ``lin`` = the speed slack's data:
    paper (vmin, v0x, v0y, v0sq), exact (two_y0, y0sq, vlinx, vliny, vsq)."""
    exact = prm[EXACT] > 0.5
    x0, x1, x2, s = z[0], z[1], z[2], z[3]
    w_quad, w_cube, w_ind, step_l, zmin_l, zmax_l, tau_l = w[0], w[1], w[2], w[3], w[4], w[5], w[6]
    vx, vy = (x0 - xp[0]) / tau_l, (x1 - xp[1]) / tau_l
    if want:
        for a in range(4):
            g[a] = 0.0
            for b in range(4):
                H[a, b] = 0.0
    barrier = 0.0
    F = 0.0
    # users: sum slope/B (objective) and -log B (domain), B = kB + fG |x - u| + fR |x - r|
    for i in range(users.shape[0]):
        ux, uy, uz = x0 - users[i, 0], x1 - users[i, 1], x2 - users[i, 2]
        rx, ry, rz = x0 - irs_u[i, 0], x1 - irs_u[i, 1], x2 - irs_u[i, 2]
        G = math.sqrt(ux * ux + uy * uy + uz * uz)
        R = math.sqrt(rx * rx + ry * ry + rz * rz)
        B = kB[i] + fG[i] * G + fR[i] * R
        if not B > 0.0:
            return np.inf, np.inf
        F += slope[i] / B
        barrier -= math.log(B)
        if want:
            gu = (ux / G, uy / G, uz / G)
            gr = (rx / R, ry / R, rz / R)
            dB = (fG[i] * gu[0] + fR[i] * gr[0], fG[i] * gu[1] + fR[i] * gr[1], fG[i] * gu[2] + fR[i] * gr[2])
            # d/dx of t slope/B - log B = -(t slope / B^2 + 1/B) dB
            coef1 = t * slope[i] / (B * B) + 1.0 / B
            coef2 = 2.0 * t * slope[i] / (B * B * B) + 1.0 / (B * B)  # on dB dB^T
            for a in range(3):
                g[a] -= coef1 * dB[a]
                for b in range(3):
                    d2B = (
                        fG[i] * ((1.0 if a == b else 0.0) - gu[a] * gu[b]) / G
                        + fR[i] * ((1.0 if a == b else 0.0) - gr[a] * gr[b]) / R
                    )
                    H[a, b] += coef2 * dB[a] * dB[b] - coef1 * d2B
    # flight power terms of the objective
    sp2 = vx * vx + vy * vy
    sp = math.sqrt(sp2)
    F += w_quad * sp2 + w_cube * sp2 * sp
    if exact:
        F += w_ind * s
    else:
        if not s > 0.0:
            return np.inf, np.inf
        F += w_ind / s
    if want:
        gvx = t * (2.0 * w_quad * vx + 3.0 * w_cube * sp * vx) / tau_l
        gvy = t * (2.0 * w_quad * vy + 3.0 * w_cube * sp * vy) / tau_l
        g[0] += gvx
        g[1] += gvy
        hq = t * 2.0 * w_quad / (tau_l * tau_l)
        H[0, 0] += hq
        H[1, 1] += hq
        if sp > 0.0:
            hc = t * 3.0 * w_cube / (tau_l * tau_l)
            H[0, 0] += hc * (sp + vx * vx / sp)
            H[1, 1] += hc * (sp + vy * vy / sp)
            H[0, 1] += hc * vx * vy / sp
            H[1, 0] += hc * vx * vy / sp
        if exact:
            g[3] += t * w_ind
        else:
            g[3] -= t * w_ind / (s * s)
            H[3, 3] += t * 2.0 * w_ind / (s * s * s)
    # C4 (ball), C6 (altitude)
    dx, dy, dz = x0 - xp[0], x1 - xp[1], x2 - xp[2]
    c = step_l * step_l - (dx * dx + dy * dy + dz * dz)
    if not c > 0.0:
        return np.inf, np.inf
    barrier -= math.log(c)
    if want:
        dc = (-2.0 * dx, -2.0 * dy, -2.0 * dz)
        for a in range(3):
            g[a] -= dc[a] / c
            for b in range(3):
                H[a, b] += dc[a] * dc[b] / (c * c)
            H[a, a] += 2.0 / c
    clo, chi = x2 - zmin_l, zmax_l - x2
    if not (clo > 0.0 and chi > 0.0):
        return np.inf, np.inf
    barrier -= math.log(clo) + math.log(chi)
    if want:
        g[2] += -1.0 / clo + 1.0 / chi
        H[2, 2] += 1.0 / (clo * clo) + 1.0 / (chi * chi)
    # the speed slack
    if exact:
        two_y0, y0sq, lx, ly, vsq = lin[0], lin[1], lin[2], lin[3], lin[4]
        cs = s
        cv = two_y0 * s - y0sq + lx * vx + ly * vy - vsq - 1.0 / (s * s) if s > 0.0 else -1.0
        dcv = (lx / tau_l, ly / tau_l, 0.0, two_y0 + 2.0 / (s * s * s) if s > 0.0 else 0.0)
        d2cv_ss = -6.0 / (s * s * s * s) if s > 0.0 else 0.0
    else:
        vmin, v0x, v0y, v0sq = lin[0], lin[1], lin[2], lin[3]
        cs = s - vmin
        cv = v0x * vx + v0y * vy - v0sq - s * s
        dcv = (v0x / tau_l, v0y / tau_l, 0.0, -2.0 * s)
        d2cv_ss = -2.0
    if not (cs > 0.0 and cv > 0.0):
        return np.inf, np.inf
    barrier -= math.log(cs) + math.log(cv)
    if want:
        g[3] -= 1.0 / cs
        H[3, 3] += 1.0 / (cs * cs)
        for a in range(4):
            g[a] -= dcv[a] / cv
            for b in range(4):
                H[a, b] += dcv[a] * dcv[b] / (cv * cv)
        H[3, 3] -= d2cv_ss / cv
    return t * F + barrier, F


@njit(cache=True)
def _solve4(H, g, d):
    """d = -H^{-1} g for a symmetric positive definite 4x4 H (Cholesky); False if H is not PD."""
    L = np.zeros((4, 4))
    for j in range(4):
        acc = H[j, j]
        for k in range(j):
            acc -= L[j, k] * L[j, k]
        if not acc > 0.0:
            return False
        L[j, j] = math.sqrt(acc)
        for i in range(j + 1, 4):
            acc = H[i, j]
            for k in range(j):
                acc -= L[i, k] * L[j, k]
            L[i, j] = acc / L[j, j]
    y = np.zeros(4)
    for i in range(4):
        acc = -g[i]
        for k in range(i):
            acc -= L[i, k] * y[k]
        y[i] = acc / L[i, i]
    for i in range(3, -1, -1):
        acc = y[i]
        for k in range(i + 1, 4):
            acc -= L[k, i] * d[k]
        d[i] = acc / L[i, i]
    return True


@njit(cache=True)
def _interior_start(xc, xp, w, lin, prm, z):
    """A strictly feasible point of the restriction near the expansion point ``xc`` (scaled), into
    ``z``: the current point moved a little towards one strictly inside every constraint (the
    feasible set is convex, so the segment's inner points are strictly feasible). False if the
    restriction has no interior."""
    step_l, zmin_l, zmax_l, tau_l = w[3], w[4], w[5], w[6]
    exact = prm[EXACT] > 0.5
    vcx, vcy = (xc[0] - xp[0]) / tau_l, (xc[1] - xp[1]) / tau_l
    vc = math.sqrt(vcx * vcx + vcy * vcy)
    ex, ey = (vcx / vc, vcy / vc) if vc > 0.0 else (1.0, 0.0)
    # an inner point: the altitude inside the range (nearest the start), a speed inside the range
    margin = 0.25 * min(zmax_l - zmin_l, step_l)
    zi = min(max(xp[2], zmin_l + margin), zmax_l - margin)
    dz = zi - xp[2]
    if not dz * dz < step_l * step_l:
        return False
    hi = math.sqrt(step_l * step_l - dz * dz) / tau_l  # the largest horizontal speed the ball leaves
    lo = 0.0
    if not exact:
        vmin, v0sq = lin[0], lin[3]
        if not vc > 0.0:
            return False
        lo = (vmin * vmin + v0sq) / math.sqrt(lin[1] * lin[1] + lin[2] * lin[2])  # the speed floor's halfspace
    if not lo < hi:
        return False
    si = 0.5 * (lo + hi)
    inner = (xp[0] + ex * si * tau_l, xp[1] + ey * si * tau_l, zi)
    theta = 0.05
    for a in range(3):
        z[a] = xc[a] + theta * (inner[a] - xc[a])
    vx, vy = (z[0] - xp[0]) / tau_l, (z[1] - xp[1]) / tau_l
    if exact:
        two_y0, y0sq, lx, ly, vsq = lin[0], lin[1], lin[2], lin[3], lin[4]
        s = 1.0
        for _ in range(200):
            if two_y0 * s - y0sq + lx * vx + ly * vy - vsq - 1.0 / (s * s) > 0.0:
                break
            s *= 2.0
        z[3] = 2.0 * s
    else:
        vmin, v0x, v0y, v0sq = lin[0], lin[1], lin[2], lin[3]
        linv = v0x * vx + v0y * vy - v0sq
        if not linv > vmin * vmin:
            return False
        z[3] = 0.5 * (vmin + math.sqrt(linv))
    return True


@njit(cache=True)
def _restriction_step(xc, xp, users, irs_u, kB, fG, fR, slope, w, lin, prm, z):
    """The restriction's optimum into ``z`` (x scaled, then s) by the barrier method; a status code."""
    if not _interior_start(xc, xp, w, lin, prm, z):
        return NO_INTERIOR
    g = np.zeros(4)
    H = np.zeros((4, 4))
    d = np.zeros(4)
    trial = np.zeros(4)
    m = 5.0 + users.shape[0]  # constraints with a barrier
    t = 1.0
    last = np.empty(4)  # the last centre, and whether its gap is within _GAP_ACCEPT
    last_ok = False
    for _outer in range(40):
        centred = False
        bad = False
        for _inner in range(60):
            phi, F = _barrier(z, t, xp, users, irs_u, kB, fG, fR, slope, w, lin, prm, True, g, H)
            if not math.isfinite(phi):  # a start outside the barrier's domain (rounding at a boundary)
                return NO_INTERIOR
            if not _solve4(H, g, d):
                bad = True
                break
            dec = 0.0
            for a in range(4):
                dec -= g[a] * d[a]
            if dec < -_DEC_BAND * max(1.0, abs(phi)):
                bad = True  # a Newton decrement below zero beyond round-off
                break
            if 0.5 * dec <= 1e-13 * max(1.0, abs(phi)):  # centred to the precision phi carries (either sign)
                centred = True
                break
            alpha = 1.0
            while True:
                for a in range(4):
                    trial[a] = z[a] + alpha * d[a]
                phi_t, _ = _barrier(trial, t, xp, users, irs_u, kB, fG, fR, slope, w, lin, prm, False, g, H)
                if phi_t <= phi - 0.25 * alpha * dec:
                    break
                alpha *= 0.5
                if alpha < 1e-12:
                    break
            if alpha < 1e-12:
                centred = True  # no further decrease at this t: centred enough
                break
            for a in range(4):
                z[a] = trial[a]
        if bad or not centred:
            if not last_ok:
                return BAD_STEP if bad else NO_CONVERGENCE
            for a in range(4):  # the last centre is accurate enough (_GAP_ACCEPT)
                z[a] = last[a]
            return OK
        if m / t <= 1e-10 * max(1.0, abs(F)):
            return OK
        last_ok = m / t <= _GAP_ACCEPT * max(1.0, abs(F))
        for a in range(4):
            last[a] = z[a]
        t *= 20.0
    return NO_CONVERGENCE


# ------------------------------------------------------------------------------------------
# P2: candidates, then Dinkelbach + SCA
# ------------------------------------------------------------------------------------------
@njit(cache=True)
def _candidates(uav, pv, has_pv, warm, has_warm, prm):
    """The starting candidates of the reference path, in its order: the warm point, the last
    velocity continued, then 16 headings at the power-minimising speed, altitude lowered, kept and
    raised as far as C4 allows."""
    tau, step = prm[SLOT_S], prm[STEP]
    rho = min(prm[V_STAR] * tau, step)
    dz = math.sqrt(max(step * step - rho * rho, 0.0)) * (1 - 1e-9)
    n = 48 + (1 if has_warm else 0)
    speed = math.hypot(pv[0], pv[1]) if has_pv else 0.0
    if speed > 0.0:
        n += 1
    out = np.empty((n, 3))
    k = 0
    if has_warm:
        out[k, 0], out[k, 1], out[k, 2] = warm[0], warm[1], warm[2]
        k += 1
    if speed > 0.0:
        f = min(max(speed, prm[V_LO]), prm[V_MAX]) / speed
        out[k, 0], out[k, 1], out[k, 2] = uav[0] + tau * pv[0] * f, uav[1] + tau * pv[1] * f, uav[2]
        k += 1
    for dzk in (-dz, 0.0, dz):
        for h in range(16):
            ang = 2.0 * math.pi * h / 16.0
            out[k, 0], out[k, 1], out[k, 2] = uav[0] + rho * math.cos(ang), uav[1] + rho * math.sin(ang), uav[2] + dzk
            k += 1
    for j in range(n):
        if j < (1 if has_warm else 0):
            continue
        out[j, 2] = min(max(out[j, 2], prm[Z_MIN]), prm[Z_MAX])
    return out


@njit(cache=True)
def p2_kernel(
    uav, pv, has_pv, warm, has_warm, users, irs_u, ca, cb, cd, powers, interf_w, q, interf_q, prm, history, out_pos
):
    """P2 for one slot (:func:`aisle.slot.position.solve_p2` with ``solver_mode="fast"``).

    Returns (steps in ``history``, EE, sum rate, flight power, subproblems solved, rejection code:
    -1 none, 0 no ascent, else the restriction's status); the position goes to ``out_pos``."""
    ell = prm[ELL]
    max_iter, tol = int(prm[MAX_ITER]), prm[TOL]
    n = users.shape[0]
    cands = _candidates(uav, pv, has_pv, warm, has_warm, prm)
    ee_c = np.empty(cands.shape[0])
    for k in range(cands.shape[0]):
        ee_c[k], _, _ = _true_ee(cands[k], uav, users, irs_u, ca, cb, cd, powers, interf_w, prm)
    # the first candidate within the tie band of the best finite one (aisle.model.decide.argmax_tied)
    top = -np.inf
    for k in range(ee_c.size):
        if math.isfinite(ee_c[k]) and ee_c[k] > top:
            top = ee_c[k]
    best_k = 0
    if math.isfinite(top):
        while not (math.isfinite(ee_c[best_k]) and ee_c[best_k] >= top - prm[TIE] * abs(top)):
            best_k += 1
    L = cands[best_k].copy()
    ee, sr, pf = _true_ee(L, uav, users, irs_u, ca, cb, cd, powers, interf_w, prm)
    history[0] = ee
    n_hist = 1
    snr = prm[P_MAX] / prm[NOISE]
    p_ref = prm[P0] + prm[PI]
    exact = prm[EXACT] > 0.5
    c_quad = 3 * prm[P0] / prm[U_TIP] ** 2 / p_ref
    c_cube = prm[K_CUBE] / p_ref
    c_ind = prm[PI] * (1.0 if exact else prm[V0H]) / p_ref
    xp = uav / ell
    users_l, irs_l = users / ell, irs_u / ell
    kB, fG, fR, slope = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    w = np.empty(7)
    lin = np.empty(5)
    z = np.empty(4)
    xi = prm[XI]
    tau = prm[SLOT_S]
    solves, reject = 0, -1
    for _ in range(max_iter):
        varpi = ee * LN2 * p_ref
        for i in range(n):  # the gain's tangent plane and the rate's tangent at L
            gx, gy, gz = L[0] - users[i, 0], L[1] - users[i, 1], L[2] - users[i, 2]
            rx, ry, rz = L[0] - irs_u[i, 0], L[1] - irs_u[i, 1], L[2] - irs_u[i, 2]
            d_ug = math.sqrt(gx * gx + gy * gy + gz * gz)
            d_ur = math.sqrt(rx * rx + ry * ry + rz * rz)
            a, b, d = ca[i], cb[i], cd[i]
            val = a / d_ug**xi + b / d_ur**2 + d / (d_ug ** (xi / 2) * d_ur)
            dg = -xi * a / d_ug ** (xi + 1) - (xi / 2) * d / (d_ug ** (xi / 2 + 1) * d_ur)
            dr = -2 * b / d_ur**3 - d / (d_ug ** (xi / 2) * d_ur**2)
            g0, dg, dr = val * snr, dg * snr * ell, dr * snr * ell
            h0 = interf_q[i] + 1.0 / g0
            slope[i] = q[i] / (h0 * (h0 + q[i]))
            kB[i] = g0 - dg * d_ug / ell - dr * d_ur / ell
            fG[i], fR[i] = min(dg, 0.0), min(dr, 0.0)
        w[0], w[1], w[2] = varpi * c_quad, varpi * c_cube, varpi * c_ind
        w[3], w[4], w[5], w[6] = prm[STEP] / ell, prm[Z_MIN] / ell, prm[Z_MAX] / ell, tau / ell
        vcx, vcy = (L[0] - uav[0]) / tau, (L[1] - uav[1]) / tau
        v0sq = vcx * vcx + vcy * vcy
        if exact:
            vh2 = prm[V0H] ** 2
            r = v0sq / (2 * vh2)
            y0 = math.sqrt(1.0 / (math.sqrt(1 + r * r) + r))
            lin[0], lin[1], lin[2], lin[3], lin[4] = 2 * y0, y0 * y0, 2 * vcx / vh2, 2 * vcy / vh2, v0sq / vh2
        else:
            lin[0], lin[1], lin[2], lin[3] = prm[V_MIN], 2 * vcx, 2 * vcy, v0sq
        solves += 1
        status = _restriction_step(L / ell, xp, users_l, irs_l, kB, fG, fR, slope, w, lin, prm, z)
        if status != OK:
            reject = status
            break
        L_new = z[:3] * ell  # remove round-off: clip the altitude, shorten to tau V_max
        L_new[2] = min(max(L_new[2], prm[Z_MIN]), prm[Z_MAX])
        mx, my, mz = L_new[0] - uav[0], L_new[1] - uav[1], L_new[2] - uav[2]
        dist = math.sqrt(mx * mx + my * my + mz * mz)
        if dist > prm[STEP]:
            f = prm[STEP] / dist
            L_new[0], L_new[1], L_new[2] = uav[0] + mx * f, uav[1] + my * f, uav[2] + mz * f
        ee_new, sr_new, pf_new = _true_ee(L_new, uav, users, irs_u, ca, cb, cd, powers, interf_w, prm)
        # aisle.model.decide.step_outcome: up beyond the band (or after no finite EE), else stop;
        # a drop beyond the band, or a non-finite EE, is a rejected step (counted)
        if not math.isfinite(ee_new):
            reject = 0
            break
        band = prm[STEP_BAND] * max(abs(ee), abs(ee_new))
        if math.isfinite(ee) and not ee_new > ee + band:
            if not ee_new >= ee - band:
                reject = 0  # round-off pushed the true EE down beyond the band: counted
            break  # settled (or rejected): keep the last point
        gain = ee_new - ee
        L, ee, sr, pf = L_new, ee_new, sr_new, pf_new
        history[n_hist] = ee
        n_hist += 1
        if gain <= tol * ee:
            break
    out_pos[0], out_pos[1], out_pos[2] = L[0], L[1], L[2]
    return n_hist, ee, sr, pf, solves, reject
