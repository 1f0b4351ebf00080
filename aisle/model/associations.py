"""IRS-user associations: the action set of P1 (C1-C3)."""

from __future__ import annotations

import itertools

import numpy as np

from ..config import Scenario
from .channel import irs_load
from .decide import TIE_RTOL, argmax_tied

__all__ = ["all_associations", "best_index"]


def all_associations(scenario: Scenario) -> np.ndarray:
    """Every association allowed by C1-C3, in lexicographic order.

    Each user picks one of S IRSs (C1-C2): S^N candidates (not N^S as the paper's text says),
    of which those loading an IRS with more than J_b users (C3) are dropped.

    Returns
    -------
    int ndarray, shape (K, N)
        Row k is an association: entry i is the IRS index of user i.
    """
    grid = np.array(list(itertools.product(range(scenario.n_irs), repeat=scenario.n_users)), dtype=int)
    keep = np.all(irs_load(grid, scenario.n_irs) <= scenario.rows, axis=-1)
    return grid[keep]


def best_index(ee: np.ndarray, floor_met: np.ndarray) -> int:
    """The traversal's pick among candidate associations (docs/model.md, the traversal; with the rate floor).

    The highest slot EE among those whose powers meet the rate floor ``noma.min_rate_bps_hz``
    (P3 reports it); if none meets it, the highest EE of all (P3 then gives each candidate its best
    split without the floor). With no floor every candidate meets it, so this is the plain argmax.
    EEs within :data:`aisle.model.decide.TIE_RTOL` (relative) of the best are ties, and ties go
    to the lowest index (:func:`aisle.model.decide.argmax_tied`).

    Parameters
    ----------
    ee : ndarray, shape (K,)
        Slot EE of each candidate (bit/J/Hz).
    floor_met : bool ndarray, shape (K,)
        Whether each candidate's powers give every user at least the floor.

    Returns
    -------
    int
    """
    ee = np.asarray(ee, dtype=float)
    met = np.asarray(floor_met, dtype=bool)
    return argmax_tied(np.where(met, ee, -np.inf) if met.any() else ee, TIE_RTOL)
