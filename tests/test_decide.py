"""Decisions that rounding cannot flip (aisle/model/decide.py, issue 24): the tie and step bands,
and whole episodes whose gains are perturbed by 1e-12 (relative) making every decision again."""

from __future__ import annotations

import numpy as np
import pytest

from aisle.config import load_configs
from aisle.model.decide import DOWN, FLAT, UP, argmax_tied, argmin_tied, ascending, better, step_outcome
from tests.conftest import PARAMS


def test_argmax_takes_the_first_candidate_within_the_tie_band():
    """Oracle: the lowest index among values within 1e-6 (relative) of the largest."""
    assert argmax_tied([1.0, 1.0 + 1e-7, 0.5]) == 0  # a tie: the first
    assert argmax_tied([1.0, 1.0 + 1e-5, 0.5]) == 1  # beyond the band: the larger
    assert argmax_tied([0.5, 1.0, 1.0 - 5e-7]) == 1
    assert argmax_tied([-np.inf, 2.0, 2.0]) == 1  # a candidate ruled out
    assert argmax_tied([-np.inf, -np.inf]) == 0
    # a failed evaluation (NaN, inf) is never picked while a finite value exists (as the P2 kernel)
    assert argmax_tied([1.0, np.nan, 2.0]) == 2 and argmax_tied([1.0, np.inf, 2.0]) == 2
    assert argmax_tied([np.inf, 1.0]) == 1 and argmin_tied([np.nan, 3.0, -np.inf, 2.0]) == 3
    assert argmax_tied([-2.0, -1.0 - 1e-7, -1.0]) == 1  # negative values: the band is relative to |max|
    assert argmin_tied([3.0, 1.0 + 1e-8, 1.0]) == 1
    assert argmin_tied([0.0, 1e-12, 5.0], atol=1e-9) == 0


def test_better_needs_a_margin_beyond_the_band():
    assert better(1.0 + 2e-6, 1.0) and not better(1.0 + 5e-7, 1.0) and not better(1.0, 1.0 + 5e-7)
    assert not better(0.0, 0.0) and better(1e-300, 0.0, 0.0)
    assert better(1.0, -np.inf) and not better(np.nan, 1.0) and not better(np.inf, 1.0) and not better(-np.inf, -np.inf)


def test_ascending_groups_neighbours_within_the_band_in_index_order():
    """Oracle: a plain stable sort where values differ beyond the band; tied neighbours by index."""
    assert ascending([3.0, 1.0, 1.0 + 1e-8, 2.0]).tolist() == [1, 2, 3, 0]
    assert ascending([1.0 + 1e-8, 1.0]).tolist() == [0, 1]  # np.argsort would give [1, 0]
    assert ascending([1.0 + 1e-5, 1.0]).tolist() == [1, 0]
    rng = np.random.default_rng(0)
    v = rng.uniform(0, 1, (5, 6))
    assert np.array_equal(ascending(v), np.argsort(v, axis=-1, kind="stable"))  # no ties: the sort
    assert ascending([0.0, 2.0, 1.0 - 1e-7, 1.0, 1e-7], 0.0, 1e-6).tolist() == [0, 4, 2, 3, 1]
    # a group holds the values within the band of its smallest (not a chain of neighbours): the
    # ends of 1, 1 + 0.9e-6, 1 + 1.8e-6 differ beyond the band, so they are not laid out by index
    assert ascending([1 + 1.8e-6, 1 + 0.9e-6, 1.0]).tolist() == [1, 2, 0]
    assert ascending([np.nan, 1.0, 0.5]).tolist() == [2, 1, 0]


def test_ascending_puts_values_out_of_order_only_within_the_band():
    """Oracle: for every pair the output puts out of order, the two differ by no more than the band
    (random values with many near-ties)."""
    rng = np.random.default_rng(1)
    for _ in range(200):
        v = 1.0 + rng.integers(0, 4, 7) * 4e-7 + rng.uniform(0, 1e-8, 7)
        out = ascending(v)
        assert sorted(out.tolist()) == list(range(7))
        for i in range(7):
            for j in range(i + 1, 7):
                a, b = v[out[i]], v[out[j]]
                assert a <= b or a - b <= 1e-6 * max(abs(a), abs(b)), (v, out)


def test_a_step_within_the_band_is_no_step():
    assert step_outcome(1.0 + 1e-6, 1.0) == UP
    assert step_outcome(1.0 + 5e-8, 1.0) == FLAT and step_outcome(1.0 - 5e-8, 1.0) == FLAT
    assert step_outcome(1.0 - 1e-6, 1.0) == DOWN and step_outcome(float("nan"), 1.0) == DOWN
    assert step_outcome(np.inf, 1.0) == DOWN and step_outcome(0.5, -np.inf) == UP  # nothing yet: a gain


#: The points of the test below: (scheme, overrides) under each reading, at the quick profile's
#: 40 slots; the qos points with their rate floors (the paper's largest, 0.02, included).
POINTS = [
    ("upper_bound", {}),
    ("planned", {}),
    ("random", {}),
    ("hover", {}),
    ("planned", {"scenario.rows": 50, "scenario.cols": 50}),
    ("planned", {"scenario.users_seed": 1}),  # a circle start's two joins are an exact tie
    ("upper_bound", {"noma.min_rate_bps_hz": 0.01}),
    ("upper_bound", {"noma.min_rate_bps_hz": 0.02}),
]


#: The quick profile's sizes (params.yaml experiments.profiles.quick) the episodes run at.
QUICK = {"scenario.slots": 40, "planning.explore_iter": 4, "planning.rounds": 3}


def perturbed(beta: float, overrides: dict, eps: float, seed: int = 0) -> dict:
    """Overrides that move every gain by about ``eps`` (relative), each by its own amount: β scaled
    by 1 + eps and every coordinate of every user and IRS by 1 + eps u, u uniform in [-1, 1]
    (independent), so the distances, and with them each user's gain through each IRS and directly,
    move by independent amounts of order eps."""
    sc = load_configs(PARAMS, {"channel.beta": beta, **QUICK, **overrides}).scenario
    rng = np.random.default_rng(seed)
    users = sc.users_xyz * (1.0 + eps * rng.uniform(-1, 1, sc.users_xyz.shape))
    irs = sc.irs_xyz * (1.0 + eps * rng.uniform(-1, 1, sc.irs_xyz.shape))
    return {
        **overrides,
        "channel.beta": beta * (1.0 + eps),
        "scenario.users_xyz_m": users.tolist(),
        "scenario.irs_xyz_m": irs.tolist(),
    }


def _episode(scheme: str, beta: float, overrides: dict):
    from aisle.schemes import evaluate_scheme

    c = load_configs(PARAMS, {"channel.beta": beta, **QUICK, **overrides})
    return evaluate_scheme(scheme, c.scenario, c.learning, 0, planning=c.planning)[0]


@pytest.mark.slow
@pytest.mark.parametrize("reading,beta", [("as-printed", 1e-5), ("free-space", 1e-4)])
@pytest.mark.parametrize(
    "scheme,overrides", POINTS, ids=[f"{s}-{'-'.join(map(str, o.values())) or 'default'}" for s, o in POINTS]
)
def test_gains_perturbed_by_1e_12_make_the_same_decisions(reading, beta, scheme, overrides):
    """Every gain moved by about 1e-12 (relative), each by its own amount (:func:`perturbed`): the
    same association and decoding order in every slot and the same count of rejected solver steps
    over the episode, and a total EE within 1e-6 (oracle: the unperturbed episode). Without the
    bands (exact comparisons, P3 at Clarabel's 1e-7) the planner's 50² point gained two rejected
    steps and the qos points other associations (docs/model.md, decisions)."""
    a = _episode(scheme, beta, overrides)
    b = _episode(scheme, beta, perturbed(beta, overrides, 1e-12))
    assert np.array_equal(a.assoc, b.assoc), np.nonzero((a.assoc != b.assoc).any(1))[0]
    assert np.array_equal(a.order, b.order), np.nonzero((a.order != b.order).any(1))[0]
    assert a.solver_failures == b.solver_failures
    assert abs(a.total_ee - b.total_ee) <= 1e-6 * a.total_ee
