"""The solver mode of a process: how every subproblem is solved (not what it solves).

``"fast"`` (the default) compiled kernels where the project has them (:mod:`aisle.slot.kernels`,
:mod:`aisle.planning.kernels`), compiled Clarabel elsewhere; ``"compiled"`` compiled Clarabel
everywhere; ``"cvxpy"`` cvxpy's own DPP path (the reference); ``"rebuild"`` a new cvxpy problem
every solve. The modes solve the same problems to the solvers' tolerances, so their numbers differ
in the last digits: the mode is part of every run key (:mod:`aisle.identity`).
"""

from __future__ import annotations

import os

__all__ = ["MODES", "solver_mode"]

MODES = ("fast", "compiled", "cvxpy", "rebuild")


def solver_mode() -> str:
    """The mode of this process: ``$AISLE_SOLVER_MODE`` if set, else ``"fast"``."""
    mode = os.environ.get("AISLE_SOLVER_MODE", "fast")
    if mode not in MODES:
        raise ValueError(f"AISLE_SOLVER_MODE: unknown solver mode {mode!r}; choose one of {list(MODES)}")
    return mode
