"""The trajectory-level scheme `planned` on the default scenario, T = 200 and 1000 (run by hand).

Each run is what `aisle run --scheme planned` does: the greedy run (the traversal from L0), then
:func:`aisle.planning.plan_trajectory` from it and from a fly-to-the-user-and-circle start per
user. Reported: wall time of the whole run, of the planning, the first (compiling) position step,
subproblem solves, and the total EE of every start before and after its first round.

Usage: python benchmarks/bench_planning.py [--slots 200,1000] [--out benchmarks/planning.json]
"""

from __future__ import annotations

import argparse
import json
import platform
import tempfile
import time
from pathlib import Path

from aisle.config import load_configs
from aisle.schemes import run_scheme
from aisle.sources import ROOT


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--slots", default="200,1000")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "planning.json"))
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for T in (int(x) for x in args.slots.split(",")):
            c = load_configs(ROOT / "params.yaml", {"scenario.slots": T, "learning.expert_dir": tmp})
            sc, lc, pc = c.scenario, c.learning, c.planning
            t0 = time.perf_counter()
            greedy = run_scheme("upper_bound", sc, lc)
            t1 = time.perf_counter()
            planned = run_scheme("planned", sc, lc, planning=pc)
            t2 = time.perf_counter()
            row = {
                "slots": T,
                "greedy_total_ee": greedy.episode.total_ee,
                "planned_total_ee": planned.episode.total_ee,
                "greedy_wall_s": t1 - t0,
                "planned_run_wall_s": t2 - t1,
                "planning_wall_s": planned.planning["wall_s"],
                "subproblem_solves": planned.planning["subproblem_solves"],
                "starts": planned.planning["starts"],
                "best_start": planned.planning["best_start"],
                "solver_failures": planned.episode.solver_failures,
                "violations": len(planned.episode.verify(sc).violations),
            }
            rows.append(row)
            print(json.dumps(row), flush=True)
    meta = {"machine": platform.platform(), "python": platform.python_version(), "date": time.strftime("%Y-%m-%d")}
    Path(args.out).write_text(json.dumps({"meta": meta, "runs": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()
