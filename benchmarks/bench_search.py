"""The local association search (issue 27; run by hand, not in CI).

1. Its gap to the exhaustive traversal wherever that fits (S^N <= 729): for each size and user
   layout, :func:`aisle.experiments.scale.search_gap` along the exhaustive trajectory's first
   ``--slots`` slots (same states, same warm starts, one record cache).
2. Its speed at N = 8, S = 4 (the target: one expert slot <= 50 ms on this 2-core machine): the
   wall time per expert slot along a ``--episode-slots`` upper-bound episode, and the whole
   episode, checked by the C1-C11 verifier.
3. AISLE at N = 8, S = 4 and the paper's sizes (the target: 100 training episodes <= 5 min): its
   expert set (``learning.expert_pairs`` on ``learning.workers`` processes) and its training
   (``learning.episodes``, factored heads), timed apart.

Usage: python benchmarks/bench_search.py [--slots 5] [--layouts 3] [--episode-slots 200]
           [--skip-gap] [--out benchmarks/search.json]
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

from aisle import Scenario
from aisle.experiments.scale import scale_scenario, search_gap
from aisle.learning.env import UavEnv
from aisle.model.verify import verify
from aisle.sources import ROOT

SIZES = [(3, 2), (4, 2), (6, 2), (4, 3), (6, 3), (3, 4), (4, 4)]


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def gaps(base: Scenario, slots: int, layouts: int) -> list[dict]:
    rows = []
    for n, s in SIZES:
        for seed in range(layouts):
            t0 = time.perf_counter()
            g = search_gap(scale_scenario(base, n, s, seed), slots)
            rows.append(
                {
                    "n_users": n,
                    "n_irs": s,
                    "users_seed": seed,
                    "slots": slots,
                    "max_gap": float(g["gap"].max()),
                    "mean_gap": float(g["gap"].mean()),
                    "same_association": int(g["same"].sum()),
                    "local_evaluated": g["local_evaluated"].tolist(),
                    "exhaustive_evaluated": int(g["exhaustive_evaluated"][0]),
                    "wall_s": time.perf_counter() - t0,
                }
            )
    return rows


def speed(base: Scenario, slots: int) -> dict:
    sc = scale_scenario(base, 8, 4, 0).replace(slots=slots, traversal_search="local")
    env = UavEnv(sc, warm_start=True)
    env.reset()
    env.expert_action()  # compile and warm the kernels outside the timing
    env.reset()
    env.cache.clear()
    per_slot, evaluated = [], []
    t_episode = time.perf_counter()
    for _ in range(slots):
        c0, t0 = env.candidates_evaluated, time.perf_counter()
        a = env.expert_action()
        per_slot.append(time.perf_counter() - t0)
        evaluated.append(env.candidates_evaluated - c0)
        env.step(a)
    wall = time.perf_counter() - t_episode
    r = env.records
    report = verify(
        sc,
        np.vstack([sc.start_xyz] + [x.position for x in r]),
        np.array([x.assoc for x in r]),
        np.array([x.order for x in r]),
        np.array([x.powers_w for x in r]),
    )
    return {
        "n_users": 8,
        "n_irs": 4,
        "slots": slots,
        "median_slot_ms": 1e3 * float(np.median(per_slot)),
        "max_slot_ms": 1e3 * float(np.max(per_slot)),
        "mean_evaluated": float(np.mean(evaluated)),
        "max_evaluated": int(np.max(evaluated)),
        "episode_s": wall,
        "total_ee": env.total_ee,
        "verifier": str(report),
        "verifier_ok": bool(report.ok),
    }


def training(base: Scenario) -> dict:
    import tempfile

    from aisle.config import load_configs
    from aisle.learning.expert import load_or_generate
    from aisle.schemes import train_scheme

    lcfg = load_configs(ROOT / "params.yaml").learning
    sc = scale_scenario(base, 8, 4, 0)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        expert, _ = load_or_generate(
            tmp, sc, lcfg.expert_seed, lcfg.expert_pairs, lcfg.workers, warm_start=lcfg.warm_start
        )
        expert_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        trained = train_scheme("aisle", sc, lcfg, 0, expert=expert)
        train_s = time.perf_counter() - t0
    return {
        "n_users": 8,
        "n_irs": 4,
        "expert_pairs": len(expert),
        "workers": lcfg.workers,
        "expert_s": expert_s,
        "episodes": lcfg.episodes,
        "slots": sc.slots,
        "heads": list(trained.heads) if trained.heads is not None else None,
        "train_s": train_s,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--slots", type=int, default=5)
    ap.add_argument("--layouts", type=int, default=3)
    ap.add_argument("--episode-slots", type=int, default=200)
    ap.add_argument("--skip-gap", action="store_true", help="keep the file's gap rows (part 1) as they are")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "search.json"))
    args = ap.parse_args()
    base = Scenario.from_yaml(ROOT / "params.yaml")
    out = {
        "meta": {
            "cpu": cpu_model(),
            "cpus": os.cpu_count(),
            "machine": platform.platform(),
            "python": platform.python_version(),
        },
        "gap": json.loads(Path(args.out).read_text())["gap"] if args.skip_gap else gaps(base, args.slots, args.layouts),
        "speed": speed(base, args.episode_slots),
        "training": training(base),
    }
    Path(args.out).write_text(json.dumps(out, indent=2) + "\n")
    print(f"machine: {out['meta']['cpu']}, {out['meta']['cpus']} CPUs\n")
    print("| N | S | layout | max gap | mean gap | same | local evaluated | exhaustive |")
    print("|---|---|---|---|---|---|---|---|")
    for r in out["gap"]:
        print(
            f"| {r['n_users']} | {r['n_irs']} | {r['users_seed']} | {r['max_gap']:.2%} | {r['mean_gap']:.2%} | "
            f"{r['same_association']}/{r['slots']} | {max(r['local_evaluated'])} | {r['exhaustive_evaluated']} |"
        )
    s = out["speed"]
    print(
        f"\nN = 8, S = 4: {s['median_slot_ms']:.1f} ms per expert slot (median; max {s['max_slot_ms']:.1f}), "
        f"{s['mean_evaluated']:.1f} associations evaluated per slot, {s['slots']} slots in {s['episode_s']:.1f} s; "
        f"{s['verifier']}"
    )
    t = out["training"]
    print(
        f"AISLE at N = 8, S = 4: {t['expert_pairs']} expert pairs in {t['expert_s']:.1f} s on {t['workers']} workers, "
        f"{t['episodes']} training episodes of {t['slots']} slots in {t['train_s']:.1f} s"
    )


if __name__ == "__main__":
    main()
