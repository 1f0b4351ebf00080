"""The traversal (the expert step; docs/model.md, the traversal): every association allowed by C1-C3
through one slot, the best kept."""

from __future__ import annotations

import dataclasses

import numpy as np

from ..config import Scenario
from ..model.associations import all_associations, best_index
from .run import run_slot

__all__ = ["traverse", "Traversal"]


@dataclasses.dataclass
class Traversal:
    """Outcome of :func:`traverse`: every association's slot record and the best one.

    Attributes
    ----------
    best : int
        Index into ``assocs`` of the association kept (:func:`best_index`).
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


def traverse(scenario: Scenario, uav_xyz: np.ndarray, prev_velocity: np.ndarray | None, **slot_kwargs) -> Traversal:
    """The expert (traversal) step: run the slot for every association allowed by C1-C3 and keep
    the best EE (docs/model.md, the traversal) among those that meet the rate floor
    (:func:`aisle.model.associations.best_index`). ``slot_kwargs`` go to :func:`aisle.slot.run.run_slot`.

    Returns
    -------
    Traversal
    """
    assocs = all_associations(scenario)
    records = [run_slot(scenario, uav_xyz, prev_velocity, a, **slot_kwargs) for a in assocs]
    best = best_index([r.ee for r in records], [r.min_rate_met for r in records])
    return Traversal(best=best, assocs=assocs, records=records)
