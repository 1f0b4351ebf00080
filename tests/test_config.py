"""Scenario loading, SI conversion and validation (one test per rule), and the CLI."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from aisle import ParamError, Scenario
from aisle.cli import main

from .conftest import PARAMS


def test_defaults_are_spec_values_in_si(scenario):
    assert scenario.n_users == 3 and scenario.n_irs == 2
    np.testing.assert_allclose(scenario.irs_xyz, [[250, 250, 30], [250, 0, 30]])
    assert scenario.p_max_w == pytest.approx(0.1)  # 20 dBm
    assert scenario.noise_w == pytest.approx(1e-11)  # -80 dBm
    assert scenario.rician_ug == pytest.approx(10.0)  # 10 dB
    assert scenario.spacing_m == pytest.approx(0.5 * 299_792_458.0 / 2.4e9)
    assert scenario.max_step_m == pytest.approx(20.0)
    assert np.all(scenario.users_xyz[:, 2] == 0)


def test_override_by_dotted_key():
    s = Scenario.from_yaml(PARAMS, {"scenario.p_max_dbm": 30, "scenario.rows": 50})
    assert s.p_max_w == pytest.approx(1.0) and s.rows == 50


def test_users_follow_seed(write_params):
    a = Scenario.from_yaml(write_params({"scenario.users_seed": 11}, "a.yaml"))
    b = Scenario.from_yaml(write_params({"scenario.users_seed": 11}, "b.yaml"))
    c = Scenario.from_yaml(write_params({"scenario.users_seed": 12}, "c.yaml"))
    np.testing.assert_array_equal(a.users_xyz, b.users_xyz)
    assert not np.allclose(a.users_xyz, c.users_xyz)
    assert np.all((a.users_xyz[:, :2] >= 0) & (a.users_xyz[:, :2] <= 500))


def test_explicit_users(write_params):
    users = [[10.0, 20.0, 0.0], [30.0, 40.0, 1.5]]
    s = Scenario.from_yaml(write_params({"scenario.users_xyz_m": users, "scenario.n_users": 2}))
    np.testing.assert_array_equal(s.users_xyz, users)


# One case per rule: (changes, key the message must name, words of the rule).
RULES = {
    "negative power": ({"energy.p0_w": -1.0}, "energy.p0_w", "> 0"),
    "non-numeric power": ({"scenario.p_max_dbm": "high"}, "scenario.p_max_dbm", "number"),
    "boolean is not a number": ({"scenario.noise_dbm": True}, "scenario.noise_dbm", "number"),
    "z_min >= z_max": ({"scenario.z_min_m": 150.0}, "scenario.z_min_m", "< z_max_m"),
    "start outside the area": (
        {"scenario.start_xyz_m": [600.0, 0.0, 100.0]},
        "scenario.start_xyz_m",
        "outside the area",
    ),
    "start outside the altitude range": ({"scenario.start_xyz_m": [0.0, 0.0, 200.0]}, "scenario.start_xyz_m", "C6"),
    "IRS outside the area": (
        {"scenario.irs_xyz_m": [[250.0, 250.0, 30.0], [250.0, -5.0, 30.0]]},
        "scenario.irs_xyz_m",
        "outside the area",
    ),
    "IRS below ground": ({"scenario.irs_xyz_m": [[250.0, 250.0, -1.0]]}, "scenario.irs_xyz_m", "below ground"),
    "user outside the area": (
        {"scenario.users_xyz_m": [[1.0, 1.0, 0.0], [2.0, 2.0, 0.0], [501.0, 2.0, 0.0]]},
        "scenario.users_xyz_m",
        "outside the area",
    ),
    "user below ground": (
        {"scenario.users_xyz_m": [[1.0, 1.0, 0.0], [2.0, 2.0, -3.0], [5.0, 2.0, 0.0]]},
        "scenario.users_xyz_m",
        "below ground",
    ),
    "users list and n_users disagree": ({"scenario.users_xyz_m": [[1.0, 1.0, 0.0]]}, "scenario.users_xyz_m", "n_users"),
    "more users per IRS than rows": ({"scenario.rows": 2}, "scenario.rows", "C3"),
    "unknown key": ({"scenario.altitude_m": 100.0}, "scenario.altitude_m", "unknown key"),
    "unknown section": ({"radio.gain": 1.0}, "radio", "unknown section"),
    "missing key": ({"channel.beta": "DELETE"}, "channel.beta", "missing"),
    "integer expected": ({"scenario.rows": 100.5}, "scenario.rows", "integer"),
    "list expected": ({"scenario.start_xyz_m": 5.0}, "scenario.start_xyz_m", "[x, y, z]"),
    "area not positive": ({"scenario.area_m": [500.0, 0.0]}, "scenario.area_m", "> 0"),
    "unknown energy model": ({"energy.model": "jet"}, "energy.model", "unknown energy model"),
    "amplitude above 1": ({"channel.amplitude": 1.2}, "channel.amplitude", "(0, 1]"),
    "negative rate floor": ({"noma.min_rate_bps_hz": -0.5}, "noma.min_rate_bps_hz", ">= 0"),
}


@pytest.mark.parametrize("case", sorted(RULES))
def test_each_rule_names_its_key(case, write_params):
    changes, key, words = RULES[case]
    with pytest.raises(ParamError) as info:
        Scenario.from_yaml(write_params(changes))
    assert info.value.key == key
    assert words in str(info.value)
    assert str(info.value).startswith(key + ":")


def test_unknown_override_key_is_named():
    with pytest.raises(ParamError, match=r"^scenario\.p_max_w: unknown key"):
        Scenario.from_yaml(PARAMS, {"scenario.p_max_w": 1.0})


def test_unreadable_and_invalid_yaml(tmp_path):
    with pytest.raises(ParamError, match="cannot read"):
        Scenario.from_yaml(tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("scenario: [unclosed\n")
    with pytest.raises(ParamError, match="not valid YAML"):
        Scenario.from_yaml(bad)


def test_replace_validates_and_names_field(scenario):
    s = scenario.replace(p_max_w=1.0, rows=50, cols=20)
    assert (s.p_max_w, s.rows, s.cols) == (1.0, 50, 20)
    assert scenario.p_max_w == pytest.approx(0.1)  # the original is untouched
    for fields, key in (
        ({"p_max_w": -1.0}, "p_max_w"),
        ({"z_min_m": 200.0}, "z_min_m"),
        ({"users_xyz": np.ones((2, 2))}, "users_xyz"),
        ({"start_xyz": [0.0, 0.0, 10.0]}, "start_xyz"),
        ({"energy_model": "glider"}, "energy_model"),
        ({"bogus": 1}, "bogus"),
    ):
        with pytest.raises(ParamError) as info:
            scenario.replace(**fields)
        assert info.value.key == key


def test_replace_users_changes_n(scenario):
    s = scenario.replace(users_xyz=[[100.0, 100.0, 0.0], [200.0, 100.0, 0.0], [10.0, 10.0, 0.0], [400.0, 400.0, 0.0]])
    assert s.n_users == 4


def test_arrays_are_read_only(scenario):
    with pytest.raises(ValueError):
        scenario.users_xyz[0, 0] = 1.0


def test_cli_ok_and_error(write_params, capsys):
    assert main(["params", "check", str(PARAMS)]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1 and "ok" in out[0] and "N=3" in out[0]
    bad = write_params({"scenario.z_min_m": 500.0})
    assert main(["params", "check", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "scenario.z_min_m" in err[0]


def test_console_script_exit_codes(write_params):
    exe = Path(sys.executable).with_name("aisle")
    ok = subprocess.run([str(exe), "params", "check", str(PARAMS)], capture_output=True, text=True)
    assert ok.returncode == 0 and ok.stdout.count("\n") == 1
    bad = subprocess.run(
        [str(exe), "params", "check", str(write_params({"energy.model": "jet"}))], capture_output=True, text=True
    )
    assert bad.returncode == 2
    assert bad.stderr.count("\n") == 1 and "energy.model" in bad.stderr and "Traceback" not in bad.stderr
    usage = subprocess.run([str(exe), "params", "frobnicate"], capture_output=True, text=True)
    assert usage.returncode == 2


LEARNING_RULES = {
    "unknown learning key": ({"learning.epochs": 3}, "learning.epochs", "unknown key"),
    "missing learning key": ({"learning.gamma": "DELETE"}, "learning.gamma", "missing"),
    "missing sub-section": ({"learning.iq": "DELETE"}, "learning.iq", "missing"),
    "unknown IQ-Learn loss": ({"learning.iq.loss": "v0"}, "learning.iq.loss", "unknown IQ-Learn loss"),
    "gamma must be below 1": ({"learning.gamma": 1.0}, "learning.gamma", "(0, 1)"),
    "episodes an integer": ({"learning.episodes": 2.5}, "learning.episodes", "integer"),
    "boolean switch": ({"learning.time_feature": "yes"}, "learning.time_feature", "true or false"),
    "hidden widths": ({"learning.hidden": [64, 0]}, "learning.hidden", "integers >= 1"),
    "batch of one": ({"learning.batch": 1}, "learning.batch", "half expert"),
    "epsilon rises": (
        {"learning.dqn.eps_end": 0.9, "learning.dqn.eps_start": 0.5},
        "learning.dqn.eps_end",
        "eps_start",
    ),
    "epsilon above 1": ({"learning.dqn.eps_start": 1.5}, "learning.dqn.eps_start", "[0, 1]"),
    "expert dir empty": ({"learning.expert_dir": ""}, "learning.expert_dir", "non-empty"),
    "training start below Z_min": (
        {"learning.train_start_xyz_m": [10.0, 10.0, 20.0]},
        "learning.train_start_xyz_m",
        "C6",
    ),
    "climb as fast as V_max": ({"learning.dqn.climb_mps": 20.0}, "learning.dqn.climb_mps", "v_max"),
}


@pytest.mark.parametrize("case", sorted(LEARNING_RULES))
def test_each_learning_rule_names_its_key(case, write_params):
    from aisle.config import load_params
    from aisle.config.learning import LearningConfig

    changes, key, words = LEARNING_RULES[case]
    raw = load_params(write_params(changes))
    with pytest.raises(ParamError) as info:
        LearningConfig.from_dict(raw, Scenario.from_dict(raw))
    assert info.value.key == key
    assert words in str(info.value)


def test_learning_defaults_read_as_documented(raw_params, scenario):
    from aisle.config.learning import LearningConfig

    lc = LearningConfig.from_dict(raw_params, scenario)
    assert lc.batch == 32 and lc.iq.chi_c == 0.5 and lc.iq.loss == "value_expert" and lc.hidden == (64, 64)
    assert lc.train_scenario(scenario) is scenario  # nulls keep the scenario's own
    changed = LearningConfig.from_dict(
        {
            **raw_params,
            "learning": {**raw_params["learning"], "train_slots": 50, "train_start_xyz_m": [500.0, 500.0, 100.0]},
        },
        scenario,
    )
    ts = changed.train_scenario(scenario)
    assert ts.slots == 50 and ts.start_xyz.tolist() == [500.0, 500.0, 100.0] and scenario.slots == 200
