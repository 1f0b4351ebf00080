"""Factored action heads: the joint Q as a sum of heads, against the full joint table."""

from __future__ import annotations

import copy
import itertools

import numpy as np
import pytest
import torch

from aisle.config.learning import DQNConfig, IQConfig
from aisle.learning.agents import DQN, IQLearn, iq_loss, td_loss
from aisle.learning.env import UavEnv, move_set
from aisle.learning.heads import Heads
from tests.test_learning_core import _captured_gradients, _captured_update

SIZES = (2, 3, 4)


def joint_table(q: torch.Tensor, sizes) -> torch.Tensor:
    """The oracle: Q(s, a) for every joint action, in itertools.product order, by explicit indexing."""
    offsets = np.cumsum((0,) + tuple(sizes[:-1]))
    idx = torch.tensor(
        [[o + d for o, d in zip(offsets, combo, strict=True)] for combo in itertools.product(*map(range, sizes))]
    )
    return q[..., idx].sum(dim=-1)  # (..., prod(sizes))


class JointNet(torch.nn.Module):
    """A factored network seen as a flat one: its joint table (for the flat losses' autograd)."""

    def __init__(self, net, sizes):
        super().__init__()
        self.net, self.sizes = net, sizes

    def forward(self, obs):
        return joint_table(self.net(obs), self.sizes)


def test_digits_are_the_envs_decoding(scenario):
    env = UavEnv(scenario, moves=move_set(scenario, 5.0))
    heads = env.action_heads(True)
    assert heads.sizes == (2, 2, 2, 48) and heads.n_actions == env.action_space.n
    actions = np.arange(env.action_space.n)
    digits = heads.digits(actions)
    for a in (0, 1, 47, 48, 200, 383):
        assoc, move = env.decode(a)
        assert [int(d[a]) for d in digits] == [*assoc.tolist(), move]
    np.testing.assert_array_equal(heads.index(digits), actions)
    assert env.action_heads(False).sizes == (384,)


def test_joint_values_max_and_argmax_are_the_tables():
    heads = Heads(SIZES)
    q = torch.randn(5, heads.n_outputs, generator=torch.Generator().manual_seed(0))
    table = joint_table(q, SIZES)
    a = torch.tensor([0, 7, 13, 23, 19])
    np.testing.assert_allclose(heads.joint(q, a), table[torch.arange(5), a], rtol=1e-6)
    np.testing.assert_allclose(heads.max(q), table.max(dim=1).values, rtol=1e-6)
    np.testing.assert_array_equal(heads.argmax(q), table.argmax(dim=1))
    assert heads.argmax_np(q[2].numpy().astype(np.float64)) == int(table[2].argmax())


def test_scatter_is_the_gradient_of_the_joint_value():
    heads = Heads(SIZES)
    q = torch.randn(6, heads.n_outputs, requires_grad=True, generator=torch.Generator().manual_seed(2))
    a = torch.tensor([1, 5, 9, 11, 22, 0])
    d = torch.linspace(-1, 2, 6)
    (d * joint_table(q, SIZES)[torch.arange(6), a]).sum().backward()
    np.testing.assert_allclose(heads.scatter(d, a), q.grad, rtol=1e-6)


def test_sampling_follows_the_product_policy():
    heads = Heads((2, 3))
    logits = np.array([0.3, -0.2, 1.0, 0.0, -1.0])
    table = joint_table(torch.tensor(logits), (2, 3)).numpy()
    want = np.exp(table - table.max())
    want /= want.sum()
    rng = np.random.default_rng(0)
    draws = np.bincount([heads.sample(logits, rng) for _ in range(20000)], minlength=6) / 20000
    np.testing.assert_allclose(draws, want, atol=0.012)  # ~4 standard errors


def test_one_head_is_the_flat_networks_ops_to_the_bit():
    heads = Heads.flat(7)
    q = torch.randn(3, 5, 7, generator=torch.Generator().manual_seed(3))
    a = torch.randint(0, 7, (3, 5), generator=torch.Generator().manual_seed(4))
    assert torch.equal(heads.joint(q, a), q.gather(2, a[:, :, None]).squeeze(2))
    assert torch.equal(heads.max(q), q.max(dim=2).values)
    assert torch.equal(heads.argmax(q), q.argmax(dim=2))


def _factored_iq(loss, target=False):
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
    heads = Heads((2, 3))
    expert = {
        "obs": np.arange(4, dtype=np.float32)[:, None] / 4,
        "action": np.array([1, 4, 5, 2], np.int64),
        "reward": np.zeros(4, np.float32),
        "next_obs": np.arange(1, 5, dtype=np.float32)[:, None] / 4,
        "done": np.array([0, 0, 0, 1], np.float32),
    }
    agent = IQLearn(
        1,
        6,
        expert,
        0.9,
        8,
        (8, 8),
        iq,
        online_capacity=50,
        learn_start=1,
        generator=torch.Generator().manual_seed(0),
        initial_obs=np.array([0.37], np.float32),
        heads=heads,
    )
    for k in range(6):
        agent.observe(np.array([0.1 * k], np.float32), k, 0.0, np.array([0.1 * k + 0.05], np.float32), float(k == 5))
    return agent


@pytest.mark.parametrize(
    ("loss", "target"), [("value", False), ("value_expert", False), ("initial", False), ("value", True)]
)
def test_factored_iq_learn_is_the_joint_iq_loss(loss, target):
    """Oracle: the flat :func:`iq_loss` on the joint table of the same weights (its soft value the
    logsumexp over all S^N joint actions): the loss the update reports, and autograd's gradients."""
    agent = _factored_iq(loss, target)
    if target:  # a target network unlike the online one, so that V(s') from the wrong one shows
        with torch.no_grad():
            for p in agent.target.parameters():
                p.add_(0.3 * torch.randn(p.shape, generator=torch.Generator().manual_seed(7)))
    net = copy.deepcopy(agent.q)
    tgt = JointNet(copy.deepcopy(agent.target), (2, 3)) if target else None
    rng = np.random.default_rng(3)
    parts = [agent.expert.sample(rng, 4), agent.online.sample(rng, 4)]
    batch = {k: torch.cat([p[k] for p in parts]) for k in parts[0]}
    is_expert = torch.tensor([True] * 4 + [False] * 4)
    want, _ = iq_loss(JointNet(net, (2, 3)), tgt, batch, is_expert, 0.9, 0.1, 0.5, loss, torch.tensor([[0.37]]))
    want.backward()
    grads, info = _captured_update(agent, np.random.default_rng(3))
    assert info["loss"] == pytest.approx(float(want.detach()), rel=1e-5)
    for g, p in zip(grads, net.parameters(), strict=True):
        np.testing.assert_allclose(g.numpy(), p.grad.numpy(), rtol=1e-4, atol=1e-6)


@pytest.mark.parametrize("double", [False, True])
def test_factored_dqn_gradients_are_autograds_of_the_joint_td_loss(double):
    cfg = DQNConfig(
        lr=1e-3,
        eps_start=1.0,
        eps_end=0.05,
        eps_fraction=0.5,
        target_update=1000,
        learn_start=0,
        grad_clip=10.0,
        climb_mps=0.0,
        loss="huber",
        n_step=1,
    )
    seed = {
        "obs": np.arange(8, dtype=np.float32)[:, None] / 8,
        "action": np.array([0, 1, 2, 3, 4, 5, 3, 1], np.int64),
        "reward": np.linspace(0.0, 4.0, 8, dtype=np.float32),
        "next_obs": np.arange(1, 9, dtype=np.float32)[:, None] / 8,
        "done": np.zeros(8, np.float32),
    }
    agent = DQN(
        1,
        6,
        seed,
        0.9,
        8,
        (8,),
        cfg,
        capacity=50,
        double=double,
        total_steps=100,
        generator=torch.Generator().manual_seed(1),
        heads=Heads((3, 2)),
    )
    with torch.no_grad():
        for p in agent.target.parameters():
            p.mul_(-0.5)
    net = copy.deepcopy(agent.q)
    batch = agent.replay.sample(np.random.default_rng(5), 8)
    want = td_loss(JointNet(net, (3, 2)), JointNet(agent.target, (3, 2)), batch, 0.9, double, "huber")
    want.backward()
    got = _captured_gradients(agent, np.random.default_rng(5))
    for g, p in zip(got, net.parameters(), strict=True):
        np.testing.assert_allclose(g.numpy(), p.grad.numpy(), rtol=1e-4, atol=1e-6)
