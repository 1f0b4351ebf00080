"""Quantities over a grid of UAV positions, for heat maps and for checking solvers by search."""

from __future__ import annotations

import dataclasses

import numpy as np

from ..config import Scenario
from ..model.associations import all_associations
from ..model.channel import gain_parts
from ..model.noma import order_by_gain, sum_rate

__all__ = ["AltitudeMap", "best_association_map", "grid_positions"]


def grid_positions(scenario: Scenario, grid_n: int, altitude_m: float) -> np.ndarray:
    """A grid_n x grid_n grid over the area at one altitude, shape (grid_n, grid_n, 3) (m).

    Index [iy, ix] holds (x[ix], y[iy], altitude_m).
    """
    if grid_n < 2:
        raise ValueError(f"grid_n: must be >= 2 (got {grid_n})")
    x = np.linspace(0.0, scenario.area_m[0], grid_n)
    y = np.linspace(0.0, scenario.area_m[1], grid_n)
    xx, yy = np.meshgrid(x, y)
    return np.stack([xx, yy, np.full_like(xx, float(altitude_m))], axis=-1)


@dataclasses.dataclass(frozen=True)
class AltitudeMap:
    """Best-association quantities over a grid at one altitude.

    Attributes
    ----------
    positions : ndarray, shape (G, G, 3)
        Grid (m); [iy, ix] is (x[ix], y[iy], z).
    sum_rate : ndarray, shape (G, G)
        Sum rate of the best association with equal powers p_max/N and the ascending-gain order
        (bit/s/Hz).
    irs_share : ndarray, shape (G, G)
        For that association, the users' mean share of |Q_i|^2 owed to the IRS (the reflected
        and cross terms of eq. 12), in [0, 1].
    best : int ndarray, shape (G, G)
        Row of :func:`aisle.model.associations.all_associations` that wins.
    """

    positions: np.ndarray
    sum_rate: np.ndarray
    irs_share: np.ndarray
    best: np.ndarray


def best_association_map(scenario: Scenario, grid_n: int, altitude_m: float) -> AltitudeMap:
    """Evaluate every association at every grid point in one batched call (eqs. 12, 13)."""
    pos = grid_positions(scenario, grid_n, altitude_m)  # (G, G, 3)
    assoc = all_associations(scenario)  # (K, N)
    direct, reflected, cross = gain_parts(scenario, pos[:, :, None, :], assoc)  # (G, G, K, N)
    gains = direct + reflected + cross
    powers = np.full(scenario.n_users, scenario.p_max_w / scenario.n_users)
    rates = sum_rate(gains, powers, order_by_gain(gains), scenario.noise_w)  # (G, G, K)
    best = np.argmax(rates, axis=-1)
    pick = best[..., None, None]
    share = 1.0 - np.take_along_axis(direct / gains, pick, axis=-2)[..., 0, :].mean(axis=-1)
    return AltitudeMap(pos, np.take_along_axis(rates, best[..., None], axis=-1)[..., 0], share, best)
