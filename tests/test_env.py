"""The association MDP: gymnasium API, state, rewards, the move set, joint expert transitions."""

from __future__ import annotations

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from aisle.learning.env import UavEnv, move_set, normalise_position
from aisle.model.associations import all_associations
from aisle.model.energy import flight_power, min_power_speed
from aisle.slot.run import run_fixed_slot, run_slot
from aisle.slot.traversal import traverse


@pytest.fixture(scope="module")
def small(scenario):
    return scenario.replace(slots=3)


@pytest.fixture(scope="module")
def small_sca(scenario):
    """The paper's P3 (penalty SCA): warm starts change its solves (the closed form has none)."""
    return scenario.replace(slots=3, p3_method="penalty_sca")


@pytest.mark.parametrize("kind", ["p2", "moves", "hover"])
def test_passes_gymnasium_env_checker(small, kind):
    moves = {"p2": None, "moves": move_set(small, 5.0), "hover": np.zeros((1, 3))}[kind]
    env = UavEnv(small, moves=moves, reward_scale=2.0)
    check_env(env, skip_render_check=True)
    n_moves = 1 if moves is None else len(moves)
    assert env.action_space.n == len(all_associations(small)) * n_moves


def test_state_is_the_normalised_position(scenario):
    s = scenario
    got = normalise_position(s, np.array([[125.0, 400.0, 75.0], [0.0, 0.0, 50.0], [-10.0, 600.0, 150.0]]))
    np.testing.assert_allclose(got, [[0.25, 0.8, 0.25], [0, 0, 0], [0, 1, 1]])
    env = UavEnv(s, time_feature=True)
    obs, _ = env.reset()
    np.testing.assert_allclose(obs, [0.0, 0.0, 0.5, 0.0])  # L0 = (0, 0, 100), t = 0
    assert obs.dtype == np.float32


def test_step_is_run_slot_and_reward_is_scaled_ee(small):
    """Independent oracle: run_slot called directly, and the next state is the P2 position."""
    env = UavEnv(small, reward_scale=2.0)
    env.reset()
    assoc = all_associations(small)[5]
    want = run_slot(small, small.start_xyz, None, assoc)
    obs, r, term, trunc, info = env.step(5)
    np.testing.assert_array_equal(info["record"].position, want.position)
    assert r == pytest.approx(2.0 * want.ee, rel=1e-12)
    np.testing.assert_allclose(obs, normalise_position(small, want.position), atol=1e-7)
    # the second slot starts where the first ended, with its velocity
    want2 = run_slot(small, want.position, want.velocity_xy, all_associations(small)[1])
    _, r2, _, _, _ = env.step(1)
    assert r2 == pytest.approx(2.0 * want2.ee, rel=1e-12)
    assert env.total_ee == pytest.approx(want.ee + want2.ee)


def test_episode_end_is_a_truncation_without_time_and_a_termination_with_it(small):
    for time_feature in (False, True):
        env = UavEnv(small, moves=np.zeros((1, 3)), time_feature=time_feature)
        env.reset()
        flags = [env.step(0)[2:4] for _ in range(small.slots)]
        assert flags[:-1] == [(False, False)] * (small.slots - 1)
        assert flags[-1] == ((True, False) if time_feature else (False, True))
        with pytest.raises(RuntimeError):
            env.step(0)


def test_expert_action_is_the_traversal(small):
    env = UavEnv(small)
    env.reset()
    tr = traverse(small, small.start_xyz, None)
    assert env.expert_action() == tr.best
    assert env.slot_record(tr.best).ee == tr.best_record.ee


def test_expert_action_honours_the_rate_floor(scenario):
    """At L0 with a 0.01 bit/s/Hz floor the highest-EE association misses it; the expert's pick,
    like the traversal's, is one that meets it."""
    s = scenario.replace(min_rate_bps_hz=0.01)
    env = UavEnv(s)
    env.reset()
    recs = env.all_records()
    a = env.expert_action()
    assert a == traverse(s, s.start_xyz, None).best
    assert recs[a].min_rate_met and not recs[int(np.argmax([r.ee for r in recs]))].min_rate_met


def test_memo_keys_on_every_input_of_a_slot(small_sca):
    small = small_sca
    """A memoised record is returned only for the same inputs: a change of the last velocity, of
    FSD's order or of the warm start gives the fresh result of those inputs, not the memo."""
    env = UavEnv(small)
    env.reset()
    first = env.slot_record(3)
    assert env.slot_record(3) is first and env.cache_hits == 1
    uav, assocs = small.start_xyz, all_associations(small)
    env.set_state(uav, np.array([-15.0, 12.0]))  # same position, another last velocity
    other = env.slot_record(3)
    assert other is not first
    np.testing.assert_array_equal(other.position, run_slot(small, uav, np.array([-15.0, 12.0]), assocs[3]).position)
    warm = UavEnv(small, warm_start=True, cache=env.cache)  # same memo, warm start from `first`
    warm.reset()
    warm.set_state(uav, None, 0, last=first)
    rec = warm.slot_record(3)
    want = run_slot(small, uav, None, assocs[3], start=(first.order, first.powers_w))
    assert rec is not first and rec.p3_solves == want.p3_solves != first.p3_solves
    np.testing.assert_array_equal(rec.powers_w, want.powers_w)
    fsd = UavEnv(small, fix_order=True, cache=env.cache)
    fsd.reset()
    fsd.order = np.array([2, 1, 0])
    rec = fsd.slot_record(3)
    np.testing.assert_array_equal(rec.order, [2, 1, 0])
    np.testing.assert_array_equal(
        rec.position, run_slot(small, uav, None, assocs[3], p3_method="fixed_order", order=np.array([2, 1, 0])).position
    )


def test_move_set(scenario):
    s = scenario
    moves = move_set(s, climb_mps=5.0)
    assert moves.shape == (48, 3)
    norms = np.linalg.norm(moves, axis=1)
    assert np.all(norms <= s.max_step_m * (1 + 1e-12))  # C4
    horiz = np.hypot(moves[:, 0], moves[:, 1])
    level = moves[:, 2] == 0
    v_star = min_power_speed(s)
    # level moves at the power-minimising speed or at V_max; climbs shortened only at V_max
    np.testing.assert_allclose(np.sort(np.unique(np.round(horiz[level], 9))), [round(v_star, 9), 20.0])
    np.testing.assert_allclose(np.unique(np.abs(moves[~level, 2])), [5.0])
    assert np.isclose(horiz[~level], np.sqrt(400 - 25)).sum() == 16  # 8 headings x {climb, descend}
    headings = np.unique(np.round(np.degrees(np.arctan2(moves[:, 1], moves[:, 0])) % 360, 6))
    np.testing.assert_allclose(headings, np.arange(0, 360, 45))


def test_moves_are_clipped_to_the_area_and_altitudes(scenario):
    env = UavEnv(scenario, moves=move_set(scenario, 5.0))
    env.set_state(np.array([2.0, 499.0, 148.0]))
    for m in range(env.n_moves):
        p = env.target_position(m)
        assert 0 <= p[0] <= 500 and 0 <= p[1] <= 500 and 50 <= p[2] <= 150
        assert np.linalg.norm(p - env.uav) <= scenario.max_step_m + 1e-9


def test_move_env_slot_is_p3_at_the_move(scenario):
    moves = move_set(scenario, 5.0)
    env = UavEnv(scenario, moves=moves, reward="sum_rate", reward_scale=2.0)
    env.reset()
    action = 3 * len(moves) + 7  # association 3, move 7
    _, r, _, _, info = env.step(action)
    target = scenario.start_xyz + moves[7]
    want = run_fixed_slot(scenario, scenario.start_xyz, target, all_associations(scenario)[3])
    np.testing.assert_allclose(info["record"].position, target)
    assert info["record"].ee == pytest.approx(want.ee, rel=1e-12)
    p_min = float(flight_power(scenario, np.array([min_power_speed(scenario), 0.0])))
    assert r == pytest.approx(want.sum_rate * 2.0 / p_min, rel=1e-12)


def test_hover_slot_uses_zero_speed_power(scenario):
    for model in ("paper", "exact"):
        s = scenario.replace(energy_model=model)
        env = UavEnv(s, moves=np.zeros((1, 3)))
        env.reset()
        rec = env.step(env.expert_action())[4]["record"]
        np.testing.assert_array_equal(rec.position, s.start_xyz)
        hover_w = 79.86 + 88.63 * 4.03 / 5.0 if model == "paper" else 79.86 + 88.63
        assert rec.flight_power_w == pytest.approx(hover_w, rel=1e-9)


def test_fsd_order_is_fixed_at_the_start(small):
    from aisle.model.channel import composite_gain

    env = UavEnv(small, fix_order=True)
    env.reset()
    assocs = all_associations(small)
    orders = [env.step(a)[4]["record"].order for a in (6, 1, 2)]
    want = np.argsort(composite_gain(small, small.start_xyz, assocs[6]))
    for o in orders:
        np.testing.assert_array_equal(o, want)


def test_traversal_on_worker_processes_equals_the_serial_one(small):
    from aisle.slot.pool import SlotPool

    serial = UavEnv(small)
    serial.set_state(np.array([300.0, 120.0, 90.0]), np.array([4.0, -3.0]))
    with SlotPool(small, 2) as pool:
        par = UavEnv(small, pool=pool)
        par.set_state(np.array([300.0, 120.0, 90.0]), np.array([4.0, -3.0]))
        got = par.all_records()
    want = serial.all_records()
    assert len(got) == len(want) == par.action_space.n
    for g, w in zip(got, want, strict=False):
        np.testing.assert_array_equal(g.assoc, w.assoc)
        np.testing.assert_array_equal(g.position, w.position)
        np.testing.assert_array_equal(g.powers_w, w.powers_w)
        assert g.ee == w.ee
    assert par.expert_action() == serial.expert_action()  # now from the memo


def test_warm_start_takes_the_last_slot_solution(small_sca):
    small = small_sca
    env = UavEnv(small, warm_start=True)
    env.reset()
    assocs = all_associations(small)
    rec0 = env.step(5)[4]["record"]
    np.testing.assert_array_equal(rec0.position, run_slot(small, small.start_xyz, None, assocs[5]).position)
    rec1 = env.step(1)[4]["record"]  # action 1 was not evaluated at the last state
    want = run_slot(small, rec0.position, rec0.velocity_xy, assocs[1], start=(rec0.order, rec0.powers_w))
    np.testing.assert_array_equal(rec1.position, want.position)
    np.testing.assert_array_equal(rec1.powers_w, want.powers_w)
    cold = run_slot(small, rec0.position, rec0.velocity_xy, assocs[1])
    assert rec1.p3_solves < cold.p3_solves  # the point of it: fewer solves
