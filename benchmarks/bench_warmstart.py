"""Would warm starts across slots make the traversal cheaper, and at what cost? (run by hand)

Along traversal trajectories of the default scenario (from L0 and from random expert starts), each
slot's traversal is run twice at the same state: the paper's way (every association from the
paper's initial point: ascending-gain order, equal powers, the full penalty schedule) and warm
(every association from its own solution of the slot before, last penalty level only,
``run_slot(start=...)``). Reported: subproblem solves and wall time per traversal slot, and the
gap of the warm traversal's best EE to the paper's, slot by slot. The trajectory followed is the
paper's, so both see the same states.

Usage: python benchmarks/bench_warmstart.py [--slots 60] [--starts 3] [--out benchmarks/warmstart.json]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np

from aisle import Scenario
from aisle.learning.expert import episode_start
from aisle.model.associations import all_associations
from aisle.slot.run import run_slot
from aisle.sources import ROOT


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--slots", type=int, default=60)
    ap.add_argument("--starts", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "warmstart.json"))
    args = ap.parse_args()
    sc = Scenario.from_yaml(ROOT / "params.yaml")
    assocs = all_associations(sc)
    starts = [sc.start_xyz] + [episode_start(sc, 0, k) for k in range(args.starts - 1)]
    rows = []
    run_slot(sc, sc.start_xyz, None, assocs[0])  # compile
    for s_idx, start in enumerate(starts):
        pos, pv, last = np.asarray(start, float), None, None
        for t in range(args.slots):
            t0 = time.perf_counter()
            paper = [run_slot(sc, pos, pv, a) for a in assocs]
            t1 = time.perf_counter()
            warm = (
                paper
                if last is None
                else [run_slot(sc, pos, pv, a, start=(r.order, r.powers_w)) for a, r in zip(assocs, last, strict=False)]
            )
            t2 = time.perf_counter()
            best_p = max(r.ee for r in paper)
            best_w = max(r.ee for r in warm)
            if last is not None:
                rows.append(
                    {
                        "start": s_idx,
                        "t": t,
                        "paper_ms": (t1 - t0) * 1e3,
                        "warm_ms": (t2 - t1) * 1e3,
                        "paper_solves": sum(r.p2_solves + r.p3_solves for r in paper),
                        "warm_solves": sum(r.p2_solves + r.p3_solves for r in warm),
                        "gap": (best_p - best_w) / best_p,
                        "same_choice": int(np.argmax([r.ee for r in paper]) == np.argmax([r.ee for r in warm])),
                    }
                )
            last = warm
            b = paper[int(np.argmax([r.ee for r in paper]))]
            pos, pv = b.position, b.velocity_xy
    a = {k: np.array([r[k] for r in rows]) for k in rows[0]}
    summary = {
        "slots": len(rows),
        "paper_ms_median": float(np.median(a["paper_ms"])),
        "warm_ms_median": float(np.median(a["warm_ms"])),
        "paper_solves_mean": float(a["paper_solves"].mean()),
        "warm_solves_mean": float(a["warm_solves"].mean()),
        "gap_median": float(np.median(a["gap"])),
        "gap_worst": float(a["gap"].max()),
        "gap_best": float(a["gap"].min()),
        "same_choice_share": float(a["same_choice"].mean()),
    }
    meta = {"machine": platform.platform(), "python": platform.python_version(), "date": time.strftime("%Y-%m-%d")}
    Path(args.out).write_text(json.dumps({"meta": meta, "summary": summary, "rows": rows}, indent=1) + "\n")
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
