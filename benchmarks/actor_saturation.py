"""How saturated a trained TDQ-DDPG actor is (issue 25): its pre-tanh step outputs over the area.

DDPG's actor ends in a tanh (:class:`aisle.learning.networks.Actor`); where the layer before it
gives a large magnitude the action sits at ±1 and the tanh's gradient 1 - tanh² vanishes, so the
actor's update (through -Q(s, mu(s))) cannot turn it. This reads the actor of one or more
``aisle run --scheme tdq_ddpg`` output directories (their ``checkpoint.pt``) and evaluates it on
an 11 x 11 grid of the area at two normalised altitudes (0: Z_min, 0.5: halfway to Z_max), for
the step's three components (a0, a1, a2: the Cartesian step, docs/model.md, DDPG): the median and
largest |pre-tanh| of each, the share of the 242 states x 3 components with |a| > 0.99, and the
step (tanh, in [-1, 1]) at the corner (0, 0) at Z_min, at the start L0 and, from the run's
``slots.csv``, where its greedy path ends (the state its last slot reaches: where the path stops,
a step that the area's edge or Z_min clips to nothing, or a component near 0).

Writes ``benchmarks/actor_saturation.json`` (one entry per directory, under its name, with the
run's reading and overrides; a directory's name says what its overrides cannot, as for a run of a
scratch change). Run by hand:

    .venv/bin/aisle run --scheme tdq_ddpg --reading free-space --seed 0 --out /tmp/ddpg0
    .venv/bin/python benchmarks/actor_saturation.py /tmp/ddpg0 [more directories]
"""

from __future__ import annotations

import aisle  # noqa: F401  (first: the numeric mode)

# isort: split
import argparse
import json
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pandas as pd
import torch

from aisle.experiments.points import load, reading_of
from aisle.learning.ddpg import GreedyActor
from aisle.learning.env import normalise_position
from aisle.learning.networks import Actor

HERE = Path(__file__).resolve().parent
OUT = HERE / "actor_saturation.json"
PARAMS = HERE.parent / "params.yaml"
STEP = 3  # the step's components come first in the action (then one score per user and IRS)


def load_actor(run_dir: Path) -> Actor:
    """The actor of a run directory's checkpoint, its widths read off the saved weights."""
    path = run_dir / "checkpoint.pt"
    if not path.exists():
        raise SystemExit(f"actor_saturation: no checkpoint.pt in {run_dir}")
    state = torch.load(path, weights_only=False)["agent"]["actor"]
    weights = [k for k in state if k.endswith("weight")]
    obs_dim, act_dim = state[weights[0]].shape[1], state[weights[-1]].shape[0]
    if obs_dim != 3:
        raise SystemExit(f"actor_saturation: {run_dir}: a state of {obs_dim} (the grid is the position's 3)")
    hidden = [state[k].shape[0] for k in weights[:-1]]
    return GreedyActor.from_state(obs_dim, act_dim, hidden, state).actor  # as evaluation loads it


def _pre(actor: Actor, obs: np.ndarray) -> np.ndarray:
    """The actor's pre-tanh step outputs (n, 3) at normalised states (n, 3)."""
    with torch.inference_mode():
        return actor.net(torch.as_tensor(obs, dtype=torch.float32))[:, :STEP].numpy().astype(np.float64)


def saturation(actor: Actor, probes: dict[str, np.ndarray]) -> dict:
    """Pre-tanh statistics of the step over the grid (observations normalised to [0, 1]^3), and
    the step (tanh) at each named probe state."""
    g = np.linspace(0.0, 1.0, 11)
    obs = np.stack(np.meshgrid(g, g, [0.0, 0.5], indexing="ij"), -1).reshape(-1, 3)
    mag = np.abs(_pre(actor, obs))
    out = {
        "states": int(len(obs)),
        "median_abs_pre_tanh": np.median(mag, 0).tolist(),
        "max_abs_pre_tanh": mag.max(0).tolist(),
        "share_saturated": float(np.mean(np.tanh(mag) > 0.99)),
    }
    for name, state in probes.items():
        out[f"step_at_{name}"] = np.tanh(_pre(actor, state[None])[0]).tolist()
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path, help="aisle run output directories (tdq_ddpg)")
    args = parser.parse_args()
    out = json.loads(OUT.read_text()) if OUT.exists() else {}
    for run_dir in args.runs:
        summary = run_dir / "summary.json"
        if not summary.exists():
            raise SystemExit(f"actor_saturation: no summary.json in {run_dir}")
        s = json.loads(summary.read_text())
        # the run's own scenario values (what normalise_position reads) and its reading, by its channel
        sc = SimpleNamespace(**s["params"]["scenario"])
        reading = reading_of({**load(PARAMS), "channel": s["params"]["channel"]})
        end = pd.read_csv(run_dir / "slots.csv")[["x", "y", "z"]].to_numpy()[-1]
        probes = {
            "corner_z_min": np.array([0.0, 0.0, 0.0]),
            "start": normalise_position(sc, np.asarray(sc.start_xyz_m, float)),
            "path_end": normalise_position(sc, end),
        }
        entry = saturation(load_actor(run_dir), probes)
        entry.update(
            reading=reading, total_ee=s["total_ee"], seed=s["seed"], overrides=s["overrides"], path_end_m=end.tolist()
        )
        out[run_dir.name] = entry
        print(run_dir.name, json.dumps(entry))
    OUT.write_text(json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
