"""Expert data: random starts, traversal labels, prefixes, workers, files, joint transitions."""

from __future__ import annotations

import numpy as np
import pytest

from aisle.identity import expert_key
from aisle.learning.env import UavEnv, move_set, normalise_position
from aisle.learning.expert import ExpertData, episode_start, expert_path, generate, joint_transitions, load_or_generate
from aisle.model.associations import all_associations
from aisle.slot.run import run_fixed_slot
from aisle.slot.traversal import traverse


@pytest.fixture(scope="module")
def sc(scenario):
    return scenario.replace(slots=4)


def test_starts_are_random_inside_and_away_from_l0(scenario):
    starts = np.array([episode_start(scenario, 3, k) for k in range(200)])
    assert np.all((starts[:, :2] >= 0) & (starts[:, :2] <= 500))
    assert np.all((starts[:, 2] >= 50) & (starts[:, 2] <= 150))
    assert np.all(np.linalg.norm(starts - scenario.start_xyz, axis=1) >= scenario.max_step_m)
    assert len(np.unique(starts.round(6), axis=0)) == 200
    np.testing.assert_array_equal(starts[7], episode_start(scenario, 3, 7))  # a function of (seed, k)
    assert not np.allclose(starts[7], episode_start(scenario, 4, 7))


def test_labels_are_the_traversal_and_episodes_chain(sc):
    (ep,) = generate(sc, 0, range(1))
    pos, pv = episode_start(sc, 0, 0), None
    for t in range(sc.slots):
        tr = traverse(sc, pos, pv)  # independent: the traversal itself
        np.testing.assert_array_equal(ep.pos[t], pos)
        assert ep.action[t] == tr.best
        np.testing.assert_array_equal(ep.next_pos[t], tr.best_record.position)
        assert ep.reward_ee[t] == tr.best_record.ee
        pos, pv = tr.best_record.position, tr.best_record.velocity_xy
    np.testing.assert_array_equal(ep.done, [False] * (sc.slots - 1) + [True])
    np.testing.assert_array_equal(ep.t, np.arange(sc.slots))


def test_same_numbers_whatever_the_workers_and_prefix(sc, tmp_path):
    serial = generate(sc, 5, range(3), workers=1)
    parallel = generate(sc, 5, range(3), workers=2)
    for a, b in zip(serial, parallel, strict=False):
        for field in ("pos", "action", "next_pos", "reward_ee"):
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    small, _ = load_or_generate(tmp_path, sc, 5, pairs=5)  # 2 episodes, cut to 5 rows
    big, path = load_or_generate(tmp_path, sc, 5, pairs=12)  # extended to 3 episodes
    assert len(small) == 5 and len(big) == 12 and ExpertData.load(path).n_episodes == 3
    for field in ("pos", "action", "next_pos", "reward_ee", "episode", "t"):
        np.testing.assert_array_equal(getattr(small, field), getattr(big, field)[:5])
        np.testing.assert_array_equal(getattr(big, field), np.concatenate([getattr(e, field) for e in serial]))
    again, _ = load_or_generate(tmp_path, sc, 5, pairs=7)  # read, not generated
    np.testing.assert_array_equal(again.pos, big.pos[:7])
    assert again.meta["key"] == expert_key(sc, 5) == path.stem.split("-")[1]


def test_fingerprint_follows_what_the_data_depend_on(sc):
    base = expert_key(sc, 0)
    assert expert_key(sc.replace(p_max_w=1.0), 0) != base
    assert expert_key(sc.replace(slots=5), 0) != base
    assert expert_key(sc, 1) != base
    assert expert_key(sc.replace(r_min_bps_hz=2.0), 0) == base  # a metric, not the data
    assert expert_path("d", sc, 0).name == f"expert-{base}.npz"


def test_transitions_are_normalised_states(sc):
    (ep,) = generate(sc, 0, range(1))
    tr = ep.transitions(sc)
    np.testing.assert_allclose(tr["obs"], normalise_position(sc, ep.pos), atol=1e-7)
    np.testing.assert_allclose(tr["next_obs"][:-1], tr["obs"][1:])
    assert not tr["done"].any()  # no time in the state: the end is a truncation
    tt = ep.transitions(sc, time_feature=True)
    np.testing.assert_allclose(tt["obs"][:, 3], np.arange(sc.slots) / sc.slots)
    np.testing.assert_array_equal(tt["done"], ep.done.astype(np.float32))


def test_joint_transitions_take_the_nearest_move_and_recompute_the_reward(sc):
    (ep,) = generate(sc, 0, range(1))
    moves = move_set(sc, 5.0)
    env = UavEnv(sc, moves=moves, reward_scale=2.0)
    jt = joint_transitions(ep, env)
    assocs = all_associations(sc)
    for k in range(len(ep)):
        a_assoc, m = divmod(int(jt["action"][k]), len(moves))
        assert a_assoc == ep.action[k]
        targets = np.array([np.clip(ep.pos[k] + d, [0, 0, 50], [500, 500, 150]) for d in moves])
        dist = np.linalg.norm(targets - ep.next_pos[k], axis=1)
        assert dist[m] == dist.min()
        fresh = run_fixed_slot(sc, ep.pos[k], targets[m], assocs[a_assoc])
        assert jt["reward"][k] == pytest.approx(2.0 * fresh.ee, rel=1e-6)
        np.testing.assert_allclose(jt["next_obs"][k], normalise_position(sc, targets[m]), atol=1e-6)
