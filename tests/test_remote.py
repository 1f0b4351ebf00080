"""Sharing the run stores through a DVC remote (issue 24): `make pull` from a remote that is missing
or empty fails with one line naming it and how to set one; a clone that pulls the quick profile's
stores from a remote another clone pushed them to finds every stage current."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from aisle.experiments.remote import HOW, remote_trouble
from tests.test_notebooks import on_quick_outputs, quick_outputs  # noqa: F401  (the fixture)

ROOT = Path(__file__).resolve().parents[1]
VENV = Path(sys.executable).parents[1]


def _clone(dest: Path) -> Path:
    subprocess.run(["git", "clone", "-q", str(ROOT), str(dest)], check=True)
    return dest


def _remote(url: Path) -> dict:
    return {"core": {"remote": "shared"}, "remote": {"shared": {"url": str(url)}}}


def test_a_missing_or_empty_remote_is_named(tmp_path):
    missing = remote_trouble(ROOT, _remote(tmp_path / "nowhere"))
    assert missing.startswith("DVC remote 'shared' (") and str(tmp_path / "nowhere") in missing and HOW in missing
    (tmp_path / "empty" / "files" / "md5").mkdir(parents=True)
    empty = remote_trouble(ROOT, _remote(tmp_path / "empty"))
    assert "is empty" in empty and "'shared'" in empty
    (tmp_path / "empty" / "files" / "md5" / "ab").mkdir()
    assert "is empty" in remote_trouble(ROOT, _remote(tmp_path / "empty"))  # a folder holds no object
    (tmp_path / "empty" / "files" / "md5" / "ab" / ("c" * 30)).write_text("an object")
    assert remote_trouble(ROOT, _remote(tmp_path / "empty")) is None
    none = remote_trouble(ROOT, {"core": {"remote": ""}})
    assert none.startswith("no default DVC remote") and HOW in none


def test_make_pull_from_a_missing_remote_fails_with_one_line(tmp_path):
    """In a fresh clone whose configured remote does not exist, `make pull` stops before dvc pull
    (which would say "Everything is up to date" and exit 0) with the remote's name and the fix."""
    clone = _clone(tmp_path / "clone")
    (clone / ".dvc" / "config.local").write_text(f"['remote \"store\"']\n    url = {tmp_path / 'gone'}\n")
    installed = VENV / ".installed"
    proc = subprocess.run(
        ["make", "-s", "-o", str(installed), f"VENV={VENV}", "pull"], cwd=clone, capture_output=True, text=True
    )
    assert proc.returncode != 0
    lines = [line for line in proc.stderr.splitlines() if line.startswith("aisle:")]
    assert len(lines) == 1 and "'store'" in lines[0] and str(tmp_path / "gone") in lines[0] and HOW in lines[0]
    assert "Everything is up to date" not in proc.stdout + proc.stderr


@on_quick_outputs
def test_a_clone_pulls_what_another_pushed_and_recomputes_nothing(tmp_path, quick_outputs):  # noqa: F811
    """This checkout (after `make quick`) pushes the quick stores to a temporary local remote; a
    fresh clone pulls them and `dvc status` finds every quick stage current, so `dvc repro` there
    recomputes nothing."""
    from dvc.repo import Repo

    config = _remote(tmp_path / "remote")
    with Repo(str(ROOT), config=config) as repo:
        pushed = repo.push(targets=["quick/dvc.yaml"])
    assert pushed > 0 and remote_trouble(ROOT, config) is None
    clone = _clone(tmp_path / "clone")
    assert not (clone / "results").exists()
    dvc = str(VENV / "bin" / "dvc")
    subprocess.run([dvc, "remote", "add", "--local", "-d", "shared", str(tmp_path / "remote")], cwd=clone, check=True)
    subprocess.run([dvc, "pull", "-q", "quick/dvc.yaml"], cwd=clone, check=True)
    status = subprocess.run([dvc, "status", "quick/dvc.yaml"], cwd=clone, capture_output=True, text=True, check=True)
    assert "Data and pipelines are up to date" in status.stdout, status.stdout
    dry = subprocess.run(
        [dvc, "repro", "--dry", "quick/dvc.yaml"], cwd=clone, capture_output=True, text=True, check=True
    )
    assert "Running stage" not in dry.stdout, dry.stdout
    assert (clone / "results" / "quick" / "runs" / "index.json").read_bytes() == (
        ROOT / "results" / "quick" / "runs" / "index.json"
    ).read_bytes()
