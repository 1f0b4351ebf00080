"""The runs every figure needs, as points of one registry (``experiments:`` and ``figures:`` in
params.yaml).

A :class:`Point` is one scheme, one seed and one set of parameter overrides on top of the profile's
(``experiments.profiles.<profile>``). Each figure's sweep is written as overrides:

==================  =====================================================================
figure              a sweep value x becomes
==================  =====================================================================
fig4_dataset_size   ``learning.expert_pairs = x`` (and the line scheme at the default point)
fig5_6_elements     ``scenario.rows = scenario.cols = x``
fig7_power          ``scenario.p_max_dbm = x``
fig8_slots          ``scenario.slots = x``, ``learning.train_slots`` = the profile's T
fig9_start          ``scenario.start_xyz_m = x``, ``learning.train_start_xyz_m`` = the profile's start
trajectories        nothing (the default point)
qos                 ``noma.min_rate_bps_hz = x``
==================  =====================================================================

Runs are identified by what decides their numbers (:func:`keys`), not by how a figure asks for
them: the default point of Figs. 4-9 is one run, and Fig. 8's and Fig. 9's trained agents are
the default point's, evaluated elsewhere.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from ..config import ParamError, Scenario, check_section, load_params
from ..config.learning import LearningConfig
from ..planning.planner import PlanningConfig

__all__ = ["FIGURES", "PROFILES", "Point", "Resolved", "figure_points", "all_points", "resolve", "keys",
           "experiments_config"]

PROFILES = ("paper", "quick")
#: figure -> (the sweep's key in its profile block, or None)
FIGURES = {"fig4_dataset_size": "expert_pairs", "fig5_6_elements": "elements", "fig7_power": "p_max_dbm",
           "fig8_slots": "slots", "fig9_start": "starts", "trajectories": None, "qos": "min_rate_bps_hz"}
_SWEEP_KIND = {"expert_pairs": "int_pos_list", "elements": "int_pos_list", "p_max_dbm": "real_list",
               "slots": "int_pos_list", "starts": "xyz_list", "min_rate_bps_hz": "real_list"}


def _check_figures(raw: dict) -> None:
    from ..schemes import SCHEMES

    ex = raw.get("experiments")
    check_section("experiments", ex, {"workers": "int_pos", "scheduler": "str_or_null", "profiles": "mapping"})
    for prof in PROFILES:
        if not isinstance(ex["profiles"].get(prof), dict):
            raise ParamError(f"experiments.profiles.{prof}", "missing profile (a mapping of overrides)")
    figs = raw.get("figures")
    if not isinstance(figs, dict):
        raise ParamError("figures", "missing section")
    for name in figs:
        if name not in FIGURES:
            raise ParamError(f"figures.{name}", f"unknown figure; known: {sorted(FIGURES)}")
    for name, sweep in FIGURES.items():
        body = figs.get(name)
        block = {"seeds": "int_nonneg_list"}
        if sweep is not None:
            block[sweep] = _SWEEP_KIND[sweep]
        schema = {"schemes": "str_list", "paper": block, "quick": block}
        if name == "fig4_dataset_size":
            schema["line"] = "str"
        check_section(f"figures.{name}", body, schema)
        for s in body["schemes"] + ([body["line"]] if "line" in body else []):
            if s not in SCHEMES:
                raise ParamError(f"figures.{name}.schemes", f"unknown scheme {s!r}; known: {sorted(SCHEMES)}")


def experiments_config(raw: dict) -> dict:
    """The validated ``experiments`` and ``figures`` sections (ParamError names a bad key)."""
    _check_figures(raw)
    return {"experiments": raw["experiments"], "figures": raw["figures"]}


@dataclasses.dataclass(frozen=True)
class Point:
    """One run a figure asks for.

    Attributes
    ----------
    figure : str
    x : Any
        The sweep value (JSON), None at the default point.
    scheme : str
    seed : int
    overrides : tuple of (key, value)
        On top of the profile's overrides.
    """

    figure: str
    x: Any
    scheme: str
    seed: int
    overrides: tuple

    def as_dict(self) -> dict:
        return {"figure": self.figure, "x": self.x, "scheme": self.scheme, "seed": self.seed,
                "overrides": dict(self.overrides)}


def _profile_base(raw: dict, profile: str) -> dict:
    """The profile's overrides and the resolved default T and start they imply."""
    ov = dict(raw["experiments"]["profiles"][profile] or {})
    base = load_params_dict(raw, ov)
    return {"overrides": ov, "slots": base["scenario"]["slots"], "start": base["scenario"]["start_xyz_m"]}


def load_params_dict(raw: dict, overrides: dict) -> dict:
    """A deep copy of ``raw`` with dotted-key overrides applied (each key must exist)."""
    import copy

    tree = copy.deepcopy(raw)
    for dotted, value in overrides.items():
        node = tree
        *parents, leaf = str(dotted).split(".")
        for part in parents:
            if not isinstance(node.get(part), dict):
                raise ParamError(dotted, "unknown key (override)")
            node = node[part]
        if leaf not in node:
            raise ParamError(dotted, "unknown key (override)")
        node[leaf] = value
    return tree


def figure_points(raw: dict, profile: str, figure: str) -> list[Point]:
    """The points of one figure (its schemes x sweep x seeds; Fig. 4 adds its line scheme)."""
    fig = raw["figures"][figure]
    block = fig[profile]
    sweep = FIGURES[figure]
    base = _profile_base(raw, profile)
    values = block[sweep] if sweep else [None]
    out = []
    for x in values:
        if figure == "fig4_dataset_size":
            ov = {"learning.expert_pairs": x}
        elif figure == "fig5_6_elements":
            ov = {"scenario.rows": x, "scenario.cols": x}
        elif figure == "fig7_power":
            ov = {"scenario.p_max_dbm": x}
        elif figure == "fig8_slots":
            ov = {"scenario.slots": x, "learning.train_slots": base["slots"]}
        elif figure == "fig9_start":
            ov = {"scenario.start_xyz_m": list(x), "learning.train_start_xyz_m": list(base["start"])}
        elif figure == "qos":
            ov = {"noma.min_rate_bps_hz": x}
        else:
            ov = {}
        for scheme in fig["schemes"]:
            for seed in block["seeds"]:
                out.append(Point(figure, x, scheme, int(seed), tuple(sorted(ov.items(), key=lambda kv: kv[0]))))
    if figure == "fig4_dataset_size":
        for seed in block["seeds"]:
            out.append(Point(figure, None, fig["line"], int(seed), ()))
    return out


def all_points(raw: dict, profile: str) -> list[Point]:
    """Every figure's points, in figure order."""
    experiments_config(raw)
    if profile not in PROFILES:
        raise ParamError("--profile", f"unknown profile {profile!r}; choose one of {list(PROFILES)}")
    return [p for fig in FIGURES for p in figure_points(raw, profile, fig)]


@dataclasses.dataclass
class Resolved:
    """A point made concrete: its parameter tree, Scenario, learning and planning configs."""

    point: Point
    raw: dict
    scenario: Scenario
    lcfg: LearningConfig
    pcfg: PlanningConfig


def resolve(raw: dict, profile: str, point: Point, expert_dir: str | Path | None = None) -> Resolved:
    """The point's parameters: params.yaml, then the profile's overrides, then the point's."""
    ov = {**(raw["experiments"]["profiles"][profile] or {}), **dict(point.overrides)}
    if expert_dir is not None:
        ov["learning.expert_dir"] = str(expert_dir)
    tree = load_params_dict(raw, ov)
    scenario = Scenario.from_dict(tree)
    return Resolved(point, tree, scenario, LearningConfig.from_dict(tree, scenario), PlanningConfig.from_dict(tree))


def _scenario_inputs(sc: Scenario) -> dict:
    return {f.name: (v.tolist() if isinstance(v, np.ndarray) else v)
            for f in dataclasses.fields(sc) for v in [getattr(sc, f.name)]}


#: learning fields that change how a run is computed, not its numbers (or that the train scenario holds)
_NEUTRAL = ("workers", "expert_dir", "expert_sizes", "checkpoint_every", "train_slots", "train_start_xyz_m")


def _hash(obj) -> str:
    return hashlib.sha256(json.dumps(obj, sort_keys=True, default=str).encode()).hexdigest()[:20]


def keys(r: Resolved, code: str) -> tuple[str | None, str]:
    """(training key, evaluation key) of a resolved point: hashes of everything its numbers depend
    on, and of ``code`` (the source of the modules that compute them). Untrained schemes have no
    training key."""
    from ..learning.expert import fingerprint
    from ..schemes import SCHEMES

    spec = SCHEMES[r.point.scheme]
    lc = dataclasses.asdict(r.lcfg)
    learn = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in lc.items() if k not in _NEUTRAL}
    train_key = None
    if spec.trained:
        train_sc = r.lcfg.train_scenario(r.scenario)
        train_key = _hash({"scheme": r.point.scheme, "seed": r.point.seed, "train_scenario": _scenario_inputs(train_sc),
                           "learning": learn, "expert": fingerprint(train_sc, r.lcfg.expert_seed, r.lcfg.warm_start),
                           "code": code})
    eval_inputs = {"scheme": r.point.scheme, "seed": r.point.seed, "scenario": _scenario_inputs(r.scenario),
                   "warm_start": r.lcfg.warm_start, "train": train_key, "code": code}
    if spec.policy == "plan":
        eval_inputs["planning"] = dataclasses.asdict(r.pcfg)
    if spec.motion == "moves":
        eval_inputs["climb"] = r.lcfg.dqn.climb_mps
    return train_key, _hash(eval_inputs)


def load(params_path: str | Path) -> dict:
    """params.yaml as a validated tree (the experiments and figures sections included)."""
    raw = load_params(params_path)
    experiments_config(raw)
    return raw
