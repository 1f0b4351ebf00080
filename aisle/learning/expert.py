"""Expert data: traversal episodes from random starts (paper §IV-A; docs/model.md, expert data).

An expert episode starts at a random point of the area (x, y uniform, altitude uniform in
[Z_min, Z_max]) at least one slot's reach (tau V_max) from the training start L0, and runs T
slots of the traversal: every association allowed by C1-C3 through P2 and P3, the best EE kept.
Episode k's start comes from ``SeedSequence(expert_seed, spawn_key=(k,))``, so episode k is the same
whether the set holds 10 episodes or 30, and whichever worker made it: a set of 6000 pairs
contains the set of 2000 as its first 2000 rows, and a request for fewer pairs reads a prefix.

File format (``<expert_dir>/expert-<key>.npz``, numpy ``.npz``), one row per transition,
in episode order, then slot order:

======================  ==========  =====================================================
array                   shape       meaning
======================  ==========  =====================================================
``pos``                 (M, 3)      UAV position L[t] where the slot starts (m)
``prev_velocity``       (M, 2)      the last slot's horizontal velocity (m/s; 0 at t = 0)
``action``              (M,)        association index (row of ``all_associations``)
``next_pos``            (M, 3)      the slot's position L[t+1] after P2 (m)
``reward_ee``           (M,)        the slot EE, bit/J/Hz (unscaled)
``sum_rate``            (M,)        the slot's sum rate, bit/s/Hz
``done``                (M,)        True on the last slot of an episode (the time limit T)
``episode``, ``t``      (M,)        episode index and slot index
``meta``                ()          JSON: key, its inputs, seed, T, episodes
======================  ==========  =====================================================

The state is :func:`aisle.learning.env.normalise_position` of ``pos`` (``next_pos``); without
the time feature ``done`` marks a truncation, not a termination.

The key (:func:`aisle.identity.expert_key`) hashes every Scenario value the data depend on (all
but the metrics threshold), the episode length T, the expert seed, whether slots were warm-started
and the code of every module the traversal runs, so a file is reused only for the scenario and the
code it was made with.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import time
from pathlib import Path

import numpy as np

from ..config import Scenario
from ..files import read_timings, write_timings
from ..identity import expert_inputs, expert_key
from ..model.decide import TIE_RTOL, argmin_tied
from ..numeric import require
from .env import UavEnv, normalise_position

__all__ = [
    "ExpertData",
    "expert_path",
    "generate",
    "load_or_generate",
    "episode_start",
    "expert_episode",
    "joint_transitions",
    "continuous_transitions",
]

_ARRAYS = ("pos", "prev_velocity", "action", "next_pos", "reward_ee", "sum_rate", "done", "episode", "t")


@dataclasses.dataclass
class ExpertData:
    """Expert transitions (see the module docstring for the fields) and their metadata."""

    pos: np.ndarray
    prev_velocity: np.ndarray
    action: np.ndarray
    next_pos: np.ndarray
    reward_ee: np.ndarray
    sum_rate: np.ndarray
    done: np.ndarray
    episode: np.ndarray
    t: np.ndarray
    meta: dict

    def __len__(self) -> int:
        return int(self.action.shape[0])

    @property
    def n_episodes(self) -> int:
        return int(self.episode.max()) + 1 if len(self) else 0

    def prefix(self, pairs: int) -> ExpertData:
        """The first ``pairs`` transitions."""
        if pairs > len(self):
            raise ValueError(f"pairs: {pairs} requested, the set holds {len(self)}")
        return ExpertData(**{a: getattr(self, a)[:pairs] for a in _ARRAYS}, meta=dict(self.meta))

    def select(self, mask: np.ndarray) -> ExpertData:
        """The rows where ``mask`` is true (e.g. some episodes held out)."""
        return ExpertData(**{a: getattr(self, a)[mask] for a in _ARRAYS}, meta=dict(self.meta))

    def transitions(self, scenario: Scenario, time_feature: bool = False) -> dict[str, np.ndarray]:
        """States, actions, next states, done flags as an agent reads them (float32 states)."""
        obs, nxt = normalise_position(scenario, self.pos), normalise_position(scenario, self.next_pos)
        if time_feature:
            obs = np.column_stack([obs, self.t / scenario.slots])
            nxt = np.column_stack([nxt, (self.t + 1) / scenario.slots])
        done = self.done.astype(np.float32) if time_feature else np.zeros(len(self), np.float32)
        return {
            "obs": obs.astype(np.float32),
            "action": self.action.astype(np.int64),
            "next_obs": nxt.astype(np.float32),
            "done": done,
        }

    def save(self, path: str | Path) -> None:
        """Write atomically (a temporary file renamed into place); refused outside the numeric mode."""
        path = Path(path)
        require(str(path))
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp.npz")
        np.savez(tmp, **{a: getattr(self, a) for a in _ARRAYS}, meta=np.array(json.dumps(self.meta, sort_keys=True)))
        os.replace(tmp, path)

    @classmethod
    def load(cls, path: str | Path) -> ExpertData:
        with np.load(path, allow_pickle=False) as z:
            return cls(**{a: z[a] for a in _ARRAYS}, meta=json.loads(str(z["meta"])))

    @classmethod
    def concatenate(cls, parts: list[ExpertData], meta: dict) -> ExpertData:
        return cls(**{a: np.concatenate([getattr(p, a) for p in parts]) for a in _ARRAYS}, meta=meta)


def expert_path(expert_dir: str | Path, scenario: Scenario, expert_seed: int, warm_start: bool = False) -> Path:
    """Where the expert file of a training scenario lives: ``<expert_dir>/expert-<key>.npz``
    (:func:`aisle.identity.expert_key`)."""
    return Path(expert_dir) / f"expert-{expert_key(scenario, expert_seed, warm_start)}.npz"


def episode_start(scenario: Scenario, expert_seed: int, k: int) -> np.ndarray:
    """Start of expert episode ``k``: uniform in the area and altitude range, at least tau V_max
    from L0 (redrawn until it is)."""
    rng = np.random.default_rng(np.random.SeedSequence(expert_seed, spawn_key=(k,)))
    lo = np.array([0.0, 0.0, scenario.z_min_m])
    hi = np.array([scenario.area_m[0], scenario.area_m[1], scenario.z_max_m])
    while True:
        start = rng.uniform(lo, hi)
        if np.linalg.norm(start - scenario.start_xyz) >= scenario.max_step_m:
            return start


def expert_episode(scenario: Scenario, expert_seed: int, k: int, warm_start: bool = False) -> ExpertData:
    """One traversal episode of T slots from :func:`episode_start` (what a worker runs)."""
    env = UavEnv(scenario, warm_start=warm_start)
    env.reset(options={"start_xyz": episode_start(scenario, expert_seed, k)})
    rows = {a: [] for a in _ARRAYS}
    for t in range(scenario.slots):
        pos = env.uav.copy()
        pv = np.zeros(2) if env.prev_velocity is None else env.prev_velocity.copy()
        action = env.expert_action()
        _, _, _, _, info = env.step(action)
        rec = info["record"]
        for a, v in (
            ("pos", pos),
            ("prev_velocity", pv),
            ("action", action),
            ("next_pos", rec.position),
            ("reward_ee", rec.ee),
            ("sum_rate", rec.sum_rate),
            ("done", t == scenario.slots - 1),
            ("episode", k),
            ("t", t),
        ):
            rows[a].append(v)
    dtypes = {"action": np.int64, "done": bool, "episode": np.int64, "t": np.int64}
    return ExpertData(**{a: np.asarray(v, dtype=dtypes.get(a, float)) for a, v in rows.items()}, meta={})


def generate(
    scenario: Scenario,
    expert_seed: int,
    episodes: range,
    workers: int = 1,
    progress: bool = False,
    warm_start: bool = False,
) -> list[ExpertData]:
    """Expert episodes ``episodes`` (indices), on ``workers`` processes (joblib, loky).

    The result does not depend on ``workers``: each episode is a function of its index.
    """
    from joblib import Parallel, delayed
    from tqdm.auto import tqdm

    episodes = list(episodes)
    if workers <= 1 or len(episodes) <= 1:
        it = (expert_episode(scenario, expert_seed, k, warm_start) for k in episodes)
    else:
        it = Parallel(n_jobs=min(workers, len(episodes)), return_as="generator")(
            delayed(expert_episode)(scenario, expert_seed, k, warm_start) for k in episodes
        )
    return list(tqdm(it, total=len(episodes), desc="expert", unit="ep", disable=not progress, leave=False))


def load_or_generate(
    expert_dir: str | Path,
    scenario: Scenario,
    expert_seed: int,
    pairs: int,
    workers: int = 1,
    progress: bool = False,
    warm_start: bool = False,
    allow_generate: bool = True,
) -> tuple[ExpertData, Path]:
    """The first ``pairs`` expert transitions for ``scenario`` (its ``slots`` is the episode length).

    Reads ``<expert_dir>/expert-<key>.npz``; if it holds fewer episodes than needed, the
    missing ones are generated and the file is rewritten with all of them (with
    ``allow_generate=False``, FileNotFoundError instead).

    Returns
    -------
    data : ExpertData
        ``pairs`` rows.
    path : Path
    """
    fp = expert_key(scenario, expert_seed, warm_start)
    path = expert_path(expert_dir, scenario, expert_seed, warm_start)
    need = math.ceil(pairs / scenario.slots)
    have = ExpertData.load(path) if path.is_file() else None
    if have is not None and have.meta.get("key") != fp:
        have = None  # a stale or foreign file: make it again
    have_eps = have.n_episodes if have is not None else 0
    if have_eps < need and not allow_generate:
        raise FileNotFoundError(
            f"{path}: the expert set of this scenario holds {have_eps} of the {need} episodes "
            f"needed (run the expert stage first)"
        )
    if have_eps < need:
        t0 = time.perf_counter()
        parts = generate(scenario, expert_seed, range(have_eps, need), workers, progress, warm_start)
        earlier = read_timings(path).get("wall_s", 0.0) if have is not None else 0.0
        wall = time.perf_counter() - t0 + earlier
        meta = {
            "key": fp,
            "inputs": expert_inputs(scenario, expert_seed, warm_start),
            "expert_seed": int(expert_seed),
            "warm_start": bool(warm_start),
            "slots": scenario.slots,
            "episodes": need,
        }
        have = ExpertData.concatenate(([have] if have is not None else []) + parts, meta)
        have.save(path)
        write_timings(path, {"wall_s": wall, "workers": workers})  # not in the file: its bytes are the data's
    return have.prefix(pairs), path


def joint_transitions(expert: ExpertData, env: UavEnv) -> dict[str, np.ndarray]:
    """The expert's transitions as true transitions of a move-set env (TDQ, TPS; docs/model.md, DQN).

    Each expert slot (L[t], association, L[t+1]) becomes the joint action (association, the move
    whose target lies nearest to the expert's L[t+1]); the next state is where that move goes and the
    reward is recomputed there (P3 at the move's position, the env's reward), so the replay holds
    only transitions the env itself would produce.

    Returns
    -------
    dict of ndarrays
        ``obs``, ``action``, ``reward``, ``next_obs``, ``done``, as :class:`ReplayBuffer` reads them.
    """
    if env.moves is None:
        raise ValueError("env: joint transitions need a move-set env")
    sc = env.scenario
    out = {k: [] for k in ("obs", "action", "reward", "next_obs", "done")}
    for k in range(len(expert)):
        env.set_state(expert.pos[k], None, int(expert.t[k]))
        targets = np.array([env.target_position(m) for m in range(env.n_moves)])
        # the nearest move; targets equally near (within the tie band, or 1 nm) go to the first
        move = argmin_tied(np.linalg.norm(targets - expert.next_pos[k], axis=1), TIE_RTOL, 1e-9)
        action = int(expert.action[k]) * env.n_moves + move
        obs = env.observation()
        rec = env.slot_record(action)
        env.set_state(rec.position, None, int(expert.t[k]) + 1)
        out["obs"].append(obs)
        out["action"].append(action)
        out["reward"].append(env.reward_of(rec))
        out["next_obs"].append(env.observation())
        out["done"].append(float(env.time_feature and expert.t[k] + 1 >= sc.slots))
    dt = {"action": np.int64}
    return {k: np.asarray(v, dtype=dt.get(k, np.float32)) for k, v in out.items()}


def continuous_transitions(expert: ExpertData, env: UavEnv) -> dict[str, np.ndarray]:
    """The expert's transitions as true transitions of a continuous-action env (``tdq_ddpg``).

    Each expert slot (L[t], association, L[t+1]) becomes the action that flies the expert's step
    with the expert's association (:meth:`UavEnv.encode_continuous`, in float32 as the replay keeps
    it); the next state and the reward are recomputed where that action goes (P3 there, the env's
    reward), so the replay holds only transitions the env itself would produce.

    Returns
    -------
    dict of ndarrays
        ``obs``, ``action`` (M, 3 + N S), ``reward``, ``next_obs``, ``done``.
    """
    if not env.continuous:
        raise ValueError("env: continuous transitions need a continuous-action env")
    sc = env.scenario
    out = {k: [] for k in ("obs", "action", "reward", "next_obs", "done")}
    for k in range(len(expert)):
        env.set_state(expert.pos[k], None, int(expert.t[k]))
        action = env.encode_continuous(int(expert.action[k]), expert.next_pos[k] - expert.pos[k])
        obs = env.observation()
        rec = env.continuous_record(action)
        env.set_state(rec.position, None, int(expert.t[k]) + 1)
        out["obs"].append(obs)
        out["action"].append(action)
        out["reward"].append(env.reward_of(rec))
        out["next_obs"].append(env.observation())
        out["done"].append(float(env.time_feature and expert.t[k] + 1 >= sc.slots))
    return {k: np.asarray(v, dtype=np.float32) for k, v in out.items()}
