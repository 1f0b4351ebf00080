"""Composite UAV-user channel through the direct link and one segmented IRS (eqs. 1-12).

All functions broadcast over leading batch dimensions: ``uav_xyz`` of shape (..., 3) and an
association ``assoc`` of shape (N,) or (..., N) give per-user arrays of shape (..., N).
An association is an int array: ``assoc[i]`` is the IRS serving user i (C1-C2 hold by
construction; C3 is checked by :func:`rows_per_user`).

Conventions (docs/model.md, channel): the LoS part (eq. 9) is the design channel; with the optimal phases
(Theorem 1) the reflected amplitude adds coherently over the J_I x J_{s,i} elements user i
holds, so eq. (12) carries J_I J_{s,i} (the paper's J_b J_{s,i} is a slip).
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from ..config import Scenario

__all__ = [
    "irs_load",
    "rows_per_user",
    "GainCoefficients",
    "gain_coefficients",
    "gain_terms",
    "gain_tangent",
    "link_distances",
    "composite_gain",
    "gain_parts",
    "composite_gain_explicit",
    "steering_vector",
]


def irs_load(assoc: np.ndarray, n_irs: int) -> np.ndarray:
    """Users served by each IRS, sum_i alpha_{s,i}.

    Parameters
    ----------
    assoc : int ndarray, shape (..., N)
    n_irs : int
        S.

    Returns
    -------
    int ndarray, shape (..., S)
    """
    assoc = np.asarray(assoc)
    return (assoc[..., None, :] == np.arange(n_irs)[:, None]).sum(axis=-1)


def rows_per_user(scenario: Scenario, assoc: np.ndarray) -> np.ndarray:
    """Rows J_{s,i} = floor(J_b / n_s) that user i gets from its IRS (docs/model.md, channel; C3).

    Parameters
    ----------
    scenario : Scenario
    assoc : int ndarray, shape (..., N)

    Returns
    -------
    int ndarray, shape (..., N)

    Raises
    ------
    ValueError
        If an entry is not a valid IRS index, or an IRS serves more users than it has rows (C3).
    """
    assoc = _check_assoc(scenario, assoc)
    load = irs_load(assoc, scenario.n_irs)
    if np.any(load > scenario.rows):
        raise ValueError(f"assoc: an IRS serves {load.max()} users but has {scenario.rows} rows (C3)")
    n_s = np.take_along_axis(load, assoc, axis=-1)
    return scenario.rows // n_s


def _check_assoc(scenario: Scenario, assoc: np.ndarray) -> np.ndarray:
    assoc = np.asarray(assoc)
    if not np.issubdtype(assoc.dtype, np.integer):
        raise ValueError(f"assoc: must be an integer array of IRS indices (got dtype {assoc.dtype})")
    if assoc.shape[-1:] != (scenario.n_users,):
        raise ValueError(f"assoc: last axis must have N={scenario.n_users} entries (got shape {assoc.shape})")
    if np.any((assoc < 0) | (assoc >= scenario.n_irs)):
        raise ValueError(f"assoc: IRS indices must lie in [0, {scenario.n_irs - 1}] (C1-C2)")
    return assoc


class GainCoefficients(NamedTuple):
    """Coefficients of eq. (24): |Q_i|^2 = a/G^xi + b/R^2 + d/(G^(xi/2) R).

    G = d_i^UG and R = d_s^UR of the user's IRS. Each field has shape (..., N).
    ``xi`` is the UAV-user path-loss exponent (a float).
    """

    a: np.ndarray
    b: np.ndarray
    d: np.ndarray
    xi: float


def gain_coefficients(scenario: Scenario, assoc: np.ndarray) -> GainCoefficients:
    """The constants of eq. (24) (A, B, D in the paper) for an association.

    a = beta gamma_UG/(gamma_UG+1);
    b = A^2 beta^2 (J_I J_si)^2 kappa_RG / d_RG^xi_RG;
    d = 2 A beta^{3/2} J_I J_si sqrt(kappa_UG kappa_RG) / d_RG^{xi_RG/2}.
    They depend on the association only, not on the UAV position.

    Parameters
    ----------
    scenario : Scenario
    assoc : int ndarray, shape (..., N)

    Returns
    -------
    GainCoefficients
        Fields of shape (..., N); units W/W m^xi (a), W/W m^2 (b), W/W m^(1+xi/2) (d). For one
        association (shape (N,)) they are computed once per scenario and association and returned
        read-only.
    """
    assoc = np.asarray(assoc)
    if assoc.ndim == 1 and np.issubdtype(assoc.dtype, np.integer):
        return _one_association(scenario, tuple(int(k) for k in assoc))
    return _coefficients(scenario, assoc)


@lru_cache(maxsize=4096)
def _one_association(scenario: Scenario, assoc: tuple) -> GainCoefficients:
    coef = _coefficients(scenario, np.array(assoc))
    for arr in coef[:3]:
        arr.setflags(write=False)
    return coef


def _coefficients(scenario: Scenario, assoc: np.ndarray) -> GainCoefficients:
    elements = scenario.cols * rows_per_user(scenario, assoc)  # J_I J_si
    kappa_ug = scenario.rician_ug / (scenario.rician_ug + 1.0)
    kappa_rg = scenario.rician_rg / (scenario.rician_rg + 1.0)
    d_rg = np.linalg.norm(scenario.irs_xyz[:, None, :] - scenario.users_xyz[None, :, :], axis=-1)  # (S, N)
    d_rg_user = d_rg[assoc, np.arange(scenario.n_users)]  # (..., N)
    beta, amp, xi_rg = scenario.beta, scenario.amplitude, scenario.pathloss_exp_rg
    a = np.broadcast_to(beta * kappa_ug, assoc.shape).astype(float)
    b = (amp * beta * elements) ** 2 * kappa_rg / d_rg_user**xi_rg
    d = 2.0 * amp * beta**1.5 * elements * np.sqrt(kappa_ug * kappa_rg) / d_rg_user ** (xi_rg / 2.0)
    return GainCoefficients(a, b, d, scenario.pathloss_exp_ug)


def link_distances(scenario: Scenario, uav_xyz: np.ndarray, assoc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """UAV-user distances d_i^UG and UAV-IRS distances d_s^UR of each user's IRS.

    Parameters
    ----------
    scenario : Scenario
    uav_xyz : ndarray, shape (..., 3)
        UAV positions (m).
    assoc : int ndarray, shape (N,) or (..., N)

    Returns
    -------
    d_ug, d_ur : ndarray, shape (..., N)
        Distances (m).
    """
    uav = np.asarray(uav_xyz, dtype=float)[..., None, :]  # (..., 1, 3)
    to_user = uav - scenario.users_xyz  # (..., N, 3)
    to_irs = uav - scenario.irs_xyz[np.asarray(assoc)]
    d_ug = np.sqrt(np.einsum("...k,...k->...", to_user, to_user))  # (..., N)
    d_ur = np.sqrt(np.einsum("...k,...k->...", to_irs, to_irs))
    d_ug, d_ur = np.broadcast_arrays(d_ug, d_ur)
    return d_ug, d_ur


def gain_parts(scenario: Scenario, uav_xyz: np.ndarray, assoc: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The three terms of eq. (12): direct, reflected and cross, each of shape (..., N) (W/W)."""
    coef = gain_coefficients(scenario, assoc)
    d_ug, d_ur = link_distances(scenario, uav_xyz, assoc)
    return gain_terms(coef, d_ug, d_ur)


def gain_terms(coef: GainCoefficients, d_ug: np.ndarray, d_ur: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eq. (24) at given distances: a/G^xi, b/R^2, d/(G^(xi/2) R), each of shape (..., N)."""
    xi = coef.xi
    return coef.a / d_ug**xi, coef.b / d_ur**2, coef.d / (d_ug ** (xi / 2.0) * d_ur)


def gain_tangent(
    coef: GainCoefficients, d_ug: np.ndarray, d_ur: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eq. (24)'s gain a/G^xi + b/R^2 + d/(G^(xi/2) R) at G = ``d_ug``, R = ``d_ur`` and its partial
    derivatives in G and R (eq. 28's tangent plane), each of shape (..., N): W/W, W/W per m."""
    a, b, d, xi = coef
    value = a / d_ug**xi + b / d_ur**2 + d / (d_ug ** (xi / 2) * d_ur)
    d_g = -xi * a / d_ug ** (xi + 1) - (xi / 2) * d / (d_ug ** (xi / 2 + 1) * d_ur)
    d_r = -2 * b / d_ur**3 - d / (d_ug ** (xi / 2) * d_ur**2)
    return value, d_g, d_r


def composite_gain(
    scenario: Scenario, uav_xyz: np.ndarray, assoc: np.ndarray, coef: GainCoefficients | None = None
) -> np.ndarray:
    """Composite LoS channel power gain |Q_i|^2 with optimal IRS phases, eq. (12).

    Batched: ``uav_xyz`` (..., 3) and ``assoc`` (N,) or (..., N) broadcast, so a grid of
    positions, a set of associations, or both are evaluated in one call.

    Parameters
    ----------
    scenario : Scenario
    uav_xyz : ndarray, shape (..., 3)
        UAV positions (m).
    assoc : int ndarray, shape (N,) or (..., N)
        IRS index of each user.
    coef : GainCoefficients, optional
        :func:`gain_coefficients` of ``assoc`` if already at hand (they do not depend on the
        position; solvers compute them once per slot).

    Returns
    -------
    ndarray, shape (..., N)
        |Q_i|^2 (linear power gain, W/W).
    """
    coef = gain_coefficients(scenario, assoc) if coef is None else coef
    direct, reflected, cross = gain_terms(coef, *link_distances(scenario, uav_xyz, assoc))
    return direct + reflected + cross


# ------------------------------------------------------------------------------------------
# Explicit form: steering vectors (eqs. 3, 5), phase matrix (eqs. 6, 10), eqs. (1), (2), (4), (7)-(9)
# ------------------------------------------------------------------------------------------
def steering_vector(
    n_cols: int, n_rows: int, psi_col: float, psi_row: float, spacing_m: float, wavelength_m: float
) -> np.ndarray:
    """UPA response of eqs. (3) and (5): a_cols(psi_col) kron a_rows(psi_row).

    ``psi_col`` is sin(theta) cos(phi) and ``psi_row`` sin(theta) sin(phi). Element (m, n)
    sits at flat index m * n_rows + n and has phase -2 pi D (m psi_col + n psi_row) / lambda.

    Returns
    -------
    complex ndarray, shape (n_cols * n_rows,)
    """
    k = 2.0 * np.pi * spacing_m / wavelength_m
    col = np.exp(-1j * k * np.arange(n_cols) * psi_col)
    row = np.exp(-1j * k * np.arange(n_rows) * psi_row)
    return np.kron(col, row)


def _horizontal_angles(dx: float, dy: float) -> tuple[float, float]:
    """(sin phi, cos phi) of a horizontal offset; the angle is arbitrary when the offset is 0."""
    rho = np.hypot(dx, dy)
    if rho == 0.0:
        return 0.0, 1.0
    return dx / rho, dy / rho


def composite_gain_explicit(
    scenario: Scenario,
    uav_xyz: np.ndarray,
    assoc: np.ndarray,
    phases: Sequence[np.ndarray] | None = None,
    nlos_rng: np.random.Generator | None = None,
) -> np.ndarray:
    """|O_i|^2 from the element-level model, eqs. (1)-(9).

    With ``phases=None`` the phases are the optimum of Theorem 1 (eq. 10 as mended in docs/model.md, channel:
    phi_mn = arg h_RG,mn - arg h_UR,mn); with ``nlos_rng=None`` only the LoS parts are kept
    (eq. 9), and the result equals :func:`composite_gain`.

    Parameters
    ----------
    scenario : Scenario
    uav_xyz : ndarray, shape (3,)
        One UAV position (m).
    assoc : int ndarray, shape (N,)
    phases : sequence of N real ndarrays, optional
        User i's phase shifts (rad), each of length J_I * J_{s,i} in the order of
        :func:`steering_vector`.
    nlos_rng : numpy Generator, optional
        Draw the Rician NLoS parts of eqs. (1) and (4) (CN(0, 1) entries) from it: a Monte Carlo
        view, never the design channel.

    Returns
    -------
    ndarray, shape (N,)
        Power gains (W/W).
    """
    uav = np.asarray(uav_xyz, dtype=float)
    assoc = np.asarray(assoc)
    if uav.shape != (3,) or assoc.ndim != 1:
        raise ValueError("composite_gain_explicit takes one position (3,) and one association (N,)")
    j_rows = rows_per_user(scenario, assoc)
    beta, lam, dsp = scenario.beta, scenario.wavelength_m, scenario.spacing_m
    g_ug, g_rg = scenario.rician_ug, scenario.rician_rg
    out = np.empty(scenario.n_users)
    for i in range(scenario.n_users):
        s = int(assoc[i])
        user, irs = scenario.users_xyz[i], scenario.irs_xyz[s]
        d_ug = np.linalg.norm(uav - user)
        d_ur = np.linalg.norm(uav - irs)
        d_rg = np.linalg.norm(irs - user)
        # eq. (1): direct link, LoS phase 0
        nlos_ug = _cn(nlos_rng, ()) if nlos_rng is not None else 0.0
        h_direct = np.sqrt(beta / d_ug**scenario.pathloss_exp_ug) * (
            np.sqrt(g_ug / (g_ug + 1.0)) + np.sqrt(1.0 / (g_ug + 1.0)) * nlos_ug
        )
        # eq. (3): UAV -> IRS angles
        sin_t_ur = (uav[2] - irs[2]) / d_ur
        sin_p_ur, cos_p_ur = _horizontal_angles(irs[0] - uav[0], uav[1] - irs[1])
        h_ur = steering_vector(scenario.cols, j_rows[i], sin_t_ur * cos_p_ur, sin_t_ur * sin_p_ur, dsp, lam)
        # eq. (5): IRS -> user angles
        sin_t_rg = irs[2] / d_rg
        sin_p_rg, cos_p_rg = _horizontal_angles(user[0] - irs[0], user[1] - irs[1])
        h_rg = steering_vector(scenario.cols, j_rows[i], sin_t_rg * cos_p_rg, sin_t_rg * sin_p_rg, dsp, lam)
        # eqs. (2), (4)
        big_h_ur = np.sqrt(beta / d_ur**2) * h_ur
        nlos_rg = _cn(nlos_rng, h_rg.shape) if nlos_rng is not None else 0.0
        big_h_rg = np.sqrt(beta / d_rg**scenario.pathloss_exp_rg) * (
            np.sqrt(g_rg / (g_rg + 1.0)) * h_rg + np.sqrt(1.0 / (g_rg + 1.0)) * nlos_rg
        )
        # eqs. (6), (10): phase matrix
        if phases is None:
            phi = np.angle(h_rg) - np.angle(h_ur)
        else:
            phi = np.asarray(phases[i], dtype=float)
            if phi.shape != h_ur.shape:
                raise ValueError(f"phases[{i}]: must have {h_ur.size} entries (J_I x J_si)")
        # eq. (7): A (H_RG)^H Phi H_UR, Phi diagonal
        h_cascade = scenario.amplitude * np.sum(np.conj(big_h_rg) * np.exp(1j * phi) * big_h_ur)
        out[i] = np.abs(h_direct + h_cascade) ** 2  # eq. (8)
    return out


def _cn(rng: np.random.Generator, shape) -> np.ndarray:
    """Circularly symmetric complex Gaussian CN(0, 1) samples."""
    return (rng.standard_normal(shape) + 1j * rng.standard_normal(shape)) / np.sqrt(2.0)
