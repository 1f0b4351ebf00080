"""The C1-C11 constraint verifier of problem P0 (eq. 16).

Every trajectory and allocation a scheme produces is run through :func:`verify`, which checks
the paper's own variables (alpha, L, w, p) and reports which constraint failed, where, and by
how much.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..config import Scenario
from .noma import order_to_w

__all__ = ["Violation", "Report", "verify", "ConstraintError"]


class ConstraintError(AssertionError):
    """Raised by :meth:`Report.raise_if_failed`."""


@dataclasses.dataclass(frozen=True)
class Violation:
    """One broken constraint.

    Attributes
    ----------
    constraint : str
        "C1" ... "C11", or "shape" for malformed input.
    slot : int or None
        Slot index t (0-based), None when not slot-specific.
    amount : float
        How far past the bound (the unit of the constraint: 1 for binary ones, m, W).
    detail : str
    """

    constraint: str
    slot: int | None
    amount: float
    detail: str


@dataclasses.dataclass
class Report:
    """Outcome of :func:`verify`. ``ok`` is True when no constraint failed."""

    violations: list[Violation]

    @property
    def ok(self) -> bool:
        return not self.violations

    def failed(self) -> list[str]:
        """Names of the failed constraints, sorted, each once."""
        return sorted({v.constraint for v in self.violations}, key=lambda c: (len(c), c))

    def worst(self, constraint: str) -> float:
        """Largest breach of one constraint (0 if it holds)."""
        return max((v.amount for v in self.violations if v.constraint == constraint), default=0.0)

    def __str__(self) -> str:
        if self.ok:
            return "C1-C11 hold"
        return "; ".join(
            f"{c} fails by {self.worst(c):.3g} (" + next(v.detail for v in self.violations if v.constraint == c) + ")"
            for c in self.failed()
        )

    def raise_if_failed(self) -> None:
        if not self.ok:
            raise ConstraintError(str(self))


def verify(
    scenario: Scenario,
    positions_xyz: np.ndarray,
    assoc: np.ndarray,
    decoding: np.ndarray,
    powers_w: np.ndarray,
    tol: float = 1e-6,
) -> Report:
    """Check C1-C11 of P0 for a run of T slots.

    Parameters
    ----------
    scenario : Scenario
    positions_xyz : ndarray, shape (T+1, 3)
        L[0] (the start, C5) then the UAV position of each slot (m).
    assoc : ndarray, shape (T, N) int, or (T, S, N) alpha in {0, 1}
        IRS index of each user per slot, or the paper's alpha.
    decoding : ndarray, shape (T, N) int, or (T, N, N)
        Decoding orders (see :mod:`aisle.model.noma`), or the paper's w with w[j, i] = 1 when j's
        signal stays at i.
    powers_w : ndarray, shape (T, N)
        Transmit powers (W).
    tol : float
        Relative tolerance: of tau V_max for C4, of the altitude range for C5-C6, of p_max for
        C9-C11, absolute for the binary constraints.

    Returns
    -------
    Report
    """
    out: list[Violation] = []
    pos = np.asarray(positions_xyz, dtype=float)
    p = np.asarray(powers_w, dtype=float)
    n, n_irs = scenario.n_users, scenario.n_irs
    if pos.ndim != 2 or pos.shape[1] != 3 or p.ndim != 2 or p.shape[1] != n or pos.shape[0] != p.shape[0] + 1:
        return Report(
            [
                Violation(
                    "shape",
                    None,
                    float("nan"),
                    f"positions must be (T+1, 3) and powers (T, {n}); got {pos.shape}, {p.shape}",
                )
            ]
        )
    t_slots = p.shape[0]

    alpha = _as_alpha(np.asarray(assoc), n_irs, n, t_slots, out)
    w = _as_w(np.asarray(decoding), n, t_slots, out)
    if alpha is None or w is None:
        return Report(out)

    def add(name: str, amounts: np.ndarray, detail: str) -> None:
        amounts = np.asarray(amounts, float)
        for t in np.flatnonzero(~(amounts <= 0)):  # NaN counts as a failure
            out.append(Violation(name, int(t), float(amounts[t]), detail))

    # C1: alpha binary; C2: one IRS per user; C3: users per IRS <= J_b
    add("C1", np.max(np.abs(alpha - np.rint(alpha)), axis=(1, 2)) - tol, "alpha must be 0 or 1")
    add("C2", np.max(np.abs(alpha.sum(axis=1) - 1.0), axis=1) - tol, "each user needs exactly one IRS")
    add("C3", np.max(alpha.sum(axis=2), axis=1) - scenario.rows - tol, f"users per IRS <= J_b = {scenario.rows}")
    # C4: ||L[t+1] - L[t]|| <= tau V_max
    step = np.linalg.norm(np.diff(pos, axis=0), axis=1)
    add("C4", step - scenario.max_step_m * (1.0 + tol), f"move <= tau V_max = {scenario.max_step_m:g} m")
    # C5: L[0] = L_0
    z_scale = scenario.z_max_m - scenario.z_min_m
    err0 = np.linalg.norm(pos[0] - scenario.start_xyz)
    if not err0 <= tol * z_scale:
        out.append(Violation("C5", None, float(err0), f"L[0] must be {scenario.start_xyz.tolist()}"))
    # C6: Z_min <= z <= Z_max, for every slot's position
    z = pos[1:, 2]
    add(
        "C6",
        np.maximum(scenario.z_min_m - z, z - scenario.z_max_m) - tol * z_scale,
        f"altitude in [{scenario.z_min_m:g}, {scenario.z_max_m:g}] m",
    )
    # C7: w binary; C8: w_ij + w_ji = 1 (and transitive, so that w is a decoding order)
    off = ~np.eye(n, dtype=bool)
    add("C7", np.max(np.where(off, np.abs(w - np.rint(w)), 0.0), axis=(1, 2)) - tol, "w must be 0 or 1")
    add(
        "C8",
        np.max(np.where(off, np.abs(w + np.swapaxes(w, 1, 2) - 1.0), 0.0), axis=(1, 2)) - tol,
        "w[i, j] + w[j, i] = 1",
    )
    wb = np.rint(w) * off
    ranks = np.sort(wb.sum(axis=2), axis=1)
    add("C8", np.where(np.all(ranks == np.arange(n), axis=1), 0.0, 1.0), "w must be a total order (transitive)")
    # C9: p_j >= w[i, j] p_i for all i != j (w[i, j] = 1: i's signal stays at j)
    p_scale = tol * scenario.p_max_w
    c9 = np.where(off, w * p[:, :, None] - p[:, None, :], -np.inf).max(axis=(1, 2))
    add("C9", c9 - p_scale, "a user who suffers another's signal gets at least its power")
    # C10: sum_i p_i = p_max; C11: p_i >= 0
    add("C10", np.abs(p.sum(axis=1) - scenario.p_max_w) - p_scale, f"sum of powers = p_max = {scenario.p_max_w:g} W")
    add("C11", np.max(-p, axis=1) - p_scale, "powers >= 0")
    return Report(out)


def _as_alpha(assoc: np.ndarray, n_irs: int, n: int, t_slots: int, out: list) -> np.ndarray | None:
    if assoc.shape == (t_slots, n):
        if not np.issubdtype(assoc.dtype, np.integer):
            out.append(Violation("C1", None, 1.0, "assoc must hold integer IRS indices"))
            return None
        alpha = (assoc[:, None, :] == np.arange(n_irs)[None, :, None]).astype(float)
        return alpha  # an index outside [0, S) leaves its column empty: C2 catches it
    if assoc.shape == (t_slots, n_irs, n):
        return assoc.astype(float)
    out.append(Violation("shape", None, float("nan"), f"assoc must be (T, N) or (T, S, N); got {assoc.shape}"))
    return None


def _as_w(decoding: np.ndarray, n: int, t_slots: int, out: list) -> np.ndarray | None:
    if decoding.shape == (t_slots, n):
        if not np.issubdtype(decoding.dtype, np.integer):
            out.append(Violation("C7", None, 1.0, "orders must hold integer user indices"))
            return None
        is_perm = np.all(np.sort(decoding, axis=1) == np.arange(n), axis=1)
        for t in np.flatnonzero(~is_perm):
            out.append(Violation("C8", int(t), 1.0, "order must be a permutation of the users"))
        # a non-permutation row is reported above and checked as the identity order below
        return order_to_w(np.where(is_perm[:, None], decoding, np.arange(n))).astype(float)
    if decoding.shape == (t_slots, n, n):
        return decoding.astype(float)
    out.append(Violation("shape", None, float("nan"), f"decoding must be (T, N) or (T, N, N); got {decoding.shape}"))
    return None
