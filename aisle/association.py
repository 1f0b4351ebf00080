"""IRS-user associations: the action set of P1 (C1-C3)."""

from __future__ import annotations

import itertools

import numpy as np

from .channel import irs_load
from .config import Scenario

__all__ = ["all_associations"]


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
