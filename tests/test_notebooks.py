"""Notebooks: jupytext sources with one parameters cell, no outputs in git, and each executed by
papermill with tiny parameters: the exploration and calibration notebooks here, the figure
notebooks by the quick pipeline's stages (``make quick``), whose outputs the tests marked
``quick_outputs`` read."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import jupytext
import numpy as np
import pandas as pd
import pytest
import yaml

from aisle.experiments.notebook import execute, main
from aisle.experiments.points import SETTLE_WINDOW

from .conftest import PARAMS, ROOT

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.py"))
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_source_is_a_paired_script_with_one_parameters_cell(path):
    nb = jupytext.read(path)
    assert nb.metadata["jupytext"]["formats"] == "ipynb,py:percent"
    assert nb.metadata["kernelspec"]["name"] == "python3"
    assert sum("parameters" in c.metadata.get("tags", []) for c in nb.cells) == 1
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code")


def test_no_notebook_outputs_are_tracked():
    tracked = subprocess.run(["git", "ls-files", "notebooks"], cwd=ROOT, capture_output=True, text=True).stdout.split()
    assert tracked and all(t.endswith(".py") for t in tracked)
    assert "notebooks/*.ipynb" in (ROOT / ".gitignore").read_text().splitlines()


def test_every_notebook_is_a_dvc_stage():
    stages = {
        **yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"],
        **{f"quick:{k}": v for k, v in yaml.safe_load((ROOT / "quick" / "dvc.yaml").read_text())["stages"].items()},
        **{f"tuning:{k}": v for k, v in yaml.safe_load((ROOT / "tuning" / "dvc.yaml").read_text())["stages"].items()},
    }
    deps = {d for st in stages.values() for d in st["deps"]}
    for nb in NOTEBOOKS:
        assert f"notebooks/{nb.name}" in deps
    for st in stages.values():
        for dep in st["deps"]:
            if not dep.startswith(("results/", "figures/")):
                assert (ROOT / dep).exists(), dep


def _run(name, tmp_path, **parameters):
    """The figure stages' own command (aisle.experiments.notebook), the executed copy in tmp_path."""
    execute(name, tmp_path / f"{name}.ipynb", parameters)


def test_the_stage_command_refuses_an_unknown_notebook_and_types_values_as_papermill(tmp_path, capsys):
    """One line, exit 2, nothing written; "5" and "1e-4" reach the notebook as numbers, a path as text
    (papermill's own ``-p``)."""
    assert main(["no_such_notebook", str(tmp_path / "log" / "x.ipynb"), "-p", "a", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert "no_such_notebook" in err and "\n" not in err and not (tmp_path / "log").exists()
    from aisle.experiments.notebook import _value

    assert [_value(v) for v in ("5", "1e-4", "-3.5", "../params.yaml", "as-printed")] == [
        5,
        1e-4,
        -3.5,
        "../params.yaml",
        "as-printed",
    ]
    assert isinstance(_value("5"), int)


@pytest.mark.slow
def test_a_notebook_run_by_hand_writes_nothing(tmp_path, capfd):
    """Defaults come from params.yaml and go nowhere: only the executed copy appears, and the
    kernel (over Unix sockets, not TCP) prints no warning about unencrypted TCP traffic."""
    listing = {d: sorted(p.name for p in (ROOT / d).iterdir()) for d in ("figures", "notebooks")}
    _run("scenario", tmp_path, params_path=str(PARAMS), grid_n=5)
    assert listing == {d: sorted(p.name for p in (ROOT / d).iterdir()) for d in ("figures", "notebooks")}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scenario.ipynb"]
    assert "WARNING" not in capfd.readouterr().err
    code = [c for c in json.loads((tmp_path / "scenario.ipynb").read_text())["cells"] if c["cell_type"] == "code"]
    printed = "".join("".join(o.get("text", "")) for c in code for o in c.get("outputs", []))
    assert "N=3 users" in printed


@pytest.mark.slow
def test_scenario_notebook_writes_its_figure(tmp_path):
    out_png = tmp_path / "scenario.png"
    _run("scenario", tmp_path, params_path=str(PARAMS), grid_n=5, altitude_m=80.0, out_png=str(out_png))
    data = out_png.read_bytes()
    assert data.startswith(PNG_MAGIC) and len(data) > 10_000


@pytest.mark.slow
def test_slot_solvers_notebook_writes_figure_and_numbers(tmp_path):
    out_png, out_csv = tmp_path / "slot_solvers.png", tmp_path / "slot_solvers.csv"
    _run(
        "slot_solvers",
        tmp_path,
        params_path=str(PARAMS),
        n_p2_states=2,
        n_p3_states=3,
        out_png=str(out_png),
        out_csv=str(out_csv),
    )
    assert out_png.read_bytes().startswith(PNG_MAGIC)
    table = pd.read_csv(out_csv)
    assert sorted(table.study.unique()) == ["p2_vs_dense", "p3_sca_vs_exact"]
    assert (table.study == "p3_sca_vs_exact").sum() == 3
    assert table.gap.max() < 0.005  # both solvers at their oracles on these states


@pytest.mark.slow
def test_planning_notebook_writes_figure_and_numbers(tmp_path):
    out_png, out_csv = tmp_path / "planning.png", tmp_path / "planning.csv"
    _run(
        "planning",
        tmp_path,
        params_path=str(PARAMS),
        overrides={"scenario.slots": 8},
        out_png=str(out_png),
        out_csv=str(out_csv),
    )
    assert out_png.read_bytes().startswith(PNG_MAGIC)
    table = pd.read_csv(out_csv)
    assert sorted(table.scheme.unique()) == ["planned", "upper_bound"]
    assert (table.scheme == "planned").sum() == 8
    totals = table.groupby("scheme").ee.sum()
    assert totals["planned"] >= totals["upper_bound"] * (1 - 1e-12)


@pytest.fixture(scope="module")
def quick_outputs():
    """The quick profile's pipeline outputs, as ``make quick`` left them: its params, figures
    (``figures/quick/<reading>/``) and run store. The figure stages have run every notebook through
    papermill on that store; these tests read what they wrote, provided DVC finds every stage of
    the quick pipeline current (the code, params and notebooks those outputs came from are the
    checkout's), so nothing here runs a notebook a second time."""
    dvc = Path(sys.executable).with_name("dvc")
    proc = subprocess.run([str(dvc), "status", "quick/dvc.yaml"], cwd=ROOT, capture_output=True, text=True)
    if proc.returncode != 0 or "up to date" not in proc.stdout:
        pytest.fail(
            "the quick profile's outputs are not those of this checkout: run `make quick` first "
            f"(dvc status quick/dvc.yaml: {(proc.stdout + proc.stderr).strip().splitlines()[:3]})"
        )
    return PARAMS, ROOT / "figures" / "quick", ROOT / "results" / "quick" / "runs"


def on_quick_outputs(test):
    """A test of the quick pipeline's outputs: slow (``make test`` leaves it out) and run by CI
    after ``make quick`` (``-m quick_outputs``)."""
    return pytest.mark.slow(pytest.mark.quick_outputs(test))


#: every scheme Figs. 5-9, the fading view, the layouts and the trajectories draw
EVERY = {"aisle", "upper_bound", "fsd", "tdq", "tdq_ddpg", "tps", "random", "planned", "circle", "hover"}
FIGURES = {
    "fig4_dataset_size": ("expert_pairs", {"aisle", "fsd", "tdq", "tdq_ddpg", "tps", "upper_bound"}),
    "fig5_6_elements": ("x", EVERY),
    "fig7_power": ("x", EVERY),
    "fig8_slots": ("x", EVERY),
    "fig9_start": ("x_label", EVERY),
    "trajectories": (None, EVERY),
    "qos": ("min_rate_bps_hz", {"aisle", "upper_bound"}),
    "fading": ("x", EVERY),
    "near_field": (None, EVERY),
    "layouts": ("x", EVERY),
    "settling": ("cap", {"aisle", "fsd", "tdq", "tdq_ddpg", "tps"}),
}


READINGS = list(yaml.safe_load(PARAMS.read_text())["experiments"]["readings"])


@on_quick_outputs
@pytest.mark.parametrize("reading", READINGS)
@pytest.mark.parametrize("name", list(FIGURES))
def test_figure_notebook_writes_png_csv_metrics(name, reading, quick_outputs):
    params, out, _ = quick_outputs
    out = out / reading
    assert (out / f"{name}.png").read_bytes().startswith(PNG_MAGIC)
    assert (out / f"{name}.pdf").read_bytes().startswith(b"%PDF")
    assert f"{name}, quick profile, reading {reading}".encode() in (out / f"{name}.png").read_bytes()  # its Title
    metrics = json.loads((out / f"{name}.json").read_text())
    assert metrics
    table = pd.read_csv(out / f"{name}.csv")
    col, schemes = FIGURES[name]
    assert set(table.scheme) == schemes
    raw = yaml.safe_load(params.read_text())
    if name == "fig7_power":  # a row per training seed at the default power (20 dBm), the sweep's seeds elsewhere
        seeds = table.groupby(["scheme", "x"]).seed.apply(set)
        quick = raw["figures"]["fig7_power"]["quick"]
        assert len(quick["default_seeds"]) > len(quick["seeds"])
        assert seeds["aisle", 20] == set(quick["default_seeds"]) and seeds["aisle", 30] == set(quick["seeds"])
        assert seeds["upper_bound", 20] == set(quick["seeds"])  # nothing trained, one run
    sweep = {
        "fig4_dataset_size": "expert_pairs",
        "fig5_6_elements": "elements",
        "fig7_power": "p_max_dbm",
        "fig8_slots": "slots",
        "fig9_start": "starts",
        "qos": "min_rate_bps_hz",
        "fading": "elements",  # Fig. 5's designs
        "layouts": "users_seeds",
    }.get(name)
    if sweep:
        want = raw["figures"]["fig5_6_elements" if name == "fading" else name]["quick"][sweep]
        got = table[col].dropna().unique()
        if name == "fig9_start":
            assert sorted(got) == sorted(f"({s[0]:g}, {s[1]:g})" for s in want)
        else:
            assert sorted(float(v) for v in got) == sorted(float(v) for v in want)
    if name == "settling":  # the fixed run trains the profile's episodes; the capped one stops settled or at its cap
        cap = raw["figures"]["settling"]["quick"]["max_episodes"][0]
        by = table.set_index(["scheme", "run"])
        for scheme in schemes:
            assert (
                by.loc[(scheme, "fixed"), "training_episodes"]
                == raw["experiments"]["profiles"]["quick"]["learning.episodes"]
            )
            capped = by.loc[[(scheme, "settled")]].iloc[0]  # the one capped run (one seed)
            assert capped.cap == cap and capped.training_episodes <= cap
            if capped.settled:  # settled: once its window of episodes (points.SETTLE_WINDOW) had filled
                window = raw["learning"]["settle_window"] or SETTLE_WINDOW
                assert capped.training_episodes >= window
            else:  # else to its cap
                assert capped.training_episodes == cap


@on_quick_outputs
def test_claims_notebook_sets_each_claim_beside_ours(quick_outputs):
    params, out, _ = quick_outputs
    per = {}
    for reading in READINGS:
        table = pd.read_csv(out / reading / "claims.csv")
        assert {"claim", "paper", "ours", "note"} <= set(table.columns)
        assert table.claim.str.contains("ordering").any() and table.claim.str.contains("upper bound").any()
        assert table.ours.notna().all() and table.note.str.len().min() > 20
        lay = pd.read_csv(out / reading / "layouts_claims.csv")  # each ordering across layouts: k of K
        for r in lay.itertuples():
            row = table[table.claim == f"{r.claim}, across user layouts"]
            assert row.ours.item().startswith(f"{r.holds} of {r.layouts} layouts")
        md = (out / reading / "claims.md").read_text()
        assert md.count("\n|") >= len(table) + 1 and f"reading {reading}" in md
        per[reading] = table.set_index("claim").ours
    both = pd.read_csv(out / "claims.csv", keep_default_na=False).set_index("claim")
    assert list(both.columns) == ["figure", "paper", *READINGS]
    for reading in READINGS:  # each reading's column is that reading's own table
        assert both[reading].to_dict() == per[reading].to_dict()
    md = (out / "claims.md").read_text()
    assert all(f"[{r}]({r}/claims.md)" in md for r in READINGS)


@on_quick_outputs
def test_each_reading_runs_under_its_own_constants(quick_outputs):
    """Every stored point carries its reading's overrides (the summary's params), and the upper
    bound, whose slots maximise the slot EE, gains with the path gain: free space's beta = 1e-4
    against the printed 1e-5 (the same positions would give each user 10 dB more SNR)."""
    from aisle.experiments.figures import load_index

    params, _, store = quick_outputs
    raw = yaml.safe_load(params.read_text())
    index = json.loads((store / "index.json").read_text())["points"]
    assert {p["reading"] for p in index} == set(READINGS)
    for p in index:
        s = json.loads((store / "eval" / p["eval_key"] / "summary.json").read_text())
        for key, value in raw["experiments"]["readings"][p["reading"]].items():
            section, name = key.split(".")
            assert s["params"][section][name] == value
    ee = {
        r: load_index(store, r).query("figure == 'trajectories' and scheme == 'upper_bound'").total_ee.item()
        for r in READINGS
    }
    assert ee["free-space"] > ee["as-printed"]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_a_jupyterlab_save_leaves_the_source_as_it_is(path, tmp_path):
    """Opened in JupyterLab, run and autosaved (outputs, execution counts, the kernel's
    language_info), a notebook is written back through jupytext's pairing: the .py must come out
    byte for byte the same, so exploring dirties no DVC stage (the outputs go to the git-ignored
    .ipynb)."""
    import nbformat
    from jupytext.config import load_jupytext_config

    config = load_jupytext_config(str(ROOT))
    nb = jupytext.read(path)
    nb.metadata["kernelspec"] = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
    nb.metadata["language_info"] = {
        "name": "python",
        "version": "3.11.7",
        "mimetype": "text/x-python",
        "codemirror_mode": {"name": "ipython", "version": 3},
    }
    for k, cell in enumerate(c for c in nb.cells if c.cell_type == "code"):
        cell.execution_count = k + 1
        cell.outputs = [nbformat.v4.new_output("stream", text="run by hand\n")]
    saved = tmp_path / path.name
    jupytext.write(nb, saved, fmt="py:percent", config=config)
    assert saved.read_text() == path.read_text()
    paired = tmp_path / path.with_suffix(".ipynb").name
    jupytext.write(nb, paired, fmt="ipynb", config=config)
    assert "run by hand" in paired.read_text()  # the outputs live in the .ipynb only


def test_a_notebook_by_hand_reads_the_store_there_is(tmp_path, capsys):
    """On a clone without the run store a figure notebook run by hand draws the profile's
    committed tables and says so (its header names the profile); with neither it stops with one
    line naming the command that makes the store; the pipeline's explicit store is used as given."""
    from aisle.experiments.figures import Committed, describe, runs_path

    params = tmp_path / "params.yaml"
    with pytest.raises(FileNotFoundError, match=r"no run store at .*paper/runs: run `make repro` first"):
        runs_path(params, "paper")
    (tmp_path / "figures" / "free-space").mkdir(parents=True)
    (tmp_path / "figures" / "free-space" / "fig7_power.csv").write_text("scheme,total_ee\naisle,1.0\n")
    got = runs_path(params, "paper")
    assert got == Committed("paper", tmp_path / "figures")
    assert "drawing the committed tables in" in capsys.readouterr().out
    assert describe(got, "free-space").startswith("profile paper, reading free-space; drawn from the committed tables")
    with pytest.raises(FileNotFoundError, match="no run store at .*quick/runs"):  # no quick figures here
        runs_path(params, "quick")
    paper = tmp_path / "results" / "paper" / "runs"
    paper.mkdir(parents=True)
    (paper / "index.json").write_text('{"profile": "paper"}')
    assert runs_path(params, "paper") == paper and capsys.readouterr().out == ""
    assert describe(paper, "free-space") == f"profile paper, reading free-space; runs from {paper}"
    assert runs_path(params, "paper", tmp_path / "elsewhere") == tmp_path / "elsewhere"


@on_quick_outputs
@pytest.mark.parametrize("reading", READINGS)
def test_a_figure_redraws_from_its_committed_tables_what_its_store_gives(reading, quick_outputs):
    """Oracle: the run store. Every figure's data read back from the committed CSVs (and JSON)
    equal those the data functions compute from the store, value for value: a figure drawn on a
    clone without the store draws the same numbers."""
    from aisle.experiments import figures as F
    from aisle.experiments.calibration import calibration_tables
    from aisle.experiments.points import figure_points, load, resolve

    params, out, runs = quick_outputs
    committed = F.Committed("quick", out)
    raw = load(params)

    def same(a, b):
        pd.testing.assert_frame_equal(
            a.reset_index(drop=True), b.reset_index(drop=True), check_dtype=False, check_exact=True
        )

    for figure in ("fig5_6_elements", "fig7_power", "fig8_slots", "fig9_start", "layouts"):
        same(F.sweep_data(runs, figure, reading), F.sweep_data(committed, figure, reading))
    for a, b in zip(F.fig4_data(runs, reading), F.fig4_data(committed, reading), strict=True):
        same(a, b)
    lcfg = resolve(raw, "quick", [p for p in figure_points(raw, "quick", "settling", reading) if p.x][0]).lcfg
    for a, b in zip(
        F.settling_data(runs, lcfg.settle_window, lcfg.settle_tol, reading),
        F.settling_data(committed, lcfg.settle_window, lcfg.settle_tol, reading),
        strict=True,
    ):
        same(a, b)
    same(F.qos_data(runs, reading), F.qos_data(committed, reading))
    cfg = raw["notebooks"]["fading"]
    same(F.fading_data(runs, reading, cfg["draws"], cfg["seed"]), F.fading_data(committed, reading))
    for a, b in zip(F.near_field_data(runs, reading), F.near_field_data(committed, reading), strict=True):
        same(a, b)
    default = resolve(raw, "quick", figure_points(raw, "quick", "trajectories", reading)[0]).scenario
    (table, metrics), (table_c, metrics_c) = (F.trajectories_view(r, default, reading) for r in (runs, committed))
    same(table, table_c)
    assert metrics == metrics_c
    elements = int(yaml.safe_load(params.read_text())["scenario"]["rows"])
    trap = raw["figures"]["calibration"]["trap"]
    calib = ROOT / "results" / "quick" / "calibration"
    for a, b in zip(
        calibration_tables(calib, elements, trap), calibration_tables(committed, elements, trap), strict=True
    ):
        same(a, b)


@pytest.mark.slow
def test_calibration_notebook_ranks_the_cells_of_its_own_store(tmp_path):
    """A tiny calibration grid (2 β, one σ² and Z_min, 2 element counts, 2 powers) computed with no
    expert data at all (it trains nothing), then the notebook: one row per cell, the distance of
    each recomputed from its row, the nearest reading among the readings, and the trap's ratio the
    stored planned run over the stored upper-bound run."""
    from aisle.experiments.runner import runs_stage

    from .test_experiments import tiny_params

    params = tiny_params(tmp_path / "params.yaml")
    raw = yaml.safe_load(params.read_text())
    raw["figures"]["calibration"]["quick"] = {
        "beta": [1.0e-5, 1.0e-4],
        "noise_dbm": [-80.0],
        "z_min_m": [50.0],
        "elements": [50, 100],
        "p_max_dbm": [20.0, 30.0],
        "trap_elements": [50],
        "seeds": [0],
    }
    params.write_text(yaml.safe_dump(raw, sort_keys=False))
    store = tmp_path / "calibration"
    done = runs_stage(params, "quick", tmp_path / "no-expert", store, workers=1, study="calibration")
    assert done["trainings"] == 0 and done["evaluations"] == 2 * 3 + 2 and not (tmp_path / "no-expert").exists()
    out = tmp_path / "figs"
    _run("calibration", tmp_path, params_path=str(params), profile="quick", runs_dir=str(store), out_dir=str(out))
    table = pd.read_csv(out / "calibration.csv")
    assert sorted(table.beta) == [1.0e-5, 1.0e-4]
    paper = {
        "power_gain_pct": 55.6,
        "elements_gain_pct": 49.9,
        "throughput_step_first": 1.4,
        "throughput_step_last": 0.9,
    }
    paper["settled_slot_ee"] = 7 / 200  # the paper: +7 bit/J/Hz per 200 slots
    for row in table.to_dict("records"):  # by hand: the RMS of the relative errors of the claims the cell has
        errs = [(row[k] - v) / v for k, v in paper.items() if k in row and pd.notna(row[k])]
        assert row["distance"] == pytest.approx(float(np.sqrt(np.mean(np.square(errs)))))
    metrics = json.loads((out / "calibration.json").read_text())
    assert metrics["nearest_reading"] in raw["experiments"]["readings"]
    assert metrics["nearest_cell"]["distance"] == pytest.approx(table.distance.min())
    index = json.loads((store / "index.json").read_text())["points"]
    ee = {
        (p["scheme"], p["x"]["beta"], p["x"]["elements"], p["x"]["p_max_dbm"]): json.loads(
            (store / "eval" / p["eval_key"] / "summary.json").read_text()
        )["total_ee"]
        for p in index
    }
    trap = pd.read_csv(out / "calibration_trap.csv")
    for row in trap.to_dict("records"):
        want = ee["planned", row["beta"], row["elements"], 20.0] / ee["upper_bound", row["beta"], row["elements"], 20.0]
        assert row["ratio"] == pytest.approx(want, rel=1e-12)


@on_quick_outputs
@pytest.mark.parametrize("reading", READINGS)
def test_the_fading_view_draws_fig5s_designs(reading, quick_outputs):
    """The fading table's LoS column is Fig. 5's total EE point by point (the same designs), each
    faded mean lies in its 5-95 % band, and every point has the configured number of draws."""
    params, out, _ = quick_outputs
    fading = pd.read_csv(out / reading / "fading.csv")
    fig5 = pd.read_csv(out / reading / "fig5_6_elements.csv")
    merged = fading.merge(fig5, on=["scheme", "x", "seed"], validate="one_to_one")
    assert len(merged) == len(fig5) == len(fading)
    np.testing.assert_array_equal(merged.los_total_ee, merged.total_ee)
    assert (fading.faded_p05_total_ee <= fading.faded_mean_total_ee).all()
    assert (fading.faded_mean_total_ee <= fading.faded_p95_total_ee).all()
    assert set(fading.draws) == {yaml.safe_load(params.read_text())["notebooks"]["fading"]["draws"]}


@on_quick_outputs
@pytest.mark.parametrize("reading", READINGS)
def test_the_near_field_view_re_evaluates_the_trajectories_episodes(reading, quick_outputs):
    """Oracle: the trajectories figure. The near-field table's designed column is each scheme's
    total EE there (the same episodes), its slot table sums to its totals, eq. (10)'s phases never
    beat focusing, and the claims row quotes the range of the view's own shares."""
    _, out, _ = quick_outputs
    totals = pd.read_csv(out / reading / "near_field.csv").set_index("scheme")
    slots = pd.read_csv(out / reading / "near_field_slots.csv")
    trajectories = json.loads((out / reading / "trajectories.json").read_text())
    assert set(totals.index) == set(trajectories)
    for scheme, m in trajectories.items():
        assert totals.loc[scheme, "model_total_ee"] == pytest.approx(m["total_ee"], rel=1e-12)
    sums = slots.groupby("scheme")[["ee_model", "ee_focus", "ee_plane"]].sum()
    np.testing.assert_allclose(
        sums.loc[totals.index].to_numpy(),
        totals[["model_total_ee", "focus_total_ee", "plane_total_ee"]].to_numpy(),
        rtol=1e-12,
    )
    assert (slots.ee_plane <= slots.ee_focus * (1 + 1e-12)).all()
    claims = pd.read_csv(out / reading / "claims.csv")
    row = claims[claims.figure == "near_field"].iloc[0]
    share = totals.plane_total_ee / totals.model_total_ee
    assert row.ours.startswith(f"eq. (10)'s phases keep {share.min():.2f}-{share.max():.2f}")
