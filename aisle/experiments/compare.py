"""Two run stores side by side: does a change of code move any number?

:func:`compare_stores` matches the points of two stores (``index.json``) by what a figure asks for
(figure, sweep value, scheme, seed), not by key (a change of code changes every key), and compares
every number of each point's evaluation (``slots.csv``: positions, associations, orders, powers,
gains, rates, EE) and training curve (``training.csv``, wall times left out) by the largest
relative difference (:func:`relative_difference`), and the total EE alone. ``aisle experiments compare A B`` prints the
table and exits 1 when a difference exceeds the tolerance.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

__all__ = ["compare_stores", "relative_difference"]

#: Columns of training.csv that are wall-clock times, not results.
_TIMES = ("wall_s",)


def relative_difference(a: np.ndarray, b: np.ndarray, floor: float = 1e-9) -> float:
    """Largest relative difference between two tables of the same shape, column by column:
    |a - b| / max(|a|, |b|, floor x the column's largest magnitude), so that an entry near zero
    (a user given no power) is measured against its column's scale. inf if the shapes differ."""
    a, b = np.atleast_1d(np.asarray(a, float)), np.atleast_1d(np.asarray(b, float))
    if a.shape != b.shape:
        return float("inf")
    if a.size == 0:
        return 0.0
    a2, b2 = a.reshape(len(a), -1), b.reshape(len(b), -1)
    both_nan = np.isnan(a2) & np.isnan(b2)
    column = np.nanmax(np.maximum(np.abs(a2), np.abs(b2)), axis=0, initial=0.0)
    scale = np.maximum(np.maximum(np.abs(a2), np.abs(b2)), np.maximum(floor * column, 1e-300))
    diff = np.where(both_nan, 0.0, np.abs(a2 - b2) / scale)
    return float(np.max(np.where(np.isnan(diff), np.inf, diff)))


def _table(path: Path, drop=()) -> np.ndarray:
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], rows[1:]
    keep = [k for k, h in enumerate(header) if h not in drop]
    out = []
    for row in body:
        vals = []
        for k in keep:
            cell = row[k]
            vals.extend(float(x) for x in cell.split("-")) if header[k] == "order" else vals.append(float(cell))
        out.append(vals)
    return np.array(out, dtype=float)


def _points(store: Path) -> dict:
    index = json.loads((store / "index.json").read_text())["points"]
    return {(p["figure"], json.dumps(p["x"]), p["scheme"], p["seed"]): p for p in index}


def compare_stores(a: str | Path, b: str | Path) -> list[dict]:
    """One row per point in both stores: figure, x, scheme, seed and the largest relative
    difference of its slots (``slots``) and of its training curve (``training``, None if untrained);
    points in only one store are listed with ``missing``."""
    a, b = Path(a), Path(b)
    pa, pb = _points(a), _points(b)
    rows = []
    for key in sorted(set(pa) | set(pb)):
        figure, x, scheme, seed = key
        row = {"figure": figure, "x": json.loads(x), "scheme": scheme, "seed": seed}
        if key not in pa or key not in pb:
            rows.append({**row, "missing": "a" if key not in pa else "b"})
            continue
        ea, eb = pa[key], pb[key]
        ta, tb = _table(a / "eval" / ea["eval_key"] / "slots.csv"), _table(b / "eval" / eb["eval_key"] / "slots.csv")
        row["slots"] = relative_difference(ta, tb)
        row["total_ee"] = relative_difference(ta[:, -1].sum(), tb[:, -1].sum()) if ta.shape == tb.shape else np.inf
        row["training"] = None
        if ea["train_key"] and eb["train_key"]:
            row["training"] = relative_difference(
                _table(a / "train" / ea["train_key"] / "training.csv", _TIMES),
                _table(b / "train" / eb["train_key"] / "training.csv", _TIMES),
            )
        rows.append(row)
    return rows


#: Figure tables and the columns that identify a row in them (the total EE is compared).
FIGURE_TABLES = {
    "fig5_6_elements": ("scheme", "x_label", "seed"),
    "fig7_power": ("scheme", "x_label", "seed"),
    "fig8_slots": ("scheme", "x_label", "seed"),
    "fig9_start": ("scheme", "x_label", "seed"),
    "qos": ("scheme", "min_rate_bps_hz", "seed"),
}


def compare_figures(a: str | Path, b: str | Path) -> list[dict]:
    """The total EE of every point two figure directories draw (the sweep figures' CSVs, and Fig.
    4's evaluations), side by side: one row per figure, scheme and point, with both values and their
    relative difference. For stores that are gone (a committed figure beside a new one)."""
    import pandas as pd

    a, b = Path(a), Path(b)
    rows = []
    tables = dict(FIGURE_TABLES, fig4_dataset_size=("scheme", "expert_pairs", "seed"))
    for name, keys in tables.items():
        if not ((a / f"{name}.csv").is_file() and (b / f"{name}.csv").is_file()):
            continue
        ta, tb = (pd.read_csv(d / f"{name}.csv") for d in (a, b))
        if name == "fig4_dataset_size":
            ta, tb = (t[t.kind == "point"] for t in (ta, tb))
        merged = ta[[*keys, "total_ee"]].merge(
            tb[[*keys, "total_ee"]], on=list(keys), how="outer", suffixes=("_a", "_b")
        )
        for r in merged.itertuples(index=False):
            d = r._asdict()
            va, vb = d["total_ee_a"], d["total_ee_b"]
            rel = abs(va - vb) / max(abs(va), abs(vb), 1e-300) if np.isfinite(va) and np.isfinite(vb) else float("inf")
            rows.append(
                {
                    "figure": name,
                    "scheme": d["scheme"],
                    "point": str(d[keys[1]]),
                    "seed": d["seed"],
                    "a": va,
                    "b": vb,
                    "rel": rel,
                }
            )
    return rows
