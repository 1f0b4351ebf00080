"""The shared torch core: update rules against hand computations, agents on MDPs with known answers."""

from __future__ import annotations

import copy

import gymnasium as gym
import numpy as np
import pytest
import torch

from aisle.config.learning import DQNConfig, IQConfig
from aisle.learning import cartpole
from aisle.learning.agents import DQN, IQLearn, epsilon_at, iq_loss, soft_value, td_loss
from aisle.learning.loop import greedy_episode, train, train_offline
from aisle.learning.networks import QNetwork
from aisle.learning.replay import ReplayBuffer


def _net(seed=0, obs_dim=3, n_actions=4):
    return QNetwork(obs_dim, n_actions, (8,), torch.Generator().manual_seed(seed))


def _batch(rng, n=6, obs_dim=3, n_actions=4, done=None):
    return {
        "obs": torch.tensor(rng.uniform(0, 1, (n, obs_dim)), dtype=torch.float32),
        "action": torch.tensor(rng.integers(0, n_actions, n)),
        "reward": torch.tensor(rng.uniform(0, 1, n), dtype=torch.float32),
        "next_obs": torch.tensor(rng.uniform(0, 1, (n, obs_dim)), dtype=torch.float32),
        "done": torch.tensor(rng.integers(0, 2, n) if done is None else done, dtype=torch.float32),
    }


def test_soft_value_is_log_sum_exp_and_tends_to_max():
    q = torch.tensor([[1.0, 2.0, 0.5], [-3.0, -3.0, -3.0]], dtype=torch.float64)
    np.testing.assert_allclose(soft_value(q, 1.0).numpy(), np.log(np.exp(q.numpy()).sum(axis=1)))
    np.testing.assert_allclose(soft_value(q, 0.5).numpy(), 0.5 * np.log(np.exp(q.numpy() / 0.5).sum(axis=1)))
    # -3 three times: alpha log 3 above the max; alpha -> 0 gives the max
    assert float(soft_value(q, 1e-3)[0]) == pytest.approx(2.0, abs=1e-6)
    assert float(soft_value(q, 0.1)[1]) == pytest.approx(-3.0 + 0.1 * np.log(3.0))


@pytest.mark.parametrize("variant", ["value", "value_expert", "initial"])
def test_iq_loss_matches_hand_computation(variant):
    """The loss, written out in numpy from the network's outputs."""
    rng = np.random.default_rng(0)
    net = _net()
    batch = _batch(rng)
    is_expert = torch.tensor([True, True, True, False, False, False])
    gamma, alpha, c = 0.9, 0.3, 0.5
    s0 = torch.tensor([[0.2, -0.4, 0.9]])
    loss, info = iq_loss(net, None, batch, is_expert, gamma, alpha, c, variant, s0)
    with torch.no_grad():
        q = net(batch["obs"]).double().numpy()
        qn = net(batch["next_obs"]).double().numpy()
        q0 = net(s0).double().numpy()
    a, d, e = batch["action"].numpy(), batch["done"].numpy(), is_expert.numpy()
    v = alpha * np.log(np.exp(q / alpha).sum(axis=1))
    vn = alpha * np.log(np.exp(qn / alpha).sum(axis=1))
    y = (1 - d) * gamma * vn
    r = q[np.arange(6), a] - y
    rows = np.ones(6, bool) if variant == "value" else e
    value = (v - y)[rows].mean()
    if variant == "initial":  # eq. (18): (1 - gamma) E[V(s0)]
        value = (1 - gamma) * alpha * np.log(np.exp(q0 / alpha).sum())
    want = -r[e].mean() + value + (r[e] ** 2).mean() / (4 * c)
    assert float(loss.detach()) == pytest.approx(want, rel=1e-5)
    assert info["expert_reward"] == pytest.approx(r[e].mean(), rel=1e-5)


def test_value_expert_reduces_to_regularised_behaviour_cloning():
    """With value_expert the gamma V(s') parts cancel: the loss is
    mean_E[V(s) - Q(s, a)] + mean_E[(Q(s, a) - gamma V(s'))^2] / (4C),
    and V(s) - Q(s, a) = -alpha log softmax(Q/alpha)[a] (research notes, §1)."""
    rng = np.random.default_rng(1)
    net = _net(1)
    batch = _batch(rng, done=np.zeros(6))
    is_expert = torch.ones(6, dtype=torch.bool)
    alpha, gamma, c = 0.05, 0.99, 2.0
    loss, _ = iq_loss(net, None, batch, is_expert, gamma, alpha, c, "value_expert")
    with torch.no_grad():
        q = net(batch["obs"])
        logp = torch.log_softmax(q / alpha, dim=1).gather(1, batch["action"][:, None]).squeeze(1)
        td = q.gather(1, batch["action"][:, None]).squeeze(1) - gamma * soft_value(net(batch["next_obs"]), alpha)
    want = (-alpha * logp).mean() + (td**2).mean() / (4 * c)
    assert float(loss.detach()) == pytest.approx(float(want), rel=1e-5)


def test_iq_loss_target_network_stops_gradient():
    rng = np.random.default_rng(2)
    net, tgt = _net(0), _net(5)
    batch = _batch(rng)
    is_expert = torch.tensor([True] * 3 + [False] * 3)
    loss_t, _ = iq_loss(net, tgt, batch, is_expert, 0.9, 0.2, 0.5)
    loss_t.backward()
    assert all(p.grad is None for p in tgt.parameters())
    loss_o, _ = iq_loss(net, None, batch, is_expert, 0.9, 0.2, 0.5)
    assert float(loss_t.detach()) != pytest.approx(float(loss_o.detach()))  # V(s') really came from the target


def test_td_targets_dqn_and_double_dqn():
    """A hand-built next-state Q table where the online and target argmax differ."""

    class Table(torch.nn.Module):
        def __init__(self, rows):
            super().__init__()
            self.rows = torch.tensor(rows, dtype=torch.float32)
            self.w = torch.nn.Parameter(torch.zeros(1))

        def forward(self, obs):  # obs[:, 0] indexes a row
            return self.rows[obs[:, 0].long()] + 0 * self.w

    online = Table([[0.0, 0.0], [1.0, 5.0]])  # s' = row 1: online argmax is action 1
    target = Table([[0.0, 0.0], [4.0, 2.0]])  # target argmax is action 0
    batch = {
        "obs": torch.tensor([[0.0]]),
        "action": torch.tensor([0]),
        "reward": torch.tensor([1.0]),
        "next_obs": torch.tensor([[1.0]]),
        "done": torch.tensor([0.0]),
    }
    gamma = 0.5
    # DQN: 1 + 0.5 * max(target) = 3; double: 1 + 0.5 * target[argmax online] = 2; Q(s, a) = 0
    assert float(td_loss(online, target, batch, gamma, double=False).detach()) == pytest.approx(3.0 - 0.5)
    assert float(td_loss(online, target, batch, gamma, double=True).detach()) == pytest.approx(2.0 - 0.5)
    batch["done"] = torch.tensor([1.0])  # terminal: target is the reward alone
    assert float(td_loss(online, target, batch, gamma, double=True).detach()) == pytest.approx(0.5 * 1.0**2)


def test_epsilon_schedule():
    assert epsilon_at(0, 100, 1.0, 0.1, 0.5) == 1.0
    assert epsilon_at(25, 100, 1.0, 0.1, 0.5) == pytest.approx(0.55)
    assert epsilon_at(50, 100, 1.0, 0.1, 0.5) == pytest.approx(0.1)
    assert epsilon_at(99, 100, 1.0, 0.1, 0.5) == pytest.approx(0.1)


def test_network_init_follows_its_generator_only():
    a, b, c = _net(3), _net(3), _net(4)
    torch.manual_seed(123)  # the global RNG must not matter
    d = _net(3)
    for pa, pb, pd in zip(a.parameters(), b.parameters(), d.parameters(), strict=False):
        assert torch.equal(pa, pb) and torch.equal(pa, pd)
    assert not all(torch.equal(pa, pc) for pa, pc in zip(a.parameters(), c.parameters(), strict=False))
    fan_in = a.net[0].in_features
    assert float(a.net[0].weight.detach().abs().max()) <= 1 / np.sqrt(fan_in)


def test_replay_ring_and_sampling():
    buf = ReplayBuffer(4, 2)
    for k in range(6):
        buf.add([k, k], k, float(k), [k + 1, k + 1], 0.0)
    assert len(buf) == 4
    assert sorted(buf.action.tolist()) == [2, 3, 4, 5]  # the oldest two were overwritten
    s = buf.sample(np.random.default_rng(0), 10)  # at most len, without replacement
    assert sorted(s["action"].tolist()) == [2, 3, 4, 5]
    np.testing.assert_array_equal(s["next_obs"][:, 0].numpy(), s["action"].numpy() + 1)
    other = ReplayBuffer(4, 2)
    other.load_state_dict(buf.state_dict())
    assert other.head == buf.head and np.array_equal(other.obs, buf.obs)


class Chain(gym.Env):
    """A 5-state chain: action 1 moves right, 0 left; reward 1 only on reaching the right end,
    which ends the episode; 12 steps at most. The best return is 1 (reached in 4 steps)."""

    n = 5

    def __init__(self):
        self.observation_space = gym.spaces.Box(0.0, 1.0, (1,), np.float32)
        self.action_space = gym.spaces.Discrete(2)

    def _obs(self):
        return np.array([self.s / (self.n - 1)], np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.s, self.k = 0, 0
        return self._obs(), {}

    def step(self, a):
        self.s = min(self.s + 1, self.n - 1) if a == 1 else max(self.s - 1, 0)
        self.k += 1
        done = self.s == self.n - 1
        return self._obs(), float(done), done, self.k >= 12 and not done, {}


def _chain_expert():
    obs = np.arange(4, dtype=np.float32)[:, None] / 4
    return {
        "obs": obs,
        "action": np.ones(4, np.int64),
        "reward": np.array([0, 0, 0, 1], np.float32),
        "next_obs": obs + 0.25,
        "done": np.array([0, 0, 0, 1], np.float32),
    }


@pytest.mark.parametrize("double", [False, True])
def test_dqn_solves_the_chain(double):
    cfg = DQNConfig(
        lr=1e-2,
        eps_start=1.0,
        eps_end=0.05,
        eps_fraction=0.5,
        target_update=20,
        learn_start=0,
        grad_clip=10.0,
        climb_mps=0.0,
    )
    agent = DQN(
        1,
        2,
        _chain_expert(),
        0.9,
        16,
        (16,),
        cfg,
        capacity=2000,
        double=double,
        total_steps=60 * 12,
        generator=torch.Generator().manual_seed(0),
    )
    env = Chain()
    train(env, agent, 60, np.random.default_rng(0))
    assert greedy_episode(env, agent) == 1.0
    q = agent.q_values(np.array([[0.0], [0.25], [0.5], [0.75]], np.float32))
    assert np.all(q[:, 1] > q[:, 0])  # right is better everywhere
    assert q[3, 1] == pytest.approx(1.0, abs=0.15)  # one step from the goal: Q = r = 1
    assert q[0, 1] == pytest.approx(0.9**3, abs=0.15)  # four steps: gamma^3


def test_iq_learn_online_imitates_on_the_chain():
    iq = IQConfig(
        loss="value",
        temperature=0.05,
        chi_c=0.5,
        lr=3e-3,
        target=False,
        target_update=4,
        learn_start=8,
        online_capacity=500,
    )
    agent = IQLearn(
        1,
        2,
        _chain_expert(),
        0.9,
        16,
        (16,),
        iq,
        online_capacity=500,
        learn_start=8,
        generator=torch.Generator().manual_seed(0),
    )
    env = Chain()
    train(env, agent, 40, np.random.default_rng(0))
    assert greedy_episode(env, agent) == 1.0


@pytest.mark.slow
def test_iq_learn_offline_reaches_expert_return_on_cartpole():
    """IQ-Learn's published CartPole check (offline, one demonstration, temperature 1e-3,
    chi^2, value_expert, lr 1e-4, 64-64 ELU, 3k updates). One 500-step demonstration of the scripted
    expert, every transition kept: the greedy policy must hold the pole (>= 475) over 10 episodes.
    The repository's subsampling by 20 (25 transitions) is studied across seeds in
    benchmarks/bench_cartpole.py; see docs/benchmarks.md."""
    env = gym.make("CartPole-v1")
    assert cartpole.rollout(env, cartpole.expert_action, 100)[0] == 500.0
    expert = cartpole.demonstration(env, 100)
    agent = IQLearn(
        4,
        2,
        expert,
        0.99,
        32,
        (64, 64),
        cartpole.recipe(),
        online_capacity=1,
        learn_start=0,
        generator=torch.Generator().manual_seed(0),
    )
    train_offline(agent, 3000, np.random.default_rng(0))
    returns = [cartpole.rollout(env, agent.greedy, 1000 + k)[0] for k in range(10)]
    assert np.mean(returns) >= 475


def test_the_loss_variant_is_the_one_configured():
    """`learning.iq.loss` reaches the update: from the same weights and the same batch, `value`
    and `value_expert` take different steps, each equal to iq_loss of its variant."""

    def agent(loss):
        iq = IQConfig(
            loss=loss,
            temperature=0.1,
            chi_c=0.5,
            lr=1e-2,
            target=False,
            target_update=4,
            learn_start=1,
            online_capacity=50,
        )
        a = IQLearn(
            1,
            2,
            _chain_expert(),
            0.9,
            8,
            (8,),
            iq,
            online_capacity=50,
            learn_start=1,
            generator=torch.Generator().manual_seed(0),
        )
        for k in range(6):  # online states the expert never visits
            a.observe(np.array([0.1 * k], np.float32), k % 2, 0.0, np.array([0.1 * k + 0.05], np.float32), 0.0)
        return a

    losses = {}
    for loss in ("value", "value_expert"):
        a = agent(loss)
        losses[loss] = a.update(np.random.default_rng(3))["loss"]
    assert losses["value"] != pytest.approx(losses["value_expert"], rel=1e-3)
    a = agent("value")
    rng = np.random.default_rng(3)
    batch_rng = np.random.default_rng(3)
    parts = [a.expert.sample(batch_rng, 4), a.online.sample(batch_rng, 4)]
    batch = {k: torch.cat([p[k] for p in parts]) for k in parts[0]}
    is_expert = torch.tensor([True] * len(parts[0]["action"]) + [False] * len(parts[1]["action"]))
    want, _ = iq_loss(a.q, None, batch, is_expert, 0.9, 0.1, 0.5, "value")
    # the update computes the same loss with one forward pass over states and next states (float32)
    assert a.update(rng)["loss"] == pytest.approx(float(want.detach()), rel=1e-5)


@pytest.mark.parametrize("fused", [True, False])
@pytest.mark.parametrize("steps", [1, 25])
def test_adam_is_torchs_adam(steps, fused):
    """Oracle: torch.optim.Adam. The same network, the same gradients: the same parameters."""
    from aisle.learning.agents import Adam

    mine, ref = _net(3), _net(3)
    ours, theirs = Adam(mine.parameters(), lr=1e-2), torch.optim.Adam(ref.parameters(), lr=1e-2)
    if fused:
        assert ours._fused is not None  # torch 2.13 runs the one-kernel Adam on the CPU
    else:
        ours._fused = None  # the multi-tensor path
    rng = np.random.default_rng(4)
    for _ in range(steps):
        x = torch.from_numpy(rng.random((5, 3), dtype=np.float32))
        for net, opt in ((mine, ours), (ref, theirs)):
            opt.zero_grad()
            (net(x) ** 2).sum().backward()
            opt.step()
    for p, q in zip(mine.parameters(), ref.parameters(), strict=True):
        np.testing.assert_allclose(p.detach().numpy(), q.detach().numpy(), rtol=1e-5, atol=1e-7)
    assert any(
        not np.allclose(p.detach().numpy(), q.detach().numpy())
        for p, q in zip(mine.parameters(), _net(3).parameters(), strict=True)
    )  # it moved


def _captured_update(agent, rng):
    """The gradients an update hands the optimiser (computed by hand), and what the update returns."""
    seen = {}
    group = agent._solo_group()
    real = group.apply

    def capture(grads, grad_clip=None):
        seen["grads"] = [g[0].clone() for g in grads]  # the group of one's slice
        real(grads, grad_clip)

    group.apply = capture
    info = agent.update(rng)
    return seen["grads"], info


def _captured_gradients(agent, rng):
    """The gradients an update hands the optimiser (computed by hand)."""
    return _captured_update(agent, rng)[0]


@pytest.mark.parametrize(
    "loss, target", [("value", False), ("value_expert", False), ("value", True), ("initial", False), ("initial", True)]
)
def test_iq_learn_gradients_are_autograds_of_iq_loss(loss, target):
    """Oracle: autograd through :func:`iq_loss` on the same batch from the same weights."""
    iq = IQConfig(
        loss=loss,
        temperature=0.1,
        chi_c=0.5,
        lr=1e-2,
        target=target,
        target_update=4,
        learn_start=1,
        online_capacity=50,
    )
    a = IQLearn(
        1,
        2,
        _chain_expert(),
        0.9,
        8,
        (8, 8),
        iq,
        online_capacity=50,
        learn_start=1,
        generator=torch.Generator().manual_seed(0),
        initial_obs=np.array([0.37], np.float32),
    )
    for k in range(6):
        a.observe(np.array([0.1 * k], np.float32), k % 2, 0.0, np.array([0.1 * k + 0.05], np.float32), float(k == 5))
    if target:  # a target network unlike the online one, so that V(s') from the wrong one shows
        with torch.no_grad():
            for p in a.target.parameters():
                p.add_(0.3 * torch.randn(p.shape, generator=torch.Generator().manual_seed(7)))
    net = copy.deepcopy(a.q)
    tgt = copy.deepcopy(a.target) if target else None
    batch_rng = np.random.default_rng(3)
    parts = [a.expert.sample(batch_rng, 4), a.online.sample(batch_rng, 4)]
    batch = {k: torch.cat([p[k] for p in parts]) for k in parts[0]}
    is_expert = torch.tensor([True] * 4 + [False] * 4)
    want, _ = iq_loss(net, tgt, batch, is_expert, 0.9, 0.1, 0.5, loss, torch.tensor([[0.37]]))
    want.backward()
    got = _captured_gradients(a, np.random.default_rng(3))
    for g, p in zip(got, net.parameters(), strict=True):
        np.testing.assert_allclose(g.numpy(), p.grad.numpy(), rtol=1e-4, atol=1e-6)


@pytest.mark.parametrize("n_step", [1, 3])
@pytest.mark.parametrize("loss", ["huber", "mse"])
@pytest.mark.parametrize("double", [False, True])
def test_dqn_gradients_are_autograds_of_td_loss(double, loss, n_step):
    """Oracle: autograd through :func:`td_loss` (Huber or squared error) on the same batch from the
    same weights; rewards spread over [0, 4] so that some TD errors lie beyond Huber's kink; with
    n-step rows, each row's own bootstrap discount."""
    cfg = DQNConfig(
        lr=1e-3,
        eps_start=1.0,
        eps_end=0.05,
        eps_fraction=0.5,
        target_update=1000,
        learn_start=0,
        grad_clip=10.0,
        climb_mps=0.0,
        loss=loss,
        n_step=n_step,
    )
    agent = DQN(
        1,
        2,
        _chain_expert(),
        0.9,
        16,
        (8,),
        cfg,
        capacity=200,
        double=double,
        total_steps=100,
        generator=torch.Generator().manual_seed(1),
    )
    with torch.no_grad():  # a target network unlike the online one
        for p in agent.target.parameters():
            p.mul_(-0.5)
    agent.replay.reward[: len(agent.replay)] = np.linspace(0.0, 4.0, len(agent.replay))
    if n_step > 1:
        agent.replay.discount[: len(agent.replay)] = np.linspace(0.5, 0.95, len(agent.replay))
    net = copy.deepcopy(agent.q)
    batch = agent.replay.sample(np.random.default_rng(5), 16)
    delta = net(batch["obs"]).gather(1, batch["action"][:, None]).squeeze(1) - batch["reward"]
    assert (delta.abs() > 1.5).any() and (delta.abs() < 0.9).any()  # both sides of the kink, roughly
    want = td_loss(net, agent.target, batch, 0.9, double, loss)
    want.backward()
    got = _captured_gradients(agent, np.random.default_rng(5))
    for g, p in zip(got, net.parameters(), strict=True):
        np.testing.assert_allclose(g.numpy(), p.grad.numpy(), rtol=1e-4, atol=1e-6)


@pytest.mark.parametrize("terminal", [False, True])
def test_n_step_rows_are_the_discounted_sums_of_their_rewards(terminal):
    """Oracle: the sums written out. Five steps with rewards 1..5, n = 3, the episode ending at the
    fifth (a time limit: bootstrap from the last state), or terminating at the third (the rows that
    reach it stop there and bootstrap nothing); each row's discount is gamma^(rewards summed)."""
    g = 0.9
    cfg = DQNConfig(
        lr=1e-3,
        eps_start=1.0,
        eps_end=0.05,
        eps_fraction=0.5,
        target_update=10,
        learn_start=0,
        grad_clip=10.0,
        climb_mps=0.0,
        n_step=3,
    )
    agent = DQN(1, 2, _chain_expert(), g, 4, (4,), cfg, 100, False, 10, torch.Generator().manual_seed(0))
    seeded = len(agent.replay)
    assert np.allclose(agent.replay.discount[:seeded], g)  # the expert's rows: one step each
    s = [np.array([float(k)], np.float32) for k in range(6)]
    steps = 3 if terminal else 5
    for k in range(steps):
        done = terminal and k == 2
        agent.observe(s[k], 1, float(k + 1), s[k + 1], float(done))
        if k == steps - 1:
            agent.end_episode()
    rows = [
        (
            agent.replay.obs[i, 0],
            agent.replay.reward[i],
            agent.replay.next_obs[i, 0],
            agent.replay.done[i],
            agent.replay.discount[i],
        )
        for i in range(seeded, len(agent.replay))
    ]
    if terminal:  # rewards 1, 2, 3; the third step terminal
        want = [(0, 1 + g * 2 + g * g * 3, 3, 1, g**3), (1, 2 + g * 3, 3, 1, g**2), (2, 3, 3, 1, g)]
    else:
        want = [
            (0, 1 + g * 2 + g * g * 3, 3, 0, g**3),
            (1, 2 + g * 3 + g * g * 4, 4, 0, g**3),
            (2, 3 + g * 4 + g * g * 5, 5, 0, g**3),
            (3, 4 + g * 5, 5, 0, g**2),
            (4, 5, 5, 0, g),
        ]
    assert len(rows) == len(want) and not agent._window
    for got, exp in zip(rows, want, strict=True):
        assert np.allclose(got, exp, rtol=1e-6), (got, exp)


def test_gradient_clipping_is_torchs():
    from aisle.learning.agents import Adam

    cfg = DQNConfig(
        lr=1e-3,
        eps_start=1.0,
        eps_end=0.05,
        eps_fraction=0.5,
        target_update=1000,
        learn_start=0,
        grad_clip=1e-3,
        climb_mps=0.0,
    )
    agent = DQN(
        1,
        2,
        _chain_expert(),
        0.9,
        16,
        (8,),
        cfg,
        capacity=200,
        double=False,
        total_steps=100,
        generator=torch.Generator().manual_seed(1),
    )
    ref = copy.deepcopy(agent.q)
    grads = [torch.full_like(p, 2.0) for p in ref.parameters()]
    for p, g in zip(ref.parameters(), grads, strict=True):
        p.grad = g.clone()
    torch.nn.utils.clip_grad_norm_(ref.parameters(), 1e-3)
    opt = Adam(ref.parameters(), lr=1e-3)
    opt.step()
    agent._solo_group().apply([g.clone()[None] for g in grads], 1e-3)  # a group of one: (1, ...)
    for p, q in zip(agent.q.parameters(), ref.parameters(), strict=True):
        np.testing.assert_allclose(p.detach().numpy(), q.detach().numpy(), rtol=1e-6)


def test_greedy_episode_takes_the_argmax():
    class Recorder(Chain):
        def step(self, a):
            self.taken.append((self._obs().copy(), a))
            return super().step(a)

    iq = IQConfig(
        loss="value",
        temperature=0.05,
        chi_c=0.5,
        lr=1e-3,
        target=False,
        target_update=4,
        learn_start=1,
        online_capacity=10,
    )
    agent = IQLearn(
        1,
        2,
        _chain_expert(),
        0.9,
        8,
        (8,),
        iq,
        online_capacity=10,
        learn_start=1,
        generator=torch.Generator().manual_seed(1),
    )
    env = Recorder()
    env.taken = []
    greedy_episode(env, agent)
    assert env.taken
    for obs, a in env.taken:
        assert a == int(np.argmax(agent.q_values(obs)))


def test_target_network_copies_every_k_updates():
    cfg = DQNConfig(
        lr=1e-2,
        eps_start=1.0,
        eps_end=0.05,
        eps_fraction=0.5,
        target_update=3,
        learn_start=0,
        grad_clip=10.0,
        climb_mps=0.0,
    )
    agent = DQN(
        1,
        2,
        _chain_expert(),
        0.9,
        4,
        (8,),
        cfg,
        capacity=100,
        double=False,
        total_steps=100,
        generator=torch.Generator().manual_seed(0),
    )
    rng = np.random.default_rng(0)
    same = []
    for _ in range(7):
        agent.update(rng)
        pairs = zip(agent.q.parameters(), agent.target.parameters(), strict=True)
        same.append(all(torch.equal(p, q) for p, q in pairs))
    assert same == [False, False, True, False, False, True, False]


def _agent(kind: str, seed: int):
    """An agent of ``kind`` on the chain (``iq``, ``iq-late``: learns from a later step,
    ``iq-target-initial``, ``dqn-clip``: every gradient clipped, ``ddqn``)."""
    gen = torch.Generator().manual_seed(seed)
    if kind.startswith("iq"):
        target = "target" in kind
        iq = IQConfig(
            loss="initial" if "initial" in kind else "value",
            temperature=0.05,
            chi_c=0.5,
            lr=3e-3,
            target=target,
            target_update=3,
            learn_start=8,
            online_capacity=500,
        )
        start = 20 if kind == "iq-late" else 8
        return IQLearn(1, 2, _chain_expert(), 0.9, 16, (16,), iq, 500, start, gen, np.zeros(1, np.float32))
    cfg = DQNConfig(
        lr=1e-2,
        eps_start=1.0,
        eps_end=0.05,
        eps_fraction=0.5,
        target_update=7,
        learn_start=0,
        grad_clip=1e-3 if kind == "dqn-clip" else 10.0,
        climb_mps=0.0,
    )
    return DQN(1, 2, _chain_expert(), 0.9, 16, (16,), cfg, 2000, kind == "ddqn", 15 * 12, gen)


LOCKSTEP = [  # kind, seed, episodes, stop at 3 settled episodes (each agent its own rule)
    ("iq", 0, 15, False),
    ("iq", 1, 15, False),
    ("iq", 2, 6, True),
    ("iq-late", 3, 15, False),
    ("iq-target-initial", 4, 15, False),
    ("iq-target-initial", 5, 15, False),
    ("dqn-clip", 6, 15, False),
    ("dqn-clip", 7, 15, False),
    ("ddqn", 8, 15, False),
    ("ddqn", 9, 15, False),
]


class LongChain(Chain):
    """The chain without its goal: every episode runs its 12 steps, so trainings stepped together
    keep their update counts equal and batch every update."""

    def step(self, a):
        obs, reward, _, _, info = super().step(a)
        return obs, reward, False, self.k >= 12, info


@pytest.mark.parametrize("shape", [(1, (16,), 2, 7), (4, (64, 64), 8, 65), (3, (5, 9), 3, 2), (5, (9,), 3, 2)])
@pytest.mark.parametrize("k", [1, 2, 3])
def test_a_stack_gives_each_network_the_bits_of_its_own_pass(shape, k):
    """Oracle: each network's own forward and backward (QNetwork.forward_cached, .backward) on
    tensors of its own. The first shape is where a batched matmul (``torch.bmm``, fewer than 400
    multiply-adds) or an ELU over the whole stack (elements that leave a loop's scalar tail) would
    give other bits; the last, where a slice of a plain (k, rows, d) tensor starts off a 64-byte
    boundary (outside MKL's reproducible branch a matmul's bits depend on it)."""
    from aisle.learning.networks import QStack

    obs_dim, hidden, n_actions, rows = shape
    nets = [QNetwork(obs_dim, n_actions, hidden, torch.Generator().manual_seed(10 + i)) for i in range(k)]
    gen = torch.Generator().manual_seed(1)
    x = torch.randn(k, rows, obs_dim, generator=gen) * 2.0
    dq = torch.randn(k, rows, n_actions, generator=gen)
    own = [n.forward_cached(x[i].clone()) for i, n in enumerate(nets)]
    own_grads = [n.backward(inputs, dq[i].clone()) for i, (n, (_, inputs)) in enumerate(zip(nets, own, strict=True))]
    stack = QStack(nets)
    q, inputs = stack.forward_cached(x)
    grads = stack.backward(inputs, dq)
    for i, net in enumerate(nets):
        assert torch.equal(q[i], own[i][0])
        for g, g_own in zip(grads, own_grads[i], strict=True):
            assert torch.equal(g[i], g_own)
        # the network's own parameters are its slice of the stack (what an update writes)
        for t, param in zip(stack.params, net.parameters(), strict=True):
            assert param.data_ptr() == t[i].data_ptr() and torch.equal(param, t[i])


@pytest.mark.parametrize("env", [Chain, LongChain])
def test_trainings_in_lock_step_get_the_bits_each_gets_alone(env, monkeypatch):
    """Stepped together (one batched update for each kind, agents that become ready at other
    steps, one that stops early by its own rule; on the chain, episodes that end at different
    steps), every training ends with the weights, target weights, Adam moments and state and the
    log (but its wall times) it gets trained alone."""
    import aisle.learning.agents as agents_module
    from aisle.learning.log import settled
    from aisle.learning.loop import Training, train_group

    def options(settle):
        if not settle:
            return {}
        return {"until": (lambda log: settled(log, 3, 0.5, "greedy_ee")), "max_episodes": 40, "evaluate_every": 2}

    alone = []
    for kind, seed, episodes, settle in LOCKSTEP:
        agent = _agent(kind, seed)
        log = train(env(), agent, episodes, np.random.default_rng(seed), **options(settle))
        alone.append((agent, log))
    batched = {}  # agents served together -> batched updates
    for cls in (agents_module.IQLearn, agents_module.DQN):
        real = cls._update_group

        def spy(group, rngs, *args, real=real):
            if len(group.agents) > 1:
                who = tuple(id(a) for a in group.agents)
                batched[who] = batched.get(who, 0) + 1
            return real(group, rngs, *args)

        monkeypatch.setattr(cls, "_update_group", staticmethod(spy))
    together = [_agent(kind, seed) for kind, seed, _, _ in LOCKSTEP]
    logs = train_group(
        [
            Training(env(), a, episodes, np.random.default_rng(seed), **options(settle))
            for a, (_, seed, episodes, settle) in zip(together, LOCKSTEP, strict=True)
        ]
    )
    assert len(logs[2]) < 15  # the settling one stopped before the others
    for (ref, ref_log), agent, log in zip(alone, together, logs, strict=True):
        assert [{k: v for k, v in r.items() if k != "wall_s"} for r in log] == [
            {k: v for k, v in r.items() if k != "wall_s"} for r in ref_log
        ]
        assert ref.updates == agent.updates > 0 and ref.opt.t == agent.opt.t
        mine, theirs = ref.state_dict(), agent.state_dict()
        for net in ("q", "target"):
            for x, y in zip((mine[net] or {}).values(), (theirs[net] or {}).values(), strict=True):
                assert torch.equal(x, y)
        for x, y in zip(ref.opt.m + ref.opt.v, agent.opt.m + agent.opt.v, strict=True):
            assert torch.equal(x, y)
    # the batched updates did run, for every kind: each pair of one kind was served together
    served = {}
    for who, n in batched.items():
        for i, a in enumerate(together):
            if id(a) in who:
                served[i] = served.get(i, 0) + n
    pairs = [(0, 1), (4, 5), (6, 7), (8, 9)]  # iq, iq with a target and s0, clipped DQN, double DQN
    if env is LongChain:  # update counts stay equal: all but the first updates batched
        for i, j in pairs:
            assert served[i] >= together[i].updates - 1 and served[j] >= together[j].updates - 1
        assert any(len(who) >= 3 for who in batched)  # the IQ agents 0, 1 and 2 in one group
    else:
        assert all(served.get(i, 0) > 0 for i, _ in [(0, 1), (6, 7), (8, 9)])


@pytest.mark.parametrize("kind", ["iq", "iq-target-initial", "dqn-clip", "ddqn"])
def test_updates_in_changing_groups_get_the_bits_of_updates_alone(kind):
    """Three agents of one kind, updated alone, all together, in pairs, alone again and together
    in another order (each regrouping stacks their tensors anew), get the bits of three agents
    updated alone throughout on the same transitions and Generators."""
    from aisle.learning.agents import update_agents

    schedule = [[[0], [1], [2]], [[0, 1, 2]], [[0, 1], [2]], [[0], [1], [2]], [[2, 0, 1]], [[1], [0, 2]], [[0, 1, 2]]]
    refs, agents = ([_agent(kind, seed) for seed in range(3)] for _ in range(2))
    ref_rngs, rngs = ([np.random.default_rng(50 + i) for i in range(3)] for _ in range(2))
    data = np.random.default_rng(0)
    for round_ in schedule:
        s = data.integers(0, 4, 3) / 4
        for a in refs + agents:  # the same transition into each agent's replay, by index
            i = (refs + agents).index(a) % 3
            a.observe(np.array([s[i]], np.float32), i % 2, 0.5 * i, np.array([s[i] + 0.25], np.float32), 0.0)
        for group in round_:
            want = [refs[i].update(ref_rngs[i])["loss"] for i in group]
            got = update_agents([agents[i] for i in group], [rngs[i] for i in group])
            assert [g["loss"] for g in got] == want
    for ref, agent in zip(refs, agents, strict=True):
        mine, theirs = ref.state_dict(), agent.state_dict()
        for net in ("q", "target"):
            for x, y in zip((mine[net] or {}).values(), (theirs[net] or {}).values(), strict=True):
                assert torch.equal(x, y)
        for x, y in zip(ref.opt.m + ref.opt.v, agent.opt.m + agent.opt.v, strict=True):
            assert torch.equal(x, y)
        assert ref.opt.t == agent.opt.t == len(schedule)
