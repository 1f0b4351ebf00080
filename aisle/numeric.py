"""The numeric mode: one set of CPU code paths for every process that computes a stored number.

NumPy, OpenBLAS, MKL (inside torch), ATen, oneDNN and numba each pick their code for the CPU they
run on, and those paths round differently: on an AMD CPU without AVX-512 a float32 matmul lands one
ulp from an Intel one, and one ulp in a learner moves a trained baseline's result threefold
(issue 24). The mode pins every such choice to one that exists on any x86-64 CPU with AVX2 and
FMA (x86-64-v3: Intel since Haswell, AMD since Zen), so a result is the same bytes on any of them.

One mechanism sets it: :func:`enter`, which ``aisle/__init__.py`` calls before anything imports
NumPy, torch or numba, writes :data:`ENV` into the process's environment. Everything started from
that process inherits it: DVC's stage commands (``aisle ...``, ``python -m aisle...``), the kernels
papermill starts, joblib's loky workers, a local Dask cluster's workers. A process started some
other way (a remote Dask worker, a script that imported NumPy first) gets the mode by running
through ``aisle mode exec -- CMD ...``, or ``eval "$(aisle mode env)"``.

:func:`readback` reads the mode back from the libraries themselves, for those loaded: NumPy's
dispatch targets, each BLAS's core and thread count (threadpoolctl), MKL's branch (its
``mkl_serv_cbwr_get``, exported by ``libtorch_cpu``), torch's ATen capability and threads, numba's
CPU name and features, Clarabel's direct solver; it records the C library's version beside them.
:func:`require` is called by every writer of a stored result (:mod:`aisle.files` and the others
that write): a process whose readback differs from the mode refuses, with one line naming what
differs (:class:`ModeError`). ``aisle mode check`` prints the readback.

``AISLE_NUMERIC_MODE=off`` leaves the environment as it is (to measure what the mode costs, or to
test code under other paths); such a process computes, and refuses to store.

This module imports only the standard library at its top: it runs before NumPy loads.
"""

from __future__ import annotations

import os
import sys

__all__ = [
    "NAME",
    "ENV",
    "MKL_BRANCHES",
    "ModeError",
    "enter",
    "readback",
    "differences",
    "require",
    "describe",
]

#: The mode's name; part of every run's and expert file's key (:mod:`aisle.identity`). Bump it when
#: :data:`ENV` or a readback rule changes what the mode computes.
NAME = "x86-64-v3.1"

#: What the mode sets, and why each (docs/model.md, the numeric mode).
ENV = {
    # the marker: this process (and its children) run in the mode
    "AISLE_NUMERIC_MODE": NAME,
    # MKL (torch's float32 matmuls): its branch for any vendor. The named branches (AVX2, ...)
    # silently fall back to AUTO on an AMD CPU (read back through mkl_serv_cbwr_get), and with no
    # branch set a matmul's bits depend on its operands' alignment.
    "MKL_CBWR": "COMPATIBLE",
    # one thread everywhere: a reduction split over threads adds in another order, and MKL's
    # reproducible branches hold for a fixed thread count only
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
    # OpenBLAS (NumPy's and SciPy's): the Haswell kernels, not the host's (SkylakeX, Zen)
    "OPENBLAS_CORETYPE": "Haswell",
    # NumPy: its AVX-512 dispatch groups off (numpy 2.4's names; an unknown name only warns, so the
    # readback checks what NumPy dispatches to)
    "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR",
    # torch: ATen's vectorised kernels (sleef's transcendental functions among them) at AVX2;
    # oneDNN's kernels at most AVX2
    "ATEN_CPU_CAPABILITY": "avx2",
    "ONEDNN_MAX_CPU_ISA": "AVX2",
    # numba (the P2 and planner kernels): code for Haswell, not the host, and no Intel SVML
    "NUMBA_CPU_NAME": "haswell",
    "NUMBA_CPU_FEATURES": "",
    "NUMBA_DISABLE_INTEL_SVML": "1",
}

#: MKL's conditional-numerical-reproducibility branches (mkl_service.h), by the value
#: ``mkl_serv_cbwr_get(MKL_CBWR_BRANCH)`` returns.
MKL_BRANCHES = {
    0: "OFF",
    1: "BRANCH_OFF",
    2: "AUTO",
    3: "COMPATIBLE",
    4: "SSE2",
    6: "SSSE3",
    7: "SSE4_1",
    8: "SSE4_2",
    9: "AVX",
    10: "AVX2",
    11: "AVX512_MIC",
    12: "AVX512",
    13: "AVX512_MIC_E1",
    14: "AVX512_E1",
}

#: What the readback must show, key by key (a key absent from a readback: that library is not
#: loaded, so it computed nothing).
_WANT = {
    "numpy dispatch": ["X86_V3"],
    "blas cores": "Haswell",
    "blas threads": 1,
    "mkl branch": "COMPATIBLE",
    "torch capability": "AVX2",
    "torch threads": 1,
    "numba cpu": ["haswell", ""],
    "numba svml": False,
    "numba threads": 1,
    "clarabel solver": "qdldl",
}


class ModeError(RuntimeError):
    """A process outside the numeric mode was asked to store a result."""


def enter() -> None:
    """Write :data:`ENV` into ``os.environ`` (unless ``AISLE_NUMERIC_MODE=off``).

    It acts on the libraries loaded after it and on every child process; a library loaded before
    it keeps its own paths, which :func:`readback` then shows (and :func:`require` refuses).
    """
    if os.environ.get("AISLE_NUMERIC_MODE") == "off":
        return
    os.environ.update(ENV)


def _numpy() -> dict:
    if "numpy" not in sys.modules:
        return {}
    try:
        from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    except ImportError:  # numpy < 2
        from numpy.core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    return {"numpy dispatch": [t for t in __cpu_dispatch__ if __cpu_features__.get(t)]}


def _blas() -> dict:
    """Every loaded BLAS / OpenMP library's core and threads (threadpoolctl)."""
    if "numpy" not in sys.modules:
        return {}
    from threadpoolctl import threadpool_info

    cores, threads = set(), set()
    for lib in threadpool_info():
        threads.add(int(lib.get("num_threads", 0)))
        if lib.get("internal_api") == "openblas":
            cores.add(str(lib.get("architecture")))
    out = {"blas threads": threads.pop() if len(threads) == 1 else sorted(threads)}
    if cores:
        out["blas cores"] = cores.pop() if len(cores) == 1 else sorted(cores)
    return out


def _mkl_branch() -> str:
    """MKL's reproducibility branch, read through the ``mkl_serv_cbwr_get`` libtorch_cpu exports."""
    import ctypes

    import torch

    path = os.path.join(os.path.dirname(torch.__file__), "lib", "libtorch_cpu.so")
    try:
        get = ctypes.CDLL(path).mkl_serv_cbwr_get
    except (OSError, AttributeError):
        return "unreadable (no mkl_serv_cbwr_get in libtorch_cpu)"
    get.restype, get.argtypes = ctypes.c_int, [ctypes.c_int]
    value = get(1)  # MKL_CBWR_BRANCH
    return MKL_BRANCHES.get(value, f"unknown ({value})")


def _torch() -> dict:
    if "torch" not in sys.modules:
        return {}
    import torch

    return {
        "torch capability": torch.backends.cpu.get_cpu_capability(),
        "torch threads": torch.get_num_threads(),
        "mkl branch": _mkl_branch(),
    }


def _numba() -> dict:
    if "numba" not in sys.modules:
        return {}
    from numba.core import config

    return {
        "numba cpu": [config.CPU_NAME, config.CPU_FEATURES],
        "numba svml": bool(config.USING_SVML),
        "numba threads": int(config.NUMBA_NUM_THREADS),
    }


def _clarabel() -> dict:
    """The direct solver of the settings every Clarabel solve is built from (Clarabel's own
    settings object; a problem cannot override it, :class:`aisle.solvers.compiled.CompiledConic`)."""
    compiled = sys.modules.get("aisle.solvers.compiled")
    if compiled is None:
        return {}
    return {"clarabel solver": str(compiled.clarabel_settings().direct_solve_method)}


def readback() -> dict:
    """The mode as the loaded libraries report it, and the C library's version.

    Returns
    -------
    dict
        ``"env"``: whether :data:`ENV` holds (True, or the keys that differ); one key per
        library setting (see :data:`_WANT`) for the libraries loaded; ``"glibc"``.
    """
    wrong = sorted(k for k, v in ENV.items() if os.environ.get(k) != v)
    out: dict = {"env": True if not wrong else wrong}
    for part in (_numpy, _blas, _torch, _numba, _clarabel):
        out.update(part())
    try:
        out["glibc"] = os.confstr("CS_GNU_LIBC_VERSION")
    except (ValueError, OSError, AttributeError):
        out["glibc"] = "unknown"
    return out


def differences(state: dict | None = None) -> list[str]:
    """What differs from the mode, one phrase each (empty: in the mode)."""
    state = readback() if state is None else state
    out = []
    if state.get("env") is not True:
        out.append(f"environment differs in {', '.join(state['env'])}")
    for key, want in _WANT.items():
        if key in state and state[key] != want:
            out.append(f"{key} {state[key]!r} (the mode's: {want!r})")
    return out


def describe(state: dict | None = None) -> str:
    """The readback as ``key=value`` pairs on one line."""
    state = readback() if state is None else state
    return ", ".join(f"{k}={v}" for k, v in state.items())


def require(what: str = "a result") -> None:
    """Raise :class:`ModeError` unless this process computes in the mode.

    Parameters
    ----------
    what : str
        What was to be stored (named in the message).
    """
    diffs = differences()
    if diffs:
        off = os.environ.get("AISLE_NUMERIC_MODE") == "off"
        why = "AISLE_NUMERIC_MODE=off is set" if off else "a library loaded before aisle?"
        raise ModeError(
            f"numeric mode {NAME}: refusing to store {what}: {'; '.join(diffs)} ({why}; start the process "
            f"through aisle, or `aisle mode exec -- CMD`)"
        )
