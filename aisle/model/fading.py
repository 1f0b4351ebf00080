"""Rician fading around a design: the NLoS parts of eqs. (1) and (4), drawn for a fixed trajectory.

The designs use the LoS channel (eq. 9), as the paper does. Here the designed positions,
associations, orders, powers and (LoS-aligned) phases are kept and the channel is drawn with its
NLoS parts. With the phases of Theorem 1 every LoS term adds in phase, so user i's composite
channel is its LoS amplitude sqrt(|Q_i|^2) (eq. 12) plus a sum of independent circular Gaussians:
the direct link's NLoS part (eq. 1) and, through each of the M_i = J_I J_{s,i} elements, the
cascaded NLoS part of eq. (4) (a CN(0, 1) entry times unit-modulus steering and phase terms,
so the element sum is CN(0, M_i)). Hence

    O_i = sqrt(|Q_i|^2) + w_i,  w_i ~ CN(0, v_i),
    v_i = beta / ((gamma_UG + 1) d_UG^xi_UG) + A^2 beta^2 M_i / ((gamma_RG + 1) d_RG^xi_RG d_UR^2),

exactly (``tests/test_fading.py`` checks v_i against the element-level model,
:func:`aisle.model.channel.composite_gain_explicit`). |O_i|^2 is then a scaled noncentral
chi-square with two degrees of freedom: mean |Q_i|^2 + v_i, and P(|O_i|^2 < x) is the ncx2 CDF
at 2x/v_i with noncentrality 2|Q_i|^2/v_i. Rates follow eq. (13) with the designed order
(perfect SIC, as the paper's model assumes); the flight and transmit powers are the design's.
"""

from __future__ import annotations

import numpy as np

from ..config import Scenario
from .channel import composite_gain, link_distances, rows_per_user
from .noma import rates

__all__ = ["nlos_variance", "draw_gains", "faded_episode", "served"]


def nlos_variance(scenario: Scenario, uav_xyz: np.ndarray, assoc: np.ndarray) -> np.ndarray:
    """v_i of the module docstring: the power of user i's NLoS channel part (W/W).

    Parameters
    ----------
    scenario : Scenario
    uav_xyz : ndarray, shape (..., 3)
        UAV positions (m).
    assoc : int ndarray, shape (..., N)

    Returns
    -------
    ndarray, shape (..., N)
    """
    assoc = np.asarray(assoc)
    d_ug, d_ur = link_distances(scenario, uav_xyz, assoc)
    d_rg_all = np.linalg.norm(scenario.irs_xyz[:, None, :] - scenario.users_xyz[None, :, :], axis=-1)  # (S, N)
    d_rg = d_rg_all[assoc, np.arange(scenario.n_users)]
    elements = scenario.cols * rows_per_user(scenario, assoc)
    beta, amp = scenario.beta, scenario.amplitude
    direct = beta / ((scenario.rician_ug + 1.0) * d_ug**scenario.pathloss_exp_ug)
    cascade = amp**2 * beta**2 * elements / ((scenario.rician_rg + 1.0) * d_rg**scenario.pathloss_exp_rg * d_ur**2)
    return direct + cascade


def draw_gains(
    scenario: Scenario, uav_xyz: np.ndarray, assoc: np.ndarray, draws: int, rng: np.random.Generator
) -> np.ndarray:
    """``draws`` realisations of |O_i|^2 at each position and association (module docstring).

    Parameters
    ----------
    uav_xyz : ndarray, shape (T, 3)
    assoc : int ndarray, shape (T, N)
    draws : int
    rng : numpy Generator

    Returns
    -------
    ndarray, shape (draws, T, N)
        Power gains (W/W).
    """
    mu = np.sqrt(composite_gain(scenario, uav_xyz, assoc))  # (T, N)
    v = nlos_variance(scenario, uav_xyz, assoc)
    shape = (draws, *mu.shape)
    w = (rng.standard_normal(shape) + 1j * rng.standard_normal(shape)) * np.sqrt(v / 2.0)
    return np.abs(mu + w) ** 2


def faded_episode(
    scenario: Scenario,
    positions: np.ndarray,
    assoc: np.ndarray,
    order: np.ndarray,
    powers_w: np.ndarray,
    power_w: np.ndarray,
    draws: int,
    rng: np.random.Generator,
    r_min_bps_hz: float,
) -> dict[str, np.ndarray]:
    """A designed episode under ``draws`` NLoS draws.

    Parameters
    ----------
    positions : ndarray, shape (T, 3)
        Where each slot's rates are taken, L[t+1] (m).
    assoc, order : int ndarray, shape (T, N)
    powers_w : ndarray, shape (T, N)
        The designed transmit powers (W).
    power_w : ndarray, shape (T,)
        Each slot's total power, flight plus transmit (W): the denominator of the slot EE.
    draws : int
    rng : numpy Generator
    r_min_bps_hz : float
        The effective-throughput threshold R_min; a served user below it is in outage.

    Returns
    -------
    dict
        ``total_ee`` (draws,): the sum over slots of the slot EE (bit/J/Hz); ``outage`` (draws,):
        the share of served user-slots (the design gives the user power, :func:`served`) whose
        rate falls below R_min; ``rates`` (draws, T, N) (bit/s/Hz).
    """
    gains = draw_gains(scenario, positions, assoc, draws, rng)
    r = rates(gains, powers_w[None], order[None], scenario.noise_w)  # eq. (13), the designed order
    slot_ee = r.sum(axis=-1) / power_w[None]
    mask = served(powers_w)
    below = (r < r_min_bps_hz) & mask[None]
    outage = below.sum(axis=(1, 2)) / max(int(mask.sum()), 1)
    return {"total_ee": slot_ee.sum(axis=-1), "outage": outage, "rates": r}


def served(powers_w: np.ndarray) -> np.ndarray:
    """The user-slots a design serves: a transmit power above 1e-9 of the slot's total (P3 without
    a rate floor gives all power to one user, docs/model.md, so the others carry no rate to lose)."""
    p = np.asarray(powers_w, dtype=float)
    return p > 1e-9 * p.sum(axis=-1, keepdims=True)
