"""Wall time of each stage of a profile's figure pipeline, from scratch (run by hand, not in CI).

Clones the repository's committed HEAD into a temporary directory (no results, no DVC cache: every
expert set, training and evaluation is computed) and reproduces the profile's pipeline one stage at
a time, each after the stages whose outputs it reads, timing each ``dvc repro --single-item`` call.
The clone's own package is imported (PYTHONPATH), not the editable install's. The executed
clone is then deleted; nothing is written into the repository but the JSON.

Usage: python benchmarks/bench_pipeline.py [--profile quick|paper] [--out benchmarks/pipeline_<profile>.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent  # the venv's dvc, jupytext, papermill, aisle


def stage_order(repo: Path, dvcfile: str) -> list[str]:
    """Stages of ``dvcfile`` in an order that runs every stage after its dependencies."""
    import yaml

    stages = yaml.safe_load((repo / dvcfile).read_text())["stages"]
    outs = {}
    for name, st in stages.items():
        for o in st.get("outs", []) + st.get("metrics", []) + st.get("plots", []):
            outs[next(iter(o)) if isinstance(o, dict) else o] = name
    order, seen = [], set()

    def visit(name):
        if name in seen:
            return
        seen.add(name)
        for dep in stages[name].get("deps", []):
            for out, producer in outs.items():
                if producer != name and (dep == out or dep.startswith(out.rstrip("/") + "/")):
                    visit(producer)
        order.append(name)

    for name in stages:
        visit(name)
    return order


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--profile", choices=["quick", "paper"], default="quick")
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    dvcfile = "dvc.yaml" if args.profile == "paper" else "quick/dvc.yaml"
    out = Path(args.out) if args.out else ROOT / "benchmarks" / f"pipeline_{args.profile}.json"
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ['PATH']}")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        repo = Path(tmp) / "repo"
        subprocess.run(["git", "clone", "-q", str(ROOT), str(repo)], check=True)
        commit = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=repo, capture_output=True, text=True, check=True
        ).stdout.strip()
        env["PYTHONPATH"] = str(repo)
        where = subprocess.run(
            [sys.executable, "-c", "import aisle; print(aisle.__file__)"],
            cwd=repo / "notebooks",
            env=env,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
        assert Path(where).resolve().is_relative_to(repo.resolve()), f"aisle imported from {where}, not the clone"
        t_all = time.perf_counter()
        for stage in stage_order(repo, dvcfile):
            target = stage if args.profile == "paper" else f"{dvcfile}:{stage}"
            t0 = time.perf_counter()
            subprocess.run(
                [str(BIN / "dvc"), "repro", "--single-item", "--force", target],
                cwd=repo,
                env=env,
                check=True,
                stdout=subprocess.DEVNULL,
            )
            rows.append({"stage": stage, "wall_s": round(time.perf_counter() - t0, 1)})
            print(f"{stage:20s} {rows[-1]['wall_s']:8.1f} s", flush=True)
        total = time.perf_counter() - t_all
    result = {
        "profile": args.profile,
        "commit": commit,
        "total_wall_s": round(total, 1),
        "stages": rows,
        "machine": {"platform": platform.platform(), "python": platform.python_version(), "cpus": os.cpu_count()},
        "date": time.strftime("%Y-%m-%d"),
    }
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"total {total:.1f} s -> {out}")


if __name__ == "__main__":
    main()
