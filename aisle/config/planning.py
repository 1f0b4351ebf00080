"""The ``planning:`` section of params.yaml: the trajectory-level scheme ``planned``."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

from .fields import POSITIVE, Integer, Section, param

__all__ = ["PlanningConfig"]


@dataclasses.dataclass(frozen=True)
class PlanningConfig(Section):
    """``planning:`` in params.yaml (see :func:`aisle.planning.planner.plan_trajectory` for each value).

    Attributes
    ----------
    radius_m : float
        Radius of the fly-to-a-user-and-circle starts (m).
    explore_iter : int
        Position steps each start gets in its first round.
    rounds : int
        Alternation rounds (associations, then positions) for the best start.
    max_iter : int
        Position steps per round.
    tol : float
        Stop when a round gains less (relative total EE).
    """

    radius_m: float = param(POSITIVE, default=32.0)
    explore_iter: int = param(Integer(1), default=12)
    rounds: int = param(Integer(1), default=8)
    max_iter: int = param(Integer(1), default=40)
    tol: float = param(POSITIVE, default=1e-4)

    @classmethod
    def from_dict(cls, raw: Mapping[str, Any]) -> PlanningConfig:
        """Validate ``raw["planning"]`` (a bad value raises ParamError naming its key)."""
        return cls.parse(raw.get("planning"), "planning")
