"""The figures' headline numbers as tables a person can read (``aisle experiments metrics``).

``dvc metrics show`` flattens every figure's JSON into one row of hundreds of columns. Here each
figure is one small table: schemes down, sweep values across, a column block per reading (total
EE in bit/J/Hz), read from the committed ``<figure>.json`` files; then the layouts' k-of-K claims
and the calibration's distances.
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

__all__ = ["metrics_tables", "render_metrics"]

#: figure -> how its JSON holds total EE: scheme -> {x: value}
_SWEEPS = ("fig5_6_elements", "fig7_power", "fig8_slots", "fig9_start")


def _ordered(df: pd.DataFrame) -> pd.DataFrame:
    """Columns in numeric order where they are numbers (JSON keys are text: "100" < "50")."""
    try:
        return df[sorted(df.columns, key=lambda c: float(c))]
    except (TypeError, ValueError):
        return df


def _read(path: Path):
    return json.loads(path.read_text()) if path.is_file() else None


def metrics_tables(figures_dir: str | Path, readings: list[str]) -> dict[str, pd.DataFrame]:
    """Title -> table, for every figure whose JSON exists under ``figures_dir/<reading>/`` (and the
    calibration in ``figures_dir``). Columns: (reading, x)."""
    root = Path(figures_dir)
    out: dict[str, pd.DataFrame] = {}

    def block(name, to_frame):
        parts = {}
        for r in readings:
            data = _read(root / r / f"{name}.json")
            if data is not None:
                parts[r] = _ordered(to_frame(data))
        return pd.concat(parts, axis=1) if parts else None

    tables = {
        "Fig. 4: total EE of the greedy evaluation, by expert pairs": block(
            "fig4_dataset_size",
            lambda d: pd.DataFrame(
                {s: {int(k): v["total_ee"] for k, v in by.items()} for s, by in d["by_size"].items()}
            ).T.sort_index(axis=1),
        ),
        **{f"{name}: total EE": block(name, lambda d: pd.DataFrame(d["total_ee"]).T) for name in _SWEEPS},
        "trajectories (the default point): total EE": block(
            "trajectories", lambda d: pd.DataFrame({s: {"total EE": v["total_ee"]} for s, v in d.items()}).T
        ),
        "qos: total EE by rate floor (bit/s/Hz)": block(
            "qos", lambda d: pd.DataFrame({s: {k: v["total_ee"] for k, v in by.items()} for s, by in d.items()}).T
        ),
        "layouts: total EE by users seed": block("layouts", lambda d: pd.DataFrame(d["total_ee"]).T),
        "layouts: claims, k of K layouts": block(
            "layouts",
            lambda d: (
                pd.DataFrame(
                    {
                        c: {"holds": f"{v['holds']} of {v['layouts']}", "95 %": f"{v['low']:.2f}-{v['high']:.2f}"}
                        for c, v in d["claims"].items()
                    }
                ).T
            ),
        ),
        "scale: total EE / the upper bound's, by size (mean over layouts)": block(
            "scale", lambda d: pd.DataFrame(d["vs_upper_bound"]).T
        ),
    }
    out.update({k: v for k, v in tables.items() if v is not None})
    cal = _read(root / "calibration.json")
    if cal is not None:
        rows = {n: {"beta": r["beta"], "distance": r["distance"]} for n, r in cal["readings"].items()}
        rows["nearest cell"] = {"beta": cal["nearest_cell"]["beta"], "distance": cal["nearest_cell"]["distance"]}
        out["calibration: distance to the paper's numbers (RMS relative error)"] = pd.DataFrame(rows).T
    return out


def render_metrics(tables: dict[str, pd.DataFrame]) -> str:
    """The tables as text: a title line, then the table (4 significant digits)."""
    parts = []
    for title, t in tables.items():
        parts.append(f"## {title}\n{t.to_string(float_format=lambda v: f'{v:.4g}')}\n")
    return "\n".join(parts)
