"""Each quantitative claim of the paper's §IV beside the number our figures give.

Read from the figures' CSVs and metrics (``figures_dir``), so the table says what the committed
figures show. Every row: the claim, the paper's number, ours, and one sentence on the difference
(its cause, where the model explains it; docs/model.md has the numbers behind the causes).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

__all__ = ["claims_table", "claims_markdown"]

_PAPER_ORDER = ["aisle", "fsd", "tdq", "tps"]
_NAMES = {"aisle": "AISLE", "fsd": "FSD", "tdq": "TDQ", "tps": "TPS", "upper_bound": "upper bound",
          "random": "random", "planned": "planned", "hover": "hover"}


def _sweep(figures_dir: Path, name: str) -> pd.DataFrame:
    return pd.read_csv(figures_dir / f"{name}.csv")


def _mean(df, scheme, col="total_ee"):
    return df[df.scheme == scheme].groupby("x_label", sort=False)[col].mean()


def _pct(a, b):
    return 100.0 * (b - a) / a


def claims_table(figures_dir: str | Path) -> pd.DataFrame:
    """The claims table (columns claim, figure, paper, ours, note)."""
    d = Path(figures_dir)
    rows = []

    def add(claim, figure, paper, ours, note):
        rows.append({"claim": claim, "figure": figure, "paper": paper, "ours": ours, "note": note})

    # ordering over Figs. 5-8
    sweeps = {f: _sweep(d, f) for f in ("fig5_6_elements", "fig7_power", "fig8_slots")}
    means = pd.concat(sweeps.values()).groupby("scheme").total_ee.mean()
    order = [s for s in means.sort_values(ascending=False).index if s in _PAPER_ORDER]
    full = " > ".join(f"{_NAMES[s]} {means[s]:.3g}" for s in means.sort_values(ascending=False).index)
    add("scheme ordering (Figs. 5-8): AISLE > FSD ≈ TDQ > TPS", "5-8", "AISLE > FSD ≈ TDQ > TPS",
        " > ".join(_NAMES[s] for s in order),
        f"Mean total EE over every sweep point: {full}. "
        + ("The order matches." if order == _PAPER_ORDER else
           "AISLE imitates the per-slot greedy expert, which the reflected gain holds at an IRS; schemes that are "
           "not held there (FSD, random, the planned trajectory) do better, and the DQN baselines have not learned "
           "to navigate in the episodes given."))
    # AISLE vs the upper bound (Fig. 4)
    f4 = json.loads((d / "fig4_dataset_size.json").read_text())
    gaps = {int(k): v["gap_to_upper_bound_pct"] for k, v in f4["by_size"].get("aisle", {}).items()}
    if gaps:
        smallest = min(gaps)
        add("AISLE about 0.8 % from the upper bound (Fig. 4)", "4", "0.8 %",
            f"{gaps[smallest]:.2f} % at {smallest} pairs (range {min(gaps.values()):.2f} to {max(gaps.values()):.2f} % "
            f"over {len(gaps)} sizes)",
            "Same size of gap: AISLE learns the traversal's associations, and with the expert's associations the "
            "episode is the upper bound's; the remaining gap is slots where the policy picks another association.")
    # convergence time
    conv = {s: {int(k): v["converge_wall_s"] for k, v in by.items()} for s, by in f4["by_size"].items()}
    a = conv.get("aisle", {})
    if a:
        lo, hi = min(a), max(a)
        fmt = lambda v: "not converged" if v is None else f"{v:.0f} s"            # noqa: E731
        add("AISLE converges in 12,619 s at 2000 pairs, 11,658 s at 6000", "4(f)", "12,619 s → 11,658 s",
            f"{fmt(a[lo])} at {lo} → {fmt(a[hi])} at {hi}",
            "Four orders of magnitude apart: one slot here costs about 6 ms (compiled, warm-started convex "
            "subproblems) where the paper's setup solved cvxpy problems from scratch; the definition counts an "
            "episode whose soft policy strays from the expert as not converged.")
        f_ = conv.get("fsd", {})
        faster = [k for k in a if f_.get(k) is not None and a[k] is not None and f_[k] < a[k]]
        add("FSD converges faster than AISLE (Fig. 4(f))", "4(f)", "at every size",
            f"at {len(faster)} of {len(a)} sizes",
            "FSD's P3 keeps one order and only optimises powers, so its slots are cheaper; whether it also settles "
            "in fewer episodes depends on the episodes its soft policy strays.")
    # elements and power
    f5 = sweeps["fig5_6_elements"]
    ae = _mean(f5, "aisle")
    if "100" in ae.index and "250" in ae.index:
        add("+49.9 % EE from 100² to 250² elements (AISLE, Fig. 5)", "5", "+49.9 %", f"{_pct(ae['100'], ae['250']):+.1f} %",
            "The reflected term grows as (J_I J_si)² but the direct link dominates away from the IRSs (about 70 times "
            "the reflected term at 100 m), so more elements matter mostly where the UAV stays near an IRS.")
    thr = _mean(f5, "aisle", "avg_effective_throughput")
    steps = np.diff(thr.to_numpy())
    add("effective-throughput steps shrink from 1.4 to 0.9 bit/s/Hz (Fig. 6)", "6", "1.4 → 0.9",
        " → ".join(f"{s:+.2f}" for s in steps) if len(steps) else "-",
        "Our SNR is far lower than the paper's (about 0 dB at 100 m with all power, docs/model.md), so fewer slots "
        "clear R_min = 1 bit/s/Hz and the steps follow where the UAV ends up, not a saturating probability.")
    f7 = sweeps["fig7_power"]
    ap = _mean(f7, "aisle")
    if "20" in ap.index and "30" in ap.index:
        add("+55.6 % EE from 20 to 30 dBm (AISLE, Fig. 7)", "7", "+55.6 %", f"{_pct(ap['20'], ap['30']):+.1f} %",
            "At low SNR the rate grows almost linearly with power, so ten times the power gives far more than "
            "the paper's +55.6 %; flight power dwarfs the transmit power either way.")
    f8 = sweeps["fig8_slots"]
    a8 = f8[f8.scheme == "aisle"].groupby("x").total_ee.mean().sort_index()
    t8 = f8[f8.scheme == "tdq"].groupby("x").total_ee.mean().sort_index()
    if len(a8) > 1:
        per200 = float(np.mean(np.diff(a8.to_numpy()) / np.diff(a8.index.to_numpy()) * 200))
        add("about +7 bit/J/Hz per extra 200 slots (AISLE, Fig. 8)", "8", "+7 per 200 slots", f"{per200:+.2f} per 200 slots",
            "The slot EE here is about 0.009 bit/J/Hz once AISLE settles (at the IRS that holds the greedy expert), "
            "against the paper's about 0.035: the SPEC's constants give a far lower SNR.")
    if len(a8) > 1 and len(t8) == len(a8):
        g = (a8 - t8).to_numpy()
        add("AISLE − TDQ gap widens from 0.08 to 1.55 bit/J/Hz (Fig. 8)", "8", "0.08 → 1.55", f"{g[0]:.2f} → {g[-1]:.2f}",
            "The gap grows with T because both per-slot EEs are roughly constant once settled; its size follows "
            "how far TDQ's greedy path settles from the users.")
    # starts
    f9 = _sweep(d, "fig9_start")
    a9, s9 = _mean(f9, "aisle"), _mean(f9, "fsd")
    if len(a9):
        rel = {k: _pct(a9[k], s9[k]) for k in a9.index if k in s9.index}
        add("FSD close to AISLE from (0, 0) and (0, 500), not from (500, 0) and (500, 500) (Fig. 9)", "9",
            "close, close, apart, apart", ", ".join(f"{k}: {v:+.0f} %" for k, v in rel.items()),
            "FSD keeps the order of the first slot for the whole flight; where its P2 path is not held by an IRS it can "
            "beat AISLE, which imitates the greedy expert.")
        tp, td = _mean(f9, "tps"), _mean(f9, "tdq")
        above = [k for k in tp.index if k in td.index and tp[k] > td[k]]
        add("TPS above TDQ only from (0, 500) (Fig. 9)", "9", "(0, 500) only", ", ".join(above) if above else "none",
            "Both DQN baselines are undertrained in the episodes given; their ordering from a start is not stable "
            "across seeds (docs/benchmarks.md).")
    # the upper bound against the trajectory-level result
    tj = json.loads((d / "trajectories.json").read_text())
    if "planned" in tj and "upper_bound" in tj:
        ratio = tj["planned"]["total_ee"] / tj["upper_bound"]["total_ee"]
        add("the upper bound bounds the schemes (Figs. 4-9)", "4-9, trajectories", "an upper bound",
            f"planned {tj['planned']['total_ee']:.3g} = {ratio:.2f} × upper bound {tj['upper_bound']['total_ee']:.3g}",
            "The paper's upper bound is the per-slot greedy optimum: planning all slots at once (aisle/planning.py) "
            "flies past the IRS that holds it and serves the user from above.")
    return pd.DataFrame(rows)


def claims_markdown(table: pd.DataFrame, profile: str) -> str:
    lines = [f"# The paper's claims beside ours ({profile} profile)", "",
             "Generated by `notebooks/claims.py` from the figures' CSVs; the causes are in docs/model.md.", "",
             "| claim | figure | paper | ours | note |", "|---|---|---|---|---|"]
    for r in table.itertuples():
        lines.append(f"| {r.claim} | {r.figure} | {r.paper} | {r.ours} | {r.note} |")
    return "\n".join(lines) + "\n"
