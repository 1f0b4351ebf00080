"""IRS-user associations: the action set of P1 (C1-C3)."""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np

from .channel import irs_load
from .config import Scenario

__all__ = ["all_associations", "traverse", "Traversal"]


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


@dataclasses.dataclass
class Traversal:
    """Outcome of :func:`traverse`: every association's slot record and the best one.

    Attributes
    ----------
    best : int
        Index into ``assocs`` of the highest-EE association.
    assocs : int ndarray, shape (K, N)
    records : list of SlotRecord
    """

    best: int
    assocs: np.ndarray
    records: list

    @property
    def best_assoc(self) -> np.ndarray:
        return self.assocs[self.best]

    @property
    def best_record(self):
        return self.records[self.best]


def traverse(scenario: Scenario, uav_xyz: np.ndarray, prev_velocity: np.ndarray | None,
             **slot_kwargs) -> Traversal:
    """The expert (traversal) step: run the slot for every association allowed by C1-C3 and keep
    the best EE (SPEC §7). ``slot_kwargs`` go to :func:`aisle.slot.run_slot`.

    Returns
    -------
    Traversal
    """
    from .slot import run_slot

    assocs = all_associations(scenario)
    records = [run_slot(scenario, uav_xyz, prev_velocity, a, **slot_kwargs) for a in assocs]
    best = int(np.argmax([r.ee for r in records]))
    return Traversal(best=best, assocs=assocs, records=records)
