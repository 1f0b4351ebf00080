"""DDPG (Lillicrap et al., ICLR 2016): the continuous half of TDQ's reference (issue 25), written
to be read top to bottom, as CleanRL's ``ddpg_continuous_action.py`` is.

- actor mu(s) in [-1, 1]^d (:class:`~aisle.learning.networks.Actor`), critic Q(s, a)
  (:class:`~aisle.learning.networks.Critic`), a target copy of each;
- act: mu(s) plus Gaussian noise N(0, noise_std), clipped to [-1, 1]; uniform random actions for
  the first ``learn_start`` steps;
- update, on a uniform batch of the replay: the critic by the squared error to
  y = r + gamma (1 - done) Q'(s', mu'(s')); every ``policy_frequency`` updates the actor by
  -mean Q(s, mu(s)); then both targets softly, theta' <- tau theta + (1 - tau) theta', after
  every update (Lillicrap et al.'s schedule; CleanRL moves the targets only with the actor, so with
  ``policy_frequency`` 2 its targets move half as often).

Actions live in [-1, 1]^d; an environment maps them to its own range. The replay can start with
transitions (the expert's, in this action space). Every random draw comes from the run's numpy
Generator and the initial weights from its torch Generator.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping

import numpy as np
import torch
import torch.nn.functional as F

from .agents import Adam
from .networks import Actor, Critic
from .replay import ReplayBuffer

__all__ = ["DDPG", "GreedyActor"]


def _deterministic(actor: Actor, obs: np.ndarray) -> np.ndarray:
    """The actor's action at one state, float64 of shape (act_dim,)."""
    with torch.inference_mode():
        return actor(torch.as_tensor(np.asarray(obs, np.float32))[None])[0].numpy().astype(np.float64)


class DDPG:
    """Deterministic policy gradient with target networks and Gaussian exploration.

    Parameters
    ----------
    obs_dim, act_dim : int
    seed_transitions : mapping of ndarrays
        ``obs``, ``action`` (M, act_dim) in [-1, 1], ``reward``, ``next_obs``, ``done``: the
        replay's first contents.
    gamma : float
    batch : int
    cfg : DDPGConfig
        ``lr_actor``, ``lr_critic``, ``tau``, ``noise_std``, ``learn_start``, ``policy_frequency``,
        ``hidden``.
    capacity : int
    generator : torch.Generator
    """

    def __init__(
        self,
        obs_dim: int,
        act_dim: int,
        seed_transitions: Mapping[str, np.ndarray],
        gamma: float,
        batch: int,
        cfg,
        capacity: int,
        generator: torch.Generator,
    ):
        self.obs_dim, self.act_dim = obs_dim, act_dim
        self.gamma, self.batch, self.cfg = gamma, batch, cfg
        self.actor = Actor(obs_dim, act_dim, cfg.hidden, generator)
        self.critic = Critic(obs_dim, act_dim, cfg.hidden, generator)
        self.actor_target, self.critic_target = copy.deepcopy(self.actor), copy.deepcopy(self.critic)
        # the project's Adam (torch.optim.Adam's update, checked against it): torch.optim.Adam's own
        # step gave other bits on an AVX2 AMD CPU than here (docs/benchmarks.md, cross-CPU), this one the same
        self.actor_opt = Adam(self.actor.parameters(), lr=cfg.lr_actor)
        self.critic_opt = Adam(self.critic.parameters(), lr=cfg.lr_critic)
        self.replay = ReplayBuffer(capacity, obs_dim, action_dim=act_dim)
        s = seed_transitions
        self.replay.extend(s["obs"], s["action"], s["reward"], s["next_obs"], s["done"])
        self.steps = 0  # online transitions seen
        self.updates = 0

    # ------------------------------------------------------------------ acting
    def greedy(self, obs: np.ndarray) -> np.ndarray:
        """mu(s), shape (act_dim,)."""
        return _deterministic(self.actor, obs)

    def act(self, obs: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Uniform in [-1, 1]^d before ``learn_start`` steps, then mu(s) + N(0, noise_std), clipped."""
        if self.steps < self.cfg.learn_start:
            return rng.uniform(-1.0, 1.0, self.act_dim)
        return np.clip(self.greedy(obs) + rng.normal(0.0, self.cfg.noise_std, self.act_dim), -1.0, 1.0)

    def observe(self, obs, action, reward, next_obs, done) -> None:
        self.replay.add(obs, action, reward, next_obs, done)
        self.steps += 1

    def ready(self) -> bool:
        return self.steps >= self.cfg.learn_start and len(self.replay) > 0

    # ------------------------------------------------------------------ learning
    def update(self, rng: np.random.Generator) -> dict:
        """One critic step (and every ``policy_frequency``-th time an actor step), then the soft
        target updates."""
        b = self.replay.sample(rng, self.batch)
        with torch.no_grad():
            next_q = self.critic_target(b["next_obs"], self.actor_target(b["next_obs"]))
            y = b["reward"] + self.gamma * (1.0 - b["done"]) * next_q
        critic_loss = F.mse_loss(self.critic(b["obs"], b["action"]), y)
        self.critic_opt.zero_grad()
        critic_loss.backward()
        self.critic_opt.step()
        actor_loss = None
        if self.updates % self.cfg.policy_frequency == 0:
            actor_loss = -self.critic(b["obs"], self.actor(b["obs"])).mean()
            self.actor_opt.zero_grad()
            actor_loss.backward()
            self.actor_opt.step()
        with torch.no_grad():
            tau = self.cfg.tau
            for net, target in ((self.actor, self.actor_target), (self.critic, self.critic_target)):
                for p, tp in zip(net.parameters(), target.parameters(), strict=True):
                    tp.mul_(1.0 - tau).add_(p, alpha=tau)
        self.updates += 1
        return {
            "loss": float(critic_loss.detach()),
            "actor_loss": None if actor_loss is None else float(actor_loss.detach()),
        }

    # ------------------------------------------------------------------ checkpoints
    def state_dict(self) -> dict:
        return {
            "actor": copy.deepcopy(self.actor.state_dict()),
            "critic": copy.deepcopy(self.critic.state_dict()),
            "actor_target": copy.deepcopy(self.actor_target.state_dict()),
            "critic_target": copy.deepcopy(self.critic_target.state_dict()),
            "actor_opt": copy.deepcopy(self.actor_opt.state_dict()),
            "critic_opt": copy.deepcopy(self.critic_opt.state_dict()),
            "replay": self.replay.state_dict(),
            "steps": self.steps,
            "updates": self.updates,
        }

    def load_state_dict(self, state: dict) -> None:
        for name in ("actor", "critic", "actor_target", "critic_target", "actor_opt", "critic_opt"):
            getattr(self, name).load_state_dict(state[name])
        self.replay.load_state_dict(state["replay"])
        self.steps, self.updates = int(state["steps"]), int(state["updates"])


class GreedyActor:
    """A trained actor alone, acting deterministically (what evaluation needs of a DDPG agent)."""

    def __init__(self, obs_dim: int, act_dim: int, hidden):
        self.actor = Actor(obs_dim, act_dim, hidden, torch.Generator().manual_seed(0))

    @classmethod
    def from_state(cls, obs_dim: int, act_dim: int, hidden, actor_state: dict) -> GreedyActor:
        agent = cls(obs_dim, act_dim, hidden)
        agent.actor.load_state_dict(actor_state)
        return agent

    def greedy(self, obs: np.ndarray) -> np.ndarray:
        """mu(s), shape (act_dim,)."""
        return _deterministic(self.actor, obs)

    def act(self, obs: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        return self.greedy(obs)
