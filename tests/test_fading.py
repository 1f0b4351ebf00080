"""Rician fading around a design (aisle/model/fading.py): the NLoS power against the element-level
model, the outage against the noncentral chi-square law, and the LoS limit."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from aisle.model.channel import composite_gain, composite_gain_explicit
from aisle.model.fading import draw_gains, faded_episode, nlos_variance


@pytest.fixture(scope="module")
def small(scenario):
    """10 x 10 elements; the two links with different Rician factors and path-loss exponents."""
    return scenario.replace(rows=10, cols=10, rician_ug=4.0, rician_rg=20.0, pathloss_exp_ug=2.2, pathloss_exp_rg=2.8)


def test_the_nlos_power_is_the_element_level_models(small):
    """Oracle: E|O|^2 of eqs. (1)-(8) drawn element by element (CN(0, 1) per element) is the LoS
    gain plus v; and the faded draws of :func:`draw_gains` have that mean and the variance of
    |mu + w|^2, v^2 + 2 mu^2 v."""
    uav = np.array([200.0, 150.0, 60.0])
    assoc = np.array([0, 1, 0])
    rng = np.random.default_rng(11)
    element_level = np.array([composite_gain_explicit(small, uav, assoc, nlos_rng=rng) for _ in range(4000)])
    los = composite_gain(small, uav, assoc)
    v = nlos_variance(small, uav, assoc)
    sem = element_level.std(axis=0) / np.sqrt(len(element_level))
    assert np.all(np.abs(element_level.mean(axis=0) - (los + v)) < 4 * sem)
    fast = draw_gains(small, uav[None], assoc[None], 20000, np.random.default_rng(3))[:, 0]
    assert np.all(np.abs(fast.mean(axis=0) - (los + v)) < 4 * fast.std(axis=0) / np.sqrt(len(fast)))
    np.testing.assert_allclose(fast.var(axis=0), v**2 + 2 * los * v, rtol=0.05)


def test_the_outage_follows_the_noncentral_chi_square_law(small):
    """Oracle: P(|O|^2 < x) = ncx2(df=2, nc=2 mu^2 / v).cdf(2 x / v), at a threshold near the
    median, for each user."""
    uav = np.array([320.0, 60.0, 90.0])
    assoc = np.array([1, 1, 0])
    g = draw_gains(small, uav[None], assoc[None], 40000, np.random.default_rng(8))[:, 0]
    los, v = composite_gain(small, uav, assoc), nlos_variance(small, uav, assoc)
    for i in range(small.n_users):
        x = np.median(g[:, i]) * 0.8
        want = stats.ncx2(df=2, nc=2 * los[i] / v[i]).cdf(2 * x / v[i])
        assert np.mean(g[:, i] < x) == pytest.approx(want, abs=4 * np.sqrt(want * (1 - want) / len(g)))


def test_the_faded_episode_tends_to_the_designed_one_as_the_k_factor_grows(tiny):
    """Oracle: each gamma's designed episode (the per-slot greedy run, solved on the LoS channel of
    that gamma, whose LoS parts carry sqrt(gamma / (gamma + 1))): under NLoS draws its mean total
    EE moves towards the episode's own total EE as gamma grows, within 1e-4 at 60 dB, and the
    draws spread less."""
    from aisle.schemes import run_scheme

    _, scenario, lcfg = tiny
    gaps, spreads = [], []
    for gamma_db in (0.0, 10.0, 30.0, 60.0):
        g = 10 ** (gamma_db / 10)
        sc = scenario.replace(rician_ug=g, rician_rg=g)
        ep = run_scheme("upper_bound", sc, lcfg, 0).episode
        power = ep.flight_power_w + ep.transmit_power_w
        np.testing.assert_allclose(ep.rates_bps_hz.sum(axis=1) / power, ep.ee, rtol=1e-9)  # the slot EE's parts
        out = faded_episode(
            sc, ep.positions[1:], ep.assoc, ep.order, ep.powers_w, power, 400, np.random.default_rng(1), 1.0
        )
        gaps.append(abs(out["total_ee"].mean() / ep.total_ee - 1.0))
        spreads.append(out["total_ee"].std() / ep.total_ee)
    assert gaps[-1] < 1e-4 and spreads[-1] < 1e-3
    assert spreads[0] > spreads[1] > spreads[2] > spreads[3]
    assert gaps[0] > gaps[2] > gaps[3]


def test_the_design_channel_is_the_los_part_scaled_by_the_k_factor(small):
    """With gamma -> infinity the drawn gains are the LoS gain (no NLoS power left) and v -> 0."""
    sc = small.replace(rician_ug=1e9, rician_rg=1e9)
    uav = np.array([100.0, 400.0, 120.0])
    assoc = np.array([0, 0, 1])
    assert np.all(nlos_variance(sc, uav, assoc) < 1e-9 * composite_gain(sc, uav, assoc))
    g = draw_gains(sc, uav[None], assoc[None], 10, np.random.default_rng(0))[:, 0]
    np.testing.assert_allclose(g, np.broadcast_to(composite_gain(sc, uav, assoc), g.shape), rtol=1e-3)


def test_the_outage_counts_the_served_users_only(small):
    """Oracle: one user served a slot with all the power and no interference, so its rate is
    log2(1 + p g / sigma^2) and it is in outage when g < (2^R_min - 1) sigma^2 / p: the outage is
    the ncx2 probability of that, averaged over the slots; the unserved users, rate 0, never count."""
    positions = np.array([[200.0, 150.0, 60.0], [260.0, 40.0, 80.0]])
    assoc = np.array([[0, 1, 0], [1, 1, 0]])
    p = small.p_max_w
    powers = np.array([[p, 0.0, 0.0], [0.0, 0.0, p]])
    order = np.array([[1, 2, 0], [0, 1, 2]])
    r_min = 0.3  # outage near one half at these positions (SNR about -6 and -9 dB)
    out = faded_episode(
        small, positions, assoc, order, powers, np.full(2, 200.0), 20000, np.random.default_rng(4), r_min
    )
    x = (2**r_min - 1) * small.noise_w / p
    want = []
    for t, user in ((0, 0), (1, 2)):
        los, v = composite_gain(small, positions[t], assoc[t])[user], nlos_variance(small, positions[t], assoc[t])[user]
        want.append(stats.ncx2(df=2, nc=2 * los / v).cdf(2 * x / v))
    assert out["outage"].mean() == pytest.approx(np.mean(want), abs=0.01)
    assert np.all(out["rates"][:, 0, 1:] == 0.0) and np.all(out["rates"][:, 1, :2] == 0.0)
