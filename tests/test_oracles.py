"""Checks with their own oracle where a planted bug went unseen: the training log against slots run
directly, exploration against its schedule, replay sampling, the run-store keys, the planner's
guard against a step that lowers the total EE."""

from __future__ import annotations

import cvxpy as cp
import numpy as np
import pytest
import torch

import aisle.solvers.compiled as solvers
from aisle.config import DQNConfig
from aisle.experiments.points import figure_points, keys, load, resolve
from aisle.learning.agents import DQN
from aisle.learning.env import UavEnv
from aisle.learning.loop import train
from aisle.learning.replay import ReplayBuffer
from aisle.planning.planner import circle_start, initial_allocation, position_step
from aisle.slot.run import run_fixed_slot
from aisle.solvers.compiled import SolveStats

from .conftest import PARAMS


class _Fixed:
    """An agent that always takes action 0 and never learns."""

    updates = 0

    def act(self, obs, rng):
        return 0

    def observe(self, *transition):
        pass

    def ready(self):
        return False


def test_the_training_log_reports_the_episodes_ee_not_its_reward(scenario):
    """Oracle: run_fixed_slot called directly. A hover episode with a fixed action repeats one slot T
    times: the log's total EE is T x that slot's EE, its total reward reward_scale x that."""
    sc = scenario.replace(slots=5)
    env = UavEnv(sc, moves=np.zeros((1, 3)), reward_scale=2.5)
    log = train(env, _Fixed(), 1, np.random.default_rng(0))
    slot = run_fixed_slot(sc, sc.start_xyz, sc.start_xyz, env.assocs[0])
    assert log[0]["total_ee"] == pytest.approx(5 * slot.ee, rel=1e-12)
    assert log[0]["total_reward"] == pytest.approx(2.5 * 5 * slot.ee, rel=1e-12)


def _dqn(n_actions: int, total_steps: int, eps_end: float) -> DQN:
    cfg = DQNConfig(
        lr=1e-3,
        eps_start=1.0,
        eps_end=eps_end,
        eps_fraction=0.5,
        target_update=10,
        learn_start=0,
        grad_clip=10.0,
        climb_mps=0.0,
    )
    seed = {
        "obs": np.zeros((2, 3), np.float32),
        "action": np.array([0, 1]),
        "reward": np.zeros(2, np.float32),
        "next_obs": np.zeros((2, 3), np.float32),
        "done": np.zeros(2, np.float32),
    }
    return DQN(
        3,
        n_actions,
        seed,
        0.9,
        2,
        (8,),
        cfg,
        capacity=10,
        double=False,
        total_steps=total_steps,
        generator=torch.Generator().manual_seed(0),
    )


@pytest.mark.parametrize("steps, eps", [(0, 1.0), (250, 0.525), (900, 0.05)])
def test_exploration_follows_its_schedule(steps, eps):
    """Oracle: the schedule itself. An epsilon-greedy act differs from the greedy action with
    probability eps (1 - 1/|A|): measured over 40,000 draws at the start, halfway down the decay and
    late in training (eps_end), within 4.5 standard errors."""
    agent = _dqn(n_actions=5, total_steps=1000, eps_end=0.05)
    agent.steps = steps
    obs = np.array([0.3, 0.6, 0.2], np.float32)
    greedy = agent.greedy(obs)
    rng = np.random.default_rng(1)
    n = 40_000
    share = np.mean([agent.act(obs, rng) != greedy for _ in range(n)])
    p = eps * (1 - 1 / 5)
    assert abs(share - p) <= 4.5 * np.sqrt(p * (1 - p) / n) + 1e-12


def test_replay_samples_every_row():
    """Oracle: uniform sampling without replacement. Drawing 4 of 50 rows 400 times reaches every
    row (a sampler stuck on a prefix would not), and each row's count is near 400 x 4 / 50."""
    buf = ReplayBuffer(50, 1)
    for k in range(50):
        buf.add(np.array([k], np.float32), k, float(k), np.array([k], np.float32), 0.0)
    rng = np.random.default_rng(3)
    counts = np.zeros(50, int)
    for _ in range(400):
        batch = buf.sample(rng, 4)
        rows = batch["action"].numpy()
        assert len(set(rows.tolist())) == 4  # without replacement
        np.testing.assert_array_equal(batch["obs"].numpy()[:, 0], rows)  # the fields stay together
        counts[rows] += 1
    assert counts.min() > 0
    assert abs(counts.mean() - 32) < 1e-12 and counts.std() < 3 * np.sqrt(32)


@pytest.mark.parametrize(
    "key, value",
    [
        ("learning.episodes", 7),
        ("learning.expert_pairs", 3000),
        ("learning.batch", 16),
        ("learning.reward_scale", 3.0),
        ("learning.iq.lr", 2e-4),
        ("learning.expert_seed", 4),
    ],
)
def test_a_learning_parameter_that_changes_numbers_changes_both_keys(key, value):
    raw = load(PARAMS)
    point = [p for p in figure_points(raw, "paper", "fig7_power") if p.scheme == "aisle" and p.x == 20][0]
    base = keys(resolve(raw, "paper", point), "code")
    section, *rest = key.split(".")
    node = raw[section]
    for part in rest[:-1]:
        node = node[part]
    node[rest[-1]] = value
    changed = keys(resolve(raw, "paper", point), "code")
    assert changed[0] != base[0] and changed[1] != base[1]


def test_the_planner_rejects_and_counts_a_step_that_lowers_the_total(scenario, monkeypatch):
    """Inject a feasible position step that is worse (every slot's position pulled 40 % of the way
    back towards the start's track, C4 and C6 kept): the planner must keep its plan and count the
    rejection. On the test scenarios the guard never fires by itself."""
    sc = scenario.replace(slots=20)
    stats = SolveStats()
    start = initial_allocation(sc, circle_start(sc, 1, 32.0), stats)
    honest = position_step(sc, start, SolveStats(), max_iter=1, tol=0.0)
    assert honest.total_ee > start.total_ee
    real = solvers.call_solver

    def worse(problem, mode):
        status = real(problem, mode)
        if status == cp.OPTIMAL and "L" in problem.values:  # the chained position step
            hover = np.repeat(start.positions[:1], sc.slots, axis=0) / 100.0
            problem.values = {"L": 0.6 * problem.values["L"] + 0.4 * hover}
        return status

    monkeypatch.setattr(solvers, "call_solver", worse)
    stats = SolveStats()
    kept = position_step(sc, start, stats, max_iter=3, tol=0.0)
    assert stats.rejected >= 1 and stats.statuses["no_ascent"] + stats.statuses["c4_roundoff"] == stats.rejected
    np.testing.assert_array_equal(kept.positions, start.positions)
    assert kept.total_ee == start.total_ee
