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
  counts nothing); only a drop beyond the band is a rejected step (P2 and the planner's position
  step count it as solver trouble, as before): :func:`step_outcome`.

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
    "better_met",
    "ascending",
    "step_outcome",
]

#: Candidates whose values lie within this relative distance of each other are tied (lower index wins).
TIE_RTOL = 1e-6
#: An iterative step that moves the true objective by less than this (relative) is no step: the
#: solvers' own accuracy (Clarabel's gap tolerance, aisle.solvers.compiled.CLARABEL_OPTIONS), below
#: which a step's gain is solver noise (at that tolerance a 1e-12 change of the gains moved the
#: penalty SCA's objective values by up to 4e-8, relative).
STEP_RTOL = 1e-7
#: :func:`step_outcome`'s answers.
UP, FLAT, DOWN = "up", "flat", "down"


def _band(a, b, rtol: float, atol: float):
    return rtol * np.maximum(np.abs(a), np.abs(b)) + atol


def _finite_or(values, fill: float) -> np.ndarray:
    v = np.asarray(values, dtype=float)
    return np.where(np.isfinite(v), v, fill)


def argmax_tied(values, rtol: float = TIE_RTOL) -> int:
    """The lowest index whose value lies within ``rtol`` (relative) of the largest finite one; a
    non-finite value (-inf: a candidate ruled out; inf, NaN: a failed evaluation) is never picked
    while a finite one exists (all non-finite: 0).

    Parameters
    ----------
    values : array_like, shape (K,)
    """
    v = _finite_or(values, -np.inf)
    top = float(np.max(v))
    if not np.isfinite(top):
        return 0
    return int(np.argmax(v >= top - rtol * abs(top)))


def argmin_tied(values, rtol: float = TIE_RTOL, atol: float = 0.0) -> int:
    """The lowest index whose value lies within ``rtol`` (relative) plus ``atol`` of the smallest
    finite one (non-finite values never picked while a finite one exists; all non-finite: 0)."""
    v = _finite_or(values, np.inf)
    low = float(np.min(v))
    if not np.isfinite(low):
        return 0
    return int(np.argmax(v <= low + rtol * abs(low) + atol))


def better(a: float, b: float, rtol: float = TIE_RTOL) -> bool:
    """Whether ``a`` beats ``b`` by more than the tie band (within it, the incumbent ``b`` stays).
    A non-finite ``a`` never beats; a finite ``a`` beats a ``b`` of -inf (nothing yet)."""
    if not np.isfinite(a):
        return False
    if not np.isfinite(b):
        return bool(b < a)
    return bool(a > b + _band(a, b, rtol, 0.0))


def better_met(key: tuple, incumbent: tuple) -> bool:
    """Whether a candidate (meets the rate floor, value) beats the incumbent: meeting the floor
    first, then the value beyond the tie band (:func:`better`; ties: the incumbent)."""
    if key[0] != incumbent[0]:
        return bool(key[0])
    return better(key[1], incumbent[1])


def ascending(values, rtol: float = TIE_RTOL, atol: float = 0.0) -> np.ndarray:
    """Indices that sort ``values`` ascending along the last axis, ties in index order: sorted
    values are grouped, each group starting at its smallest value (its leader) and holding every
    value within the tie band of the leader, and each group is laid out in index order. So two
    values end up out of order only when they differ by no more than the band. NaN goes last, each
    in a group of its own.

    Parameters
    ----------
    values : array_like, shape (..., N)
    rtol, atol : float
        A value v joins the group of leader l when v <= l + rtol max(|l|, |v|) + atol.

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
    group = np.zeros(s.size, dtype=int)
    leader = s[0] if s.size else 0.0
    for k in range(1, s.size):
        if s[k] <= leader + _band(leader, s[k], rtol, atol):
            group[k] = group[k - 1]
        else:
            group[k], leader = group[k - 1] + 1, s[k]
    return idx[np.lexsort((idx, group))]


def step_outcome(new: float, current: float, rtol: float = STEP_RTOL) -> str:
    """An iterative step's verdict from the true objective (to maximise) before and after it.

    Returns
    -------
    {"up", "flat", "down"}
        ``up``: a gain beyond the band (take the step), or any finite value after none
        (``current`` -inf); ``flat``: within it (the method has settled: keep the current point,
        stop, count nothing); ``down``: a drop beyond it, or a non-finite value (reject the step;
        P2 and the planner's position step count it as solver trouble).
    """
    if not np.isfinite(new):
        return DOWN
    if not np.isfinite(current):  # nothing yet (-inf): any finite value is a gain
        return UP
    band = rtol * max(abs(current), abs(new))
    if new > current + band:
        return UP
    if new >= current - band:
        return FLAT
    return DOWN
