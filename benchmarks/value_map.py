"""What TDQ's and TPS's trained networks believe about the area (issue 25): the learned state value
against the reward the area offers, at the default point.

For each training seed of TDQ and TPS at the default point of a run store (the figures' 100²
elements, ``default_seeds``), the saved Q-network's state value V(s) = max_a Q(s, a) on a grid of
the area at Z_min (the altitude every scheme settles at; 51 x 51 points, 10 m apart): its range,
where its maximum lies (and whether that is on the area's edge), and whether it has a maximum
inside the area (a point no higher than its 8 neighbours... strictly: the highest of them).

Against it, the reward the area offers: at an 11 x 11 grid (50 m apart) at Z_min, the best one-slot
reward r*(s) (the joint action's reward, reward_scale x slot EE, P3 at the move's target) over the
8 associations and the 8 level headings at the power-minimising speed, and r*/(1 - gamma), the
value of staying there at that reward forever (what V approximates where the UAV should stay).
Reported: where r* is highest, its range, and the rank correlation (Spearman) of V with r* over
the 121 points of each network. And for every seed of TDQ, TDQ-DDPG and TPS there, how its greedy
path ends (:func:`path_end`): how far from every user and IRS, whether in a loop, at the edge.

Reads a run store (``results/paper/runs``: the paper profile's); writes
``benchmarks/value_map.json`` (under ``--label``, default the reading). Run by hand:

    .venv/bin/python benchmarks/value_map.py [--runs results/paper/runs] [--reading free-space] [--label NAME]
"""

from __future__ import annotations

import aisle  # noqa: F401  (first: the numeric mode)

# isort: split
import argparse
import json
from pathlib import Path

import numpy as np
import torch

from aisle.config import load_configs
from aisle.experiments.figures import load_index, nearest_site_m
from aisle.experiments.points import load, reading_overrides
from aisle.learning.env import normalise_position
from aisle.learning.networks import QNetwork
from aisle.schemes import SCHEMES, make_env

HERE = Path(__file__).resolve().parent
PARAMS = HERE.parent / "params.yaml"
OUT = HERE / "value_map.json"
SCHEMES_MAPPED = ("tdq", "tps")
SCHEMES_PATHS = ("tdq", "tdq_ddpg", "tps")


def path_end(xyz: np.ndarray, sc) -> dict:
    """How a greedy episode's path (T, 3) ends: its horizontal distance to the nearest user or IRS,
    the smallest period k <= 8 with which its last 60 slots (but the final 10) repeat (within
    1e-6 m; None: no such loop), and whether it ends within 1 m of the area's edge."""
    period = next(
        (k for k in range(1, 9) if np.allclose(xyz[-60:-10], xyz[-60 - k : -10 - k], rtol=0.0, atol=1e-6)), None
    )
    area = np.asarray(sc.area_m, float)
    return {
        "end_to_nearest_site_m": nearest_site_m(sc, xyz[-1]),
        "end_xy_m": xyz[-1, :2].tolist(),
        "loop_period": period,
        "ends_at_edge": bool(np.min(np.concatenate([xyz[-1, :2], area - xyz[-1, :2]])) < 1.0),
    }


def load_q(path: Path) -> QNetwork:
    """A saved Q-network (its widths read from the state dict)."""
    sd = torch.load(path, weights_only=True)
    weights = [sd[k] for k in sorted(sd, key=lambda k: int(k.split(".")[1])) if k.endswith("weight")]
    hidden = [w.shape[0] for w in weights[:-1]]
    net = QNetwork(weights[0].shape[1], weights[-1].shape[0], hidden, torch.Generator().manual_seed(0))
    net.load_state_dict(sd)
    return net


def reward_map(env, xy: np.ndarray, z: float) -> np.ndarray:
    """r*(s) at each (x, y): the best reward over the associations and the 8 level headings at the
    power-minimising speed (move indices heading * 6 + 1)."""
    moves = [h * 6 + 1 for h in range(8)]  # heading-major, then speed (slow first), then climb/level/descend
    out = np.empty(len(xy))
    for i, (x, y) in enumerate(xy):
        env.set_state(np.array([x, y, z]), None, 0)
        out[i] = max(env.reward_of(env.slot_record(a * env.n_moves + m)) for a in range(len(env.assocs)) for m in moves)
    return out


def spearman(a: np.ndarray, b: np.ndarray) -> float:
    ra, rb = np.argsort(np.argsort(a)), np.argsort(np.argsort(b))
    return float(np.corrcoef(ra, rb)[0, 1])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", default="results/paper/runs")
    parser.add_argument("--reading", default="free-space")
    parser.add_argument("--label", default=None)
    args = parser.parse_args()
    runs = Path(args.runs)
    df = load_index(runs, args.reading)
    rows = df[(df.figure == "fig5_6_elements") & df.scheme.isin(SCHEMES_PATHS)]
    rows = rows[rows.x.astype(float) == 100.0].sort_values(["scheme", "seed"])
    if rows.empty:
        raise SystemExit(f"value_map: no TDQ or TPS runs at 100² elements in {runs} ({args.reading})")
    c = load_configs(PARAMS, reading_overrides(load(PARAMS), args.reading))
    sc, lc = c.scenario, c.learning
    z = sc.z_min_m
    fine = np.linspace(0.0, sc.area_m[0], 51), np.linspace(0.0, sc.area_m[1], 51)
    coarse = np.linspace(0.0, sc.area_m[0], 11), np.linspace(0.0, sc.area_m[1], 11)
    fx, fy = np.meshgrid(*fine, indexing="ij")
    cx, cy = np.meshgrid(*coarse, indexing="ij")
    cxy = np.stack([cx.ravel(), cy.ravel()], 1)
    env = make_env(SCHEMES["tdq"], sc, lc)
    r_star = reward_map(env, cxy, z)
    best = cxy[int(np.argmax(r_star))]
    out: dict = {
        "reading": args.reading,
        "runs": "/".join(runs.resolve().parts[-3:]),  # the store, as the profile names it (no machine path)
        "z_m": z,
        "reward_star": {
            "min": float(r_star.min()),
            "max": float(r_star.max()),
            "argmax_xy_m": best.tolist(),
        },
        "users_xy_m": sc.users_xyz[:, :2].tolist(),
        "networks": [],
        "paths": [],
    }

    def obs_of(x, y):
        return torch.tensor(normalise_position(sc, np.stack([x, y, np.full_like(x, z)], -1)), dtype=torch.float32)

    for r in rows.itertuples():
        t = np.loadtxt(runs / "eval" / r.eval_key / "slots.csv", delimiter=",", skiprows=1, usecols=(1, 2, 3))
        out["paths"].append({"scheme": r.scheme, "seed": int(r.seed), "total_ee": float(r.total_ee), **path_end(t, sc)})
    for r in rows[rows.scheme.isin(SCHEMES_MAPPED)].itertuples():
        net = load_q(runs / "train" / r.train_key / "q.pt")
        with torch.no_grad():
            v_fine = net(obs_of(fx.ravel(), fy.ravel())).max(1).values.numpy().reshape(fx.shape)
            v_coarse = net(obs_of(cxy[:, 0], cxy[:, 1])).max(1).values.numpy()
        i, j = np.unravel_index(int(np.argmax(v_fine)), v_fine.shape)
        interior = [
            (float(fine[0][a]), float(fine[1][b]))
            for a in range(1, 50)
            for b in range(1, 50)
            if v_fine[a, b] == v_fine[a - 1 : a + 2, b - 1 : b + 2].max()
        ]
        gamma = float(
            json.loads((runs / "eval" / r.eval_key / "summary.json").read_text())["params"]["learning"]["gamma"]
        )
        out["networks"].append(
            {
                "scheme": r.scheme,
                "seed": int(r.seed),
                "gamma": gamma,
                "stay_value_range": [float(r_star.min() / (1 - gamma)), float(r_star.max() / (1 - gamma))],
                "total_ee": float(r.total_ee),
                "v_min": float(v_fine.min()),
                "v_max": float(v_fine.max()),
                "v_argmax_xy_m": [float(fine[0][i]), float(fine[1][j])],
                "v_argmax_on_edge": bool(i in (0, 50) or j in (0, 50)),
                "v_interior_maxima_xy_m": interior,
                "spearman_v_reward_star": spearman(v_coarse, r_star),
            }
        )
    data = json.loads(OUT.read_text()) if OUT.exists() else {}
    data[args.label or args.reading] = out
    OUT.write_text(json.dumps(data, indent=1) + "\n")
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
