"""IQ-Learn's published CartPole check, on the project's core (run by hand, not in CI).

IQ-Learn's repository reports CartPole-v1 reaching the expert's return of 500 offline from one
demonstration subsampled every 20 steps, in about 3k updates (temperature 1e-3, chi^2,
``value_expert``, lr 1e-4, batch 32, 64-64 ELU, gamma 0.99). This script repeats it with a scripted
expert (:mod:`aisle.learning.cartpole`, 500 on every episode) over many seeds, for
subsampling 1, 5, 10 and 20, and reports the greedy return (mean over 10 episodes) after 1k, 2k and
3k updates; "reached" counts seeds whose mean is >= 475 at 3k, "reached at any" those that were at
some evaluation (the repository keeps its best evaluation). A behaviour-cloning classifier (the
same network, cross-entropy, lr 1e-3, 3k steps) on the same data is the comparison.

Usage: python benchmarks/bench_cartpole.py [--seeds 10] [--out benchmarks/cartpole.json]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch

from aisle.learning import cartpole
from aisle.learning.agents import IQLearn
from aisle.learning.loop import train_offline
from aisle.learning.networks import QNetwork
from aisle.sources import ROOT


def greedy_return(env, policy):
    return float(np.mean([cartpole.rollout(env, policy, 1000 + k)[0] for k in range(10)]))


def one(env, subsample, seed):
    rng = np.random.default_rng(seed)
    data = cartpole.demonstration(env, 100 + seed, subsample, int(rng.integers(subsample)))
    agent = IQLearn(
        4,
        2,
        data,
        0.99,
        32,
        (64, 64),
        cartpole.recipe(),
        online_capacity=1,
        learn_start=0,
        generator=torch.Generator().manual_seed(seed),
    )
    t0 = time.perf_counter()
    returns = []
    for _ in range(3):
        train_offline(agent, 1000, rng)
        returns.append(greedy_return(env, agent.greedy))
    wall = time.perf_counter() - t0
    net = QNetwork(4, 2, (64, 64), torch.Generator().manual_seed(seed))
    opt = torch.optim.Adam(net.parameters(), lr=1e-3)
    x, y = torch.tensor(data["obs"]), torch.tensor(data["action"])
    for _ in range(3000):
        loss = torch.nn.functional.cross_entropy(net(x), y)
        opt.zero_grad()
        loss.backward()
        opt.step()
    with torch.no_grad():
        bc = greedy_return(env, lambda o: int(net(torch.tensor(o, dtype=torch.float32)[None]).argmax()))
    return {"pairs": len(data["action"]), "iq_returns": returns, "iq_wall_s": wall, "bc_return": bc}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "cartpole.json"))
    args = ap.parse_args()
    torch.set_num_threads(1)
    env = gym.make("CartPole-v1")
    rows = {}
    for sub in (1, 5, 10, 20):
        runs = [one(env, sub, s) for s in range(args.seeds)]
        final = [r["iq_returns"][-1] for r in runs]
        rows[sub] = {
            "runs": runs,
            "reached_3k": int(sum(f >= 475 for f in final)),
            "reached_any": int(sum(max(r["iq_returns"]) >= 475 for r in runs)),
            "bc_reached": int(sum(r["bc_return"] >= 475 for r in runs)),
            "median_final": float(np.median(final)),
            "seeds": args.seeds,
            "median_wall_s": float(np.median([r["iq_wall_s"] for r in runs])),
        }
        print(
            f"subsample {sub:2d} ({runs[0]['pairs']} pairs): "
            f"IQ >= 475 at 3k updates {rows[sub]['reached_3k']}/{args.seeds}, "
            f"at any of 1k/2k/3k {rows[sub]['reached_any']}/{args.seeds}, median {rows[sub]['median_final']:.0f}; "
            f"BC {rows[sub]['bc_reached']}/{args.seeds}; {rows[sub]['median_wall_s']:.1f} s for 3k updates + evals",
            flush=True,
        )
    meta = {
        "machine": f"{platform.system()} {platform.release()} {platform.machine()}, "
        f"{torch.get_num_threads()} torch thread",
        "python": platform.python_version(),
        "torch": torch.__version__,
        "gymnasium": gym.__version__,
        "date": time.strftime("%Y-%m-%d"),
    }
    Path(args.out).write_text(json.dumps({"meta": meta, "by_subsample": rows}, indent=2) + "\n")


if __name__ == "__main__":
    main()
