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
    assert argmax_tied([-2.0, -1.0 - 1e-7, -1.0]) == 1  # negative values: the band is relative to |max|
    assert argmin_tied([3.0, 1.0 + 1e-8, 1.0]) == 1
    assert argmin_tied([0.0, 1e-12, 5.0], atol=1e-9) == 0


def test_better_needs_a_margin_beyond_the_band():
    assert better(1.0 + 2e-6, 1.0) and not better(1.0 + 5e-7, 1.0) and not better(1.0, 1.0 + 5e-7)
    assert not better(0.0, 0.0) and better(1e-300, 0.0, 0.0)


def test_ascending_groups_neighbours_within_the_band_in_index_order():
    """Oracle: a plain stable sort where values differ beyond the band; tied neighbours by index."""
    assert ascending([3.0, 1.0, 1.0 + 1e-8, 2.0]).tolist() == [1, 2, 3, 0]
    assert ascending([1.0 + 1e-8, 1.0]).tolist() == [0, 1]  # np.argsort would give [1, 0]
    assert ascending([1.0 + 1e-5, 1.0]).tolist() == [1, 0]
    rng = np.random.default_rng(0)
    v = rng.uniform(0, 1, (5, 6))
    assert np.array_equal(ascending(v), np.argsort(v, axis=-1, kind="stable"))  # no ties: the sort
    assert ascending([0.0, 2.0, 1.0 - 1e-7, 1.0, 1e-7], 0.0, 1e-6).tolist() == [0, 4, 2, 3, 1]


def test_a_step_within_the_band_is_no_step():
    assert step_outcome(1.0 + 1e-6, 1.0) == UP
    assert step_outcome(1.0 + 5e-8, 1.0) == FLAT and step_outcome(1.0 - 5e-8, 1.0) == FLAT
    assert step_outcome(1.0 - 1e-6, 1.0) == DOWN and step_outcome(float("nan"), 1.0) == DOWN


#: The points of the test below: (scheme, overrides) under each reading, at the quick profile's
#: 40 slots; the qos points with their rate floors (the paper's largest, 0.02, included).
POINTS = [
    ("upper_bound", {}),
    ("planned", {}),
    ("random", {}),
    ("hover", {}),
    ("planned", {"scenario.rows": 50, "scenario.cols": 50}),
    ("upper_bound", {"noma.min_rate_bps_hz": 0.01}),
    ("upper_bound", {"noma.min_rate_bps_hz": 0.02}),
]


def _episode(scheme: str, beta: float, overrides: dict):
    from aisle.schemes import evaluate_scheme

    c = load_configs(
        PARAMS,
        {"channel.beta": beta, "scenario.slots": 40, "planning.explore_iter": 4, "planning.rounds": 3, **overrides},
    )
    return evaluate_scheme(scheme, c.scenario, c.learning, 0, planning=c.planning)[0]


@pytest.mark.slow
@pytest.mark.parametrize("reading,beta", [("as-printed", 1e-5), ("free-space", 1e-4)])
@pytest.mark.parametrize(
    "scheme,overrides", POINTS, ids=[f"{s}-{'-'.join(map(str, o.values())) or 'default'}" for s, o in POINTS]
)
def test_gains_perturbed_by_1e_12_make_the_same_decisions(reading, beta, scheme, overrides):
    """Every gain scaled by about 1 + 1e-12 (the path gain at 1 m, beta, by 1 + 1e-12): the same
    association and decoding order in every slot and the same count of rejected solver steps over
    the episode, and a total EE within 1e-6 (oracle: the unperturbed episode). Without the bands
    (exact comparisons, P3 at Clarabel's 1e-7) the planner's 50² point gained two rejected steps
    and the qos points other associations (docs/model.md, decisions)."""
    a = _episode(scheme, beta, overrides)
    b = _episode(scheme, beta * (1.0 + 1e-12), overrides)
    assert np.array_equal(a.assoc, b.assoc), np.nonzero((a.assoc != b.assoc).any(1))[0]
    assert np.array_equal(a.order, b.order), np.nonzero((a.order != b.order).any(1))[0]
    assert a.solver_failures == b.solver_failures
    assert abs(a.total_ee - b.total_ee) <= 1e-6 * a.total_ee
