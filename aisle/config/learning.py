"""The ``learning:`` section of params.yaml: every hyperparameter of the expert data, the agents and
their training, validated like the scenario (a bad value raises :class:`aisle.ParamError` naming
its dotted key).
"""

from __future__ import annotations

import dataclasses
from typing import Any, Mapping

import numpy as np

from .params import ParamError, Scenario, check_section

__all__ = ["LearningConfig", "IQConfig", "DQNConfig", "LEARNING_SCHEMA"]

#: key -> kind (see :func:`aisle.config.check_kind`); nested mappings are sub-sections.
LEARNING_SCHEMA: dict[str, Any] = {
    "expert_sizes": "int_pos_list",
    "expert_pairs": "int_pos",
    "expert_seed": "int_nonneg",
    "expert_dir": "str",
    "workers": "int_pos",
    "episodes": "int_pos",
    "train_slots": "int_pos_or_null",
    "train_start_xyz_m": "xyz_or_null",
    "time_feature": "bool",
    "warm_start": "bool",
    "gamma": "prob",
    "batch": "int_pos",
    "hidden": "int_pos_list",
    "reward_scale": "pos",
    "checkpoint_every": "int_pos",
    "iq": {
        "loss": "enum(IQ-Learn loss):value|value_expert",
        "temperature": "pos",
        "chi_c": "pos",
        "lr": "pos",
        "target": "bool",
        "target_update": "int_pos",
        "learn_start": "int_nonneg_or_null",
        "online_capacity": "int_pos_or_null",
    },
    "dqn": {
        "lr": "pos",
        "eps_start": "unit",
        "eps_end": "unit",
        "eps_fraction": "prob",
        "target_update": "int_pos",
        "learn_start": "int_nonneg",
        "grad_clip": "pos",
        "climb_mps": "nonneg",
    },
}


@dataclasses.dataclass(frozen=True)
class IQConfig:
    """IQ-Learn (AISLE, FSD): ``learning.iq``.

    Attributes
    ----------
    loss : {"value", "value_expert"}
        The value term over the whole mixed batch (online) or over its expert half only (offline).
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

    loss: str
    temperature: float
    chi_c: float
    lr: float
    target: bool
    target_update: int
    learn_start: int | None
    online_capacity: int | None


@dataclasses.dataclass(frozen=True)
class DQNConfig:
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
    """

    lr: float
    eps_start: float
    eps_end: float
    eps_fraction: float
    target_update: int
    learn_start: int
    grad_clip: float
    climb_mps: float


@dataclasses.dataclass(frozen=True)
class LearningConfig:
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
    train_start_xyz_m : ndarray, shape (3,), or None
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
    reward_scale : float
        The slot EE (bit/J/Hz) times this is the reward (J Hz/bit); TPS's sum-rate reward is the
        sum rate times ``reward_scale / P_min`` (P_min the least flight power), so both are of the
        same size.
    checkpoint_every : int
        Episodes between checkpoints.
    iq : IQConfig
    dqn : DQNConfig
    """

    expert_sizes: tuple
    expert_pairs: int
    expert_seed: int
    expert_dir: str
    workers: int
    episodes: int
    train_slots: int | None
    train_start_xyz_m: np.ndarray | None
    time_feature: bool
    warm_start: bool
    gamma: float
    batch: int
    hidden: tuple
    reward_scale: float
    checkpoint_every: int
    iq: IQConfig
    dqn: DQNConfig

    @classmethod
    def from_dict(cls, raw: Mapping[str, Any], scenario: Scenario | None = None) -> "LearningConfig":
        """Validate ``raw["learning"]`` and build the config.

        Parameters
        ----------
        raw : mapping
            The whole parameter tree (as :func:`aisle.config.load_params` returns it).
        scenario : Scenario, optional
            When given, the cross-checks against it run too (a training start inside the area and
            altitude range, a climb speed below V_max).
        """
        body = raw.get("learning")
        check_section("learning", body, LEARNING_SCHEMA)
        if body["batch"] < 2:
            raise ParamError("learning.batch", f"must be >= 2 (half expert, half online; got {body['batch']})")
        dq = body["dqn"]
        if dq["eps_end"] > dq["eps_start"]:
            raise ParamError("learning.dqn.eps_end", f"must be <= eps_start (got {dq['eps_end']} > {dq['eps_start']})")
        start = body.get("train_start_xyz_m")
        cfg = cls(
            expert_sizes=tuple(body["expert_sizes"]), expert_pairs=body["expert_pairs"],
            expert_seed=body["expert_seed"], expert_dir=body["expert_dir"], workers=body["workers"],
            episodes=body["episodes"], train_slots=body.get("train_slots"),
            train_start_xyz_m=None if start is None else np.asarray(start, dtype=float),
            time_feature=body["time_feature"], warm_start=body["warm_start"], gamma=float(body["gamma"]),
            batch=body["batch"],
            hidden=tuple(body["hidden"]), reward_scale=float(body["reward_scale"]),
            checkpoint_every=body["checkpoint_every"],
            iq=IQConfig(**{k: (float(body["iq"][k]) if k in ("temperature", "chi_c", "lr") else body["iq"].get(k))
                           for k in LEARNING_SCHEMA["iq"]}),
            dqn=DQNConfig(**{k: (dq[k] if k in ("target_update", "learn_start") else float(dq[k]))
                             for k in LEARNING_SCHEMA["dqn"]}),
        )
        if scenario is not None:
            cfg.train_scenario(scenario)
            if cfg.dqn.climb_mps >= scenario.v_max_mps:
                raise ParamError("learning.dqn.climb_mps",
                                 f"must be < scenario.v_max_mps = {scenario.v_max_mps:g} (got {cfg.dqn.climb_mps:g})")
        return cfg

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
