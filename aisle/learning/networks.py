"""The Q-network every agent uses: an MLP from the state to one value per discrete action.

Parameters are initialised from an explicit ``torch.Generator`` (PyTorch's default scheme,
U(-1/sqrt(fan_in), 1/sqrt(fan_in)) for weights and biases), never from the global RNG.
"""

from __future__ import annotations

import math

import torch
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

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """Q values, shape (batch, n_actions), of states of shape (batch, obs_dim)."""
        return self.net(obs)
