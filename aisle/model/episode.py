"""A whole run as arrays: the trajectory, associations, orders and powers of T slots, and the model's
numbers at them (eqs. 12, 13, 15, 16)."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from ..config import Scenario
from .channel import composite_gain
from .energy import effective_throughput, flight_power
from .noma import rates
from .verify import verify

__all__ = ["Episode"]


@dataclasses.dataclass
class Episode:
    """One evaluation episode as arrays.

    Attributes
    ----------
    positions : ndarray, shape (T+1, 3)
        L[0] (the start) and each slot's position (m).
    assoc, order : int ndarray, shape (T, N)
    powers_w, gains_w, rates_bps_hz : ndarray, shape (T, N)
    flight_power_w, transmit_power_w, ee : ndarray, shape (T,)
    solver_failures : int
        Subproblem steps rejected over the episode (the last feasible point kept each time).
    history : list of float
        For a plan improved step by step (:mod:`aisle.planning`): the total EE after each accepted
        step, non-decreasing; empty otherwise.
    """

    positions: np.ndarray
    assoc: np.ndarray
    order: np.ndarray
    powers_w: np.ndarray
    gains_w: np.ndarray
    rates_bps_hz: np.ndarray
    flight_power_w: np.ndarray
    transmit_power_w: np.ndarray
    ee: np.ndarray
    solver_failures: int = 0
    history: list = dataclasses.field(default_factory=list)

    @classmethod
    def evaluate(
        cls,
        scenario: Scenario,
        positions: np.ndarray,
        assoc: np.ndarray,
        order: np.ndarray,
        powers_w: np.ndarray,
        solver_failures: int = 0,
        history: list | None = None,
    ) -> Episode:
        """A whole plan with the model's numbers at it (eqs. 12, 13, 15, 16), all slots at once.

        Parameters
        ----------
        positions : ndarray, shape (T+1, 3)
            L[0] and every slot's position (m).
        assoc, order : int ndarray, shape (T, N)
        powers_w : ndarray, shape (T, N)
        """
        pos = np.asarray(positions, float)
        assoc, order, powers_w = np.asarray(assoc), np.asarray(order), np.asarray(powers_w, float)
        gains = composite_gain(scenario, pos[1:], assoc)
        r = rates(gains, powers_w, order, scenario.noise_w)
        p_fly = flight_power(scenario, np.diff(pos, axis=0)[:, :2] / scenario.slot_s)
        p_comm = scenario.eta * np.sum(powers_w, axis=1)
        return cls(
            positions=pos,
            assoc=assoc,
            order=order,
            powers_w=powers_w,
            gains_w=gains,
            rates_bps_hz=r,
            flight_power_w=p_fly,
            transmit_power_w=p_comm,
            ee=r.sum(axis=1) / (p_fly + p_comm),
            solver_failures=solver_failures,
            history=list(history or []),
        )

    @classmethod
    def from_records(cls, start_xyz: np.ndarray, records: Sequence) -> Episode:
        """From the :class:`~aisle.slot.run.SlotRecord` of each slot."""
        return cls(
            positions=np.vstack([np.asarray(start_xyz, float)[None]] + [r.position[None] for r in records]),
            assoc=np.array([r.assoc for r in records], dtype=int),
            order=np.array([r.order for r in records], dtype=int),
            powers_w=np.array([r.powers_w for r in records]),
            gains_w=np.array([r.gains_w for r in records]),
            rates_bps_hz=np.array([r.rates_bps_hz for r in records]),
            flight_power_w=np.array([r.flight_power_w for r in records]),
            transmit_power_w=np.array([r.transmit_power_w for r in records]),
            ee=np.array([r.ee for r in records]),
            solver_failures=int(sum(r.rejected for r in records)),
        )

    @property
    def slots(self) -> int:
        return int(self.ee.shape[0])

    @property
    def sum_rate(self) -> np.ndarray:
        """Each slot's sum rate (bit/s/Hz), shape (T,)."""
        return self.rates_bps_hz.sum(axis=1)

    @property
    def total_ee(self) -> float:
        """Sum over slots of the slot EE (bit/J/Hz), eq. (16)."""
        return float(np.sum(self.ee))

    def velocity(self, scenario: Scenario) -> np.ndarray:
        """(L[t+1] - L[t]) / tau, shape (T, 3) (m/s)."""
        return np.diff(self.positions, axis=0) / scenario.slot_s

    def effective_throughput(self, scenario: Scenario) -> float:
        """Average effective throughput (bit/s/Hz), docs/model.md, energy."""
        return effective_throughput(self.rates_bps_hz, scenario.r_min_bps_hz)

    def verify(self, scenario: Scenario, start_xyz: np.ndarray | None = None):
        """The C1-C11 report of the episode (C5 against ``start_xyz``, default the scenario's)."""
        s = scenario if start_xyz is None else scenario.replace(start_xyz=start_xyz)
        return verify(s, self.positions, self.assoc, self.order, self.powers_w)
