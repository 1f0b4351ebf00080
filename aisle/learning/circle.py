"""The scheme ``circle``: the simplest plan a person would try, in TDQ's and TPS's own move set
(issue 25; docs/model.md, floors), so that a learned move-set policy can represent it exactly.

Each slot, from the UAV's position:

1. the user to serve is the one nearest the episode's start (horizontally; ties: the first);
2. vertically, the descend move while above Z_min, then level (C6);
3. horizontally, while the user is farther than one V_max step (tau V_max), the heading of the
   move set nearest the bearing to the user, at V_max (the approach zig-zags between two
   neighbouring headings when the bearing lies between them);
4. from the first slot within that step on, an orbit: the heading a quarter turn left of the
   bearing (the tangent, counter-clockwise), then 45 degrees further left every slot, at the
   power-minimising speed: a regular octagon of side tau V_pmin (circumradius
   tau V_pmin / (2 sin(pi / 8)), 13.5 m at the defaults) beside the user.

The association and the powers are chosen each slot as the traversal does, among the actions of
the slot's move (:meth:`aisle.learning.env.UavEnv.expert_action`).
"""

from __future__ import annotations

import numpy as np

from ..model.decide import argmin_tied
from .env import HEADINGS, move_index

__all__ = ["CirclePlan"]


def _nearest_heading(angle_rad: float) -> int:
    """Index into :data:`HEADINGS` of the heading nearest ``angle_rad`` (ties: the first)."""
    gap = np.abs(np.angle(np.exp(1j * (HEADINGS - angle_rad))))
    return argmin_tied(gap, 1e-12, 1e-12)


class CirclePlan:
    """The circle rule for one episode (a fresh plan per episode).

    Parameters
    ----------
    env : UavEnv
        A move-set env (``moves`` from :func:`aisle.learning.env.move_set`), just reset: its
        ``start`` picks the user.
    """

    def __init__(self, env):
        if env.moves is None or env.n_moves != 48:
            raise ValueError("circle: needs the 48-move set of TDQ and TPS")
        s = env.scenario
        d = np.linalg.norm(s.users_xyz[:, :2] - env.start[:2], axis=1)
        self.user = argmin_tied(d, 1e-12, 1e-9)
        self.heading: int | None = None  # the orbit's current heading, once it orbits

    def move(self, env) -> int:
        """The slot's move index (see the module docstring)."""
        s = env.scenario
        vertical = 2 if env.uav[2] > s.z_min_m + 1e-9 else 1  # descend, else level
        gap = s.users_xyz[self.user, :2] - env.uav[:2]
        bearing = float(np.arctan2(gap[1], gap[0]))
        if self.heading is None and np.hypot(*gap) > s.slot_s * s.v_max_mps:
            return move_index(_nearest_heading(bearing), fast=True, vertical=vertical)
        if self.heading is None:
            self.heading = _nearest_heading(bearing + np.pi / 2)
        else:
            self.heading = (self.heading + 1) % len(HEADINGS)
        return move_index(self.heading, fast=False, vertical=vertical)

    def action(self, env) -> int:
        """The slot's joint action: the move, and the traversal's association for it."""
        return env.expert_action(move=self.move(env))
