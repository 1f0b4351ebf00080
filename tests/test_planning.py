"""The trajectory-level scheme: its starts, its convex restriction, and what it reaches."""

from __future__ import annotations

import numpy as np
import pytest

from aisle.config import load_configs
from aisle.model.energy import flight_power
from aisle.model.episode import Episode
from aisle.model.noma import LN2
from aisle.planning.planner import circle_start, initial_allocation, position_chain, position_step
from aisle.schemes import run_scheme
from aisle.slot.position import whole_trajectory_problem
from aisle.solvers.compiled import SolveStats

from .conftest import PARAMS


def _configs(scenario, tmp_path, **learning):
    c = load_configs(
        PARAMS,
        {
            "learning.expert_dir": str(tmp_path),
            "learning.workers": 1,
            **{f"learning.{k}": v for k, v in learning.items()},
        },
    )
    return c.learning, c.planning


def test_circle_start_flies_there_and_circles(scenario):
    sc = scenario.replace(slots=120)
    pos = circle_start(sc, 1, 32.0)
    moves = np.diff(pos, axis=0)
    assert np.all(np.linalg.norm(moves, axis=1) <= sc.max_step_m + 1e-9)  # C4
    assert np.all((pos[1:, 2] >= sc.z_min_m) & (pos[1:, 2] <= sc.z_max_m))  # C6
    speed = np.hypot(moves[:, 0], moves[:, 1]) / sc.slot_s
    assert np.all((speed >= sc.v_min_mps - 1e-9) & (speed <= sc.v_max_mps + 1e-9))
    to_user = np.hypot(*(pos[-40:, :2] - sc.users_xyz[1, :2]).T)
    np.testing.assert_allclose(to_user, 32.0, rtol=1e-9)  # circling
    np.testing.assert_allclose(pos[-40:, 2], sc.z_min_m)
    np.testing.assert_allclose(speed[-40:], 10.37, atol=0.05)  # about v*


def test_the_whole_trajectory_restriction_is_a_lower_bound(scenario):
    """One position step: the true total (sum_t R_t / P_t, nats per P0 + Pi) at the new positions
    is at least the convex surrogate's value there (quadratic transform of the lower bounds), and
    the step raises the true total."""
    sc = scenario.replace(slots=10)
    stats = SolveStats()
    start = initial_allocation(sc, circle_start(sc, 1, 32.0), stats)
    p_ref = sc.p0_w + sc.pi_w
    ev = Episode.evaluate(sc, start.positions, start.assoc, start.order, start.powers_w)
    y = np.sqrt(ev.sum_rate * LN2) / ((ev.flight_power_w + ev.transmit_power_w) / p_ref)
    new = position_step(sc, start, stats, max_iter=1, tol=0.0, chained=False)
    assert stats.rejected == 0 and new.total_ee > start.total_ee * 1.001
    surrogate = whole_trajectory_problem(10, 3, "paper").problem.value
    # the surrogate leaves out the constant parts of the power: P0 and P_M
    lower = surrogate - np.sum(y**2 * (sc.p0_w + ev.transmit_power_w) / p_ref)
    nev = Episode.evaluate(sc, new.positions, new.assoc, new.order, new.powers_w)
    true = np.sum(nev.sum_rate * LN2 / ((nev.flight_power_w + nev.transmit_power_w) / p_ref))
    assert true >= lower - 1e-6 * abs(true)


def _recompute_total(sc, ep):
    """The total EE from the element-level channel (steering vectors, eqs. 1-10), the rates
    written with the w matrix (eq. 13 with C7-C8), and the flight power: independent of the
    closed form the planner uses."""
    from aisle.model.channel import composite_gain_explicit
    from aisle.model.noma import order_to_w, rates_w

    total = 0.0
    for t in range(ep.slots):
        g = composite_gain_explicit(sc, ep.positions[t + 1], ep.assoc[t])
        r = rates_w(g, ep.powers_w[t], order_to_w(ep.order[t]), sc.noise_w)
        v = (ep.positions[t + 1, :2] - ep.positions[t, :2]) / sc.slot_s
        total += r.sum() / (float(flight_power(sc, v)) + sc.eta * ep.powers_w[t].sum())
    return total


@pytest.mark.slow
def test_planned_beats_the_hand_plan_on_the_default_scenario(scenario, tmp_path):
    """Issue 8: a plan written by hand (fly at 20 m/s to 50 m above user 1, circle it) gives 3.19
    bit/J/Hz over 200 slots, twice the per-slot greedy optimum's 1.60."""
    lc, pc = _configs(scenario, tmp_path)
    planned = run_scheme("planned", scenario, lc, planning=pc)
    greedy = run_scheme("upper_bound", scenario, lc)
    ep = planned.episode
    assert ep.verify(scenario).ok
    assert _recompute_total(scenario, ep) == pytest.approx(ep.total_ee, rel=1e-9)
    assert ep.total_ee >= 3.19
    assert greedy.episode.total_ee == pytest.approx(1.606, abs=0.01)
    assert ep.total_ee >= 2 * greedy.episode.total_ee


VARIANTS = {
    "50 x 50 elements": {"rows": 50, "cols": 50},
    "250 x 250 elements": {"rows": 250, "cols": 250},
    "30 dBm": {"p_max_w": 1.0},
    "start (0, 0)": {"start_xyz": [0.0, 0.0, 100.0]},
    "start (0, 500)": {"start_xyz": [0.0, 500.0, 100.0]},
    "start (500, 0)": {"start_xyz": [500.0, 0.0, 100.0]},
    "start (500, 500)": {"start_xyz": [500.0, 500.0, 100.0]},
    "4 users, 3 IRSs": {
        "users_xyz": [[100.0, 400.0, 0.0], [400.0, 400.0, 0.0], [300.0, 100.0, 0.0], [150.0, 150.0, 0.0]],
        "irs_xyz": [[250.0, 250.0, 30.0], [250.0, 0.0, 30.0], [0.0, 250.0, 30.0]],
    },
}


@pytest.mark.slow
@pytest.mark.parametrize("case", list(VARIANTS))
def test_planned_beats_the_greedy_run(case, scenario, tmp_path):
    """Planning the whole trajectory does better than per-slot greed on every variant tried (at T =
    40, or 20 with 81 associations), and its numbers recompute from the element-level model."""
    sc = scenario.replace(slots=20 if "4 users" in case else 40, **VARIANTS[case])
    lc, pc = _configs(sc, tmp_path)
    greedy = run_scheme("upper_bound", sc, lc).episode
    planned = run_scheme("planned", sc, lc, planning=pc).episode
    assert planned.verify(sc).ok
    assert _recompute_total(sc, planned) == pytest.approx(planned.total_ee, rel=1e-9)
    assert planned.total_ee > greedy.total_ee * 1.01


@pytest.mark.parametrize("model", ["paper", "exact"])
def test_chained_blocks_equal_the_whole_problem_built_by_cvxpy(scenario, model, monkeypatch):
    """The position step three ways: the compiled barrier kernel (the default), T one-slot blocks
    assembled into one Clarabel problem, and cvxpy building the whole trajectory at once: the same
    convex problem, so the same optimum (to Clarabel's tolerance) and nearly the same step."""
    from aisle.planning.kernels import ChainKernel

    sc = scenario.replace(slots=12, energy_model=model)
    stats = SolveStats()
    start = initial_allocation(sc, circle_start(sc, 1, 32.0), stats)
    seen = {}
    run = ChainKernel.run

    def keep(self, mode="fast"):
        seen["kernel"] = self
        return run(self, mode)

    ChainKernel.run = keep
    try:
        kernel = position_step(sc, start, stats, max_iter=1, tol=0.0, solver_mode="fast")
    finally:
        ChainKernel.run = run
    chained = position_step(sc, start, stats, max_iter=1, tol=0.0, solver_mode="compiled")
    whole = position_step(sc, start, stats, max_iter=1, tol=0.0, chained=False)
    assert stats.rejected == 0
    optimum = whole_trajectory_problem(12, 3, model).problem.value
    assert position_chain(12, 3, model).objective == pytest.approx(optimum, rel=1e-5)
    # the kernel solves far more tightly than Clarabel's 1e-7: never below Clarabel's optimum, and
    # equal to the optimum cvxpy reaches at a 1e-9 tolerance
    assert seen["kernel"].objective >= optimum * (1 - 1e-7)
    import aisle.solvers.compiled as solvers

    for key in ("tol_gap_abs", "tol_gap_rel", "tol_feas"):
        monkeypatch.setitem(solvers.CLARABEL_OPTIONS, key, 1e-9)
    position_step(sc, start, SolveStats(), max_iter=1, tol=0.0, chained=False)
    ref = whole_trajectory_problem(12, 3, model)
    assert seen["kernel"].objective == pytest.approx(ref.problem.value, rel=1e-6)
    tight_positions = np.array([ref.variables[f"L_{t}"].value for t in range(12)]) * 100.0
    # the optimum is flat in some directions (the altitude, to a few decimetres at Clarabel's 1e-7):
    # the Clarabel chain is near the whole problem at that tolerance, the kernel near the tight one
    np.testing.assert_allclose(chained.positions, whole.positions, atol=0.25)  # metres
    np.testing.assert_allclose(kernel.positions[1:], tight_positions, atol=0.05)
    assert chained.total_ee == pytest.approx(whole.total_ee, rel=5e-4) and chained.total_ee > start.total_ee
    at_tight = Episode.evaluate(
        sc, np.vstack([start.positions[:1], tight_positions]), start.assoc, start.order, start.powers_w
    )
    assert kernel.total_ee == pytest.approx(at_tight.total_ee, rel=5e-5) and kernel.total_ee > start.total_ee
