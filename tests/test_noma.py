"""Eq. (13), the order <-> w correspondence (C7, C8) and C9."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from aisle.model.noma import c9_violation, order_by_gain, order_to_w, rates, rates_w, sum_rate, w_to_order

NOISE = 1e-11


def test_two_user_known_rates():
    g = np.array([2e-12, 5e-12])
    p = np.array([0.07, 0.03])
    r = rates(g, p, np.array([0, 1]), NOISE)  # user 0 suffers user 1; user 1 suffers nobody
    assert r[0] == pytest.approx(math.log2(1 + 0.07 * 2e-12 / (2e-12 * 0.03 + NOISE)), rel=1e-12)
    assert r[1] == pytest.approx(math.log2(1 + 0.03 * 5e-12 / NOISE), rel=1e-12)
    r_rev = rates(g, p, np.array([1, 0]), NOISE)
    assert r_rev[0] == pytest.approx(math.log2(1 + 0.07 * 2e-12 / NOISE), rel=1e-12)


def test_rates_equal_w_form_for_every_order():
    rng = np.random.default_rng(0)
    for n in (1, 2, 3, 4):
        g = rng.uniform(1e-12, 1e-10, n)
        p = rng.dirichlet(np.ones(n)) * 0.1
        for order in itertools.permutations(range(n)):
            order = np.array(order)
            np.testing.assert_allclose(rates(g, p, order, NOISE), rates_w(g, p, order_to_w(order), NOISE), rtol=1e-12)


def test_equal_gains_sum_rate_is_single_user_capacity():
    """With equal gains SIC telescopes: sum rate = log2(1 + g P / sigma^2) for any split and order."""
    rng = np.random.default_rng(1)
    g = np.full(4, 3e-12)
    for _ in range(20):
        p = rng.dirichlet(np.ones(4)) * 0.1
        order = rng.permutation(4)
        assert sum_rate(g, p, order, NOISE) == pytest.approx(math.log2(1 + 3e-12 * 0.1 / NOISE), rel=1e-12)


def test_rates_batched():
    rng = np.random.default_rng(2)
    g = rng.uniform(1e-12, 1e-10, (5, 6, 3))
    p = rng.dirichlet(np.ones(3), (5, 6)) * 0.1
    order = order_by_gain(g)
    out = rates(g, p, order, NOISE)
    for a in range(5):
        for b in range(6):
            np.testing.assert_allclose(out[a, b], rates(g[a, b], p[a, b], order[a, b], NOISE))


def test_order_w_round_trip():
    for order in itertools.permutations(range(4)):
        w = order_to_w(np.array(order))
        assert np.all(w + w.T == 1 - np.eye(4))  # C8
        assert w[order[-1]].sum() == 3  # the last user's signal stays at all others
        np.testing.assert_array_equal(w_to_order(w), order)


def test_w_to_order_rejects_non_orders():
    with pytest.raises(ValueError, match="C7"):
        w_to_order(np.array([[0, 0.5], [0.5, 0]]))
    with pytest.raises(ValueError, match="C8"):
        w_to_order(np.array([[0, 1], [1, 0]]))
    cyclic = np.array([[0, 1, 0], [0, 0, 1], [1, 0, 0]])  # 0 after 1 after 2 after 0
    with pytest.raises(ValueError, match="transitive"):
        w_to_order(cyclic)


def test_c9_violation():
    order = np.array([2, 0, 1])
    assert c9_violation(np.array([0.03, 0.02, 0.05]), order) == 0.0  # 0.05 >= 0.03 >= 0.02
    assert c9_violation(np.array([0.06, 0.01, 0.03]), order) == pytest.approx(0.03)


def test_order_by_gain_weakest_first():
    np.testing.assert_array_equal(order_by_gain(np.array([3.0, 1.0, 2.0])), [1, 2, 0])
