"""The figure pipeline: one registry of runs, a store keyed by inputs, parallel and Dask execution,
and stage deps that cover every module a stage imports."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from aisle.experiments import runner
from aisle.experiments.points import all_points, figure_points, keys, load, readings, resolve
from aisle.identity import runs_code
from aisle.sources import ROOT, dependency_files

from .conftest import PARAMS

TINY_PROFILE = {
    "scenario.slots": 4,
    "learning.expert_pairs": 8,
    "learning.episodes": 2,
    "learning.iq.learn_start": 4,
    "learning.workers": 1,
    "planning.explore_iter": 2,
    "planning.rounds": 1,
    "planning.max_iter": 3,
}
TINY_SWEEPS = {
    "fig4_dataset_size": {"expert_pairs": [4, 8, 12], "default_seeds": [0, 1]},
    "fig5_6_elements": {"elements": [50, 100]},
    "fig7_power": {"p_max_dbm": [20, 30], "default_seeds": [0, 1]},
    "fig8_slots": {"slots": [4, 6]},
    "fig9_start": {"starts": [[0, 0, 100], [500, 500, 100]]},
    "trajectories": {},
    "qos": {"min_rate_bps_hz": [0.0, 0.1]},
    "layouts": {"users_seeds": [7, 1]},
    "settling": {"max_episodes": [4]},
}


def tiny_params(path: Path, sweeps: dict | None = None, profile: dict | None = None) -> Path:
    """params.yaml with a tiny quick profile (4 slots, 8 expert pairs, 2 episodes) and sweeps."""
    raw = yaml.safe_load(PARAMS.read_text())
    raw["experiments"]["profiles"]["quick"] = {**TINY_PROFILE, **(profile or {})}
    for fig, sweep in {**TINY_SWEEPS, **(sweeps or {})}.items():
        raw["figures"][fig]["quick"] = {**sweep, "seeds": [0]}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


def test_the_default_point_is_one_run_shared_by_the_figures():
    raw = load(PARAMS)
    by_key = {}
    for p in all_points(raw, "paper"):
        if p.seed != 0:  # the default point's other training seeds: test_the_default_point_runs_every_default_seed_once
            continue
        tk, ek = keys(resolve(raw, "paper", p), "code")
        by_key.setdefault((p.scheme, ek), set()).add((p.reading, p.figure, json.dumps(p.x)))
    for scheme in ("aisle", "upper_bound", "planned"):
        shared = [figs for (s, _), figs in by_key.items() if s == scheme and len({f for _, f, _ in figs}) >= 4]
        # one default point per reading, each shared by that reading's figures only
        owners = [{r for r, _, _ in figs} for figs in shared]
        assert all(len(o) == 1 for o in owners), scheme
        assert sorted(o.pop() for o in owners) == sorted(readings(raw)), scheme
        for figs in shared:
            assert {"fig5_6_elements", "fig7_power", "fig8_slots", "fig9_start", "trajectories"} <= {
                f for _, f, _ in figs
            }
    # Fig. 8 and Fig. 9 evaluate the default point's trained agents: one training key for all
    train = {
        keys(resolve(raw, "paper", p), "code")[0]
        for p in figure_points(raw, "paper", "fig8_slots") + figure_points(raw, "paper", "fig9_start")
        if p.scheme == "aisle" and p.seed == 0
    }
    default = [p for p in figure_points(raw, "paper", "fig7_power") if p.scheme == "aisle" and p.x == 20][0]
    assert train == {keys(resolve(raw, "paper", default), "code")[0]}


def test_keys_follow_what_the_numbers_depend_on():
    raw = load(PARAMS)
    p = [q for q in figure_points(raw, "paper", "fig7_power") if q.scheme == "aisle" and q.x == 20][0]
    base = keys(resolve(raw, "paper", p), "code")
    raw2 = load(PARAMS)
    raw2["learning"]["workers"] = 1  # how, not what: same keys
    raw2["learning"]["checkpoint_every"] = 3
    assert keys(resolve(raw2, "paper", p), "code") == base
    raw3 = load(PARAMS)
    raw3["learning"]["gamma"] = 0.95  # training changes: both keys
    k3 = keys(resolve(raw3, "paper", p), "code")
    assert k3[0] != base[0] and k3[1] != base[1]
    assert keys(resolve(raw, "paper", p), "other code") != base


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    root = tmp_path_factory.mktemp("tiny")
    params = tiny_params(root / "params.yaml")
    runner.expert_stage(params, "quick", root / "expert", workers=1)
    done = runner.runs_stage(params, "quick", root / "expert", root / "runs", workers=2)
    return params, root, done


@pytest.mark.slow
def test_every_point_is_computed_once_and_passes_the_verifier(tiny_run):
    params, root, done = tiny_run
    index = json.loads((root / "runs" / "index.json").read_text())["points"]
    assert done["points"] == len(index)
    assert done["evaluations"] == len({p["eval_key"] for p in index}) < len(index)
    assert done["trainings"] == len({p["train_key"] for p in index if p["train_key"]})
    for p in index:
        s = json.loads((root / "runs" / "eval" / p["eval_key"] / "summary.json").read_text())
        assert s["constraint_violations"] == 0 and s["scheme"] == p["scheme"] and np.isfinite(s["total_ee"])


@pytest.mark.slow
def test_a_second_run_computes_nothing_and_a_new_point_only_itself(tiny_run, tmp_path):
    import shutil

    params, root, _ = tiny_run
    store = tmp_path / "runs"
    shutil.copytree(root / "runs", store)
    again = runner.runs_stage(params, "quick", root / "expert", store, workers=1)
    assert again["trainings"] == again["evaluations"] == again["pruned"] == 0
    more = tiny_params(tmp_path / "params.yaml", {"fig7_power": {"p_max_dbm": [20, 30, 25], "default_seeds": [0, 1]}})
    runner.expert_stage(more, "quick", root / "expert", workers=1)
    grown = runner.runs_stage(more, "quick", root / "expert", store, workers=1)
    schemes = yaml.safe_load(more.read_text())["figures"]["fig7_power"]["schemes"]
    from aisle.config import SCHEMES

    trained = sum(1 for s in schemes if SCHEMES[s].trained)
    n = len(readings(load(more)))  # the new power under every reading
    assert grown["evaluations"] == n * len(schemes) and grown["trainings"] == n * trained and grown["pruned"] == 0
    fewer = tiny_params(tmp_path / "params2.yaml", {"fig7_power": {"p_max_dbm": [20]}})
    shrunk = runner.runs_stage(fewer, "quick", root / "expert", store, workers=1)
    assert shrunk["trainings"] == shrunk["evaluations"] == 0 and shrunk["pruned"] > 0


@pytest.mark.slow
def test_a_grown_store_holds_the_bytes_of_a_fresh_one(tiny_run, tmp_path):
    """History does not reach the store: a store grown by a new sweep point, with the figures, the
    experiments section, the worker counts, a planning and a learning parameter changed meanwhile,
    holds byte for byte the files a store made afresh from the final params holds (a record keeps
    only what its run's keys hash; identity.recorded_params)."""
    import shutil

    params, root, _ = tiny_run
    grown = tmp_path / "grown"
    shutil.copytree(root / "runs", grown)
    more = tiny_params(tmp_path / "params.yaml", {"fig7_power": {"p_max_dbm": [20, 30, 25]}}, {"learning.workers": 2})
    raw = yaml.safe_load(more.read_text())
    raw["experiments"]["workers"] = 1
    raw["learning"]["checkpoint_every"] = 7
    raw["figures"]["qos"]["schemes"] = ["upper_bound", "aisle"]
    raw["planning"]["rounds"] = 2  # planned's runs change; the records of the others must not
    raw["learning"]["gamma"] = 0.95  # the trained runs change; the untrained ones' records must not
    more.write_text(yaml.safe_dump(raw, sort_keys=False))
    runner.expert_stage(more, "quick", root / "expert", workers=1)
    runner.runs_stage(more, "quick", root / "expert", grown, workers=1)
    fresh = runner.runs_stage(more, "quick", root / "expert", tmp_path / "fresh", workers=2)
    assert fresh["trainings"] > 0
    a, b = _result_files(grown), _result_files(tmp_path / "fresh")
    assert sorted(a) == sorted(b)
    assert [n for n in a if a[n] != b[n]] == []


def _lockstep_group_of(params, train_key) -> list:
    """The training keys the runs stage steps together with ``train_key``."""
    from aisle.experiments.runner import _lockstep_groups, _train_cost

    raw, code = load(params), runs_code()
    todo, seen = [], set()
    for p in all_points(raw, "quick"):
        r = resolve(raw, "quick", p)
        tk, _ = keys(r, code)
        if tk is not None and tk not in seen:
            seen.add(tk)
            todo.append((tk, None, _train_cost(r), r))
    groups = _lockstep_groups(todo, raw["experiments"]["lockstep"])
    return next([item[0] for item in g] for g in groups if train_key in {item[0] for item in g})


@pytest.mark.slow
@pytest.mark.parametrize("scheme", ["tdq", "tps", "aisle", "fsd"])
def test_a_point_run_alone_gives_the_bytes_the_pipeline_stored(tiny_run, tmp_path, scheme):
    """The default point of a learned scheme, run alone by ``aisle run`` in a fresh process, gives
    the slots the pipeline stored for it (computed on a worker after other points; the Dask test
    shows a Dask worker gives the serial bytes): no state left by earlier runs, no thread count and
    no expert-set size (the pipeline reads a prefix of a larger file) reaches the numbers."""
    params, root, _ = tiny_run
    index = json.loads((root / "runs" / "index.json").read_text())["points"]
    point = next(p for p in index if p["figure"] == "trajectories" and p["scheme"] == scheme)
    stored = root / "runs" / "eval" / point["eval_key"]
    summary = json.loads((stored / "summary.json").read_text())
    tree = yaml.safe_load(params.read_text())  # params.yaml with every value the run recorded
    for section, values in summary["params"].items():
        tree[section].update(values)
    alone_params = tmp_path / "params.yaml"
    alone_params.write_text(yaml.safe_dump(tree, sort_keys=False))
    # the pipeline's expert file holds Fig. 4's largest set; the default point read a prefix of it
    assert summary["expert"]["pairs"] == TINY_PROFILE["learning.expert_pairs"] < 12
    # the pipeline trained it in lock step with others (experiments.lockstep), alone here
    assert len(_lockstep_group_of(params, point["train_key"])) > 1
    out = tmp_path / "alone"
    cmd = [str(Path(sys.executable).parent / "aisle"), "run", "--params", str(alone_params), "--scheme", scheme]
    cmd += ["--seed", "0", "--out", str(out), "--quiet", "--set", f"learning.expert_dir={root / 'expert'}"]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    alone = json.loads((out / "summary.json").read_text())
    assert (alone["train_key"], alone["eval_key"]) == (point["train_key"], point["eval_key"])
    assert alone["total_ee"] == summary["total_ee"]
    assert (out / "slots.csv").read_bytes() == (stored / "slots.csv").read_bytes()


@pytest.mark.slow
def test_dask_cluster_gives_the_serial_numbers(tmp_path):
    """A small sweep (Fig. 7's two powers, every scheme) on a distributed.LocalCluster of two
    worker processes equals the serial run, byte for byte (wall times aside)."""
    from distributed import LocalCluster

    params = tiny_params(tmp_path / "params.yaml")
    raw = yaml.safe_load(params.read_text())
    for fig in raw["figures"]:  # every other figure: only the cheap hover scheme (tuning and scale: studies not run)
        if fig not in ("fig7_power", "tuning", "scale"):
            raw["figures"][fig]["schemes"] = ["hover"]
    raw["figures"]["fig4_dataset_size"]["line"] = "hover"
    params.write_text(yaml.safe_dump(raw, sort_keys=False))
    runner.expert_stage(params, "quick", tmp_path / "expert", workers=1)
    serial = runner.runs_stage(params, "quick", tmp_path / "expert", tmp_path / "serial", workers=1)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        dask = runner.runs_stage(
            params, "quick", tmp_path / "expert", tmp_path / "dask", scheduler=cluster.scheduler_address
        )
    assert serial["evaluations"] == dask["evaluations"] > 0 and serial["trainings"] == dask["trainings"] > 0
    # the two stores hold the same files with the same bytes, but the wall times beside them
    serial_files, dask_files = _result_files(tmp_path / "serial"), _result_files(tmp_path / "dask")
    assert sorted(serial_files) == sorted(dask_files) and any(n.endswith("q.pt") for n in serial_files)
    assert all(serial_files[n] == dask_files[n] for n in serial_files)
    assert any(p.name.endswith(".timing.json") for p in (tmp_path / "dask").rglob("*"))


def _result_files(root: Path) -> dict:
    """Every file under ``root`` but the timing files (aisle/files.py), by relative path: its bytes."""
    return {
        str(p.relative_to(root)): p.read_bytes()
        for p in sorted(root.rglob("*"))
        if p.is_file() and not p.name.endswith(".timing.json")
    }


def test_pipeline_files_are_what_the_description_writes():
    proc = subprocess.run(
        [str(Path(sys.executable).with_name("aisle")), "experiments", "pipeline", "--check"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr


def test_every_committed_figure_is_in_the_figure_index():
    """No figure is orphaned: each PNG under figures/ (the paper profile's) is a row of the index
    that ``aisle experiments pipeline`` writes, linked to an existing notebook."""
    index = (ROOT / "figures" / "README.md").read_text()
    for png in (ROOT / "figures").rglob("*.png"):
        rel = png.relative_to(ROOT / "figures").as_posix()
        if rel.startswith("quick/"):
            continue
        row = next((line for line in index.splitlines() if line.startswith(f"| [{rel}]({rel})")), None)
        assert row is not None, rel
        notebook = row.split("](../", 2)[1].split(")")[0]
        assert (ROOT / notebook).is_file(), (rel, notebook)


def test_dvc_plots_show_draws_every_committed_figure_offline(tmp_path):
    """``dvc plots show`` (both pipelines) renders one image for each committed figure of both
    profiles, read from the figures themselves, and the page loads nothing from elsewhere (no
    script or stylesheet from a network address: no machine here reaches one)."""
    import re

    dvc = Path(sys.executable).with_name("dvc")
    proc = subprocess.run(
        [str(dvc), "plots", "show", "-o", str(tmp_path / "plots")], cwd=ROOT, capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    html = (tmp_path / "plots" / "index.html").read_text()
    images = re.findall(r'<img src="([^"]+)"', html)
    shown = {(tmp_path / "plots" / src).read_bytes() for src in images}
    committed = sorted((ROOT / "figures").rglob("*.png"))
    assert committed
    for png in committed:  # by content: DVC renames the copies it shows
        assert png.read_bytes() in shown, png.relative_to(ROOT)
    assert not re.search(r'<(script|link)[^>]+(src|href)="(https?:)?//', html)


_RUNTIME = """
import json, sys
sys.argv = ["x"]
{body}
print(json.dumps(sorted(m.__file__ for name, m in list(sys.modules.items())
                        if name == "aisle" or name.startswith("aisle.") if getattr(m, "__file__", None))))
"""


def _runtime_files(body: str) -> set:
    """The aisle source files a fresh interpreter has loaded after running ``body``."""
    out = subprocess.run(
        [sys.executable, "-c", _RUNTIME.format(body=body)], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout
    return {str(Path(f).resolve().relative_to(ROOT)) for f in json.loads(out.strip().splitlines()[-1])}


def _uncovered(files: set, deps: list) -> set:
    """The files neither listed in ``deps`` nor inside a folder listed there."""
    return {f for f in files if f not in deps and not any(f.startswith(d.rstrip("/") + "/") for d in deps)}


@pytest.mark.slow
def test_every_stage_depends_on_every_module_it_imports(tiny_run):
    """Independent of the source reading that writes the deps: what a fresh interpreter really
    loads running the stage's code must all be in the stage's deps."""
    params, root, _ = tiny_run
    stages = yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"]
    common = ["--params", str(params), "--profile", "quick", "--quiet"]
    expert = ["experiments", "expert", *common, "--out", str(root / "expert")]
    runs = ["experiments", "runs", *common, "--expert", str(root / "expert"), "--out", str(root / "runs2")]
    body = f"from aisle.cli import main\nmain({expert!r})\nmain({runs!r})"
    loaded = _runtime_files(body)
    for stage in ("expert", "runs"):
        missing = _uncovered(loaded, stages[stage]["deps"])
        assert not missing, (stage, missing)
    quick = yaml.safe_load((ROOT / "quick" / "dvc.yaml").read_text())["stages"]
    tuning = yaml.safe_load((ROOT / "tuning" / "dvc.yaml").read_text())["stages"]
    for stage in ("expert", "runs"):
        assert set(quick[stage]["deps"]) - {d for d in quick[stage]["deps"] if d.startswith("results/")} == set(
            stages[stage]["deps"]
        ) - {d for d in stages[stage]["deps"] if d.startswith("results/")}
        code = {d for d in stages[stage]["deps"] if not d.startswith("results/")}
        assert {d for d in tuning[f"tuning_{stage}"]["deps"] if not d.startswith("results/")} == code


def _all_stages() -> dict:
    return {
        **yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"],
        **{f"quick:{k}": v for k, v in yaml.safe_load((ROOT / "quick" / "dvc.yaml").read_text())["stages"].items()},
        **{f"tuning:{k}": v for k, v in yaml.safe_load((ROOT / "tuning" / "dvc.yaml").read_text())["stages"].items()},
    }


def test_every_notebook_stage_depends_on_every_module_it_imports():
    """Independent of the source reading that writes the deps: what a fresh interpreter really
    loads importing the stage's runner and the notebook's imports must all be in the stage's deps
    (the same for each reading and profile; two interpreters at a time)."""
    stages = _all_stages()
    notebook_stages = [(name, st) for name, st in stages.items() if "aisle.experiments.notebook" in st["cmd"]]
    # every stage that depends on a notebook runs it through the runner
    with_notebook = {name for name, st in stages.items() if any(d.startswith("notebooks/") for d in st["deps"])}
    assert notebook_stages and with_notebook == {name for name, _ in notebook_stages}

    def loads(notebook):
        src = (ROOT / "notebooks" / f"{notebook}.py").read_text()
        imports = [line for line in src.splitlines() if line.startswith(("import ", "from "))]
        return _runtime_files("\n".join(["import aisle.experiments.notebook", *imports]))

    from concurrent.futures import ThreadPoolExecutor

    def notebook_of(name):  # [quick:|tuning:]<figure>[.<reading>]
        return name.split(":")[-1].split(".")[0]

    names = sorted({notebook_of(name) for name, _ in notebook_stages})
    with ThreadPoolExecutor(max_workers=2) as pool:
        loaded_by = dict(zip(names, pool.map(loads, names), strict=True))
    for name, st in notebook_stages:
        missing = _uncovered(loaded_by[notebook_of(name)], st["deps"])
        assert not missing, (name, missing)


def test_every_figure_stage_passes_the_reading_its_name_carries():
    """A figure stage ``<figure>.<reading>`` (both profiles) runs its notebook with that reading and
    writes into that reading's folder; its params name that reading's overrides."""
    readings_ = list(readings(load(PARAMS)))
    seen = 0
    for name, st in _all_stages().items():
        stage = name.split(":")[-1]
        if "." not in stage:
            continue
        reading = stage.split(".", 1)[1]
        assert reading in readings_, name
        if stage.startswith("claims."):
            continue
        seen += 1
        assert f"-p reading {reading} " in st["cmd"] + " ", name
        assert f"-p out_dir ../figures/{'quick/' if name.startswith('quick:') else ''}{reading}" in st["cmd"], name
        assert f"experiments.readings.{reading}" in st["params"], name
    assert seen >= 2 * len(readings_)


def test_a_layer_folder_dep_covers_the_files_of_that_folder_and_no_other():
    from aisle.experiments.pipeline import code_deps

    deps = code_deps(["aisle.model.episode", "aisle.results"])
    assert "aisle/model" in deps and "aisle/results.py" in deps and "aisle/model/episode.py" not in deps
    assert not _uncovered(set(dependency_files(["aisle.model.episode", "aisle.results"])), deps)
    assert _uncovered({"aisle/model/verify.py", "aisle/modelling/a.py", "aisle/cli.py"}, deps) == {
        "aisle/modelling/a.py",
        "aisle/cli.py",
    }


def test_dependency_files_are_transitive():
    files = dependency_files(["aisle.experiments.figures"])
    assert "aisle/results.py" in files and "aisle/model/verify.py" in files  # figures -> results -> episode -> verify
    assert "aisle/schemes.py" not in files  # figures never import a solver run


def test_the_default_point_runs_every_default_seed_once():
    """``default_seeds``: at each figure's default point the schemes a seed changes (trained, random)
    run every default seed, the deterministic ones (upper bound, planned) one; elsewhere the sweep's
    seeds. The extra seeds are one run each for all figures (shared keys)."""
    raw = load(PARAMS)
    figs = [f for f in raw["figures"] if "default_seeds" in raw["figures"][f].get("quick", {})]
    assert figs
    by_key = {}
    for fig in figs:
        want = raw["figures"][fig]["quick"]["default_seeds"]
        points = figure_points(raw, "quick", fig)
        for p in points:
            tk, ek = keys(resolve(raw, "quick", p), "c")
            by_key.setdefault((p.scheme, p.seed, ek), set()).add(fig)
        seeds = {}
        for p in points:
            seeds.setdefault((p.scheme, json.dumps(p.x)), set()).add(p.seed)
        many = {k for k, v in seeds.items() if len(v) > 1}
        assert {s for s, _ in many} == {"aisle", "fsd", "tdq", "tdq_ddpg", "tps", "random"} & set(
            raw["figures"][fig]["schemes"]
        ), fig
        assert len({x for _, x in many}) == 1, fig  # one sweep value: the default
        assert all(seeds[k] == set(want) for k in many)
    for seed in (1, 2):  # each extra seed of a trained scheme: one run shared by every figure
        runs = [figs_ for (s, sd, _), figs_ in by_key.items() if s == "aisle" and sd == seed]
        assert len(runs) == 1 and runs[0] == set(figs)


def test_a_figure_drawn_from_params_yaml_names_the_reading_it_holds():
    """params.yaml's own β is one reading's; set to the other's, the other is named; set to
    neither's, none is (the stamp of the scenario, slot-solver and planning figures)."""
    import copy

    from aisle.experiments.points import reading_of

    raw = load(PARAMS)
    named = readings(raw)
    assert len(named) >= 2
    for name, ov in named.items():
        tree = copy.deepcopy(raw)
        for key, value in ov.items():
            section, leaf = key.split(".")
            tree[section][leaf] = value
        assert reading_of(tree) == name
    tree = copy.deepcopy(raw)
    tree["channel"]["beta"] = 3.3e-7  # no reading's
    assert reading_of(tree) == "params.yaml's own"


def test_notes_under_a_figure_are_wrapped_to_its_width():
    """A note twice as long as the figure's width holds is cut into lines each within it, every
    word kept in order."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from aisle.analysis.style import notes_below

    fig, _ax = plt.subplots(figsize=(4.0, 3.0), constrained_layout=True)
    width = int(4.0 * 72.0 / (0.55 * 7.5))
    note = " ".join(f"word{k}" for k in range(2 * width // 6))
    notes_below(fig, [note])
    lines = [t.get_text() for t in fig.texts]
    assert len(lines) >= 2 and all(len(t) <= width for t in lines)
    # drawn bottom line first
    assert " ".join(t.strip() for t in reversed(lines)).split() == note.split()
    plt.close(fig)
