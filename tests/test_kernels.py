"""The compiled P2 and the closed-form P3 against their references."""

from __future__ import annotations

import numpy as np
import pytest

import aisle.solvers.compiled as solvers
from aisle.analysis.studies import random_p2_state
from aisle.slot.position import dense_search, slot_ee, solve_p2
from aisle.slot.power import broadcast_optimum, solve_p3


@pytest.fixture
def tight(monkeypatch):
    """Clarabel at a 1e-9 tolerance (the reference path at its most accurate here)."""
    for key in ("tol_gap_abs", "tol_gap_rel", "tol_feas"):
        monkeypatch.setitem(solvers.CLARABEL_OPTIONS, key, 1e-9)


@pytest.mark.parametrize("model", ["paper", "exact"])
def test_the_compiled_p2_is_the_same_algorithm_solved_tightly(scenario, model, tight):
    """Oracle: the cvxpy path (every step the DPP restriction, solved by Clarabel at 1e-9). At random
    states (hidden-style: position, last velocity, association, powers, order all drawn) the two
    take the same steps and their slot EE agrees to 1e-6; the result is feasible and its EE is the
    model's at its position. (A state where Clarabel cannot reach 1e-9 in a step is no oracle: it
    reports the step inaccurate, rejects it and stops early; such states are left out, at most a
    fifth of them.)"""
    s = scenario.replace(energy_model=model)
    rng = np.random.default_rng({"paper": 21, "exact": 22}[model])
    gaps, skipped = [], 0
    for _ in range(25):
        uav, vel, assoc, powers, order = random_p2_state(s, rng)
        fast = solve_p2(s, uav, vel, assoc, powers, order, solver_mode="fast")
        ref = solve_p2(s, uav, vel, assoc, powers, order, solver_mode="cvxpy")
        assert fast.stats.rejected == 0
        if ref.stats.rejected:
            skipped += 1
            continue
        assert len(fast.history) == len(ref.history)
        gaps.append(abs(fast.ee - ref.ee) / ref.ee)
        ee, _, _ = slot_ee(s, uav, fast.position, assoc, powers, order)
        assert fast.ee == pytest.approx(float(ee), rel=1e-12)
        assert np.linalg.norm(fast.position - uav) <= s.max_step_m * (1 + 1e-9)
        assert s.z_min_m - 1e-9 <= fast.position[2] <= s.z_max_m + 1e-9
        if model == "paper":
            assert np.linalg.norm(fast.velocity_xy) >= s.v_min_mps * (1 - 1e-6)
        assert np.all(np.diff(fast.history) >= 0)
    assert skipped <= 5 and max(gaps) <= 1e-6


def test_the_compiled_p2_reaches_the_dense_search_optimum(scenario):
    rng = np.random.default_rng(23)
    for _ in range(8):
        uav, vel, assoc, powers, order = random_p2_state(scenario, rng)
        fast = solve_p2(scenario, uav, vel, assoc, powers, order)
        _, dense = dense_search(scenario, uav, assoc, powers, order)
        assert fast.ee >= dense * (1 - 0.005)


def test_the_closed_form_p3_is_the_exact_optimum(scenario):
    """Oracle: every order, each with its fixed-order optimum (DC programming). Without a rate floor
    the closed form equals it and is never below the paper's penalty SCA."""
    rng = np.random.default_rng(24)
    for n in (2, 3, 4):
        s = scenario.replace(users_xyz=np.column_stack([rng.uniform(0, 500, (n, 2)), np.zeros(n)]))
        for _ in range(15):
            g = 10 ** rng.uniform(-12.5, -9.5, n)
            opt, exact, sca = solve_p3(s, g, "optimal"), solve_p3(s, g, "exact"), solve_p3(s, g, "penalty_sca")
            assert opt.sum_rate == pytest.approx(exact.sum_rate, rel=1e-9)
            assert opt.sum_rate >= sca.sum_rate * (1 - 1e-12)
            assert opt.powers_w.sum() == pytest.approx(s.p_max_w) and opt.stats.solves == 0
            assert np.all(np.diff(opt.powers_w[opt.order]) <= 0)  # C9 along the order


def test_broadcast_optimum_serves_the_strongest_user():
    order, q = broadcast_optimum(np.array([2.0, 7.0, 7.0, 1.0]))
    assert order.tolist() == [1, 2, 0, 3] and q.tolist() == [0.0, 1.0, 0.0, 0.0]


def test_a_rate_floor_makes_optimal_use_the_penalty_sca(scenario):
    g = np.array([3e-11, 1e-10, 6e-11])
    opt = solve_p3(scenario, g, "optimal", min_rate=0.05)
    sca = solve_p3(scenario, g, "penalty_sca", min_rate=0.05)
    np.testing.assert_array_equal(opt.powers_w, sca.powers_w)
    assert opt.min_rate_met and np.all(opt.rates_bps_hz >= 0.05 - 1e-7)


#: Scenario variants where the kernels' copies of the model's formulas could part from it: the
#: other energy model, the two links' path-loss exponents unequal and off their defaults, other
#: rotor constants and speed floor.
VARIANTS = {
    "paper": {},
    "exact": {"energy_model": "exact"},
    "exponents": {"pathloss_exp_ug": 3.1, "pathloss_exp_rg": 2.4},
    "rotor": {"p0_w": 120.0, "pi_w": 60.0, "u_tip_mps": 150.0, "v0_mps": 3.5, "v_min_mps": 6.0},
}


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_the_kernels_formulas_are_the_models(scenario, variant):
    """Oracle: the model layer (eq. (15) energy, eqs. (12)-(16) slot EE) and the reference path's
    starting candidates. The P2 kernel carries its own copies of them; at random states and speeds
    (below, at and above V_min) each copy gives the model's numbers."""
    from aisle.model.channel import gain_coefficients
    from aisle.model.energy import flight_power, transmit_power
    from aisle.model.noma import later_power
    from aisle.slot.kernels import P, _candidates, _true_ee, flight_power_kernel
    from aisle.slot.position import _initial_points, _kernel_base

    s = scenario.replace(**VARIANTS[variant])
    prm = _kernel_base(s).copy()
    rng = np.random.default_rng(sorted(VARIANTS).index(variant))
    speeds = np.r_[0.0, 0.5 * s.v_min_mps, s.v_min_mps, rng.uniform(0, s.v_max_mps, 20)]
    for speed in speeds:
        vel = speed * np.array([np.cos(a := rng.uniform(0, 2 * np.pi)), np.sin(a)])
        assert flight_power_kernel(vel[0], vel[1], prm) == pytest.approx(float(flight_power(s, vel)), rel=1e-12)
    for _ in range(10):
        uav, vel, assoc, powers, order = random_p2_state(s, rng)
        coef = gain_coefficients(s, assoc)
        prm[P.P_COMM] = float(transmit_power(s, powers))
        pos = uav + rng.uniform(-1, 1, 3) * s.max_step_m / np.sqrt(3)
        ee, sr, pf = _true_ee(
            pos, uav, s.users_xyz, np.ascontiguousarray(s.irs_xyz[assoc]), coef.a, coef.b, coef.d, powers,
            later_power(powers, order), prm,
        )  # fmt: skip
        want = slot_ee(s, uav, pos, assoc, powers, order)
        np.testing.assert_allclose([ee, sr, pf], [float(w) for w in want], rtol=1e-12)
        for pv in (None, vel, np.zeros(2)):
            for warm in (None, pos):
                got = _candidates(
                    uav, np.zeros(2) if pv is None else pv, pv is not None,
                    np.zeros(3) if warm is None else warm, warm is not None, prm,
                )  # fmt: skip
                ref = _initial_points(s, uav, pv)
                if warm is not None:
                    ref = np.vstack([warm[None, :], ref])
                np.testing.assert_allclose(got, ref, rtol=0, atol=1e-9)
