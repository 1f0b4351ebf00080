"""UAV power consumption (eq. 15 and Zeng's exact rotary-wing model) and energy efficiency.

docs/model.md (energy): eq. (15) is Zeng, Xu, Zhang (IEEE TWC 2019)'s rotary-wing model with the induced term
approximated by Pi v0 / V, which is infinite at hover. ``energy_model="paper"`` uses eq. (15)
with that term floored at the speed ``v_min_mps`` (Pi v0 / max(V, V_min)); ``"exact"`` uses
Zeng's induced term, finite at hover. Only horizontal speed enters, as in the paper.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..config import Scenario

__all__ = [
    "flight_power",
    "profile_parasite_power",
    "induced_power",
    "transmit_power",
    "total_power",
    "slot_energy_efficiency",
    "effective_throughput",
    "min_power_speed",
]


def _speed(velocity_xy: np.ndarray) -> np.ndarray:
    v = np.asarray(velocity_xy, dtype=float)
    if v.shape[-1:] != (2,):
        raise ValueError(f"velocity_xy: last axis must hold (v_x, v_y) (got shape {v.shape})")
    return np.linalg.norm(v, axis=-1)


def profile_parasite_power(scenario: Scenario, speed_mps: np.ndarray) -> np.ndarray:
    """Blade-profile and parasite terms of eq. (15), P0 (1 + 3V^2/U_tip^2) + d0 rho s A V^3 / 2 (W)."""
    v = np.asarray(speed_mps, dtype=float)
    s = scenario
    return s.p0_w * (1.0 + 3.0 * v**2 / s.u_tip_mps**2) + 0.5 * s.d0 * s.rho_kgpm3 * s.solidity * s.rotor_area_m2 * v**3


def induced_power(scenario: Scenario, speed_mps: np.ndarray, model: str | None = None) -> np.ndarray:
    """Induced term of the flight power (W).

    ``paper``: Pi v0 / max(V, V_min) (eq. 15 with the speed floor of docs/model.md, energy);
    ``exact``: Pi (sqrt(1 + V^4/(4 v0^4)) - V^2/(2 v0^2))^(1/2) (Zeng et al. 2019).
    """
    v = np.asarray(speed_mps, dtype=float)
    s = scenario
    model = model or s.energy_model
    if model == "paper":
        return s.pi_w * s.v0_mps / np.maximum(v, s.v_min_mps)
    if model == "exact":
        r = v**2 / (2.0 * s.v0_mps**2)
        # sqrt(1 + r^2) - r written as 1 / (sqrt(1 + r^2) + r): no cancellation at high speed
        return s.pi_w * np.sqrt(1.0 / (np.sqrt(1.0 + r**2) + r))
    raise ValueError(f"model: unknown energy model {model!r}; choose 'paper' or 'exact'")


def flight_power(scenario: Scenario, velocity_xy: np.ndarray, model: str | None = None) -> np.ndarray:
    """Propulsion power P_Y of a rotary-wing UAV at horizontal velocity v, eq. (15) (W).

    Parameters
    ----------
    scenario : Scenario
        Rotor constants and ``energy_model``.
    velocity_xy : ndarray, shape (..., 2)
        Horizontal velocity (m/s).
    model : {"paper", "exact"}, optional
        Overrides ``scenario.energy_model``.

    Returns
    -------
    ndarray, shape (...)
        Flight power (W).
    """
    v = _speed(velocity_xy)
    return profile_parasite_power(scenario, v) + induced_power(scenario, v, model)


def min_power_speed(scenario: Scenario, model: str | None = None) -> float:
    """Speed that minimises the flight power (m/s), by a bounded scalar search (cached)."""
    return _min_power_speed(scenario, model or scenario.energy_model)


@lru_cache(maxsize=256)
def _min_power_speed(scenario: Scenario, model: str) -> float:
    from scipy.optimize import minimize_scalar

    lo = scenario.v_min_mps if (model or scenario.energy_model) == "paper" else 0.0
    res = minimize_scalar(
        lambda v: float(profile_parasite_power(scenario, v) + induced_power(scenario, v, model)),
        bounds=(lo, max(scenario.v_max_mps, lo + 1.0)),
        method="bounded",
        options={"xatol": 1e-6},
    )
    return float(res.x)


def transmit_power(scenario: Scenario, powers_w: np.ndarray) -> np.ndarray:
    """Communication power P_M = eta sum_i p_i (W), shape (...)."""
    return scenario.eta * np.sum(np.asarray(powers_w, dtype=float), axis=-1)


def total_power(
    scenario: Scenario, velocity_xy: np.ndarray, powers_w: np.ndarray, model: str | None = None
) -> np.ndarray:
    """P_sum = P_M + P_Y (W)."""
    return transmit_power(scenario, powers_w) + flight_power(scenario, velocity_xy, model)


def slot_energy_efficiency(
    sum_rate_bps_hz: np.ndarray, flight_power_w: np.ndarray, transmit_power_w: np.ndarray
) -> np.ndarray:
    """Slot EE, sum_i R_i / (P_M + P_Y), the summand of eq. (16) (bit/J/Hz)."""
    return np.asarray(sum_rate_bps_hz, float) / (
        np.asarray(flight_power_w, float) + np.asarray(transmit_power_w, float)
    )


def effective_throughput(rates_bps_hz: np.ndarray, r_min_bps_hz: float) -> float:
    """Average effective throughput (1/T) sum_t sum_i R_i[t] 1(R_i[t] >= R_min) (docs/model.md, energy).

    Parameters
    ----------
    rates_bps_hz : ndarray, shape (T, N)
    r_min_bps_hz : float

    Returns
    -------
    float
        bit/s/Hz.
    """
    r = np.asarray(rates_bps_hz, float)
    if r.ndim != 2:
        raise ValueError(f"rates_bps_hz: must have shape (T, N) (got {r.shape})")
    return float(np.sum(r * (r >= r_min_bps_hz)) / r.shape[0])
