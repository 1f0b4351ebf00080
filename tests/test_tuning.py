"""The tuning search (aisle/experiments/tuning.py, issue 25): its points, its rule against a table
written by hand, and the winners' way into every run (``learning.tuned``)."""

from __future__ import annotations

import copy

import pandas as pd
import pytest

from aisle.config import ParamError, load_configs, tuned_overrides
from aisle.experiments import tuning as T
from aisle.experiments.points import TUNING, all_points, experiments_config, figure_points, keys, load, resolve

from .conftest import PARAMS


def test_the_search_runs_every_configuration_on_every_layout_and_seed():
    """Count: per scheme, configurations x users seeds x seeds; each point's scenario holds its
    layout (users drawn from its seed), its learning section the configuration's values and none
    of ``learning.tuned``, under the search's reading."""
    raw = load(PARAMS)
    raw["learning"]["tuned"] = {"tdq": {"dqn.lr": 0.123}}  # a winner: it must not leak into the search
    spec = raw["figures"]["tuning"]
    grid = spec["paper"]
    pts = all_points(raw, "paper", TUNING)
    want = sum(len(c) for c in spec["search"].values()) * len(grid["users_seeds"]) * len(grid["seeds"])
    assert len(pts) == want
    default_users = resolve(raw, "paper", figure_points(raw, "paper", "trajectories")[0]).scenario.users_xyz
    for p in pts:
        r = resolve(raw, "paper", p)
        assert r.scenario.users_xyz.tolist() != default_users.tolist()  # another layout than the figures'
        assert r.lcfg.dqn.lr != 0.123
        for key, value in spec["search"][p.scheme][p.x["config"]].items():
            section, _, leaf = key.rpartition(".")
            node = getattr(r.lcfg, section) if section else r.lcfg
            got = getattr(node, leaf)
            assert got == (tuple(value) if isinstance(value, list) else value)
    assert {p.reading for p in pts} == {spec["reading"]}
    # the users seeds of the search are none a figure reports
    layouts = raw["figures"]["layouts"]["paper"]["users_seeds"] + [raw["scenario"]["users_seed"]]
    assert not set(grid["users_seeds"]) & set(layouts)


def test_a_tuned_value_reaches_its_schemes_runs_only():
    """Oracle: the tuned value read back from the resolved config; another scheme's point keeps its
    own, and the keys follow the values, not the tuned table (a run whose values are untouched
    keeps its key)."""
    raw = load(PARAMS)
    raw["learning"]["tuned"] = {}  # the untuned base (params.yaml's own winners aside)
    tuned = copy.deepcopy(raw)
    tuned["learning"]["tuned"] = {"tdq": {"dqn.n_step": 4, "hidden": [32, 32]}}
    point = {p.scheme: p for p in figure_points(raw, "quick", "trajectories")}
    r_tdq, r_tps = resolve(tuned, "quick", point["tdq"]), resolve(tuned, "quick", point["tps"])
    assert r_tdq.lcfg.dqn.n_step == 4 and r_tdq.lcfg.hidden == (32, 32)
    assert r_tps.lcfg.dqn.n_step == raw["learning"]["dqn"]["n_step"] and r_tps.lcfg.hidden == (64, 64)
    assert keys(r_tps, "c") == keys(resolve(raw, "quick", point["tps"]), "c")
    assert keys(r_tdq, "c") != keys(resolve(raw, "quick", point["tdq"]), "c")
    # the same values set by hand: the same run
    by_hand = resolve(raw, "quick", point["tdq"]).configs.raw
    assert tuned_overrides(tuned, "tdq") == {"learning.dqn.n_step": 4, "learning.hidden": [32, 32]}
    again = load_configs(by_hand, {"learning.dqn.n_step": 4, "learning.hidden": [32, 32]})
    assert again.learning == r_tdq.lcfg


@pytest.mark.parametrize(
    "tuned, key",
    [
        ({"upper_bound": {"dqn.lr": 1e-3}}, "learning.tuned.upper_bound"),
        ({"tdq": {"dqn.lr": -1.0}}, "learning.tuned.tdq.dqn.lr"),
        ({"tdq": {"dqn.nstep": 3}}, "learning.tuned.tdq.dqn.nstep"),
    ],
)
def test_a_bad_tuned_entry_is_refused_naming_its_key(tuned, key):
    raw = load(PARAMS)
    raw["learning"]["tuned"] = tuned
    with pytest.raises(ParamError) as err:
        load_configs(raw)
    assert err.value.key == key


@pytest.mark.parametrize(
    "change, key",
    [
        ({"tdq": {"n10": {"dqn.n_step": 10}}}, "figures.tuning.search.tdq"),  # no default
        ({"tdq": {"default": {}, "bad": {"dqn.n_step": 0}}}, "figures.tuning.search.tdq.bad.dqn.n_step"),
        ({"random": {"default": {}}}, "figures.tuning.search.random"),
    ],
)
def test_a_bad_search_is_refused_naming_its_key(change, key):
    raw = load(PARAMS)
    raw["figures"]["tuning"]["search"] = change
    with pytest.raises(ParamError) as err:
        experiments_config(raw)
    assert err.value.key == key


def _runs(rows):
    return pd.DataFrame(
        [
            {"scheme": s, "config": c, "order": o, "users_seed": 11 + k % 2, "seed": k // 2, "total_ee": ee}
            for s, c, o, ees in rows
            for k, ee in enumerate(ees)
        ]
    )


def test_the_rule_picks_the_best_mean_and_breaks_ties_to_the_first():
    """Oracle: means by hand. tdq: n10 is 2 % above the default (a win), lr within 1 % of n10 (a tie,
    but listed after it). tps: a config 0.5 % above the default ties and the default stays.
    aisle: the best mean has a failed run (NaN) and cannot win; one short of runs cannot either."""
    nan = float("nan")
    runs = _runs(
        [
            ("tdq", "default", 0, [1.0, 1.0, 1.0, 1.0]),
            ("tdq", "n10", 1, [1.0, 1.04, 1.0, 1.04]),  # mean 1.02
            ("tdq", "lr", 2, [1.021, 1.021, 1.021, 1.021]),  # within 1 % of the best (1.021)
            ("tps", "default", 0, [2.0, 2.0, 2.0, 2.0]),
            ("tps", "wide", 1, [2.01, 2.01, 2.01, 2.01]),
            ("aisle", "default", 0, [3.0, 3.0, 3.0, 3.0]),
            ("aisle", "lr", 1, [9.0, nan, 9.0, 9.0]),
            ("aisle", "short", 2, [9.0, 9.0, 9.0]),
            ("aisle", "target", 3, [3.1, 3.1, 3.1, 3.1]),
        ]
    )
    table = T.search_table(runs, {"tdq": {"n10": {"dqn.n_step": 10}}})
    assert T.winners(table) == {"tdq": "n10", "tps": "default", "aisle": "target"}
    by = table.set_index(["scheme", "config"])
    assert by.loc[("tdq", "n10"), "mean_total_ee"] == pytest.approx(1.02)
    assert by.loc[("tdq", "n10"), "sets"] == "dqn.n_step=10" and by.loc[("tdq", "default"), "sets"] == "-"
    assert bool(by.loc[("tdq", "n10"), "winner"]) and not bool(by.loc[("tdq", "lr"), "winner"])
    assert table.winner.sum() == 3
    assert pd.isna(by.loc[("aisle", "lr"), "mean_total_ee"])


def test_the_quick_search_runs_end_to_end(tmp_path):
    """The tuning stages on the quick grid: every point stored and verified, the table's runs the
    grid's, and the winners the rule's on the stored numbers (recomputed here by hand)."""
    from aisle.experiments.runner import expert_stage, runs_stage

    raw = load(PARAMS)
    params = tmp_path / "params.yaml"
    import yaml

    small = copy.deepcopy(raw)
    small["experiments"]["profiles"]["quick"].update({"scenario.slots": 6, "learning.expert_pairs": 12})
    small["experiments"]["profiles"]["quick"].update({"learning.episodes": 2, "learning.iq.learn_start": 6})
    small["figures"]["tuning"]["search"] = {
        s: dict(list(c.items())[:2]) for s, c in raw["figures"]["tuning"]["search"].items() if s in ("tdq", "aisle")
    }
    params.write_text(yaml.safe_dump(small))
    expert_stage(params, "quick", tmp_path / "expert", workers=1, study=TUNING)
    done = runs_stage(params, "quick", tmp_path / "expert", tmp_path / "runs", workers=1, study=TUNING)
    assert done["points"] == 4 and done["trainings"] == 4
    df = T.tuning_data(tmp_path / "runs", small["figures"]["tuning"]["reading"])
    assert len(df) == 4 and (df.constraint_violations == 0).all()
    table = T.search_table(df)
    for scheme, g in df.groupby("scheme"):
        means = g.groupby("config", sort=False).total_ee.mean()
        best = means.max()
        first_tied = next(c for c in ("default", *means.index) if means[c] >= best - 0.01 * abs(best))
        assert T.winners(table)[scheme] == first_tied


def test_params_yaml_holds_the_committed_search_s_winners():
    """The winners in learning.tuned are the ones the committed search table names (a scheme whose
    default won has no entry), each set to its winning configuration's values."""
    import json

    raw = load(PARAMS)
    won = json.loads((PARAMS.parent / "figures" / "tuning.json").read_text())
    search = raw["figures"]["tuning"]["search"]
    want = {s: search[s][w["winner"]] for s, w in won.items() if search[s][w["winner"]]}
    assert raw["learning"]["tuned"] == want


def test_the_search_stages_depend_on_every_learning_key_but_the_winners():
    """The search never applies ``learning.tuned`` (test above), so writing the winners there must
    not make its own stages stale, while any other learning key must: the stages list each
    learning key of params.yaml but ``tuned``, and not the whole section."""
    from aisle.experiments.pipeline import tuning_pipeline

    wanted = {f"learning.{k}" for k in load(PARAMS)["learning"]} - {"learning.tuned"}
    for name in ("tuning_expert", "tuning_runs"):
        params = tuning_pipeline()["stages"][name]["params"]
        assert "learning" not in params and "learning.tuned" not in params
        assert {p for p in params if p.startswith("learning.")} == wanted
