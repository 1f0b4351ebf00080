"""Per-slot solver benchmark (run by hand, not in CI).

Times one P2 solve (solve_p2), one P3 solve (solve_p3, penalty SCA), P2 + P3 for one association
(run_slot) and one traversal slot (all 8 associations; also on two worker processes, SlotPool),
at random states of the default scenario,
with the subproblems solved three ways: "fast" (compiled once, Clarabel updated in place),
"cvxpy" (cvxpy's own DPP cache) and "rebuild" (a new cvxpy problem every solve).

Usage: python benchmarks/bench_slot.py [--states 40] [--out benchmarks/slot.json]
Writes the JSON and prints a Markdown table.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np

import aisle.solvers.compiled as solvers
from aisle import Scenario
from aisle.learning.env import UavEnv
from aisle.model.channel import composite_gain
from aisle.model.noma import order_by_gain
from aisle.slot.pool import SlotPool
from aisle.slot.position import solve_p2
from aisle.slot.power import solve_p3
from aisle.slot.run import run_slot
from aisle.slot.traversal import traverse
from aisle.sources import ROOT


def states(scenario, n, seed):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        uav = np.array([*rng.uniform(0, 500, 2), rng.uniform(scenario.z_min_m, scenario.z_max_m)])
        out.append((uav, rng.uniform(-15, 15, 2), rng.integers(0, scenario.n_irs, scenario.n_users)))
    return out


def measure(fn, items):
    """Wall times (s) and per-call counters of fn over items (after one warm-up call)."""
    fn(*items[0])
    times, solves, wall, solver = [], [], [], []
    for it in items:
        t0 = time.perf_counter()
        stats = fn(*it)
        times.append(time.perf_counter() - t0)
        solves.append(stats.solves)
        wall.append(stats.wall_s)
        solver.append(stats.solver_s)
    t = np.array(times)
    return dict(
        median_ms=float(np.median(t) * 1e3),
        p90_ms=float(np.percentile(t, 90) * 1e3),
        solves_median=float(np.median(solves)),
        share_in_solve_calls=float(np.sum(wall) / np.sum(t)),
        share_in_clarabel=float(np.sum(solver) / np.sum(t)),
    )


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--states", type=int, default=40)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "slot.json"))
    ap.add_argument("--modes", default="fast,cvxpy,rebuild")
    args = ap.parse_args(argv)
    s = Scenario.from_yaml(ROOT / "params.yaml")
    items = states(s, args.states, args.seed)

    def p2(uav, vel, assoc):
        order = order_by_gain(composite_gain(s, uav, assoc))
        return solve_p2(s, uav, vel, assoc, np.full(s.n_users, s.p_max_w / s.n_users), order).stats

    def p3(uav, vel, assoc):
        return solve_p3(s, composite_gain(s, uav, assoc), "penalty_sca").stats

    def slot(uav, vel, assoc):
        rec = run_slot(s, uav, vel, assoc)
        return solvers.SolveStats(
            solves=rec.p2_solves + rec.p3_solves, wall_s=rec.solve_wall_s, solver_s=rec.clarabel_s
        )

    def trav(uav, vel, assoc):
        recs = traverse(s, uav, vel).records
        return solvers.SolveStats(
            solves=sum(r.p2_solves + r.p3_solves for r in recs),
            wall_s=sum(r.solve_wall_s for r in recs),
            solver_s=sum(r.clarabel_s for r in recs),
        )

    def trav_pool(pool):
        def run(uav, vel, assoc):
            env = UavEnv(s, pool=pool)
            env.set_state(uav, vel)
            recs = env.all_records()
            return solvers.SolveStats(
                solves=sum(r.p2_solves + r.p3_solves for r in recs),
                wall_s=sum(r.solve_wall_s for r in recs) / pool.workers,
                solver_s=sum(r.clarabel_s for r in recs) / pool.workers,
            )

        return run

    results = {}
    for mode in args.modes.split(","):
        os.environ["AISLE_SOLVER_MODE"] = mode
        n_trav = max(4, args.states // (2 if mode == "fast" else 8))
        results[mode] = {
            "p2": measure(p2, items),
            "p3": measure(p3, items),
            "p2_plus_p3_slot": measure(slot, items),
            "traversal_slot": measure(trav, items[:n_trav]),
        }
        if mode == "fast":
            with SlotPool(s, 2) as pool:
                results[mode]["traversal_slot_2_workers"] = measure(trav_pool(pool), items[:n_trav])
    os.environ.pop("AISLE_SOLVER_MODE", None)
    import clarabel
    import cvxpy

    meta = dict(
        machine=platform.platform(),
        processor=platform.processor() or platform.machine(),
        cpus=os.cpu_count(),
        python=platform.python_version(),
        numpy=np.__version__,
        cvxpy=cvxpy.__version__,
        clarabel=clarabel.__version__,
        states=args.states,
        date=time.strftime("%Y-%m-%d"),
    )
    Path(args.out).write_text(json.dumps(dict(meta=meta, results=results), indent=2) + "\n")
    print(
        f"machine: {meta['machine']}, {meta['cpus']} CPUs, python {meta['python']}, "
        f"cvxpy {meta['cvxpy']}, clarabel {meta['clarabel']}"
    )
    print("| what | mode | median ms | p90 ms | subproblem solves (median) | time in solve calls | in Clarabel |")
    print("|---|---|---|---|---|---|---|")
    for what in ("p2", "p3", "p2_plus_p3_slot", "traversal_slot", "traversal_slot_2_workers"):
        for mode, res in results.items():
            if what not in res:
                continue
            r = res[what]
            print(
                f"| {what} | {mode} | {r['median_ms']:.2f} | {r['p90_ms']:.2f} | {r['solves_median']:.0f} | "
                f"{r['share_in_solve_calls']:.0%} | {r['share_in_clarabel']:.0%} |"
            )


if __name__ == "__main__":
    main()
