"""Downlink NOMA with SIC: rates (eq. 13), decoding orders and the w matrix (C7-C9).

An *order* is a permutation of the users listing them from the one that suffers every other
user's signal (decodes first, treating all others as noise) to the one that suffers none
(cancels all). Its w matrix has w[j, i] = 1 when user j's signal stays as interference at user
i, i.e. when j comes after i in the order (docs/model.md, NOMA). C9 (p_j >= w[i, j] p_i) then says the
powers do not increase along the order.
"""

from __future__ import annotations

import math

import numpy as np

from .decide import TIE_RTOL, ascending

__all__ = [
    "LN2",
    "rates",
    "rates_w",
    "later_power",
    "sum_rate",
    "order_to_w",
    "w_to_order",
    "c9_violation",
    "order_by_gain",
]


#: ln 2: nats per bit (the solvers work in nats, rates are in bit/s/Hz).
LN2 = math.log(2.0)


def rates(gains_w: np.ndarray, powers_w: np.ndarray, order: np.ndarray, noise_w: float) -> np.ndarray:
    """Achievable rates R_i of eq. (13) for a decoding order (bit/s/Hz).

    R_i = log2(1 + p_i g_i / (g_i sum_{j after i} p_j + sigma^2)), users "after i" being those
    later in ``order``.

    Parameters
    ----------
    gains_w : ndarray, shape (..., N)
        Channel power gains |Q_i|^2 (W/W).
    powers_w : ndarray, shape (..., N)
        Transmit powers p_i (W).
    order : int ndarray, shape (..., N)
        Decoding order (see the module docstring), a permutation along the last axis.
    noise_w : float
        Noise power sigma^2 (W).

    Returns
    -------
    ndarray, shape (..., N)
        Rates in user index order (bit/s/Hz).
    """
    g, p, order = np.asarray(gains_w, float), np.asarray(powers_w, float), np.asarray(order)
    if g.ndim == p.ndim == order.ndim == 1:  # one slot: plain indexing (the solvers' hot path)
        return np.log2(1.0 + p * g / (g * later_power(p, order) + noise_w))
    g, p = np.broadcast_arrays(g, p)
    order = np.broadcast_to(order, g.shape)
    g_o = np.take_along_axis(g, order, axis=-1)
    p_o = np.take_along_axis(p, order, axis=-1)
    after = np.flip(np.cumsum(np.flip(p_o, -1), axis=-1), -1) - p_o  # powers of later users
    r_o = np.log2(1.0 + p_o * g_o / (g_o * after + noise_w))
    out = np.empty_like(r_o)
    np.put_along_axis(out, order, r_o, axis=-1)
    return out


def later_power(powers: np.ndarray, order: np.ndarray) -> np.ndarray:
    """For each user, the summed power of the users after it in ``order``: the signals that stay
    as interference at it (eq. 13), in the units of ``powers``.

    Parameters
    ----------
    powers : ndarray, shape (..., N)
    order : int ndarray, shape (..., N)

    Returns
    -------
    ndarray, shape (..., N), in user index order
    """
    powers, order = np.asarray(powers, float), np.asarray(order)
    if powers.ndim == order.ndim == 1:  # one slot: plain indexing (the solvers' hot path)
        p_o = powers[order]
        out = np.empty_like(p_o)
        out[order] = p_o.sum() - np.cumsum(p_o)
        return out
    p_o = np.take_along_axis(powers, order, axis=-1)
    tail = p_o.sum(axis=-1, keepdims=True) - np.cumsum(p_o, axis=-1)
    out = np.empty_like(tail)
    np.put_along_axis(out, order, tail, axis=-1)
    return out


def rates_w(gains_w: np.ndarray, powers_w: np.ndarray, w: np.ndarray, noise_w: float) -> np.ndarray:
    """Eq. (13) written with the w matrix: interference at i is g_i sum_j w[j, i] p_j.

    Parameters
    ----------
    gains_w, powers_w : ndarray, shape (..., N)
    w : ndarray, shape (..., N, N)
        w[j, i] in [0, 1]; the diagonal is ignored.
    noise_w : float

    Returns
    -------
    ndarray, shape (..., N)
    """
    g = np.asarray(gains_w, float)
    p = np.asarray(powers_w, float)
    w = np.asarray(w, float)
    n = g.shape[-1]
    w_off = w * (1.0 - np.eye(n))
    interference = np.einsum("...ji,...j->...i", w_off, p)
    return np.log2(1.0 + p * g / (g * interference + noise_w))


def sum_rate(gains_w: np.ndarray, powers_w: np.ndarray, order: np.ndarray, noise_w: float) -> np.ndarray:
    """Sum over users of :func:`rates` (bit/s/Hz), shape (...)."""
    return rates(gains_w, powers_w, order, noise_w).sum(axis=-1)


def order_to_w(order: np.ndarray) -> np.ndarray:
    """The w matrix of an order: w[j, i] = 1 iff j comes after i (C7, C8 hold).

    Parameters
    ----------
    order : int ndarray, shape (..., N)

    Returns
    -------
    int ndarray, shape (..., N, N)
    """
    order = np.asarray(order)
    pos = np.empty_like(order)
    np.put_along_axis(pos, order, np.broadcast_to(np.arange(order.shape[-1]), order.shape), axis=-1)
    return (pos[..., :, None] > pos[..., None, :]).astype(int)


def w_to_order(w: np.ndarray, tol: float = 1e-6) -> np.ndarray:
    """Recover the order of a w matrix; raise ValueError unless w is a strict total order.

    Parameters
    ----------
    w : ndarray, shape (N, N)
        Entries within ``tol`` of 0 or 1 (C7), w + w^T = 1 off the diagonal (C8), transitive.

    Returns
    -------
    int ndarray, shape (N,)
    """
    w = np.asarray(w, float)
    n = w.shape[0]
    if w.shape != (n, n):
        raise ValueError(f"w: must be square (got shape {w.shape})")
    off = ~np.eye(n, dtype=bool)
    wb = np.rint(w)
    if np.any(np.abs(w - wb)[off] > tol):
        raise ValueError("w: entries must be 0 or 1 (C7)")
    if np.any((wb + wb.T)[off] != 1):
        raise ValueError("w: w[i, j] + w[j, i] must be 1 (C8)")
    pos = (wb * off).sum(axis=1)  # row j counts the users j comes after: its position
    order = np.argsort(pos, kind="stable")
    if not np.array_equal(np.sort(pos), np.arange(n)):
        raise ValueError("w: not transitive, no decoding order has this w (C7-C8)")
    return order


def c9_violation(powers_w: np.ndarray, order: np.ndarray) -> np.ndarray:
    """Largest breach of C9: max over consecutive pairs of p_(later) - p_(earlier), floored at 0 (W).

    Parameters
    ----------
    powers_w : ndarray, shape (..., N)
    order : int ndarray, shape (..., N)

    Returns
    -------
    ndarray, shape (...)
        0 where powers do not increase along the order.
    """
    p_o = np.take_along_axis(np.asarray(powers_w, float), np.broadcast_to(order, np.shape(powers_w)), axis=-1)
    if p_o.shape[-1] < 2:
        return np.zeros(p_o.shape[:-1])
    return np.maximum(np.max(np.diff(p_o, axis=-1), axis=-1), 0.0)


def order_by_gain(gains_w: np.ndarray) -> np.ndarray:
    """Order by ascending gain (weakest user first), the paper's initial order (docs/model.md, P3);
    gains within :data:`aisle.model.decide.TIE_RTOL` of each other are tied and keep index order
    (:func:`aisle.model.decide.ascending`).

    Parameters
    ----------
    gains_w : ndarray, shape (..., N)

    Returns
    -------
    int ndarray, shape (..., N)
    """
    return ascending(gains_w, TIE_RTOL)
