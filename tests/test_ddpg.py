"""DDPG (aisle/learning/ddpg.py) and the continuous actions of ``tdq_ddpg`` (aisle/learning/env.py):
the update against a hand computation, a one-step task with a known optimum, determinism, and the
action's decoding against C3-C6 and a brute-force association."""

from __future__ import annotations

import copy
import itertools

import gymnasium as gym
import numpy as np
import pytest
import torch

from aisle.config import DDPGConfig
from aisle.learning.ddpg import DDPG, GreedyActor
from aisle.learning.env import UavEnv
from aisle.learning.expert import ExpertData, continuous_transitions, generate
from aisle.learning.references import _seeded

CFG = DDPGConfig(
    lr_actor=1e-3, lr_critic=1e-3, tau=0.05, noise_std=0.2, learn_start=0, policy_frequency=1, hidden=(16,)
)


def _empty(obs_dim, act_dim):
    return {
        "obs": np.zeros((0, obs_dim), np.float32),
        "action": np.zeros((0, act_dim), np.float32),
        "reward": np.zeros(0, np.float32),
        "next_obs": np.zeros((0, obs_dim), np.float32),
        "done": np.zeros(0, np.float32),
    }


def _filled(seed=0, n=64, cfg=CFG):
    rng, gen = _seeded(seed)
    agent = DDPG(2, 1, _empty(2, 1), 0.9, 16, cfg, 1000, gen)
    data = np.random.default_rng(99)
    for _ in range(n):
        o = data.uniform(-1, 1, 2)
        agent.observe(o, data.uniform(-1, 1, 1), data.normal(), data.uniform(-1, 1, 2), float(data.random() < 0.2))
    return agent, rng


def test_one_update_is_the_hand_computed_ddpg_step():
    """Oracle: the critic's loss is the mean squared error to r + gamma (1 - d) Q'(s', mu'(s'))
    and its step Adam's first, lr g / (|g| + eps); the actor's the same against the gradient of
    -Q(s, mu(s)) under the updated critic; both targets move by tau."""
    agent, rng = _filled()
    before = copy.deepcopy(agent)
    idx = agent.replay.indices(copy.deepcopy(rng), agent.batch)
    b = {f: torch.from_numpy(getattr(agent.replay, f)[idx]) for f in agent.replay.fields}
    with torch.no_grad():
        y = b["reward"] + 0.9 * (1 - b["done"]) * before.critic_target(
            b["next_obs"], before.actor_target(b["next_obs"])
        )
    critic = copy.deepcopy(before.critic)
    loss = ((critic(b["obs"], b["action"]) - y) ** 2).mean()
    loss.backward()
    res = agent.update(rng)
    assert res["loss"] == pytest.approx(float(loss.detach()), rel=1e-6)
    for p0, p, g in zip(before.critic.parameters(), agent.critic.parameters(), critic.parameters(), strict=True):
        step = -CFG.lr_critic * g.grad / (g.grad.abs() + 1e-8)  # Adam's first step (m = g, v = g^2)
        assert torch.allclose(p - p0, step, atol=1e-7)
    for net, tgt, tgt0 in (
        (agent.critic, agent.critic_target, before.critic_target),
        (agent.actor, agent.actor_target, before.actor_target),
    ):
        for p, tp, tp0 in zip(net.parameters(), tgt.parameters(), tgt0.parameters(), strict=True):
            assert torch.allclose(tp, (1 - CFG.tau) * tp0 + CFG.tau * p, atol=1e-7)
    # the actor's step: Adam's first, against the gradient of -Q(s, mu(s)) under the updated critic
    actor = copy.deepcopy(before.actor)
    (-agent.critic(b["obs"], actor(b["obs"])).mean()).backward()
    for p0, p, g in zip(before.actor.parameters(), agent.actor.parameters(), actor.parameters(), strict=True):
        step = -CFG.lr_actor * g.grad / (g.grad.abs() + 1e-8)
        assert torch.allclose(p - p0, step, atol=1e-7)
    assert res["actor_loss"] is not None


def test_the_actor_updates_every_policy_frequency_updates():
    cfg = DDPGConfig(**{**CFG.__dict__, "policy_frequency": 3})
    agent, rng = _filled(cfg=cfg)
    states = []
    for _ in range(4):
        states.append([p.clone() for p in agent.actor.parameters()])
        agent.update(rng)
    moved = [not all(torch.equal(a, b) for a, b in zip(s0, s1, strict=True)) for s0, s1 in itertools.pairwise(states)]
    assert moved == [True, False, False]  # updates 0 and 3 move it; 1 and 2 do not


class _Target(gym.Env):
    """One step, reward -(a - 0.6)^2: the optimal action is 0.6 whatever the state."""

    observation_space = gym.spaces.Box(-1.0, 1.0, (1,), np.float32)
    action_space = gym.spaces.Box(-1.0, 1.0, (1,), np.float32)

    def reset(self, *, seed=None, options=None):
        return np.zeros(1, np.float32), {}

    def step(self, action):
        return np.zeros(1, np.float32), -float((action[0] - 0.6) ** 2), True, False, {}


def test_ddpg_finds_the_optimum_of_a_one_step_task():
    rng, gen = _seeded(0)
    cfg = DDPGConfig(
        lr_actor=3e-3, lr_critic=3e-3, tau=0.05, noise_std=0.3, learn_start=100, policy_frequency=1, hidden=(32,)
    )
    agent = DDPG(1, 1, _empty(1, 1), 0.0, 32, cfg, 5000, gen)
    env = _Target()
    for _ in range(1500):
        obs, _ = env.reset()
        a = agent.act(obs, rng)
        nxt, r, term, _, _ = env.step(a)
        agent.observe(obs, a, r, nxt, float(term))
        if agent.ready():
            agent.update(rng)
    assert agent.greedy(np.zeros(1))[0] == pytest.approx(0.6, abs=0.05)


def test_same_seed_same_weights_other_seed_other_weights():
    def trained(seed):
        agent, rng = _filled(seed)
        for _ in range(20):
            agent.update(rng)
        return torch.cat([p.flatten() for p in agent.actor.parameters()])

    assert torch.equal(trained(0), trained(0))
    assert not torch.equal(trained(0), trained(1))


def test_a_checkpoint_resumes_to_the_same_bits():
    a, rng = _filled()
    for _ in range(5):
        a.update(rng)
    state, rng_state = a.state_dict(), copy.deepcopy(rng.bit_generator.state)
    for _ in range(5):
        a.update(rng)
    b, rng_b = _filled(seed=3)
    b.load_state_dict(state)
    rng_b.bit_generator.state = rng_state
    for _ in range(5):
        b.update(rng_b)
    for p, q in zip(a.actor.parameters(), b.actor.parameters(), strict=True):
        assert torch.equal(p, q)
    greedy = GreedyActor.from_state(2, 1, CFG.hidden, a.actor.state_dict())
    assert np.array_equal(greedy.greedy(np.array([0.3, -0.2])), a.greedy(np.array([0.3, -0.2])))


# ---------------------------------------------------------------------- the continuous env


@pytest.fixture(scope="module", params=["cartesian", "polar"])
def env(scenario, request):
    return UavEnv(scenario.replace(slots=6), continuous=True, motion=request.param)


def test_a_cartesian_step_is_the_action_times_the_step_shrunk_into_the_ball(scenario):
    """Oracle by hand: inside the unit ball the step is tau V_max a; outside, the point of length
    tau V_max in a's direction (away from the area's edges, so no clip)."""
    e = UavEnv(scenario, continuous=True, motion="cartesian")
    step = scenario.max_step_m
    uav = np.array([250.0, 250.0, 100.0])
    a = np.zeros(e.action_space.shape[0])
    a[:3] = [0.3, -0.4, 0.0]  # length 0.5
    assert np.allclose(e.continuous_target(a, uav) - uav, [0.3 * step, -0.4 * step, 0.0])
    a[:3] = [1.0, 1.0, -1.0]  # a corner: length sqrt(3)
    assert np.allclose(e.continuous_target(a, uav) - uav, step * np.array([1.0, 1.0, -1.0]) / np.sqrt(3))


def test_polar_west_lies_at_both_ends_of_the_heading_and_cartesian_west_at_one(scenario):
    """Why the Cartesian motion (docs/model.md, TDQ-DDPG): with heading pi a0, a0 = -1 and +1 fly
    the same way (west), so the actor's two saturated ends coincide; in Cartesian, they are west
    and east."""
    uav = np.array([250.0, 250.0, 100.0])
    ends = {}
    for motion in ("polar", "cartesian"):
        e = UavEnv(scenario, continuous=True, motion=motion)
        a = np.zeros(e.action_space.shape[0])
        a[1], a[2] = 1.0, 0.0  # polar: full speed, level; cartesian: north at full step
        a[0] = -1.0
        west = e.continuous_target(a, uav)
        a[0] = 1.0
        ends[motion] = (west, e.continuous_target(a, uav))
    assert np.allclose(*ends["polar"]) and ends["polar"][0][0] < uav[0]
    assert ends["cartesian"][0][0] < uav[0] < ends["cartesian"][1][0]


def test_an_unknown_motion_is_refused(scenario):
    with pytest.raises(ValueError, match="motion"):
        UavEnv(scenario, continuous=True, motion="spherical")


def test_random_actions_keep_c4_to_c6(env):
    s = env.scenario
    rng = np.random.default_rng(0)
    for _ in range(500):
        uav = rng.uniform([0, 0, s.z_min_m], [*s.area_m, s.z_max_m])
        a = rng.uniform(-1, 1, env.action_space.shape[0])
        p = env.continuous_target(a, uav)
        assert np.linalg.norm(p - uav) <= s.max_step_m * (1 + 1e-12)
        assert 0 <= p[0] <= s.area_m[0] and 0 <= p[1] <= s.area_m[1] and s.z_min_m <= p[2] <= s.z_max_m


def test_encoding_a_step_and_decoding_it_give_the_step_and_association(env):
    s = env.scenario
    rng = np.random.default_rng(1)
    uav = np.array([250.0, 250.0, 100.0])
    for _ in range(200):
        dz = rng.uniform(-1, 1) * s.max_step_m
        rho = rng.uniform(0, np.sqrt(s.max_step_m**2 - dz**2))
        th = rng.uniform(-np.pi, np.pi)
        d = np.array([rho * np.cos(th), rho * np.sin(th), dz])
        k = int(rng.integers(len(env.assocs)))
        a = env.encode_continuous(k, d)
        assert np.all(np.abs(a) <= 1)
        assert np.allclose(env.continuous_target(a, uav), uav + d, atol=1e-4)
        assert env.continuous_association(a) == k


def test_the_association_is_each_users_highest_scoring_irs(scenario):
    """Oracle: every S^N association by hand, the best total score; C3 never binds here (params
    need rows >= N), so it is also each user's argmax."""
    e = UavEnv(scenario, continuous=True)
    n, s_ = scenario.n_users, scenario.n_irs
    rng = np.random.default_rng(2)
    for _ in range(100):
        a = rng.uniform(-1, 1, e.action_space.shape[0])
        scores = a[3:].reshape(n, s_)
        best = max(itertools.product(range(s_), repeat=n), key=lambda c: sum(scores[i, c[i]] for i in range(n)))
        assert tuple(e.assocs[e.continuous_association(a)]) == best == tuple(np.argmax(scores, axis=1))


def test_expert_transitions_follow_the_expert_and_the_env(env):
    s = env.scenario
    expert = ExpertData.concatenate(generate(s, 0, range(2)), {})
    tr = continuous_transitions(expert, env)
    assert tr["action"].shape == (12, 3 + s.n_users * s.n_irs)
    for k in range(12):
        assert env.continuous_association(tr["action"][k]) == int(expert.action[k])
        env.set_state(expert.pos[k], None, int(expert.t[k]))
        _, reward, _, _, info = env.step(tr["action"][k])
        assert reward == pytest.approx(float(tr["reward"][k]), rel=1e-6)
        assert np.allclose(info["record"].position, expert.next_pos[k], atol=1e-3)
        assert reward == pytest.approx(float(expert.reward_ee[k]) * env.reward_factor, rel=1e-3)


def test_a_bad_action_names_itself(env):
    env.reset()
    with pytest.raises(ValueError, match="action"):
        env.step(np.full(env.action_space.shape[0], 2.0))
