"""The speed targets of issue 13, measured on this machine (run by hand, not in CI).

Measures, on the default scenario:

- ``run_slot``: one slot for one association, warm-started, along a greedy trajectory (median ms);
- ``traversal_slot``: a traversal slot (all 8 associations) along the same trajectory (median ms);
- ``expert_6000``: 6000 expert pairs on 2 worker processes, from an empty directory (s);
- ``aisle_100``: AISLE trained 100 episodes on 2000 pairs, then evaluated (s; expert data made first,
  not counted);
- ``planned_200``: the ``planned`` scheme at T = 200, the greedy run included (s);

and, with ``--levers``, the per-slot times with each lever on and off (P3 by the penalty SCA or in
closed form; P2 by Clarabel or by the compiled kernel), and the learner's update time.

Run it in another checkout with ``--label before`` to measure the code before a change on the same
machine in the same hour; the numbers of every label are kept in the output file.

Usage: python benchmarks/bench_targets.py [--label after] [--levers] [--skip expert_6000,aisle_100]
       [--out benchmarks/targets.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

try:  # this checkout's layout, or the one before issue 12
    from aisle.config import load_configs

    def configs(overrides):
        c = load_configs(PARAMS, overrides)
        return c.scenario, c.learning, c.planning

    from aisle.learning.env import UavEnv
    from aisle.slot.run import run_slot
except ImportError:  # pragma: no cover - the older layout
    from aisle.learning.config import LearningConfig

    from aisle.config import Scenario, load_params
    from aisle.learning.env import UavEnv
    from aisle.planning import PlanningConfig
    from aisle.slot import run_slot

    def configs(overrides):
        raw = load_params(PARAMS, overrides)
        sc = Scenario.from_dict(raw)
        return sc, LearningConfig.from_dict(raw, sc), PlanningConfig.from_dict(raw)


from aisle.learning.expert import load_or_generate
from aisle.schemes import run_scheme

HERE = Path(__file__).resolve().parent
PARAMS = Path(os.environ.get("AISLE_PARAMS", HERE.parent / "params.yaml"))


def trajectory(sc, slots=60):
    """A greedy (traversal) trajectory from L0 with warm starts: its records."""
    env = UavEnv(sc, warm_start=True)
    env.reset()
    env.step(env.expert_action())  # loads compiled code before anything is timed
    env.reset()
    env.cache.clear() if hasattr(env, "cache") else None
    times = []
    for _ in range(slots):
        t0 = time.perf_counter()
        env.step(env.expert_action())
        times.append(time.perf_counter() - t0)
    return env.records, times


def slot_times(sc, records, **kw):
    """run_slot for each slot's chosen association, warm-started from the slot before (ms each)."""
    out = []
    pos = [sc.start_xyz] + [r.position for r in records]
    for t in range(1, len(records)):
        r = records[t - 1]
        t0 = time.perf_counter()
        run_slot(sc, pos[t], r.velocity_xy, records[t].assoc, start=(r.order, r.powers_w), **kw)
        out.append(time.perf_counter() - t0)
    return out


def ms(xs):
    return round(1e3 * statistics.median(xs), 3)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--label", default="after")
    ap.add_argument("--levers", action="store_true")
    ap.add_argument("--skip", default="")
    ap.add_argument("--out", default=str(HERE / "targets.json"))
    args = ap.parse_args()
    skip = set(filter(None, args.skip.split(",")))
    res = {}
    sc, lc, pc = configs({})
    recs, trav = trajectory(sc)
    res["traversal_slot_ms"] = ms(trav)
    res["run_slot_ms"] = ms(slot_times(sc, recs))
    res["greedy_60_slots_total_ee"] = float(sum(r.ee for r in recs))
    if args.levers:
        levers = {}
        for p3 in ("penalty_sca", "optimal"):
            for mode in ("compiled", "fast"):
                os.environ["AISLE_SOLVER_MODE"] = mode
                try:
                    s2 = sc.replace(p3_method=p3)
                except Exception:  # pragma: no cover - no such field before
                    continue
                levers[f"run_slot_ms[p3={p3},p2={mode}]"] = ms(slot_times(s2, recs))
        os.environ.pop("AISLE_SOLVER_MODE", None)
        res["levers"] = levers
    with tempfile.TemporaryDirectory() as tmp:
        sc, lc, pc = configs({"learning.expert_dir": tmp, "learning.workers": 2})
        if "expert_6000" not in skip:
            t0 = time.perf_counter()
            load_or_generate(tmp, lc.train_scenario(sc), lc.expert_seed, 6000, 2, warm_start=lc.warm_start)
            res["expert_6000_s"] = round(time.perf_counter() - t0, 2)
        if "aisle_100" not in skip:
            load_or_generate(tmp, lc.train_scenario(sc), lc.expert_seed, 2000, 2, warm_start=lc.warm_start)
            t0 = time.perf_counter()
            r = run_scheme("aisle", sc, lc, 0)
            res["aisle_100_s"] = round(time.perf_counter() - t0, 2)
            res["aisle_100_total_ee"] = r.episode.total_ee
        if "planned_200" not in skip:
            t0 = time.perf_counter()
            r = run_scheme("planned", sc, lc, planning=pc)
            res["planned_200_s"] = round(time.perf_counter() - t0, 2)
            res["planned_200_total_ee"] = r.episode.total_ee
            res["planned_200_solver_failures"] = r.episode.solver_failures
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=HERE, capture_output=True, text=True).stdout
    meta = {
        "machine": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "commit": commit.strip(),
        "date": time.strftime("%Y-%m-%d %H:%M"),
        "load_before": os.getloadavg()[0],
    }
    out = Path(args.out)
    doc = json.loads(out.read_text()) if out.is_file() else {}
    doc[args.label] = {"meta": meta, "results": res}
    out.write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
    print(json.dumps({args.label: doc[args.label]}, indent=1))


if __name__ == "__main__":
    main()
