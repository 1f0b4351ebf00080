"""Decisions under perturbed gains (issue 24 item 3; docs/model.md, decisions): every solver-driven
scheme at the quick profile's points, with every gain moved by about eps (relative, each by its own
amount: tests/test_decide.py's ``perturbed``), against the unperturbed episode: do the
associations, decoding orders and rejected-step counts stay?

Writes ``benchmarks/perturbation.json``: for each eps, the points that flipped and how.

    .venv/bin/python benchmarks/study_perturbation.py [--eps 1e-13,1e-12,1e-11]
"""

from __future__ import annotations

import aisle  # noqa: F401  (first: the numeric mode)

# isort: split
import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.test_decide import _episode, perturbed  # noqa: E402

#: The points: every quick sweep's values, three layouts, both quick starts, 80 slots, the qos
#: floors (the paper's largest too), under each reading.
POINTS = [
    {},
    {"scenario.rows": 50, "scenario.cols": 50},
    {"scenario.p_max_dbm": 30},
    {"scenario.start_xyz_m": [500, 500, 100]},
    {"scenario.users_seed": 1},
    {"scenario.users_seed": 2},
    {"scenario.slots": 80},
    {"noma.min_rate_bps_hz": 0.01},
    {"noma.min_rate_bps_hz": 0.02},
]
SCHEMES = ("upper_bound", "planned", "random", "hover")
READINGS = {"as-printed": 1e-5, "free-space": 1e-4}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--eps", default="1e-13,1e-12,1e-11")
    args = parser.parse_args()
    sizes = [float(e) for e in args.eps.split(",")]
    t0 = time.perf_counter()
    out = {"points": 0, "by_eps": {}}
    base = {}
    for eps in sizes:
        flips = []
        n = 0
        for reading, beta in READINGS.items():
            for point in POINTS:
                for scheme in SCHEMES:
                    if scheme == "planned" and "noma.min_rate_bps_hz" in point:
                        continue  # planned takes no rate floor
                    key = (reading, scheme, json.dumps(point, sort_keys=True))
                    if key not in base:
                        base[key] = _episode(scheme, beta, point)
                    a, b = base[key], _episode(scheme, beta, perturbed(beta, point, eps))
                    n += 1
                    assoc = np.nonzero((a.assoc != b.assoc).any(1))[0].tolist()
                    order = np.nonzero((a.order != b.order).any(1))[0].tolist()
                    flipped = bool(assoc or order or a.solver_failures != b.solver_failures)
                    if flipped:
                        flips.append(
                            {
                                "reading": reading,
                                "scheme": scheme,
                                "point": point,
                                "assoc_slots": assoc[:10],
                                "order_slots": order[:10],
                                "failures": [a.solver_failures, b.solver_failures],
                            }
                        )
                    print(f"eps {eps:g} {reading} {scheme} {point}: {'FLIP' if flipped else 'ok'}", flush=True)
        out["points"] = n
        out["by_eps"][f"{eps:g}"] = {"flipped": len(flips), "flips": flips}
    out["wall_s"] = round(time.perf_counter() - t0, 1)
    (ROOT / "benchmarks" / "perturbation.json").write_text(json.dumps(out, indent=1) + "\n")
    print({e: v["flipped"] for e, v in out["by_eps"].items()}, "of", out["points"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
