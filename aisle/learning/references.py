"""The learners on tasks whose answers are known (issue 25): before a baseline's result on the UAV
task is blamed on the task, its core must reach the published results on standard ones.

- **DQN and double DQN on CartPole-v1** (:func:`dqn_run`): CleanRL's ``dqn.py`` settings (lr
  2.5e-4, batch 128, a 120-84 network, the target copied every 500 steps, learning from step
  10,000, one update every 10 steps, epsilon from 1 to 0.05 over half the run, the squared TD
  error), on the project's :class:`~aisle.learning.agents.DQN` (gradient norm clipped at 10, ELU:
  the project's own choices). With the Huber loss instead (the project's TDQ default) two seeds
  reached 173 and 188 at 100k steps, against 435 and 497 with the squared error: CartPole's TD
  errors are large (returns up to 500), and Huber clips their gradient at 1. CleanRL's DQN reaches
  a return of about 500 within 100k steps; the check asks a
  greedy mean of at least 475 over 10 episodes in at least 3 of 5 seeds.
- **A deterministic grid** (:class:`Grid`): a 6 x 6 grid crossed from one corner to the other, reward
  1 at the goal and 0 elsewhere; the optimal policy takes the 10 steps of a shortest path, which
  both learners must find (:data:`GRID_DQN`: 3000 steps, about 5 s a run).

- **DDPG on Pendulum-v1** (:func:`ddpg_run`, :data:`ZOO_DDPG`): RL Baselines3 Zoo's DDPG settings
  for it (lr 1e-3 for both networks, gamma 0.98, 10,000 random steps first, Gaussian noise 0.1 on
  the scaled action, a 400-300 network, batch 256, tau 0.005), on
  :class:`~aisle.learning.ddpg.DDPG`. The Zoo reports a return of about -150 at 20k steps; the
  check asks a mean of at least -250 over 10 episodes in at least 3 of 5 seeds.

Everything is seeded through explicit Generators; ``tests/test_references.py`` runs them.
"""

from __future__ import annotations

import dataclasses

import gymnasium as gym
import numpy as np
import torch

from ..config import DDPGConfig, DQNConfig
from .agents import DQN
from .ddpg import DDPG

__all__ = [
    "CLEANRL_DQN",
    "GRID_DQN",
    "ZOO_DDPG",
    "DQNSettings",
    "dqn_run",
    "ddpg_run",
    "greedy_mean",
    "Grid",
]

#: RL Baselines3 Zoo's DDPG settings for Pendulum-v1 (its gamma 0.98, batch 256, buffer 200k).
ZOO_DDPG = DDPGConfig(
    lr_actor=1e-3, lr_critic=1e-3, tau=0.005, noise_std=0.1, learn_start=10_000, policy_frequency=1, hidden=(400, 300)
)


@dataclasses.dataclass(frozen=True)
class DQNSettings:
    """One DQN recipe: CleanRL's names, in steps of the environment."""

    lr: float = 2.5e-4
    batch: int = 128
    hidden: tuple = (120, 84)
    gamma: float = 0.99
    target_every: int = 500  # steps between target copies (CleanRL's target_network_frequency)
    learning_starts: int = 10_000
    train_frequency: int = 10
    start_e: float = 1.0
    end_e: float = 0.05
    exploration_fraction: float = 0.5
    buffer: int = 10_000
    grad_clip: float = 10.0
    loss: str = "mse"  # CleanRL's F.mse_loss


#: CleanRL's ``dqn.py`` defaults (its CartPole-v1 run).
CLEANRL_DQN = DQNSettings()
#: The grid's recipe: CleanRL's loop at a small scale (every one of 5 seeds of each learner found
#: the shortest path in 3000 steps here).
GRID_DQN = DQNSettings(
    lr=3e-3, batch=32, hidden=(32, 32), gamma=0.9, target_every=50, learning_starts=200, train_frequency=1, buffer=5000
)


def greedy_mean(env: gym.Env, act, episodes: int = 10, seed: int = 10_000) -> float:
    """The mean return of ``act`` (obs -> action) over ``episodes`` episodes (seeds seed, seed+1, ...)."""
    total = 0.0
    for k in range(episodes):
        obs, _ = env.reset(seed=seed + k)
        done = False
        while not done:
            obs, r, term, trunc, _ = env.step(act(obs))
            total += r
            done = term or trunc
    return total / episodes


def dqn_run(
    make_env,
    seed: int,
    double: bool,
    total_steps: int,
    settings: DQNSettings = CLEANRL_DQN,
    evaluate_every: int | None = None,
) -> dict:
    """Train DQN (``double=False``) or double DQN on ``make_env()`` for ``total_steps`` steps,
    CleanRL's loop: act epsilon-greedily, store, from ``learning_starts`` on update every
    ``train_frequency`` steps; then the greedy mean return over 10 episodes (on an environment of
    its own, as every evaluation).

    Returns
    -------
    dict
        ``greedy``: the final greedy mean return; ``curve``: (step, greedy mean) every
        ``evaluate_every`` steps; ``episode_returns``: the training episodes' returns; ``agent``.
    """
    s = settings
    env, eval_env = make_env(), make_env()
    obs_dim, n_actions = env.observation_space.shape[0], int(env.action_space.n)
    cfg = DQNConfig(
        lr=s.lr,
        eps_start=s.start_e,
        eps_end=s.end_e,
        eps_fraction=s.exploration_fraction,
        target_update=max(1, s.target_every // s.train_frequency),  # in updates
        learn_start=s.learning_starts,
        grad_clip=s.grad_clip,
        climb_mps=0.0,
        loss=s.loss,
    )
    empty = {
        "obs": np.zeros((0, obs_dim), np.float32),
        "action": np.zeros(0, np.int64),
        "reward": np.zeros(0, np.float32),
        "next_obs": np.zeros((0, obs_dim), np.float32),
        "done": np.zeros(0, np.float32),
    }
    rng, gen = _seeded(seed)
    agent = DQN(obs_dim, n_actions, empty, s.gamma, s.batch, s.hidden, cfg, s.buffer, double, total_steps, gen)
    obs, _ = env.reset(seed=seed)
    ep_return, returns, curve = 0.0, [], []
    for step in range(1, total_steps + 1):
        action = agent.act(obs, rng)
        nxt, r, term, trunc, _ = env.step(action)
        agent.observe(obs, action, r, nxt, float(term))  # a time limit is not terminal
        ep_return += r
        obs = nxt
        if term or trunc:
            agent.end_episode()
            returns.append(ep_return)
            ep_return = 0.0
            obs, _ = env.reset()
        if agent.ready() and step % s.train_frequency == 0:
            agent.update(rng)
        if evaluate_every and step % evaluate_every == 0:
            curve.append((step, greedy_mean(eval_env, agent.greedy)))
    return {"greedy": greedy_mean(eval_env, agent.greedy), "curve": curve, "episode_returns": returns, "agent": agent}


def _seeded(seed: int) -> tuple[np.random.Generator, torch.Generator]:
    ss_np, ss_torch = np.random.SeedSequence(seed).spawn(2)
    return np.random.default_rng(ss_np), torch.Generator().manual_seed(int(ss_torch.generate_state(1)[0]))


def ddpg_run(
    make_env,
    seed: int,
    total_steps: int,
    cfg: DDPGConfig = ZOO_DDPG,
    gamma: float = 0.98,
    batch: int = 256,
    buffer: int = 200_000,
    evaluate_every: int | None = None,
) -> dict:
    """Train DDPG on ``make_env()`` (a Box action space, actions scaled from [-1, 1]) for
    ``total_steps`` steps, one update a step from ``cfg.learn_start`` on; then the mean return of
    the deterministic actor over 10 episodes.

    Returns
    -------
    dict
        ``mean``: that return; ``curve``: (step, mean) every ``evaluate_every`` steps; ``agent``.
    """
    env, eval_env = make_env(), make_env()
    low, high = env.action_space.low.astype(np.float64), env.action_space.high.astype(np.float64)

    def scaled(a):
        return (low + (np.asarray(a) + 1.0) * 0.5 * (high - low)).astype(np.float32)

    obs_dim, act_dim = env.observation_space.shape[0], env.action_space.shape[0]
    empty = {
        "obs": np.zeros((0, obs_dim), np.float32),
        "action": np.zeros((0, act_dim), np.float32),
        "reward": np.zeros(0, np.float32),
        "next_obs": np.zeros((0, obs_dim), np.float32),
        "done": np.zeros(0, np.float32),
    }
    rng, gen = _seeded(seed)
    agent = DDPG(obs_dim, act_dim, empty, gamma, batch, cfg, buffer, gen)
    obs, _ = env.reset(seed=seed)
    curve = []
    for step in range(1, total_steps + 1):
        action = agent.act(obs, rng)
        nxt, r, term, trunc, _ = env.step(scaled(action))
        agent.observe(obs, action, r, nxt, float(term))
        obs = nxt
        if term or trunc:
            obs, _ = env.reset()
        if agent.ready():
            agent.update(rng)
        if evaluate_every and step % evaluate_every == 0:
            curve.append((step, greedy_mean(eval_env, lambda o: scaled(agent.greedy(o)))))
    return {"mean": greedy_mean(eval_env, lambda o: scaled(agent.greedy(o))), "curve": curve, "agent": agent}


class Grid(gym.Env):
    """A deterministic n x n grid: start at (0, 0), goal at (n-1, n-1), four moves (a move into the
    wall stays), reward 1 on reaching the goal (terminal) and 0 elsewhere, at most ``4 n`` steps.
    The state is the position scaled to [0, 1]^2. The optimal policy reaches the goal in 2 (n - 1)
    steps, the only return-maximising ones at any discount below 1."""

    MOVES = np.array([(1, 0), (-1, 0), (0, 1), (0, -1)])

    def __init__(self, n: int = 6):
        self.n = n
        self.observation_space = gym.spaces.Box(0.0, 1.0, shape=(2,), dtype=np.float32)
        self.action_space = gym.spaces.Discrete(4)
        self.pos = np.zeros(2, int)
        self.t = 0

    def _obs(self) -> np.ndarray:
        return (self.pos / (self.n - 1)).astype(np.float32)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.pos, self.t = np.zeros(2, int), 0
        return self._obs(), {}

    def step(self, action):
        self.pos = np.clip(self.pos + self.MOVES[int(action)], 0, self.n - 1)
        self.t += 1
        goal = bool((self.pos == self.n - 1).all())
        return self._obs(), float(goal), goal, (not goal) and self.t >= 4 * self.n, {}
