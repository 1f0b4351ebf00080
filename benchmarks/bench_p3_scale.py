"""P3 with a rate floor past the paper's 3 users (issue 27; run by hand, not in CI).

1. The penalty SCA against the exact oracle (every order) at N = 4, 5, 6: ``--vectors`` gain
   vectors per N (log-uniform in [1e-11, 1e-9.5]), floors alternating 0.01 and 0.05 bit/s/Hz; the
   gap 1 - SCA / exact where the oracle meets the floor, and whether the SCA meets it.
2. The same with the phase-1 start forced to the swap search (what runs past 6 users) at N = 5, 6:
   what that start costs where the oracle can still tell.
3. The time of one floored P3 at N = 7, 8 (the swap-search start).

Usage: python benchmarks/bench_p3_scale.py [--vectors 16] [--out benchmarks/p3_scale.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np

import aisle.slot.power as power
from aisle import Scenario
from aisle.slot.power import solve_p3
from aisle.sources import ROOT


def gaps(base: Scenario, n: int, vectors: int, seed: int) -> dict:
    rng = np.random.default_rng(seed)
    s = base.replace(users_xyz=np.column_stack([rng.uniform(0, 500, (n, 2)), np.zeros(n)]))
    out, met, t_sca = [], [], 0.0
    for k in range(vectors):
        g = 10 ** rng.uniform(-11, -9.5, n)
        r = (0.01, 0.05)[k % 2]
        exact = solve_p3(s, g, "exact", min_rate=r)
        t0 = time.perf_counter()
        sca = solve_p3(s, g, "penalty_sca", min_rate=r)
        t_sca += time.perf_counter() - t0
        if exact.min_rate_met:
            out.append(1.0 - sca.sum_rate / exact.sum_rate)
            met.append(bool(sca.min_rate_met))
    a = np.array(out)
    return {
        "n_users": n,
        "vectors": vectors,
        "oracle_met": len(a),
        "sca_met": int(sum(met)),
        "median_gap": float(np.median(a)),
        "p90_gap": float(np.percentile(a, 90)),
        "max_gap": float(a.max()),
        "sca_ms": 1e3 * t_sca / vectors,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vectors", type=int, default=16)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "p3_scale.json"))
    args = ap.parse_args()
    base = Scenario.from_yaml(ROOT / "params.yaml")
    default = [gaps(base, n, args.vectors, 40 + n) for n in (4, 5, 6)]
    keep = power.FLOOR_ORDERS_EXHAUSTIVE_N
    try:
        power.FLOOR_ORDERS_EXHAUSTIVE_N = 4  # the swap-search start at N = 5, 6
        forced = [gaps(base, n, args.vectors, 40 + n) for n in (5, 6)]
    finally:
        power.FLOOR_ORDERS_EXHAUSTIVE_N = keep
    rng = np.random.default_rng(7)
    timing = []
    for n in (7, 8):
        s = base.replace(users_xyz=np.column_stack([rng.uniform(0, 500, (n, 2)), np.zeros(n)]))
        ts, met = [], 0
        for _ in range(5):
            g = 10 ** rng.uniform(-11, -9.5, n)
            t0 = time.perf_counter()
            res = solve_p3(s, g, "penalty_sca", min_rate=0.05)
            ts.append(time.perf_counter() - t0)
            met += res.min_rate_met
        timing.append({"n_users": n, "median_ms": 1e3 * float(np.median(ts)), "met": met, "of": 5})
    meta = {"machine": platform.platform(), "cpus": os.cpu_count(), "python": platform.python_version()}
    out = {"meta": meta, "all_orders_start": default, "swap_start": forced, "timing": timing}
    Path(args.out).write_text(json.dumps(out, indent=2) + "\n")
    for label, rows in (("all-orders start", default), ("swap-search start", forced)):
        for r in rows:
            print(
                f"{label:17s} N = {r['n_users']}: SCA met {r['sca_met']} of {r['oracle_met']}, gap median "
                f"{r['median_gap']:.2%}, p90 {r['p90_gap']:.2%}, max {r['max_gap']:.2%}"
            )
    for r in timing:
        print(f"N = {r['n_users']}: {r['median_ms']:.0f} ms per floored P3, floor met {r['met']} of {r['of']}")


if __name__ == "__main__":
    main()
