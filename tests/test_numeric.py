"""The numeric mode (aisle/numeric.py): every process that stores a number computes in it, a
process outside it refuses to store, and the lock-step core gives each network its own bits under
every code path the CPU has (issue 24)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from aisle import numeric

ROOT = Path(__file__).resolve().parents[1]
AISLE = str(Path(sys.executable).with_name("aisle"))


def _env(**changes) -> dict:
    """This environment without the mode's variables, with ``changes``."""
    env = {k: v for k, v in os.environ.items() if k not in numeric.ENV}
    env.update(changes)
    return env


def _readback(code: str, env: dict) -> dict:
    """The readback of a fresh interpreter that runs ``code`` first."""
    script = f"{code}\nimport json, numpy, torch, aisle.slot.kernels, aisle.solvers.compiled\n"
    script += "from aisle.numeric import readback\nprint(json.dumps(readback()))"
    out = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_this_test_process_computes_in_the_mode():
    """conftest imports aisle before anything loads NumPy: every library the tests use reads back
    the mode (the oracle: the mode's own table, key by key)."""
    import torch  # noqa: F401

    import aisle.slot.kernels  # noqa: F401
    import aisle.solvers.compiled  # noqa: F401

    state = numeric.readback()
    assert numeric.differences(state) == []
    assert state["mkl branch"] == "COMPATIBLE" and state["torch capability"] == "AVX2"
    assert state["numpy dispatch"] == ["X86_V3"] and state["blas cores"] == "Haswell"
    assert state["torch threads"] == 1 and state["blas threads"] == 1
    assert state["numba cpu"] == ["haswell", ""] and state["clarabel solver"] == "qdldl"
    assert state["glibc"].startswith("glibc ")


def test_each_setting_that_differs_is_named():
    """differences() names every key whose value is not the mode's (a readback as a library would
    report it outside the mode)."""
    inside = {"env": True, **numeric._WANT}
    assert numeric.differences(inside) == []
    for key, other in {
        "numpy dispatch": ["X86_V3", "X86_V4"],
        "blas cores": "SkylakeX",
        "blas threads": 2,
        "mkl branch": "AUTO",
        "torch capability": "AVX512",
        "torch threads": 2,
        "numba cpu": ["znver4", None],
        "numba svml": True,
        "numba threads": 2,
        "clarabel solver": "auto",
    }.items():
        diffs = numeric.differences({**inside, key: other})
        assert len(diffs) == 1 and diffs[0].startswith(key), (key, diffs)
    assert numeric.differences({**inside, "env": ["MKL_CBWR"]}) == ["environment differs in MKL_CBWR"]


def test_a_fresh_process_enters_the_mode_by_importing_aisle():
    """The one mechanism: importing aisle first sets the environment before NumPy, torch and numba
    load, whatever the caller's environment held."""
    state = _readback("import aisle", _env(OMP_NUM_THREADS="2", OPENBLAS_CORETYPE="Sandybridge", MKL_CBWR="AUTO"))
    assert numeric.differences(state) == []


def test_a_library_loaded_before_aisle_is_caught():
    """NumPy (its OpenBLAS) loaded before aisle keeps the core it found; the readback shows it and
    storing is refused with one line naming it."""
    state = _readback("import numpy\nimport aisle", _env(OPENBLAS_CORETYPE="Sandybridge"))
    assert state["env"] is True  # aisle set the environment, too late for OpenBLAS
    diffs = numeric.differences(state)
    assert any(d.startswith("blas cores") and "Sandybridge" in d for d in diffs), diffs


def test_a_process_outside_the_mode_refuses_to_store(tmp_path):
    """`aisle run` started with AISLE_NUMERIC_MODE=off: exit 2, one line naming what differs,
    nothing written; the same run in the mode writes its files."""
    out = tmp_path / "run"
    args = [AISLE, "run", "--scheme", "hover", "--quiet", "--set", "scenario.slots=2", "--out", str(out)]
    proc = subprocess.run(args, cwd=ROOT, env=_env(AISLE_NUMERIC_MODE="off"), capture_output=True, text=True)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "numeric mode" in lines[0] and "mkl branch" in lines[0], proc.stderr
    assert not out.exists()
    ok = subprocess.run(args, cwd=ROOT, env=_env(), capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert (out / "summary.json").is_file()


def test_a_writer_refuses_in_a_process_outside_the_mode(tmp_path):
    """The writers themselves refuse (aisle.files, the expert file, a figure): a library call
    outside the mode raises ModeError before anything is written."""
    target = tmp_path / "x.json"
    code = (
        "import aisle, sys\nfrom aisle.files import write_json\nfrom aisle.numeric import ModeError\n"
        f"try:\n    write_json({str(target)!r}, {{'a': 1}})\nexcept ModeError as e:\n    print(e); sys.exit(3)\n"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code], env=_env(AISLE_NUMERIC_MODE="off"), capture_output=True, text=True
    )
    assert proc.returncode == 3 and "refusing to store" in proc.stdout and str(target) in proc.stdout
    assert not target.exists() and not target.with_name("x.json.tmp").exists()


def test_worker_processes_inherit_the_mode():
    """joblib's loky workers (the runs stage, expert data) start in the mode and read it back."""
    from aisle.experiments.executor import parallel_map

    states = parallel_map(_worker_differences, [0, 1], workers=2)
    assert states == [[], []]


def _worker_differences(_):
    import torch  # noqa: F401

    return numeric.differences()


@pytest.mark.slow
def test_the_kernel_papermill_starts_computes_in_the_mode():
    """A notebook kernel started from a process in the mode (as papermill starts one for a figure
    stage) reads the mode back."""
    from jupyter_client.manager import start_new_kernel

    km, kc = start_new_kernel(kernel_name="python3")
    try:
        out = []
        code = "import numpy, torch, aisle.slot.kernels\nfrom aisle.numeric import differences\nprint(differences())"
        kc.execute_interactive(code, output_hook=lambda m: out.append(m["content"].get("text", "")), timeout=120)
    finally:
        km.shutdown_kernel(now=True)
    assert "".join(out).strip() == "[]"


def _aten_levels() -> list[str]:
    """The ATen capability levels this CPU can run (/proc/cpuinfo: avx512 needs F, BW, VL, DQ)."""
    flags = set()
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.is_file():
        for line in cpuinfo.read_text().splitlines():
            if line.startswith("flags"):
                flags = set(line.split(":", 1)[1].split())
                break
    levels = ["default"]
    if {"avx2", "fma"} <= flags:
        levels.append("avx2")
    if {"avx512f", "avx512bw", "avx512vl", "avx512dq"} <= flags:
        levels.append("avx512")
    return levels


@pytest.mark.slow
@pytest.mark.parametrize("aten", _aten_levels())
@pytest.mark.parametrize("cbwr", [None, "COMPATIBLE"])
def test_lock_step_gives_each_network_its_own_bits_on_every_code_path(aten, cbwr):
    """Outside the mode, with MKL's reproducible branch off and on and under each ATen level the
    CPU has: the stacked networks give each network the bits of its own pass, and trainings in
    lock step those they get alone (the tests of tests/test_learning_core.py, in a process on that
    path; the readback checks the path was taken)."""
    env = _env(AISLE_NUMERIC_MODE="off", ATEN_CPU_CAPABILITY=aten, OMP_NUM_THREADS="1")
    if cbwr:
        env["MKL_CBWR"] = cbwr
    state = _readback("import aisle", env)
    assert state["torch capability"] == aten.upper() and state["mkl branch"] == (cbwr or "BRANCH_OFF")
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "-q",
            "-p",
            "no:cacheprovider",
            "tests/test_learning_core.py",
            "-k",
            "stack or lock_step",
        ],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout[-2000:]
    assert " passed" in proc.stdout and "failed" not in proc.stdout
