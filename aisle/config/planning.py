"""The ``planning:`` section of params.yaml: the trajectory-level scheme ``planned``."""

from __future__ import annotations

import dataclasses

from .params import check_section

__all__ = ["PlanningConfig", "PLANNING_SCHEMA"]


PLANNING_SCHEMA = {"radius_m": "pos", "explore_iter": "int_pos", "rounds": "int_pos", "max_iter": "int_pos",
                   "tol": "pos"}


@dataclasses.dataclass(frozen=True)
class PlanningConfig:
    """``planning:`` in params.yaml (see :func:`plan_trajectory` for each value)."""

    radius_m: float = 32.0
    explore_iter: int = 12
    rounds: int = 8
    max_iter: int = 40
    tol: float = 1e-4

    @classmethod
    def from_dict(cls, raw) -> "PlanningConfig":
        """Validate ``raw["planning"]`` (a bad value raises ParamError naming its key)."""
        body = raw.get("planning")
        check_section("planning", body, PLANNING_SCHEMA)
        return cls(radius_m=float(body["radius_m"]), explore_iter=body["explore_iter"], rounds=body["rounds"],
                   max_iter=body["max_iter"], tol=float(body["tol"]))
