"""The docs quote what the project's files hold: the package versions of docs/benchmarks.md are
requirements.lock's, the environment the tests run in was installed from that lock, and the
pipelines' minutes in the README and docs/pipeline.md are those of benchmarks/pipeline_*.json."""

from __future__ import annotations

import json
import re
from importlib.metadata import version
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
#: The packages whose versions docs/benchmarks.md names (its "Package versions" line).
NAMED = ("numpy", "scipy", "cvxpy", "clarabel", "numba", "torch")


def _lock() -> dict:
    pins = re.findall(r"^([A-Za-z0-9_.\-]+)==([^\s\\]+)", (ROOT / "requirements.lock").read_text(), re.M)
    return {name.lower().replace("_", "-"): v for name, v in pins}


def test_the_lock_pins_every_package_exactly_with_hashes():
    text = (ROOT / "requirements.lock").read_text()
    entries = re.split(r"\n(?=[A-Za-z0-9])", text.split("\n", 6)[-1])
    pinned = [e for e in entries if "==" in e.split("\n", 1)[0]]
    assert len(pinned) == len(_lock()) > 100
    assert all("--hash=sha256:" in e for e in pinned)
    assert _lock()["torch"].endswith("+cpu")  # the CPU build: no resolver can swap in a CUDA one


def test_benchmarks_names_the_versions_of_the_lock():
    text = (ROOT / "docs" / "benchmarks.md").read_text()
    line = next(line for line in text.splitlines() if line.startswith("Package versions:"))
    para = text[text.index(line) :].split("\n\n", 1)[0].replace("\n", " ")
    lock = _lock()
    for name in NAMED:
        m = re.search(rf"\b{name} ([0-9][^\s,;)]*)", para, re.I)
        assert m, f"docs/benchmarks.md's versions do not name {name}"
        assert m.group(1) == lock[name], f"{name}: docs say {m.group(1)}, requirements.lock {lock[name]}"


def test_this_environment_holds_the_locked_versions():
    lock = _lock()
    for name in NAMED + ("dvc", "papermill", "jupyterlab", "pandas", "matplotlib"):
        assert version(name) == lock[name], f"{name} {version(name)} installed, {lock[name]} locked (make install)"


def _pipeline(profile: str) -> tuple[dict, dict]:
    """A profile's benchmark (benchmarks/pipeline_<profile>.json) and its pipeline's stages."""
    bench = json.loads((ROOT / "benchmarks" / f"pipeline_{profile}.json").read_text())
    dvcfile = ROOT / ("dvc.yaml" if profile == "paper" else f"{profile}/dvc.yaml")
    return bench, yaml.safe_load(dvcfile.read_text())["stages"]


@pytest.mark.parametrize("profile", ["paper", "quick"])
def test_the_pipeline_benchmark_times_the_pipeline_there_is(profile):
    """benchmarks/pipeline_<profile>.json times every stage of the profile's pipeline as it is now
    (a stage added since, or one gone, makes it stale), and its total is the sum of its stages."""
    bench, stages = _pipeline(profile)
    assert sorted(s["stage"] for s in bench["stages"]) == sorted(stages)
    assert bench["total_wall_s"] == pytest.approx(sum(s["wall_s"] for s in bench["stages"]), abs=1.0)


def test_the_docs_quote_the_pipeline_benchmarks():
    """The README's and docs/pipeline.md's minutes for `make repro` and `make quick` are those of
    the benchmark files they name (rounded to the minute)."""
    minutes = {p: round(_pipeline(p)[0]["total_wall_s"] / 60) for p in ("paper", "quick")}
    readme = (ROOT / "README.md").read_text()
    for target, profile in (("repro", "paper"), ("quick", "quick")):
        m = re.search(rf"^make {target} .*\((\d+) min here, benchmarks/pipeline_{profile}\.json\)", readme, re.M)
        assert m, f"README: the `make {target}` line quotes no benchmarks/pipeline_{profile}.json"
        assert int(m.group(1)) == minutes[profile]
    doc = (ROOT / "docs" / "pipeline.md").read_text()
    m = re.search(r"in (\d+) min \(benchmarks/pipeline_quick\.json\)", doc)
    assert m and int(m.group(1)) == minutes["quick"]
