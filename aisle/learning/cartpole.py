"""IQ-Learn's published CartPole check, on the project's core: a task whose expert is known.

IQ-Learn's repository reports CartPole-v1 reaching the expert's return of 500 offline from one
demonstration in about 3k updates (temperature 1e-3, chi^2, ``value_expert``, lr 1e-4, batch 32,
64-64 ELU, gamma 0.99). Here the expert is a scripted controller that holds the pole for the full
500 steps; ``tests/test_learning_core.py`` and ``benchmarks/bench_cartpole.py`` both use it.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..config import IQConfig

__all__ = ["expert_action", "rollout", "demonstration", "recipe"]


def expert_action(obs: np.ndarray) -> int:
    """The scripted controller: push toward the side the pole falls to (angle, angular rate, and a
    little cart position and speed)."""
    x, xd, th, thd = obs
    return int(th + 0.5 * thd + 0.05 * x + 0.1 * xd > 0)


def rollout(env, policy: Callable, seed: int) -> tuple[float, list]:
    """One episode of ``policy``: its return and its transitions (obs, action, next obs, terminated)."""
    obs, _ = env.reset(seed=seed)
    out, total = [], 0.0
    while True:
        a = policy(obs)
        nxt, r, term, trunc, _ = env.step(a)
        out.append((obs, a, nxt, term))
        total += r
        obs = nxt
        if term or trunc:
            return total, out


def demonstration(env, seed: int, subsample: int = 1, offset: int = 0) -> dict[str, np.ndarray]:
    """The expert's transitions of one episode, every ``subsample``-th from ``offset``, as the
    agents read expert data (``obs``, ``action``, ``next_obs``, ``done``)."""
    _, demo = rollout(env, expert_action, seed)
    demo = demo[offset::subsample]
    return {
        "obs": np.array([d[0] for d in demo], np.float32),
        "action": np.array([d[1] for d in demo]),
        "next_obs": np.array([d[2] for d in demo], np.float32),
        "done": np.array([float(d[3]) for d in demo], np.float32),
    }


def recipe() -> IQConfig:
    """The repository's offline CartPole settings."""
    return IQConfig(
        loss="value_expert",
        temperature=1e-3,
        chi_c=0.5,
        lr=1e-4,
        target=False,
        target_update=4,
        learn_start=0,
        online_capacity=1,
    )
