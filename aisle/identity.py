"""Run identity: one module decides what makes two results the same.

Every cached result is stored under a key that hashes everything its numbers depend on:

- the process's solver mode (:func:`aisle.config.solver_mode`) and the numeric mode's name
  (:data:`aisle.numeric.NAME`: the CPU code paths every number is computed on), in every key;
- :func:`code_version`: the source of the modules that compute it, transitively (:mod:`aisle.sources`),
  hashed by their syntax tree with docstrings dropped (comments never reach the tree), so an edit
  of a comment or a docstring recomputes nothing and an edit of code or of a constant recomputes
  what depends on it;
- :func:`expert_key`: an expert file (the training scenario, the expert seed, warm starts, the code);
- :func:`training_key`: a trained agent (scheme, seed, training scenario, the learning parameters
  that change numbers, the expert file's key, the code); also what a checkpoint must carry to be
  resumed;
- :func:`evaluation_key`: an evaluation episode (scheme, seed, evaluation scenario, the training
  key or what an untrained scheme depends on, the code).

:data:`NEUTRAL_LEARNING` lists, once, the learning parameters that change how a run is computed
but never its numbers.
"""

from __future__ import annotations

import ast
import dataclasses
import hashlib
import json
from functools import cache
from pathlib import Path

import numpy as np

from .config import LearningConfig, PlanningConfig, Scenario, solver_mode
from .numeric import NAME as NUMERIC_MODE
from .sources import ROOT, dependency_files, source_text

__all__ = [
    "RUN_SECTIONS",
    "recorded_params",
    "NEUTRAL_LEARNING",
    "EXPERT_FORMAT",
    "STORE_FORMAT",
    "RUN_MODULES",
    "digest",
    "source_digest",
    "code_version",
    "runs_code",
    "scenario_inputs",
    "learning_inputs",
    "expert_inputs",
    "expert_key",
    "training_key",
    "evaluation_key",
]

#: Learning parameters that change how a run is computed, not its numbers (expert files are made
#: by any number of workers with the same numbers; sizes and the directory name files, checkpoints
#: only save), and those the training scenario already holds.
#: ``tuned`` holds other schemes' values too: a run's own are already in its other keys.
NEUTRAL_LEARNING = (
    "workers",
    "expert_dir",
    "expert_sizes",
    "checkpoint_every",
    "train_slots",
    "train_start_xyz_m",
    "tuned",
)
#: The expert file format; bump it when what an expert file holds changes.
EXPERT_FORMAT = 1
#: Modules whose code decides a run's numbers (with every module they import).
RUN_MODULES = ("aisle.schemes",)
#: The run store's layout; bump it when what is stored for a run changes.
STORE_FORMAT = 3  # 2: summary.json records only the sections a run depends on (identity.recorded_params);
#                  3: trained.json records the Q-network's action heads
#: Scenario fields an expert file does not depend on (a metrics threshold).
_EXPERT_IGNORED = ("r_min_bps_hz",)


#: The params sections a run's numbers come from (the others say which runs to make and how to show them).
RUN_SECTIONS = ("scenario", "channel", "energy", "noma", "metrics", "traversal", "learning", "planning")
#: Learning parameters that say only how a run is computed or filed (a subset of NEUTRAL_LEARNING).
HOW_LEARNING = ("workers", "expert_dir", "expert_sizes", "checkpoint_every", "tuned")


def recorded_params(raw: dict, trained: bool = True, planned: bool = False) -> dict:
    """The parameters a run's ``summary.json`` records: the sections its numbers come from
    (:data:`RUN_SECTIONS`), and of those only what its keys hash, so that every point sharing a
    key (and a store grown point by point) writes the same record: ``learning`` without what says
    only how a run is computed (:data:`HOW_LEARNING`), its training slots and start written out
    (null and the scenario's value are the same run), and for an untrained scheme only its warm
    start; ``planning`` for the trajectory-level scheme only."""
    out = {k: raw[k] for k in RUN_SECTIONS if k in raw}
    if "learning" in out:
        learning = {k: v for k, v in out["learning"].items() if k not in HOW_LEARNING}
        if learning.get("train_slots") is None:
            learning["train_slots"] = raw["scenario"]["slots"]
        if learning.get("train_start_xyz_m") is None:
            learning["train_start_xyz_m"] = raw["scenario"]["start_xyz_m"]
        learning["train_start_xyz_m"] = [float(v) for v in learning["train_start_xyz_m"]]
        out["learning"] = learning if trained else {"warm_start": learning["warm_start"]}
    if not planned:
        out.pop("planning", None)
    return out


def digest(obj, length: int = 20) -> str:
    """Hex digest of a JSON-able object (keys sorted; numpy arrays and tuples as lists)."""
    text = json.dumps(obj, sort_keys=True, default=_plain)
    return hashlib.sha256(text.encode()).hexdigest()[:length]


def _plain(o):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.integer, np.floating)):
        return o.item()
    return str(o)


class _DropDocstrings(ast.NodeTransformer):
    def _strip(self, node):
        self.generic_visit(node)
        body = node.body
        if (
            body
            and isinstance(body[0], ast.Expr)
            and isinstance(body[0].value, ast.Constant)
            and isinstance(body[0].value.value, str)
        ):
            node.body = body[1:] or [ast.Pass()]
        return node

    visit_Module = visit_ClassDef = visit_FunctionDef = visit_AsyncFunctionDef = _strip


def source_digest(text: str) -> str:
    """Hash of a module's code: its syntax tree without docstrings, positions or comments."""
    tree = _DropDocstrings().visit(ast.parse(text))
    return hashlib.sha256(ast.dump(tree, include_attributes=False).encode()).hexdigest()


def code_version(modules, root: Path = ROOT) -> str:
    """A hash of the code of ``modules`` and of every package module they import, transitively
    (16 hex digits); see the module docstring for what changes it. Each file is parsed once per
    version of it (size and mtime)."""
    h = hashlib.sha256()
    for rel in dependency_files(modules, root):
        path = Path(root) / rel
        st = path.stat()
        h.update(rel.encode() + b"\0" + _file_digest(str(path), st.st_mtime_ns, st.st_size).encode())
    return h.hexdigest()[:16]


@cache
def _file_digest(path: str, mtime_ns: int, size: int) -> str:
    return source_digest(source_text(Path(path)))


def runs_code() -> str:
    """The code part of every training and evaluation key: :data:`RUN_MODULES`' code and the store
    format, the process's solver mode (the modes agree to the solvers' tolerances, not to the last
    digit) and the numeric mode."""
    return f"{code_version(RUN_MODULES)}-{STORE_FORMAT}-{solver_mode()}-{NUMERIC_MODE}"


def scenario_inputs(scenario: Scenario, ignore=()) -> dict:
    """Every Scenario value as plain JSON (arrays as lists), but the fields in ``ignore``."""
    return {
        f.name: _plain(v) if isinstance(v, np.ndarray) else v
        for f in dataclasses.fields(scenario)
        if f.name not in ignore
        for v in [getattr(scenario, f.name)]
    }


def learning_inputs(lcfg: LearningConfig) -> dict:
    """The learning parameters that change a trained agent's numbers."""
    return {k: v for k, v in dataclasses.asdict(lcfg).items() if k not in NEUTRAL_LEARNING}


def expert_inputs(train_scenario: Scenario, expert_seed: int, warm_start: bool = False) -> dict:
    """Everything an expert file depends on, as plain JSON (stored in the file's metadata)."""
    return {
        "scenario": scenario_inputs(train_scenario, _EXPERT_IGNORED),
        "expert_seed": int(expert_seed),
        "warm_start": bool(warm_start),
        "format": EXPERT_FORMAT,
        "code": code_version(["aisle.learning.expert"]),
        "solver_mode": solver_mode(),
        "numeric_mode": NUMERIC_MODE,
    }


def expert_key(train_scenario: Scenario, expert_seed: int, warm_start: bool = False) -> str:
    """The key of an expert file (16 hex digits)."""
    return digest(expert_inputs(train_scenario, expert_seed, warm_start), 16)


def training_key(scheme: str, seed: int, train_scenario: Scenario, lcfg: LearningConfig, code: str) -> str:
    """The key of a trained agent (and of the checkpoints of its training)."""
    return digest(
        {
            "scheme": scheme,
            "seed": int(seed),
            "train_scenario": scenario_inputs(train_scenario),
            "learning": learning_inputs(lcfg),
            "expert": expert_key(train_scenario, lcfg.expert_seed, lcfg.warm_start),
            "code": code,
        }
    )


def evaluation_key(
    scheme: str,
    seed: int,
    scenario: Scenario,
    lcfg: LearningConfig,
    code: str,
    train_key: str | None = None,
    planning: PlanningConfig | None = None,
    climb_mps: float | None = None,
) -> str:
    """The key of an evaluation episode. A trained scheme's depends on its ``train_key``; the
    trajectory-level scheme's on ``planning``; a move-set scheme's on its climb speed."""
    inputs = {
        "scheme": scheme,
        "seed": int(seed),
        "scenario": scenario_inputs(scenario),
        "warm_start": lcfg.warm_start,
        "train": train_key,
        "code": code,
    }
    if planning is not None:
        inputs["planning"] = dataclasses.asdict(planning)
    if climb_mps is not None:
        inputs["climb"] = float(climb_mps)
    return digest(inputs)
