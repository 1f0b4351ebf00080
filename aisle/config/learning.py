"""The ``learning:`` section of params.yaml: every hyperparameter of the expert data, the agents and
their training, as typed fields (a bad value raises :class:`ParamError` naming its dotted key)."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

from .fields import (
    NONNEG,
    POSITIVE,
    PROBABILITY,
    UNIT,
    AnyMapping,
    Choice,
    Flag,
    Integer,
    Integers,
    Optional,
    ParamError,
    Point,
    Section,
    Text,
    param,
)
from .scenario import AUTO_EXHAUSTIVE_MAX, Scenario

__all__ = ["LearningConfig", "IQConfig", "DQNConfig", "DDPGConfig", "HEADS"]

#: The Q-networks' action heads (``learning.heads``).
HEADS = ("auto", "flat", "factored")


@dataclasses.dataclass(frozen=True)
class IQConfig(Section):
    """IQ-Learn (AISLE, FSD): ``learning.iq``.

    Attributes
    ----------
    loss : {"value", "value_expert", "initial"}
        The value term over the whole mixed batch (online) or over its expert half only (offline),
        or (1 - gamma) V(s0) at the training start (eq. 18 as printed).
    temperature : float
        Soft-Q temperature alpha: V(s) = alpha logsumexp(Q(s, .)/alpha), policy softmax(Q/alpha).
    chi_c : float
        C of the chi^2 objective phi(x) = x - x^2/(4C), eq. (18).
    lr : float
        Adam learning rate.
    target : bool
        Bootstrap V(s') from a target network (hard copies every ``target_update`` updates)
        instead of the online network.
    target_update : int
    learn_start : int or None
        Online transitions before the first update (None: the expert dataset size, as the paper's
        Algorithm 1).
    online_capacity : int or None
        Online replay capacity (None: the expert dataset size; the paper's constant ER).
    """

    loss: str = param(Choice("IQ-Learn loss", ("value", "value_expert", "initial")))
    temperature: float = param(POSITIVE)
    chi_c: float = param(POSITIVE)
    lr: float = param(POSITIVE)
    target: bool = param(Flag())
    target_update: int = param(Integer(1))
    learn_start: int | None = param(Optional(Integer(0)))
    online_capacity: int | None = param(Optional(Integer(1)))


@dataclasses.dataclass(frozen=True)
class DQNConfig(Section):
    """DQN and double DQN (TDQ, TPS): ``learning.dqn``.

    Attributes
    ----------
    lr : float
    eps_start, eps_end : float
        Exploration rate, linear from start to end over the first ``eps_fraction`` of the
        training steps.
    eps_fraction : float
    target_update : int
        Updates between hard target-network copies.
    learn_start : int
        Online transitions before the first update (the replay already holds the expert's).
    grad_clip : float
        Largest gradient norm.
    climb_mps : float
        Vertical speed of the climb and descend moves (m/s).
    loss : {"huber", "mse"}
        The TD loss: Huber (smooth L1, Mnih et al. 2015's error clipping, SB3's) or the squared
        error (CleanRL's ``dqn.py``).
    n_step : int
        Returns over n steps before the bootstrap (1: plain one-step TD; Hessel et al. 2018's
        Rainbow uses 3).
    """

    lr: float = param(POSITIVE)
    eps_start: float = param(UNIT)
    eps_end: float = param(UNIT)
    eps_fraction: float = param(PROBABILITY)
    target_update: int = param(Integer(1))
    learn_start: int = param(Integer(0))
    grad_clip: float = param(POSITIVE)
    climb_mps: float = param(NONNEG)
    loss: str = param(Choice("TD loss", ("huber", "mse")), default="huber")
    n_step: int = param(Integer(1), default=1)

    def check(self, key: str) -> None:
        if self.eps_end > self.eps_start:
            raise ParamError(f"{key}.eps_end", f"must be <= eps_start (got {self.eps_end} > {self.eps_start})")


@dataclasses.dataclass(frozen=True)
class DDPGConfig(Section):
    """DDPG (Lillicrap et al. 2016), the continuous half of TDQ's reference: ``learning.ddpg``.

    Attributes
    ----------
    lr_actor, lr_critic : float
        Adam learning rates.
    tau : float
        Soft target update: target <- tau online + (1 - tau) target, after every update.
    noise_std : float
        Gaussian exploration noise on the actor's output (actions in [-1, 1]).
    learn_start : int
        Steps of uniform random actions (and no updates) before learning (the replay already holds
        the expert's transitions when it has them).
    policy_frequency : int
        Critic updates per actor update (CleanRL's DDPG and TD3 use 2; Lillicrap et al. 1). The
        targets move after every critic update either way (Lillicrap et al.'s; CleanRL moves them
        with the actor only).
    hidden : tuple of int
        Hidden widths of the actor and of the critic (ReLU).
    motion : {"cartesian", "polar"}
        How the actor's first three outputs give the step (:meth:`aisle.learning.env.UavEnv.continuous_target`):
        a Cartesian step in the ball of radius tau V_max, or heading, speed and climb (docs/model.md,
        TDQ-DDPG).
    """

    lr_actor: float = param(POSITIVE)
    lr_critic: float = param(POSITIVE)
    tau: float = param(PROBABILITY)
    noise_std: float = param(NONNEG)
    learn_start: int = param(Integer(0))
    policy_frequency: int = param(Integer(1))
    hidden: tuple = param(Integers(1))
    motion: str = param(Choice("continuous motion", ("cartesian", "polar")), default="cartesian")


@dataclasses.dataclass(frozen=True)
class LearningConfig(Section):
    """Every learning hyperparameter (``learning:`` in params.yaml).

    Attributes
    ----------
    expert_sizes : tuple of int
        Dataset sizes of the Fig. 4 sweep (state-action pairs).
    expert_pairs : int
        The dataset size a run uses: a prefix of the stored expert set.
    expert_seed : int
        Seed of the expert episodes' random starts.
    expert_dir : str
        Directory of the expert files, one per scenario (see :mod:`aisle.learning.expert`).
    workers : int
        Processes for the expert generation (its numbers do not depend on it).
    episodes : int
        Training episodes.
    train_slots : int or None
        Slots per training and expert episode (None: ``scenario.slots``).
    train_start_xyz_m : tuple of 3 floats, or None
        Where training episodes start (None: ``scenario.start_xyz_m``); evaluation always starts
        at ``scenario.start_xyz_m``.
    time_feature : bool
        Append t/T to the state.
    warm_start : bool
        Each slot after an episode's first starts from the last slot's order and powers (in the
        traversal, each association from its own) instead of the paper's initial point; see
        docs/model.md for what it changes (speed, and the EE by at most ~5e-4 a slot).
    gamma : float
        Discount factor.
    batch : int
        Minibatch size (IQ-Learn: half expert, half online).
    hidden : tuple of int
        Hidden layer widths of the Q-network.
    heads : {"auto", "flat", "factored"}
        The Q-network's action heads (:mod:`aisle.learning.heads`): one output per joint action
        (``flat``), or one head of S values per user (and one of M per move) whose sum is the joint
        Q (``factored``); ``auto``: flat while S^N <= 64 (:meth:`factored_heads`).
    reward_scale : float
        The slot EE (bit/J/Hz) times this is the reward (J Hz/bit); TPS's sum-rate reward is the
        sum rate times ``reward_scale / P_min`` (P_min the least flight power), so both are of the
        same size.
    checkpoint_every : int
        Episodes between checkpoints.
    settle_window, settle_every, settle_tol, max_episodes :
        With ``settle_window`` set, the greedy policy is evaluated every ``settle_every`` training
        episodes (one greedy episode from the training start) and training goes on past
        ``episodes`` until the last ``settle_window`` evaluations' total EE lie within
        ``settle_tol`` (relative) of their mean (:func:`aisle.learning.log.settled`), or
        ``max_episodes`` episodes; the exploration schedule keeps the length of ``episodes``.
        None: exactly ``episodes``, no evaluations.
    iq : IQConfig
    dqn : DQNConfig
    ddpg : DDPGConfig
    tuned : dict
        Per learned scheme, dotted overrides of this section (``{"dqn.n_step": 10}``): the tuning
        search's winners (:func:`aisle.config.tuned_overrides` applies them to a scheme's run;
        docs/model.md, tuning). Compared and hashed by nothing: a run's own values carry them.
    """

    expert_sizes: tuple = param(Integers(1))
    expert_pairs: int = param(Integer(1))
    expert_seed: int = param(Integer(0))
    expert_dir: str = param(Text())
    workers: int = param(Integer(1))
    episodes: int = param(Integer(1))
    settle_window: int | None = param(Optional(Integer(2)))
    settle_every: int = param(Integer(1))
    settle_tol: float = param(POSITIVE)
    max_episodes: int = param(Integer(1))
    train_slots: int | None = param(Optional(Integer(1)))
    train_start_xyz_m: tuple | None = param(Optional(Point()))
    time_feature: bool = param(Flag())
    warm_start: bool = param(Flag())
    gamma: float = param(PROBABILITY)
    batch: int = param(Integer(1))
    hidden: tuple = param(Integers(1))
    heads: str = param(Choice("action heads", HEADS))
    reward_scale: float = param(POSITIVE)
    checkpoint_every: int = param(Integer(1))
    iq: IQConfig = param(IQConfig)
    dqn: DQNConfig = param(DQNConfig)
    ddpg: DDPGConfig = param(DDPGConfig)
    tuned: dict = param(AnyMapping(), compare=False, hash=False)

    def check(self, key: str) -> None:
        from .schemes import SCHEMES

        for scheme, ov in self.tuned.items():
            if scheme not in SCHEMES or not SCHEMES[scheme].trained:
                trained = sorted(n for n, sp in SCHEMES.items() if sp.trained)
                raise ParamError(f"{key}.tuned.{scheme}", f"not a learned scheme; one of {trained}")
            if not isinstance(ov, dict) or any(k == "tuned" or str(k).startswith("tuned.") for k in ov):
                raise ParamError(f"{key}.tuned.{scheme}", "must be a mapping of dotted learning keys to values")
        if self.batch < 2:
            raise ParamError(f"{key}.batch", f"must be >= 2 (half expert, half online; got {self.batch})")
        if self.max_episodes < self.episodes:
            raise ParamError(
                f"{key}.max_episodes", f"must be >= learning.episodes ({self.max_episodes} < {self.episodes})"
            )

    @classmethod
    def from_dict(cls, raw: Mapping[str, Any], scenario: Scenario | None = None) -> LearningConfig:
        """Validate ``raw["learning"]``; with ``scenario``, also the rules that involve it (a
        training start inside the area and the altitude range, a climb slower than V_max)."""
        cfg = cls.parse(raw.get("learning"), "learning")
        if scenario is not None:
            cfg.check_against(scenario)
        return cfg

    def check_against(self, scenario: Scenario) -> None:
        """The rules that involve the scenario (ParamError naming the learning key)."""
        self.train_scenario(scenario)
        if self.dqn.climb_mps >= scenario.v_max_mps:
            raise ParamError(
                "learning.dqn.climb_mps",
                f"must be < scenario.v_max_mps = {scenario.v_max_mps:g} (got {self.dqn.climb_mps:g})",
            )

    def factored_heads(self, scenario: Scenario) -> bool:
        """Whether the Q-networks have factored heads: ``heads`` with ``auto`` resolved (factored
        once S^N exceeds :data:`aisle.config.scenario.AUTO_EXHAUSTIVE_MAX`, as the traversal turns local)."""
        if self.heads == "auto":
            return scenario.n_irs**scenario.n_users > AUTO_EXHAUSTIVE_MAX
        return self.heads == "factored"

    def train_scenario(self, scenario: Scenario) -> Scenario:
        """The scenario of training and expert episodes: ``train_slots`` slots from
        ``train_start_xyz_m`` (each defaulting to the scenario's own)."""
        changes = {}
        if self.train_slots is not None:
            changes["slots"] = self.train_slots
        if self.train_start_xyz_m is not None:
            changes["start_xyz"] = self.train_start_xyz_m
        if not changes:
            return scenario
        try:
            return scenario.replace(**changes)
        except ParamError as err:
            key = {"start_xyz": "learning.train_start_xyz_m", "slots": "learning.train_slots"}.get(err.key, err.key)
            raise ParamError(key, err.rule) from None
