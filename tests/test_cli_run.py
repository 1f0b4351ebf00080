"""`aisle run` and `aisle expert` on bad input: exit 2, one line naming the culprit, nothing written."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from aisle.cli import main

from .conftest import PARAMS, TINY


def _tiny_sets(expert_dir):
    out = ["--set", f"learning.expert_dir={expert_dir}"]
    for k, v in TINY.items():
        out += ["--set", f"{k}={v}"]
    return out


BAD = {
    "unknown scheme": (["--scheme", "greedy"], "--scheme"),
    "unknown --set key": (["--scheme", "random", "--set", "scenario.altitude=3"], "scenario.altitude"),
    "unknown nested key": (["--scheme", "aisle", "--set", "learning.iq.beta=3"], "learning.iq.beta"),
    "value fails validation": (["--scheme", "random", "--set", "scenario.v_max_mps=-4"], "scenario.v_max_mps"),
    "bad enum": (["--scheme", "aisle", "--set", "learning.iq.loss=v0"], "learning.iq.loss"),
    "bad list": (["--scheme", "random", "--set", "scenario.irs_xyz_m=[[250,250]]"], "scenario.irs_xyz_m"),
    "gamma out of range": (["--scheme", "tdq", "--set", "learning.gamma=1.0"], "learning.gamma"),
    "override without =": (["--scheme", "random", "--set", "scenario.slots"], "scenario.slots"),
    "unreadable params": (["--scheme", "random", "--params", "/nonexistent/params.yaml"], "/nonexistent/params.yaml"),
    "resume without checkpoint": (["--scheme", "aisle", "--resume"], "--resume"),
    "unknown reading": (["--scheme", "random", "--reading", "fog"], "--reading"),
    "resume an untrained scheme": (["--scheme", "hover", "--resume"], "--resume"),
    "climb faster than V_max": (["--scheme", "tdq", "--set", "learning.dqn.climb_mps=25"], "learning.dqn.climb_mps"),
    "planned with a rate floor": (
        ["--scheme", "planned", "--set", "noma.min_rate_bps_hz=0.01"],
        "noma.min_rate_bps_hz",
    ),
    "training start outside": (
        ["--scheme", "aisle", "--set", "learning.train_start_xyz_m=[0,0,10]"],
        "learning.train_start_xyz_m",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_exits_2_naming_it_and_writes_nothing(case, tmp_path, capsys, expert_dir):
    args, name = BAD[case]
    out = tmp_path / "out"
    params = [] if "--params" in args else ["--params", str(PARAMS)]
    code = main(["run", *params, *args, "--out", str(out), "--quiet", *_tiny_sets(expert_dir)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and name in err[0]
    assert not out.exists()


def test_bad_input_leaves_an_earlier_result_alone(tmp_path, capsys, expert_dir):
    out = tmp_path / "out"
    out.mkdir()
    (out / "slots.csv").write_text("earlier\n")
    assert (
        main(
            [
                "run",
                "--scheme",
                "random",
                "--params",
                str(PARAMS),
                "--out",
                str(out),
                "--quiet",
                "--set",
                "scenario.slots=0",
            ]
        )
        == 2
    )
    assert (out / "slots.csv").read_text() == "earlier\n" and sorted(p.name for p in out.iterdir()) == ["slots.csv"]


def test_an_earlier_run_is_overwritten_only_with_force(tmp_path, capsys, expert_dir):
    out = tmp_path / "out"
    args = ["run", "--scheme", "hover", "--params", str(PARAMS), "--out", str(out), "--quiet", *_tiny_sets(expert_dir)]
    assert main(args) == 0
    before = (out / "summary.json").read_bytes()
    capsys.readouterr()
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--force" in err[0] and "--out" in err[0]
    assert (out / "summary.json").read_bytes() == before
    assert main([*args, "--force"]) == 0 and (out / "slots.csv").is_file()


def test_resume_refuses_a_checkpoint_of_other_parameters(tmp_path, capsys, expert_dir, monkeypatch):
    out = tmp_path / "out"
    assert (
        main(
            ["run", "--scheme", "aisle", "--params", str(PARAMS), "--out", str(out), "--quiet", *_tiny_sets(expert_dir)]
        )
        == 0
    )
    assert (out / "checkpoint.pt").is_file()
    before = (out / "slots.csv").read_bytes()
    code = main(
        [
            "run",
            "--scheme",
            "aisle",
            "--params",
            str(PARAMS),
            "--out",
            str(out),
            "--quiet",
            "--resume",
            *_tiny_sets(expert_dir),
            "--set",
            "learning.gamma=0.9",
        ]
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "--resume" in err[0] and "other parameters" in err[0]
    assert (out / "slots.csv").read_bytes() == before


@pytest.mark.slow
def test_console_script_gives_one_line_and_no_traceback(tmp_path):
    exe = Path(sys.executable).with_name("aisle")
    proc = subprocess.run(
        [
            str(exe),
            "run",
            "--scheme",
            "aisle",
            "--params",
            str(PARAMS),
            "--out",
            str(tmp_path / "o"),
            "--set",
            "learning.episodes=0",
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "learning.episodes" in proc.stderr and "Traceback" not in proc.stderr


def test_expert_command_makes_the_file(tmp_path, capsys):
    code = main(
        [
            "expert",
            "--params",
            str(PARAMS),
            "--quiet",
            "--pairs",
            "4",
            "--set",
            "scenario.slots=2",
            "--set",
            f"learning.expert_dir={tmp_path}",
            "--set",
            "learning.workers=1",
        ]
    )
    out = capsys.readouterr().out
    assert code == 0 and "4 pairs (2 episodes of 2 slots)" in out
    assert len(list(tmp_path.glob("expert-*.npz"))) == 1
    assert main(["expert", "--params", str(PARAMS), "--quiet", "--pairs", "0"]) == 2


def test_set_reads_yaml_lists_numbers_and_strings(tmp_path, capsys):
    out = tmp_path / "out"
    code = main(
        [
            "run",
            "--scheme",
            "random",
            "--params",
            str(PARAMS),
            "--out",
            str(out),
            "--quiet",
            "--set",
            "scenario.irs_xyz_m=[[250,250,30],[100,400,20]]",
            "--set",
            "scenario.slots=3",
            "--set",
            "energy.model=exact",
            "--set",
            "scenario.p_max_dbm=2.5e1",
        ]
    )
    assert code == 0
    import json

    summary = json.loads((out / "summary.json").read_text())
    assert summary["params"]["scenario"]["irs_xyz_m"] == [[250, 250, 30], [100, 400, 20]]
    assert summary["params"]["energy"]["model"] == "exact" and summary["params"]["scenario"]["p_max_dbm"] == 25.0
    assert summary["slots"] == 3 and summary["constraint_violations"] == 0


def test_experiments_commands_refuse_bad_input(tmp_path, capsys, write_params):
    out = tmp_path / "out"
    assert (
        main(
            [
                "experiments",
                "runs",
                "--params",
                str(PARAMS),
                "--profile",
                "huge",
                "--expert",
                str(tmp_path),
                "--out",
                str(out),
            ]
        )
        == 2
    )
    assert "--profile" in capsys.readouterr().err and not out.exists()
    bad = write_params({"figures.fig7_power.schemes": ["aisle", "greedy"]})
    assert main(["experiments", "expert", "--params", str(bad), "--profile", "quick", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "figures.fig7_power.schemes" in err[0] and not out.exists()
    assert (
        main(
            [
                "experiments",
                "runs",
                "--params",
                str(PARAMS),
                "--profile",
                "quick",
                "--expert",
                str(tmp_path / "none"),
                "--out",
                str(out),
                "--quiet",
            ]
        )
        == 2
    )
    assert "expert stage" in capsys.readouterr().err


def test_a_reading_sets_its_constants_before_the_overrides(tmp_path, expert_dir, raw_params, capsys):
    """``--reading free-space`` runs under that reading's beta (params.yaml: 1e-4 against the
    printed 1e-5); a ``--set`` of the same key wins; a reading whose override breaks a rule is
    refused naming the reading's key, with nothing written."""
    import copy
    import json

    import yaml

    def run(*extra, params=PARAMS, out="o"):
        return main(
            [
                "run",
                "--params",
                str(params),
                "--scheme",
                "random",
                "--out",
                str(tmp_path / out),
                "--quiet",
                *_tiny_sets(expert_dir),
                *extra,
            ]
        )

    readings = raw_params["experiments"]["readings"]
    assert readings["free-space"]["channel.beta"] != raw_params["channel"]["beta"]
    assert run("--reading", "free-space") == 0
    s = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert s["params"]["channel"]["beta"] == readings["free-space"]["channel.beta"]
    assert run("--reading", "free-space", "--set", "channel.beta=3e-5", out="o2") == 0
    assert json.loads((tmp_path / "o2" / "summary.json").read_text())["params"]["channel"]["beta"] == 3e-5
    bad = copy.deepcopy(raw_params)
    bad["experiments"]["readings"]["free-space"] = {"channel.beta": -1.0}
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump(bad, sort_keys=False))
    capsys.readouterr()
    assert run("--reading", "as-printed", params=tmp_path / "bad.yaml", out="o3") == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "experiments.readings.free-space.channel.beta" in err[0]
    assert not (tmp_path / "o3").exists()


def test_expert_data_go_where_expert_dir_says(tmp_path, capsys):
    """``--expert-dir`` puts the expert file a trained run makes there (not under the working
    directory's results/expert); a --set of learning.expert_dir wins over it."""
    from aisle.config import load_params

    sets = [x for k, v in TINY.items() for x in ("--set", f"{k}={v}")]
    run = lambda *extra: main(  # noqa: E731
        ["run", "--params", str(PARAMS), "--scheme", "aisle", "--quiet", *sets, *extra]
    )
    assert run("--out", str(tmp_path / "a"), "--expert-dir", str(tmp_path / "experts")) == 0
    assert len(list((tmp_path / "experts").glob("expert-*.npz"))) == 1
    assert not (tmp_path / "a" / "results").exists()
    assert (
        run(
            "--out",
            str(tmp_path / "b"),
            "--expert-dir",
            str(tmp_path / "x"),
            "--set",
            f"learning.expert_dir={tmp_path / 'y'}",
        )
        == 0
    )
    assert list((tmp_path / "y").glob("expert-*.npz")) and not (tmp_path / "x").exists()
    assert load_params(PARAMS)["learning"]["expert_dir"] == "results/expert"  # the documented default


def test_metrics_prints_each_figures_numbers_from_its_json(capsys):
    """``aisle experiments metrics``: a table per figure, numbers from the committed JSON (4
    significant digits), sweep values in numeric order, a column block per reading."""
    import json

    from aisle.sources import ROOT

    assert main(["experiments", "metrics", "--profile", "quick", "--figures", str(ROOT / "figures" / "quick")]) == 0
    out = capsys.readouterr().out
    fig7 = json.loads((ROOT / "figures" / "quick" / "free-space" / "fig7_power.json").read_text())["total_ee"]
    block = out.split("## fig7_power: total EE\n", 1)[1].split("\n## ", 1)[0].splitlines()
    assert "as-printed" in block[0] and "free-space" in block[0]
    row = next(line for line in block if line.startswith("aisle "))
    assert f"{fig7['aisle']['30']:.4g}" in row.split()[-2:]
    fig5 = out.split("## fig5_6_elements: total EE\n", 1)[1].splitlines()[1].split()
    assert fig5 == ["50", "100", "50", "100"]
    assert main(["experiments", "metrics", "--profile", "quick", "--figures", "/nonexistent"]) == 2
