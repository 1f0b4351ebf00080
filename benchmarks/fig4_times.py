"""Fig. 4(f) in seconds: how long each training of the Fig. 4 sweep took on this machine.

The committed Fig. 4(f) counts training episodes (a rerun reproduces them); the wall times are
measurements of the machine, kept beside the run store's files (``*.timing.json``,
:mod:`aisle.files`). This script reads them from a store and writes, per scheme and dataset size
(means over seeds), the episode training settled in, the training time until then, the whole
training time and the number of episodes, as Markdown and JSON.

Usage: python benchmarks/fig4_times.py [--runs results/paper/runs] [--out benchmarks/fig4_times]
"""

from __future__ import annotations

import argparse
import json
import platform
from pathlib import Path

import numpy as np

from aisle.experiments.runner import Store
from aisle.learning.log import time_to_converge


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", default="results/paper/runs")
    ap.add_argument("--out", default="benchmarks/fig4_times")
    args = ap.parse_args(argv)
    store = Store(args.runs)
    index = json.loads((store.root / "index.json").read_text())
    rows: dict[tuple, list] = {}
    for p in index["points"]:
        if p["figure"] != "fig4_dataset_size" or p["train_key"] is None:
            continue
        tr = store.load_trained(p["train_key"])
        episode, converge_s = time_to_converge(tr.log)
        rows.setdefault((p["scheme"], int(p["x"])), []).append((episode, converge_s, tr.train_wall_s, len(tr.log)))
    if not rows or any(r[2] is None for rs in rows.values() for r in rs):
        raise SystemExit(
            f"{args.runs}: no Fig. 4 trainings with their timing files (a store restored from DVC has none)"
        )
    table = []
    for (scheme, pairs), rs in sorted(rows.items()):
        settled = [r for r in rs if r[0] is not None]
        table.append(
            {
                "scheme": scheme,
                "expert_pairs": pairs,
                "seeds": len(rs),
                "settled_seeds": len(settled),
                "converge_episode": float(np.mean([r[0] for r in settled])) if settled else None,
                "converge_s": float(np.mean([r[1] for r in settled])) if settled else None,
                "train_s": float(np.mean([r[2] for r in rs])),
                "episodes": int(max(r[3] for r in rs)),
            }
        )
    machine = f"{platform.processor() or platform.machine()}, {platform.system()} {platform.release()}"
    out = Path(args.out)
    out.with_suffix(".json").write_text(json.dumps({"runs": args.runs, "machine": machine, "rows": table}, indent=2))
    fmt = lambda v, f: "not settled" if v is None else format(v, f)  # noqa: E731
    lines = [
        f"# Fig. 4(f) in seconds ({args.runs}; {machine})",
        "",
        "Means over seeds; settled: the first episode after which every episode stays within 1 % of the",
        "mean of the last five (`aisle.learning.log.time_to_converge`), over the seeds that settled.",
        "Trainings ran two at a time in the pipeline's two worker processes.",
        "",
        "| scheme | expert pairs | settled seeds | settled at episode | settled after (s) | training (s) | episodes |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in table:
        lines.append(
            f"| {r['scheme']} | {r['expert_pairs']} | {r['settled_seeds']}/{r['seeds']} | "
            f"{fmt(r['converge_episode'], '.0f')} | {fmt(r['converge_s'], '.1f')} | "
            f"{r['train_s']:.1f} | {r['episodes']} |"
        )
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print(out.with_suffix(".md"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
