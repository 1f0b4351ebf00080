"""The result files every scheme writes, in one schema the figures read.

``slots.csv``: one row per slot of the evaluation episode, columns

    t, x, y, z, vx, vy, vz, irs_0..irs_{N-1}, order, p_0..p_{N-1}, gain_0..gain_{N-1},
    rate_0..rate_{N-1}, p_flight_w, p_comm_w, ee

- (x, y, z): the UAV position after the slot's move, L[t+1] (m); row t = 0 is the first slot's
  move from the start;
- (vx, vy, vz) = (L[t+1] - L[t]) / tau (m/s); only (vx, vy) enter the flight power;
- ``irs_i``: the IRS index serving user i; ``order``: the users joined by ``-``, from the one that
  suffers every other signal to the one that suffers none;
- powers in W, gains linear |Q_i|^2, rates bit/s/Hz, ee bit/J/Hz.

Floats are written in their shortest exact form (Python ``repr``), so a table read back holds the
same float64 numbers.

``training.csv``: one line per training episode (:data:`aisle.learning.loop.LOG_COLUMNS`); the
header alone for untrained schemes. ``summary.json``: the headline numbers and the parameters.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import os
from pathlib import Path
from typing import Sequence

import numpy as np

from .config import Scenario
from .energy import effective_throughput
from .verify import verify

__all__ = ["Episode", "slot_columns", "write_slots_csv", "read_slots_csv", "time_to_converge",
           "write_json", "write_text"]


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
    solver_failures: int

    @classmethod
    def from_records(cls, start_xyz: np.ndarray, records: Sequence) -> "Episode":
        """From the :class:`~aisle.slot.SlotRecord` of each slot."""
        return cls(positions=np.vstack([np.asarray(start_xyz, float)[None]] + [r.position[None] for r in records]),
                   assoc=np.array([r.assoc for r in records], dtype=int),
                   order=np.array([r.order for r in records], dtype=int),
                   powers_w=np.array([r.powers_w for r in records]),
                   gains_w=np.array([r.gains_w for r in records]),
                   rates_bps_hz=np.array([r.rates_bps_hz for r in records]),
                   flight_power_w=np.array([r.flight_power_w for r in records]),
                   transmit_power_w=np.array([r.transmit_power_w for r in records]),
                   ee=np.array([r.ee for r in records]),
                   solver_failures=int(sum(r.rejected for r in records)))

    @property
    def slots(self) -> int:
        return int(self.ee.shape[0])

    @property
    def total_ee(self) -> float:
        """Sum over slots of the slot EE (bit/J/Hz), eq. (16)."""
        return float(np.sum(self.ee))

    def velocity(self, scenario: Scenario) -> np.ndarray:
        """(L[t+1] - L[t]) / tau, shape (T, 3) (m/s)."""
        return np.diff(self.positions, axis=0) / scenario.slot_s

    def effective_throughput(self, scenario: Scenario) -> float:
        """Average effective throughput (bit/s/Hz), SPEC §4."""
        return effective_throughput(self.rates_bps_hz, scenario.r_min_bps_hz)

    def verify(self, scenario: Scenario, start_xyz: np.ndarray | None = None):
        """The C1-C11 report of the episode (C5 against ``start_xyz``, default the scenario's)."""
        s = scenario if start_xyz is None else scenario.replace(start_xyz=start_xyz)
        return verify(s, self.positions, self.assoc, self.order, self.powers_w)


def slot_columns(n_users: int) -> list[str]:
    """The header of slots.csv for N users."""
    per = lambda name: [f"{name}_{i}" for i in range(n_users)]   # noqa: E731
    return (["t", "x", "y", "z", "vx", "vy", "vz"] + per("irs") + ["order"] + per("p") + per("gain")
            + per("rate") + ["p_flight_w", "p_comm_w", "ee"])


def _f(x: float) -> str:
    return repr(float(x))


def write_slots_csv(path: str | Path, scenario: Scenario, episode: Episode) -> None:
    """Write slots.csv (atomically)."""
    vel = episode.velocity(scenario)
    lines = [",".join(slot_columns(scenario.n_users))]
    for t in range(episode.slots):
        row = ([str(t)] + [_f(v) for v in episode.positions[t + 1]] + [_f(v) for v in vel[t]]
               + [str(int(s)) for s in episode.assoc[t]] + ["-".join(str(int(i)) for i in episode.order[t])]
               + [_f(v) for v in episode.powers_w[t]] + [_f(v) for v in episode.gains_w[t]]
               + [_f(v) for v in episode.rates_bps_hz[t]]
               + [_f(episode.flight_power_w[t]), _f(episode.transmit_power_w[t]), _f(episode.ee[t])])
        lines.append(",".join(row))
    write_text(path, "\n".join(lines) + "\n")


def read_slots_csv(path: str | Path) -> dict[str, np.ndarray]:
    """Read slots.csv back: ``t``, ``position`` (T, 3), ``velocity`` (T, 3), ``assoc`` (T, N),
    ``order`` (T, N), ``powers_w``, ``gains_w``, ``rates_bps_hz`` (T, N), ``p_flight_w``,
    ``p_comm_w``, ``ee`` (T,)."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    if not rows:
        raise ValueError(f"{path}: no slots")
    n = sum(1 for k in rows[0] if k.startswith("irs_"))
    col = lambda name: np.array([float(r[name]) for r in rows])             # noqa: E731
    cols = lambda name: np.column_stack([col(f"{name}_{i}") for i in range(n)])   # noqa: E731
    return {"t": col("t").astype(int),
            "position": np.column_stack([col("x"), col("y"), col("z")]),
            "velocity": np.column_stack([col("vx"), col("vy"), col("vz")]),
            "assoc": cols("irs").astype(int),
            "order": np.array([[int(i) for i in r["order"].split("-")] for r in rows]),
            "powers_w": cols("p"), "gains_w": cols("gain"), "rates_bps_hz": cols("rate"),
            "p_flight_w": col("p_flight_w"), "p_comm_w": col("p_comm_w"), "ee": col("ee")}


def time_to_converge(log: Sequence[dict], tol: float = 0.01, last: int = 5) -> tuple[int | None, float | None]:
    """When training converged: the first episode after which every episode's total EE stays
    within ``tol`` (relative) of the mean of the last ``last`` episodes.

    Returns
    -------
    episode : int or None
        Its index (None if even the last episode lies outside the band, or the log is empty).
    wall_s : float or None
        The cumulative training wall time at the end of that episode (s).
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
    return int(log[k]["episode"]), float(log[k]["wall_s"])


def write_text(path: str | Path, text: str) -> None:
    """Write a file atomically (temporary file renamed into place)."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def write_json(path: str | Path, obj) -> None:
    write_text(path, json.dumps(obj, indent=2, sort_keys=True, default=_json_default) + "\n")


def _json_default(o):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, (np.floating,)):
        return float(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")
