"""IQ-Learn's loss as the paper prints it against the implemented default (run by hand, not in CI).

The paper's eq. (18) holds an initial-state term, -(1 - gamma) E[V(s0)], and V = logsumexp(Q), i.e.
a temperature alpha = 1; the implementation's default is the official code's ``value_expert`` form
with alpha = 0.01 (docs/model.md, IQ-Learn). This trains AISLE at the default point of each reading
under each variant (seed 0, params.yaml otherwise) and records, per run: the greedy evaluation's
total EE, the upper bound's (the expert's), the share of learning episodes whose total EE lay within
1 % of the expert's, and the episode after which the training settled.

Usage: python benchmarks/iq_loss_variants.py [--readings as-printed,free-space] [--out benchmarks/iq_loss_variants.json]
Writes the JSON and a Markdown table beside it.
"""

from __future__ import annotations

import argparse
import json
import platform
from pathlib import Path

import numpy as np

from aisle.config import load_configs
from aisle.experiments.points import load, reading_overrides
from aisle.learning.log import time_to_converge
from aisle.schemes import run_scheme
from aisle.sources import ROOT

VARIANTS = {
    "value_expert, alpha 0.01 (default)": {"learning.iq.loss": "value_expert", "learning.iq.temperature": 0.01},
    "initial, alpha 1 (eq. 18 as printed)": {"learning.iq.loss": "initial", "learning.iq.temperature": 1.0},
    "initial, alpha 0.01": {"learning.iq.loss": "initial", "learning.iq.temperature": 0.01},
}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--readings", default="as-printed,free-space")
    ap.add_argument("--expert-dir", default=str(ROOT / "results" / "paper" / "expert"))
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "iq_loss_variants.json"))
    args = ap.parse_args()
    raw = load(ROOT / "params.yaml")
    rows = []
    for reading in args.readings.split(","):
        base = {**reading_overrides(raw, reading), "learning.expert_dir": args.expert_dir}
        c = load_configs(ROOT / "params.yaml", base)
        expert_ee = run_scheme("upper_bound", c.scenario, c.learning, 0).episode.total_ee
        for name, ov in VARIANTS.items():
            c = load_configs(ROOT / "params.yaml", {**base, **ov})
            res = run_scheme("aisle", c.scenario, c.learning, 0)
            log = res.trained.log
            learn_from = next((row["episode"] for row in log if row["updates"] > 0), None)
            learned = [row["total_ee"] for row in log if row["updates"] > 0]
            near = float(np.mean(np.abs(np.array(learned) / expert_ee - 1.0) <= 0.01)) if learned else None
            rows.append(
                {
                    "reading": reading,
                    "variant": name,
                    "eval_total_ee": res.episode.total_ee,
                    "upper_bound_total_ee": expert_ee,
                    "learning_episodes": len(learned),
                    "first_learning_episode": learn_from,
                    "share_within_1pct_of_expert": near,
                    "converge_episode": time_to_converge(log)[0],
                }
            )
            print(json.dumps(rows[-1]), flush=True)
    out = Path(args.out)
    out.write_text(json.dumps({"machine": platform.platform(), "runs": rows}, indent=2) + "\n")
    lines = [
        "| reading | variant | greedy eval total EE | upper bound | learning episodes within 1 % of it "
        "| settled after |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        share = "-" if r["share_within_1pct_of_expert"] is None else f"{100 * r['share_within_1pct_of_expert']:.0f} %"
        settled = "never" if r["converge_episode"] is None else f"episode {r['converge_episode']}"
        lines.append(
            f"| {r['reading']} | {r['variant']} | {r['eval_total_ee']:.4g} | {r['upper_bound_total_ee']:.4g} | "
            f"{share} of {r['learning_episodes']} | {settled} |"
        )
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
