"""Decisions that rounding cannot flip: every comparison of two computed numbers that picks a
branch (issue 24; docs/model.md, decisions).

A slot's EE, a vertex's sum rate or a step's true objective is computed through solvers and
transcendental functions; the same inputs on another CPU path, or inputs that differ in the last
digits, move it by a few ulps, and at an exact comparison (``a > b``, ``argmax``) a few ulps pick
another association, another decoding order or another start. So every such comparison here has
a stated band:

- **ties** (:data:`TIE_RTOL`): two candidates' values within a relative 1e-6 of each other are
  the same value, and the lower index wins (the first association, the first order, the earlier
  start): :func:`argmax_tied`, :func:`argmin_tied`, :func:`better`, :func:`ascending`;
- **steps** (:data:`STEP_RTOL`): an iterative method's step that moves the true objective by
  less than a relative 1e-7 is no step (the method has settled: it stops, keeps its point and
  counts nothing); only a drop beyond the band is a rejected step, counted as solver trouble:
  :func:`step_outcome`.

A band moves the flip to its edge, where it needs values that land within a rounding error of
the edge itself; ``tests/test_decide.py`` perturbs every gain by 1e-12 (relative) over whole
episodes and finds the same associations, orders and failure counts.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "TIE_RTOL",
    "STEP_RTOL",
    "UP",
    "FLAT",
    "DOWN",
    "argmax_tied",
    "argmin_tied",
    "better",
    "ascending",
    "step_outcome",
]

#: Candidates whose values lie within this relative distance of each other are tied (lower index wins).
TIE_RTOL = 1e-6
#: An iterative step that moves the true objective by less than this (relative) is no step: the
#: solvers' own accuracy (Clarabel's gap tolerance, aisle.solvers.compiled.CLARABEL_OPTIONS), below
#: which a step's gain is solver noise (a 1e-12 change of the gains moves the penalty SCA's values
#: by up to 1e-8).
STEP_RTOL = 1e-7
#: :func:`step_outcome`'s answers.
UP, FLAT, DOWN = "up", "flat", "down"


def _band(a, b, rtol: float, atol: float):
    return rtol * np.maximum(np.abs(a), np.abs(b)) + atol


def argmax_tied(values, rtol: float = TIE_RTOL) -> int:
    """The lowest index whose value lies within ``rtol`` (relative) of the largest.

    Parameters
    ----------
    values : array_like, shape (K,)
        Finite or -inf (a candidate ruled out); at least one finite unless all are -inf (then 0).
    """
    v = np.asarray(values, dtype=float)
    top = float(np.max(v))
    if not np.isfinite(top):
        return int(np.argmax(v))
    return int(np.argmax(v >= top - rtol * abs(top)))


def argmin_tied(values, rtol: float = TIE_RTOL, atol: float = 0.0) -> int:
    """The lowest index whose value lies within ``rtol`` (relative) plus ``atol`` of the smallest."""
    v = np.asarray(values, dtype=float)
    low = float(np.min(v))
    if not np.isfinite(low):
        return int(np.argmin(v))
    return int(np.argmax(v <= low + rtol * abs(low) + atol))


def better(a: float, b: float, rtol: float = TIE_RTOL) -> bool:
    """Whether ``a`` beats ``b`` by more than the tie band (within it, the incumbent ``b`` stays)."""
    return bool(a > b + _band(a, b, rtol, 0.0))


def ascending(values, rtol: float = TIE_RTOL, atol: float = 0.0) -> np.ndarray:
    """Indices that sort ``values`` ascending along the last axis, values within the tie band of
    their neighbour in sorted order grouped and each group in index order.

    Parameters
    ----------
    values : array_like, shape (..., N)
    rtol, atol : float
        Neighbours a, b are tied when |a - b| <= rtol max(|a|, |b|) + atol.

    Returns
    -------
    int ndarray, shape (..., N)
    """
    v = np.asarray(values, dtype=float)
    if v.ndim > 1:
        flat = v.reshape(-1, v.shape[-1])
        return np.stack([ascending(row, rtol, atol) for row in flat]).reshape(v.shape)
    idx = np.argsort(v, kind="stable")
    s = v[idx]
    gap = np.diff(s) > _band(s[:-1], s[1:], rtol, atol)
    group = np.concatenate([[0], np.cumsum(gap)])
    return idx[np.lexsort((idx, group))]


def step_outcome(new: float, current: float, rtol: float = STEP_RTOL) -> str:
    """An iterative step's verdict from the true objective (to maximise) before and after it.

    Returns
    -------
    {"up", "flat", "down"}
        ``up``: a gain beyond the band (take the step); ``flat``: within it (the method has
        settled: keep the current point, stop, count nothing); ``down``: a drop beyond it (reject
        the step and count it), or a non-finite value.
    """
    if not np.isfinite(new):
        return DOWN
    band = rtol * max(abs(current), abs(new))
    if new > current + band:
        return UP
    if new >= current - band:
        return FLAT
    return DOWN
