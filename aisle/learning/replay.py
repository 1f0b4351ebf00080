"""A replay buffer of transitions (s, a, r, s', done), and with ``discount`` the discount of each
row's bootstrap (an n-step return's gamma^k), held in preallocated numpy arrays."""

from __future__ import annotations

import numpy as np
import torch

__all__ = ["ReplayBuffer"]


class ReplayBuffer:
    """Fixed-capacity ring buffer; once full, the oldest transition is overwritten.

    Parameters
    ----------
    capacity : int
    obs_dim : int
    discount : bool
        Keep a ``discount`` column (the bootstrap's discount of each row).
    action_dim : int, optional
        Continuous actions of this many components (float32), instead of discrete ones (int64).
    """

    FIELDS = ("obs", "action", "reward", "next_obs", "done")

    def __init__(self, capacity: int, obs_dim: int, discount: bool = False, action_dim: int | None = None):
        if capacity < 1:
            raise ValueError(f"capacity: must be >= 1 (got {capacity})")
        self.capacity = int(capacity)
        self.obs = np.zeros((capacity, obs_dim), np.float32)
        if action_dim is None:
            self.action = np.zeros(capacity, np.int64)
        else:
            self.action = np.zeros((capacity, action_dim), np.float32)
        self.reward = np.zeros(capacity, np.float32)
        self.next_obs = np.zeros((capacity, obs_dim), np.float32)
        self.done = np.zeros(capacity, np.float32)
        self.fields = self.FIELDS + (("discount",) if discount else ())
        if discount:
            self.discount = np.zeros(capacity, np.float32)
        self.size = 0
        self.head = 0  # next slot to write

    def __len__(self) -> int:
        return self.size

    def add(self, obs, action, reward, next_obs, done, discount=None) -> None:
        """Append one transition (with its bootstrap's ``discount`` if the buffer keeps one)."""
        k = self.head
        self.obs[k], self.action[k], self.reward[k] = obs, action, reward
        self.next_obs[k], self.done[k] = next_obs, done
        if discount is not None:
            self.discount[k] = discount
        self.head = (k + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def extend(self, obs, action, reward, next_obs, done, discount=None) -> None:
        """Append many transitions (arrays with a leading batch axis), in order (``discount``: one
        value for all, or None)."""
        for row in zip(obs, action, reward, next_obs, done, strict=False):
            self.add(*row, discount)

    def indices(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``min(n, len)`` distinct rows drawn uniformly (the draw :meth:`sample` makes)."""
        if self.size == 0:
            raise ValueError("cannot sample from an empty replay buffer")
        return rng.choice(self.size, size=min(n, self.size), replace=False)

    def sample(self, rng: np.random.Generator, n: int) -> dict[str, torch.Tensor]:
        """``min(n, len)`` distinct transitions drawn uniformly, as tensors."""
        idx = self.indices(rng, n)
        return {f: torch.from_numpy(getattr(self, f)[idx]) for f in self.fields}

    def state_dict(self) -> dict:
        return {
            "capacity": self.capacity,
            "size": self.size,
            "head": self.head,
            **{f: getattr(self, f)[: self.size].copy() for f in self.fields},
        }

    def load_state_dict(self, state: dict) -> None:
        if state["capacity"] != self.capacity:
            raise ValueError(f"replay capacity {state['capacity']} in the checkpoint, {self.capacity} here")
        self.size, self.head = int(state["size"]), int(state["head"])
        for f in self.fields:
            getattr(self, f)[: self.size] = state[f]
