"""P3: the exact oracle, the paper's penalty SCA against it, fixed-order power against a grid."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from aisle.model.noma import c9_violation, rates
from aisle.model.verify import verify
from aisle.slot.power import ZETAS, project_to_order, solve_p3


def scenario_n(scenario, n, rng):
    return scenario.replace(users_xyz=np.column_stack([rng.uniform(0, 500, (n, 2)), np.zeros(n)]))


def random_gains(rng, n, lo=-12.5, hi=-9.5):
    return 10 ** rng.uniform(lo, hi, n)


def assert_feasible(s, res):
    """C9-C11 through the project's verifier (a one-slot run at a fixed position)."""
    n = s.n_users
    pos = np.vstack([s.start_xyz, s.start_xyz])
    rep = verify(s, pos, np.zeros((1, n), dtype=int), res.order[None, :], res.powers_w[None, :])
    assert rep.ok, str(rep)


def test_exact_is_degraded_broadcast_optimum(scenario):
    """min_rate = 0: all power to the strongest user, placed first; sum rate log2(1 + g_max P / sigma^2)."""
    rng = np.random.default_rng(0)
    for n in (2, 3, 4):
        s = scenario_n(scenario, n, rng)
        for _ in range(15):
            g = random_gains(rng, n)
            res = solve_p3(s, g, "exact", min_rate=0.0)
            strongest = int(np.argmax(g))
            assert res.sum_rate == pytest.approx(math.log2(1 + g.max() * s.p_max_w / s.noise_w), rel=1e-7)
            assert res.order[0] == strongest
            assert res.powers_w[strongest] == pytest.approx(s.p_max_w, rel=1e-6)
            assert_feasible(s, res)


def test_exact_beats_brute_force_grid(scenario):
    """Every order and a power grid (step p_max/60) never beat the oracle."""
    rng = np.random.default_rng(1)
    steps = 60
    for n, r_min in ((2, 0.0), (3, 0.0), (2, 0.2), (3, 0.1)):
        s = scenario_n(scenario, n, rng)
        grid = np.array([c for c in itertools.product(range(steps + 1), repeat=n) if sum(c) == steps]) / steps
        for _ in range(4):
            g = random_gains(rng, n, -11, -9)
            res = solve_p3(s, g, "exact", min_rate=r_min)
            gam = g * s.p_max_w / s.noise_w
            best = -np.inf
            for order in itertools.permutations(range(n)):
                order = np.array(order)
                ok = c9_violation(grid, order) <= 1e-12
                r = rates(gam, grid[ok], order, 1.0)
                if r_min > 0:
                    r = r[np.all(r >= r_min, axis=1)]
                if len(r):
                    best = max(best, r.sum(axis=1).max())
            if np.isfinite(best):
                assert res.min_rate_met
                assert res.sum_rate >= best - 1e-9


def test_penalty_sca_against_exact(scenario):
    """The paper's method from the paper's initial point, 200 random gain vectors, N in {2, 3, 4}."""
    rng = np.random.default_rng(2)
    gaps = []
    for n in (2, 3, 4):
        s = scenario_n(scenario, n, rng)
        for _ in range(67 if n < 4 else 66):
            g = random_gains(rng, n)
            sca = solve_p3(s, g, "penalty_sca")
            exact = solve_p3(s, g, "exact")
            assert sca.sum_rate <= exact.sum_rate * (1 + 1e-7)
            gaps.append(1 - sca.sum_rate / exact.sum_rate)
            assert_feasible(s, sca)
    gaps = np.array(gaps)
    assert len(gaps) == 200
    assert np.median(gaps) < 1e-4 and np.percentile(gaps, 90) < 1e-3 and gaps.max() < 0.01


def test_penalty_objective_never_decreases_within_a_level(scenario):
    rng = np.random.default_rng(3)
    s = scenario_n(scenario, 4, rng)
    for _ in range(20):
        res = solve_p3(s, random_gains(rng, 4), "penalty_sca")
        h, z = np.array(res.history), np.array(res.history_zeta)
        for zeta in set(z):
            hz = h[z == zeta]
            assert np.all(np.diff(hz) >= -1e-9 * np.maximum(1, np.abs(hz[1:])))
        assert set(z) <= set(ZETAS)


def test_fixed_order_against_grid(scenario):
    rng = np.random.default_rng(4)
    steps = 200
    for n in (2, 3):
        s = scenario_n(scenario, n, rng)
        grid = np.array([c for c in itertools.product(range(steps + 1), repeat=n) if sum(c) == steps]) / steps
        for _ in range(6):
            g = random_gains(rng, n, -11.5, -9.5)
            order = rng.permutation(n)
            res = solve_p3(s, g, "fixed_order", order=order)
            np.testing.assert_array_equal(res.order, order)
            gam = g * s.p_max_w / s.noise_w
            ok = c9_violation(grid, order) <= 1e-12
            best = rates(gam, grid[ok], order, 1.0).sum(axis=1).max()
            assert res.sum_rate >= best - 1e-9
            assert res.sum_rate <= best + 0.01  # the grid is fine enough to be close
            assert_feasible(s, res)


def test_ascending_order_optimum_is_equal_powers(scenario):
    """With C9 and the weakest user first, every tail sum is largest at equal powers."""
    s = scenario
    g = np.array([1e-11, 3e-11, 8e-11])
    res = solve_p3(s, g, "fixed_order", order=np.array([0, 1, 2]))
    np.testing.assert_allclose(res.powers_w, s.p_max_w / 3, rtol=1e-5)


def test_min_rate_met_when_feasible(scenario):
    rng = np.random.default_rng(5)
    s = scenario_n(scenario, 3, rng)
    met = 0
    for _ in range(15):
        g = random_gains(rng, 3, -10.5, -9)
        exact = solve_p3(s, g, "exact", min_rate=0.3)
        for method in ("exact", "penalty_sca"):
            res = solve_p3(s, g, method, min_rate=0.3)
            if exact.min_rate_met:
                assert res.min_rate_met, method
                assert np.all(res.rates_bps_hz >= 0.3 - 1e-6)
                met += 1
            assert_feasible(s, res)
        if exact.min_rate_met:
            # the floor costs sum rate against the unconstrained optimum
            assert exact.sum_rate <= solve_p3(s, g, "exact", min_rate=0.0).sum_rate + 1e-9
    assert met > 0


def test_infeasible_floor_is_reported_and_falls_back(scenario):
    g = np.array([1e-12, 2e-12, 3e-12])  # SNR far too low for 5 bit/s/Hz each
    for method in ("exact", "penalty_sca", "fixed_order"):
        res = solve_p3(scenario, g, method, min_rate=5.0)
        assert not res.min_rate_met
        assert np.all(np.isfinite(res.powers_w)) and np.isfinite(res.sum_rate)
        assert_feasible(scenario, res)
    fallback = solve_p3(scenario, g, "exact", min_rate=5.0)
    assert fallback.sum_rate == pytest.approx(solve_p3(scenario, g, "exact", min_rate=0.0).sum_rate)


def test_project_to_order():
    rng = np.random.default_rng(6)
    for _ in range(50):
        q = rng.uniform(0, 1, 4)
        order = rng.permutation(4)
        p = project_to_order(q, order)
        assert p.sum() == pytest.approx(1.0) and np.all(p >= 0)
        assert np.all(np.diff(p[order]) <= 1e-15)


def test_bad_arguments(scenario):
    with pytest.raises(ValueError, match="method"):
        solve_p3(scenario, np.ones(3) * 1e-11, "greedy")
    with pytest.raises(ValueError, match="gains_w"):
        solve_p3(scenario, np.array([1e-11, -1.0, 1e-11]))
    with pytest.raises(ValueError, match="order"):
        solve_p3(scenario, np.ones(3) * 1e-11, "fixed_order", order=np.array([0, 0, 1]))
    with pytest.raises(ValueError, match="init"):
        solve_p3(scenario, np.ones(3) * 1e-11, init=(np.array([2, 2, 0]), np.full(3, 0.03)))


def test_the_default_start_is_the_weakest_user_first(scenario):
    """Oracle: the paper's initial order written by hand (users by ascending gain, the weakest
    decoded first) and equal powers. Without an order, fixed_order keeps that one, and the
    penalty SCA's first iterate is the one it makes from that start; the reversed order (strongest
    first) gives other numbers, so a default that reversed it would be seen."""
    rng = np.random.default_rng(5)
    for _ in range(5):
        s = scenario_n(scenario, 3, rng)
        gains = random_gains(rng, 3)
        by_hand = np.array(sorted(range(3), key=lambda i: gains[i]))  # ascending gain
        fixed = solve_p3(s, gains, "fixed_order")
        assert fixed.order.tolist() == by_hand.tolist()
        assert np.array_equal(fixed.powers_w, solve_p3(s, gains, "fixed_order", order=by_hand).powers_w)
        reversed_ = solve_p3(s, gains, "fixed_order", order=by_hand[::-1])
        assert not np.array_equal(fixed.powers_w, reversed_.powers_w)
        equal = np.full(3, s.p_max_w / 3)
        sca = solve_p3(s, gains, "penalty_sca")
        assert sca.history[0] == solve_p3(s, gains, "penalty_sca", init=(by_hand, equal)).history[0]
        assert sca.history[0] != solve_p3(s, gains, "penalty_sca", init=(by_hand[::-1], equal)).history[0]


@pytest.mark.parametrize("n", [4, 5, 6])
def test_penalty_sca_with_a_floor_against_exact_up_to_six_users(scenario, n):
    """Past the paper's 3 users, where the oracle still enumerates every order (N! <= 720): with a
    floor the penalty SCA is a local method and meets every floor here. Its gaps on these 8 gain
    vectors per N depend on how each convex step is solved: the fast path's medians 0 %, 0.6 % and
    1.9 % (N = 4, 5, 6), at most 4.3 %; cvxpy's path (CI runs both) medians 0 %, 0.5 % and 1.2 %,
    at most 18.6 % (N = 6, the first vector; docs/model.md, P3)."""
    rng = np.random.default_rng(40 + n)
    s = scenario_n(scenario, n, rng)
    gaps = []
    for k in range(8):
        g = random_gains(rng, n, -11, -9.5)
        r_min = (0.01, 0.05)[k % 2]
        exact = solve_p3(s, g, "exact", min_rate=r_min)
        sca = solve_p3(s, g, "penalty_sca", min_rate=r_min)
        assert exact.min_rate_met and sca.min_rate_met
        assert sca.sum_rate <= exact.sum_rate * (1 + 1e-7)
        gaps.append(1 - sca.sum_rate / exact.sum_rate)
        assert_feasible(s, sca)
    assert np.median(gaps) < 0.03 and max(gaps) < 0.2


@pytest.mark.parametrize("n", [7, 8])
def test_penalty_sca_past_six_users(scenario, n):
    """No oracle enumerates 7! or 8! orders here. Without a floor the closed form's
    log2(1 + gamma_max) is the sum capacity: the penalty SCA never exceeds it and reached it in 6 of
    these 6 draws on the fast path, 5 of 6 on cvxpy's (1.2 % below in the other). With a floor the
    swap-search start meets it and the result is feasible."""
    rng = np.random.default_rng(30 + n)
    s = scenario_n(scenario, n, rng)
    reached = 0
    for _ in range(3):
        g = random_gains(rng, n)
        sca = solve_p3(s, g, "penalty_sca", min_rate=0.0)
        capacity = math.log2(1 + g.max() * s.p_max_w / s.noise_w)
        assert capacity * (1 - 0.02) <= sca.sum_rate <= capacity * (1 + 1e-7)
        reached += sca.sum_rate >= capacity * (1 - 1e-6)
        assert_feasible(s, sca)
    assert reached >= 2
    g = random_gains(rng, n, -11, -9.5)
    floored = solve_p3(s, g, "penalty_sca", min_rate=0.05)
    assert floored.min_rate_met
    assert floored.rates_bps_hz.min() >= 0.05 - 1e-7
    assert_feasible(s, floored)
