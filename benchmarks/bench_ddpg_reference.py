"""DDPG on Pendulum-v1 with RL Baselines3 Zoo's settings (aisle/learning/references.py,
:data:`~aisle.learning.references.ZOO_DDPG`): the deterministic actor's mean return over 10
episodes every 5k steps for 20k steps, seeds 0-4. The assertion is in tests/test_references.py
(``make rl-reference``); this records the curves.

Writes ``benchmarks/references_ddpg.json``.

    .venv/bin/python benchmarks/bench_ddpg_reference.py
"""

from __future__ import annotations

import aisle  # noqa: F401  (first: the numeric mode)

# isort: split
import json
import platform
import time
from pathlib import Path

import gymnasium as gym

from aisle.learning.references import ddpg_run

HERE = Path(__file__).resolve().parent


def main() -> int:
    out = {"machine": platform.platform(), "date": time.strftime("%Y-%m-%d %H:%M"), "runs": []}
    for seed in range(5):
        t0 = time.perf_counter()
        r = ddpg_run(lambda: gym.make("Pendulum-v1"), seed, 20_000, evaluate_every=5_000)
        row = {
            "seed": seed,
            "curve": [round(v, 1) for _, v in r["curve"]],
            "final": round(r["mean"], 1),
            "wall_s": round(time.perf_counter() - t0, 1),
        }
        out["runs"].append(row)
        print(json.dumps(row), flush=True)
    out["final_at_least_-250"] = f"{sum(r['final'] >= -250 for r in out['runs'])} of {len(out['runs'])}"
    (HERE / "references_ddpg.json").write_text(json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
