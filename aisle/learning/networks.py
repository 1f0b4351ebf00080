"""The Q-network every agent uses: an MLP from the state to one value per discrete action.

Parameters are initialised from an explicit ``torch.Generator`` (PyTorch's default scheme,
U(-1/sqrt(fan_in), 1/sqrt(fan_in)) for weights and biases), never from the global RNG.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

__all__ = ["QNetwork"]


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
        :meth:`backward`."""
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
