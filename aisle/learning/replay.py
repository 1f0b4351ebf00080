"""A replay buffer of transitions (s, a, r, s', done) held in preallocated numpy arrays."""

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
    """

    FIELDS = ("obs", "action", "reward", "next_obs", "done")

    def __init__(self, capacity: int, obs_dim: int):
        if capacity < 1:
            raise ValueError(f"capacity: must be >= 1 (got {capacity})")
        self.capacity = int(capacity)
        self.obs = np.zeros((capacity, obs_dim), np.float32)
        self.action = np.zeros(capacity, np.int64)
        self.reward = np.zeros(capacity, np.float32)
        self.next_obs = np.zeros((capacity, obs_dim), np.float32)
        self.done = np.zeros(capacity, np.float32)
        self.size = 0
        self.head = 0  # next slot to write

    def __len__(self) -> int:
        return self.size

    def add(self, obs, action, reward, next_obs, done) -> None:
        """Append one transition."""
        k = self.head
        self.obs[k], self.action[k], self.reward[k] = obs, action, reward
        self.next_obs[k], self.done[k] = next_obs, done
        self.head = (k + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def extend(self, obs, action, reward, next_obs, done) -> None:
        """Append many transitions (arrays with a leading batch axis), in order."""
        for row in zip(obs, action, reward, next_obs, done, strict=False):
            self.add(*row)

    def indices(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``min(n, len)`` distinct rows drawn uniformly (the draw :meth:`sample` makes)."""
        if self.size == 0:
            raise ValueError("cannot sample from an empty replay buffer")
        return rng.choice(self.size, size=min(n, self.size), replace=False)

    def sample(self, rng: np.random.Generator, n: int) -> dict[str, torch.Tensor]:
        """``min(n, len)`` distinct transitions drawn uniformly, as tensors."""
        idx = self.indices(rng, n)
        return {f: torch.from_numpy(getattr(self, f)[idx]) for f in self.FIELDS}

    def state_dict(self) -> dict:
        return {
            "capacity": self.capacity,
            "size": self.size,
            "head": self.head,
            **{f: getattr(self, f)[: self.size].copy() for f in self.FIELDS},
        }

    def load_state_dict(self, state: dict) -> None:
        if state["capacity"] != self.capacity:
            raise ValueError(f"replay capacity {state['capacity']} in the checkpoint, {self.capacity} here")
        self.size, self.head = int(state["size"]), int(state["head"])
        for f in self.FIELDS:
            getattr(self, f)[: self.size] = state[f]
