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

import copy
import functools
import math
from collections.abc import Mapping

import numpy as np
import torch
import torch.nn.functional as F

from .networks import QNetwork
from .replay import ReplayBuffer

__all__ = ["soft_value", "iq_loss", "td_loss", "IQLearn", "DQN", "GreedyQ", "epsilon_at", "Adam"]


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
    q_net: QNetwork, target_net: QNetwork, batch: Mapping[str, torch.Tensor], gamma: float, double: bool
) -> torch.Tensor:
    """Huber TD loss of DQN (``double=False``) or double DQN (``double=True``)."""
    q_sa = q_net(batch["obs"]).gather(1, batch["action"][:, None]).squeeze(1)
    with torch.no_grad():
        q_next_target = target_net(batch["next_obs"])
        if double:  # the online network picks the action, the target network values it
            pick = q_net(batch["next_obs"]).argmax(dim=1, keepdim=True)
            q_next = q_next_target.gather(1, pick).squeeze(1)
        else:
            q_next = q_next_target.max(dim=1).values
        target = batch["reward"] + gamma * (1.0 - batch["done"]) * q_next
    return F.smooth_l1_loss(q_sa, target)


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
        grads = [p.grad for p in self.params]
        if self._fused is not None:  # torch's one-kernel Adam (what fused=True runs)
            self._steps.fill_(float(self.t))
            self._fused(
                self.params,
                grads,
                self.m,
                self.v,
                [],
                self._step_list,
                amsgrad=False,
                lr=self.lr,
                beta1=self.beta1,
                beta2=self.beta2,
                weight_decay=0.0,
                eps=self.eps,
                maximize=False,
            )
            return
        torch._foreach_lerp_(self.m, grads, 1.0 - self.beta1)
        torch._foreach_mul_(self.v, self.beta2)
        torch._foreach_addcmul_(self.v, grads, grads, value=1.0 - self.beta2)
        c1, c2 = 1.0 - self.beta1**self.t, 1.0 - self.beta2**self.t
        denom = torch._foreach_sqrt(self.v)
        torch._foreach_div_(denom, math.sqrt(c2))
        torch._foreach_add_(denom, self.eps)
        torch._foreach_addcdiv_(self.params, self.m, denom, value=-self.lr / c1)

    def state_dict(self) -> dict:
        return {"m": [x.clone() for x in self.m], "v": [x.clone() for x in self.v], "t": self.t}

    def load_state_dict(self, state: dict) -> None:
        for dst, src in zip(self.m + self.v, state["m"] + state["v"], strict=True):
            dst.copy_(src)
        self.t = int(state["t"])


# ------------------------------------------------------------------------------------------
# agents
# ------------------------------------------------------------------------------------------
class _QAgent:
    """What every agent shares: the network, its optimiser, greedy action, state for checkpoints."""

    def __init__(self, obs_dim: int, n_actions: int, hidden, lr: float, generator: torch.Generator):
        self.obs_dim, self.n_actions = obs_dim, n_actions
        self.q = QNetwork(obs_dim, n_actions, hidden, generator)
        self.target: QNetwork | None = None
        self.opt = Adam(self.q.parameters(), lr=lr)
        self.updates = 0

    def q_values(self, obs: np.ndarray) -> np.ndarray:
        """Q(s, .) of one state (obs_dim,) or a batch (B, obs_dim), float64."""
        x = np.asarray(obs, np.float32)
        with torch.inference_mode():
            q = self.q(torch.from_numpy(x[None] if x.ndim == 1 else x))
        q = q.numpy().astype(np.float64)
        return q[0] if x.ndim == 1 else q

    def greedy(self, obs: np.ndarray) -> int:
        return int(np.argmax(self.q_values(obs)))

    def _apply(self, grads: list, grad_clip: float | None = None) -> None:
        """One optimiser step with gradients computed by hand (in :meth:`parameters` order),
        clipped as ``torch.nn.utils.clip_grad_norm_`` clips them."""
        if grad_clip is not None:
            total = torch.linalg.vector_norm(torch.stack([torch.linalg.vector_norm(g) for g in grads]))
            coef = torch.clamp(grad_clip / (total + 1e-6), max=1.0)
            torch._foreach_mul_(grads, coef)
        for param, grad in zip(self.opt.params, grads, strict=True):
            param.grad = grad
        self.opt.step()
        self.updates += 1

    def _sync_target(self, every: int) -> None:
        if self.target is not None and self.updates % every == 0:
            self.target.load_state_dict(self.q.state_dict())

    def state_dict(self) -> dict:
        return {
            "q": self.q.state_dict(),
            "target": None if self.target is None else self.target.state_dict(),
            "opt": self.opt.state_dict(),
            "updates": self.updates,
        }

    def load_state_dict(self, state: dict) -> None:
        self.q.load_state_dict(state["q"])
        if self.target is not None:
            self.target.load_state_dict(state["target"])
        self.opt.load_state_dict(state["opt"])
        self.updates = int(state["updates"])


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
    ):
        super().__init__(obs_dim, n_actions, hidden, iq.lr, generator)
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
        """Sample from the soft policy softmax(Q/alpha)."""
        logits = self.q_values(obs) / self.alpha
        p = np.exp(logits - logits.max())
        # what rng.choice(n, p=p / p.sum()) does, one uniform draw against the cumulative sum,
        # without its argument checks
        cdf = np.cumsum(p / p.sum())
        cdf /= cdf[-1]
        return int(cdf.searchsorted(rng.random(), side="right"))

    def observe(self, obs, action, reward, next_obs, done) -> None:
        self.online.add(obs, action, reward, next_obs, done)

    def ready(self) -> bool:
        return len(self.online) >= max(1, self.learn_start)

    def update(self, rng: np.random.Generator, offline: bool = False) -> dict:
        """One gradient step on a batch half expert, half online (all expert if ``offline``).

        :func:`iq_loss` on that batch, computed with one forward pass over its states and next
        states together (``tests/test_learning_core.py`` checks the two agree)."""
        n_exp = self.batch if offline else self.batch // 2
        e = self.expert.indices(rng, n_exp)
        o = self.online.indices(rng, self.batch - n_exp) if not offline else np.zeros(0, np.int64)
        ne, b = len(e), len(e) + len(o)
        ex, on = self.expert, self.online
        obs = np.concatenate([ex.obs[e], on.obs[o]])
        nxt = np.concatenate([ex.next_obs[e], on.next_obs[o]])
        action = torch.from_numpy(np.concatenate([ex.action[e], on.action[o]]))
        done = torch.from_numpy(np.concatenate([ex.done[e], on.done[o]]))
        alpha, gamma, c = self.alpha, self.gamma, self.cfg.chi_c
        initial = self.cfg.loss == "initial"  # the value term is (1 - gamma) V(s0), eq. (18)
        value_rows = 0 if initial else ne if (offline or self.cfg.loss == "value_expert") else b
        s0 = [self.s0] if initial else []
        # one forward pass over states, next states (and s0), then d loss / d Q written out; rows
        # of q_all: the b states, the b next states, then s0
        if self.target is None:
            q_all, inputs = self.q.forward_cached(torch.from_numpy(np.concatenate([obs, nxt, *s0])))
        else:
            q_on, inputs = self.q.forward_cached(torch.from_numpy(np.concatenate([obs, *s0])))
            with torch.no_grad():
                q_all = torch.cat([q_on[:b], self.target(torch.from_numpy(nxt)), q_on[b:]])
        # V = alpha logsumexp(Q / alpha) and its gradient, the soft policy softmax(Q / alpha)
        top = q_all.amax(dim=1, keepdim=True)
        e = torch.exp((q_all - top) / alpha)
        total = e.sum(dim=1, keepdim=True)
        p = e / total
        v_all = (top + alpha * torch.log(total)).squeeze(1)
        v, v_next = v_all[:b], v_all[b : 2 * b]
        keep = (1.0 - done) * gamma
        y = keep * v_next
        a = action[:, None]
        reward = q_all[:b].gather(1, a).squeeze(1) - y  # implicit reward r(s, a)
        er = reward[:ne]
        value = (1.0 - gamma) * v_all[2 * b] if initial else (v - y)[:value_rows].mean()
        loss = -er.mean() + value + (er * er).mean() / (4.0 * c)
        d_r = torch.cat([(er / (2.0 * c) - 1.0) / ne, torch.zeros(b - ne)])  # d loss / d r
        d_v = torch.zeros(b)  # d loss / d V(s)
        d_v[:value_rows] = 1.0 / max(value_rows, 1)
        dq_s = (d_v[:, None] * p[:b]).scatter_add_(1, a, d_r[:, None])
        dq0 = [(1.0 - gamma) * p[2 * b :]] if initial else []  # d loss / d Q(s0, .)
        if self.target is None:
            dq = torch.cat([dq_s, (-(d_r + d_v) * keep)[:, None] * p[b : 2 * b], *dq0])  # through y into V(s')
        else:
            dq = torch.cat([dq_s, *dq0])
        self._apply(self.q.backward(inputs, dq))
        self._sync_target(self.cfg.target_update)
        return {"loss": float(loss.detach())}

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
    ):
        super().__init__(obs_dim, n_actions, hidden, dqn.lr, generator)
        self.gamma, self.batch, self.cfg, self.double = gamma, batch, dqn, double
        self.total_steps = total_steps
        self.target = copy.deepcopy(self.q)
        self.replay = ReplayBuffer(capacity, obs_dim)
        s = seed_transitions
        self.replay.extend(s["obs"], s["action"], s["reward"], s["next_obs"], s["done"])
        self.learn_start = dqn.learn_start
        self.steps = 0  # online transitions seen, for epsilon and learn_start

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
        self.replay.add(obs, action, reward, next_obs, done)
        self.steps += 1

    def ready(self) -> bool:
        return self.steps >= self.learn_start and len(self.replay) > 0

    def update(self, rng: np.random.Generator) -> dict:
        """One TD step (:func:`td_loss`) on a uniform batch of the replay."""
        batch = self.replay.sample(rng, self.batch)
        n = len(batch["action"])
        with torch.no_grad():
            q_next_target = self.target(batch["next_obs"])
        if self.double:  # the online network picks the action, the target network values it
            q_both, inputs = self.q.forward_cached(torch.cat([batch["obs"], batch["next_obs"]]))
            q_sa_all, pick = q_both[:n], q_both[n:].argmax(dim=1)
            q_next = q_next_target[torch.arange(n), pick]
            inputs = [x[:n] for x in inputs]
        else:
            q_sa_all, inputs = self.q.forward_cached(batch["obs"])
            q_next = q_next_target.max(dim=1).values
        target = batch["reward"] + self.gamma * (1.0 - batch["done"]) * q_next
        rows = torch.arange(n)
        delta = q_sa_all[rows, batch["action"]] - target
        loss = torch.where(delta.abs() < 1.0, 0.5 * delta * delta, delta.abs() - 0.5).mean()  # Huber, as smooth_l1
        dq = torch.zeros_like(q_sa_all)
        dq[rows, batch["action"]] = delta.clamp(-1.0, 1.0) / n
        self._apply(self.q.backward(inputs, dq), self.cfg.grad_clip)
        self._sync_target(self.cfg.target_update)
        return {"loss": float(loss)}

    def state_dict(self) -> dict:
        return {**super().state_dict(), "replay": self.replay.state_dict(), "steps": self.steps}

    def load_state_dict(self, state: dict) -> None:
        super().load_state_dict(state)
        self.replay.load_state_dict(state["replay"])
        self.steps = int(state["steps"])


class GreedyQ(_QAgent):
    """A trained Q-network alone, acting greedily (what evaluation needs of any agent)."""

    def __init__(self, obs_dim: int, n_actions: int, hidden):
        super().__init__(obs_dim, n_actions, hidden, 1e-3, torch.Generator().manual_seed(0))

    @classmethod
    def from_state(cls, obs_dim: int, n_actions: int, hidden, q_state: dict) -> GreedyQ:
        agent = cls(obs_dim, n_actions, hidden)
        agent.q.load_state_dict(q_state)
        return agent

    def act(self, obs: np.ndarray, rng: np.random.Generator) -> int:
        return self.greedy(obs)
