"""Would updating every k steps (with k x the batch) leave the trained schemes' results alone?
(issue 13's "learner" lever; run by hand, not in CI.)

The paper's Algorithm 1 updates the Q-network once per environment step. An update of the
project's 64-64 network is mostly per-operation overhead, so the hope is that updating every k-th
step on a k-times larger batch draws as many rows in much less update time. It changes the
algorithm, so before the project adopts it this study asks whether the results move beyond seed
noise (docs/benchmarks.md, "Updates every k steps").

For each trained scheme of Fig. 4 (AISLE, FSD, TDQ, TPS) on the default scenario (2000 expert
pairs, 100 episodes) and each seed, it trains and evaluates the scheme with

- k = 1 and params.yaml's batch (32: the project's default, the paper's algorithm);
- k = 2 and twice the batch, k = 4 and four times it;

DQN's target copies kept at the same environment steps to within k - 1 (``target_update`` / k; k
must divide it), and
writes each run's evaluation total EE, its mean training total EE over the last 10 episodes, its
updates and its wall time.

This script changes the update cadence by wrapping the agents' ``ready`` (an agent updates only
at every k-th step it would have updated at); nothing in ``aisle`` has the option. With k = 1 no
wrapper is installed, so those runs are the pipeline's own: ``k1_equals_paper_store`` counts, per
reading, the k = 1 runs whose evaluation total EE equals the paper store's Fig. 4 point at 2000
pairs exactly (when ``results/paper/runs`` holds it; the defaults are the as-printed reading).

Usage: python benchmarks/study_update_every.py [--seeds 0,1,2,3,4] [--ks 1,2,4]
       [--schemes aisle,fsd,tdq,tps] [--episodes N] [--jobs 2] [--out benchmarks/update_every.json]
       python benchmarks/study_update_every.py --recheck   (only the store check of --out)
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import platform
import subprocess
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
PARAMS = HERE.parent / "params.yaml"
SCHEMES = ("aisle", "fsd", "tdq", "tps")


def every_k(k: int) -> None:
    """Make every IQ-Learn and DQN agent update at every k-th step it is ready at."""
    from aisle.learning.agents import DQN, IQLearn

    for cls in (IQLearn, DQN):
        ready = cls.ready

        def wrapped(self, ready=ready):
            if not ready(self):
                return False
            # not in the agent's state_dict: a resumed training would restart the count (the
            # study makes no checkpoints)
            self._ready_calls = getattr(self, "_ready_calls", 0) + 1
            return (self._ready_calls - 1) % k == 0  # the first ready step updates, as with k = 1

        cls.ready = wrapped


def one(scheme: str, seed: int, k: int, expert_dir: str, episodes: int | None = None) -> dict:
    """Train and evaluate ``scheme`` with seed ``seed``, updating every ``k``-th step on k times
    params.yaml's batch; its numbers and wall times (s) as a row of the output."""
    from aisle.config import load_configs
    from aisle.schemes import run_scheme

    default = load_configs(PARAMS, {}).learning
    overrides = {
        "learning.expert_dir": expert_dir,
        "learning.batch": default.batch * k,
        "learning.dqn.target_update": default.dqn.target_update // k,
    }
    if episodes is not None:
        overrides["learning.episodes"] = episodes
    c = load_configs(PARAMS, overrides)
    if k > 1:
        every_k(k)
    t0 = time.perf_counter()
    r = run_scheme(scheme, c.scenario, c.learning, seed)
    wall = time.perf_counter() - t0
    log = r.trained.log
    return {
        "scheme": scheme,
        "seed": seed,
        "k": k,
        "batch": c.learning.batch,
        "eval_total_ee": r.episode.total_ee,
        "train_last10_total_ee": float(np.mean([row["total_ee"] for row in log[-10:]])),
        "updates": int(log[-1]["updates"]),
        "wall_s": round(wall, 2),
        "train_wall_s": round(r.trained.train_wall_s, 2),
        "solver_failures": int(r.episode.solver_failures),
    }


def store_check(rows: list, store: Path = HERE.parent / "results" / "paper" / "runs") -> dict:
    """Whether each k = 1 run's evaluation total EE equals, exactly, the paper store's Fig. 4 point
    at 2000 pairs for the same scheme and seed, per reading: {reading: [equal, compared]}."""
    index = store / "index.json"
    if not index.is_file():
        return {}
    k1 = {(r["scheme"], r["seed"]): r["eval_total_ee"] for r in rows if r["k"] == 1}
    out: dict = {}
    for p in json.loads(index.read_text())["points"]:
        key = (p["scheme"], p["seed"])
        if p["figure"] != "fig4_dataset_size" or p["x"] != 2000 or key not in k1:
            continue
        stored = json.loads((store / "eval" / p["eval_key"] / "summary.json").read_text())["total_ee"]
        hits = out.setdefault(p["reading"], [0, 0])
        hits[0] += int(stored == k1[key])
        hits[1] += 1
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", default="0,1,2,3,4")
    ap.add_argument("--ks", default="1,2,4")
    ap.add_argument("--schemes", default=",".join(SCHEMES))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--episodes", type=int, default=None, help="training episodes (default: params.yaml's)")
    ap.add_argument("--out", default=str(HERE / "update_every.json"))
    ap.add_argument("--recheck", action="store_true", help="only redo the store check of an existing --out file")
    args = ap.parse_args()
    if args.recheck:
        doc = json.loads(Path(args.out).read_text())
        doc["k1_equals_paper_store"] = store_check(doc["rows"])
        Path(args.out).write_text(json.dumps(doc, indent=1) + "\n")
        print(doc["k1_equals_paper_store"])
        return
    seeds = [int(s) for s in args.seeds.split(",")]
    ks = [int(k) for k in args.ks.split(",")]
    schemes = args.schemes.split(",")
    from aisle.config import load_configs
    from aisle.learning.expert import load_or_generate

    c = load_configs(PARAMS, {})
    lc, every = c.learning, c.learning.dqn.target_update
    if any(every % k for k in ks):
        ap.error(f"--ks: each k must divide learning.dqn.target_update ({every}), got {ks}")

    with tempfile.TemporaryDirectory() as tmp:  # the expert data of the default point, made once
        train_sc = lc.train_scenario(c.scenario)
        load_or_generate(tmp, train_sc, lc.expert_seed, lc.expert_pairs, 2, warm_start=lc.warm_start)
        # the ks interleaved (a drift of the host's speed then reaches every k alike), each run in
        # a fresh process (max_tasks_per_child=1) so the wrapper of one k never reaches another run
        jobs = [(s, seed, k) for seed in seeds for s in schemes for k in ks]
        t0 = time.perf_counter()
        ctx = mp.get_context("spawn")
        with ProcessPoolExecutor(args.jobs, mp_context=ctx, max_tasks_per_child=1) as pool:
            futures = [pool.submit(one, s, seed, k, tmp, args.episodes) for s, seed, k in jobs]
            rows = [f.result() for f in futures]
        total = time.perf_counter() - t0
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=HERE, capture_output=True, text=True).stdout
    summary = {}
    for s in schemes:
        for k in ks:
            cell = [r for r in rows if r["scheme"] == s and r["k"] == k]
            ee, tr = [r["eval_total_ee"] for r in cell], [r["train_last10_total_ee"] for r in cell]
            wall = [r["train_wall_s"] for r in cell]
            summary[f"{s}/k={k}"] = {
                "eval_mean": float(np.mean(ee)),
                "eval_std": float(np.std(ee, ddof=1)) if len(ee) > 1 else None,
                "train_last10_mean": float(np.mean(tr)),
                "train_last10_std": float(np.std(tr, ddof=1)) if len(tr) > 1 else None,
                "train_wall_mean_s": round(float(np.mean(wall)), 2),
            }
    doc = {
        "meta": {
            "machine": platform.platform(),
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "commit": commit.strip(),
            "date": time.strftime("%Y-%m-%d %H:%M"),
            "jobs": args.jobs,
            "episodes": args.episodes,
            "wall_s": round(total, 1),
            "scenario": "params.yaml defaults (2000 expert pairs, 100 episodes, T = 200)",
        },
        "summary": summary,
        "k1_equals_paper_store": store_check(rows),
        "rows": rows,
    }
    Path(args.out).write_text(json.dumps(doc, indent=1) + "\n")
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
