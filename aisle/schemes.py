"""The schemes of the paper's §IV (docs/model.md, schemes) behind one interface, :func:`run_scheme`.

============  ===========================  ===========================  ==========================
scheme        association                  trajectory                   SIC order, power
============  ===========================  ===========================  ==========================
aisle         IQ-Learn                     P2 (Dinkelbach + SCA)        P3, penalty SCA
upper_bound   traversal (every one)        P2                           P3
fsd           IQ-Learn                     P2                           order fixed at L0, powers
tdq           DQN, joint with a move       the move set                 P3
tdq_ddpg      DDPG: the actor's scores,    the actor: heading, speed,   P3
              argmax per user              climb (continuous)
tps           double DQN, joint, reward    the move set                 P3
              = sum rate
random        uniform random               P2                           P3
hover         traversal                    none: stays at L0            P3
circle        traversal, for the move      the move set: to the user    P3
                                           nearest L0, then an orbit
                                           (:mod:`aisle.learning.circle`)
planned       per slot, the best           all T positions at once      P3 (beyond the paper:
              (alternating with the        (:mod:`aisle.planning`)       issue 8)
              positions)
============  ===========================  ===========================  ==========================

``upper_bound`` is the paper's "upper bound": the per-slot greedy optimum (the traversal from L0),
not a bound over whole trajectories. Trained schemes train for ``learning.episodes`` episodes of
``learning.train_slots`` slots from ``learning.train_start_xyz_m`` and are then evaluated by one
greedy episode of ``scenario.slots`` slots from ``scenario.start_xyz_m``; their training curve is
the total EE of each training episode.
"""

from __future__ import annotations

import collections
import dataclasses
import time
from pathlib import Path

import numpy as np
import torch

from .config import SCHEMES, LearningConfig, PlanningConfig, Scenario, SchemeSpec
from .learning.agents import DQN, GreedyQ, IQLearn
from .learning.circle import CirclePlan
from .learning.ddpg import DDPG, GreedyActor
from .learning.env import UavEnv, move_set
from .learning.expert import continuous_transitions, joint_transitions, load_or_generate
from .learning.heads import Heads
from .learning.log import settled, time_to_converge
from .learning.loop import Training, greedy_episode, train, train_group
from .model.episode import Episode
from .planning.planner import plan_trajectory
from .slot.pool import SlotPool

__all__ = [
    "SCHEMES",
    "SchemeSpec",
    "RunResult",
    "Trained",
    "make_env",
    "run_scheme",
    "train_scheme",
    "train_schemes",
    "evaluate_scheme",
]


def make_env(spec: SchemeSpec, scenario: Scenario, lcfg: LearningConfig, cache=None) -> UavEnv:
    """The environment a scheme acts in."""
    moves = None
    if spec.motion == "moves":
        moves = move_set(scenario, lcfg.dqn.climb_mps)
    elif spec.motion == "hover":
        moves = np.zeros((1, 3))
    return UavEnv(
        scenario,
        moves=moves,
        fix_order=spec.fix_order,
        reward=spec.reward,
        reward_scale=lcfg.reward_scale,
        time_feature=lcfg.time_feature,
        cache=cache,
        warm_start=lcfg.warm_start,
        continuous=spec.motion == "continuous",
        motion=lcfg.ddpg.motion,
    )


def _seeds(seed: int) -> tuple[np.random.Generator, torch.Generator]:
    """The run's numpy Generator (actions, replay sampling) and torch Generator (initial weights)."""
    ss_np, ss_torch = np.random.SeedSequence(seed).spawn(2)
    gen = torch.Generator()
    gen.manual_seed(int(ss_torch.generate_state(1, dtype=np.uint64)[0] % (2**63)))
    return np.random.default_rng(ss_np), gen


@dataclasses.dataclass
class Trained:
    """A trained agent, reduced to what evaluation needs, and its training record.

    Attributes
    ----------
    scheme : str
    seed : int
    q_state : dict
        The Q-network's state dict (its greedy policy is the scheme's), or with ``policy_kind``
        "actor" the DDPG actor's.
    obs_dim, n_actions : int
        With an actor, ``n_actions`` is the action's dimension.
    heads : tuple of int or None
        The Q-network's action heads (:class:`aisle.learning.heads.Heads` sizes); None with an actor.
    hidden : tuple of int
    log : list of dict
        One line per training episode.
    train_wall_s : float or None
        None when read back from a store without its timing files.
    expert : dict
        The expert data used (path, pairs, key, generation time).
    training_solver_failures : int
    policy_kind : {"q", "actor"}
    """

    scheme: str
    seed: int
    q_state: dict
    obs_dim: int
    n_actions: int
    heads: tuple | None
    hidden: tuple
    log: list
    train_wall_s: float | None
    expert: dict
    training_solver_failures: int
    policy_kind: str = "q"

    def policy(self):
        """The greedy policy: argmax of the Q-network, or the DDPG actor's output."""
        if self.policy_kind == "actor":
            return GreedyActor.from_state(self.obs_dim, self.n_actions, self.hidden, self.q_state)
        return GreedyQ.from_state(
            self.obs_dim, self.n_actions, self.hidden, self.q_state, None if self.heads is None else Heads(self.heads)
        )


@dataclasses.dataclass
class _Prepared:
    """A training made ready: its env, agent and Generator, and what :class:`Trained` records."""

    name: str
    seed: int
    env: UavEnv
    agent: object
    rng: np.random.Generator
    expert_info: dict
    obs_dim: int
    n_actions: int
    heads: Heads | None = None


def _prepare(name, scenario, lcfg, seed, expert=None, progress=False, cache=None) -> _Prepared:
    """The training environment, the agent (its weights from the run's seed, its replay from the
    expert data) and the run's Generator."""
    spec = SCHEMES[name]
    if not spec.trained:
        raise ValueError(f"scheme {name!r} does not train")
    rng, torch_gen = _seeds(seed)
    train_sc = lcfg.train_scenario(scenario)
    if expert is None:
        expert, path = load_or_generate(
            lcfg.expert_dir,
            train_sc,
            lcfg.expert_seed,
            lcfg.expert_pairs,
            lcfg.workers,
            progress,
            warm_start=lcfg.warm_start,
        )
    else:
        expert, path = expert.prefix(lcfg.expert_pairs), expert.meta.get("path")
    expert_info = {
        "path": None if path is None else str(path),
        "pairs": len(expert),
        "key": expert.meta.get("key"),
        "generation_wall_s": expert.meta.get("wall_s"),
    }
    train_env = make_env(spec, train_sc, lcfg, cache=cache)
    obs_dim = train_env.observation_space.shape[0]
    if spec.policy == "ddpg":
        n_actions = int(train_env.action_space.shape[0])
        agent = DDPG(
            obs_dim,
            n_actions,
            continuous_transitions(expert, train_env),
            lcfg.gamma,
            lcfg.batch,
            lcfg.ddpg,
            capacity=len(expert) + lcfg.episodes * train_sc.slots,
            generator=torch_gen,
        )
        return _Prepared(name, seed, train_env, agent, rng, expert_info, obs_dim, n_actions)
    n_actions = int(train_env.action_space.n)
    heads = train_env.action_heads(lcfg.factored_heads(train_sc))
    if spec.policy == "iq":
        iq = lcfg.iq
        agent = IQLearn(
            obs_dim,
            n_actions,
            expert.transitions(train_sc, lcfg.time_feature),
            lcfg.gamma,
            lcfg.batch,
            lcfg.hidden,
            iq,
            online_capacity=iq.online_capacity or len(expert),
            learn_start=len(expert) if iq.learn_start is None else iq.learn_start,
            generator=torch_gen,
            initial_obs=train_env.reset()[0],  # the training start: eq. (18)'s initial state
            heads=heads,
        )
    else:
        agent = DQN(
            obs_dim,
            n_actions,
            joint_transitions(expert, train_env),
            lcfg.gamma,
            lcfg.batch,
            lcfg.hidden,
            lcfg.dqn,
            capacity=len(expert) + lcfg.episodes * train_sc.slots,
            double=spec.policy == "double_dqn",
            total_steps=lcfg.episodes * train_sc.slots,
            generator=torch_gen,
            heads=heads,
        )
    return _Prepared(name, seed, train_env, agent, rng, expert_info, obs_dim, n_actions, heads)


def _until(lcfg: LearningConfig):
    """The stopping rule past ``learning.episodes`` (None: exactly that many): the greedy
    evaluations settle."""
    if lcfg.settle_window is None:
        return None
    return lambda log: settled(log, lcfg.settle_window, lcfg.settle_tol, "greedy_ee")


def _evaluate_every(lcfg: LearningConfig) -> int | None:
    """Episodes between greedy evaluations: ``settle_every`` when settling, else none."""
    return None if lcfg.settle_window is None else lcfg.settle_every


def _trained(prep: _Prepared, lcfg: LearningConfig, log: list) -> Trained:
    actor = isinstance(prep.agent, DDPG)
    net = prep.agent.actor if actor else prep.agent.q
    return Trained(
        scheme=prep.name,
        seed=prep.seed,
        q_state={k: v.clone() for k, v in net.state_dict().items()},
        obs_dim=prep.obs_dim,
        n_actions=prep.n_actions,
        heads=None if prep.heads is None else prep.heads.sizes,
        hidden=tuple(lcfg.ddpg.hidden if actor else lcfg.hidden),
        policy_kind="actor" if actor else "q",
        log=log,
        train_wall_s=float(log[-1]["wall_s"]) if log else 0.0,
        expert=prep.expert_info,
        training_solver_failures=int(sum(row["solver_failures"] for row in log)),
    )


def train_scheme(
    name: str,
    scenario: Scenario,
    lcfg: LearningConfig,
    seed: int = 0,
    *,
    expert=None,
    out_dir: str | Path | None = None,
    resume: bool = False,
    run_key: str | None = None,
    progress: bool = False,
    on_episode=None,
    cache=None,
) -> Trained:
    """Train a learning scheme (``learning.episodes`` episodes from the training start).

    Parameters
    ----------
    name : str
        A trained scheme of :data:`SCHEMES` (aisle, fsd, tdq, tdq_ddpg, tps).
    scenario : Scenario
        The run's scenario; training uses ``lcfg.train_scenario(scenario)``.
    expert : ExpertData, optional
        The expert transitions to use (default: read or made in ``learning.expert_dir``).
    out_dir, resume, run_key, progress, on_episode :
        As for :func:`run_scheme`.
    cache : OrderedDict, optional
        A slot memo to share with the evaluation env.

    Returns
    -------
    Trained
    """
    prep = _prepare(name, scenario, lcfg, seed, expert, progress, cache)
    out = None if out_dir is None else Path(out_dir)
    log = train(
        prep.env,
        prep.agent,
        lcfg.episodes,
        prep.rng,
        checkpoint=None if out is None else out / "checkpoint.pt",
        checkpoint_every=lcfg.checkpoint_every,
        resume=resume,
        run_key=run_key,
        log_path=None if out is None else out / "training.csv",
        progress=progress,
        on_episode=on_episode,
        until=_until(lcfg),
        max_episodes=lcfg.max_episodes,
        evaluate_every=_evaluate_every(lcfg),
    )
    return _trained(prep, lcfg, log)


def train_schemes(tasks: list) -> list[Trained]:
    """Train several learning schemes in lock step (:func:`aisle.learning.loop.train_group`):
    each task ``(name, scenario, lcfg, seed, expert)`` gets the numbers :func:`train_scheme` gives
    it alone; the agents of one kind and shape update as one batch.

    Returns
    -------
    list of Trained
        In the tasks' order.
    """
    preps = [_prepare(name, scenario, lcfg, seed, expert) for name, scenario, lcfg, seed, expert in tasks]
    lcfgs = [task[2] for task in tasks]
    logs = train_group(
        [
            Training(
                p.env,
                p.agent,
                lc.episodes,
                p.rng,
                until=_until(lc),
                max_episodes=lc.max_episodes,
                evaluate_every=_evaluate_every(lc),
            )
            for p, lc in zip(preps, lcfgs, strict=True)
        ]
    )
    return [_trained(p, lc, log) for p, lc, log in zip(preps, lcfgs, logs, strict=True)]


def evaluate_scheme(
    name: str,
    scenario: Scenario,
    lcfg: LearningConfig,
    seed: int = 0,
    *,
    trained: Trained | None = None,
    planning: PlanningConfig | None = None,
    progress: bool = False,
    cache=None,
) -> tuple[Episode, float, dict]:
    """One evaluation episode of ``scenario.slots`` slots from ``scenario.start_xyz``.

    Trained schemes act greedily with ``trained``'s policy (the argmax of its Q-network, or the
    DDPG actor's output); the others by their rule (the
    traversal, a uniform random association from the run's seed, hover, the circle, or the plan).

    Returns
    -------
    episode : Episode
    eval_wall_s : float
    planning : dict
        For ``planned``: its starts and solves (empty otherwise).
    """
    spec = SCHEMES[name]
    rng, _ = _seeds(seed)
    eval_env = make_env(spec, scenario, lcfg, cache=cache)
    plan_info = {}
    t0 = time.perf_counter()
    if spec.trained:
        if trained is None:
            raise ValueError(f"scheme {name!r} needs a trained agent to evaluate")
        greedy_episode(eval_env, trained.policy())
    else:
        pool = None
        if spec.policy == "traversal" and spec.motion == "p2" and lcfg.workers > 1 and not lcfg.warm_start:
            # the paper's cold traversal on all workers (warm slots are too cheap to gain from it)
            pool = eval_env.pool = SlotPool(scenario, lcfg.workers)
        try:
            from tqdm.auto import tqdm

            eval_env.reset()
            circle = CirclePlan(eval_env) if spec.policy == "circle" else None
            for _ in tqdm(range(scenario.slots), desc="evaluate", unit="slot", disable=not progress, leave=False):
                if spec.policy in ("traversal", "plan"):  # the plan starts from the greedy run
                    action = eval_env.expert_action()
                elif circle is not None:
                    action = circle.action(eval_env)
                else:
                    action = int(rng.integers(eval_env.action_space.n))
                eval_env.step(action)
        finally:
            if pool is not None:
                pool.close()
    episode = Episode.from_records(scenario.start_xyz, eval_env.records)
    if spec.policy == "plan":
        plan, info = plan_trajectory(scenario, episode, planning or PlanningConfig(), progress=progress)
        plan.solver_failures += episode.solver_failures
        episode = plan
        plan_info = {
            "starts": info["starts"],
            "best_start": info["best_start"],
            "subproblem_solves": info["stats"].solves,
            "wall_s": info["wall_s"],
        }
    return episode, time.perf_counter() - t0, plan_info


@dataclasses.dataclass
class RunResult:
    """What :func:`run_scheme` returns: the evaluation episode, and the training behind it.

    Attributes
    ----------
    scheme : str
    seed : int
    episode : Episode
        The evaluation episode.
    trained : Trained or None
        The trained agent and its training record (None for untrained schemes).
    eval_wall_s : float
        Wall time of the evaluation episode (s).
    planning : dict
        For ``planned``: each start's total EE before and after its first round, the best start,
        the subproblem solves, the planning wall time.
    """

    scheme: str
    seed: int
    episode: Episode
    trained: Trained | None
    eval_wall_s: float
    planning: dict = dataclasses.field(default_factory=dict)

    @property
    def log(self) -> list:
        """Training log, one dict per episode (empty for untrained schemes)."""
        return self.trained.log if self.trained else []

    @property
    def train_wall_s(self) -> float:
        return self.trained.train_wall_s if self.trained else 0.0

    @property
    def converge_episode(self) -> int | None:
        return time_to_converge(self.log)[0]

    @property
    def converge_wall_s(self) -> float | None:
        return time_to_converge(self.log)[1]

    @property
    def expert(self) -> dict:
        return self.trained.expert if self.trained else {}

    @property
    def training_solver_failures(self) -> int:
        return self.trained.training_solver_failures if self.trained else 0


def run_scheme(
    name: str,
    scenario: Scenario,
    lcfg: LearningConfig,
    seed: int = 0,
    *,
    out_dir: str | Path | None = None,
    resume: bool = False,
    run_key: str | None = None,
    progress: bool = False,
    on_episode=None,
    planning: PlanningConfig | None = None,
) -> RunResult:
    """Run one scheme: train it if it learns (:func:`train_scheme`), then one evaluation episode
    from the start (:func:`evaluate_scheme`).

    Parameters
    ----------
    name : str
        A key of :data:`SCHEMES`.
    scenario : Scenario
        The evaluation scenario (its ``slots`` and ``start_xyz``).
    lcfg : LearningConfig
    seed : int
        Seeds every random choice of the run (the expert data have their own ``expert_seed``).
    out_dir : path, optional
        Where training writes ``training.csv`` and ``checkpoint.pt``.
    resume : bool
        Continue training from ``out_dir/checkpoint.pt``.
    run_key : str, optional
        Identifies the run in its checkpoints.
    progress : bool
        tqdm bars for expert generation and training.
    on_episode : callable, optional
        Passed to :func:`aisle.learning.loop.train`.
    planning : PlanningConfig, optional
        The ``planned`` scheme's settings (default: PlanningConfig()).

    Returns
    -------
    RunResult
    """
    spec = SCHEMES[name]
    cache = collections.OrderedDict()  # training's slot memo serves the evaluation too
    trained = None
    if spec.trained:
        trained = train_scheme(
            name,
            scenario,
            lcfg,
            seed,
            out_dir=out_dir,
            resume=resume,
            run_key=run_key,
            progress=progress,
            on_episode=on_episode,
            cache=cache,
        )
    episode, eval_wall, plan_info = evaluate_scheme(
        name, scenario, lcfg, seed, trained=trained, planning=planning, progress=progress, cache=cache
    )
    return RunResult(
        scheme=name, seed=seed, episode=episode, trained=trained, eval_wall_s=eval_wall, planning=plan_info
    )
