"""Factored against flat action heads where both fit (issue 27; run by hand, not in CI).

A sum of per-user heads cannot represent how users sharing an IRS split its rows, nor P3's
coupling of the users; this measures what that approximation costs at the paper's N = 3, S = 2,
where the flat network (8 outputs, 384 with TDQ's moves) still fits: each learned discrete scheme
(AISLE, FSD, TDQ, TPS) with ``learning.heads`` flat and factored, the same training seeds, the
params.yaml defaults (with each scheme's ``learning.tuned`` values) under a reading, and the greedy
evaluation's total EE. The verdict per scheme: the two means' difference against the seeds' spread
(each side's sample standard deviation).

Usage: aisle mode exec -- python benchmarks/bench_heads.py [--seeds 0,1,2,3,4] [--reading free-space]
           [--schemes aisle,fsd,tdq,tps] [--set key=value ...] [--workers 2] [--out benchmarks/heads.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path

import numpy as np
from joblib import Parallel, delayed

from aisle.config import load_configs, load_params, parse_override, tuned_overrides
from aisle.experiments.points import reading_overrides
from aisle.learning.expert import load_or_generate
from aisle.schemes import run_scheme
from aisle.sources import ROOT


def one(raw, overrides, scheme, heads, seed):
    c = load_configs(raw, {**tuned_overrides(raw, scheme), **overrides, "learning.heads": heads})
    t0 = time.perf_counter()
    r = run_scheme(scheme, c.scenario, c.learning, seed)
    return {
        "scheme": scheme,
        "heads": heads,
        "seed": seed,
        "total_ee": r.episode.total_ee,
        "constraint_violations": len(r.episode.verify(c.scenario).violations),
        "wall_s": time.perf_counter() - t0,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0,1,2,3,4")
    ap.add_argument("--reading", default="free-space")
    ap.add_argument("--schemes", default="aisle,fsd,tdq,tps")
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "heads.json"))
    args = ap.parse_args()
    raw = load_params(ROOT / "params.yaml")
    seeds = [int(s) for s in args.seeds.split(",")]
    schemes = args.schemes.split(",")
    with tempfile.TemporaryDirectory() as tmp:
        overrides = {**reading_overrides(raw, args.reading), **dict(parse_override(o) for o in args.overrides)}
        overrides["learning.expert_dir"] = tmp
        overrides["learning.workers"] = 1
        c = load_configs(raw, overrides)
        load_or_generate(
            tmp,
            c.learning.train_scenario(c.scenario),
            c.learning.expert_seed,
            c.learning.expert_pairs,
            args.workers,
            warm_start=c.learning.warm_start,
        )  # once, before the parallel runs
        t0 = time.perf_counter()
        rows = Parallel(n_jobs=args.workers)(
            delayed(one)(raw, overrides, s, h, seed) for s in schemes for h in ("flat", "factored") for seed in seeds
        )
        wall = time.perf_counter() - t0
    verdict = []
    for s in schemes:
        ee = {
            h: np.array([r["total_ee"] for r in rows if r["scheme"] == s and r["heads"] == h])
            for h in ("flat", "factored")
        }
        spread = max(float(ee["flat"].std(ddof=1)), float(ee["factored"].std(ddof=1))) if len(seeds) > 1 else 0.0
        diff = float(ee["factored"].mean() - ee["flat"].mean())
        verdict.append(
            {
                "scheme": s,
                "flat_mean": float(ee["flat"].mean()),
                "factored_mean": float(ee["factored"].mean()),
                "difference": diff,
                "spread": spread,
                "within_spread": abs(diff) <= spread,
            }
        )
    meta = {
        "machine": platform.platform(),
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "date": time.strftime("%Y-%m-%d"),
        "reading": args.reading,
        "overrides": args.overrides,
        "seeds": seeds,
        "wall_s": wall,
    }
    Path(args.out).write_text(json.dumps({"meta": meta, "verdict": verdict, "runs": rows}, indent=1) + "\n")
    for v in verdict:
        print(
            f"{v['scheme']:6s} flat {v['flat_mean']:.4f}  factored {v['factored_mean']:.4f}  "
            f"difference {v['difference']:+.4f}  spread {v['spread']:.4f}  within: {v['within_spread']}"
        )


if __name__ == "__main__":
    main()
