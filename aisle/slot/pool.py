"""Slots solved on worker processes: a traversal's associations on both cores.

A :class:`SlotPool` keeps ``workers`` processes alive (loky's executor, as joblib uses it: no
``if __name__ == "__main__":`` guard needed), each holding the scenario and its own compiled
subproblems; :meth:`SlotPool.map` hands each worker one contiguous chunk of the jobs and returns the
records in job order. A solve depends on its data alone (:mod:`aisle.solvers.compiled`), so the
records equal those of the same jobs run in the calling process.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from joblib.externals.loky import ProcessPoolExecutor

from ..config import Scenario
from .run import SlotRecord, run_fixed_slot, run_slot

__all__ = ["SlotJob", "SlotPool"]

_WORKER: dict = {}


class SlotJob(NamedTuple):
    """One slot to solve.

    Attributes
    ----------
    kind : {"p2", "fixed"}
        :func:`aisle.slot.run.run_slot` (P2 chooses the position) or
        :func:`aisle.slot.run.run_fixed_slot` (the position is given).
    uav : ndarray, shape (3,)
        L[t] (m).
    other : ndarray or None
        For ``p2`` the last slot's velocity (m/s, or None); for ``fixed`` the slot's position (m).
    assoc : int ndarray, shape (N,)
    p3_method : str
    order : int ndarray or None
        The order to keep (FSD).
    start : (order, powers_w) or None
        A warm start.
    """

    kind: str
    uav: np.ndarray
    other: np.ndarray | None
    assoc: np.ndarray
    p3_method: str
    order: np.ndarray | None
    start: tuple | None

    def run(self, scenario: Scenario) -> SlotRecord:
        fn = run_slot if self.kind == "p2" else run_fixed_slot
        return fn(
            scenario, self.uav, self.other, self.assoc, p3_method=self.p3_method, order=self.order, start=self.start
        )


def _init(scenario: Scenario) -> None:
    _WORKER["scenario"] = scenario


def _run(jobs: list[SlotJob]) -> list[SlotRecord]:
    return [job.run(_WORKER["scenario"]) for job in jobs]


class SlotPool:
    """Worker processes for slot jobs.

    Parameters
    ----------
    scenario : Scenario
    workers : int
    """

    def __init__(self, scenario: Scenario, workers: int = 2):
        if workers < 1:
            raise ValueError(f"workers: must be >= 1 (got {workers})")
        self.scenario, self.workers = scenario, workers
        self._ex = ProcessPoolExecutor(workers, initializer=_init, initargs=(scenario,))

    def map(self, jobs: list[SlotJob]) -> list[SlotRecord]:
        """Run ``jobs`` in one contiguous chunk per worker (one round trip each); records in job order."""
        bounds = [round(k * len(jobs) / self.workers) for k in range(self.workers + 1)]
        futures = [self._ex.submit(_run, jobs[a:b]) for a, b in zip(bounds[:-1], bounds[1:], strict=False) if b > a]
        return [rec for f in futures for rec in f.result()]

    def close(self) -> None:
        self._ex.shutdown(wait=True)

    def __enter__(self) -> SlotPool:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
