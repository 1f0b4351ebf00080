"""What the numeric mode costs (aisle/numeric.py): the hot paths timed in the mode and outside it
(AISLE_NUMERIC_MODE=off: the host's own code paths and threads), in alternating child processes.

Nothing is stored by the timed code (expert data are made in memory), so the runs outside the mode
need no store. Writes ``benchmarks/mode.json`` (each side's medians over the rounds, and the
ratio on / off).

    .venv/bin/python benchmarks/bench_mode.py [--rounds 3]
"""

from __future__ import annotations

import aisle  # noqa: F401  (first: the numeric mode, unless AISLE_NUMERIC_MODE=off)

# isort: split
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import torch

HERE = Path(__file__).resolve().parent
PARAMS = HERE.parent / "params.yaml"


def _configs(**overrides):
    from aisle.config import load_configs

    return load_configs(PARAMS, overrides)


def _per_call(fn, n: int) -> float:
    fn()  # warm: compiled code, caches
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n


def updates() -> dict:
    """One update of IQ-Learn (8 actions), DQN (384), and 4 IQ-Learn agents in lock step (ms)."""
    from aisle.learning.agents import DQN, IQLearn, update_agents

    lc = _configs().learning
    rng = np.random.default_rng(0)

    def trans(n, a):
        return {
            "obs": rng.uniform(-1, 1, (n, 3)).astype(np.float32),
            "action": rng.integers(a, size=n),
            "reward": rng.uniform(0, 1, n).astype(np.float32),
            "next_obs": rng.uniform(-1, 1, (n, 3)).astype(np.float32),
            "done": np.zeros(n, np.float32),
        }

    def iq(seed):
        a = IQLearn(3, 8, trans(2000, 8), 0.99, 32, (64, 64), lc.iq, 2000, 0, torch.Generator().manual_seed(seed))
        t = trans(2000, 8)
        a.online.extend(t["obs"], t["action"], t["reward"], t["next_obs"], t["done"])
        return a

    one = iq(0)
    dqn = DQN(
        3, 384, trans(4000, 384), 0.99, 32, (64, 64), lc.dqn, 8000, False, 20000, torch.Generator().manual_seed(0)
    )
    group = [iq(s) for s in range(4)]
    rngs = [np.random.default_rng(s) for s in range(4)]
    return {
        "iq_update_ms": 1e3 * _per_call(lambda: one.update(rng), 500),
        "dqn_update_ms": 1e3 * _per_call(lambda: dqn.update(rng), 500),
        "lockstep4_update_ms": 1e3 * _per_call(lambda: update_agents(group, rngs), 200),
    }


def slots() -> dict:
    """A traversal slot (8 associations, P2 by its kernel) along a greedy path; P3 with a rate
    floor (penalty SCA, Clarabel); the planner's position step at T = 200 (ms)."""
    from aisle.learning.env import UavEnv
    from aisle.planning.planner import circle_start, initial_allocation, position_step
    from aisle.slot.power import solve_p3
    from aisle.solvers.compiled import SolveStats

    sc = _configs().scenario
    env = UavEnv(sc, warm_start=True)
    env.reset()
    env.step(env.expert_action())
    times = []
    for _ in range(30):
        t0 = time.perf_counter()
        env.step(env.expert_action())
        times.append(time.perf_counter() - t0)
    rng = np.random.default_rng(1)
    gains = [10.0 ** rng.uniform(-13, -10, 3) for _ in range(20)]
    k = iter(range(10**9))
    p3 = _per_call(lambda: solve_p3(sc, gains[next(k) % 20], "penalty_sca", min_rate=0.01), 20)
    stats = SolveStats()
    plan = initial_allocation(sc, circle_start(sc, 0, 32.0), stats)
    step = _per_call(lambda: position_step(sc, plan, stats, 1, 0.0), 3)
    return {"traversal_slot_ms": 1e3 * statistics.median(times), "p3_floor_ms": 1e3 * p3, "planner_step_ms": 1e3 * step}


def training() -> dict:
    """AISLE trained 10 episodes of 200 slots on 400 expert pairs made in memory (s)."""
    from aisle.learning.expert import ExpertData, generate
    from aisle.schemes import train_scheme

    c = _configs(**{"learning.episodes": 10, "learning.expert_pairs": 400, "learning.workers": 1})
    sc, lc = c.scenario, c.learning
    train_sc = lc.train_scenario(sc)
    parts = generate(train_sc, lc.expert_seed, range(2), 1, warm_start=lc.warm_start)
    expert = ExpertData.concatenate(parts, {})
    t0 = time.perf_counter()
    train_scheme("aisle", sc, lc, 0, expert=expert)
    return {"aisle_10_episodes_s": time.perf_counter() - t0}


def child() -> None:
    from aisle.numeric import differences

    out = {"in_mode": not differences()}
    for part in (updates, slots, training):
        out.update(part())
    print(json.dumps(out))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child()
        return 0
    sides: dict = {"on": [], "off": []}
    for _ in range(args.rounds):
        for side in ("on", "off"):
            env = {k: v for k, v in os.environ.items() if k not in aisle.numeric.ENV}
            if side == "off":
                env["AISLE_NUMERIC_MODE"] = "off"
            proc = subprocess.run(
                [sys.executable, __file__, "--child"], env=env, capture_output=True, text=True, check=True
            )
            res = json.loads(proc.stdout.strip().splitlines()[-1])
            assert res.pop("in_mode") == (side == "on"), side
            sides[side].append(res)
            print(side, json.dumps(res), flush=True)
    med = {s: {k: round(statistics.median(r[k] for r in runs), 4) for k in runs[0]} for s, runs in sides.items()}
    doc = {
        "machine": {
            "platform": platform.platform(),
            "cpu": next(
                (
                    line.split(":", 1)[1].strip()
                    for line in Path("/proc/cpuinfo").read_text().splitlines()
                    if line.startswith("model name")
                ),
                platform.machine(),
            ),
            "cpus": os.cpu_count(),
            "date": time.strftime("%Y-%m-%d %H:%M"),
        },
        "rounds": args.rounds,
        "median": med,
        "ratio_on_over_off": {k: round(med["on"][k] / med["off"][k], 3) for k in med["on"]},
    }
    (HERE / "mode.json").write_text(json.dumps(doc, indent=1) + "\n")
    print(json.dumps(doc["ratio_on_over_off"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
