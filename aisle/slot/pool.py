"""Slots solved on worker processes: a traversal's associations on both cores.

A :class:`SlotPool` keeps ``workers`` processes alive (loky's executor, as joblib uses it: no
``if __name__ == "__main__":`` guard needed), each holding the scenario and its own compiled
subproblems; :meth:`SlotPool.map` hands each worker one contiguous chunk of the jobs and returns the
records in job order. A solve depends on its data alone
(:mod:`aisle.solvers`), so the records equal those of the same jobs run in the calling process.
"""

from __future__ import annotations

from joblib.externals.loky import ProcessPoolExecutor

from ..config import Scenario

__all__ = ["SlotPool"]

_WORKER: dict = {}


def _init(scenario: Scenario) -> None:
    _WORKER["scenario"] = scenario


def _run(jobs: list[tuple]) -> list:
    from .run import run_fixed_slot, run_slot

    sc = _WORKER["scenario"]
    out = []
    for kind, uav, other, assoc, p3_method, order, start in jobs:
        fn = run_slot if kind == "p2" else run_fixed_slot
        out.append(fn(sc, uav, other, assoc, p3_method=p3_method, order=order, start=start))
    return out


class SlotPool:
    """Worker processes for slot jobs.

    Parameters
    ----------
    scenario : Scenario
    workers : int

    A job is ``("p2", L[t], last velocity or None, assoc, p3_method, order, start)`` for
    :func:`aisle.slot.run_slot`, or ``("fixed", L[t], position, assoc, p3_method, order, start)`` for
    :func:`aisle.slot.run_fixed_slot` (``order`` and ``start`` may be None).
    """

    def __init__(self, scenario: Scenario, workers: int = 2):
        if workers < 1:
            raise ValueError(f"workers: must be >= 1 (got {workers})")
        self.scenario, self.workers = scenario, workers
        self._ex = ProcessPoolExecutor(workers, initializer=_init, initargs=(scenario,))

    def map(self, jobs: list[tuple]) -> list:
        """Run ``jobs`` in one contiguous chunk per worker (one round trip each); records in job order."""
        bounds = [round(k * len(jobs) / self.workers) for k in range(self.workers + 1)]
        futures = [self._ex.submit(_run, jobs[a:b]) for a, b in zip(bounds[:-1], bounds[1:]) if b > a]
        return [rec for f in futures for rec in f.result()]

    def close(self) -> None:
        self._ex.shutdown(wait=True)

    def __enter__(self) -> "SlotPool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
