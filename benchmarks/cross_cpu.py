"""The golden workloads (tests/golden.py) on other CPUs: this machine's, and CPUs emulated by
qemu-user (``apt-get install qemu-user``), in the numeric mode and outside it (AISLE_NUMERIC_MODE=off).

Writes ``benchmarks/cross_cpu.json``: for each run, the CPU, the mode's readback and which
workloads' hashes differ from ``tests/golden.json``. qemu-user 7.2's TCG emulates AVX2 but not
AVX-512, so the emulated CPUs are the AVX2 kinds (AMD EPYC Rome, Intel Haswell and Skylake-Server
without AVX-512); this machine supplies its own kind.

With ``--schemes CPU``, it also runs every scheme at the quick profile's default point under each
reading on that emulated CPU (``python -m aisle.cli run``, expert data made there too, one worker so
that no process escapes the emulation) and compares every slot's EE with the committed quick
trajectories table (``figures/quick/<reading>/trajectories.csv``, every scheme's default-point
episode): ``benchmarks/cross_cpu_schemes.json``.

    .venv/bin/python benchmarks/cross_cpu.py [--cpus EPYC-Rome,Haswell,Skylake-Server] [--off] [--schemes EPYC-Rome]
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


#: The quick profile's sizes (params.yaml experiments.profiles.quick), on the command line.
QUICK = [
    "scenario.slots=40",
    "learning.expert_pairs=160",
    "learning.episodes=6",
    "learning.iq.learn_start=40",
    "planning.explore_iter=4",
    "planning.rounds=3",
    "learning.workers=1",
]
SCHEMES = ("aisle", "upper_bound", "fsd", "tdq", "tdq_ddpg", "tps", "random", "hover", "circle", "planned")


def schemes(cpu: str, tmp: Path) -> list[dict]:
    """Every scheme at the quick default point (seed 0) under each reading on an emulated CPU: its
    slot EEs against the committed quick trajectories table, bit for bit."""
    import csv

    out = []
    for reading in ("as-printed", "free-space"):
        with open(ROOT / "figures" / "quick" / reading / "trajectories.csv") as f:
            committed: dict = {}
            for row in csv.DictReader(f):
                committed.setdefault(row["scheme"], []).append(float(row["ee"]))
        for scheme in SCHEMES:
            run_dir = tmp / reading / scheme
            cmd = ["qemu-x86_64", "-cpu", cpu, sys.executable, "-m", "aisle.cli", "run", "--scheme", scheme]
            cmd += [
                "--reading",
                reading,
                "--seed",
                "0",
                "--quiet",
                "--out",
                str(run_dir),
                "--expert-dir",
                str(tmp / "expert"),
            ]
            for item in QUICK:
                cmd += ["--set", item]
            proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
            if proc.returncode != 0:
                out.append({"reading": reading, "scheme": scheme, "error": proc.stderr.strip().splitlines()[-1:]})
                continue
            with open(run_dir / "slots.csv") as f:
                ee = [float(row["ee"]) for row in csv.DictReader(f)]
            total = json.loads((run_dir / "summary.json").read_text())["total_ee"]
            same = ee == committed.get(scheme)
            out.append({"reading": reading, "scheme": scheme, "total_ee": total, "every_slot_ee_as_committed": same})
            print(json.dumps(out[-1]), flush=True)
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cpus", default="EPYC-Rome,Haswell,Skylake-Server", help="qemu CPU models (comma-separated)")
    parser.add_argument("--off", action="store_true", help="also run each outside the mode")
    parser.add_argument("--schemes", default=None, metavar="CPU", help="every scheme at the quick default point on CPU")
    args = parser.parse_args()
    if shutil.which("qemu-x86_64") is None:
        print("cross_cpu: qemu-x86_64 not found (apt-get install qemu-user)", file=sys.stderr)
        return 2
    if args.schemes:
        import tempfile

        with tempfile.TemporaryDirectory() as tmp:
            rows = schemes(args.schemes, Path(tmp))
        same = sum(bool(r.get("every_slot_ee_as_committed")) for r in rows)
        doc = {"cpu": args.schemes, "same_to_the_last_digit": f"{same} of {len(rows)}", "runs": rows}
        (ROOT / "benchmarks" / "cross_cpu_schemes.json").write_text(json.dumps(doc, indent=1) + "\n")
        print(doc["same_to_the_last_digit"])
        return 0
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
