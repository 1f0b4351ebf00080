"""The floor ``circle`` (aisle/learning/circle.py): its path is the rule's, in the move set, and its
associations are the traversal's for each slot's move."""

from __future__ import annotations

import numpy as np
import pytest

from aisle import Scenario
from aisle.config import LearningConfig, load_params
from aisle.learning.env import HEADINGS, move_index, move_set
from aisle.model.associations import all_associations
from aisle.schemes import run_scheme
from aisle.slot.run import run_fixed_slot

from .conftest import PARAMS


@pytest.fixture(scope="module")
def circle_run():
    raw = load_params(PARAMS, {"scenario.slots": 40, "channel.beta": 1.0e-4})
    sc = Scenario.from_dict(raw)
    return sc, LearningConfig.from_dict(raw, sc), run_scheme("circle", sc, LearningConfig.from_dict(raw, sc)).episode


def test_move_index_walks_the_move_set_in_its_order(scenario):
    moves = move_set(scenario, 5.0)
    tau_v = scenario.slot_s * scenario.v_max_mps
    for h, heading in enumerate(HEADINGS):
        for fast in (False, True):
            for vertical, dz in enumerate((5.0, 0.0, -5.0)):
                m = moves[move_index(h, fast, vertical)]
                assert m[2] == pytest.approx(dz)
                assert np.arctan2(m[1], m[0]) == pytest.approx(np.angle(np.exp(1j * heading)), abs=1e-12)
                assert np.linalg.norm(m) <= tau_v + 1e-9
                if vertical == 1:
                    assert np.hypot(m[0], m[1]) == pytest.approx(tau_v if fast else 10.365695791466996, rel=1e-6)
    with pytest.raises(ValueError, match="heading"):
        move_index(8, True, 1)


def test_every_step_is_a_move_of_the_set(circle_run):
    sc, lcfg, ep = circle_run
    moves = move_set(sc, lcfg.dqn.climb_mps)
    steps = np.diff(ep.positions, axis=0)
    gap = np.min(np.linalg.norm(steps[:, None, :] - moves[None], axis=-1), axis=1)
    assert np.all(gap < 1e-9)


def test_descends_to_z_min_then_stays(circle_run):
    sc, lcfg, ep = circle_run
    z = ep.positions[:, 2]
    descent = int(round((sc.start_xyz[2] - sc.z_min_m) / (lcfg.dqn.climb_mps * sc.slot_s)))
    assert np.allclose(z[: descent + 1], sc.start_xyz[2] - lcfg.dqn.climb_mps * sc.slot_s * np.arange(descent + 1))
    assert np.allclose(z[descent:], sc.z_min_m)


def test_approaches_the_nearest_user_then_orbits_it_turning_45_degrees(circle_run):
    sc, _, ep = circle_run
    xy = ep.positions[:, :2]
    user = sc.users_xyz[np.argmin(np.linalg.norm(sc.users_xyz[:, :2] - sc.start_xyz[:2], axis=1)), :2]
    d = np.linalg.norm(xy - user, axis=1)
    step = sc.slot_s * sc.v_max_mps
    first = int(np.argmax(d <= step))  # the first position within one V_max step
    assert 0 < first < len(d) - 8, "the run must reach the user and orbit for a while"
    assert np.all(np.diff(d[: first + 1]) < 0), "the approach gets nearer every slot"
    heading = np.arctan2(*np.diff(xy, axis=0)[:, ::-1].T)
    turn = np.angle(np.exp(1j * np.diff(heading[first:])))
    assert np.allclose(turn, np.pi / 4, atol=1e-9)
    radius = sc.slot_s * 10.365695791466996 / (2 * np.sin(np.pi / 8))  # the octagon's circumradius
    assert np.all(d[first:] <= step + 2 * radius + 1e-6)


def test_each_slot_takes_the_best_association_for_its_move(circle_run):
    sc, _, ep = circle_run
    assocs = all_associations(sc)
    for t in range(0, len(ep.ee), 7):
        ee = [run_fixed_slot(sc, ep.positions[t], ep.positions[t + 1], a).ee for a in assocs]
        assert ep.ee[t] >= max(ee) * (1 - 1e-6)


def test_the_circle_passes_the_constraint_verifier(circle_run):
    sc, _, ep = circle_run
    assert ep.verify(sc).ok
