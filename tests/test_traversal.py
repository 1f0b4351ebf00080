"""The association set without enumeration, and the local traversal (coordinate ascent over users)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from aisle.config import Scenario
from aisle.config.fields import ParamError
from aisle.learning.env import UavEnv
from aisle.model.associations import Associations, all_associations
from aisle.slot.run import run_slot
from aisle.slot.traversal import coordinate_ascent, search_kind, single_irs_starts

FOUR_SITES = [[250.0, 250.0, 30.0], [250.0, 0.0, 30.0], [0.0, 250.0, 30.0], [500.0, 250.0, 30.0]]


@pytest.mark.parametrize(("n", "s"), [(1, 3), (3, 2), (4, 3), (2, 5)])
def test_associations_are_the_lexicographic_product(n, s):
    sets = Associations(n, s)
    product = np.array(list(itertools.product(range(s), repeat=n)))  # the oracle: itertools' order
    assert len(sets) == len(product) == s**n
    np.testing.assert_array_equal(sets.array(), product)
    np.testing.assert_array_equal(sets.index(product), np.arange(s**n))
    k = len(product) - 2
    np.testing.assert_array_equal(sets[k], product[k])
    assert sets.index(product[k]) == k


def test_associations_index_the_large_set_without_laying_it_out():
    sets = Associations(8, 4)
    assert len(sets) == 65536
    a = np.array([3, 0, 1, 2, 3, 3, 0, 1])
    k = sets.index(a)
    assert k == sum(int(d) * 4 ** (7 - i) for i, d in enumerate(a))  # base 4, user 0 first
    np.testing.assert_array_equal(sets[k], a)
    with pytest.raises(IndexError, match="65536"):
        sets[65536]
    with pytest.raises(ValueError, match="assoc"):
        sets.index([4, 0, 0, 0, 0, 0, 0, 0])


def test_all_associations_of_the_paper_is_every_pair(scenario):
    assert scenario.rows >= scenario.n_users  # so C3 cannot bind
    np.testing.assert_array_equal(
        all_associations(scenario),
        [[0, 0, 0], [0, 0, 1], [0, 1, 0], [0, 1, 1], [1, 0, 0], [1, 0, 1], [1, 1, 0], [1, 1, 1]],
    )


def test_auto_search_is_exhaustive_up_to_64_associations(scenario):
    assert search_kind(scenario) == "exhaustive"  # 2^3
    six = scenario.replace(users_xyz=np.tile(scenario.users_xyz[:1], (6, 1)))
    assert search_kind(six) == "exhaustive"  # 2^6 = 64
    seven = scenario.replace(users_xyz=np.tile(scenario.users_xyz[:1], (7, 1)))
    assert search_kind(seven) == "local"  # 2^7 = 128
    assert search_kind(seven.replace(traversal_search="exhaustive")) == "exhaustive"
    assert search_kind(scenario.replace(traversal_search="local")) == "local"


def test_an_unknown_search_is_refused_naming_the_key(raw_params):
    raw = {**raw_params, "traversal": {"search": "beam"}}
    with pytest.raises(ParamError, match=r"traversal\.search"):
        Scenario.from_dict(raw)


def _table_evaluate(table: dict, calls: list):
    def evaluate(cands):
        calls.append(len(cands))
        return [table[tuple(c)] for c in cands]

    return evaluate


@pytest.mark.parametrize("seed", range(6))
def test_coordinate_ascent_finds_the_optimum_of_a_separable_objective(seed):
    rng = np.random.default_rng(seed)
    n, s = 5, 3
    w = rng.normal(size=(n, s))
    table = {a: (float(w[np.arange(n), list(a)].sum()), True) for a in itertools.product(range(s), repeat=n)}
    got = coordinate_ascent(_table_evaluate(table, []), s, single_irs_starts(n, s))
    # the oracle: each user's best IRS on its own
    np.testing.assert_array_equal(got.assoc, w.argmax(axis=1))
    assert got.ee == pytest.approx(w.max(axis=1).sum())


@pytest.mark.parametrize("seed", range(8))
def test_coordinate_ascent_ends_at_a_local_optimum_no_worse_than_its_starts(seed):
    rng = np.random.default_rng(100 + seed)
    n, s = 4, 3
    keys = list(itertools.product(range(s), repeat=n))
    met = rng.random(len(keys)) < 0.7
    table = {a: (float(v), bool(m)) for a, v, m in zip(keys, rng.random(len(keys)), met, strict=True)}
    starts = np.vstack([rng.integers(0, s, n)[None, :], single_irs_starts(n, s)])
    calls: list = []
    got = coordinate_ascent(_table_evaluate(table, calls), s, starts)
    assert (got.ee, got.met) == table[tuple(got.assoc)]

    def rank(a):  # the floor first, then the value
        ee, m = table[tuple(a)]
        return (m, ee)

    mine = rank(got.assoc)
    assert max(rank(a) for a in starts) <= mine
    # no single user's move beats it beyond the tie band (the oracle: the table)
    for i in range(n):
        for irs in range(s):
            b = got.assoc.copy()
            b[i] = irs
            other = rank(b)
            assert other[0] < mine[0] or (other[0] == mine[0] and other[1] <= mine[1] * (1 + 1e-6))
    # each association evaluated once, and far fewer than all of them
    assert sum(calls) == got.evaluated < len(keys)


def test_env_local_expert_action_is_a_local_optimum_of_the_slot(scenario):
    sc = scenario.replace(slots=3, traversal_search="local")
    env = UavEnv(sc)
    env.reset()
    for _ in range(3):
        a = env.expert_action()
        assoc = env.assocs[a]
        # the oracle: run_slot itself, for the association kept and for each one-user move from it
        ee = run_slot(sc, env.uav, env.prev_velocity, assoc).ee
        assert env.records_of([a])[0].ee == pytest.approx(ee, rel=1e-12)
        for i in range(sc.n_users):
            b = assoc.copy()
            b[i] = 1 - b[i]
            assert run_slot(sc, env.uav, env.prev_velocity, b).ee <= ee * (1 + 1e-6)
        env.step(a)


@pytest.mark.parametrize("n_irs", [3, 5])
def test_continuous_association_is_the_argmax_of_the_summed_scores(scenario, n_irs):
    """The association of highest total score, ties to the first (the oracle: the total over every
    association, lexicographic, from itertools): at 3^3 = 27 by the sums themselves, at 5^3 = 125 by
    each user's best IRS, on scores drawn from a grid (exact ties) and uniform ones."""
    sites = np.array([[50.0 + 100.0 * k, 250.0, 30.0] for k in range(n_irs)])
    sc = scenario.replace(irs_xyz=sites)
    env = UavEnv(sc, continuous=True)
    assocs = np.array(list(itertools.product(range(n_irs), repeat=sc.n_users)))
    rng = np.random.default_rng(5)
    for trial in range(60):
        shape = (sc.n_users, n_irs)
        grid = rng.choice([-1.0, -0.5, 0.0, 0.5, 1.0], size=shape)
        scores = grid if trial % 2 else rng.uniform(-1, 1, size=shape)
        action = np.concatenate([np.zeros(3), scores.ravel()])
        total = scores[np.arange(sc.n_users), assocs].sum(axis=1)
        want = int(np.flatnonzero(total == total.max())[0])
        assert env.continuous_association(action) == want


def test_the_local_upper_bound_at_eight_users_and_four_irss_holds_c1_c11_and_recomputes(scenario):
    """Issue 27's done-when at N = 8, S = 4 (65,536 associations, so ``auto`` is local): an
    upper-bound episode passes the verifier, and each slot's EE is the model's at its position,
    association, order and powers (:meth:`Episode.evaluate`, eqs. 12-16, all slots at once)."""
    from aisle.experiments.scale import scale_scenario
    from aisle.model.episode import Episode

    sc = scale_scenario(scenario, 8, 4, 0).replace(slots=6)
    env = UavEnv(sc, warm_start=True)
    env.reset()
    assert env.search == "local" and env.action_space.n == 4**8
    for _ in range(sc.slots):
        env.step(env.expert_action())
    assert env.candidates_evaluated < 6 * 60  # polynomial: about 1 + S + N (S - 1) a slot, not 65,536
    ep = Episode.from_records(sc.start_xyz, env.records)
    assert ep.verify(sc).ok
    again = Episode.evaluate(sc, ep.positions, ep.assoc, ep.order, ep.powers_w)
    np.testing.assert_allclose(again.ee, ep.ee, rtol=1e-9)
