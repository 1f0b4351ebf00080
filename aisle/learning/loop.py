"""The training loop every agent shares: episodes of online interaction, one update per step,
a log line per episode, checkpoints, resume; and the offline loop (expert batches only).

Checkpoints hold the agent (networks, optimiser, replay), the numpy Generator's state, the log and
the counters, so a run resumed from one ends exactly where an uninterrupted run would (wall times
aside). Torch runs single-threaded here: the networks are tiny, and one thread makes the
floating-point results independent of the machine's core count.
"""

from __future__ import annotations

import contextlib
import math
import os
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch

from .log import LOG_COLUMNS, format_row

__all__ = ["train", "train_offline", "greedy_episode", "CheckpointError", "load_checkpoint"]


class CheckpointError(ValueError):
    """A checkpoint is missing or does not belong to this run."""


@contextlib.contextmanager
def single_thread():
    """Run torch on one thread inside the block (restored afterwards)."""
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def _save(path: Path, state: dict) -> None:
    tmp = path.with_name(path.name + ".tmp")
    torch.save(state, tmp)
    os.replace(tmp, path)


def load_checkpoint(path: Path, run_key: str | None) -> dict:
    """Read a checkpoint and check that it belongs to the run ``run_key`` identifies."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"no checkpoint at {path}")
    try:
        state = torch.load(path, weights_only=False)
    except Exception as exc:  # a truncated or foreign file
        raise CheckpointError(f"cannot read checkpoint {path} ({type(exc).__name__})") from None
    if run_key is not None and state.get("run_key") != run_key:
        raise CheckpointError(f"checkpoint {path} was made by a run with other parameters, scheme or seed")
    return state


def train(
    env,
    agent,
    episodes: int,
    rng: np.random.Generator,
    *,
    start_xyz=None,
    checkpoint: str | Path | None = None,
    checkpoint_every: int = 5,
    resume: bool = False,
    run_key: str | None = None,
    log_path: str | Path | None = None,
    progress: bool = False,
    on_episode: Callable[[int, dict], None] | None = None,
    until: Callable[[list[dict]], bool] | None = None,
    max_episodes: int | None = None,
) -> list[dict]:
    """Train ``agent`` online in ``env`` for ``episodes`` episodes (with ``until``: at least
    ``episodes``, then until ``until(log)`` holds or ``max_episodes`` episodes are done).

    Each step: the agent acts (its exploration policy), the transition is stored, and once the
    agent is ready it makes one update. An episode's line records its total EE (the behaviour
    policy's, the paper's training curve), its total reward, the cumulative training wall time,
    the updates so far, the mean loss, the exploration rate and the rejected solver steps.

    Parameters
    ----------
    env : UavEnv or any gymnasium env with ``total_ee`` (else the return is logged as total_ee)
    agent : IQLearn or DQN
    episodes : int
    rng : numpy Generator
        Actions and replay sampling; its state is checkpointed.
    start_xyz : ndarray, shape (3,), optional
        Start of every training episode (default: the env's own).
    checkpoint : path, optional
        Where to write checkpoints, every ``checkpoint_every`` episodes and after the last.
    resume : bool
        Continue from ``checkpoint`` (which must exist and carry ``run_key``).
    run_key : str, optional
        Identifies the run (parameters, scheme, seed); stored in and checked against checkpoints.
    log_path : path, optional
        training.csv, one line per episode (rewritten from the checkpoint's log on resume).
    progress : bool
        Show a tqdm bar.
    on_episode : callable(episode, row), optional
        Called after each episode's line and checkpoint.
    until : callable(log) -> bool, optional
        The stopping rule past ``episodes`` (e.g. :func:`aisle.learning.log.settled`).
    max_episodes : int, optional
        The cap with ``until`` (default: ``episodes``).

    Returns
    -------
    list of dict
        The log, one dict per episode (keys :data:`LOG_COLUMNS`).
    """
    from tqdm.auto import tqdm

    log: list[dict] = []
    first, wall_before = 0, 0.0
    if resume:
        state = load_checkpoint(checkpoint, run_key)
        agent.load_state_dict(state["agent"])
        rng.bit_generator.state = state["rng"]
        log, first, wall_before = list(state["log"]), int(state["episode"]), float(state["wall_s"])
    log_file = None
    if log_path is not None:
        log_file = open(log_path, "w")
        log_file.write(",".join(LOG_COLUMNS) + "\n")
        for row in log:
            log_file.write(format_row(row[c] for c in LOG_COLUMNS) + "\n")
        log_file.flush()
    t0 = time.perf_counter()
    options = None if start_xyz is None else {"start_xyz": start_xyz}
    cap = episodes if until is None else max(episodes, max_episodes or episodes)

    def stop_after(done_eps: int) -> bool:
        return done_eps >= cap or (until is not None and done_eps >= episodes and until(log))

    if resume and first >= episodes and stop_after(first):  # a checkpoint of a finished training
        return log
    bar = tqdm(total=cap, initial=first, desc="train", unit="ep", disable=not progress, leave=False)
    try:
        with single_thread():
            for episode in range(first, cap):
                obs, _ = env.reset(options=options)
                total_reward, losses, done = 0.0, [], False
                while not done:
                    action = agent.act(obs, rng)
                    next_obs, reward, terminated, truncated, _ = env.step(action)
                    agent.observe(obs, action, reward, next_obs, float(terminated))
                    if agent.ready():
                        losses.append(agent.update(rng)["loss"])
                    obs, total_reward, done = next_obs, total_reward + reward, terminated or truncated
                row = {
                    "episode": episode,
                    "total_ee": float(getattr(env, "total_ee", total_reward)),
                    "total_reward": float(total_reward),
                    "wall_s": wall_before + time.perf_counter() - t0,
                    "updates": agent.updates,
                    "loss": float(np.mean(losses)) if losses else math.nan,
                    "epsilon": float(getattr(agent, "epsilon", 0.0)),
                    "solver_failures": int(sum(r.rejected for r in getattr(env, "records", ()))),
                }
                log.append(row)
                if log_file is not None:
                    log_file.write(format_row(row[c] for c in LOG_COLUMNS) + "\n")
                    log_file.flush()
                done_eps = episode + 1
                stop = stop_after(done_eps)
                if checkpoint is not None and (done_eps % checkpoint_every == 0 or stop):
                    _save(
                        Path(checkpoint),
                        {
                            "agent": agent.state_dict(),
                            "rng": rng.bit_generator.state,
                            "log": log,
                            "episode": done_eps,
                            "wall_s": row["wall_s"],
                            "run_key": run_key,
                        },
                    )
                bar.update(1)
                bar.set_postfix(total_ee=f"{row['total_ee']:.4g}")
                if on_episode is not None:
                    on_episode(episode, row)
                if stop:
                    break
    finally:
        bar.close()
        if log_file is not None:
            log_file.close()
    return log


def train_offline(agent, updates: int, rng: np.random.Generator) -> list[float]:
    """IQ-Learn from the expert data alone (``value_expert`` loss): ``updates`` steps.

    Returns
    -------
    list of float
        The loss of every step.
    """
    with single_thread():
        return [agent.update(rng, offline=True)["loss"] for _ in range(updates)]


def greedy_episode(env, agent, start_xyz=None) -> float:
    """One episode acting greedily (argmax Q); returns its total EE (or return)."""
    options = None if start_xyz is None else {"start_xyz": start_xyz}
    obs, _ = env.reset(options=options)
    done, total = False, 0.0
    with single_thread():
        while not done:
            obs, reward, terminated, truncated, _ = env.step(agent.greedy(obs))
            total += reward
            done = terminated or truncated
    return float(getattr(env, "total_ee", total))
