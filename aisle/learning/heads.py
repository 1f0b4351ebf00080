"""Action heads: a flat Q-network output (one value per joint action) or factored heads (issue 27).

A joint action is a tuple of digits, one per head, and its index the mixed-radix number of those
digits, the first head the most significant: for the association MDP the heads are the N users'
IRS choices (S values each) and, for the move-set schemes, the move (M values), so the index is
``association_index * M + move`` (:meth:`aisle.learning.env.UavEnv.decode`). The flat network has
one head of all prod(sizes) actions; the factored one a head per digit, and

    Q(s, a) = sum_h Q_h(s, a_h),

so the joint argmax is each head's argmax, the max is the sum of the heads' maxima, and the soft
value over the whole product set is exact and separable,

    V(s) = alpha log sum_a exp(Q(s, a) / alpha) = sum_h alpha logsumexp(Q_h(s, .) / alpha),

with the soft policy the product of the heads' softmaxes. With one head every function here is
the flat network's own operation (the same tensor operations, so the same bits).

Shapes: ``q`` is (..., n_outputs), the heads laid side by side in order; actions are int64 (...).
"""

from __future__ import annotations

import math

import numpy as np
import torch

__all__ = ["Heads"]


class Heads:
    """The heads of a Q-network's output.

    Parameters
    ----------
    sizes : sequence of int
        Values per head (one entry: the flat network).
    """

    def __init__(self, sizes):
        sizes = tuple(int(s) for s in sizes)
        if not sizes or any(s < 1 for s in sizes):
            raise ValueError(f"heads: need at least one head of at least one value (got {sizes!r})")
        self.sizes = sizes
        self.offsets = tuple(int(x) for x in np.cumsum((0,) + sizes[:-1]))
        self.n_outputs = int(sum(sizes))
        self.n_actions = math.prod(sizes)
        # radix weights of the digits, the first head the most significant
        self._weights = tuple(math.prod(sizes[h + 1 :]) for h in range(len(sizes)))

    @classmethod
    def flat(cls, n_actions: int) -> Heads:
        return cls((n_actions,))

    @property
    def factored(self) -> bool:
        return len(self.sizes) > 1

    def __eq__(self, other) -> bool:
        return isinstance(other, Heads) and other.sizes == self.sizes

    def __hash__(self) -> int:
        return hash(self.sizes)

    def __repr__(self) -> str:
        return f"Heads({list(self.sizes)})"

    # ------------------------------------------------------------------ indices
    def digits(self, actions):
        """Each head's digit of joint actions (...,): a list of arrays (or tensors) (...,), one per head."""
        if len(self.sizes) == 1:
            return [actions]
        return [(actions // w) % s for w, s in zip(self._weights, self.sizes, strict=True)]

    def index(self, digits) -> int | np.ndarray:
        """The joint action of per-head digits (a sequence, one entry per head)."""
        return sum(d * w for d, w in zip(digits, self._weights, strict=True))

    def _slices(self, q):
        return [q[..., o : o + s] for o, s in zip(self.offsets, self.sizes, strict=True)]

    # ------------------------------------------------------------------ values
    def joint(self, q: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
        """Q(s, a) = sum_h Q_h(s, a_h), shape (...)."""
        out = None
        for qh, d in zip(self._slices(q), self.digits(actions), strict=True):
            v = qh.gather(-1, d[..., None]).squeeze(-1)
            out = v if out is None else out + v
        return out

    def scatter(self, d: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
        """d(...) placed at each head's digit of ``actions``: the gradient of ``d * Q(s, a)`` with
        respect to the output, shape (..., n_outputs)."""
        out = torch.zeros(*d.shape, self.n_outputs, dtype=d.dtype)
        for o, dg in zip(self.offsets, self.digits(actions), strict=True):
            out.scatter_(-1, (dg + o)[..., None], d[..., None])
        return out

    def max(self, q: torch.Tensor) -> torch.Tensor:
        """max_a Q(s, a) = sum_h max Q_h, shape (...)."""
        out = None
        for qh in self._slices(q):
            v = qh.max(dim=-1).values
            out = v if out is None else out + v
        return out

    def argmax(self, q: torch.Tensor) -> torch.Tensor:
        """The joint argmax, each head's argmax (first among equals), int64 (...)."""
        return self.index([qh.argmax(dim=-1) for qh in self._slices(q)])

    def argmax_np(self, q: np.ndarray) -> int:
        """:meth:`argmax` of one state's values (n_outputs,) as numpy holds them."""
        return int(self.index([int(np.argmax(qh)) for qh in self._slices(q)]))

    def sample(self, logits: np.ndarray, rng: np.random.Generator) -> int:
        """A joint action from the soft policy softmax(logits) over one state's outputs
        (n_outputs,): each head's digit drawn from its own softmax, in head order, with one uniform
        draw against the cumulative sum each (what ``rng.choice(n, p=p)`` does, without its checks)."""
        digits = []
        for lh in self._slices(logits):
            p = np.exp(lh - lh.max())
            cdf = np.cumsum(p / p.sum())
            cdf /= cdf[-1]
            digits.append(int(cdf.searchsorted(rng.random(), side="right")))
        return int(self.index(digits))
