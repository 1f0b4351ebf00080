"""The docs quote what the project's files hold: the package versions of docs/benchmarks.md are
requirements.lock's, and the environment the tests run in was installed from that lock."""

from __future__ import annotations

import re
from importlib.metadata import version
from pathlib import Path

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
