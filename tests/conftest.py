"""Shared fixtures: the project's params.yaml and a writer for variants of it."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

from aisle import Scenario
from aisle.config import load_params

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "params.yaml"


def pytest_collection_modifyitems(config, items):
    """The published-result checks (``rl_reference``, minutes each) run only when asked for by
    name (``pytest -m rl_reference``, ``make rl-reference``), not with the slow tests or CI."""
    if "rl_reference" in (config.getoption("markexpr") or ""):
        return
    skip = pytest.mark.skip(reason="a published-result check: run with -m rl_reference (make rl-reference)")
    for item in items:
        if "rl_reference" in item.keywords:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def scenario() -> Scenario:
    return Scenario.from_yaml(PARAMS)


@pytest.fixture(scope="session")
def raw_params() -> dict:
    return load_params(PARAMS)


@pytest.fixture
def write_params(tmp_path, raw_params):
    """Write params.yaml with dotted keys changed (value ``DELETE`` removes the key)."""

    def write(changes: dict, name: str = "params.yaml") -> Path:
        raw = copy.deepcopy(raw_params)
        for dotted, value in changes.items():
            node = raw
            *parents, leaf = dotted.split(".")
            for part in parents:
                node = node.setdefault(part, {})
            if value == "DELETE":
                node.pop(leaf)
            else:
                node[leaf] = value
        path = tmp_path / name
        path.write_text(yaml.safe_dump(raw))
        return path

    return write


#: Overrides that make every scheme small: 6 slots, 12 expert pairs (two episodes), 3 episodes.
TINY = {
    "scenario.slots": 6,
    "learning.expert_pairs": 12,
    "learning.episodes": 3,
    "learning.iq.learn_start": 6,
    "learning.checkpoint_every": 1,
    "learning.workers": 1,
}


@pytest.fixture(scope="session")
def expert_dir(tmp_path_factory) -> Path:
    """One expert directory for the session: files are keyed by scenario, so tests share them."""
    return tmp_path_factory.mktemp("expert")


@pytest.fixture(scope="session")
def tiny(expert_dir):
    """(raw params, Scenario, LearningConfig) of the tiny setting."""
    from aisle.config.learning import LearningConfig

    raw = load_params(PARAMS, {**TINY, "learning.expert_dir": str(expert_dir)})
    scenario = Scenario.from_dict(raw)
    return raw, scenario, LearningConfig.from_dict(raw, scenario)
