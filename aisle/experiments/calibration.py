"""The calibration study: which constants make the upper bound give the paper's own numbers.

The paper prints β = 1e-5 (a path gain in watts) and its figures imply a far higher SNR
(docs/model.md, readings). This study runs the per-slot greedy upper bound over a grid of β, σ²
and Z_min (``figures.calibration`` in params.yaml, :func:`aisle.experiments.points.calibration_points`),
computes in every cell the paper's quantitative claims that the upper bound can be held to, and
ranks the cells by one stated distance to the paper's numbers. The trap scheme (``planned``, the
whole-trajectory plan) against the upper bound over β x elements shows where the per-slot greedy
UAV is held beside an IRS.

The claims (``PAPER``), each computed from the upper bound in one cell:

=====================  ===========================================================  =========
name                   ours                                                         paper
=====================  ===========================================================  =========
power_gain_pct         total EE at the last p_max against the first (20 → 30 dBm)   +55.6 %
elements_gain_pct      total EE at 250² elements against 100²                       +49.9 %
throughput_step_first  avg. effective throughput, 100² minus 50² (bit/s/Hz)         1.4
throughput_step_last   avg. effective throughput, 250² minus 200² (bit/s/Hz)        0.9
settled_slot_ee        mean slot EE over the last half of the default run's slots   7/200
=====================  ===========================================================  =========

(the paper's Fig. 8: +7 bit/J/Hz per 200 extra slots, i.e. 0.035 bit/J/Hz a slot once settled).
A claim whose points the grid lacks is left out of the cell's distance.

The distance of a cell: the root mean square of the relative errors, ``sqrt(mean_k ((ours_k -
paper_k) / paper_k)^2)`` over the claims it has. The study names the best cell and, among the
readings of ``experiments.readings`` whose constants are a cell of the grid (at the default σ² and
Z_min), the best reading. Nothing here is tuned: the rule is fixed before the numbers are read.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from ..files import read_record
from ..results import read_slots_csv

__all__ = [
    "PAPER",
    "CELL",
    "calibration_data",
    "calibration_tables",
    "cell_claims",
    "distance",
    "trap_table",
    "best_reading",
]

#: The paper's numbers the upper bound is held to (see the module docstring).
PAPER = {
    "power_gain_pct": 55.6,
    "elements_gain_pct": 49.9,
    "throughput_step_first": 1.4,
    "throughput_step_last": 0.9,
    "settled_slot_ee": 7.0 / 200.0,
}
#: The columns naming a cell of the grid.
CELL = ["beta", "noise_dbm", "z_min_m"]


def calibration_data(store: str | Path) -> pd.DataFrame:
    """One row per point of the calibration store: the cell, elements, p_max, scheme, total EE,
    average effective throughput and the mean slot EE over the last half of the slots."""
    store = Path(store)
    index = json.loads((store / "index.json").read_text())
    rows = []
    for p in index["points"]:
        d = store / "eval" / p["eval_key"]
        s = read_record(d / "summary.json")
        ee = read_slots_csv(d / "slots.csv")["ee"]
        rows.append(
            {
                **{k: p["x"][k] for k in (*CELL, "elements", "p_max_dbm")},
                "scheme": p["scheme"],
                "seed": p["seed"],
                "total_ee": s["total_ee"],
                "avg_effective_throughput": s["avg_effective_throughput"],
                "settled_slot_ee": float(np.mean(ee[len(ee) // 2 :])),
                "constraint_violations": s["constraint_violations"],
            }
        )
    return pd.DataFrame(rows)


def distance(claims: dict) -> float:
    """RMS relative error of ``claims`` (name -> ours) against :data:`PAPER`, over the claims given."""
    errs = [(claims[k] - PAPER[k]) / PAPER[k] for k in PAPER if k in claims and np.isfinite(claims[k])]
    return float(np.sqrt(np.mean(np.square(errs)))) if errs else float("nan")


def cell_claims(df: pd.DataFrame, scheme: str = "upper_bound", default_elements: int = 100) -> pd.DataFrame:
    """Per cell of the grid: each claim of :data:`PAPER` the cell's points allow, whether the
    total EE rises at every step of the elements, and the cell's :func:`distance`. Means over seeds."""
    g = df[df.scheme == scheme].groupby([*CELL, "elements", "p_max_dbm"], sort=True).mean(numeric_only=True)
    rows = []
    for cell, part in g.groupby(level=CELL, sort=True):
        part = part.droplevel(CELL)
        p_first = min(part.index.get_level_values("p_max_dbm"))
        by_e = part.xs(p_first, level="p_max_dbm").sort_index()
        at_default = part.xs(default_elements, level="elements").sort_index()
        c = dict(zip(CELL, cell, strict=True))
        if len(at_default) > 1:
            c["power_gain_pct"] = 100.0 * (at_default.total_ee.iloc[-1] / at_default.total_ee.iloc[0] - 1.0)
        if 250 in by_e.index and default_elements in by_e.index:
            c["elements_gain_pct"] = 100.0 * (by_e.total_ee[250] / by_e.total_ee[default_elements] - 1.0)
        thr = by_e.avg_effective_throughput
        if {50, 100} <= set(thr.index):
            c["throughput_step_first"] = thr[100] - thr[50]
        if {200, 250} <= set(thr.index):
            c["throughput_step_last"] = thr[250] - thr[200]
        if default_elements in by_e.index:
            c["settled_slot_ee"] = by_e.settled_slot_ee[default_elements]
        c["ee_rises_with_elements"] = bool(np.all(np.diff(by_e.total_ee.values) > 0))
        c["upper_bound_ee"] = by_e.total_ee.get(default_elements, np.nan)
        c["distance"] = distance(c)
        rows.append(c)
    return pd.DataFrame(rows)


def calibration_tables(store, default_elements: int, trap: str = "planned") -> tuple[pd.DataFrame, pd.DataFrame]:
    """The calibration figure's two tables: :func:`cell_claims` and :func:`trap_table` of the
    store's points, or, given a :class:`aisle.experiments.figures.Committed`, the committed
    ``calibration.csv`` and ``calibration_trap.csv``."""
    from .figures import Committed

    if isinstance(store, Committed):
        return store.table("calibration"), store.table("calibration", key="trap")
    df = calibration_data(store)
    return cell_claims(df, default_elements=default_elements), trap_table(df, trap)


def trap_table(df: pd.DataFrame, trap: str = "planned", scheme: str = "upper_bound") -> pd.DataFrame:
    """The trap scheme's total EE over the upper bound's, per β and elements, at the cell the trap
    ran in (the default σ² and Z_min, the first power). Above 1: the per-slot greedy UAV stays
    where the whole-trajectory plan does better."""
    t = df[df.scheme == trap]
    if t.empty:
        return pd.DataFrame(columns=["beta", "elements", "trap_ee", "upper_bound_ee", "ratio"])
    keys = [*CELL, "elements", "p_max_dbm"]
    tm = t.groupby(keys).total_ee.mean()
    ub = df[df.scheme == scheme].groupby(keys).total_ee.mean()
    out = pd.DataFrame({"trap_ee": tm, "upper_bound_ee": ub.reindex(tm.index)}).reset_index()
    out["ratio"] = out.trap_ee / out.upper_bound_ee
    return out[["beta", "noise_dbm", "z_min_m", "elements", "trap_ee", "upper_bound_ee", "ratio"]]


def best_reading(claims: pd.DataFrame, readings: dict, defaults: dict) -> dict:
    """The readings whose constants are a cell of the grid, each with its distance, and the
    nearest. ``readings``: name -> overrides (``experiments.readings``); ``defaults``: the cell's
    values where a reading does not set them (``beta``, ``noise_dbm``, ``z_min_m``)."""
    key = {"channel.beta": "beta", "scenario.noise_dbm": "noise_dbm", "scenario.z_min_m": "z_min_m"}
    out = {}
    for name, ov in readings.items():
        cell = dict(defaults)
        if any(k not in key for k in ov):
            continue  # a reading of constants the grid does not span
        cell.update({key[k]: v for k, v in ov.items()})
        hit = claims
        for k, v in cell.items():
            hit = hit[np.isclose(hit[k], v, rtol=1e-9, atol=0.0)]
        if len(hit) == 1:
            out[name] = {**cell, "distance": float(hit.distance.iloc[0])}
    best = min(out, key=lambda n: out[n]["distance"]) if out else None
    return {"readings": out, "best": best}
