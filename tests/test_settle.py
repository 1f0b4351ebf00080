"""Training until settled (``learning.settle_window``): the stopping rule, the loop, the cap."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from aisle.config import SCHEMES
from aisle.learning.log import settled, time_to_converge
from aisle.learning.loop import train


def test_settled_is_the_last_window_inside_the_band():
    log = [{"episode": k, "total_ee": v} for k, v in enumerate((1.0, 2.0, 3.0, 3.02, 2.99, 3.01))]
    assert settled(log, 3, 0.01) and settled(log, 4, 0.01)  # mean 3.005: all within 0.03
    assert not settled(log, 5, 0.01)  # 2.0 is in
    assert not settled(log[:2], 3, 0.5)  # fewer episodes than the window
    # the retrospective rule dates the same band from its start (last 3 episodes' mean, 1 %)
    assert time_to_converge(log, tol=0.01, last=3)[0] == 2
    # on the greedy evaluations: only the finite values count (NaN: no evaluation that episode)
    nan = float("nan")
    greedy = [{"greedy_ee": v} for v in (5.0, nan, 2.0, nan, 3.0, nan, 3.01, 2.99, nan)]
    assert settled(greedy, 3, 0.01, "greedy_ee") and not settled(greedy, 4, 0.01, "greedy_ee")
    assert not settled(greedy[:2], 2, 10.0, "greedy_ee")  # one evaluation only


class _Scripted:
    """An env whose episodes last one step and score the scripted total EE, and an agent that
    counts what it is asked: enough of the loop's contract to watch when it stops."""

    def __init__(self, ees):
        self.ees, self.k, self.total_ee, self.records = list(ees), 0, 0.0, []

    def reset(self, options=None):
        return np.zeros(1, np.float32), {}

    def step(self, action):
        self.total_ee = self.ees[min(self.k, len(self.ees) - 1)]
        self.k += 1
        return np.zeros(1, np.float32), self.total_ee, False, True, {}


class _Agent:
    updates = 0

    def act(self, obs, rng):
        return 0

    def observe(self, *args):
        pass

    def ready(self):
        return False

    def state_dict(self):
        return {}

    def load_state_dict(self, state):
        pass


@pytest.mark.parametrize(
    "ees, episodes, cap, want",
    [
        ([1, 2, 3, 3, 3, 3, 3, 3], 2, 50, 5),  # settles at episodes 2-4 (3, 3, 3)
        ([3, 3, 3, 3, 3], 4, 50, 4),  # settled before the least: stops at the least
        (list(range(1, 40)), 2, 7, 7),  # never settles: the cap
    ],
)
def test_training_stops_when_settled_or_at_the_cap(ees, episodes, cap, want, tmp_path):
    def run(resume):
        return train(
            _Scripted(ees),
            _Agent(),
            episodes,
            np.random.default_rng(0),
            until=lambda log: settled(log, 3, 0.01),
            max_episodes=cap,
            checkpoint=tmp_path / "c.pt",
            checkpoint_every=100,
            resume=resume,
            run_key="k",
        )

    log = run(resume=False)
    assert len(log) == want
    # the last checkpoint is the stopping episode's: a resume has nothing to do
    assert [r["total_ee"] for r in run(resume=True)] == [r["total_ee"] for r in log]


def test_without_a_rule_it_trains_exactly_the_episodes(tmp_path):
    log = train(_Scripted([3.0] * 10), _Agent(), 6, np.random.default_rng(0), max_episodes=50)
    assert len(log) == 6


def test_a_cap_below_the_least_is_refused(raw_params):
    import copy

    from aisle.config import ParamError
    from aisle.config.learning import LearningConfig

    raw = copy.deepcopy(raw_params)
    raw["learning"]["max_episodes"] = raw["learning"]["episodes"] - 1
    with pytest.raises(ParamError, match="learning.max_episodes"):
        LearningConfig.from_dict(raw)


def test_a_scheme_trains_until_settled(tiny):
    """AISLE with the rule on: at least ``episodes``, at most the cap, and it stopped either settled
    or at the cap."""
    import dataclasses

    from aisle.learning.loop import greedy_episode
    from aisle.schemes import make_env, train_scheme

    raw, scenario, lcfg = tiny
    cfg = dataclasses.replace(lcfg, settle_window=2, settle_every=2, settle_tol=0.05, max_episodes=12)
    tr = train_scheme("aisle", scenario, cfg, 0)
    assert cfg.episodes <= len(tr.log) <= 12
    assert settled(tr.log, 2, 0.05, "greedy_ee") or len(tr.log) == 12
    if len(tr.log) > cfg.episodes:  # it went on because the evaluations before were not settled
        assert not settled(tr.log[:-1], 2, 0.05, "greedy_ee")
    evaluated = [row["episode"] for row in tr.log if np.isfinite(row["greedy_ee"])]
    assert evaluated == list(range(1, len(tr.log), 2))  # after every second episode
    if len(tr.log) % 2 == 0:  # the last evaluation is of the final weights: the evaluation episode's own
        env = make_env(SCHEMES["aisle"], cfg.train_scenario(scenario), cfg)
        assert tr.log[-1]["greedy_ee"] == greedy_episode(env, tr.policy())
    # without settling, no evaluations, and the same training up to the fixed count (evaluating
    # changes neither the weights nor the Generator): the settling figure judges the fixed count on
    # the capped run's evaluations
    plain = train_scheme("aisle", scenario, lcfg, 0)
    assert all(np.isnan(row["greedy_ee"]) for row in plain.log)
    same = ("total_ee", "total_reward", "loss", "updates", "epsilon")
    assert [[r[c] for c in same] for r in plain.log] == [[r[c] for c in same] for r in tr.log[: len(plain.log)]]


def _store_point(root, figure, scheme, x, key, ees, reading="r"):
    """One point of a hand-written run store: its training curve (each episode's greedy
    evaluation the same number) and its evaluation summary."""
    import csv

    from aisle.files import write_record

    (root / "train" / key).mkdir(parents=True)
    with open(root / "train" / key / "training.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["episode", "total_ee", "greedy_ee"])
        w.writerows([i, ee - 0.5, ee] for i, ee in enumerate(ees))
    (root / "eval" / key).mkdir(parents=True)
    summary = {"total_ee": 10.0 * len(ees), "avg_effective_throughput": 1.0, "converge_episode": None}
    summary |= {"training_episodes": len(ees), "solver_failures": 0, "constraint_violations": 0, "slots": 5}
    write_record(root / "eval" / key / "summary.json", summary)
    point = {"reading": reading, "figure": figure, "x": x, "scheme": scheme, "seed": 0}
    return point | {"eval_key": key, "train_key": key}


def test_the_settling_figure_tells_an_early_stop_from_a_cap(tmp_path):
    """Oracle: curves written by hand, each run's label, cap, length and settledness (window 3,
    tolerance 1 %, on the greedy evaluations: the training curve 0.5 below them would not settle)
    read off them."""
    import json

    from aisle.experiments.figures import settling_data

    points = [
        _store_point(tmp_path, "settling", "tdq", None, "f", [1.0, 2.0]),  # the fixed count
        _store_point(
            tmp_path, "settling", "tdq", 50, "s", [1.0, 2.0, 2.5, 3.0, 3.0, 3.01]
        ),  # settled at 6 of 50 (not at 5)
        _store_point(tmp_path, "settling", "tps", 8, "c", [float(i) for i in range(1, 9)]),  # the cap, unsettled
        _store_point(tmp_path, "fig4", "tdq", 100, "o", [99.0] * 4),  # another figure
        _store_point(tmp_path, "settling", "tdq", 50, "q", [99.0] * 4, reading="other"),  # another reading
    ]
    (tmp_path / "index.json").write_text(json.dumps({"points": points}))
    curves, table = settling_data(tmp_path, window=3, tol=0.01)
    by = table.set_index(["scheme", "run"])
    assert sorted(by.index) == [("tdq", "fixed"), ("tdq", "settled"), ("tps", "settled")]
    assert by.loc[("tdq", "fixed"), "cap"] is pd.NA and not by.loc[("tdq", "fixed"), "settled"]
    early, capped = by.loc[("tdq", "settled")], by.loc[("tps", "settled")]
    assert (early.cap, early.training_episodes, early.settled, early.total_ee) == (50, 6, True, 60.0)
    assert (capped.cap, capped.training_episodes, capped.settled) == (8, 8, False)
    assert curves.groupby(["scheme", "run"]).size().to_dict() == {
        ("tdq", "fixed"): 2,
        ("tdq", "settled"): 6,
        ("tps", "settled"): 8,
    }
    assert 99.0 not in set(curves.greedy_ee)  # the other figure's and reading's curves are not in
