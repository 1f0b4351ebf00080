"""Every scheme on the default scenario, and the expert generation (run by hand, not in CI).

1. Expert data: the largest set of ``learning.expert_sizes`` (6000 pairs) generated from scratch in
   a fresh directory on ``learning.workers`` processes: wall time, and time per traversal slot.
2. Each scheme as ``aisle run`` runs it (params.yaml defaults, seed 0, 2000 expert pairs, a prefix
   of the set above): total EE, average effective throughput, training and convergence wall times,
   evaluation time, solver failures and C1-C11 violations.

Usage: python benchmarks/bench_schemes.py [--seeds 0] [--set key=value ...] [--out benchmarks/schemes.json]
Writes the JSON and benchmarks/schemes.md.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path

from aisle.config import SCHEMES, load_configs, parse_override
from aisle.learning.expert import load_or_generate
from aisle.schemes import run_scheme
from aisle.sources import ROOT


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", default="0", help="comma-separated run seeds")
    ap.add_argument("--schemes", default=",".join(SCHEMES))
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "schemes.json"))
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        overrides = dict(parse_override(o) for o in args.overrides)
        overrides["learning.expert_dir"] = tmp
        c = load_configs(ROOT / "params.yaml", overrides)
        sc, lc = c.scenario, c.learning
        train_sc = lc.train_scenario(sc)
        big = max(lc.expert_sizes)
        t0 = time.perf_counter()
        data, _ = load_or_generate(
            tmp, train_sc, lc.expert_seed, big, lc.workers, progress=True, warm_start=lc.warm_start
        )
        expert_wall = time.perf_counter() - t0
        expert = {
            "pairs": big,
            "episodes": data.n_episodes,
            "workers": lc.workers,
            "wall_s": expert_wall,
            "ms_per_traversal_slot": expert_wall / big * 1e3,
            "warm_start": lc.warm_start,
        }
        print(
            f"expert: {big} pairs in {expert_wall:.1f} s on {lc.workers} workers "
            f"({expert['ms_per_traversal_slot']:.1f} ms per traversal slot)",
            flush=True,
        )
        runs = []
        for seed in [int(s) for s in args.seeds.split(",")]:
            for name in args.schemes.split(","):
                t0 = time.perf_counter()
                r = run_scheme(name, sc, lc, seed, progress=False)
                ep = r.episode
                row = {
                    "scheme": name,
                    "seed": seed,
                    "total_ee": ep.total_ee,
                    "avg_effective_throughput": ep.effective_throughput(sc),
                    "train_wall_s": r.train_wall_s,
                    "converge_episode": r.converge_episode,
                    "converge_wall_s": r.converge_wall_s,
                    "eval_wall_s": r.eval_wall_s,
                    "wall_s": time.perf_counter() - t0,
                    "solver_failures": ep.solver_failures,
                    "training_solver_failures": r.training_solver_failures,
                    "constraint_violations": len(ep.verify(sc).violations),
                    "training_curve": [row["total_ee"] for row in r.log],
                }
                runs.append(row)
                print(
                    f"{name:12s} seed {seed}: total EE {row['total_ee']:.4f}, eff. throughput "
                    f"{row['avg_effective_throughput']:.3f}, train {row['train_wall_s']:.1f} s, converged "
                    f"{row['converge_wall_s']} s (episode {row['converge_episode']}), eval {row['eval_wall_s']:.1f} s",
                    flush=True,
                )
    import clarabel
    import cvxpy
    import torch

    meta = {
        "machine": platform.platform(),
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "cvxpy": cvxpy.__version__,
        "clarabel": clarabel.__version__,
        "torch": torch.__version__,
        "date": time.strftime("%Y-%m-%d"),
        "overrides": args.overrides,
        "episodes": lc.episodes,
        "expert_pairs": lc.expert_pairs,
        "slots": sc.slots,
    }
    Path(args.out).write_text(json.dumps({"meta": meta, "expert": expert, "runs": runs}, indent=1) + "\n")
    lines = [
        f"Machine: {meta['machine']}, {meta['cpus']} CPUs; {meta['date']}; T = {sc.slots}, "
        f"{lc.expert_pairs} expert pairs, {lc.episodes} episodes; overrides {args.overrides or 'none'}.",
        "",
        f"Expert data: {big} pairs ({data.n_episodes} episodes) in {expert_wall:.1f} s on {lc.workers} workers, "
        f"{expert['ms_per_traversal_slot']:.1f} ms per traversal slot.",
        "",
        "| scheme | seed | total EE (bit/J/Hz) | avg eff. throughput (bit/s/Hz) | train s | converged s (episode) "
        "| eval s | solver failures | C1-C11 violations |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in runs:
        conv = "-" if r["converge_wall_s"] is None else f"{r['converge_wall_s']:.1f} ({r['converge_episode']})"
        lines.append(
            f"| {r['scheme']} | {r['seed']} | {r['total_ee']:.4f} | {r['avg_effective_throughput']:.3f} | "
            f"{r['train_wall_s']:.1f} | {conv} | {r['eval_wall_s']:.1f} | {r['solver_failures']} | "
            f"{r['constraint_violations']} |"
        )
    Path(args.out).with_suffix(".md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
