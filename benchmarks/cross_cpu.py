"""The golden workloads (tests/golden.py) on other CPUs: this machine's, and CPUs emulated by
qemu-user (``apt-get install qemu-user``), in the numeric mode and outside it (AISLE_NUMERIC_MODE=off).

Writes ``benchmarks/cross_cpu.json``: for each run, the CPU, the mode's readback and which
workloads' hashes differ from ``tests/golden.json``. qemu-user 7.2's TCG emulates AVX2 but not
AVX-512, so the emulated CPUs are the AVX2 kinds (AMD EPYC Rome, Intel Haswell and Skylake-Server
without AVX-512); this machine supplies its own kind.

    .venv/bin/python benchmarks/cross_cpu.py [--cpus EPYC-Rome,Haswell,Skylake-Server] [--off]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "cross_cpu.json"


def run(cpu: str | None, off: bool) -> dict:
    env = {
        k: v
        for k, v in os.environ.items()
        if not k.startswith(("AISLE_", "MKL_", "OMP_", "OPENBLAS_", "NPY_", "ATEN_", "NUMBA_", "ONEDNN_"))
    }
    if off:
        env["AISLE_NUMERIC_MODE"] = "off"
    cmd = [sys.executable, "-m", "tests.golden", "--json"]
    if cpu is not None:
        cmd = ["qemu-x86_64", "-cpu", cpu, *cmd]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        return {"cpu": cpu or "native", "mode": "off" if off else "on", "error": proc.stderr.strip().splitlines()[-1:]}
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    warnings = sorted(
        {line.split("RuntimeWarning: ")[1][:160] for line in proc.stderr.splitlines() if "RuntimeWarning" in line}
    )
    return {
        "cpu": cpu or f"native: {res['cpu']}",
        "mode": "off" if off else "on",
        "moved": res["moved"],
        "readback": res["readback"],
        "warnings": warnings,
        "wall_s": round(wall, 1),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cpus", default="EPYC-Rome,Haswell,Skylake-Server", help="qemu CPU models (comma-separated)")
    parser.add_argument("--off", action="store_true", help="also run each outside the mode")
    args = parser.parse_args()
    if shutil.which("qemu-x86_64") is None:
        print("cross_cpu: qemu-x86_64 not found (apt-get install qemu-user)", file=sys.stderr)
        return 2
    golden = json.loads((ROOT / "tests" / "golden.json").read_text())
    runs = []
    for cpu in [None, *[c for c in args.cpus.split(",") if c]]:
        for off in (False, True) if args.off else (False,):
            r = run(cpu, off)
            print(json.dumps(r), flush=True)
            runs.append(r)
    OUT.write_text(
        json.dumps({"golden_recorded_on": golden["recorded_on"], "mode": golden["mode"], "runs": runs}, indent=2) + "\n"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
