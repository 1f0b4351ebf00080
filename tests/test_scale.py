"""The scale study beyond the paper's 3 users and 2 IRSs (issue 27): its params, points, tables and
the figure the quick pipeline drew from them."""

from __future__ import annotations

import copy
import json

import numpy as np
import pandas as pd
import pytest
import yaml

from aisle.config.fields import ParamError
from aisle.config.scenario import IRS_SITES
from aisle.experiments import scale as S
from aisle.experiments.points import experiments_config, load, resolve, scale_points
from aisle.learning.env import UavEnv

from .test_notebooks import READINGS, on_quick_outputs, quick_outputs  # noqa: F401 (a fixture)


def _with_scale(raw_params, profile="quick", **block):
    raw = copy.deepcopy(raw_params)
    raw["figures"]["scale"][profile].update(block)
    return raw


@pytest.mark.parametrize(
    ("block", "key", "words"),
    [
        ({"sizes": [[3, 2], [3, 2]]}, "figures.scale.quick.sizes", "more than once"),
        ({"sizes": [[3, 5]]}, "figures.scale.quick.sizes", "documented sites"),
        ({"sizes": [[3, 2, 1]]}, "figures.scale.quick.sizes", "pairs of integers"),
        ({"sizes": [[0, 2]]}, "figures.scale.quick.sizes", ">= 1"),
        ({"users_seeds": [1, 1]}, "figures.scale.quick.users_seeds", "more than once"),
        ({"seeds": [0, 0]}, "figures.scale.quick.seeds", "more than once"),
    ],
)
def test_an_inconsistent_scale_study_is_refused_naming_its_key(raw_params, block, key, words):
    with pytest.raises(ParamError) as err:
        experiments_config(_with_scale(raw_params, **block))
    assert err.value.key == key and words in str(err.value)


def test_the_scale_study_needs_the_upper_bound_and_drawn_users(raw_params):
    raw = copy.deepcopy(raw_params)
    raw["figures"]["scale"]["schemes"] = ["aisle", "random"]
    with pytest.raises(ParamError, match="upper_bound") as err:
        experiments_config(raw)
    assert err.value.key == "figures.scale.schemes"
    raw["figures"]["scale"]["schemes"] = ["aisle", "upper_bound", "aisle"]
    with pytest.raises(ParamError, match="more than once") as err:
        experiments_config(raw)
    assert err.value.key == "figures.scale.schemes"
    raw = copy.deepcopy(raw_params)
    raw["scenario"]["users_xyz_m"] = [[1.0, 2.0, 0.0]] * 3
    with pytest.raises(ParamError, match="users_seeds draw none") as err:
        experiments_config(raw)
    assert err.value.key == "scenario.users_xyz_m"


def test_a_scale_point_is_the_scale_scenario_of_its_size_and_layout(raw_params, scenario):
    """Oracle: :func:`aisle.experiments.scale.scale_scenario`, which draws the users itself (one
    uniform draw over the area from the users seed) and places the documented sites; the points
    reach the same scenario through params overrides and Scenario.from_dict's own draw. Every
    reading x size x layout x scheme x seed is one point."""
    raw = _with_scale(raw_params, sizes=[[4, 3], [8, 4]], users_seeds=[5, 2])
    points = scale_points(raw, "quick")
    spec = experiments_config(raw).scale
    assert len(points) == len(READINGS) * 2 * 2 * len(spec.schemes) * len(spec.quick.seeds)
    for p in points:
        n, s, u = p.x
        sc = resolve(raw, "quick", p).scenario
        want = S.scale_scenario(scenario, n, s, u)
        assert sc.n_users == n and sc.n_irs == s
        np.testing.assert_array_equal(sc.users_xyz, want.users_xyz)
        np.testing.assert_array_equal(sc.irs_xyz, np.array(IRS_SITES[s]))
    two = {tuple(p.x): resolve(raw, "quick", p).scenario.users_xyz for p in points}
    assert not np.array_equal(two[(8, 4, 5)], two[(8, 4, 2)])  # another seed, another layout


def test_the_fitted_growth_recovers_a_power_law():
    """Oracle: y = 3 x^1.5 exactly, and x^2 with log-symmetric wobbles."""
    x = np.array([6.0, 8.0, 12.0, 32.0])
    fit = S.fit_growth(x, 3.0 * x**1.5)
    assert fit == {"a": pytest.approx(3.0, rel=1e-6), "b": pytest.approx(1.5, rel=1e-6)}
    wobble = 3.0 * x**2 * np.exp(np.array([0.1, -0.1, -0.1, 0.1]))
    assert S.fit_growth(x, wobble)["b"] == pytest.approx(2.0, abs=0.15)
    assert S.fit_growth([6.0, 6.0, 8.0], [1.0, 2.0, 3.0]) is None  # two distinct sizes: no fit
    assert S.fit_growth(x, [1.0, 0.0, 2.0, 3.0]) is None  # a zero count has no logarithm


def test_the_growth_table_fits_the_layout_means_of_each_size():
    cost = pd.DataFrame(
        {
            "n_users": [3, 3, 4, 6, 8],
            "n_irs": [4, 4, 4, 4, 4],
            "search": ["local"] * 5,
        }
    )
    cost["ns"] = cost.n_users * cost.n_irs
    for col in S.GROWTH:
        cost[col] = 2.0 * cost.ns.astype(float) ** 1.25
    cost.loc[1, "evaluated_per_slot"] = 3 * cost.loc[0, "evaluated_per_slot"]  # two layouts of one size: a mean
    exhaustive = cost.iloc[[0]].assign(search="exhaustive", n_irs=2, ns=6, evaluated_per_slot=1e6)
    g = S.growth_table(pd.concat([cost, exhaustive])).set_index("cost")  # the exhaustive row left out
    assert (g.sizes == 4).all()
    assert g.loc["solved_per_slot", "b"] == pytest.approx(1.25, rel=1e-6)
    means = cost.groupby("n_users")[["ns", "evaluated_per_slot"]].mean()  # oracle: numpy's own fit of the means
    b, log_a = np.polyfit(np.log(means.ns), np.log(means.evaluated_per_slot), 1)
    assert g.loc["evaluated_per_slot", "b"] == pytest.approx(b, rel=1e-5)
    assert g.loc["evaluated_per_slot", "a"] == pytest.approx(np.exp(log_a), rel=1e-5)
    few = S.growth_table(cost[cost.n_users <= 4])
    assert few.b.isna().all() and (few.sizes == 2).all()


def test_the_claims_count_the_layouts_within_the_tolerance():
    """Oracle: ratios written by hand (AISLE's seeds averaged per layout first)."""
    df = pd.DataFrame(
        {
            "scheme": ["aisle"] * 5 + ["upper_bound"],
            "n_users": [8, 8, 8, 8, 3, 8],
            "n_irs": [4] * 4 + [2, 4],
            "users_seed": [1, 1, 2, 3, 1, 1],
            "vs_upper_bound": [0.95, 0.75, 0.92, 0.89, 1.0, 1.0],
        }
    )
    c = S.scale_claims(df, within=0.10).set_index(["n_users", "n_irs"])
    big = c.loc[(8, 4)]
    assert (big.holds, big.layouts) == (1, 3)  # layout 1's mean 0.85 and layout 3's 0.89 miss 0.90
    assert big["worst"] == pytest.approx(0.85) and big["median"] == pytest.approx(0.89)
    assert big["best"] == pytest.approx(0.92)
    assert "at least 90 % of the upper bound at N = 8, S = 4" in big.claim
    assert c.loc[(3, 2)].holds == 1


def test_an_exhaustive_cells_expert_slot_evaluates_every_association(scenario):
    """Oracle: S^N. Exhaustively every association is evaluated each slot (the first slot's all
    solved); locally far fewer (about 1 + S + N (S - 1) a pass), and what it solved is what the memo holds."""
    sc = S.scale_scenario(scenario, 3, 3, 1).replace(traversal_search="exhaustive")
    c = S.slot_cost(sc, 3)
    assert (c["evaluated"] == 27).all() and c["solved"][0] == 27
    assert (c["solved"] <= c["evaluated"]).all() and (c["p2_solves"] >= c["solved"]).all()
    local = S.slot_cost(sc.replace(traversal_search="local"), 3)
    assert (local["evaluated"] < 27).all() and (local["solved"] <= local["evaluated"]).all()
    env = UavEnv(sc.replace(traversal_search="local", slots=3), warm_start=True)  # oracle: the memo's size
    env.reset()
    for _ in range(3):
        env.step(env.expert_action())
    assert local["solved"].sum() == len(env.cache)


def test_the_gap_table_measures_only_where_the_exhaustive_search_fits(raw_params):
    """Only cells with S^N <= the cap run the exhaustive search; a slot whose two searches kept the
    same association has no gap, and none is below zero beyond the tie band."""
    raw = _with_scale(raw_params, sizes=[[2, 2], [3, 3]], users_seeds=[1])
    cells = {}
    for p in scale_points(raw, "quick"):
        if p.reading == READINGS[0] and p.scheme == "upper_bound":
            cells[tuple(p.x)] = resolve(raw, "quick", p)
    g = S.gap_table(cells, slots=2, max_associations=8)
    assert set(zip(g.n_users, g.n_irs, strict=True)) == {(2, 2)}
    assert (g.exhaustive_evaluated == 4).all()
    assert (g.gap[g.same] == 0.0).all() and (g.gap >= -1e-9).all()
    np.testing.assert_allclose(g.gap, 1.0 - g.local_ee / g.exhaustive_ee, rtol=0, atol=1e-15)
    # oracle at the start: the best slot EE over every association, each solved on its own
    r = cells[(2, 2, 1)]
    env = UavEnv(r.scenario.replace(traversal_search="exhaustive"), warm_start=r.lcfg.warm_start)
    env.reset()
    assert g.exhaustive_ee.iloc[0] == max(rec.ee for rec in env.all_records())
    assert S.gap_table(cells, slots=1, max_associations=2).columns.tolist() == S.GAP_COLUMNS  # none fits: empty


# --- the quick pipeline's scale figure ---------------------------------------------------------


@on_quick_outputs
@pytest.mark.parametrize("reading", READINGS)
def test_the_scale_figure_holds_every_size_and_layout_with_ratios_to_its_upper_bound(reading, quick_outputs):  # noqa: F811
    params, out, _ = quick_outputs
    raw = yaml.safe_load(params.read_text())
    want = raw["figures"]["scale"]["quick"]
    table = pd.read_csv(out / reading / "scale.csv")
    assert f"scale, quick profile, reading {reading}".encode() in (out / reading / "scale.png").read_bytes()
    assert (out / reading / "scale.pdf").read_bytes().startswith(b"%PDF")
    assert {(int(n), int(s)) for n, s in zip(table.n_users, table.n_irs, strict=True)} == {
        tuple(p) for p in want["sizes"]
    }
    assert set(table.users_seed) == set(want["users_seeds"])
    assert set(table.scheme) == set(raw["figures"]["scale"]["schemes"])
    assert (table.constraint_violations == 0).all() and (table.solver_failures == 0).all()
    cell = ["n_users", "n_irs", "users_seed"]
    bound = table[table.scheme == "upper_bound"].set_index(cell).total_ee
    ratio = table.total_ee / bound.reindex(pd.MultiIndex.from_frame(table[cell])).values
    np.testing.assert_allclose(table.vs_upper_bound, ratio, rtol=1e-12)
    gap = pd.read_csv(out / reading / "scale_gap.csv")
    assert (gap.associations <= S.GAP_MAX_ASSOCIATIONS).all()
    assert (gap.associations == gap.n_irs**gap.n_users).all() and (gap.exhaustive_evaluated == gap.associations).all()
    cost = pd.read_csv(out / reading / "scale_cost.csv")
    assert set(cost.search[cost.associations > 64]) <= {"local"} and set(cost.search[cost.associations <= 64]) <= {
        "exhaustive"
    }
    claims = pd.read_csv(out / reading / "scale_claims.csv")
    aisle = table[table.scheme == "aisle"].groupby(["n_users", "n_irs", "users_seed"]).vs_upper_bound.mean()
    for r in claims.itertuples():
        per = aisle.loc[(r.n_users, r.n_irs)]
        assert r.holds == int((per >= 1 - S.WITHIN).sum()) and r.layouts == len(per)
    metrics = json.loads((out / reading / "scale.json").read_text())
    assert set(metrics["vs_upper_bound"]) == set(raw["figures"]["scale"]["schemes"])


@on_quick_outputs
@pytest.mark.parametrize("reading", READINGS)
def test_the_scale_figure_redraws_from_its_committed_tables(reading, quick_outputs):  # noqa: F811
    """Oracle: the scale store and the model. The committed tables read back equal what the data
    functions compute from them (a clone without the store draws the same numbers)."""
    from aisle.experiments import figures as F
    from aisle.experiments.scale import scale_claims, scale_data, scale_tables

    params, out, runs = quick_outputs
    store = runs.parent / "scale"
    committed = F.Committed("quick", out)
    same = lambda a, b: pd.testing.assert_frame_equal(a, b, check_dtype=False, check_exact=True)  # noqa: E731
    same(scale_data(store, reading), scale_data(committed, reading))
    for a, b in zip(
        scale_tables(store, params, "quick", reading), scale_tables(committed, params, "quick", reading), strict=True
    ):
        same(a, b)
    _, cost = scale_tables(committed, params, "quick", reading)
    same(S.growth_table(cost), pd.read_csv(out / reading / "scale_growth.csv"))
    same(scale_claims(scale_data(committed, reading)), pd.read_csv(out / reading / "scale_claims.csv"))


def test_the_scale_points_of_the_params_file_load(raw_params):
    """The committed study: every size's S has documented sites, and the paper profile's sizes
    are the issue's N x S grid."""
    spec = experiments_config(raw_params).scale
    assert {tuple(p) for p in spec.paper.sizes} == {(n, s) for n in (3, 4, 6, 8) for s in (2, 3, 4)}
    assert len(spec.paper.users_seeds) >= 3


def test_the_module_load_validates(tmp_path, write_params):
    path = write_params({"figures.scale.paper.sizes": [[3, 7]]})
    with pytest.raises(ParamError) as err:
        load(path)
    assert err.value.key == "figures.scale.paper.sizes"
