"""Eq. (12) against the element-level model (eqs. 1-10), Theorem 1, segmentation."""

from __future__ import annotations

import numpy as np
import pytest

from aisle.model.associations import all_associations
from aisle.model.channel import composite_gain, composite_gain_explicit, gain_parts, rows_per_user, steering_vector


def random_case(scenario, rng):
    """A scenario with random users, IRSs, element counts; a random UAV position and association."""
    n = int(rng.integers(1, 5))
    n_irs = int(rng.integers(1, 4))
    users = np.column_stack([rng.uniform(0, 500, (n, 2)), rng.uniform(0, 2, n)])
    irs = np.column_stack([rng.uniform(0, 500, (n_irs, 2)), rng.uniform(5, 60, n_irs)])
    s = scenario.replace(users_xyz=users, irs_xyz=irs, rows=int(rng.integers(n, 60)), cols=int(rng.integers(1, 60)))
    uav = np.array([*rng.uniform(0, 500, 2), rng.uniform(s.z_min_m, s.z_max_m)])
    assoc = rng.integers(0, n_irs, n)
    return s, uav, assoc


def test_closed_form_equals_explicit_vectors(scenario):
    rng = np.random.default_rng(1)
    worst = 0.0
    for _ in range(60):
        s, uav, assoc = random_case(scenario, rng)
        closed = composite_gain(s, uav, assoc)
        explicit = composite_gain_explicit(s, uav, assoc)
        worst = max(worst, float(np.max(np.abs(explicit / closed - 1.0))))
    assert worst < 1e-9


def test_closed_form_uses_columns_not_rows(scenario):
    """Eq. (12) as printed has J_b J_si; with J_b != J_I only J_I J_si matches the vectors."""
    s = scenario.replace(rows=30, cols=90)
    assoc = np.array([0, 0, 1])
    uav = np.array([120.0, 300.0, 80.0])
    np.testing.assert_allclose(composite_gain(s, uav, assoc), composite_gain_explicit(s, uav, assoc), rtol=1e-9)
    direct, reflected, cross = gain_parts(s, uav, assoc)
    k = s.rows / s.cols  # the printed J_b J_si in place of J_I J_si
    printed = direct + reflected * k**2 + cross * k
    assert np.all(np.abs(printed / composite_gain_explicit(s, uav, assoc) - 1) > 1e-3)


def test_random_phases_never_beat_theorem_1(scenario):
    rng = np.random.default_rng(2)
    for _ in range(20):
        s, uav, assoc = random_case(scenario, rng)
        best = composite_gain_explicit(s, uav, assoc)
        j = rows_per_user(s, assoc)
        for _ in range(10):
            phases = [rng.uniform(0, 2 * np.pi, s.cols * j[i]) for i in range(s.n_users)]
            assert np.all(composite_gain_explicit(s, uav, assoc, phases) <= best * (1 + 1e-12))


def test_segmentation_floor(scenario):
    s = scenario.replace(rows=100)
    np.testing.assert_array_equal(rows_per_user(s, np.array([0, 0, 0])), [33, 33, 33])
    np.testing.assert_array_equal(rows_per_user(s, np.array([0, 1, 0])), [50, 100, 50])
    with pytest.raises(ValueError, match="C1-C2"):
        rows_per_user(s, np.array([0, 2, 0]))
    with pytest.raises(ValueError, match="integer"):
        rows_per_user(s, np.array([0.0, 1.0, 0.0]))


def test_direct_term_known_number(scenario):
    """UAV 100 m above a user: beta gamma/(gamma+1) / 100^2.5 = 1e-5 * (10/11) / 1e5."""
    user = scenario.users_xyz[0]
    direct, _, _ = gain_parts(scenario, user + np.array([0, 0, 100.0]), np.array([0, 0, 0]))
    assert direct[0] == pytest.approx(1e-5 * (10 / 11) / 1e5, rel=1e-12)


def test_gain_is_coherent_sum_of_amplitudes(scenario):
    """Eq. (12) is |sqrt(direct) + sqrt(reflected)|^2: cross^2 = 4 direct reflected."""
    rng = np.random.default_rng(3)
    uav = np.column_stack([rng.uniform(0, 500, (50, 2)), rng.uniform(50, 150, 50)])
    direct, reflected, cross = gain_parts(scenario, uav, np.array([1, 0, 1]))
    np.testing.assert_allclose(cross**2, 4 * direct * reflected, rtol=1e-12)


def test_reflected_term_scales_with_elements_squared(scenario):
    uav = np.array([100.0, 50.0, 90.0])
    a = np.array([0, 1, 1])
    _, r1, c1 = gain_parts(scenario.replace(cols=50), uav, a)
    _, r2, c2 = gain_parts(scenario.replace(cols=100), uav, a)
    np.testing.assert_allclose(r2 / r1, 4.0)
    np.testing.assert_allclose(c2 / c1, 2.0)


def test_batched_equals_loop(scenario):
    rng = np.random.default_rng(4)
    pos = np.column_stack([rng.uniform(0, 500, (7, 2)), rng.uniform(50, 150, 7)])
    assoc = all_associations(scenario)
    batch = composite_gain(scenario, pos[:, None, :], assoc)  # (7, K, N)
    assert batch.shape == (7, len(assoc), scenario.n_users)
    for m in range(7):
        for k, a in enumerate(assoc):
            np.testing.assert_allclose(batch[m, k], composite_gain(scenario, pos[m], a), rtol=1e-14)


def test_steering_vector_kronecker_layout():
    v = steering_vector(3, 2, 0.3, -0.2, 0.0625, 0.125)
    k = 2 * np.pi * 0.0625 / 0.125
    m, n = 2, 1  # column 2, row 1 -> flat 2 * 2 + 1
    assert v[m * 2 + n] == pytest.approx(np.exp(-1j * k * (m * 0.3 + n * -0.2)))
    np.testing.assert_allclose(np.abs(v), 1.0)


def test_nlos_monte_carlo_mean(scenario):
    """E|O|^2 = |Q|^2 + the NLoS variances beta/(d^xi (gamma+1)) and A^2 beta^2 M/(d_UR^2 d_RG^xi (gamma+1))."""
    s = scenario.replace(rows=10, cols=10)
    uav = np.array([200.0, 150.0, 60.0])
    assoc = np.array([0, 1, 0])
    rng = np.random.default_rng(5)
    draws = np.array([composite_gain_explicit(s, uav, assoc, nlos_rng=rng) for _ in range(4000)])
    los = composite_gain(s, uav, assoc)
    d_ug = np.linalg.norm(uav - s.users_xyz, axis=1)
    d_ur = np.linalg.norm(uav - s.irs_xyz[assoc], axis=1)
    d_rg = np.linalg.norm(s.irs_xyz[assoc] - s.users_xyz, axis=1)
    m = s.cols * rows_per_user(s, assoc)
    var = (s.beta / d_ug**s.pathloss_exp_ug + s.amplitude**2 * s.beta**2 * m / (d_ur**2 * d_rg**s.pathloss_exp_rg)) / (
        s.rician_ug + 1
    )
    expected = los + var
    sem = draws.std(axis=0) / np.sqrt(len(draws))
    assert np.all(np.abs(draws.mean(axis=0) - expected) < 4 * sem)
