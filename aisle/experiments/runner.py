"""The pipeline's two computing stages: expert data for every scenario variant, then every run.

``expert``: for each training scenario a trained point needs (one per variant: elements, power,
rate floor, ...), the expert file holding the most pairs any point asks for of it, made once into
``results/<profile>/expert/`` (:func:`aisle.learning.expert.load_or_generate`); smaller dataset
sizes read prefixes. The directory is a DVC ``persist`` output too: a file whose key
(scenario, seed, code) still matches is kept, files no point needs are removed.

``runs``: every point of every figure under every reading (:mod:`aisle.experiments.points`; with
``study="calibration"`` the calibration study's points, in a store of their own), each computed once:
trainings first (one per training key; up to ``experiments.lockstep`` of one scheme and size stepped
together in one worker, :func:`aisle.schemes.train_schemes`, which changes no training's numbers),
then evaluations (one per evaluation key), both in parallel
(:func:`aisle.experiments.executor.parallel_map`). The store, ``results/<profile>/runs/``:

- ``train/<key>/``: ``q.pt`` (the Q-network, or the DDPG actor), ``training.csv``, ``trained.json``;
- ``eval/<key>/``: ``slots.csv`` and ``summary.json`` (the schema of ``aisle run``);
- beside a file, its wall-clock times (``summary.timing.json``: :func:`aisle.results.write_record`),
  which DVC does not hash: a rerun writes every other file byte for byte the same;
- ``index.json``: every point with its keys.

The keys hash every number a run depends on and the source of the modules that compute it, so
the store (a DVC ``persist`` output) keeps what is still valid between two ``dvc repro``: a
changed sweep computes only its new points; a changed solver computes everything again. Entries
no point refers to are removed.
"""

from __future__ import annotations

import csv
import io
import shutil
import time
from pathlib import Path

import torch

from ..files import is_timing, read_record, read_timings, write_json, write_record, write_text, write_timings
from ..identity import expert_key, recorded_params, runs_code
from ..learning.expert import load_or_generate
from ..learning.log import LOG_COLUMNS, format_row, time_to_converge
from ..numeric import require
from ..results import run_summary, write_slots_csv
from ..schemes import SCHEMES, Trained, evaluate_scheme, train_schemes
from .executor import parallel_map, scheduler_address
from .points import all_points, keys, load, resolve

__all__ = ["expert_stage", "runs_stage", "Store"]


def _cost(r) -> float:
    """A rough cost of evaluating a point (slots, and the whole-trajectory planning), to start the
    longest first."""
    spec = SCHEMES[r.point.scheme]
    return r.scenario.slots * (40.0 if spec.policy == "plan" else 1.0)


def _train_cost(r) -> float:
    """A rough cost of a training: its slots times the episodes it may run (the cap when it trains
    until settled), so the longest start first and no core idles behind one long training at the
    end of the stage."""
    lc = r.lcfg
    episodes = lc.max_episodes if lc.settle_window is not None else lc.episodes
    return lc.train_scenario(r.scenario).slots * episodes


def _lockstep_groups(todo: list, size: int) -> list[list]:
    """The trainings ``(key, task, cost, r)`` in groups of at most ``size`` that step together
    (:func:`aisle.schemes.train_schemes`): one scheme, training slot count and learning config
    (episodes, stopping rule, expert size, which sets when IQ-Learn starts to learn, network,
    batch, agent settings), so their agents update as one batch from first step to last while
    their update counts stay equal (a settling training that stops leaves the others to go on);
    the groups longest first."""
    by: dict = {}
    for item in todo:
        r = item[3]
        by.setdefault((r.point.scheme, r.lcfg.train_scenario(r.scenario).slots, r.lcfg), []).append(item)
    groups = [members[i : i + size] for members in by.values() for i in range(0, len(members), size)]
    return sorted(groups, key=lambda g: -sum(item[2] for item in g))  # a stable sort: ties keep point order


class Store:
    """The run store under ``root`` (see the module docstring)."""

    def __init__(self, root: str | Path):
        self.root = Path(root)

    def train_dir(self, key: str) -> Path:
        return self.root / "train" / key

    def eval_dir(self, key: str) -> Path:
        return self.root / "eval" / key

    def has_train(self, key: str) -> bool:
        return (self.train_dir(key) / "trained.json").is_file()

    def has_eval(self, key: str) -> bool:
        return (self.eval_dir(key) / "summary.json").is_file()

    def save_trained(self, key: str, tr: Trained) -> None:
        d = self.train_dir(key)
        require(f"the training {key}")
        d.mkdir(parents=True, exist_ok=True)
        buf = io.BytesIO()
        torch.save(tr.q_state, buf)
        (d / "q.pt").write_bytes(buf.getvalue())
        columns = [c for c in LOG_COLUMNS if not is_timing(c)]
        lines = [",".join(columns)] + [format_row(row[c] for c in columns) for row in tr.log]
        write_text(d / "training.csv", "\n".join(lines) + "\n")
        write_timings(d / "training.csv", {c: [row[c] for row in tr.log] for c in LOG_COLUMNS if is_timing(c)})
        conv_ep, conv_wall = time_to_converge(tr.log)
        write_record(
            d / "trained.json",
            {
                "scheme": tr.scheme,
                "seed": tr.seed,
                "obs_dim": tr.obs_dim,
                "n_actions": tr.n_actions,
                "heads": None if tr.heads is None else list(tr.heads),
                "hidden": list(tr.hidden),
                "policy_kind": tr.policy_kind,
                "train_wall_s": tr.train_wall_s,
                "converge_episode": conv_ep,
                "converge_wall_s": conv_wall,
                "expert": tr.expert,
                "training_solver_failures": tr.training_solver_failures,
                "episodes": len(tr.log),
            },
        )

    def load_trained(self, key: str) -> Trained:
        d = self.train_dir(key)
        meta = read_record(d / "trained.json")
        q_state = torch.load(io.BytesIO((d / "q.pt").read_bytes()), weights_only=True)
        with open(d / "training.csv", newline="") as fh:
            log = [
                {
                    k: (float(v) if k not in ("episode", "updates", "solver_failures") else int(float(v)))
                    for k, v in row.items()
                }
                for row in csv.DictReader(fh)
            ]
        for column, values in read_timings(d / "training.csv").items():  # absent in a restored store
            for row, value in zip(log, values, strict=True):
                row[column] = value
        return Trained(
            scheme=meta["scheme"],
            seed=meta["seed"],
            q_state=q_state,
            obs_dim=meta["obs_dim"],
            n_actions=meta["n_actions"],
            heads=None if meta.get("heads") is None else tuple(meta["heads"]),
            hidden=tuple(meta["hidden"]),
            log=log,
            train_wall_s=meta.get("train_wall_s"),
            expert=meta["expert"],
            training_solver_failures=meta["training_solver_failures"],
            policy_kind=meta.get("policy_kind", "q"),
        )

    def prune(self, train_keys: set, eval_keys: set) -> int:
        """Remove entries no point refers to; returns how many."""
        gone = 0
        for sub, keep in (("train", train_keys), ("eval", eval_keys)):
            base = self.root / sub
            if base.is_dir():
                for d in base.iterdir():
                    if d.name not in keep:
                        shutil.rmtree(d)
                        gone += 1
        return gone


def expert_stage(
    params_path: str | Path,
    profile: str,
    out_dir: str | Path,
    workers: int | None = None,
    progress: bool = False,
    study: str = "figures",
) -> list[dict]:
    """Make every expert file the trained points of the profile's ``study`` need (see the module
    docstring; the tuning search's layouts have a directory of their own).

    Returns
    -------
    list of dict
        One per file: path, pairs, episodes, generation wall time.
    """
    raw = load(params_path)
    need: dict[str, tuple] = {}
    for point in all_points(raw, profile, study):
        if not SCHEMES[point.scheme].trained:
            continue
        r = resolve(raw, profile, point, expert_dir=out_dir)
        train_sc = r.lcfg.train_scenario(r.scenario)
        fp = expert_key(train_sc, r.lcfg.expert_seed, r.lcfg.warm_start)
        pairs = max(r.lcfg.expert_pairs, need.get(fp, (None, None, 0))[2])
        need[fp] = (train_sc, r.lcfg, pairs)
    out, keep = [], set()
    for train_sc, lcfg, pairs in need.values():
        t0 = time.perf_counter()
        data, path = load_or_generate(
            out_dir, train_sc, lcfg.expert_seed, pairs, workers or lcfg.workers, progress, warm_start=lcfg.warm_start
        )
        keep.add(path.name)
        out.append(
            {"path": str(path), "pairs": len(data), "episodes": data.n_episodes, "wall_s": time.perf_counter() - t0}
        )
    for stale in Path(out_dir).glob("expert-*.npz"):  # made for another scenario or other code
        if stale.name not in keep:
            stale.unlink()
    return out


def _train_task(tasks):
    return train_schemes(tasks)


def _eval_task(task):
    scheme, scenario, lcfg, pcfg, seed, trained = task
    return evaluate_scheme(scheme, scenario, lcfg, seed, trained=trained, planning=pcfg)


def runs_stage(
    params_path: str | Path,
    profile: str,
    expert_dir: str | Path,
    out_dir: str | Path,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = False,
    study: str = "figures",
) -> dict:
    """Compute every point of ``study`` (the figures', or the calibration's:
    :func:`aisle.experiments.points.all_points`) not in the store yet (see the module docstring).

    Returns
    -------
    dict
        Counts (points, trainings and evaluations done and reused, pruned) and wall times.
    """
    raw = load(params_path)
    store = Store(out_dir)
    code = runs_code()
    ex = raw["experiments"]
    workers = workers or ex["workers"]
    scheduler = scheduler_address(scheduler or ex.get("scheduler"))
    points = all_points(raw, profile, study)
    resolved = [resolve(raw, profile, p, expert_dir=expert_dir) for p in points]
    keyed = [(r, *keys(r, code)) for r in resolved]
    t0 = time.perf_counter()
    # trainings, one per key
    todo_train, seen = [], set()
    for r, tk, _ in keyed:
        if tk is None or tk in seen or store.has_train(tk):
            continue
        seen.add(tk)
        train_sc = r.lcfg.train_scenario(r.scenario)
        expert, _ = load_or_generate(
            expert_dir,
            train_sc,
            r.lcfg.expert_seed,
            r.lcfg.expert_pairs,
            warm_start=r.lcfg.warm_start,
            allow_generate=False,
        )
        todo_train.append((tk, (r.point.scheme, r.scenario, r.lcfg, r.point.seed, expert), _train_cost(r), r))
    groups = _lockstep_groups(todo_train, ex["lockstep"])

    def save_group(i, trained):
        for item, tr in zip(groups[i], trained, strict=True):
            store.save_trained(item[0], tr)

    parallel_map(
        _train_task,
        [[item[1] for item in g] for g in groups],
        workers,
        scheduler,
        progress,
        "train",
        on_result=save_group,
    )  # saved as they come
    t1 = time.perf_counter()
    # evaluations, one per key
    todo_eval, seen = [], set()
    for r, tk, ek in keyed:
        if ek in seen or store.has_eval(ek):
            continue
        seen.add(ek)
        tr = store.load_trained(tk) if tk is not None else None
        todo_eval.append((ek, tk, r, (r.point.scheme, r.scenario, r.lcfg, r.pcfg, r.point.seed, tr)))
    todo_eval.sort(key=lambda e: -_cost(e[2]))  # the longest first

    def save(i, result):
        ek, tk, r, task = todo_eval[i]
        _save_eval(store, ek, tk, r, task[5], *result)

    parallel_map(_eval_task, [t for *_, t in todo_eval], workers, scheduler, progress, "evaluate", on_result=save)
    t2 = time.perf_counter()
    train_keys = {tk for _, tk, _ in keyed if tk is not None}
    eval_keys = {ek for _, _, ek in keyed}
    pruned = store.prune(train_keys, eval_keys)
    index = [{**r.point.as_dict(), "train_key": tk, "eval_key": ek} for r, tk, ek in keyed]
    store.root.mkdir(parents=True, exist_ok=True)
    write_json(store.root / "index.json", {"profile": profile, "study": study, "code": code, "points": index})
    return {
        "points": len(points),
        "trainings": len(todo_train),
        "trainings_reused": len(train_keys) - len(todo_train),
        "evaluations": len(todo_eval),
        "evaluations_reused": len(eval_keys) - len(todo_eval),
        "pruned": pruned,
        "train_wall_s": t1 - t0,
        "eval_wall_s": t2 - t1,
    }


def _save_eval(store: Store, ek, tk, r, trained, episode, eval_wall, plan_info) -> None:
    d = store.eval_dir(ek)
    d.mkdir(parents=True, exist_ok=True)
    write_slots_csv(d / "slots.csv", r.scenario, episode)
    write_record(
        d / "summary.json",
        run_summary(
            r.scenario,
            r.point.scheme,
            r.point.seed,
            episode,
            eval_wall,
            trained,
            plan_info,
            train_key=tk,
            eval_key=ek,
            params=recorded_params(r.raw, SCHEMES[r.point.scheme].trained, SCHEMES[r.point.scheme].policy == "plan"),
        ),
    )
