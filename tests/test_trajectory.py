"""P2 against a dense search of the reachable set; monotone EE; constraints kept."""

from __future__ import annotations

import numpy as np
import pytest

from aisle.analysis.studies import random_p2_state
from aisle.slot.position import dense_search, position_problem, slot_ee, solve_p2


def random_state(scenario, rng, model):
    s = scenario.replace(energy_model=model)
    uav, velocity, assoc, powers, order = random_p2_state(s, rng)
    return s, uav, (velocity if rng.random() < 0.7 else None), assoc, powers, order


@pytest.mark.slow
@pytest.mark.parametrize("model", ["paper", "exact"])
def test_p2_matches_dense_search(scenario, model):
    rng = np.random.default_rng({"paper": 10, "exact": 11}[model])
    gaps = []
    for _ in range(25):
        s, uav, vel, assoc, powers, order = random_state(scenario, rng, model)
        res = solve_p2(s, uav, vel, assoc, powers, order)
        _, ee_dense = dense_search(s, uav, assoc, powers, order)
        gaps.append((ee_dense - res.ee) / ee_dense)
        # the reported EE is the true EE at the reported position
        ee_true, _, _ = slot_ee(s, uav, res.position, assoc, powers, order)
        assert res.ee == pytest.approx(float(ee_true), rel=1e-12)
        # C4, C6, and the paper model's speed floor
        assert np.linalg.norm(res.position - uav) <= s.max_step_m * (1 + 1e-9)
        assert s.z_min_m - 1e-9 <= res.position[2] <= s.z_max_m + 1e-9
        if model == "paper":
            assert np.linalg.norm(res.velocity_xy) >= s.v_min_mps * (1 - 1e-6)
        assert res.stats.rejected == 0
    assert max(gaps) <= 0.005


def test_p2_ee_never_decreases(scenario):
    rng = np.random.default_rng(12)
    for model in ("paper", "exact"):
        for _ in range(10):
            s, uav, vel, assoc, powers, order = random_state(scenario, rng, model)
            res = solve_p2(s, uav, vel, assoc, powers, order, tol=1e-7)
            h = np.array(res.history)
            assert np.all(np.diff(h) >= 0)
            assert len(h) >= 2  # at least one accepted convex step


def test_warm_point_is_never_lost(scenario):
    """With the last round's position among the candidates, P2 returns at least its EE."""
    rng = np.random.default_rng(13)
    s, uav, vel, assoc, powers, order = random_state(scenario, rng, "paper")
    pos, ee = dense_search(s, uav, assoc, powers, order)
    res = solve_p2(s, uav, vel, assoc, powers, order, warm_xyz=pos)
    assert res.ee >= ee


def test_subproblems_are_dpp(scenario):
    for model in ("paper", "exact"):
        assert position_problem(scenario.n_users, model).problem.is_dpp()
