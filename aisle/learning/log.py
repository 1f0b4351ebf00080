"""The training log: one line per episode (``training.csv``) and when a training converged.

No torch here: the figures read training logs without loading the learners.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = ["LOG_COLUMNS", "format_row", "settled", "time_to_converge"]

#: Columns of training.csv.
LOG_COLUMNS = (
    "episode",
    "total_ee",
    "total_reward",
    "wall_s",
    "updates",
    "loss",
    "epsilon",
    "solver_failures",
    "greedy_ee",
)


def format_row(values) -> str:
    """One CSV line; floats in their shortest exact form (``repr``)."""
    return ",".join(repr(float(v)) if isinstance(v, (float, np.floating)) else str(v) for v in values)


def settled(log: Sequence[dict], window: int, tol: float, column: str = "total_ee") -> bool:
    """Whether training has settled: the last ``window`` finite values of ``column`` all lie
    within ``tol`` (relative) of their mean. ``learning.settle_window``'s stopping rule reads
    ``greedy_ee``, the greedy evaluations (one every ``learning.settle_every`` episodes); the
    training curve's own retrospective rule is :func:`time_to_converge`."""
    ee = np.array([row.get(column, np.nan) for row in log], dtype=float)
    ee = ee[np.isfinite(ee)]
    if len(ee) < window:
        return False
    ee = ee[-window:]
    ref = float(np.mean(ee))
    return bool(np.all(np.abs(ee - ref) <= tol * abs(ref)))


def time_to_converge(log: Sequence[dict], tol: float = 0.01, last: int = 5) -> tuple[int | None, float | None]:
    """When training converged: the first episode after which every episode's total EE stays
    within ``tol`` (relative) of the mean of the last ``last`` episodes.

    Returns
    -------
    episode : int or None
        Its index (None if even the last episode lies outside the band, or the log is empty).
    wall_s : float or None
        The cumulative training wall time at the end of that episode (s); None if the log has no
        wall times.
    """
    if not log:
        return None, None
    ee = np.array([row["total_ee"] for row in log])
    ref = float(np.mean(ee[-last:]))
    inside = np.abs(ee - ref) <= tol * abs(ref)
    if not inside[-1]:
        return None, None
    k = len(ee) - 1
    while k > 0 and inside[k - 1]:
        k -= 1
    wall = log[k].get("wall_s")  # absent from a log read back without its timings
    return int(log[k]["episode"]), None if wall is None else float(wall)
