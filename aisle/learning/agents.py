"""The agents: IQ-Learn (AISLE, FSD), DQN (TDQ) and double DQN (TPS), on one shared core.

Every agent is a :class:`~aisle.learning.networks.QNetwork`, replay buffers
(:class:`~aisle.learning.replay.ReplayBuffer`) and one update rule, written out below top to
bottom. They take any environment with a ``Discrete`` action space and a flat ``Box`` state.

IQ-Learn (Garg et al., NeurIPS 2021; paper eq. 18; docs/model.md, IQ-Learn), discrete soft-Q:

- soft value V(s) = alpha logsumexp(Q(s, .)/alpha), policy softmax(Q/alpha), alpha fixed;
- implicit reward r(s, a) = Q(s, a) - gamma (1 - done) V(s');
- loss = -E_expert[r] + E[V(s) - gamma (1 - done) V(s')] + E_expert[r^2]/(4C), i.e. the negated
  objective with phi(x) = x - x^2/(4C), the value term over the whole mixed batch (``value``,
  the official code's online default) or over its expert half (``value_expert``, its offline
  recipe);
- batches are half expert, half online; V(s') comes from the online network (gradients flow
  through it, as the official code does by default) or, optionally, from a target network.

DQN (Mnih et al. 2015) and double DQN (van Hasselt et al. 2016): Huber TD loss against a target
network copied every ``target_update`` updates; the bootstrap action is the target network's
argmax (DQN) or the online network's (double DQN). The replay starts with the expert's transitions
and grows (docs/model.md, schemes).
"""

from __future__ import annotations

import collections
import copy
import functools
import math
from collections.abc import Mapping

import numpy as np
import torch
import torch.nn.functional as F

from .heads import Heads
from .networks import QNetwork, QStack
from .replay import ReplayBuffer

__all__ = ["soft_value", "iq_loss", "td_loss", "IQLearn", "DQN", "GreedyQ", "epsilon_at", "Adam", "update_agents"]


# ------------------------------------------------------------------------------------------
# update rules
# ------------------------------------------------------------------------------------------
def soft_value(q: torch.Tensor, alpha: float) -> torch.Tensor:
    """V(s) = alpha logsumexp(Q(s, .)/alpha), shape (batch,)."""
    return alpha * torch.logsumexp(q / alpha, dim=1)


def iq_loss(
    q_net: QNetwork,
    target_net: QNetwork | None,
    batch: Mapping[str, torch.Tensor],
    is_expert: torch.Tensor,
    gamma: float,
    alpha: float,
    chi_c: float,
    variant: str = "value",
    initial_obs: torch.Tensor | None = None,
) -> tuple[torch.Tensor, dict]:
    """IQ-Learn's loss for one mixed batch (the negated eq. 18 with the chi^2 phi).

    Parameters
    ----------
    q_net : QNetwork
    target_net : QNetwork or None
        Source of V(s'); None bootstraps from ``q_net`` itself.
    batch : mapping of tensors
        ``obs`` (B, d), ``action`` (B,), ``next_obs`` (B, d), ``done`` (B,).
    is_expert : bool tensor, shape (B,)
    gamma, alpha, chi_c : float
        Discount, temperature, C of phi(x) = x - x^2/(4C).
    variant : {"value", "value_expert", "initial"}
        The value term: mean_rows(V(s) - gamma V(s')) over the whole batch or the expert rows (the
        official code's forms), or (1 - gamma) mean V(s0) over ``initial_obs`` (eq. 18 as printed:
        the initial states' term).
    initial_obs : tensor, shape (k, d), optional
        The initial states (``variant="initial"``).

    Returns
    -------
    loss : scalar tensor
    info : dict of floats
        The three terms and the mean implicit expert reward.
    """
    q = q_net(batch["obs"])
    q_sa = q.gather(1, batch["action"][:, None]).squeeze(1)
    v = soft_value(q, alpha)
    if target_net is None:
        v_next = soft_value(q_net(batch["next_obs"]), alpha)
    else:
        with torch.no_grad():
            v_next = soft_value(target_net(batch["next_obs"]), alpha)
    y = (1.0 - batch["done"]) * gamma * v_next
    reward = q_sa - y  # implicit reward r(s, a)
    expert_term = -reward[is_expert].mean()
    if variant == "initial":
        if initial_obs is None:
            raise ValueError("iq_loss: variant 'initial' needs initial_obs")
        value_term = (1.0 - gamma) * soft_value(q_net(initial_obs), alpha).mean()
    else:
        rows = torch.ones_like(is_expert) if variant == "value" else is_expert
        value_term = (v - y)[rows].mean()
    chi2_term = (reward[is_expert] ** 2).mean() / (4.0 * chi_c)
    loss = expert_term + value_term + chi2_term
    info = {
        "expert_term": expert_term,
        "value_term": value_term,
        "chi2_term": chi2_term,
        "expert_reward": reward[is_expert].mean(),
    }
    return loss, {k: float(v.detach()) for k, v in info.items()}


def td_loss(
    q_net: QNetwork,
    target_net: QNetwork,
    batch: Mapping[str, torch.Tensor],
    gamma: float,
    double: bool,
    kind: str = "huber",
) -> torch.Tensor:
    """The TD loss of DQN (``double=False``) or double DQN (``double=True``): Huber or, with
    ``kind="mse"``, the squared error."""
    q_sa = q_net(batch["obs"]).gather(1, batch["action"][:, None]).squeeze(1)
    with torch.no_grad():
        q_next_target = target_net(batch["next_obs"])
        if double:  # the online network picks the action, the target network values it
            pick = q_net(batch["next_obs"]).argmax(dim=1, keepdim=True)
            q_next = q_next_target.gather(1, pick).squeeze(1)
        else:
            q_next = q_next_target.max(dim=1).values
        discount = batch["discount"] if "discount" in batch else gamma  # gamma^k of an n-step row
        target = batch["reward"] + discount * (1.0 - batch["done"]) * q_next
    return F.mse_loss(q_sa, target) if kind == "mse" else F.smooth_l1_loss(q_sa, target)


def epsilon_at(step: int, total_steps: int, start: float, end: float, fraction: float) -> float:
    """Linear epsilon schedule: ``start`` at step 0, ``end`` from ``fraction * total_steps`` on."""
    horizon = max(1.0, fraction * total_steps)
    return float(start + (end - start) * min(1.0, step / horizon))


@functools.cache
def _fused_adam():
    """torch's one-kernel Adam if this torch runs it on the CPU (2.4 and later), else None: an
    internal op, so it is tried once on a one-element tensor and not used if the call fails."""
    op = getattr(torch, "_fused_adam_", None)
    if op is None:
        return None
    p, g, m, v, step = (torch.zeros(1) for _ in range(5))
    g += 1.0
    try:
        op(
            [p],
            [g],
            [m],
            [v],
            [],
            [step + 1],
            amsgrad=False,
            lr=0.1,
            beta1=0.9,
            beta2=0.999,
            weight_decay=0.0,
            eps=1e-8,
            maximize=False,
        )
    except Exception:  # an older torch, or another signature
        return None
    return op if abs(float(p) + 0.1) < 1e-6 else None  # Adam's first step moves by lr


class Adam:
    """Adam (Kingma and Ba 2015) as ``torch.optim.Adam`` computes it with its defaults (betas 0.9,
    0.999, eps 1e-8, no weight decay): torch's one-kernel Adam (the op ``fused=True`` runs) called
    directly, or the same update in multi-tensor ops where that op is missing, without the
    optimiser framework's per-step bookkeeping, which costs more than the whole update of a 64-64
    network (docs/benchmarks.md). ``tests/test_learning_core.py`` checks it against
    ``torch.optim.Adam``.
    """

    def __init__(self, params, lr: float, betas=(0.9, 0.999), eps: float = 1e-8):
        self.params = [p for p in params]
        self.lr, self.beta1, self.beta2, self.eps = lr, betas[0], betas[1], eps
        self.m = [torch.zeros_like(p) for p in self.params]
        self.v = [torch.zeros_like(p) for p in self.params]
        self.t = 0
        self._fused = _fused_adam()  # an internal op: else the multi-tensor path
        self._steps = torch.zeros(())
        self._step_list = [self._steps] * len(self.params)

    def zero_grad(self) -> None:
        for p in self.params:
            p.grad = None

    @torch.no_grad()
    def step(self) -> None:
        self.t += 1
        _adam_step(self, self.params, [p.grad for p in self.params], self.m, self.v, self.t, self._step_list)

    def state_dict(self) -> dict:
        return {"m": [x.clone() for x in self.m], "v": [x.clone() for x in self.v], "t": self.t}

    def load_state_dict(self, state: dict) -> None:
        for dst, src in zip(self.m + self.v, state["m"] + state["v"], strict=True):
            dst.copy_(src)
        self.t = int(state["t"])


@torch.no_grad()
def _adam_step(opt: Adam, params: list, grads: list, m: list, v: list, t: int, step_list: list) -> None:
    """Adam's step ``t`` with ``opt``'s settings on tensors of any shape (a network's, or K
    networks' stacked: the update is elementwise, so each slice gets the bits of its own step)."""
    if opt._fused is not None:  # torch's one-kernel Adam (what fused=True runs)
        step_list[0].fill_(float(t))
        opt._fused(
            params,
            grads,
            m,
            v,
            [],
            step_list,
            amsgrad=False,
            lr=opt.lr,
            beta1=opt.beta1,
            beta2=opt.beta2,
            weight_decay=0.0,
            eps=opt.eps,
            maximize=False,
        )
        return
    torch._foreach_lerp_(m, grads, 1.0 - opt.beta1)
    torch._foreach_mul_(v, opt.beta2)
    torch._foreach_addcmul_(v, grads, grads, value=1.0 - opt.beta2)
    c1, c2 = 1.0 - opt.beta1**t, 1.0 - opt.beta2**t
    denom = torch._foreach_sqrt(v)
    torch._foreach_div_(denom, math.sqrt(c2))
    torch._foreach_add_(denom, opt.eps)
    torch._foreach_addcdiv_(params, m, denom, value=-opt.lr / c1)


# ------------------------------------------------------------------------------------------
# agents
# ------------------------------------------------------------------------------------------
class _QAgent:
    """What every agent shares: the network, its optimiser, greedy action, state for checkpoints."""

    def __init__(
        self, obs_dim: int, n_actions: int, hidden, lr: float, generator: torch.Generator, heads: Heads | None = None
    ):
        self.obs_dim, self.n_actions = obs_dim, n_actions
        self.heads = Heads.flat(n_actions) if heads is None else heads
        if self.heads.n_actions != n_actions:
            raise ValueError(f"heads: {self.heads} give {self.heads.n_actions} actions, not n_actions = {n_actions}")
        self.q = QNetwork(obs_dim, self.heads.n_outputs, hidden, generator)
        self.target: QNetwork | None = None
        self.opt = Adam(self.q.parameters(), lr=lr)
        self.updates = 0
        self._solo: _Group | None = None  # this agent as a group of one (views of its tensors)
        self._group: _Group | None = None  # the group of several whose stack holds its tensors

    def q_values(self, obs: np.ndarray) -> np.ndarray:
        """The network's outputs at one state (obs_dim,) or a batch (B, obs_dim), float64: Q(s, .)
        of the flat network, the heads' Q_h side by side of a factored one (:mod:`.heads`)."""
        x = np.asarray(obs, np.float32)
        with torch.inference_mode():
            q = self.q(torch.from_numpy(x[None] if x.ndim == 1 else x))
        q = q.numpy().astype(np.float64)
        return q[0] if x.ndim == 1 else q

    def greedy(self, obs: np.ndarray) -> int:
        """The joint argmax (each head's argmax)."""
        return self.heads.argmax_np(self.q_values(obs))

    def _solo_group(self) -> _Group:
        """This agent as a group of one (views of its own tensors, made again after it joins a
        group of several, whose stacked tensors then hold its parameters)."""
        if self._solo is None:
            self._solo = _Group([self])
        return self._solo

    def _sync_target(self, every: int) -> None:
        if self.target is not None and self.updates % every == 0:
            self.target.load_state_dict(self.q.state_dict())

    def state_dict(self) -> dict:
        def own(net):  # copies: in a group a parameter is a view of the stacked tensor
            return {k: v.clone() for k, v in net.state_dict().items()}

        return {
            "q": own(self.q),
            "target": None if self.target is None else own(self.target),
            "opt": self.opt.state_dict(),
            "updates": self.updates,
        }

    def load_state_dict(self, state: dict) -> None:
        self.q.load_state_dict(state["q"])
        if self.target is not None:
            self.target.load_state_dict(state["target"])
        self.opt.load_state_dict(state["opt"])
        self.updates = int(state["updates"])


class _Group:
    """Agents of one kind and shape updated together: their Q-networks (and target networks) as
    :class:`~aisle.learning.networks.QStack`, whose elementwise work runs once for all
    (:func:`update_agents`), and one Adam call steps every agent's own tensors. A group of one is
    views of the agent's own tensors; a group of several makes stacked tensors that then hold the
    agents' values."""

    def __init__(self, agents: list):
        self.agents = list(agents)
        self.q = QStack([a.q for a in agents])
        self.target = None if agents[0].target is None else QStack([a.target for a in agents])
        self.opt = agents[0].opt  # lr, betas, eps: one config (the group's key)
        self._step_list = [torch.zeros(())] * (len(agents) * len(self.opt.params))
        if len(agents) > 1:
            for a in agents:
                a._solo = None  # its tensors moved into the stack
                a._group = self

    def valid(self) -> bool:
        """Whether every agent's tensors are still this group's (no later group took one)."""
        return all(a._group is self for a in self.agents)

    def apply(self, grads: list, grad_clip: float | None = None) -> None:
        """One Adam step of every agent with gradients (K, ...) computed by hand (in
        :attr:`QStack.params` order), each agent's clipped as ``torch.nn.utils.clip_grad_norm_``
        clips them."""
        k = len(self.agents)
        per = [[g[i] for g in grads] for i in range(k)]  # agent i's gradients: views of slice i
        if grad_clip is not None:  # each agent's norm and scaling its own (QStack: bits)
            for g in per:
                total = torch.linalg.vector_norm(torch.stack([torch.linalg.vector_norm(x) for x in g]))
                torch._foreach_mul_(g, torch.clamp(grad_clip / (total + 1e-6), max=1.0))
        t = {a.opt.t for a in self.agents}
        if len(t) != 1:
            raise ValueError(f"a group's agents have made {sorted(t)} updates: they must step together")
        step = t.pop() + 1
        # one Adam call over every agent's own tensors (its slices): each gets its own step's bits
        params = [p for a in self.agents for p in a.opt.params]
        moments_m = [m for a in self.agents for m in a.opt.m]
        moments_v = [v for a in self.agents for v in a.opt.v]
        _adam_step(self.opt, params, [x for g in per for x in g], moments_m, moments_v, step, self._step_list)
        for a in self.agents:
            a.opt.t = step
            a.updates += 1


def update_agents(agents: list, rngs: list) -> list[dict]:
    """One update of every agent (each drawing its batch from its own Generator): the agents of
    one kind, config, shape and update count together as one :class:`_Group`, the rest alone.

    Each agent's numbers are those of its own ``update(rng)`` (``tests/test_learning_core.py``
    checks it): grouping changes only the cost.

    Returns
    -------
    list of dict
        Each agent's ``update`` result, in order.
    """
    if len({id(a) for a in agents}) != len(agents):
        raise ValueError("update_agents: an agent appears twice")
    by_key: dict = {}
    out: list = [None] * len(agents)
    for i, a in enumerate(agents):
        if hasattr(a, "_stack_key"):
            by_key.setdefault(a._stack_key(), []).append(i)
        else:  # any other agent with update(rng)
            out[i] = a.update(rngs[i])
    for idx in by_key.values():
        members = [agents[i] for i in idx]
        group = members[0]._group
        if len(members) == 1:
            group = members[0]._solo_group()
        elif group is None or group.agents != members or not group.valid():
            group = _Group(members)
        for i, res in zip(idx, type(members[0])._update_group(group, [rngs[i] for i in idx]), strict=True):
            out[i] = res
    return out


class IQLearn(_QAgent):
    """Inverse soft-Q learning for discrete actions.

    Parameters
    ----------
    obs_dim, n_actions : int
    expert : mapping of ndarrays
        The expert transitions: ``obs``, ``action``, ``next_obs``, ``done`` (``reward`` is not used).
    gamma : float
    batch : int
        Minibatch size: ``batch // 2`` expert rows and the rest online (all expert when offline).
    hidden : sequence of int
    iq : IQConfig
        ``loss``, ``temperature``, ``chi_c``, ``lr``, ``target``, ``target_update``.
    online_capacity : int
    learn_start : int
        Online transitions before :meth:`ready` turns true.
    generator : torch.Generator
    initial_obs : ndarray, shape (obs_dim,), optional
        The initial state s0, whose soft value is the value term of ``iq.loss="initial"``.
    heads : Heads, optional
        The network's action heads (:mod:`aisle.learning.heads`); default one flat head.
    """

    def __init__(
        self,
        obs_dim: int,
        n_actions: int,
        expert: Mapping[str, np.ndarray],
        gamma: float,
        batch: int,
        hidden,
        iq,
        online_capacity: int,
        learn_start: int,
        generator: torch.Generator,
        initial_obs: np.ndarray | None = None,
        heads: Heads | None = None,
    ):
        super().__init__(obs_dim, n_actions, hidden, iq.lr, generator, heads)
        self.gamma, self.batch, self.cfg = gamma, batch, iq
        if iq.loss == "initial" and initial_obs is None:
            raise ValueError("IQLearn: learning.iq.loss 'initial' needs the initial state (initial_obs)")
        self.s0 = None if initial_obs is None else np.asarray(initial_obs, dtype=np.float32).reshape(1, obs_dim)
        self.alpha = iq.temperature
        self.learn_start = learn_start
        if iq.target:
            self.target = copy.deepcopy(self.q)
        n_exp = len(expert["action"])
        self.expert = ReplayBuffer(n_exp, obs_dim)
        self.expert.extend(expert["obs"], expert["action"], np.zeros(n_exp), expert["next_obs"], expert["done"])
        self.online = ReplayBuffer(online_capacity, obs_dim)

    def act(self, obs: np.ndarray, rng: np.random.Generator) -> int:
        """Sample from the soft policy softmax(Q/alpha) (factored: each head from its own)."""
        return self.heads.sample(self.q_values(obs) / self.alpha, rng)

    def observe(self, obs, action, reward, next_obs, done) -> None:
        self.online.add(obs, action, reward, next_obs, done)

    def ready(self) -> bool:
        return len(self.online) >= max(1, self.learn_start)

    def _sizes(self, offline: bool = False) -> tuple[int, int]:
        """Expert rows and all rows of the next batch."""
        n_exp = self.batch if offline else self.batch // 2
        ne = min(n_exp, len(self.expert))
        return ne, ne + (0 if offline else min(self.batch - n_exp, len(self.online)))

    def _stack_key(self) -> tuple:
        """What agents updated together must share (config, shape, batch, update count)."""
        shape = tuple(tuple(m.weight.shape) for m in self.q._linear)
        return (
            type(self),
            self.cfg,
            self.gamma,
            self.batch,
            shape,
            self.heads,
            self._sizes(),
            self.opt.t,
            self.target is None,
        )

    def update(self, rng: np.random.Generator, offline: bool = False) -> dict:
        """One gradient step on a batch half expert, half online (all expert if ``offline``)."""
        return IQLearn._update_group(self._solo_group(), [rng], offline)[0]

    @staticmethod
    def _update_group(group: _Group, rngs: list, offline: bool = False) -> list[dict]:
        """One update of each of the group's agents, agent k drawing its batch from ``rngs[k]``.

        :func:`iq_loss` on each batch, computed with one forward pass over its states and next
        states together (``tests/test_learning_core.py`` checks the two agree), for all K agents
        with a leading axis (:class:`~aisle.learning.networks.QStack`: which work runs once)."""
        agents = group.agents
        a0 = agents[0]
        n_exp = a0.batch if offline else a0.batch // 2
        rows, nexts, actions, dones = [], [], [], []
        for agent, rng in zip(agents, rngs, strict=True):
            e = agent.expert.indices(rng, n_exp)
            o = agent.online.indices(rng, agent.batch - n_exp) if not offline else np.zeros(0, np.int64)
            ex, on = agent.expert, agent.online
            rows.append(np.concatenate([ex.obs[e], on.obs[o]]))
            nexts.append(np.concatenate([ex.next_obs[e], on.next_obs[o]]))
            actions.append(np.concatenate([ex.action[e], on.action[o]]))
            dones.append(np.concatenate([ex.done[e], on.done[o]]))
        ne, b = len(e), len(e) + len(o)
        obs, nxt = np.stack(rows), np.stack(nexts)  # (K, b, d)
        action, done = torch.from_numpy(np.stack(actions)), torch.from_numpy(np.stack(dones))  # (K, b)
        alpha, gamma, c = a0.alpha, a0.gamma, a0.cfg.chi_c
        initial = a0.cfg.loss == "initial"  # the value term is (1 - gamma) V(s0), eq. (18)
        value_rows = 0 if initial else ne if (offline or a0.cfg.loss == "value_expert") else b
        s0 = [np.stack([agent.s0 for agent in agents])] if initial else []
        # one forward pass over states, next states (and s0), then d loss / d Q written out; rows
        # of q_all: the b states, the b next states, then s0
        if group.target is None:
            q_all, inputs = group.q.forward_cached(torch.from_numpy(np.concatenate([obs, nxt, *s0], axis=1)))
        else:
            q_on, inputs = group.q.forward_cached(torch.from_numpy(np.concatenate([obs, *s0], axis=1)))
            q_all = torch.cat([q_on[:, :b], group.target.forward(torch.from_numpy(nxt)), q_on[:, b:]], dim=1)
        heads = a0.heads
        with torch.no_grad():
            # V = alpha logsumexp(Q / alpha) and its gradient, the soft policy softmax(Q / alpha);
            # factored: V the sum of the heads' and the policy each head's (.heads)
            v_all, probs = None, []
            for o, size in zip(heads.offsets, heads.sizes, strict=True):
                q_h = q_all[:, :, o : o + size]
                top = q_h.amax(dim=2, keepdim=True)
                e = (q_h - top) / alpha
                total = top.new_empty(top.shape)
                log_total = top.new_empty(top.shape)
                for i in range(len(agents)):  # each agent's exp, sum and log its own (QStack: bits)
                    torch.exp(e[i], out=e[i])
                    torch.sum(e[i], dim=1, keepdim=True, out=total[i])
                    torch.log(total[i], out=log_total[i])
                probs.append(e / total)
                v_h = (top + alpha * log_total).squeeze(2)
                v_all = v_h if v_all is None else v_all + v_h
            p = probs[0] if len(probs) == 1 else torch.cat(probs, dim=2)
            v, v_next = v_all[:, :b], v_all[:, b : 2 * b]
            keep = (1.0 - done) * gamma
            y = keep * v_next
            reward = heads.joint(q_all[:, :b], action) - y  # implicit reward r(s, a)
            er = reward[:, :ne]
            # each agent's loss from its own rows, as a precaution: no size from 1 to 69 was found
            # where a row's mean in a (K, n) tensor summed in another order than an (n,) tensor's
            value = (1.0 - gamma) * v_all[:, 2 * b] if initial else None
            vy, er2 = v - y, er * er
            loss = [
                -er[i].mean() + (value[i] if initial else vy[i, :value_rows].mean()) + er2[i].mean() / (4.0 * c)
                for i in range(len(agents))
            ]
            k = len(agents)
            d_r = torch.cat([(er / (2.0 * c) - 1.0) / ne, torch.zeros(k, b - ne)], dim=1)  # d loss / d r
            d_v = torch.zeros(k, b)  # d loss / d V(s)
            d_v[:, :value_rows] = 1.0 / max(value_rows, 1)
            dq_s = d_v[:, :, None] * p[:, :b]
            for o, digit in zip(heads.offsets, heads.digits(action), strict=True):
                dq_s.scatter_add_(2, (digit + o)[:, :, None], d_r[:, :, None])
            dq0 = [(1.0 - gamma) * p[:, 2 * b :]] if initial else []  # d loss / d Q(s0, .)
            if group.target is None:  # through y into V(s')
                dq = torch.cat([dq_s, (-(d_r + d_v) * keep)[:, :, None] * p[:, b : 2 * b], *dq0], dim=1)
            else:
                dq = torch.cat([dq_s, *dq0], dim=1)
        group.apply(group.q.backward(inputs, dq))
        for agent in agents:
            agent._sync_target(agent.cfg.target_update)
        return [{"loss": float(x)} for x in loss]

    def state_dict(self) -> dict:
        return {**super().state_dict(), "online": self.online.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        super().load_state_dict(state)
        self.online.load_state_dict(state["online"])


class DQN(_QAgent):
    """DQN (``double=False``, TDQ) or double DQN (``double=True``, TPS), epsilon-greedy.

    Parameters
    ----------
    obs_dim, n_actions : int
    seed_transitions : mapping of ndarrays
        ``obs``, ``action``, ``reward``, ``next_obs``, ``done``: the replay's first contents (the
        expert's transitions mapped into this action space).
    gamma : float
    batch : int
    hidden : sequence of int
    dqn : DQNConfig
    capacity : int
        Replay capacity (the seed plus every transition the training will add: it only grows).
    double : bool
    total_steps : int
        Training steps, for the epsilon schedule.
    generator : torch.Generator
    heads : Heads, optional
        The network's action heads (:mod:`aisle.learning.heads`); default one flat head.
    """

    def __init__(
        self,
        obs_dim: int,
        n_actions: int,
        seed_transitions: Mapping[str, np.ndarray],
        gamma: float,
        batch: int,
        hidden,
        dqn,
        capacity: int,
        double: bool,
        total_steps: int,
        generator: torch.Generator,
        heads: Heads | None = None,
    ):
        super().__init__(obs_dim, n_actions, hidden, dqn.lr, generator, heads)
        self.gamma, self.batch, self.cfg, self.double = gamma, batch, dqn, double
        self.total_steps = total_steps
        self.target = copy.deepcopy(self.q)
        self.n_step = dqn.n_step
        # with n-step returns each row carries its bootstrap's discount gamma^k (k = n, or fewer
        # where the episode ended first); the expert's rows are one step each
        self.replay = ReplayBuffer(capacity, obs_dim, discount=self.n_step > 1)
        s = seed_transitions
        self.replay.extend(
            s["obs"], s["action"], s["reward"], s["next_obs"], s["done"], gamma if self.n_step > 1 else None
        )
        self.learn_start = dqn.learn_start
        self.steps = 0  # online transitions seen, for epsilon and learn_start
        self._window: collections.deque = collections.deque()  # the last steps not yet an n-step row

    @property
    def epsilon(self) -> float:
        c = self.cfg
        return epsilon_at(self.steps, self.total_steps, c.eps_start, c.eps_end, c.eps_fraction)

    def act(self, obs: np.ndarray, rng: np.random.Generator) -> int:
        """Epsilon-greedy."""
        if rng.random() < self.epsilon:
            return int(rng.integers(self.n_actions))
        return self.greedy(obs)

    def observe(self, obs, action, reward, next_obs, done) -> None:
        """Store a transition; with ``n_step`` > 1, the n-step row of the step n back (its reward the
        discounted sum of the n rewards from it, its next state the latest one), and on a terminal
        step every row still open."""
        self.steps += 1
        if self.n_step == 1:
            self.replay.add(obs, action, reward, next_obs, done)
            return
        self._window.append((obs, action, reward, next_obs, done))
        if len(self._window) == self.n_step:
            self._emit()
        if done:
            self.end_episode()

    def end_episode(self) -> None:
        """The episode ended (a termination or a time limit): every row still open goes to the
        replay, each bootstrapping from the episode's last state (:func:`aisle.learning.loop.train`
        calls it)."""
        while self._window:
            self._emit()

    def _emit(self) -> None:
        """The oldest open step as an n-step row: sum_k gamma^k r_k, the last next state, done if
        the episode terminated within the window, discount gamma^(rows summed)."""
        ret, disc, last = 0.0, 1.0, None
        for last in self._window:  # (obs, action, reward, next_obs, done)
            ret += disc * last[2]
            disc *= self.gamma
            if last[4]:
                break
        obs, action = self._window[0][:2]
        self.replay.add(obs, action, ret, last[3], last[4], disc)
        self._window.popleft()

    def ready(self) -> bool:
        return self.steps >= self.learn_start and len(self.replay) > 0

    def _stack_key(self) -> tuple:
        """What agents updated together must share (config, shape, batch, update count)."""
        n = min(self.batch, len(self.replay))
        shape = tuple(tuple(m.weight.shape) for m in self.q._linear)
        return (type(self), self.cfg, self.gamma, self.batch, self.double, shape, self.heads, n, self.opt.t)

    def update(self, rng: np.random.Generator) -> dict:
        """One TD step (:func:`td_loss`) on a uniform batch of the replay."""
        return DQN._update_group(self._solo_group(), [rng])[0]

    @staticmethod
    def _update_group(group: _Group, rngs: list) -> list[dict]:
        """One TD step of each of the group's agents, agent k drawing its batch from ``rngs[k]``,
        for all K at once (a leading axis)."""
        agents = group.agents
        a0 = agents[0]
        batches = [agent.replay.sample(rng, agent.batch) for agent, rng in zip(agents, rngs, strict=True)]
        batch = {f: torch.stack([bt[f] for bt in batches]) for f in a0.replay.fields}  # (K, n, ...)
        n = batch["action"].shape[1]
        heads = a0.heads  # factored: joint values, maxima and argmaxima are the heads' sums and tuples
        q_next_target = group.target.forward(batch["next_obs"])
        if a0.double:  # the online network picks the action, the target network values it
            q_both, inputs = group.q.forward_cached(torch.cat([batch["obs"], batch["next_obs"]], dim=1))
            q_sa_all, pick = q_both[:, :n], heads.argmax(q_both[:, n:])
            q_next = heads.joint(q_next_target, pick)
            inputs = [x[:, :n] for x in inputs]  # the first n rows: each network's slice is contiguous
        else:
            q_sa_all, inputs = group.q.forward_cached(batch["obs"])
            q_next = heads.max(q_next_target)
        with torch.no_grad():
            discount = batch["discount"] if a0.n_step > 1 else a0.gamma  # gamma^k of an n-step row
            target = batch["reward"] + discount * (1.0 - batch["done"]) * q_next
            delta = heads.joint(q_sa_all, batch["action"]) - target
            if a0.cfg.loss == "mse":  # as F.mse_loss: mean delta^2, gradient 2 delta / n
                per_row, d_delta = delta * delta, 2.0 * delta
            else:  # as F.smooth_l1_loss: the gradient clipped to [-1, 1] / n
                per_row = torch.where(delta.abs() < 1.0, 0.5 * delta * delta, delta.abs() - 0.5)
                d_delta = delta.clamp(-1.0, 1.0)
            loss = [row.mean() for row in per_row]  # each agent's own (see IQLearn._update_group)
            dq = heads.scatter(d_delta / n, batch["action"])
        group.apply(group.q.backward(inputs, dq), a0.cfg.grad_clip)
        for agent in agents:
            agent._sync_target(agent.cfg.target_update)
        return [{"loss": float(x)} for x in loss]

    def state_dict(self) -> dict:
        window = [tuple(np.copy(x) for x in step) for step in self._window]  # empty at an episode's end
        return {**super().state_dict(), "replay": self.replay.state_dict(), "steps": self.steps, "window": window}

    def load_state_dict(self, state: dict) -> None:
        super().load_state_dict(state)
        self.replay.load_state_dict(state["replay"])
        self.steps = int(state["steps"])
        self._window = collections.deque(state.get("window", []))


class GreedyQ(_QAgent):
    """A trained Q-network alone, acting greedily (what evaluation needs of any agent)."""

    def __init__(self, obs_dim: int, n_actions: int, hidden, heads: Heads | None = None):
        super().__init__(obs_dim, n_actions, hidden, 1e-3, torch.Generator().manual_seed(0), heads)

    @classmethod
    def from_state(cls, obs_dim: int, n_actions: int, hidden, q_state: dict, heads: Heads | None = None) -> GreedyQ:
        agent = cls(obs_dim, n_actions, hidden, heads)
        agent.q.load_state_dict(q_state)
        return agent

    def act(self, obs: np.ndarray, rng: np.random.Generator) -> int:
        return self.greedy(obs)
