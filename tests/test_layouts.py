"""Orderings across user layouts: the Wilson interval and the k-of-K counts."""

from __future__ import annotations

import pandas as pd
import pytest
from scipy import stats

from aisle.experiments.layouts import ORDERINGS, layout_claims, wilson
from aisle.experiments.points import figure_points, load, resolve
from aisle.identity import scenario_inputs

from .conftest import PARAMS


@pytest.mark.parametrize("k, n", [(10, 10), (5, 10), (0, 7), (3, 4), (1, 1)])
def test_the_wilson_interval_is_the_score_tests_acceptance_region(k, n):
    """Oracle: the interval's ends are the shares p at which the two-sided score test of k of n
    just rejects at 5 %: (k - n p)^2 = z^2 n p (1 - p), z the 97.5 % normal quantile."""
    lo, hi = wilson(k, n)
    z = stats.norm.ppf(0.975)
    for p in (lo, hi):
        if 0.0 < p < 1.0:
            assert (k - n * p) ** 2 == pytest.approx(z**2 * n * p * (1 - p), rel=2e-3)
    assert lo <= k / n <= hi
    assert (lo == 0.0) == (k == 0) and (hi == 1.0) == (k == n)


def _table(ee_by_layout):
    rows = [
        {"x": layout, "scheme": scheme, "seed": 0, "total_ee": ee}
        for layout, ee in ee_by_layout.items()
        for scheme, ee in ee.items()
    ]
    return pd.DataFrame(rows)


def test_each_claim_counts_the_layouts_where_it_holds():
    layouts = {
        1: {"aisle": 2.0, "fsd": 1.0, "tdq": 0.95, "tps": 0.5, "upper_bound": 2.01, "random": 3.0, "planned": 4.0},
        2: {"aisle": 1.0, "fsd": 2.0, "tdq": 1.5, "tps": 1.6, "upper_bound": 1.0, "random": 0.5, "planned": 1.0},
        3: {"aisle": 3.0, "fsd": 1.0, "tdq": 0.9, "tps": 0.1, "upper_bound": 3.1, "random": 1.0, "planned": 2.9},
    }
    for layout, ddpg, circle in ((1, 1.2, 1.0), (2, 1.9, 1.55), (3, 0.5, 2.5)):
        layouts[layout] |= {"tdq_ddpg": ddpg, "circle": circle}
    got = layout_claims(_table(layouts)).set_index("claim")
    want = {  # by hand, from the table above
        "AISLE > FSD": 2,  # layouts 1, 3
        "FSD ≈ TDQ (within 10 %)": 2,  # 1 (5 %), 3 (exactly 10 %); not 2 (25 %)
        "TDQ > TPS": 2,
        "AISLE within 0.8 % of the upper bound (1 %)": 2,  # 1 (0.5 %), 2 (0 %); not 3 (3.2 %)
        "AISLE > random (beyond the paper)": 2,
        "the upper bound bounds planned (beyond the paper)": 2,  # 2 (equal), 3
        "FSD ≈ TDQ-DDPG (within 10 %; TDQ's continuous half)": 1,  # 2 (5 %); not 1 (17 %), 3
        "TDQ > circle (beyond the paper: a floor in its own move set)": 0,  # 0.95 < 1, 1.5 < 1.55, 0.9 < 2.5
        "TDQ-DDPG > circle (beyond the paper)": 2,  # 1, 2
        "TPS > circle (beyond the paper: a floor in its own move set)": 1,  # 2 (1.6 > 1.55)
        "AISLE > circle (beyond the paper)": 2,  # 1, 3
    }
    assert set(got.index) == set(ORDERINGS)
    for claim, k in want.items():
        assert (got.loc[claim, "holds"], got.loc[claim, "layouts"]) == (k, 3), claim
        assert (got.loc[claim, "low"], got.loc[claim, "high"]) == pytest.approx(wilson(k, 3))


def test_a_claim_without_its_schemes_is_left_out():
    got = layout_claims(_table({1: {"aisle": 1.0, "fsd": 0.5}, 2: {"aisle": 1.0, "fsd": 2.0}}))
    assert list(got.claim) == ["AISLE > FSD"] and got.holds.item() == 1


def test_a_layout_is_the_default_point_with_other_users():
    """Each layouts point is the trajectories figure's default point but the users seed: the same
    scenario otherwise, and users drawn from its seed (the seed-7 layout is the default itself)."""
    raw = load(PARAMS)
    default = resolve(raw, "quick", figure_points(raw, "quick", "trajectories")[0]).scenario
    for p in figure_points(raw, "quick", "layouts"):
        sc = resolve(raw, "quick", p).scenario
        assert scenario_inputs(sc, ignore=("users_xyz",)) == scenario_inputs(default, ignore=("users_xyz",))
        assert (sc.users_xyz == default.users_xyz).all() == (p.x == raw["scenario"]["users_seed"])


def test_lines_and_claims_compare_points_on_their_common_seeds():
    """A default point with three seeds beside single-seed points: the common seeds are the one
    every point has (a mean of three beside one draw would bias every gain); a scheme with the
    same seeds everywhere keeps them all."""
    from aisle.analysis.plots import common_seeds

    rows = [("aisle", x, s, 1.0 + s) for x in ("20", "30") for s in ((0, 1, 2) if x == "20" else (0,))]
    rows += [("random", x, s, 2.0) for x in ("20", "30") for s in (0, 1)]
    df = pd.DataFrame(rows, columns=["scheme", "x_label", "seed", "total_ee"])
    kept = common_seeds(df)
    assert sorted(kept[kept.scheme == "aisle"].seed) == [0, 0]
    assert sorted(kept[kept.scheme == "random"].seed) == [0, 0, 1, 1]
    assert common_seeds(df.iloc[:0]).empty


def test_a_sweep_table_shows_the_line_and_the_default_points_spread_apart():
    """The table of a sweep notebook holds what its plot draws: the line at the default point is
    seed 0's value (the seed every point has), not the mean of its three seeds, and the default
    point's three seeds appear as their own mean, min, max and count."""
    from aisle.experiments.figures import sweep_table

    rows = [("aisle", x, s, 1.0 + s + (x == "30")) for x in ("20", "30") for s in ((0, 1, 2) if x == "20" else (0,))]
    rows += [("upper_bound", x, 0, 5.0 if x == "20" else 6.0) for x in ("20", "30")]  # one seed everywhere
    table = sweep_table(pd.DataFrame(rows, columns=["scheme", "x_label", "seed", "total_ee"]))
    line, spread = table["seeds every point has"], table["default point"]
    assert line.loc["aisle", "20"] == 1.0 and line.loc["aisle", "30"] == 2.0
    assert spread.loc["aisle"].to_dict() == {"spread at": "20", "mean": 2.0, "min": 1.0, "max": 3.0, "seeds": 3}
    # the default point is one x for all: a single-seed scheme's there too, not its first x by chance
    assert spread.loc["upper_bound"].to_dict() == {"spread at": "20", "mean": 5.0, "min": 5.0, "max": 5.0, "seeds": 1}
