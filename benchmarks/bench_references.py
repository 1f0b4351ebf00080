"""DQN and double DQN on CartPole-v1 with CleanRL's dqn.py settings (aisle/learning/references.py):
the greedy mean over 10 episodes every 10k steps for 100k steps, seeds 0-4, with the squared TD
error (CleanRL's) and, for two seeds, with the Huber loss (TDQ's default). The assertions are in
tests/test_references.py (``make rl-reference``); this records the curves.

Writes ``benchmarks/references.json``.

    .venv/bin/python benchmarks/bench_references.py
"""

from __future__ import annotations

import aisle  # noqa: F401  (first: the numeric mode)

# isort: split
import dataclasses
import json
import platform
import time
from pathlib import Path

import gymnasium as gym

from aisle.learning.references import CLEANRL_DQN, dqn_run

HERE = Path(__file__).resolve().parent


def main() -> int:
    out = {"machine": platform.platform(), "date": time.strftime("%Y-%m-%d %H:%M"), "runs": []}
    cases = [(double, "mse", seed) for double in (False, True) for seed in range(5)]
    cases += [(False, "huber", seed) for seed in range(2)]
    for double, loss, seed in cases:
        t0 = time.perf_counter()
        settings = dataclasses.replace(CLEANRL_DQN, loss=loss)
        r = dqn_run(lambda: gym.make("CartPole-v1"), seed, double, 100_000, settings, evaluate_every=10_000)
        row = {
            "learner": "double_dqn" if double else "dqn",
            "loss": loss,
            "seed": seed,
            "curve": [round(v, 1) for _, v in r["curve"]],
            "best": max(v for _, v in r["curve"]),
            "final": r["greedy"],
            "wall_s": round(time.perf_counter() - t0, 1),
        }
        out["runs"].append(row)
        print(json.dumps(row), flush=True)
    for learner in ("dqn", "double_dqn"):
        rows = [r for r in out["runs"] if r["learner"] == learner and r["loss"] == "mse"]
        out[f"{learner}_reached_475"] = f"{sum(r['best'] >= 475 for r in rows)} of {len(rows)}"
        out[f"{learner}_final_475"] = f"{sum(r['final'] >= 475 for r in rows)} of {len(rows)}"
    (HERE / "references.json").write_text(json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
