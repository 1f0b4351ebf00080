"""Why TDQ and TPS learn nothing (issue 25 item 1): the task as their DQN sees it, measured.

At the default point (seed 0, the paper's sizes, a reading of params.yaml):

1. **The reward's scale and its spread between actions.** At states along the upper bound's path
   and at random states, the reward of every one of the 384 joint actions (P3 at the move's
   position): its size, the spread across the 48 moves under the best association, across the 8
   associations at the best move.
2. **What long-run values are at stake**: the total EE of hover, of `circle`-like plans in the move
   set (fly to a user with the move nearest its heading, then circle), against the upper bound.
3. **The learning itself**: a TDQ training with the greedy total EE every 10 episodes, the
   Q-values at the start state (their mean, the spread across actions, the max-over-actions bias:
   max_a Q - mean_a Q), the TD errors' size, the share of expert transitions in the replay.

Writes ``benchmarks/diagnose_dqn.json``; run by hand (a training takes about a minute).

    .venv/bin/python benchmarks/diagnose_dqn.py [--reading free-space] [--set learning.dqn.loss=mse ...] [--label NAME]
"""

from __future__ import annotations

import aisle  # noqa: F401  (first: the numeric mode)

# isort: split
import argparse
import json
import statistics
import time
from pathlib import Path

import numpy as np
import torch

from aisle.config import load_configs, parse_override
from aisle.experiments.points import load, reading_overrides
from aisle.learning.env import HEADINGS
from aisle.learning.loop import greedy_episode, train
from aisle.schemes import SCHEMES, _prepare, evaluate_scheme, make_env

HERE = Path(__file__).resolve().parent
PARAMS = HERE.parent / "params.yaml"


def _configs(reading: str, sets: list[str]):
    overrides = {**reading_overrides(load(PARAMS), reading), **dict(parse_override(s) for s in sets)}
    return load_configs(PARAMS, overrides)


def reward_spread(env, states: np.ndarray) -> dict:
    """Every joint action's reward at each state (P3 at the move's target)."""
    n_assoc, n_moves = len(env.assocs), env.n_moves
    rows = []
    for pos in states:
        env.set_state(pos, None, 0)
        r = np.array([env.reward_of(env.slot_record(a)) for a in range(n_assoc * n_moves)]).reshape(n_assoc, n_moves)
        best_assoc = int(np.argmax(r.max(axis=1)))
        rows.append(
            {
                "max": float(r.max()),
                "moves_spread": float(r[best_assoc].max() - r[best_assoc].min()),
                "moves_std": float(r[best_assoc].std()),
                "assoc_spread": float(
                    r[:, int(np.argmax(r[best_assoc]))].max() - r[:, int(np.argmax(r[best_assoc]))].min()
                ),
            }
        )
    return {k: statistics.median(row[k] for row in rows) for k in rows[0]}


def move_plan(env, user: int, slots: int) -> float:
    """Total EE of flying at the user with the move nearest its heading (level, power-minimising
    speed, then descend when above it) and then turning 45 degrees a slot, the association each
    slot the best one at the move's target (a `circle`-like plan in the move set)."""
    sc = env.scenario
    env.reset()
    total = 0.0
    heading = None
    for _ in range(slots):
        rel = sc.users_xyz[user, :2] - env.uav[:2]
        near = np.hypot(*rel) < 20.0
        if heading is None or not near:
            ang = np.arctan2(rel[1], rel[0]) % (2 * np.pi)
            heading = int(np.argmin(np.abs((HEADINGS - ang + np.pi) % (2 * np.pi) - np.pi)))
        else:
            heading = (heading + 1) % 8
        descend = 2 if env.uav[2] > sc.z_min_m + 1e-9 else 1
        move = heading * 6 + 0 * 3 + descend  # heading-major, speed (power-minimising), climb/level/descend
        recs = [env.slot_record(a * env.n_moves + move) for a in range(len(env.assocs))]
        a = int(np.argmax([r.ee for r in recs]))
        _, _, _, _, info = env.step(a * env.n_moves + move)
        total += info["record"].ee
    return total


def q_stats(agent, obs: np.ndarray) -> dict:
    q = agent.q_values(obs)
    return {"mean": float(q.mean()), "spread": float(q.max() - q.min()), "max_minus_mean": float(q.max() - q.mean())}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reading", default="free-space")
    parser.add_argument("--scheme", default="tdq")
    parser.add_argument("--set", dest="sets", action="append", default=[])
    parser.add_argument("--label", default=None)
    parser.add_argument("--skip-task", action="store_true", help="only the training part")
    args = parser.parse_args()
    c = _configs(args.reading, args.sets)
    sc, lc = c.scenario, c.learning
    out: dict = {"reading": args.reading, "scheme": args.scheme, "sets": args.sets}
    t0 = time.perf_counter()
    if not args.skip_task:
        env = make_env(SCHEMES["tdq"], sc, lc)
        ub, _, _ = evaluate_scheme("upper_bound", sc, lc, 0)
        rng = np.random.default_rng(0)
        lo, hi = np.array([0, 0, sc.z_min_m]), np.array([*sc.area_m, sc.z_max_m])
        along = ub.positions[1::20]
        rand = rng.uniform(lo, hi, (10, 3))
        out["reward_along_upper_bound"] = reward_spread(env, along)
        out["reward_at_random_states"] = reward_spread(env, rand)
        hover, _, _ = evaluate_scheme("hover", sc, lc, 0)
        out["totals"] = {
            "upper_bound": float(ub.total_ee),
            "hover": float(hover.total_ee),
            **{
                f"move_plan_user{u}": move_plan(make_env(SCHEMES["tdq"], sc, lc), u, sc.slots)
                for u in range(sc.n_users)
            },
        }
        print(json.dumps(out, indent=1), flush=True)
    # the learning
    prep = _prepare(args.scheme, sc, lc, 0)
    agent, tenv = prep.agent, prep.env
    n_expert = len(agent.replay)
    s0 = tenv.reset()[0]
    eval_env = make_env(SCHEMES[args.scheme], sc, lc)
    curve = []

    def on_episode(ep: int, row: dict) -> None:
        if (ep + 1) % 10 and ep != 0:
            return
        batch = agent.replay.sample(np.random.default_rng(ep), 256)
        with torch.no_grad():
            q_sa = agent.q(batch["obs"]).gather(1, batch["action"][:, None]).squeeze(1)
            q_next = agent.target(batch["next_obs"]).max(dim=1).values
            disc = batch["discount"] if "discount" in batch else lc.gamma
            td = batch["reward"] + disc * (1 - batch["done"]) * q_next - q_sa
        curve.append(
            {
                "episode": ep + 1,
                "train_total_ee": row["total_ee"],
                "greedy_total_ee": greedy_episode(eval_env, agent),
                "q_at_start": q_stats(agent, s0),
                "td_abs_median": float(td.abs().median()),
                "expert_share": n_expert / len(agent.replay),
                "epsilon": agent.epsilon,
                "greedy_end": eval_env.uav.round(1).tolist(),
            }
        )
        print(json.dumps(curve[-1]), flush=True)

    train(tenv, agent, lc.episodes, prep.rng, on_episode=on_episode)
    out["learning"] = curve
    out["wall_s"] = round(time.perf_counter() - t0, 1)
    path = HERE / "diagnose_dqn.json"
    doc = json.loads(path.read_text()) if path.is_file() else {}
    doc[args.label or f"{args.scheme}-{args.reading}-{'-'.join(args.sets) or 'default'}"] = out
    path.write_text(json.dumps(doc, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
