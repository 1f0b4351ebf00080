"""Golden hashes: small deterministic workloads of every numeric path, hashed to the last bit.

Each workload below runs one piece of the project's numbers (a few updates of each agent, a
traversal slot under each reading, an expert episode, a planner position step by each solver
path, a batch of P3 solves) from fixed seeds and returns its arrays; :func:`digest` hashes their
bytes. ``tests/golden.json`` holds the hashes the numeric mode (:mod:`aisle.numeric`) gives, with
the machine and mode they were recorded on; ``tests/test_golden.py`` recomputes them, so a CPU whose
code paths the mode does not pin fails CI with the name of the workload that moved.

Recompute the file after an intended change of the numbers (it prints which workloads moved)::

    .venv/bin/python -m tests.golden --write
"""

from __future__ import annotations

import aisle  # noqa: F401  (first: the numeric mode)

# isort: split
import argparse
import hashlib
import json
import platform
import sys
from pathlib import Path

import numpy as np
import torch

from aisle.config import load_configs
from aisle.numeric import NAME, readback

GOLDEN = Path(__file__).with_name("golden.json")
PARAMS = Path(__file__).resolve().parents[1] / "params.yaml"
#: The readings' path gains (params.yaml experiments.readings).
READINGS = {"as-printed": 1e-5, "free-space": 1e-4}


def digest(arrays: dict) -> str:
    """sha256 of every array's name, dtype, shape and bytes, in name order."""
    h = hashlib.sha256()
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(f"{name}|{a.dtype.str}|{a.shape}|".encode() + a.tobytes())
    return h.hexdigest()


def _configs(beta: float = 1e-4, **overrides):
    return load_configs(PARAMS, {"channel.beta": beta, **overrides})


def _transitions(rng: np.random.Generator, n: int, obs_dim: int, n_actions: int) -> dict:
    return {
        "obs": rng.uniform(-1, 1, (n, obs_dim)).astype(np.float32),
        "action": rng.integers(n_actions, size=n).astype(np.int64),
        "reward": rng.uniform(0, 1, n).astype(np.float32),
        "next_obs": rng.uniform(-1, 1, (n, obs_dim)).astype(np.float32),
        "done": np.zeros(n, np.float32),
    }


def _agent_state(agent) -> dict:
    out = {f"q.{k}": v.detach().numpy() for k, v in agent.q.state_dict().items()}
    out.update({f"m{i}": m.numpy() for i, m in enumerate(agent.opt.m)})
    out.update({f"v{i}": v.numpy() for i, v in enumerate(agent.opt.v)})
    return out


def iq_update() -> dict:
    """IQ-Learn (the project's settings, 64-64 ELU): three updates on a seeded expert and online set."""
    from aisle.learning.agents import IQLearn

    lc = _configs().learning
    rng = np.random.default_rng(0)
    agent = IQLearn(
        3, 8, _transitions(rng, 64, 3, 8), 0.99, 32, (64, 64), lc.iq, 64, 0, torch.Generator().manual_seed(0)
    )
    online = _transitions(rng, 40, 3, 8)
    for k in range(40):
        agent.observe(*(online[f][k] for f in ("obs", "action", "reward", "next_obs", "done")))
    losses = [agent.update(rng)["loss"] for _ in range(3)]
    return {**_agent_state(agent), "loss": np.array(losses)}


def _dqn(double: bool) -> dict:
    from aisle.learning.agents import DQN

    lc = _configs().learning
    rng = np.random.default_rng(1)
    agent = DQN(
        3,
        8,
        _transitions(rng, 64, 3, 8),
        0.99,
        32,
        (64, 64),
        lc.dqn,
        200,
        double,
        100,
        torch.Generator().manual_seed(1),
    )
    losses = [agent.update(rng)["loss"] for _ in range(3)]
    return {**_agent_state(agent), "loss": np.array(losses)}


def dqn_update() -> dict:
    """DQN (TDQ's core): three TD updates on a seeded replay."""
    return _dqn(False)


def ddqn_update() -> dict:
    """Double DQN (TPS's core): three TD updates on a seeded replay."""
    return _dqn(True)


def ddpg_update() -> dict:
    """DDPG (TDQ-DDPG's core, the project's settings): four updates (critic every time, actor every
    policy_frequency-th) on a seeded replay of continuous actions, then an exploring action."""
    from aisle.learning.ddpg import DDPG

    lc = _configs().learning
    rng = np.random.default_rng(4)
    n, obs_dim, act_dim = 64, 5, 9
    seed = _transitions(rng, n, obs_dim, 2) | {"action": rng.uniform(-1, 1, (n, act_dim)).astype(np.float32)}
    agent = DDPG(obs_dim, act_dim, seed, 0.99, 32, lc.ddpg, 200, torch.Generator().manual_seed(4))
    losses = [agent.update(rng)["loss"] for _ in range(4)]
    nets = {"actor": agent.actor, "critic": agent.critic, "actor_target": agent.actor_target}
    out = {f"{name}.{k}": v.detach().numpy() for name, net in nets.items() for k, v in net.state_dict().items()}
    return out | {"loss": np.array(losses), "act": agent.act(seed["obs"][0], rng)}


def lockstep_update() -> dict:
    """Three IQ-Learn agents updated in lock step (one stacked update for all)."""
    from aisle.learning.agents import IQLearn, update_agents

    lc = _configs().learning
    agents, rngs = [], []
    for seed in range(3):
        rng = np.random.default_rng(10 + seed)
        a = IQLearn(
            3, 8, _transitions(rng, 48, 3, 8), 0.99, 32, (64, 64), lc.iq, 48, 0, torch.Generator().manual_seed(seed)
        )
        online = _transitions(rng, 30, 3, 8)
        for k in range(30):
            a.observe(*(online[f][k] for f in ("obs", "action", "reward", "next_obs", "done")))
        agents.append(a)
        rngs.append(rng)
    for _ in range(2):
        update_agents(agents, rngs)
    return {f"{i}.{k}": v for i, a in enumerate(agents) for k, v in _agent_state(a).items()}


def _traversal(beta: float) -> dict:
    from aisle.slot.traversal import traverse

    sc = _configs(beta).scenario
    tr = traverse(sc, sc.start_xyz, None)
    recs = tr.records
    return {
        "best": np.array([tr.best]),
        "ee": np.array([r.ee for r in recs]),
        "position": np.array([r.position for r in recs]),
        "powers": np.array([r.powers_w for r in recs]),
        "order": np.array([r.order for r in recs]),
        "rejected": np.array([r.rejected for r in recs]),
    }


def traversal_slot_as_printed() -> dict:
    """Every association's slot (P2 by its kernel, P3 in closed form) from L0, as printed."""
    return _traversal(READINGS["as-printed"])


def traversal_slot_free_space() -> dict:
    """Every association's slot from L0, free-space."""
    return _traversal(READINGS["free-space"])


def traversal_slot_floor() -> dict:
    """Every association's slot from L0 with a rate floor (P3 by the penalty SCA, Clarabel)."""
    from aisle.slot.traversal import traverse

    sc = _configs(1e-4, **{"noma.min_rate_bps_hz": 0.01}).scenario
    tr = traverse(sc, sc.start_xyz, None)
    return {
        "best": np.array([tr.best]),
        "ee": np.array([r.ee for r in tr.records]),
        "powers": np.array([r.powers_w for r in tr.records]),
    }


def expert_episode() -> dict:
    """One expert (traversal) episode of 6 slots, warm-started, from its seeded start."""
    from aisle.learning.expert import expert_episode as episode

    sc = _configs(1e-4, **{"scenario.slots": 6}).scenario
    data = episode(sc, 0, 0, warm_start=True)
    return {a: getattr(data, a) for a in ("pos", "action", "next_pos", "reward_ee", "sum_rate")}


def _planner(mode: str) -> dict:
    from aisle.planning.planner import circle_start, initial_allocation, position_step
    from aisle.solvers.compiled import SolveStats

    sc = _configs(1e-5, **{"scenario.slots": 8}).scenario
    stats = SolveStats()
    plan = initial_allocation(sc, circle_start(sc, 0, 32.0), stats, mode)
    plan = position_step(sc, plan, stats, 3, 1e-5, solver_mode=mode)
    return {
        "positions": plan.positions,
        "powers": plan.powers_w,
        "order": plan.order,
        "history": np.array(plan.history),
        "rejected": np.array([stats.rejected]),
    }


def planner_step_kernel() -> dict:
    """The planner's whole-trajectory position step (8 slots) by its compiled chain kernel."""
    return _planner("fast")


def planner_step_clarabel() -> dict:
    """The same step as one chained Clarabel problem (QDLDL on the planner's largest problem)."""
    return _planner("compiled")


def p3_batch() -> dict:
    """P3 on 12 seeded gain vectors by every method, without and with a rate floor."""
    from aisle.slot.power import solve_p3

    sc = _configs().scenario
    rng = np.random.default_rng(3)
    out = {}
    for k in range(12):
        gains = 10.0 ** rng.uniform(-13, -10, sc.n_users)
        for method in ("optimal", "penalty_sca", "fixed_order", "exact"):
            for floor in (0.0, 0.01):
                r = solve_p3(sc, gains, method, min_rate=floor)
                out[f"{k}.{method}.{floor}.powers"] = r.powers_w
                out[f"{k}.{method}.{floor}.order"] = r.order
    return out


WORKLOADS = {
    f.__name__: f
    for f in (
        iq_update,
        dqn_update,
        ddqn_update,
        ddpg_update,
        lockstep_update,
        traversal_slot_as_printed,
        traversal_slot_free_space,
        traversal_slot_floor,
        expert_episode,
        planner_step_kernel,
        planner_step_clarabel,
        p3_batch,
    )
}


def compute(name: str) -> str:
    """The hash of workload ``name``, computed here."""
    return digest(WORKLOADS[name]())


def cpu_name() -> str:
    """The CPU's model name (/proc/cpuinfo) and whether it has AVX-512."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return platform.machine()
    model = next((line.split(":", 1)[1].strip() for line in text.splitlines() if line.startswith("model name")), "?")
    return f"{model} ({'with' if ' avx512f' in text else 'without'} AVX-512)"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tests.golden", description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help=f"write {GOLDEN.name} (else only compare)")
    parser.add_argument("--json", action="store_true", help="print the hashes, the CPU and the mode's readback as JSON")
    args = parser.parse_args(argv)
    old = json.loads(GOLDEN.read_text())["hashes"] if GOLDEN.is_file() else {}
    new = {name: compute(name) for name in WORKLOADS}
    moved = [n for n in new if old.get(n) != new[n]]
    if args.json:
        print(json.dumps({"cpu": cpu_name(), "readback": readback(), "hashes": new, "moved": moved}, default=str))
        return 0
    print("moved: " + (", ".join(moved) if moved else "none"))
    if args.write:
        from aisle.files import write_json

        state = readback()
        write_json(
            GOLDEN,
            {
                "mode": NAME,
                "recorded_on": {"cpu": cpu_name(), "glibc": state.get("glibc")},
                "hashes": new,
            },
        )
    return 0 if (args.write or not moved) else 1


if __name__ == "__main__":
    sys.exit(main())
