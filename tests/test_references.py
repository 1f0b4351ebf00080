"""The learners on tasks whose answers are known (aisle/learning/references.py, issue 25): a core
that fails these is not a baseline to blame the UAV task on. The CartPole checks take minutes:
``pytest -m rl_reference`` (``make rl-reference``), not CI."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from aisle.learning.references import CLEANRL_DQN, GRID_DQN, Grid, ddpg_run, dqn_run


def _greedy_path(agent, env) -> tuple[int, bool]:
    obs, _ = env.reset()
    steps, done, term = 0, False, False
    while not done:
        obs, _, term, trunc, _ = env.step(agent.greedy(obs))
        steps += 1
        done = term or trunc
    return steps, term


@pytest.mark.slow
@pytest.mark.parametrize("double", [False, True])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_dqn_and_double_dqn_find_the_grids_shortest_path(double, seed):
    """Oracle: the 6 x 6 grid's optimal policy reaches the goal in 10 steps (a shortest path), and
    its value at the start is gamma^9 (the reward 1 comes with the 10th step)."""
    res = dqn_run(lambda: Grid(6), seed, double, 3000, GRID_DQN)
    steps, reached = _greedy_path(res["agent"], Grid(6))
    assert reached and steps == 10
    q0 = res["agent"].q_values(Grid(6).reset()[0]).max()
    assert q0 == pytest.approx(GRID_DQN.gamma**9, abs=0.1)


@pytest.mark.rl_reference
@pytest.mark.parametrize("double", [False, True], ids=["dqn", "double_dqn"])
def test_dqn_and_double_dqn_reach_the_published_cartpole_return(double):
    """CleanRL's DQN (its dqn.py settings: lr 2.5e-4, batch 128, 120-84, target every 500 steps,
    learning from step 10k, an update every 10 steps, epsilon to 0.05 over 50k steps, squared TD
    error) reaches a return of about 500 on CartPole-v1 within 100k steps (CleanRL's benchmark
    runs; docs/model.md, DQN). Here: a greedy mean of at least 475 over 10 episodes, evaluated every
    10k steps, reached in at least 3 of 5 seeds within 100k steps (the runs forget: the final
    evaluations are lower, docs/model.md)."""
    runs = [
        dqn_run(lambda: gym.make("CartPole-v1"), s, double, 100_000, CLEANRL_DQN, evaluate_every=10_000)
        for s in range(5)
    ]
    best = [max(v for _, v in r["curve"]) for r in runs]
    assert sum(b >= 475 for b in best) >= 3, best
    assert all(len(r["curve"]) == 10 for r in runs) and np.isfinite(best).all()


@pytest.mark.rl_reference
def test_ddpg_reaches_the_zoo_pendulum_return():
    """RL Baselines3 Zoo's DDPG on Pendulum-v1 (its hyperparameters: lr 1e-3, gamma 0.98, batch
    256, a 400-300 network, tau 0.005, Gaussian noise 0.1, 10k random steps first) reports a mean
    return of about -150 at 20k steps (the Zoo's benchmark table). Here: the deterministic actor's
    mean over 10 episodes after 20k steps at least -250 in at least 3 of 5 seeds
    (benchmarks/references_ddpg.json has the curves)."""
    finals = [ddpg_run(lambda: gym.make("Pendulum-v1"), s, 20_000)["mean"] for s in range(5)]
    assert sum(m >= -250 for m in finals) >= 3, finals
    assert np.isfinite(finals).all()
