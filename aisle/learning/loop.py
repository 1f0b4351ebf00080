"""The training loop every agent shares: episodes of online interaction, one update per step,
a log line per episode, checkpoints, resume, for one training or several stepped in lock step
(their updates batched); and the offline loop (expert batches only).

Checkpoints hold the agent (networks, optimiser, replay), the numpy Generator's state, the log and
the counters, so a run resumed from one ends exactly where an uninterrupted run would (wall times
aside). Torch runs single-threaded here: the networks are tiny, and one thread makes the
floating-point results independent of the machine's core count.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import os
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ..numeric import require
from .agents import update_agents
from .log import LOG_COLUMNS, format_row

__all__ = ["train", "train_group", "Training", "train_offline", "greedy_episode", "CheckpointError", "load_checkpoint"]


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
    require(str(path))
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


@dataclasses.dataclass
class Training:
    """One training of :func:`train_group`: its environment, agent, Generator and the options
    :func:`train` documents."""

    env: Any
    agent: Any
    episodes: int
    rng: np.random.Generator
    start_xyz: Any = None
    checkpoint: str | Path | None = None
    checkpoint_every: int = 5
    resume: bool = False
    run_key: str | None = None
    log_path: str | Path | None = None
    on_episode: Callable[[int, dict], None] | None = None
    until: Callable[[list[dict]], bool] | None = None
    max_episodes: int | None = None
    evaluate_every: int | None = None


def train(env, agent, episodes: int, rng: np.random.Generator, *, progress: bool = False, **options) -> list[dict]:
    """Train ``agent`` online in ``env`` for ``episodes`` episodes (with ``until``: at least
    ``episodes``, then until ``until(log)`` holds or ``max_episodes`` episodes are done).

    Each step: the agent acts (its exploration policy), the transition is stored, and once the
    agent is ready it makes one update. An episode's line records its total EE (the behaviour
    policy's, the paper's training curve), its total reward, the cumulative training wall time,
    the updates so far, the mean loss, the exploration rate, the rejected solver steps and, with
    ``evaluate_every``, the greedy policy's total EE.

    Parameters
    ----------
    env : UavEnv or any gymnasium env with ``total_ee`` (else the return is logged as total_ee)
    agent : IQLearn, DQN or DDPG
    episodes : int
    rng : numpy Generator
        Actions and replay sampling; its state is checkpointed.
    progress : bool
        Show a tqdm bar.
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
    on_episode : callable(episode, row), optional
        Called after each episode's line and checkpoint.
    until : callable(log) -> bool, optional
        The stopping rule past ``episodes`` (e.g. :func:`aisle.learning.log.settled`).
    max_episodes : int, optional
        The cap with ``until`` (default: ``episodes``).
    evaluate_every : int, optional
        After every this many episodes, one greedy episode from the training start
        (:func:`greedy_episode`; it changes neither the agent nor the Generator): its total EE is
        the log's ``greedy_ee`` (NaN in the other lines, and in all without this option). Its time
        counts in the training's ``wall_s``.

    Returns
    -------
    list of dict
        The log, one dict per episode (keys :data:`LOG_COLUMNS`).
    """
    return train_group([Training(env, agent, episodes, rng, **options)], progress=progress)[0]


class _Run:
    """A training's state inside :func:`train_group`: its log, episode counter and files."""

    def __init__(self, t: Training):
        self.t, self.env, self.agent, self.rng = t, t.env, t.agent, t.rng
        self.log: list[dict] = []
        self.first, self.wall_s = 0, 0.0
        if t.resume:
            state = load_checkpoint(t.checkpoint, t.run_key)
            self.agent.load_state_dict(state["agent"])
            self.rng.bit_generator.state = state["rng"]
            self.log, self.first, self.wall_s = list(state["log"]), int(state["episode"]), float(state["wall_s"])
        self.log_file = None
        if t.log_path is not None:
            require(str(t.log_path))
            self.log_file = open(t.log_path, "w")
            self.log_file.write(",".join(LOG_COLUMNS) + "\n")
            for row in self.log:
                self.log_file.write(format_row(row[c] for c in LOG_COLUMNS) + "\n")
            self.log_file.flush()
        self.options = None if t.start_xyz is None else {"start_xyz": t.start_xyz}
        self.cap = t.episodes if t.until is None else max(t.episodes, t.max_episodes or t.episodes)
        self.episode = self.first
        # nothing to run, or a checkpoint of a finished training
        self.stopped = self.first >= self.cap or (t.resume and self.first >= t.episodes and self.stop_after(self.first))

    def stop_after(self, done_eps: int) -> bool:
        t = self.t
        return done_eps >= self.cap or (t.until is not None and done_eps >= t.episodes and t.until(self.log))

    def begin(self) -> None:
        self.obs, _ = self.env.reset(options=self.options)
        self.total_reward, self.losses, self.done = 0.0, [], False

    def step(self) -> None:
        action = self.agent.act(self.obs, self.rng)
        next_obs, reward, terminated, truncated, _ = self.env.step(action)
        self.agent.observe(self.obs, action, reward, next_obs, float(terminated))
        self.obs, self.total_reward = next_obs, self.total_reward + reward
        self.done = terminated or truncated
        if self.done and hasattr(self.agent, "end_episode"):  # an n-step agent closes its open rows
            self.agent.end_episode()

    def end(self) -> dict:
        env, agent = self.env, self.agent
        row = {
            "episode": self.episode,
            "total_ee": float(getattr(env, "total_ee", self.total_reward)),
            "total_reward": float(self.total_reward),
            "wall_s": self.wall_s,
            "updates": agent.updates,
            "loss": float(np.mean(self.losses)) if self.losses else math.nan,
            "epsilon": float(getattr(agent, "epsilon", 0.0)),
            "solver_failures": int(sum(r.rejected for r in getattr(env, "records", ()))),
            "greedy_ee": math.nan,
        }
        every = self.t.evaluate_every
        if every and (self.episode + 1) % every == 0:  # the training env: the next episode resets it
            row["greedy_ee"] = greedy_episode(env, agent, self.t.start_xyz)
        self.log.append(row)
        if self.log_file is not None:
            self.log_file.write(format_row(row[c] for c in LOG_COLUMNS) + "\n")
            self.log_file.flush()
        self.episode += 1
        self.stopped = self.stop_after(self.episode)
        t = self.t
        if t.checkpoint is not None and (self.episode % t.checkpoint_every == 0 or self.stopped):
            state = {
                "agent": agent.state_dict(),
                "rng": self.rng.bit_generator.state,
                "log": self.log,
                "episode": self.episode,
                "wall_s": row["wall_s"],
                "run_key": t.run_key,
            }
            _save(Path(t.checkpoint), state)
        if t.on_episode is not None:
            t.on_episode(row["episode"], row)
        return row


def train_group(trainings: list[Training], progress: bool = False) -> list[list[dict]]:
    """Train several agents in lock step: every step, each training's agent acts in its own
    environment, then all that are ready update at once (:func:`aisle.learning.agents.update_agents`:
    the agents of one kind and shape as one batched update).

    Each training keeps its own Generator, replay, schedule, stopping rule, log and checkpoint,
    and ends with the numbers it gets trained alone by :func:`train` (which is this loop with one
    training; ``tests/test_learning_core.py`` checks it). A training's ``wall_s`` counts its own
    time: its resets, steps and log lines, and its share of each batched update (the update's time
    split between the agents it served). Episodes start together; one that ends first waits for
    the others.

    Returns
    -------
    list of list of dict
        Each training's log, in order.
    """
    from tqdm.auto import tqdm

    runs: list[_Run] = []
    bar = None
    try:
        for t in trainings:
            runs.append(_Run(t))
        bar = tqdm(
            total=sum(r.cap for r in runs),
            initial=sum(r.first for r in runs),
            desc="train",
            unit="ep",
            disable=not progress,
            leave=False,
        )
        with single_thread():
            active = [r for r in runs if not r.stopped]
            while active:
                for r in active:
                    t0 = time.perf_counter()
                    r.begin()
                    r.wall_s += time.perf_counter() - t0
                stepping = active
                while stepping:
                    for r in stepping:
                        t0 = time.perf_counter()
                        r.step()
                        r.wall_s += time.perf_counter() - t0
                    ready = [r for r in stepping if r.agent.ready()]
                    if ready:
                        t0 = time.perf_counter()
                        results = update_agents([r.agent for r in ready], [r.rng for r in ready])
                        share = (time.perf_counter() - t0) / len(ready)
                        for r, res in zip(ready, results, strict=True):
                            r.losses.append(res["loss"])
                            r.wall_s += share
                    stepping = [r for r in stepping if not r.done]
                for r in active:
                    t0 = time.perf_counter()
                    row = r.end()
                    r.wall_s += time.perf_counter() - t0
                    bar.update(1)
                    bar.set_postfix(total_ee=f"{row['total_ee']:.4g}")
                active = [r for r in active if not r.stopped]
    finally:
        if bar is not None:
            bar.close()
        for r in runs:
            if r.log_file is not None:
                r.log_file.close()
    return [r.log for r in runs]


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
