"""The IRSs in their own near field: a spherical-wave element model beside the plane-wave one.

The model's channel (eqs. 3-12, :mod:`aisle.model.channel`) is plane-wave: every element of an
IRS sees the UAV and the user at the IRS's centre distance, and the phases of Theorem 1 (eq. 10)
are steering phases, linear in the element index. A 100 x 100 IRS of lambda/2 elements at
2.4 GHz is 6.25 m wide; its Fraunhofer distance 2 a^2 / lambda is about 625 m, more than any
distance in the 500 m area, so every link to an IRS is in its near field. Here each element is a
point of its own, and each path's amplitude and phase follow from its own length.

Geometry (the paper gives none; docs/model.md, near field): IRS s is a uniform planar array in a
vertical plane (a building's facade) centred at its site, its normal horizontal and pointing at
the users' centroid; J_I columns along the facade, J_b rows up it, spacing D. User i holds J_{s,i}
rows (:func:`aisle.model.channel.rows_per_user`), the IRS's users taking blocks of rows from the
bottom in the order of their index.

Two phase rules, both aligning the cascade with the direct path at the array's centre:

- ``"focus"``: each element cancels its own path's phase, so every cascaded term adds in phase:
  the best any phases can do, |O|^2 = (|h_d| + sum_e |c_e|)^2.
- ``"plane"``: eq. (10)'s rule as the plane-wave model designs it, for each user's own block of
  rows (its steering vectors of eqs. 3 and 5 span that block): the phase of each path taken to
  first order in the element's offset delta from the block's centre, d_e ~ d_c - u . delta (u the
  unit vector from that centre to the UAV or to the user), so linear in the element index; the
  second-order rest of each path length is left as a phase error.

The elements are isotropic and two-sided and nothing blocks a path, as eq. (12) assumes: a real
facade would shadow the half-space behind it and its elements radiate less off broadside, so the
view counts the slots in which the UAV or the served user is behind the facade
(:func:`behind_facade`) rather than model a pattern the paper does not have.

Amplitudes: |h_d| = sqrt(beta gamma_UG / ((gamma_UG + 1) d_UG^xi_UG)) as in eq. (1); each cascaded
term A sqrt(beta / d_UR,e^2) sqrt(beta gamma_RG / ((gamma_RG + 1) d_RG,e^xi_RG)) as in eqs. (2) and
(4), at the element's own distances. With one element, or far away, both rules give eq. (12).
"""

from __future__ import annotations

import numpy as np

from ..config import Scenario
from .channel import composite_gain, rows_per_user
from .noma import rates

__all__ = ["PHASE_RULES", "facade_axes", "element_offsets", "behind_facade", "near_field_gain", "near_field_episode"]

#: The phase rules of the module docstring.
PHASE_RULES = ("focus", "plane")


def facade_axes(scenario: Scenario, irs: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """IRS ``irs``'s normal (horizontal, towards the users' centroid), its horizontal axis along
    the facade and the vertical: three unit vectors, shape (3,) each."""
    towards = scenario.users_xyz[:, :2].mean(axis=0) - scenario.irs_xyz[irs, :2]
    rho = np.hypot(*towards)
    normal = np.array([*(towards / rho), 0.0]) if rho > 0 else np.array([0.0, 1.0, 0.0])
    up = np.array([0.0, 0.0, 1.0])
    return normal, np.cross(up, normal), up


def element_offsets(scenario: Scenario, irs: int, first_row: int, n_rows: int) -> np.ndarray:
    """Offsets (m) from IRS ``irs``'s centre of the elements in rows ``first_row`` to
    ``first_row + n_rows - 1`` (all J_I columns), column-major as :func:`steering_vector` orders
    them.

    Returns
    -------
    ndarray, shape (J_I * n_rows, 3)
    """
    _, along, up = facade_axes(scenario, irs)
    d = scenario.spacing_m
    cols = (np.arange(scenario.cols) - (scenario.cols - 1) / 2.0) * d
    rows = (np.arange(first_row, first_row + n_rows) - (scenario.rows - 1) / 2.0) * d
    return (cols[:, None, None] * along + rows[None, :, None] * up).reshape(-1, 3)


def behind_facade(scenario: Scenario, uav_xyz: np.ndarray, assoc: np.ndarray) -> np.ndarray:
    """Whether the UAV or user i is behind the facade of user i's IRS (on the side its normal
    points away from), per slot and user.

    Parameters
    ----------
    uav_xyz : ndarray, shape (T, 3)
    assoc : int ndarray, shape (T, N) or (N,)

    Returns
    -------
    bool ndarray, shape (T, N)
    """
    uav = np.atleast_2d(np.asarray(uav_xyz, dtype=float))
    assoc = np.broadcast_to(np.asarray(assoc), (len(uav), scenario.n_users))
    normals = np.array([facade_axes(scenario, s)[0] for s in range(scenario.n_irs)])  # (S, 3)
    n, c = normals[assoc], scenario.irs_xyz[assoc]  # (T, N, 3)
    uav_side = np.einsum("tnk,tnk->tn", uav[:, None, :] - c, n)
    user_side = np.einsum("tnk,tnk->tn", scenario.users_xyz[None] - c, n)
    return (uav_side <= 0) | (user_side <= 0)


def _first_rows(assoc: np.ndarray, n_rows: np.ndarray) -> np.ndarray:
    """Each user's first row: the users of one IRS take blocks from row 0 in their index order."""
    first = np.zeros(len(assoc), dtype=int)
    for i in range(len(assoc)):
        first[i] = sum(int(n_rows[k]) for k in range(i) if assoc[k] == assoc[i])
    return first


def near_field_gain(scenario: Scenario, uav_xyz: np.ndarray, assoc: np.ndarray, rule: str) -> np.ndarray:
    """|O_i|^2 with every element's own path (LoS parts, eq. 9), under phase ``rule``.

    Parameters
    ----------
    scenario : Scenario
    uav_xyz : ndarray, shape (T, 3)
        UAV positions (m).
    assoc : int ndarray, shape (T, N)
    rule : {"focus", "plane"}
        The phases (module docstring).

    Returns
    -------
    ndarray, shape (T, N)
        Power gains (W/W).
    """
    if rule not in PHASE_RULES:
        raise ValueError(f"rule: must be one of {PHASE_RULES}, got {rule!r}")
    uav = np.atleast_2d(np.asarray(uav_xyz, dtype=float))
    assoc = np.broadcast_to(np.asarray(assoc), (len(uav), scenario.n_users))
    k = 2.0 * np.pi / scenario.wavelength_m
    beta, amp, xi = scenario.beta, scenario.amplitude, scenario.pathloss_exp_rg
    los_ug = scenario.rician_ug / (scenario.rician_ug + 1.0)
    los_rg = scenario.rician_rg / (scenario.rician_rg + 1.0)
    out = np.empty(assoc.shape)
    cache: dict = {}
    for t in range(len(uav)):
        n_rows = rows_per_user(scenario, assoc[t])
        first = _first_rows(assoc[t], n_rows)
        for i in range(scenario.n_users):
            s, user = int(assoc[t, i]), scenario.users_xyz[i]
            key = (s, int(first[i]), int(n_rows[i]))
            if key not in cache:
                cache[key] = element_offsets(scenario, s, first[i], n_rows[i])
            delta = cache[key]  # offsets from the block's centre, which sits at the IRS's centre plus `lift`
            lift = delta.mean(axis=0)
            delta = delta - lift
            block = scenario.irs_xyz[s] + lift
            to_uav, to_user = uav[t] - block, user - block
            d_ur_c, d_rg_c = np.linalg.norm(to_uav), np.linalg.norm(to_user)
            d_ur = np.linalg.norm(to_uav - delta, axis=1)  # each element's own path lengths
            d_rg = np.linalg.norm(to_user - delta, axis=1)
            terms = amp * np.sqrt(beta / d_ur**2) * np.sqrt(beta * los_rg / d_rg**xi)
            direct = np.sqrt(beta * los_ug / np.linalg.norm(uav[t] - user) ** scenario.pathloss_exp_ug)
            if rule == "focus":
                cascade = terms.sum()
            else:  # the first-order path lengths the plane-wave phases compensate, less the true ones
                linear = d_ur_c - delta @ (to_uav / d_ur_c) + d_rg_c - delta @ (to_user / d_rg_c)
                cascade = np.sum(terms * np.exp(1j * k * (linear - (d_ur + d_rg))))
            out[t, i] = np.abs(direct + cascade) ** 2
    return out


def near_field_episode(
    scenario: Scenario,
    positions: np.ndarray,
    assoc: np.ndarray,
    order: np.ndarray,
    powers_w: np.ndarray,
    power_w: np.ndarray,
) -> dict[str, np.ndarray]:
    """A designed episode's slot EE (bit/J/Hz) re-evaluated with the same positions, associations,
    SIC orders and powers: under the model's plane-wave gain (eq. 12, ``model``: the design's own
    numbers) and under each phase rule of the spherical-wave element model; rates by eq. (13), the
    flight and transmit powers the design's. Their sums over the slots are total EEs.

    Parameters
    ----------
    positions : ndarray, shape (T, 3)
        Where each slot's rates are taken, L[t+1] (m).
    assoc, order : int ndarray, shape (T, N)
    powers_w : ndarray, shape (T, N)
        The designed transmit powers (W).
    power_w : ndarray, shape (T,)
        Each slot's total power, flight plus transmit (W).

    Returns
    -------
    dict
        ``model``, ``focus``, ``plane``: slot EE, shape (T,).
    """
    gains = {"model": composite_gain(scenario, positions, assoc)}
    gains.update({rule: near_field_gain(scenario, positions, assoc, rule) for rule in PHASE_RULES})
    return {name: rates(g, powers_w, order, scenario.noise_w).sum(axis=-1) / power_w for name, g in gains.items()}
