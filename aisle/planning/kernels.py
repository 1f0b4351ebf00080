"""The planner's whole-trajectory position step compiled to machine code (numba): the restriction
of :func:`aisle.slot.position.restriction` for every slot, chained by C4, solved by a barrier method
whose Newton systems are block tridiagonal.

Each slot's block (``objective="quadratic"``, the previous position a variable) has, once its
slacks are eliminated (G, R, H tight; the quadratic transform's s = sqrt(psi)), four variables: the
position x_t (in 100 m) and the speed slack u_t. The problem is

    minimise   sum_t [ -y2_t sqrt(psi_t(x_t)) + w_quad,t |v_t|^2 + w_cube,t |v_t|^3 + w_ind,t phi(u_t) ]
    subject to |x_t - x_{t-1}|^2 <= step^2, z_min <= x_t,z <= z_max, B_ti(x_t) > 0, psi_t(x_t) > 0,
               and each slot's speed slack (as in :mod:`aisle.slot.kernels`),

with v_t = (x_t - x_{t-1})_xy / tau_l, psi_t = c0_t - sum_i slope_ti (interf_ti + 1/B_ti) and x_0 the
fixed start. It is convex; a term couples at most two consecutive slots, so the Hessian of the
barrier function is block tridiagonal with 4 x 4 blocks and a Newton step costs O(T) (block
Cholesky). The start is made strictly feasible slot by slot from the current plan (each position
moved by at most micrometres: altitude inside the range, each move inside the ball and, under the
paper model, fast enough for the speed slack). The duality gap is driven below 1e-10 of the
objective, far below Clarabel's 1e-7 on the same problem (``tests/test_kernels.py`` compares the
two); a step the method cannot take is reported and the planner rejects it, as it does a solver
failure.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["chain_step", "OK", "NO_INTERIOR", "NO_CONVERGENCE", "BAD_STEP"]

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

# indices of the scalar parameters: step_l, zmin_l, zmax_l, tau_l, vmin, exact
STEP, ZMIN, ZMAX, TAU, VMIN, EXACT = range(6)


@njit(cache=True)
def _slot_terms(
    t, x, xprev, u, tt, users, irs, kB, fG, fR, slope, interf, c0, y2, wq, wc, wi, spd, sc, want, gt, gp, Dtt, Dtp, Dpp
):
    """One slot's share of the barrier function phi_t = tt F - sum log c: its value, and with ``want``
    its gradient in (x_t, u_t) -> ``gt`` (4,), in x_{t-1} -> ``gp`` (3,), and the Hessian blocks
    (t, t) ``Dtt`` (4, 4), (t, t-1) ``Dtp`` (4, 3), (t-1, t-1) ``Dpp`` (3, 3), added in place.
    Returns (phi share, F share); inf outside the domain."""
    exact = sc[EXACT] > 0.5
    tau = sc[TAU]
    n = users.shape[0]
    val = 0.0
    F = 0.0
    # --- rates: -y2 sqrt(psi), psi = c0 - sum slope (interf + 1/B); domain B > 0, psi > 0
    psi = c0[t]
    dpsi = np.zeros(3)
    d2psi = np.zeros((3, 3))
    rate_terms = False
    for i in range(n):
        ux, uy, uz = x[0] - users[i, 0], x[1] - users[i, 1], x[2] - users[i, 2]
        rx, ry, rz = x[0] - irs[t, i, 0], x[1] - irs[t, i, 1], x[2] - irs[t, i, 2]
        G = math.sqrt(ux * ux + uy * uy + uz * uz)
        R = math.sqrt(rx * rx + ry * ry + rz * rz)
        B = kB[t, i] + fG[t, i] * G + fR[t, i] * R
        if not B > 0.0:
            return np.inf, np.inf
        val -= math.log(B)
        gu = (ux / G, uy / G, uz / G)
        gr = (rx / R, ry / R, rz / R)
        dB = (
            fG[t, i] * gu[0] + fR[t, i] * gr[0],
            fG[t, i] * gu[1] + fR[t, i] * gr[1],
            fG[t, i] * gu[2] + fR[t, i] * gr[2],
        )
        if want:
            for a in range(3):
                gt[a] -= dB[a] / B
                for b in range(3):
                    d2B = (
                        fG[t, i] * ((1.0 if a == b else 0.0) - gu[a] * gu[b]) / G
                        + fR[t, i] * ((1.0 if a == b else 0.0) - gr[a] * gr[b]) / R
                    )
                    Dtt[a, b] += dB[a] * dB[b] / (B * B) - d2B / B
        if slope[t, i] > 0.0:
            rate_terms = True
            psi -= slope[t, i] * (interf[t, i] + 1.0 / B)
            if want:  # psi's gradient and Hessian: slope (dB / B^2) and slope (d2B / B^2 - 2 dB dB^T / B^3)
                for a in range(3):
                    dpsi[a] += slope[t, i] * dB[a] / (B * B)
                    for b in range(3):
                        d2B = (
                            fG[t, i] * ((1.0 if a == b else 0.0) - gu[a] * gu[b]) / G
                            + fR[t, i] * ((1.0 if a == b else 0.0) - gr[a] * gr[b]) / R
                        )
                        d2psi[a, b] += slope[t, i] * (d2B / (B * B) - 2.0 * dB[a] * dB[b] / (B * B * B))
    if rate_terms:
        if not psi > 0.0:
            return np.inf, np.inf
        sq = math.sqrt(psi)
        F -= y2[t] * sq
        val -= math.log(psi)
        if want:
            for a in range(3):
                gt[a] += -tt * y2[t] * dpsi[a] / (2.0 * sq) - dpsi[a] / psi
                for b in range(3):
                    Dtt[a, b] += tt * y2[t] * (dpsi[a] * dpsi[b] / (4.0 * psi * sq) - d2psi[a, b] / (2.0 * sq))
                    Dtt[a, b] += dpsi[a] * dpsi[b] / (psi * psi) - d2psi[a, b] / psi
    # --- C6: the altitude range
    clo, chi = x[2] - sc[ZMIN], sc[ZMAX] - x[2]
    if not (clo > 0.0 and chi > 0.0):
        return np.inf, np.inf
    val -= math.log(clo) + math.log(chi)
    if want:
        gt[2] += -1.0 / clo + 1.0 / chi
        Dtt[2, 2] += 1.0 / (clo * clo) + 1.0 / (chi * chi)
    # --- the move d = x_t - x_{t-1}: C4, and the speed terms of v = d_xy / tau
    dx, dy, dz = x[0] - xprev[0], x[1] - xprev[1], x[2] - xprev[2]
    ball = sc[STEP] * sc[STEP] - (dx * dx + dy * dy + dz * dz)
    if not ball > 0.0:
        return np.inf, np.inf
    val -= math.log(ball)
    # a function f of d has gradient (+f', -f') and Hessian blocks (H, -H, H) in (x_t, x_{t-1})
    hd = np.zeros((3, 3))
    gd = np.zeros(3)
    if want:
        dd = (dx, dy, dz)
        for a in range(3):
            gd[a] += 2.0 * dd[a] / ball
            for b in range(3):
                hd[a, b] += 4.0 * dd[a] * dd[b] / (ball * ball)
            hd[a, a] += 2.0 / ball
    vx, vy = dx / tau, dy / tau
    sp2 = vx * vx + vy * vy
    sp = math.sqrt(sp2)
    F += wq[t] * sp2 + wc[t] * sp2 * sp
    if want:
        gd[0] += tt * (2.0 * wq[t] * vx + 3.0 * wc[t] * sp * vx) / tau
        gd[1] += tt * (2.0 * wq[t] * vy + 3.0 * wc[t] * sp * vy) / tau
        hq = tt * 2.0 * wq[t] / (tau * tau)
        hd[0, 0] += hq
        hd[1, 1] += hq
        if sp > 0.0:
            hc = tt * 3.0 * wc[t] / (tau * tau)
            hd[0, 0] += hc * (sp + vx * vx / sp)
            hd[1, 1] += hc * (sp + vy * vy / sp)
            hd[0, 1] += hc * vx * vy / sp
            hd[1, 0] += hc * vx * vy / sp
    # --- the speed slack u: objective w_ind phi(u), and its two constraints
    if exact:
        F += wi[t] * u
        cs = u
        two_y0, y0sq, lx, ly, vsq = spd[t, 0], spd[t, 1], spd[t, 2], spd[t, 3], spd[t, 4]
        cv = two_y0 * u - y0sq + lx * vx + ly * vy - vsq - 1.0 / (u * u) if u > 0.0 else -1.0
        dcv_v = (lx / tau, ly / tau)
        dcv_u = two_y0 + 2.0 / (u * u * u) if u > 0.0 else 0.0
        d2cv_uu = -6.0 / (u * u * u * u) if u > 0.0 else 0.0
    else:
        if not u > 0.0:
            return np.inf, np.inf
        F += wi[t] / u
        cs = u - sc[VMIN]
        v0x, v0y, v0sq = spd[t, 0], spd[t, 1], spd[t, 2]
        cv = v0x * vx + v0y * vy - v0sq - u * u
        dcv_v = (v0x / tau, v0y / tau)
        dcv_u = -2.0 * u
        d2cv_uu = -2.0
    if not (cs > 0.0 and cv > 0.0):
        return np.inf, np.inf
    val -= math.log(cs) + math.log(cv)
    if want:
        if exact:
            gt[3] += tt * wi[t]
        else:
            gt[3] -= tt * wi[t] / (u * u)
            Dtt[3, 3] += tt * 2.0 * wi[t] / (u * u * u)
        gt[3] -= 1.0 / cs
        Dtt[3, 3] += 1.0 / (cs * cs)
        # cv depends on (d_xy, u): its gradient in d is (dcv_v, 0), in u dcv_u
        gt[3] -= dcv_u / cv
        Dtt[3, 3] += dcv_u * dcv_u / (cv * cv) - d2cv_uu / cv
        for a in range(2):
            gd[a] -= dcv_v[a] / cv
            for b in range(2):
                hd[a, b] += dcv_v[a] * dcv_v[b] / (cv * cv)
            Dtt[a, 3] += dcv_v[a] * dcv_u / (cv * cv)  # (x_t, u_t) and (u_t, x_t)
            Dtt[3, a] += dcv_v[a] * dcv_u / (cv * cv)
            Dtp[3, a] -= dcv_v[a] * dcv_u / (cv * cv)  # (u_t, x_{t-1})
        for a in range(3):
            gt[a] += gd[a]
            gp[a] -= gd[a]
            for b in range(3):
                Dtt[a, b] += hd[a, b]
                Dpp[a, b] += hd[a, b]
                Dtp[a, b] -= hd[a, b]
    return tt * F + val, F


@njit(cache=True)
def _phi(z, x0, tt, users, irs, kB, fG, fR, slope, interf, c0, y2, wq, wc, wi, spd, sc, g, D, C, want):
    """The barrier function of the whole chain; with ``want`` its gradient ``g`` (T, 4) and the
    Hessian's diagonal blocks ``D`` (T, 4, 4) and sub-diagonal blocks ``C`` (T, 4, 4) (C[t] couples
    slot t with t-1). Returns (phi, F)."""
    T = z.shape[0]
    if want:
        g[:] = 0.0
        D[:] = 0.0
        C[:] = 0.0
    gt = np.zeros(4)
    gp = np.zeros(3)
    Dtt = np.zeros((4, 4))
    Dtp = np.zeros((4, 3))
    Dpp = np.zeros((3, 3))
    total, F = 0.0, 0.0
    for t in range(T):
        xprev = x0 if t == 0 else z[t - 1, :3]
        if want:
            gt[:] = 0.0
            gp[:] = 0.0
            Dtt[:] = 0.0
            Dtp[:] = 0.0
            Dpp[:] = 0.0
        v, f = _slot_terms(
            t,
            z[t, :3],
            xprev,
            z[t, 3],
            tt,
            users,
            irs,
            kB,
            fG,
            fR,
            slope,
            interf,
            c0,
            y2,
            wq,
            wc,
            wi,
            spd,
            sc,
            want,
            gt,
            gp,
            Dtt,
            Dtp,
            Dpp,
        )
        if not v < np.inf:
            return np.inf, np.inf
        total += v
        F += f
        if want:
            for a in range(4):
                g[t, a] += gt[a]
                for b in range(4):
                    D[t, a, b] += Dtt[a, b]
            if t > 0:
                for a in range(3):
                    g[t - 1, a] += gp[a]
                    for b in range(3):
                        D[t - 1, a, b] += Dpp[a, b]
                for a in range(4):
                    for b in range(3):
                        C[t, a, b] += Dtp[a, b]
    return total, F


@njit(cache=True)
def _chol4(A, L):
    """Cholesky factor of a 4x4 SPD matrix into L; False if not positive definite."""
    for j in range(4):
        acc = A[j, j]
        for k in range(j):
            acc -= L[j, k] * L[j, k]
        if not acc > 0.0:
            return False
        L[j, j] = math.sqrt(acc)
        for i in range(j + 1, 4):
            acc = A[i, j]
            for k in range(j):
                acc -= L[i, k] * L[j, k]
            L[i, j] = acc / L[j, j]
        for i in range(j):
            L[i, j] = 0.0
    return True


@njit(cache=True)
def _chol_solve(L, b, out):
    """out = (L L^T)^{-1} b for a 4x4 Cholesky factor L."""
    y = np.empty(4)
    for i in range(4):
        acc = b[i]
        for k in range(i):
            acc -= L[i, k] * y[k]
        y[i] = acc / L[i, i]
    for i in range(3, -1, -1):
        acc = y[i]
        for k in range(i + 1, 4):
            acc -= L[k, i] * out[k]
        out[i] = acc / L[i, i]


@njit(cache=True)
def _block_solve(D, C, g, dz):
    """Newton step dz = -H^{-1} g for the block tridiagonal H (diagonal D, sub-diagonal C):
    S_0 = D_0, S_t = D_t - C_t S_{t-1}^{-1} C_t^T, forward then back substitution. False if H is not
    positive definite."""
    T = D.shape[0]
    Ls = np.empty((T, 4, 4))
    r = np.empty((T, 4))
    S = np.empty((4, 4))
    tmp = np.empty(4)
    col = np.empty(4)
    X = np.empty((4, 4))  # S_{t-1}^{-1} C_t^T, column by column
    for t in range(T):
        for a in range(4):
            r[t, a] = -g[t, a]
            for b in range(4):
                S[a, b] = D[t, a, b]
        if t > 0:
            for b in range(4):  # X[:, b] = S_{t-1}^{-1} (C_t^T)[:, b] = S_{t-1}^{-1} C_t[b, :]
                for a in range(4):
                    tmp[a] = C[t, b, a]
                _chol_solve(Ls[t - 1], tmp, col)
                for a in range(4):
                    X[a, b] = col[a]
            for a in range(4):
                for b in range(4):
                    acc = 0.0
                    for k in range(4):
                        acc += C[t, a, k] * X[k, b]
                    S[a, b] -= acc
            _chol_solve(Ls[t - 1], r[t - 1], col)  # r_t -= C_t S_{t-1}^{-1} r_{t-1}
            for a in range(4):
                acc = 0.0
                for k in range(4):
                    acc += C[t, a, k] * col[k]
                r[t, a] -= acc
        if not _chol4(S, Ls[t]):
            return False
    _chol_solve(Ls[T - 1], r[T - 1], col)
    for a in range(4):
        dz[T - 1, a] = col[a]
    for t in range(T - 2, -1, -1):
        for a in range(4):  # r_t - C_{t+1}^T dz_{t+1}
            acc = r[t, a]
            for k in range(4):
                acc -= C[t + 1, k, a] * dz[t + 1, k]
            tmp[a] = acc
        _chol_solve(Ls[t], tmp, col)
        for a in range(4):
            dz[t, a] = col[a]
    return True


@njit(cache=True)
def _interior(plan, x0, spd, sc, z):
    """A strictly feasible chain near ``plan`` (T, 3), slot by slot, into ``z`` (T, 4): the altitude
    inside the range, under the paper model the move's speed along the expansion point's heading
    above the speed slack's floor, the move inside the ball. False where no such point is found."""
    T = plan.shape[0]
    step, zmin, zmax, tau, vmin = sc[STEP], sc[ZMIN], sc[ZMAX], sc[TAU], sc[VMIN]
    exact = sc[EXACT] > 0.5
    eps_z = 1e-4 * (zmax - zmin)  # margins of the start (it is only where the method begins)
    r_in = step * (1.0 - 1e-4)
    prev = x0.copy()
    for t in range(T):
        x = plan[t].copy()
        x[2] = min(max(x[2], zmin + eps_z), zmax - eps_z)
        d = x - prev
        if not exact:
            v0x, v0y, v0sq = spd[t, 0], spd[t, 1], spd[t, 2]
            nv = math.sqrt(v0x * v0x + v0y * v0y)  # = 2 |v_c|
            if not nv > 0.0:
                return False
            ex, ey = v0x / nv, v0y / nv
            need = (vmin * vmin * (1.0 + 1e-3) + v0sq) / nv * tau  # least move along the heading
            along = d[0] * ex + d[1] * ey
            if along < need:
                d[0] += (need - along) * ex
                d[1] += (need - along) * ey
        hor2 = d[0] * d[0] + d[1] * d[1]
        if hor2 + d[2] * d[2] >= r_in * r_in:  # inside the ball: give up height first
            if hor2 < r_in * r_in:
                d[2] = math.copysign(math.sqrt(r_in * r_in - hor2) * (1.0 - 1e-4), d[2])
            else:
                f = r_in * (1.0 - 1e-4) / math.sqrt(hor2)
                d[0] *= f
                d[1] *= f
                d[2] = 0.0
        for a in range(3):
            x[a] = prev[a] + d[a]
        if not (zmin < x[2] < zmax):
            return False
        vx, vy = d[0] / tau, d[1] / tau
        if exact:
            two_y0, y0sq, lx, ly, vsq = spd[t, 0], spd[t, 1], spd[t, 2], spd[t, 3], spd[t, 4]
            u = 1.0
            for _ in range(200):
                if two_y0 * u - y0sq + lx * vx + ly * vy - vsq - 1.0 / (u * u) > 0.0:
                    break
                u *= 2.0
            u *= 2.0
        else:
            lin = spd[t, 0] * vx + spd[t, 1] * vy - spd[t, 2]
            if not lin > vmin * vmin:
                return False
            u = 0.5 * (vmin + math.sqrt(lin))
        for a in range(3):
            z[t, a] = x[a]
        z[t, 3] = u
        prev = x
    return True


@njit(cache=True)
def chain_step(plan, x0, users, irs, kB, fG, fR, slope, interf, c0, y2, wq, wc, wi, spd, sc, out, objective):
    """The chained restriction's optimum (positions, scaled) into ``out`` (T, 3) and its objective
    (to maximise: the blocks' objectives summed, as :class:`aisle.solvers.chain.Chain` reports it)
    into ``objective[0]``, starting from the plan ``plan`` (T, 3, scaled); a status code (:data:`OK`
    when solved)."""
    T = plan.shape[0]
    z = np.empty((T, 4))
    if not _interior(plan, x0, spd, sc, z):
        return NO_INTERIOR
    g = np.empty((T, 4))
    D = np.empty((T, 4, 4))
    C = np.empty((T, 4, 4))
    dz = np.empty((T, 4))
    trial = np.empty((T, 4))
    m = T * (5.0 + users.shape[0] + 1.0)
    tt = 1.0
    last = np.empty((T, 4))  # the last centre, and whether its gap is within _GAP_ACCEPT
    last_ok, last_F = False, 0.0
    for _outer in range(60):
        centred = False
        F = 0.0
        bad = False
        for _inner in range(80):
            phi, F = _phi(z, x0, tt, users, irs, kB, fG, fR, slope, interf, c0, y2, wq, wc, wi, spd, sc, g, D, C, True)
            if not math.isfinite(phi):  # a start outside the barrier's domain (rounding at a boundary)
                return NO_INTERIOR
            if not _block_solve(D, C, g, dz):
                bad = True
                break
            dec = 0.0
            for t in range(T):
                for a in range(4):
                    dec -= g[t, a] * dz[t, a]
            if dec < -_DEC_BAND * max(1.0, abs(phi)):
                bad = True  # a Newton decrement below zero beyond round-off
                break
            if 0.5 * dec <= 1e-13 * max(1.0, abs(phi)):  # centred (a decrement of round-off size, either sign)
                centred = True
                break
            alpha = 1.0
            while True:
                for t in range(T):
                    for a in range(4):
                        trial[t, a] = z[t, a] + alpha * dz[t, a]
                phi_t, _ = _phi(
                    trial, x0, tt, users, irs, kB, fG, fR, slope, interf, c0, y2, wq, wc, wi, spd, sc, g, D, C, False
                )
                if phi_t <= phi - 0.25 * alpha * dec:
                    break
                alpha *= 0.5
                if alpha < 1e-12:
                    break
            if alpha < 1e-12:
                centred = True
                break
            for t in range(T):
                for a in range(4):
                    z[t, a] = trial[t, a]
        if bad or not centred:
            if not last_ok:
                return BAD_STEP if bad else NO_CONVERGENCE
            for t in range(T):  # the last centre is accurate enough (_GAP_ACCEPT)
                for a in range(3):
                    out[t, a] = last[t, a]
            objective[0] = -last_F
            return OK
        if m / tt <= 1e-10 * max(1.0, abs(F)):
            for t in range(T):
                for a in range(3):
                    out[t, a] = z[t, a]
            objective[0] = -F
            return OK
        last_ok, last_F = m / tt <= _GAP_ACCEPT * max(1.0, abs(F)), F
        for t in range(T):
            for a in range(4):
                last[t, a] = z[t, a]
        tt *= 20.0
    return NO_CONVERGENCE


class ChainKernel:
    """:func:`chain_step` behind the interface :func:`aisle.solvers.compiled.solve` takes (the
    planner's ``fast`` path; :class:`aisle.solvers.chain.Chain` is the Clarabel one): :meth:`set`
    takes the block Parameters of :func:`aisle.slot.position.restriction` with a leading slot
    axis, :meth:`set_start` the fixed start and :meth:`set_plan` the current positions (the
    expansion point, from which the method starts); :meth:`run` leaves ``values["L"]`` (T, 3)."""

    def __init__(self, t_slots: int, exact: bool):
        self.T, self.exact = t_slots, exact
        self.p: dict[str, np.ndarray] = {}
        self.start = np.zeros(3)
        self.plan = np.zeros((t_slots, 3))
        self.values: dict[str, np.ndarray] = {}
        self.solve_time_s = 0.0
        self.status = OK
        self.objective = float("nan")

    def set(self, **values) -> None:
        for name, value in values.items():
            v = np.asarray(value, dtype=float)
            if v.ndim == 0:
                v = np.full(self.T, float(v))
            if v.shape[0] != self.T:
                raise ValueError(f"parameter {name!r}: shape {v.shape} for T = {self.T}")
            self.p[name] = np.ascontiguousarray(v)

    def set_start(self, value) -> None:
        self.start = np.asarray(value, dtype=float).reshape(3)

    def set_plan(self, positions) -> None:
        self.plan = np.ascontiguousarray(np.asarray(positions, dtype=float).reshape(self.T, 3))

    def run(self, mode: str = "fast") -> str:
        import time

        p, T = self.p, self.T
        if self.exact:
            spd = np.column_stack([p["two_y0"], p["y0sq"], p["vlin"], p["vsq"]])
        else:
            spd = np.column_stack([p["v0"], p["v0sq"], np.zeros((T, 2))])
        sc = np.array(
            [
                p["step"][0],
                p["zmin"][0],
                p["zmax"][0],
                p["tau_l"][0],
                p["vmin"][0] if "vmin" in p else 0.0,
                1.0 if self.exact else 0.0,
            ]
        )
        out, objective = np.empty((T, 3)), np.zeros(1)
        t0 = time.perf_counter()
        self.status = chain_step(
            self.plan,
            self.start,
            np.ascontiguousarray(p["users"][0]),
            p["irs"],
            p["kB"],
            p["fG"],
            p["fR"],
            p["slope"],
            p["interf"],
            p["c0"],
            p["y2"],
            p["w_quad"],
            p["w_cube"],
            p["w_ind"],
            np.ascontiguousarray(spd),
            sc,
            out,
            objective,
        )
        self.solve_time_s = time.perf_counter() - t0
        if self.status != OK:
            return {
                NO_INTERIOR: "kernel:no_interior",
                NO_CONVERGENCE: "kernel:no_convergence",
                BAD_STEP: "kernel:bad_step",
            }[self.status]
        self.values = {"L": out}
        self.objective = float(objective[0])
        return "optimal"
