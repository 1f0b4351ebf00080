"""IRS-user associations: the action set of P1 (C1-C3).

Each user picks one of S IRSs (C1-C2): S^N associations (not N^S as the paper's text says). C3
(no IRS serves more users than its J_b rows) cannot bind: :class:`aisle.config.Scenario` refuses
J_b < N, so every one of the S^N is allowed and none is masked. The set is indexed without being
enumerated (:class:`Associations`): association k is k written in base S, user 0 its most
significant digit, which is the lexicographic order of the rows.
"""

from __future__ import annotations

import numpy as np

from ..config import Scenario
from .decide import TIE_RTOL, argmax_tied

__all__ = ["Associations", "associations", "all_associations", "best_index", "ENUMERATE_MAX"]

#: The largest association set :meth:`Associations.array` lays out (a guard against S^N rows).
ENUMERATE_MAX = 1 << 20


class Associations:
    """The S^N associations in lexicographic order, as an indexable sequence.

    ``assocs[k]`` is association k, an int ndarray of shape (N,) (entry i: the IRS of user i);
    ``assocs[ks]`` with an int array ``ks`` of shape (...,) gives shape (..., N);
    :meth:`index` is the inverse. Nothing of size S^N is built.

    Parameters
    ----------
    n_users, n_irs : int
        N and S.
    """

    def __init__(self, n_users: int, n_irs: int):
        if n_users < 1 or n_irs < 1:
            raise ValueError(f"n_users, n_irs: must be >= 1 (got {n_users}, {n_irs})")
        self.n_users, self.n_irs = int(n_users), int(n_irs)
        self._weights = self.n_irs ** np.arange(self.n_users - 1, -1, -1, dtype=np.int64)

    def __len__(self) -> int:
        return self.n_irs**self.n_users

    def __getitem__(self, k) -> np.ndarray:
        ks = np.asarray(k)
        if not np.issubdtype(ks.dtype, np.integer):
            raise TypeError(f"association index: must be an integer or an integer array (got {k!r})")
        if np.any((ks < 0) | (ks >= len(self))):
            raise IndexError(f"association index: must lie in [0, {len(self)}) (got {k!r})")
        return (ks[..., None] // self._weights) % self.n_irs

    def __iter__(self):
        return (self[k] for k in range(len(self)))

    def index(self, assoc) -> int | np.ndarray:
        """The index of an association (N,) (an int) or of each row of an array (..., N)."""
        a = np.asarray(assoc)
        if a.shape[-1:] != (self.n_users,) or np.any((a < 0) | (a >= self.n_irs)):
            raise ValueError(f"assoc: must hold one IRS index in [0, {self.n_irs}) per user (got {assoc!r})")
        out = a.astype(np.int64) @ self._weights
        return int(out) if out.ndim == 0 else out

    def array(self) -> np.ndarray:
        """Every association, shape (S^N, N) (refused beyond :data:`ENUMERATE_MAX` rows)."""
        if len(self) > ENUMERATE_MAX:
            raise ValueError(f"associations: {self.n_irs}^{self.n_users} = {len(self)} rows are too many to lay out")
        return self[np.arange(len(self))]


def associations(scenario: Scenario) -> Associations:
    """The association set of ``scenario`` (:class:`Associations`)."""
    return Associations(scenario.n_users, scenario.n_irs)


def all_associations(scenario: Scenario) -> np.ndarray:
    """Every association allowed by C1-C3, in lexicographic order (all S^N of them: C3 cannot bind,
    see the module docstring).

    Returns
    -------
    int ndarray, shape (S^N, N)
        Row k is an association: entry i is the IRS index of user i.
    """
    return associations(scenario).array()


def best_index(ee: np.ndarray, floor_met: np.ndarray) -> int:
    """The traversal's pick among candidate associations (docs/model.md, the traversal; with the rate floor).

    The highest slot EE among those whose powers meet the rate floor ``noma.min_rate_bps_hz``
    (P3 reports it); if none meets it, the highest EE of all (P3 then gives each candidate its best
    split without the floor). With no floor every candidate meets it, so this is the plain argmax.
    EEs within :data:`aisle.model.decide.TIE_RTOL` (relative) of the best are ties, and ties go
    to the lowest index (:func:`aisle.model.decide.argmax_tied`).

    Parameters
    ----------
    ee : ndarray, shape (K,)
        Slot EE of each candidate (bit/J/Hz).
    floor_met : bool ndarray, shape (K,)
        Whether each candidate's powers give every user at least the floor.

    Returns
    -------
    int
    """
    ee = np.asarray(ee, dtype=float)
    met = np.asarray(floor_met, dtype=bool)
    return argmax_tied(np.where(met, ee, -np.inf) if met.any() else ee, TIE_RTOL)
