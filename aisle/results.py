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

Wall-clock times are not results: :func:`aisle.files.write_record` keeps them out of
``summary.json``, in ``summary.timing.json`` beside it, so a rerun writes the same bytes.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from .config import Scenario
from .files import read_record, write_json, write_record, write_text
from .learning.log import time_to_converge
from .model.episode import Episode

__all__ = [
    "slot_columns",
    "write_slots_csv",
    "read_slots_csv",
    "run_summary",
    "write_json",
    "write_text",
    "write_record",
    "read_record",
]


def slot_columns(n_users: int) -> list[str]:
    """The header of slots.csv for N users."""
    per = lambda name: [f"{name}_{i}" for i in range(n_users)]  # noqa: E731
    return (
        ["t", "x", "y", "z", "vx", "vy", "vz"]
        + per("irs")
        + ["order"]
        + per("p")
        + per("gain")
        + per("rate")
        + ["p_flight_w", "p_comm_w", "ee"]
    )


def _f(x: float) -> str:
    return repr(float(x))


def write_slots_csv(path: str | Path, scenario: Scenario, episode: Episode) -> None:
    """Write slots.csv (atomically)."""
    vel = episode.velocity(scenario)
    lines = [",".join(slot_columns(scenario.n_users))]
    for t in range(episode.slots):
        row = (
            [str(t)]
            + [_f(v) for v in episode.positions[t + 1]]
            + [_f(v) for v in vel[t]]
            + [str(int(s)) for s in episode.assoc[t]]
            + ["-".join(str(int(i)) for i in episode.order[t])]
            + [_f(v) for v in episode.powers_w[t]]
            + [_f(v) for v in episode.gains_w[t]]
            + [_f(v) for v in episode.rates_bps_hz[t]]
            + [_f(episode.flight_power_w[t]), _f(episode.transmit_power_w[t]), _f(episode.ee[t])]
        )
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
    col = lambda name: np.array([float(r[name]) for r in rows])  # noqa: E731
    cols = lambda name: np.column_stack([col(f"{name}_{i}") for i in range(n)])  # noqa: E731
    return {
        "t": col("t").astype(int),
        "position": np.column_stack([col("x"), col("y"), col("z")]),
        "velocity": np.column_stack([col("vx"), col("vy"), col("vz")]),
        "assoc": cols("irs").astype(int),
        "order": np.array([[int(i) for i in r["order"].split("-")] for r in rows]),
        "powers_w": cols("p"),
        "gains_w": cols("gain"),
        "rates_bps_hz": cols("rate"),
        "p_flight_w": col("p_flight_w"),
        "p_comm_w": col("p_comm_w"),
        "ee": col("ee"),
    }


def run_summary(
    scenario: Scenario,
    scheme: str,
    seed: int,
    episode: Episode,
    eval_wall_s: float,
    trained=None,
    planning: dict | None = None,
    **extra,
) -> dict:
    """The content of ``summary.json``: the headline numbers of an evaluation episode, its C1-C11
    report, and its training's record (``trained``: a :class:`aisle.schemes.Trained`, or None);
    ``extra`` (keys, parameters) is added as it is."""
    report = episode.verify(scenario)
    log = trained.log if trained is not None else []
    conv_ep, conv_wall = time_to_converge(log)
    return {
        "scheme": scheme,
        "seed": seed,
        "slots": episode.slots,
        "n_users": scenario.n_users,
        "total_ee": episode.total_ee,
        "avg_effective_throughput": episode.effective_throughput(scenario),
        "train_wall_s": trained.train_wall_s if trained is not None else 0.0,
        "converge_wall_s": conv_wall,
        "converge_episode": conv_ep,
        "training_episodes": len(log),
        "eval_wall_s": eval_wall_s,
        "solver_failures": episode.solver_failures,
        "training_solver_failures": trained.training_solver_failures if trained is not None else 0,
        "constraint_violations": len(report.violations),
        "constraint_report": str(report),
        "expert": trained.expert if trained is not None else {},
        "planning": planning or {},
        **extra,
    }
