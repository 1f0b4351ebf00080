"""The association MDP as a gymnasium environment (paper §III-A; docs/model.md, the MDP).

State: the UAV position normalised to [0, 1]^3 (x / X, y / Y, (z - Z_min) / (Z_max - Z_min)),
with t/T appended when ``time_feature`` is on. An episode is T slots from the start.

Two kinds of motion share one class:

- ``moves=None`` (AISLE, FSD, random, the upper bound): an action is an association allowed by
  C1-C3; the slot's position comes from P2 and its order and powers from P3
  (:func:`aisle.slot.run.run_slot`). The reward is the slot EE after P2 and P3.
- ``moves`` an array of displacements (TDQ, TPS, hover): an action is a pair (association, move),
  index ``assoc * M + move``; the position is the move (clipped to the area and to C6), P3 alone
  runs there (:func:`aisle.slot.run.run_fixed_slot`).
- ``continuous=True`` (TDQ's DDPG, ``tdq_ddpg``): an action is a vector in [-1, 1]^(3 + N S):
  the step (within C4-C6, :meth:`UavEnv.continuous_target`; ``motion`` says how its first three
  components read: a Cartesian step, or heading, horizontal speed and climb), then one score per
  user and IRS; the association is the allowed one of the highest total score (each
  user's highest-scoring IRS when C3 does not bind; :meth:`UavEnv.continuous_association`). P3
  alone runs at the position, as with moves.

Rewards are scaled (``reward_scale``) so that Q values are O(1): the slot EE is ~1e-3 bit/J/Hz
here. Without ``time_feature`` the state holds no time, so the end of an episode is a truncation
(``truncated=True``; agents bootstrap through it); with it, a termination.

Every slot's :class:`~aisle.slot.run.SlotRecord` is kept in :attr:`UavEnv.records`. The slot solvers
are deterministic functions of (L[t], last velocity, action), so their records are memoised: an
episode that repeats an earlier one costs no solves, and the numbers are the same either way.
"""

from __future__ import annotations

import collections
import math

import gymnasium as gym
import numpy as np

from ..config import Scenario
from ..config.scenario import AUTO_EXHAUSTIVE_MAX
from ..model.associations import associations, best_index
from ..model.channel import composite_gain
from ..model.decide import argmax_tied
from ..model.energy import flight_power, min_power_speed
from ..model.noma import order_by_gain
from ..slot.pool import SlotJob
from ..slot.run import SlotRecord
from ..slot.traversal import coordinate_ascent, search_kind, single_irs_starts
from .heads import Heads

__all__ = ["UavEnv", "normalise_position", "move_set", "move_index", "HEADINGS"]

#: Horizontal headings of the move set (rad).
HEADINGS = np.arange(8) * (np.pi / 4)


def normalise_position(scenario: Scenario, xyz: np.ndarray) -> np.ndarray:
    """Positions (..., 3) in m to the state's [0, 1]^3 (clipped there)."""
    xyz = np.asarray(xyz, dtype=float)
    lo = np.array([0.0, 0.0, scenario.z_min_m])
    span = np.array([scenario.area_m[0], scenario.area_m[1], scenario.z_max_m - scenario.z_min_m])
    return np.clip((xyz - lo) / span, 0.0, 1.0)


def move_set(scenario: Scenario, climb_mps: float) -> np.ndarray:
    """The discrete moves of TDQ and TPS (docs/model.md, schemes): 8 headings x {the power-minimising speed,
    V_max} x {climb, level, descend}.

    A climb or descent is ``climb_mps * tau`` vertically; the horizontal step is shortened where
    needed so that the whole move stays within tau V_max (C4).

    Returns
    -------
    ndarray, shape (48, 3)
        Displacements (m), heading-major, then speed, then climb / level / descend.
    """
    tau, step = scenario.slot_s, scenario.max_step_m
    speeds = (min_power_speed(scenario), scenario.v_max_mps)
    out = []
    for h in HEADINGS:
        for v in speeds:
            for dz in (climb_mps * tau, 0.0, -climb_mps * tau):
                rho = min(v * tau, math.sqrt(max(step**2 - dz**2, 0.0)))
                out.append((rho * math.cos(h), rho * math.sin(h), dz))
    return np.array(out)


def move_index(heading: int, fast: bool, vertical: int) -> int:
    """Index in :func:`move_set` of heading ``heading`` (into :data:`HEADINGS`), at V_max if
    ``fast`` else the power-minimising speed, climbing (``vertical`` 0), level (1) or descending (2)."""
    if not 0 <= heading < len(HEADINGS) or vertical not in (0, 1, 2):
        raise ValueError(f"heading, vertical: must lie in [0, 8) and {{0, 1, 2}} (got {heading}, {vertical})")
    return (heading * 2 + int(bool(fast))) * 3 + vertical


class UavEnv(gym.Env):
    """One UAV, T slots, an association (and, with ``moves``, a move) per slot.

    Parameters
    ----------
    scenario : Scenario
        ``slots`` is T; ``start_xyz`` the start unless :meth:`reset` gets another.
    moves : ndarray, shape (M, 3), optional
        Displacements of a discrete move set (m); None lets P2 choose the position.
    p3_method : {"optimal", "penalty_sca", "fixed_order", "exact"}, optional
        How each slot's order and powers are found.
    fix_order : bool
        FSD: the decoding order is fixed for the episode at the first slot's initial order (users by
        ascending gain at the start under the first association) and only powers are optimised
        (``p3_method`` becomes ``fixed_order``).
    reward : {"ee", "sum_rate"}
        The slot EE (bit/J/Hz) times ``reward_scale``, or the sum rate (bit/s/Hz) times
        ``reward_scale / P_min`` with P_min the least flight power (TPS).
    reward_scale : float
    time_feature : bool
        Append t/T to the state.
    cache_size : int
        Slot records memoised (least recently used dropped first).
    cache : OrderedDict, optional
        A memo shared with another env of the same scenario and motion (the slot solvers do not
        depend on T or on the start, so a training and an evaluation env may share one).
    pool : SlotPool, optional
        Worker processes for :meth:`all_records` (the traversal), same numbers on more cores.
    warm_start : bool
        Start each slot after the first from the last slot's order and powers instead of the
        paper's initial point (``learning.warm_start``): an action evaluated at the last state starts
        from its own solution there (in the traversal, every association from its own), any other
        from the solution taken.
    continuous : bool
        Continuous actions (see the module docstring); ``moves`` must then be None.
    motion : {"cartesian", "polar"}
        How a continuous action's first three components give the step
        (:meth:`continuous_target`): ``cartesian`` (tau V_max (a0, a1, a2), radially shrunk into
        the ball of radius tau V_max) or ``polar`` (heading pi a0, speed, climb; west lies at both
        ends of a0, so a tanh actor reaches it only by saturating: docs/model.md, TDQ-DDPG).
    """

    metadata = {"render_modes": []}

    def __init__(
        self,
        scenario: Scenario,
        moves: np.ndarray | None = None,
        p3_method: str | None = None,
        fix_order: bool = False,
        reward: str = "ee",
        reward_scale: float = 1.0,
        time_feature: bool = False,
        cache_size: int = 200_000,
        cache: collections.OrderedDict | None = None,
        pool=None,
        warm_start: bool = False,
        continuous: bool = False,
        motion: str = "cartesian",
    ):
        if reward not in ("ee", "sum_rate"):
            raise ValueError(f"reward: must be 'ee' or 'sum_rate' (got {reward!r})")
        if continuous and moves is not None:
            raise ValueError("moves: must be None with continuous actions")
        if motion not in ("cartesian", "polar"):
            raise ValueError(f"motion: must be 'cartesian' or 'polar' (got {motion!r})")
        self.continuous = continuous
        self.motion = motion
        self.scenario = scenario
        self.assocs = associations(scenario)
        self.search = search_kind(scenario)
        self.moves = None if moves is None else np.asarray(moves, dtype=float).reshape(-1, 3)
        self.n_moves = 1 if self.moves is None else len(self.moves)
        self.p3_method = "fixed_order" if fix_order else (scenario.p3_method if p3_method is None else p3_method)
        self.fix_order = fix_order
        self.reward_kind = reward
        p_min = float(flight_power(scenario, np.array([min_power_speed(scenario), 0.0])))
        self.reward_factor = reward_scale if reward == "ee" else reward_scale / p_min
        self.time_feature = time_feature
        self.observation_space = gym.spaces.Box(0.0, 1.0, shape=(4 if time_feature else 3,), dtype=np.float32)
        if continuous:
            dim = 3 + scenario.n_users * scenario.n_irs
            self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(dim,), dtype=np.float32)
        else:
            self.action_space = gym.spaces.Discrete(len(self.assocs) * self.n_moves)
        self.cache: collections.OrderedDict = collections.OrderedDict() if cache is None else cache
        self._cache_size = cache_size
        self.pool = pool
        self.warm_start = warm_start
        self._here: dict = {}  # action -> record, evaluated at the current state
        self._before: dict = {}  # the same, at the last state
        self._last: SlotRecord | None = None
        self.cache_hits = 0
        self.candidates_evaluated = 0  # associations the traversal evaluated (expert_action), cached or not
        self.uav = np.asarray(scenario.start_xyz, dtype=float).copy()
        self.prev_velocity: np.ndarray | None = None
        self.t = 0
        self.order: np.ndarray | None = None
        self.records: list[SlotRecord] = []
        self.start = self.uav.copy()

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Back to the start (``options={"start_xyz": ...}`` starts elsewhere).

        Returns
        -------
        obs : float32 ndarray, shape (3,) or (4,)
        info : dict
        """
        super().reset(seed=seed)
        start = self.scenario.start_xyz if not options or options.get("start_xyz") is None else options["start_xyz"]
        self.uav = np.asarray(start, dtype=float).copy()
        self.start = self.uav.copy()
        self.prev_velocity = None
        self.t = 0
        self.order = None
        self.records = []
        self._here, self._before, self._last = {}, {}, None
        return self.observation(), {}

    def step(self, action):
        """Run the slot for ``action``; returns obs, reward, terminated, truncated, info.

        ``info["record"]`` is the slot's :class:`~aisle.slot.run.SlotRecord`.
        """
        if self.continuous:
            action = np.asarray(action, dtype=np.float64)
            if action.shape != self.action_space.shape or not np.all(np.abs(action) <= 1.0):
                raise ValueError(f"action: must be a vector in [-1, 1]^{self.action_space.shape[0]} (got {action!r})")
        elif not self.action_space.contains(action):
            raise ValueError(f"action: must be an integer in [0, {self.action_space.n}) (got {action!r})")
        if self.t >= self.scenario.slots:
            raise RuntimeError("episode is over: call reset()")
        rec = self.continuous_record(action) if self.continuous else self.slot_record(int(action))
        self.records.append(rec)
        self._before, self._here, self._last = self._here, {}, rec
        self.uav = rec.position.copy()
        self.prev_velocity = rec.velocity_xy.copy()
        self.t += 1
        end = self.t >= self.scenario.slots
        return (
            self.observation(),
            self.reward_of(rec),
            end and self.time_feature,
            end and not self.time_feature,
            {"record": rec},
        )

    def set_state(
        self,
        uav_xyz: np.ndarray,
        prev_velocity: np.ndarray | None = None,
        t: int = 0,
        last: SlotRecord | None = None,
        before: dict | None = None,
    ) -> None:
        """Put the UAV at ``uav_xyz`` at slot ``t`` (to evaluate actions from any state); ``last``
        is the record of the slot before, whose order and powers warm-start this one, and
        ``before`` the records of the actions evaluated there (action -> record; each warm-starts
        its own action here)."""
        self.uav = np.asarray(uav_xyz, dtype=float).copy()
        self.prev_velocity = None if prev_velocity is None else np.asarray(prev_velocity, dtype=float).copy()
        self.t = int(t)
        self._here, self._before, self._last = {}, dict(before or {}), last

    def state(self) -> dict:
        """The arguments of :meth:`set_state` that put another env of the same action set here."""
        return {
            "uav_xyz": self.uav,
            "prev_velocity": self.prev_velocity,
            "t": self.t,
            "last": self._last,
            "before": self._before,
        }

    # ------------------------------------------------------------------ the slot
    def observation(self) -> np.ndarray:
        obs = normalise_position(self.scenario, self.uav)
        if self.time_feature:
            obs = np.append(obs, self.t / self.scenario.slots)
        return obs.astype(np.float32)

    def reward_of(self, rec: SlotRecord) -> float:
        return float((rec.ee if self.reward_kind == "ee" else rec.sum_rate) * self.reward_factor)

    def action_heads(self, factored: bool) -> Heads:
        """The heads of a Q-network over this env's actions (:mod:`aisle.learning.heads`): one flat
        head, or one of S values per user and, with more than one move, one of M for the move (the
        action index is their mixed-radix number, as :meth:`decode` reads it)."""
        if self.continuous:
            raise ValueError("action_heads: a continuous-action env has no discrete heads")
        if not factored:
            return Heads.flat(int(self.action_space.n))
        s = self.scenario
        return Heads((s.n_irs,) * s.n_users + ((self.n_moves,) if self.n_moves > 1 else ()))

    def decode(self, action: int) -> tuple[np.ndarray, int]:
        """(association, move index) of an action."""
        return self.assocs[action // self.n_moves], action % self.n_moves

    def target_position(self, move: int, uav: np.ndarray | None = None) -> np.ndarray:
        """Where move ``move`` takes the UAV from ``uav`` (default: now), clipped to the area and to
        [Z_min, Z_max] (a clip only shortens the move, so C4 still holds)."""
        uav = self.uav if uav is None else np.asarray(uav, dtype=float)
        p = uav + self.moves[move]
        s = self.scenario
        return np.array(
            [min(max(p[0], 0.0), s.area_m[0]), min(max(p[1], 0.0), s.area_m[1]), min(max(p[2], s.z_min_m), s.z_max_m)]
        )

    # ------------------------------------------------------------------ continuous actions
    def continuous_target(self, action: np.ndarray, uav: np.ndarray | None = None) -> np.ndarray:
        """Where a continuous action's first three components take the UAV from ``uav`` (default:
        now), then clipped to the area and to [Z_min, Z_max] (C5, C6; a clip only shortens the step).

        - ``cartesian``: the step tau V_max (a0, a1, a2), shrunk radially to length tau V_max where
          it is longer (C4); every step of the ball is the image of itself / (tau V_max).
        - ``polar``: heading pi a0, climb dz = tau V_max a2 (|dz| <= tau V_max), horizontal step
          min(tau V_max (a1 + 1) / 2, sqrt((tau V_max)^2 - dz^2)) (so the whole step keeps C4).
        """
        s = self.scenario
        uav = self.uav if uav is None else np.asarray(uav, dtype=float)
        a = np.clip(np.asarray(action, dtype=float)[:3], -1.0, 1.0)
        step = s.max_step_m
        if self.motion == "cartesian":
            d = step * a
            length = math.sqrt(float(d @ d))
            if length > step:
                d = d * (step / length)
        else:
            dz = step * a[2]
            rho = min(step * (a[1] + 1.0) / 2.0, math.sqrt(max(step**2 - dz**2, 0.0)))
            theta = math.pi * a[0]
            d = np.array([rho * math.cos(theta), rho * math.sin(theta), dz])
        p = uav + d
        return np.array(
            [min(max(p[0], 0.0), s.area_m[0]), min(max(p[1], 0.0), s.area_m[1]), min(max(p[2], s.z_min_m), s.z_max_m)]
        )

    def continuous_association(self, action: np.ndarray) -> int:
        """Index into :attr:`assocs` of the association whose scores, one per user and IRS
        (``action[3:]``, user-major), sum highest. While S^N <= 64
        (:data:`aisle.config.scenario.AUTO_EXHAUSTIVE_MAX`) the sums of all associations are
        compared, those within 1e-12 (relative) of the highest tied and the first of them taken;
        past that, each user's highest-scoring IRS (its first among equals), the association of
        highest sum without the S^N sums (C3 cannot bind), which differs only where two sums lie
        within that band."""
        s = self.scenario
        scores = np.asarray(action, dtype=float)[3:].reshape(s.n_users, s.n_irs)
        if len(self.assocs) <= AUTO_EXHAUSTIVE_MAX:
            table = self.assocs.array()
            return argmax_tied(scores[np.arange(s.n_users), table].sum(axis=1), 1e-12)
        return self.assocs.index(np.argmax(scores, axis=1))

    def encode_continuous(self, assoc_index: int, displacement: np.ndarray) -> np.ndarray:
        """The continuous action that takes the UAV by ``displacement`` (within C4) with the
        association ``assocs[assoc_index]`` (score +1 for each user's IRS, -1 elsewhere): the inverse
        of :meth:`continuous_target` and :meth:`continuous_association`, for expert transitions."""
        s = self.scenario
        d = np.asarray(displacement, dtype=float)
        step = s.max_step_m
        out = np.full(3 + s.n_users * s.n_irs, -1.0)
        if self.motion == "cartesian":
            out[:3] = np.clip(d / step, -1.0, 1.0)
        else:
            out[0] = math.atan2(d[1], d[0]) / math.pi
            out[1] = min(2.0 * math.hypot(d[0], d[1]) / step - 1.0, 1.0)
            out[2] = min(max(d[2] / step, -1.0), 1.0)
        onehot = np.full((s.n_users, s.n_irs), -1.0)
        onehot[np.arange(s.n_users), self.assocs[assoc_index]] = 1.0
        out[3:] = onehot.ravel()
        return out.astype(np.float32)

    def continuous_record(self, action: np.ndarray) -> SlotRecord:
        """The record a continuous action gives from the current state (memoised on its target and
        association)."""
        k = self.continuous_association(action)
        target = self.continuous_target(action)
        assoc = self.assocs[k]
        order = self.episode_order(assoc) if self.fix_order else None
        start = None if not self.warm_start or self._last is None else (self._last.order, self._last.powers_w)
        key = (
            self.uav.tobytes(),
            ("continuous", k, target.tobytes()),
            None if order is None else order.tobytes(),
            None if start is None else start[0].tobytes() + start[1].tobytes(),
        )
        rec = self._lookup(key)
        if rec is None:
            rec = SlotJob("fixed", self.uav, target, assoc, self.p3_method, order, start).run(self.scenario)
            self._remember(key, rec)
        return rec

    def episode_order(self, assoc: np.ndarray) -> np.ndarray:
        """FSD's order: fixed at the first slot (ascending gain at the start, first association)."""
        if self.order is None:
            self.order = order_by_gain(composite_gain(self.scenario, self.start, assoc))
        return self.order

    def _start(self, action: int) -> tuple | None:
        """The warm start of ``action`` here: its own solution at the last state, else the one taken."""
        if not self.warm_start or self._last is None:
            return None
        rec = self._before.get(action, self._last)
        return rec.order, rec.powers_w

    def _key_and_job(self, action: int):
        assoc, move = self.decode(action)
        order = self.episode_order(assoc) if self.fix_order else None
        pv = self.prev_velocity
        start = self._start(action)
        key = (
            self.uav.tobytes(),
            None if (pv is None or self.moves is not None) else pv.tobytes(),
            action,
            None if order is None else order.tobytes(),
            None if start is None else start[0].tobytes() + start[1].tobytes(),
        )
        if self.moves is None:
            job = SlotJob("p2", self.uav, pv, assoc, self.p3_method, order, start)
        else:
            job = SlotJob("fixed", self.uav, self.target_position(move), assoc, self.p3_method, order, start)
        return key, job

    def _remember(self, key, rec: SlotRecord) -> None:
        self.cache[key] = rec
        if len(self.cache) > self._cache_size:
            self.cache.popitem(last=False)

    def _lookup(self, key) -> SlotRecord | None:
        rec = self.cache.get(key)
        if rec is not None:
            self.cache.move_to_end(key)
            self.cache_hits += 1
        return rec

    def slot_record(self, action: int) -> SlotRecord:
        """The record ``action`` would give from the current state (memoised)."""
        key, job = self._key_and_job(action)
        rec = self._lookup(key)
        if rec is None:
            rec = job.run(self.scenario)
            self._remember(key, rec)
        self._here[action] = rec
        return rec

    def records_of(self, actions) -> list[SlotRecord]:
        """The records of ``actions`` from the current state, on the pool if there is one (memoised)."""
        actions = [int(a) for a in actions]
        if self.pool is None:
            return [self.slot_record(a) for a in actions]
        keyed = [self._key_and_job(a) for a in actions]
        recs = [self._lookup(key) for key, _ in keyed]
        todo = [j for j in range(len(actions)) if recs[j] is None]
        for j, rec in zip(todo, self.pool.map([keyed[j][1] for j in todo]), strict=True):
            recs[j] = rec
            self._remember(keyed[j][0], rec)
        self._here.update(zip(actions, recs, strict=True))
        return recs

    def all_records(self) -> list[SlotRecord]:
        """Every action's record from the current state (the exhaustive traversal)."""
        return self.records_of(range(int(self.action_space.n)))

    def expert_action(self, move: int | None = None) -> int:
        """The traversal's choice (docs/model.md, the traversal): the action of highest slot EE
        among those meeting the rate floor (:func:`aisle.model.associations.best_index`; ties: the
        lowest index); with ``move``, among the actions of that move only. :attr:`search` says
        whether every association is tried or a coordinate ascent from the last slot's association
        and the single-IRS ones (:func:`aisle.slot.traversal.coordinate_ascent`); the associations
        tried are counted in :attr:`candidates_evaluated`."""
        if move is not None and not 0 <= move < self.n_moves:
            raise ValueError(f"move: must be an integer in [0, {self.n_moves}) (got {move!r})")
        if self.search == "local" and move is None and self.n_moves > 1:  # each move's ascent, the best kept
            picks = [self.expert_action(m) for m in range(self.n_moves)]
            recs = self.records_of(picks)
            return picks[best_index([r.ee for r in recs], [r.min_rate_met for r in recs])]
        m = 0 if move is None else move
        if self.search == "exhaustive":  # every action, or every association with the move
            n = int(self.action_space.n)
            actions = list(range(n)) if move is None else list(range(move, n, self.n_moves))
            recs = self.records_of(actions)
            self.candidates_evaluated += len(recs)
            return actions[best_index([r.ee for r in recs], [r.min_rate_met for r in recs])]

        def evaluate(cands: np.ndarray) -> list[tuple[float, bool]]:
            recs = self.records_of(self.assocs.index(cands) * self.n_moves + m)
            return [(r.ee, r.min_rate_met) for r in recs]

        starts = single_irs_starts(self.scenario.n_users, self.scenario.n_irs)
        if self._last is not None:
            starts = np.vstack([self._last.assoc[None, :], starts])
        found = coordinate_ascent(evaluate, self.scenario.n_irs, starts)
        self.candidates_evaluated += found.evaluated
        return self.assocs.index(found.assoc) * self.n_moves + m

    @property
    def total_ee(self) -> float:
        """Sum of the slot EEs so far (bit/J/Hz), the objective of eq. (16)."""
        return float(sum(r.ee for r in self.records))
