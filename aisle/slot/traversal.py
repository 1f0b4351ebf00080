"""The traversal (the expert step; docs/model.md, the traversal): associations through one slot,
the best kept. Either every one of the S^N (``exhaustive``) or a coordinate ascent over users
(``local``), whose cost grows as N (S - 1) per pass instead of S^N; ``auto`` (the default) is
exhaustive while S^N <= :data:`aisle.config.scenario.AUTO_EXHAUSTIVE_MAX`.

The coordinate ascent (:func:`coordinate_ascent`) starts from the best of its starts (the last
slot's association, and each single-IRS one: every user on IRS s), then visits the users in turn:
user i tries each other IRS with the others held, and takes the best of them if it beats the
incumbent by more than the tie band (:func:`aisle.model.decide.better`; so no move repeats and
the search ends); it stops after a pass over all users that moved none. Every candidate it
evaluates gets P2 and P3 as the exhaustive traversal's candidates do, and is compared as
:func:`aisle.model.associations.best_index` compares them: meeting the rate floor first, then the
slot EE.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np

from ..config import Scenario
from ..config.scenario import AUTO_EXHAUSTIVE_MAX
from ..model.associations import all_associations, best_index
from ..model.decide import better_met
from .run import run_slot

__all__ = ["traverse", "Traversal", "search_kind", "coordinate_ascent", "Ascent", "single_irs_starts"]


def search_kind(scenario: Scenario) -> str:
    """``"exhaustive"`` or ``"local"``: the search ``scenario.traversal_search`` asks for, ``auto``
    resolved by the size of the association set."""
    kind = scenario.traversal_search
    if kind == "auto":
        return "exhaustive" if scenario.n_irs**scenario.n_users <= AUTO_EXHAUSTIVE_MAX else "local"
    return kind


def single_irs_starts(n_users: int, n_irs: int) -> np.ndarray:
    """The S associations that put every user on one IRS, shape (S, N)."""
    return np.repeat(np.arange(n_irs)[:, None], n_users, axis=1)


@dataclasses.dataclass
class Ascent:
    """Outcome of :func:`coordinate_ascent`.

    Attributes
    ----------
    assoc : int ndarray, shape (N,)
        The association kept.
    ee : float
        Its slot EE (bit/J/Hz).
    met : bool
        Whether its powers meet the rate floor.
    evaluated : int
        Distinct associations evaluated (the starts included).
    passes : int
        Passes over the users (the last one moved none).
    """

    assoc: np.ndarray
    ee: float
    met: bool
    evaluated: int
    passes: int


def coordinate_ascent(
    evaluate: Callable[[np.ndarray], list[tuple[float, bool]]],
    n_irs: int,
    starts: np.ndarray,
) -> Ascent:
    """The local traversal: coordinate ascent over users from the best of ``starts``.

    Parameters
    ----------
    evaluate : callable
        Takes associations, int ndarray (K, N), and returns each one's (slot EE, rate floor met);
        called once for the starts and once per user visited, with the candidates not yet
        evaluated (so a batch can run on a worker pool).
    n_irs : int
        S.
    starts : int ndarray, shape (K0, N)
        Where to start; ties among them go to the first.

    Returns
    -------
    Ascent
    """
    starts = np.atleast_2d(np.asarray(starts, dtype=int))
    seen: dict[bytes, tuple[float, bool]] = {}

    def values(cands: np.ndarray) -> list[tuple[float, bool]]:
        keys = [c.tobytes() for c in cands]
        todo = {k: c for k, c in zip(keys, cands, strict=True) if k not in seen}  # new ones, each once
        if todo:
            for k, v in zip(todo, evaluate(np.array(list(todo.values()))), strict=True):
                seen[k] = (float(v[0]), bool(v[1]))
        return [seen[k] for k in keys]

    def pick(cands: np.ndarray) -> tuple[np.ndarray, tuple[float, bool]]:
        vals = values(cands)
        k = best_index([v[0] for v in vals], [v[1] for v in vals])
        return cands[k].copy(), vals[k]

    cur, cur_v = pick(starts)
    n_users = starts.shape[1]
    passes = 0
    moved = True
    while moved:
        moved = False
        passes += 1
        for i in range(n_users):
            others = [s for s in range(n_irs) if s != cur[i]]
            if not others:
                continue
            cands = np.repeat(cur[None, :], len(others), axis=0)
            cands[:, i] = others
            best, best_v = pick(cands)
            if better_met(best_v[::-1], cur_v[::-1]):  # compared as (met, ee)
                cur, cur_v, moved = best, best_v, True
    return Ascent(assoc=cur, ee=cur_v[0], met=cur_v[1], evaluated=len(seen), passes=passes)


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
    """The exhaustive expert (traversal) step: run the slot for every association allowed by C1-C3
    and keep the best EE (docs/model.md, the traversal) among those that meet the rate floor
    (:func:`aisle.model.associations.best_index`). ``slot_kwargs`` go to :func:`aisle.slot.run.run_slot`.

    Returns
    -------
    Traversal
    """
    assocs = all_associations(scenario)
    records = [run_slot(scenario, uav_xyz, prev_velocity, a, **slot_kwargs) for a in assocs]
    best = best_index([r.ee for r in records], [r.min_rate_met for r in records])
    return Traversal(best=best, assocs=assocs, records=records)
