"""Training until settled (``learning.settle_window``): the stopping rule, the loop, the cap."""

from __future__ import annotations

import numpy as np
import pytest

from aisle.learning.log import settled, time_to_converge
from aisle.learning.loop import train


def test_settled_is_the_last_window_inside_the_band():
    log = [{"episode": k, "total_ee": v} for k, v in enumerate((1.0, 2.0, 3.0, 3.02, 2.99, 3.01))]
    assert settled(log, 3, 0.01) and settled(log, 4, 0.01)  # mean 3.005: all within 0.03
    assert not settled(log, 5, 0.01)  # 2.0 is in
    assert not settled(log[:2], 3, 0.5)  # fewer episodes than the window
    # the retrospective rule dates the same band from its start (last 3 episodes' mean, 1 %)
    assert time_to_converge(log, tol=0.01, last=3)[0] == 2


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

    from aisle.schemes import train_scheme

    raw, scenario, lcfg = tiny
    cfg = dataclasses.replace(lcfg, settle_window=2, settle_tol=0.05, max_episodes=12)
    tr = train_scheme("aisle", scenario, cfg, 0)
    assert cfg.episodes <= len(tr.log) <= 12
    assert settled(tr.log, 2, 0.05) or len(tr.log) == 12
    if len(tr.log) > cfg.episodes:  # it went on because the episodes before were not settled
        assert not settled(tr.log[:-1], 2, 0.05)
