"""A slot end to end and the traversal (expert) step."""

from __future__ import annotations

import numpy as np
import pytest

from aisle.model.associations import all_associations
from aisle.model.channel import composite_gain
from aisle.model.energy import flight_power, transmit_power
from aisle.model.noma import rates
from aisle.model.verify import verify
from aisle.slot.run import run_slot
from aisle.slot.traversal import traverse


def one_slot_report(scenario, uav, rec):
    """C1-C11 for a one-slot run that starts at ``uav`` (so C5 reads L[0] = uav)."""
    return verify(
        scenario.replace(start_xyz=uav),
        np.vstack([uav, rec.position]),
        rec.assoc[None],
        rec.order[None],
        rec.powers_w[None],
    )


@pytest.mark.parametrize("p3_method", ["optimal", "penalty_sca"])
def test_record_is_consistent_and_feasible(scenario, p3_method):
    rng = np.random.default_rng(0)
    for model in ("paper", "exact"):
        s = scenario.replace(energy_model=model, p3_method=p3_method)
        for _ in range(4):
            uav = np.array([*rng.uniform(0, 500, 2), rng.uniform(50, 150)])
            rec = run_slot(s, uav, rng.uniform(-10, 10, 2), rng.integers(0, 2, 3))
            assert one_slot_report(s, uav, rec).ok
            gains = composite_gain(s, rec.position, rec.assoc)
            np.testing.assert_allclose(rec.gains_w, gains)
            r = rates(gains, rec.powers_w, rec.order, s.noise_w)
            fly = float(flight_power(s, rec.velocity_xy))
            assert rec.sum_rate == pytest.approx(r.sum())
            assert rec.flight_power_w == pytest.approx(fly)
            assert rec.ee == pytest.approx(r.sum() / (fly + float(transmit_power(s, rec.powers_w))), rel=1e-9)
            assert rec.rounds >= 1 and rec.p2_solves >= 1
            assert rec.p3_solves >= 1 if p3_method == "penalty_sca" else rec.p3_solves == 0  # the closed form


def test_alternation_beats_its_starting_point(scenario):
    """The slot's EE is at least that of P2 alone at the paper's initial order and powers."""
    from aisle.model.noma import order_by_gain
    from aisle.slot.position import solve_p2

    uav = np.array([300.0, 100.0, 120.0])
    assoc = np.array([1, 1, 0])
    order = order_by_gain(composite_gain(scenario, uav, assoc))
    p2 = solve_p2(scenario, uav, None, assoc, np.full(3, scenario.p_max_w / 3), order)
    rec = run_slot(scenario, uav, None, assoc)
    assert rec.ee >= p2.ee


def test_fixed_order_slot_keeps_its_order(scenario):
    order = np.array([2, 0, 1])
    rec = run_slot(scenario, scenario.start_xyz, None, np.array([0, 0, 1]), p3_method="fixed_order", order=order)
    np.testing.assert_array_equal(rec.order, order)
    assert one_slot_report(scenario, scenario.start_xyz, rec).ok


def test_traverse_keeps_the_best(scenario):
    uav = np.array([250.0, 300.0, 100.0])
    tr = traverse(scenario, uav, None)
    np.testing.assert_array_equal(tr.assocs, all_associations(scenario))
    ees = [r.ee for r in tr.records]
    assert tr.best_record.ee == max(ees)
    np.testing.assert_array_equal(tr.best_assoc, tr.best_record.assoc)
    assert len(set(np.round(ees, 12))) > 1  # associations do differ


@pytest.mark.parametrize(
    "floor, uav, premise",
    [
        (0.01, [0.0, 0.0, 100.0], "the highest EE misses the floor, others meet it"),
        (0.02, [0.0, 0.0, 100.0], "no association meets the floor"),
    ],
)
def test_traverse_keeps_the_best_that_meets_the_rate_floor(scenario, floor, uav, premise):
    """Oracle: every association's slot run on its own, the floor checked from the rates of eq. (13)
    recomputed from the record's gains, powers and order; the kept one is the highest EE of those
    meeting it, or of all when none does."""
    s = scenario.replace(min_rate_bps_hz=floor)
    uav = np.array(uav)
    recs = [run_slot(s, uav, None, a) for a in all_associations(s)]
    ee = np.array([r.ee for r in recs])
    met = np.array([np.all(rates(r.gains_w, r.powers_w, r.order, s.noise_w) >= floor - 1e-7) for r in recs])
    if met.any():
        assert not met[np.argmax(ee)], premise
        want = int(np.flatnonzero(met)[np.argmax(ee[met])])
    else:
        want = int(np.argmax(ee))
    assert (premise == "no association meets the floor") == (not met.any())
    tr = traverse(s, uav, None)
    assert tr.best == want
    assert tr.best_record.ee == ee[want]


def test_same_inputs_same_numbers(scenario):
    uav = np.array([50.0, 400.0, 70.0])
    a = run_slot(scenario, uav, np.array([5.0, 5.0]), np.array([1, 0, 1]))
    b = run_slot(scenario, uav, np.array([5.0, 5.0]), np.array([1, 0, 1]))
    np.testing.assert_array_equal(a.position, b.position)
    np.testing.assert_array_equal(a.powers_w, b.powers_w)
    assert a.ee == b.ee
