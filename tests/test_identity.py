"""Run identity: what recomputes a result and what does not."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from aisle.experiments.compare import relative_difference
from aisle.identity import RUN_MODULES, code_version, evaluation_key, expert_key, source_digest, training_key
from aisle.sources import ROOT


@pytest.fixture
def package_copy(tmp_path):
    shutil.copytree(ROOT / "aisle", tmp_path / "aisle", ignore=shutil.ignore_patterns("__pycache__"))
    return tmp_path


def _edit(root, rel, old, new):
    path = root / rel
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))


def test_a_comment_or_docstring_edit_keeps_every_key_a_constant_edit_changes_them(package_copy, scenario):
    """An independent copy of the package, edited: code hashed by its syntax tree ignores comments
    and docstrings, and follows any change of code, constants included, in a module a run imports,
    and only there."""
    root = package_copy
    base = code_version(RUN_MODULES, root)
    assert base == code_version(RUN_MODULES)  # the copy hashes as the package does
    _edit(root, "aisle/slot/position.py", "LENGTH_SCALE_M = 100.0\n", "LENGTH_SCALE_M = 100.0  # m, a comment\n")
    _edit(root, "aisle/model/channel.py", '"""Composite UAV-user channel', '"""The composite UAV-user channel')
    _edit(
        root,
        "aisle/slot/run.py",
        "    t0 = time.perf_counter()\n",
        "    # timing starts here\n    t0 = time.perf_counter()\n",
    )
    assert code_version(RUN_MODULES, root) == base
    _edit(root, "aisle/analysis/style.py", 'Style("tab:red", "o"', 'Style("tab:pink", "o"')
    assert code_version(RUN_MODULES, root) == base  # no run imports the plots
    _edit(root, "aisle/slot/position.py", "LENGTH_SCALE_M = 100.0", "LENGTH_SCALE_M = 100.5")
    edited = code_version(RUN_MODULES, root)
    assert edited != base
    from aisle.config import load_configs

    from .conftest import PARAMS

    c = load_configs(PARAMS)
    assert training_key("aisle", 0, scenario, c.learning, edited) != training_key(
        "aisle", 0, scenario, c.learning, base
    )
    assert evaluation_key("upper_bound", 0, scenario, c.learning, edited) != evaluation_key(
        "upper_bound", 0, scenario, c.learning, base
    )


def test_source_digest_sees_code_not_layout():
    a = "def f(x):\n    '''Doc.'''\n    return x + 1  # one\n"
    b = "def f(x):\n    return (x\n            + 1)\n"
    c = "def f(x):\n    return x + 2\n"
    assert source_digest(a) == source_digest(b) != source_digest(c)


def test_expert_key_follows_what_the_data_depend_on(scenario):
    base = expert_key(scenario, 0)
    assert expert_key(scenario.replace(p_max_w=1.0), 0) != base
    assert expert_key(scenario, 1) != base and expert_key(scenario, 0, warm_start=True) != base
    assert expert_key(scenario.replace(r_min_bps_hz=2.0), 0) == base  # a metric, not the data


def test_the_solver_mode_is_part_of_every_key(tiny, monkeypatch):
    """The modes agree to the solvers' tolerances, not to the last digit (tests/test_solvers.py):
    a run made in one mode is not a cached result of another."""
    from aisle.identity import runs_code

    _, scenario, lcfg = tiny
    keys = {}
    for mode in ("fast", "compiled", "cvxpy"):
        monkeypatch.setenv("AISLE_SOLVER_MODE", mode)
        code = runs_code()
        keys[mode] = (
            code,
            expert_key(scenario, 0),
            training_key("aisle", 0, scenario, lcfg, code),
            evaluation_key("random", 0, scenario, lcfg, code),
        )
    for a, b in (("fast", "compiled"), ("fast", "cvxpy"), ("compiled", "cvxpy")):
        assert all(x != y for x, y in zip(keys[a], keys[b], strict=True))
    monkeypatch.setenv("AISLE_SOLVER_MODE", "fast")
    assert runs_code() == keys["fast"][0]  # and a mode's keys are stable


def test_relative_difference_measures_each_column_by_its_scale():
    a = np.array([[1.0, 1e-8, 0.0], [2.0, 2e-8, 5.0]])
    b = a.copy()
    assert relative_difference(a, b) == 0.0
    b[1, 0] = 2.0 * (1 + 1e-6)
    assert relative_difference(a, b) == pytest.approx(1e-6, rel=1e-5)
    b = a.copy()
    b[0, 1] = 1.1e-8  # a tiny entry, against its own column
    assert relative_difference(a, b) == pytest.approx(0.1 / 1.1, rel=1e-9)
    assert relative_difference(a, a[:1]) == float("inf")
