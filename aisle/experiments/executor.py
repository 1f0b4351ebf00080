"""One small executor for independent runs: joblib on this machine's cores (loky processes), or
joblib's Dask backend on a Dask cluster.

Every task runs with BLAS and torch on one thread (threadpoolctl, :func:`aisle.learning.loop`),
so its numbers do not depend on where it ran: serial, two local processes and a Dask cluster give
identical results (``tests/test_experiments.py`` checks a small sweep on a
``distributed.LocalCluster`` against the serial run).

The cluster is chosen by ``experiments.scheduler`` in params.yaml or the ``AISLE_DASK_SCHEDULER``
environment variable (a scheduler address such as ``tcp://10.0.0.5:8786``); the workers need the
project installed (``make install``) and this checkout's files at the same path, and must run in
the numeric mode: start each as ``aisle mode exec -- dask worker ADDRESS`` (a task on a worker
outside the mode fails with one line saying what differs, :mod:`aisle.numeric`).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable

__all__ = ["parallel_map", "scheduler_address"]


def scheduler_address(configured: str | None = None) -> str | None:
    """The Dask scheduler to use: $AISLE_DASK_SCHEDULER, else ``configured``, else None (local)."""
    return os.environ.get("AISLE_DASK_SCHEDULER") or configured or None


def _single_threaded(fn: Callable, item):
    """``fn(item)`` with BLAS on one thread, in a process that must be in the numeric mode (a worker
    started outside it, a remote Dask worker say, fails the task with the one line of
    :func:`aisle.numeric.require` rather than hand back numbers of other code paths)."""
    from threadpoolctl import threadpool_limits

    from ..numeric import require

    require("the result of a run computed on this worker")
    with threadpool_limits(1):
        return fn(item)


def parallel_map(
    fn: Callable,
    items: Iterable,
    workers: int = 1,
    scheduler: str | None = None,
    progress: bool = False,
    desc: str = "runs",
    on_result: Callable | None = None,
) -> list:
    """``[fn(item) for item in items]``, in parallel; results in item order.

    Parameters
    ----------
    fn : callable
        Importable (a module-level function), as process pools and Dask need.
    items : iterable
    workers : int
        Local processes (1: in this process).
    scheduler : str, optional
        A Dask scheduler address: run there instead (joblib's Dask backend).
    progress : bool
        A tqdm bar over finished items.
    on_result : callable(index, result), optional
        Called in this process as each result arrives (in item order), e.g. to save it at once.
    """
    from joblib import Parallel, delayed, parallel_config
    from tqdm.auto import tqdm

    items = list(items)
    bar = tqdm(total=len(items), desc=desc, unit="run", disable=not progress, leave=False)
    out = []

    def collect(results):
        for r in results:
            if on_result is not None:
                on_result(len(out), r)
            out.append(r)
            bar.update(1)
        return out

    try:
        if scheduler:
            from dask.distributed import Client

            with Client(scheduler), parallel_config(backend="dask", wait_for_workers_timeout=60):
                return collect(
                    Parallel(n_jobs=-1, return_as="generator")(delayed(_single_threaded)(fn, it) for it in items)
                )
        if workers <= 1 or len(items) <= 1:
            return collect(_single_threaded(fn, it) for it in items)
        return collect(
            Parallel(n_jobs=min(workers, len(items)), backend="loky", return_as="generator")(
                delayed(_single_threaded)(fn, it) for it in items
            )
        )
    finally:
        bar.close()
