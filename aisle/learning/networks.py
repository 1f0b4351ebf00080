"""The Q-network every agent uses: an MLP from the state to one value per discrete action.

Parameters are initialised from an explicit ``torch.Generator`` (PyTorch's default scheme,
U(-1/sqrt(fan_in), 1/sqrt(fan_in)) for weights and biases), never from the global RNG.

:class:`QStack` holds K networks of one shape as stacked weights, (K, out, in) and (K, out), each
network's parameters a view of its slice (one network per training stepped in lock step,
:func:`aisle.learning.loop.train_group`): the exactly rounded elementwise work of an update runs
once for all K; each network still acts, is saved and is loaded on its own. Every slice of a
stacked tensor starts on a 64-byte boundary, as a tensor of its own does (:func:`stacked_empty`):
without MKL's reproducible branch a matmul's bits depend on its operands' alignment.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

__all__ = ["QNetwork", "QStack", "Actor", "Critic", "stacked_empty", "aligned", "stack_views"]


def stacked_empty(k: int, shape, dtype=torch.float32) -> torch.Tensor:
    """An uninitialised (k, *shape) tensor whose slices are each contiguous and start on a 64-byte
    boundary (padding between them), as k tensors of their own would (torch's own allocations start
    on 64-byte boundaries).

    Parameters
    ----------
    k : int
        Slices.
    shape : tuple of int
        One slice's shape.
    """
    shape = tuple(int(s) for s in shape)
    size = math.prod(shape)
    itemsize = dtype.itemsize
    align = max(1, 64 // itemsize)
    stride = -(-size // align) * align
    buf = torch.empty(k * stride + align, dtype=dtype)
    offset = (-(buf.data_ptr() // itemsize)) % align
    inner = [1] * len(shape)
    for d in range(len(shape) - 2, -1, -1):
        inner[d] = inner[d + 1] * shape[d + 1]
    return buf.as_strided((k, *shape), (stride, *inner), offset)


def _is_aligned(t: torch.Tensor) -> bool:
    """Whether every slice t[k] is contiguous and starts on a 64-byte boundary."""
    if not t[0].is_contiguous():
        return False
    step = t.stride(0) * t.element_size()
    return t.data_ptr() % 64 == 0 and (t.shape[0] == 1 or step % 64 == 0)


def aligned(t: torch.Tensor) -> torch.Tensor:
    """``t`` (k, ...) itself if each slice is contiguous and 64-byte aligned, else a copy that is
    (:func:`stacked_empty`)."""
    if _is_aligned(t):
        return t
    out = stacked_empty(t.shape[0], t.shape[1:], t.dtype)
    out.copy_(t)
    return out


class QNetwork(nn.Module):
    """Q(s, .): obs_dim -> hidden... -> n_actions, ELU between layers.

    Parameters
    ----------
    obs_dim : int
        State size (3 for a position, 4 with t/T).
    n_actions : int
    hidden : sequence of int
        Hidden layer widths (IQ-Learn's discrete-control net is 64-64 ELU).
    generator : torch.Generator
        Source of the initial weights.
    """

    def __init__(self, obs_dim: int, n_actions: int, hidden, generator: torch.Generator):
        super().__init__()
        widths = [obs_dim, *hidden, n_actions]
        layers: list[nn.Module] = []
        for k, (w_in, w_out) in enumerate(zip(widths[:-1], widths[1:], strict=False)):
            layers.append(nn.Linear(w_in, w_out))
            if k < len(widths) - 2:
                layers.append(nn.ELU())
        self.net = nn.Sequential(*layers)
        with torch.no_grad():
            for layer in self.net:
                if isinstance(layer, nn.Linear):
                    bound = 1.0 / math.sqrt(layer.in_features)
                    layer.weight.uniform_(-bound, bound, generator=generator)
                    layer.bias.uniform_(-bound, bound, generator=generator)

        self._linear = [m for m in self.net if isinstance(m, nn.Linear)]

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """Q values, shape (batch, n_actions), of states of shape (batch, obs_dim): the layers of
        ``net`` applied as functions (the same arithmetic as ``self.net(obs)`` without the module
        calls' overhead, which on this small network costs as much as the layers)."""
        x = obs
        last = len(self._linear) - 1
        for k, layer in enumerate(self._linear):
            x = F.linear(x, layer.weight, layer.bias)
            if k < last:
                x = F.elu(x)
        return x

    @torch.no_grad()
    def forward_cached(self, obs: torch.Tensor) -> tuple[torch.Tensor, list]:
        """Q values (as :meth:`forward`, without autograd) and each layer's input, for
        :meth:`backward`: one network's pass, the reference :class:`QStack` is checked against
        (the agents update through a :class:`QStack`, of one network when alone)."""
        inputs, x = [], obs
        last = len(self._linear) - 1
        for k, layer in enumerate(self._linear):
            inputs.append(x)
            x = torch.addmm(layer.bias, x, layer.weight.t())
            if k < last:
                x = F.elu(x)
        return x, inputs

    @torch.no_grad()
    def backward(self, inputs: list, dq: torch.Tensor) -> list[torch.Tensor]:
        """The gradient of a loss with respect to every parameter, in :meth:`parameters` order,
        given d loss / d Q (batch, n_actions) and the layer inputs of :meth:`forward_cached`:
        backpropagation written out (ELU' = min(1, its output + 1))."""
        grads = []
        delta = dq
        for k in range(len(self._linear) - 1, -1, -1):
            layer, x = self._linear[k], inputs[k]
            grads.append(delta.sum(0))  # bias
            grads.append(delta.t() @ x)  # weight
            if k > 0:
                delta = (delta @ layer.weight) * (x + 1.0).clamp_(max=1.0)  # x = ELU of the layer below
        return grads[::-1]


def _mlp(widths, generator: torch.Generator) -> nn.Sequential:
    """Linear layers with ReLU between them, initialised from ``generator`` by PyTorch's default
    scheme (U(-1/sqrt(fan_in), 1/sqrt(fan_in)) for weights and biases)."""
    layers: list[nn.Module] = []
    for k, (w_in, w_out) in enumerate(zip(widths[:-1], widths[1:], strict=False)):
        layers.append(nn.Linear(w_in, w_out))
        if k < len(widths) - 2:
            layers.append(nn.ReLU())
    with torch.no_grad():
        for layer in layers:
            if isinstance(layer, nn.Linear):
                bound = 1.0 / math.sqrt(layer.in_features)
                layer.weight.uniform_(-bound, bound, generator=generator)
                layer.bias.uniform_(-bound, bound, generator=generator)
    return nn.Sequential(*layers)


class Actor(nn.Module):
    """mu(s): obs_dim -> hidden... -> act_dim, ReLU between layers, tanh at the end: an action in
    [-1, 1]^act_dim (DDPG's actor; the caller scales it to the action's range).

    Parameters
    ----------
    obs_dim, act_dim : int
    hidden : sequence of int
    generator : torch.Generator
    """

    def __init__(self, obs_dim: int, act_dim: int, hidden, generator: torch.Generator):
        super().__init__()
        self.net = _mlp([obs_dim, *hidden, act_dim], generator)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return torch.tanh(self.net(obs))


class Critic(nn.Module):
    """Q(s, a): obs_dim + act_dim -> hidden... -> 1, ReLU between layers (DDPG's critic).

    Parameters
    ----------
    obs_dim, act_dim : int
    hidden : sequence of int
    generator : torch.Generator
    """

    def __init__(self, obs_dim: int, act_dim: int, hidden, generator: torch.Generator):
        super().__init__()
        self.net = _mlp([obs_dim + act_dim, *hidden, 1], generator)

    def forward(self, obs: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        """Q values, shape (batch,)."""
        return self.net(torch.cat([obs, action], dim=-1)).squeeze(-1)


class QStack:
    """K :class:`QNetwork` of one shape as stacked weights (K, out, in) and biases (K, out).

    With one network the stack is views of its own parameters (``unsqueeze(0)``); with several,
    new stacked tensors are made from their values and each network's parameters become views of
    its slice, so what a batched update writes is each network's own.

    Which work may run once over the stack is a matter of bits. Exactly rounded elementwise
    operations (+, -, *, /, clamp, max, compare) give each element the same bits wherever it lies,
    so they run once over all K. The rest stays one call per network on its own slice, which is
    what that network's update alone computes: matmuls and sums (a batched matmul takes other
    kernels than one network's for small matrices) and the transcendental functions (ELU, exp,
    log: their vectorised and scalar code round differently, and which elements fall in a loop's
    scalar tail depends on the tensor's size). The stack changes the cost, never the numbers:
    ``tests/test_learning_core.py`` compares it with :meth:`QNetwork.forward_cached` and
    :meth:`QNetwork.backward` (the one-network reference) bit for bit, on shapes where a batched
    matmul or ELU would differ, and whole trainings alone and in lock step.

    Parameters
    ----------
    nets : list of QNetwork
        Of one shape.
    """

    def __init__(self, nets: list[QNetwork]):
        shapes = {tuple(tuple(m.weight.shape) for m in n._linear) for n in nets}
        if len(shapes) != 1:
            raise ValueError(f"QStack: networks of {len(shapes)} shapes")
        self.k = len(nets)
        self.w, self.b = [], []
        for j in range(len(nets[0]._linear)):
            layers = [n._linear[j] for n in nets]
            self.w.append(stack_views([m.weight for m in layers]))
            self.b.append(stack_views([m.bias for m in layers]))

    @property
    def params(self) -> list[torch.Tensor]:
        """The stacked tensors in :meth:`QNetwork.parameters` order (w0, b0, w1, b1, ...)."""
        return [t for pair in zip(self.w, self.b, strict=True) for t in pair]

    @torch.no_grad()
    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """Q values (K, n, n_actions) of states (K, n, obs_dim), network k on row block k."""
        return self.forward_cached(obs)[0]

    @torch.no_grad()
    def forward_cached(self, obs: torch.Tensor) -> tuple[torch.Tensor, list]:
        """As :meth:`QNetwork.forward_cached`, with a leading network axis: each network's matmul
        and activation the ones it makes alone, into its slice of the output."""
        inputs, x = [], aligned(obs)
        last = len(self.w) - 1
        for j, (w, b) in enumerate(zip(self.w, self.b, strict=True)):
            inputs.append(x)
            y = stacked_empty(self.k, (x.shape[1], w.shape[1]), x.dtype)
            for k in range(self.k):
                torch.addmm(b[k], x[k], w[k].t(), out=y[k])
                if j < last:
                    F.elu(y[k], inplace=True)
            x = y
        return x, inputs

    @torch.no_grad()
    def backward(self, inputs: list, dq: torch.Tensor) -> list[torch.Tensor]:
        """As :meth:`QNetwork.backward`, with a leading network axis: gradients (K, ...) in
        :attr:`params` order, given d loss / d Q (K, n, n_actions); each network's matmuls and
        sums the ones it makes alone, the ELU derivative over all at once."""
        grads = []
        delta = aligned(dq)
        for j in range(len(self.w) - 1, -1, -1):
            x, w = inputs[j], self.w[j]
            gb, gw = stacked_empty(self.k, self.b[j].shape[1:], w.dtype), stacked_empty(self.k, w.shape[1:], w.dtype)
            below = stacked_empty(self.k, x.shape[1:], x.dtype) if j > 0 else None
            for k in range(self.k):
                torch.sum(delta[k], 0, out=gb[k])  # bias
                torch.mm(delta[k].t(), x[k], out=gw[k])  # weight
                if j > 0:
                    torch.mm(delta[k], w[k], out=below[k])
            grads += [gb, gw]
            if j > 0:  # x = ELU of the layer below; the product into aligned slices
                delta = torch.mul(below, (x + 1.0).clamp_(max=1.0), out=below)
        return grads[::-1]


def stack_views(tensors: list[torch.Tensor]) -> torch.Tensor:
    """One tensor (K, ...) whose slice k holds ``tensors[k]``, each of which becomes a view of its
    slice, 64-byte aligned (:func:`stacked_empty`; K = 1: a view of the tensor itself, nothing
    copied)."""
    if len(tensors) == 1:
        return tensors[0].unsqueeze(0)
    with torch.no_grad():
        stacked = stacked_empty(len(tensors), tensors[0].shape, tensors[0].dtype)
        for k, t in enumerate(tensors):
            stacked[k].copy_(t.detach())
    for k, t in enumerate(tensors):
        t.data = stacked[k]
    return stacked
