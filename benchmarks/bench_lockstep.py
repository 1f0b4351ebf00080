"""Trainings in lock step against the same trainings one after another (issue 13; run by hand).

For each trained scheme, K trainings of the paper profile's default point (seeds 0..K-1, each
``--episodes`` episodes on the profile's expert data, which must exist: ``make pull`` or
``dvc repro``) are trained

- alone, one after the other (:func:`aisle.schemes.train_scheme`): ``alone_s``, the total;
- together, in lock step (:func:`aisle.schemes.train_schemes`): ``together_s``;

on one thread each, as a pipeline worker trains. It checks that each training's weights and log
(wall times aside) are the same bits both ways, and writes the numbers to
``benchmarks/lockstep.json``.

Usage: python benchmarks/bench_lockstep.py [--k 4] [--episodes 100] [--schemes aisle,tdq]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import platform
import subprocess
import time
from pathlib import Path

import torch

from aisle.experiments.points import all_points, load, resolve
from aisle.learning.expert import load_or_generate
from aisle.schemes import train_scheme, train_schemes

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


def tasks(scheme: str, k: int, episodes: int) -> list:
    raw = load(ROOT / "params.yaml")
    point = next(p for p in all_points(raw, "paper") if p.scheme == scheme and p.figure == "fig8_slots")
    out = []
    for seed in range(k):
        r = resolve(raw, "paper", point, expert_dir=ROOT / "results" / "paper" / "expert")
        lcfg = dataclasses.replace(r.lcfg, episodes=episodes)
        train_sc = lcfg.train_scenario(r.scenario)
        expert, _ = load_or_generate(
            lcfg.expert_dir,
            train_sc,
            lcfg.expert_seed,
            lcfg.expert_pairs,
            warm_start=lcfg.warm_start,
            allow_generate=False,
        )
        out.append((scheme, r.scenario, lcfg, seed, expert))
    return out


def bits(tr) -> tuple:
    log = [{k: v for k, v in row.items() if k != "wall_s"} for row in tr.log]
    return [v.numpy().tobytes() for v in tr.q_state.values()], log


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--k", type=int, default=4)
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--schemes", default="aisle,fsd,tdq,tps")
    ap.add_argument("--out", default=str(HERE / "lockstep.json"))
    args = ap.parse_args()
    rows = []
    for scheme in args.schemes.split(","):
        work = tasks(scheme, args.k, args.episodes)
        t0 = time.perf_counter()
        alone = [train_scheme(s, sc, lc, seed, expert=ex) for s, sc, lc, seed, ex in work]
        t1 = time.perf_counter()
        together = train_schemes(work)
        t2 = time.perf_counter()
        rows.append(
            {
                "scheme": scheme,
                "k": args.k,
                "episodes": args.episodes,
                "alone_s": round(t1 - t0, 2),
                "together_s": round(t2 - t1, 2),
                "speed_up": round((t1 - t0) / (t2 - t1), 3),
                "same_bits": all(bits(a) == bits(b) for a, b in zip(alone, together, strict=True)),
            }
        )
        print(rows[-1], flush=True)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=HERE, capture_output=True, text=True).stdout
    meta = {
        "machine": platform.platform(),
        "python": platform.python_version(),
        "torch": torch.__version__,
        "commit": commit.strip(),
        "date": time.strftime("%Y-%m-%d %H:%M"),
        "load_before": round(__import__("os").getloadavg()[0], 2),
    }
    Path(args.out).write_text(json.dumps({"meta": meta, "rows": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()
