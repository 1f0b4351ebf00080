"""What two busy processes cost each other on this machine (issue 13; run by hand, machine idle).

The pipeline runs two workers, CI two suites at a time. Whether that halves their wall time
depends on the host giving both cores at full speed at once. Each workload runs

- alone: ``alone_s``;
- twice at once, in two processes: ``pair_s``, the slower of the two;

on one thread each, alternately, ``--repeats`` times. ``throughput`` = 2 alone_s / pair_s of each
repeat (its median and range) is what the second core adds (2.0: a whole core; 1.0: nothing).
Workloads: a pure-Python loop (the solvers' Python around Clarabel), a small torch MLP's forward
and backward at batch 32 (the learner's update), a NumPy loop of small array operations (the
model's slot code). Writes ``benchmarks/cores.json``.

Usage: python benchmarks/bench_cores.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import platform
import subprocess
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def python_loop() -> None:
    s = 0
    for i in range(60_000_000):
        s += i


def torch_mlp() -> None:
    import torch

    torch.set_num_threads(1)
    g = torch.Generator().manual_seed(0)
    net = torch.nn.Sequential(torch.nn.Linear(8, 64), torch.nn.ELU(), torch.nn.Linear(64, 64), torch.nn.ELU())
    opt = torch.optim.Adam(net.parameters(), lr=1e-3)
    x = torch.randn(32, 8, generator=g)
    for _ in range(2000):
        opt.zero_grad()
        net(x).square().mean().backward()
        opt.step()


def numpy_small() -> None:
    import numpy as np

    rng = np.random.default_rng(0)
    a = rng.standard_normal((4, 8))
    for _ in range(300_000):
        b = np.sqrt(np.sum(a * a, axis=1)) + 1.0
        a = a / b[:, None] + 0.1


WORKLOADS = {"python_loop": python_loop, "torch_mlp": torch_mlp, "numpy_small": numpy_small}


def _timed(name: str, queue) -> None:
    os.environ["OMP_NUM_THREADS"] = "1"
    t = time.perf_counter()
    WORKLOADS[name]()
    queue.put(time.perf_counter() - t)


def run(name: str, n: int) -> float:
    """Wall time of the slowest of ``n`` processes each running workload ``name`` at once."""
    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    procs = [ctx.Process(target=_timed, args=(name, queue)) for _ in range(n)]
    for p in procs:
        p.start()
    times = [queue.get() for _ in procs]
    for p in procs:
        p.join()
    return max(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    meta = {
        "machine": platform.platform(),
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "commit": commit,
        "date": time.strftime("%Y-%m-%d %H:%M"),
        "load_before": round(os.getloadavg()[0], 2),
        "repeats": args.repeats,
    }
    rows = []
    for name in WORKLOADS:
        alone, pair = [], []
        for _ in range(args.repeats):  # interleaved: the host's speed drifts within minutes here
            alone.append(run(name, 1))
            pair.append(run(name, 2))
        ratios = sorted(2 * a / p for a, p in zip(alone, pair, strict=True))
        row = {
            "workload": name,
            "alone_s": [round(a, 3) for a in alone],
            "pair_s": [round(p, 3) for p in pair],
            "throughput_median": round(ratios[len(ratios) // 2], 3),
            "throughput_range": [round(ratios[0], 3), round(ratios[-1], 3)],
        }
        rows.append(row)
        print(rows[-1], flush=True)
    (HERE / "cores.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()
