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
