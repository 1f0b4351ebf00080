"""The runs every figure needs, as points of one registry (``experiments:`` and ``figures:`` in
params.yaml).

A :class:`Point` is one scheme, one seed, one *reading* and one set of parameter overrides on top of
the profile's (``experiments.profiles.<profile>``). A reading (``experiments.readings.<name>``) is a
named set of constant overrides the paper leaves ambiguous (its β as printed, or the free-space
value: docs/model.md, readings); every figure is made under every reading. The overrides apply in
the order profile, reading, point. Each figure's sweep is written as overrides:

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
layouts             ``scenario.users_seed = x`` (the default point for another draw of the users)
settling            ``learning.settle_window`` = 5 (or params.yaml's), ``learning.max_episodes = x``:
                    trained until the last 5 greedy evaluations (one every ``learning.settle_every``
                    episodes) settle, or x episodes, beside the default point (its fixed count)
calibration         x = {beta, noise_dbm, z_min_m, elements, p_max_dbm}: each its parameter
tuning              x = {config, order, users_seed}: the configuration's ``learning`` overrides
                    and ``scenario.users_seed`` (the tuning search, :class:`TuningSpec`)
scale               x = [N, S, users_seed]: ``scenario.n_users = N``, ``scenario.irs_xyz_m`` =
                    the documented sites of S IRSs (``IRS_SITES``), ``scenario.users_seed``
                    (beyond the paper's 3 users and 2 IRSs, :class:`ScaleSpec`)
==================  =====================================================================

A scheme's ``learning.tuned`` values (the tuning search's winners) apply before all of these,
to every point but the tuning search's own (which compares configurations from params.yaml's
learning section itself).

``calibration`` (:class:`CalibrationSpec`) is the one figure not made per reading: it sets β itself.
Its grid is β x σ² x Z_min; in every cell the upper bound runs at each element count (at the first
power) and at each other power (at the default elements); the trap scheme (``planned``) runs over
β x ``trap_elements`` at the default σ² and Z_min. It has a run store of its own
(``results/<profile>/calibration/``), so that it is made without the figures' runs. So has the
scale study (``results/<profile>/scale/``, every reading), whose sizes change the scenario itself:
its runs and their expert data are made, and timed, apart from the figures'.

Runs are identified by what decides their numbers (:func:`keys`), not by how a figure asks for
them: the default point of Figs. 4-9 is one run, and Fig. 8's and Fig. 9's trained agents are
the default point's, evaluated elsewhere.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path
from typing import Any

from ..config import SCHEMES, Configs, ParamError, load_configs, load_params, tuned_overrides
from ..config.fields import (
    AnyMapping,
    Integer,
    IntegerPairs,
    Integers,
    Names,
    Numbers,
    Optional,
    Points,
    Section,
    Text,
    param,
)
from ..config.scenario import IRS_SITES
from ..identity import evaluation_key, training_key

__all__ = [
    "FIGURES",
    "PROFILES",
    "Point",
    "Resolved",
    "figure_points",
    "tuning_points",
    "all_points",
    "resolve",
    "keys",
    "experiments_config",
    "ExperimentsConfig",
    "load",
    "readings",
    "reading_overrides",
    "calibration_points",
    "scale_points",
    "CALIBRATION",
    "SCALE",
]

PROFILES = ("paper", "quick")
#: a reading's name: it names directories (figures/<reading>/) and pipeline stages
READING_NAME = re.compile(r"^[a-z0-9][a-z0-9-]*$")
#: figure -> the sweep's key in its profile block (None: the default point only), and the kind of its values
FIGURES = {
    "fig4_dataset_size": ("expert_pairs", Integers(1)),
    "fig5_6_elements": ("elements", Integers(1)),
    "fig7_power": ("p_max_dbm", Numbers()),
    "fig8_slots": ("slots", Integers(1)),
    "fig9_start": ("starts", Points()),
    "trajectories": (None, None),
    "qos": ("min_rate_bps_hz", Numbers()),
    "layouts": ("users_seeds", Integers(0)),
    "settling": ("max_episodes", Integers(1)),
}
#: figures whose points include the default point beside their sweep (the sweep does not hold it)
WITH_DEFAULT = ("settling",)
#: the settling figure's window (greedy evaluations, one every ``learning.settle_every`` episodes)
#: where ``learning.settle_window`` is null
SETTLE_WINDOW = 5


@dataclasses.dataclass(frozen=True)
class ExperimentsSection(Section):
    """``experiments:``: local workers, an optional Dask scheduler, the trainings a worker steps in
    lock step, each profile's overrides and each reading's."""

    workers: int = param(Integer(1))
    scheduler: str | None = param(Optional(Text()))
    lockstep: int = param(Integer(1))
    profiles: dict = param(AnyMapping())
    readings: dict = param(AnyMapping())

    def check(self, key: str) -> None:
        for prof in PROFILES:
            if not isinstance(self.profiles.get(prof), dict):
                raise ParamError(f"{key}.profiles.{prof}", "missing profile (a mapping of overrides)")
        if not self.readings:
            raise ParamError(f"{key}.readings", "needs at least one reading (a name: a mapping of overrides)")
        for name, ov in self.readings.items():
            if not (isinstance(name, str) and READING_NAME.match(name)):
                raise ParamError(f"{key}.readings.{name}", "a reading's name is lower-case letters, digits and '-'")
            if not isinstance(ov, dict):
                raise ParamError(f"{key}.readings.{name}", f"must be a mapping of overrides (got {ov!r})")


@dataclasses.dataclass(frozen=True)
class FigureSpec:
    """One ``figures.<name>`` section: the schemes it draws, its line scheme (Fig. 4), and per profile
    its sweep values and seeds."""

    name: str
    schemes: tuple
    line: str | None
    sweeps: dict  # profile -> tuple of sweep values (None: the default point)
    seeds: dict  # profile -> tuple of seeds
    default_seeds: dict  # profile -> tuple of seeds at the default point (None: ``seeds``)

    @classmethod
    def parse(cls, name: str, body: Any) -> FigureSpec:
        key = f"figures.{name}"
        sweep, kind = FIGURES[name]
        block_fields = [
            ("seeds", tuple, param(Integers(0))),
            ("default_seeds", tuple, param(Optional(Integers(0)))),
        ]
        if sweep is not None:
            block_fields.append((sweep, tuple, param(kind)))
        block = dataclasses.make_dataclass(f"{name}_block", block_fields, bases=(Section,), frozen=True)
        fields = [("schemes", tuple, param(Names())), ("paper", block, param(block)), ("quick", block, param(block))]
        if name == "fig4_dataset_size":
            fields.append(("line", str, param(Text())))
        spec = dataclasses.make_dataclass(f"{name}_section", fields, bases=(Section,), frozen=True).parse(body, key)
        line = getattr(spec, "line", None)
        for s in spec.schemes + ((line,) if line else ()):
            if s not in SCHEMES:
                raise ParamError(f"{key}.schemes", f"unknown scheme {s!r}; known: {sorted(SCHEMES)}")
        return cls(
            name,
            spec.schemes,
            line,
            {p: getattr(getattr(spec, p), sweep) if sweep else (None,) for p in PROFILES},
            {p: getattr(spec, p).seeds for p in PROFILES},
            {p: getattr(spec, p).default_seeds for p in PROFILES},
        )


#: the calibration study's figure name (not in FIGURES: it is not made per reading)
CALIBRATION = "calibration"
#: the tuning search's (not in FIGURES: one reading, its own store and pipeline)
TUNING = "tuning"
#: the scale study's (not in FIGURES: a store of its own; made under every reading)
SCALE = "scale"
#: the studies of :func:`all_points`
STUDIES = ("figures", CALIBRATION, TUNING, SCALE)


@dataclasses.dataclass(frozen=True)
class CalibrationBlock(Section):
    """One profile's grid of ``figures.calibration``."""

    seeds: tuple = param(Integers(0))
    beta: tuple = param(Numbers())
    noise_dbm: tuple = param(Numbers())
    z_min_m: tuple = param(Numbers())
    elements: tuple = param(Integers(1))
    p_max_dbm: tuple = param(Numbers())
    trap_elements: tuple = param(Integers(1))

    def check(self, key: str) -> None:
        if any(b <= 0 for b in self.beta):
            raise ParamError(f"{key}.beta", f"every path gain must be > 0 (got {list(self.beta)})")
        missing = sorted(set(self.trap_elements) - set(self.elements))
        if missing:  # the trap's ratio needs the upper bound at the same elements
            raise ParamError(f"{key}.trap_elements", f"must be among {key}.elements (not there: {missing})")


@dataclasses.dataclass(frozen=True)
class CalibrationSpec(Section):
    """``figures.calibration``: the upper bound's claims over the constants, and the trap's extent."""

    schemes: tuple = param(Names())
    trap: str = param(Text())
    paper: CalibrationBlock = param(CalibrationBlock)
    quick: CalibrationBlock = param(CalibrationBlock)

    def check(self, key: str) -> None:
        untrained = sorted(s for s, spec in SCHEMES.items() if not spec.trained)
        for field, names in (("schemes", self.schemes), ("trap", (self.trap,))):
            for s in names:
                if s not in untrained:
                    raise ParamError(
                        f"{key}.{field}", f"{s!r}: the calibration runs untrained schemes, one of {untrained}"
                    )


@dataclasses.dataclass(frozen=True)
class TuningBlock(Section):
    """One profile's runs of ``figures.tuning``: the tuning layouts (users seeds no figure
    reports), the training seeds, and how many of each scheme's configurations (null: all)."""

    users_seeds: tuple = param(Integers(0))
    seeds: tuple = param(Integers(0))
    configs: int | None = param(Optional(Integer(1)))


@dataclasses.dataclass(frozen=True)
class TuningSpec(Section):
    """``figures.tuning``: the tuning search (issue 25; :mod:`aisle.experiments.tuning`).

    Attributes
    ----------
    reading : str
        The reading the search runs under.
    search : dict
        Learned scheme -> {configuration name: {dotted ``learning`` key: value}}; each has a
        ``default``, with no overrides, which comes first (the others follow as written).
    paper, quick : TuningBlock
    """

    reading: str = param(Text())
    search: dict = param(AnyMapping())
    paper: TuningBlock = param(TuningBlock)
    quick: TuningBlock = param(TuningBlock)

    def check(self, key: str) -> None:
        for scheme, configs in self.search.items():
            if scheme not in SCHEMES or not SCHEMES[scheme].trained:
                raise ParamError(f"{key}.search.{scheme}", "not a learned scheme")
            if not isinstance(configs, dict) or "default" not in configs:
                raise ParamError(f"{key}.search.{scheme}", "a mapping of configurations, one of them `default`")
            if configs["default"]:
                raise ParamError(f"{key}.search.{scheme}.default", "the default sets nothing (got overrides)")
            for name, ov in configs.items():
                if not isinstance(ov, dict):
                    raise ParamError(f"{key}.search.{scheme}.{name}", "must be a mapping of dotted learning keys")


@dataclasses.dataclass(frozen=True)
class ScaleBlock(Section):
    """One profile's runs of ``figures.scale``: the sizes [N, S], the users seeds (layouts) of
    each size and the training seeds."""

    sizes: tuple = param(IntegerPairs())
    users_seeds: tuple = param(Integers(0))
    seeds: tuple = param(Integers(0))

    def check(self, key: str) -> None:
        odd = [list(p) for p in self.sizes if p[1] not in IRS_SITES]
        if odd:
            raise ParamError(f"{key}.sizes", f"S must be one of {sorted(IRS_SITES)} (documented sites); got {odd}")
        for field in ("users_seeds", "seeds"):
            values = list(getattr(self, field))
            if len(set(values)) < len(values):
                raise ParamError(f"{key}.{field}", f"lists a seed more than once (got {values})")


@dataclasses.dataclass(frozen=True)
class ScaleSpec(Section):
    """``figures.scale``: the schemes over N users x S IRSs beyond the paper (issue 27;
    :mod:`aisle.experiments.scale`)."""

    schemes: tuple = param(Names())
    paper: ScaleBlock = param(ScaleBlock)
    quick: ScaleBlock = param(ScaleBlock)

    def check(self, key: str) -> None:
        for s in self.schemes:
            if s not in SCHEMES:
                raise ParamError(f"{key}.schemes", f"unknown scheme {s!r}; known: {sorted(SCHEMES)}")
        if len(set(self.schemes)) < len(self.schemes):
            raise ParamError(f"{key}.schemes", f"lists a scheme more than once (got {list(self.schemes)})")
        if "upper_bound" not in self.schemes:  # every ratio of the figure is to it
            raise ParamError(f"{key}.schemes", "must hold upper_bound (the figure's ratios are to it)")


@dataclasses.dataclass(frozen=True)
class ExperimentsConfig:
    """The validated ``experiments`` and ``figures`` sections."""

    experiments: ExperimentsSection
    figures: dict  # name -> FigureSpec
    calibration: CalibrationSpec
    tuning: TuningSpec | None  # None: no tuning search declared
    scale: ScaleSpec | None = None  # None: no scale study declared


def experiments_config(raw: dict) -> ExperimentsConfig:
    """The typed ``experiments`` and ``figures`` sections (ParamError names a bad key)."""
    ex = ExperimentsSection.parse(raw.get("experiments"), "experiments")
    figs = raw.get("figures")
    if not isinstance(figs, dict):
        raise ParamError("figures", "missing section")
    for name in figs:
        if name not in FIGURES and name not in (CALIBRATION, TUNING, SCALE):
            known = sorted([*FIGURES, CALIBRATION, TUNING, SCALE])
            raise ParamError(f"figures.{name}", f"unknown figure; known: {known}")
    for name, ov in ex.readings.items():  # every override names a parameter and gives it a valid value
        try:
            load_configs(raw, ov)
        except ParamError as err:
            raise ParamError(f"experiments.readings.{name}.{err.key}", err.rule) from None
    tuning = None
    if figs.get(TUNING) is not None:
        tuning = TuningSpec.parse(figs[TUNING], f"figures.{TUNING}")
        if tuning.reading not in ex.readings:
            raise ParamError(f"figures.{TUNING}.reading", f"unknown reading; one of {list(ex.readings)}")
        for scheme, configs in tuning.search.items():  # every override names a learning key, validly
            for name, ov in configs.items():
                try:
                    load_configs(raw, {f"learning.{k}": v for k, v in ov.items()})
                except ParamError as err:
                    where = f"figures.{TUNING}.search.{scheme}.{name}.{err.key.removeprefix('learning.')}"
                    raise ParamError(where, err.rule) from None
    scale = None
    if figs.get(SCALE) is not None:
        scale = ScaleSpec.parse(figs[SCALE], f"figures.{SCALE}")
        if (raw.get("scenario") or {}).get("users_xyz_m") is not None:  # the scale study draws its users
            raise ParamError("scenario.users_xyz_m", "lists the users, so figures.scale's users_seeds draw none")
    return ExperimentsConfig(
        ex,
        {name: FigureSpec.parse(name, figs.get(name)) for name in FIGURES},
        CalibrationSpec.parse(figs.get(CALIBRATION), f"figures.{CALIBRATION}"),
        tuning,
        scale,
    )


def readings(raw: dict) -> dict[str, dict]:
    """The readings of ``experiments.readings`` (name -> overrides), in their order."""
    return {name: dict(ov or {}) for name, ov in experiments_config(raw).experiments.readings.items()}


def reading_of(raw: dict) -> str:
    """The reading whose overrides ``raw`` already holds (every key the same value; the first such
    in order), else ``"params.yaml's own"``: what a figure drawn from params.yaml as it stands
    (with any overrides applied to ``raw``) shows, to write on it."""
    for name, ov in readings(raw).items():
        if all(_dotted(raw, key) == value for key, value in ov.items()):
            return name
    return "params.yaml's own"


def _dotted(tree: dict, key: str):
    node = tree
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def reading_overrides(raw: dict, reading: str) -> dict:
    """The overrides of one reading (ParamError naming ``--reading`` for an unknown one). Reads the
    tree as :func:`load` validated it."""
    known = (raw.get("experiments") or {}).get("readings") or {}
    if reading not in known:
        raise ParamError("--reading", f"unknown reading {reading!r}; choose one of {list(known)}")
    return dict(known[reading] or {})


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
        On top of the profile's and the reading's overrides.
    reading : str
        A name of ``experiments.readings``.
    """

    figure: str
    x: Any
    scheme: str
    seed: int
    overrides: tuple
    reading: str

    def as_dict(self) -> dict:
        return {
            "reading": self.reading,
            "figure": self.figure,
            "x": self.x,
            "scheme": self.scheme,
            "seed": self.seed,
            "overrides": dict(self.overrides),
        }


def _sweep_overrides(figure: str, x, base: Configs) -> dict:
    """What sweep value ``x`` of ``figure`` changes (the table in the module docstring)."""
    if figure == "fig4_dataset_size":
        return {"learning.expert_pairs": x}
    if figure == "fig5_6_elements":
        return {"scenario.rows": x, "scenario.cols": x}
    if figure == "fig7_power":  # real-valued parameters as floats, as params.yaml holds them
        return {"scenario.p_max_dbm": float(x)}
    if figure == "fig8_slots":
        return {"scenario.slots": x, "learning.train_slots": base.raw["scenario"]["slots"]}
    if figure == "fig9_start":
        return {
            "scenario.start_xyz_m": [float(v) for v in x],
            "learning.train_start_xyz_m": [float(v) for v in base.raw["scenario"]["start_xyz_m"]],
        }
    if figure == "qos":
        return {"noma.min_rate_bps_hz": float(x)}
    if figure == "layouts":
        if base.raw["scenario"].get("users_xyz_m") is not None:
            raise ParamError("figures.layouts", "scenario.users_xyz_m lists the users: users_seed draws none")
        return {"scenario.users_seed": x}
    if figure == "settling":
        return {
            "learning.settle_window": base.raw["learning"].get("settle_window") or SETTLE_WINDOW,
            "learning.max_episodes": x,
        }
    return {}


def _is_default(raw: dict, profile: str, figure: str, scheme: str, x, ov: tuple, reading: str) -> bool:
    """Whether sweep value ``x`` is the default point: its run is the one without the sweep's
    overrides (the same evaluation key; Fig. 8's and Fig. 9's overrides restate the training
    defaults, so a comparison of values would miss them)."""
    here = keys(resolve(raw, profile, Point(figure, x, scheme, 0, ov, reading)), "")
    return here == keys(resolve(raw, profile, Point(figure, None, scheme, 0, (), reading)), "")


def figure_points(raw: dict, profile: str, figure: str, reading: str | None = None) -> list[Point]:
    """The points of one figure under one reading (default: the first) -- its schemes x sweep x
    seeds; Fig. 4 adds its line scheme."""
    spec = experiments_config(raw).figures[figure]
    reading = next(iter(readings(raw))) if reading is None else reading
    base = load_configs(raw, {**(raw["experiments"]["profiles"][profile] or {}), **reading_overrides(raw, reading)})
    out = []
    for x in ((None,) if figure in WITH_DEFAULT else ()) + tuple(spec.sweeps[profile]):
        x = list(x) if isinstance(x, tuple) else x
        if figure == "settling" and x is not None and x <= base.learning.episodes:
            raise ParamError(
                f"figures.settling.{profile}.max_episodes",
                f"a cap must exceed learning.episodes ({base.learning.episodes}), the fixed count (got {x})",
            )
        ov = tuple(sorted(_sweep_overrides(figure, x, base).items(), key=lambda kv: kv[0])) if x is not None else ()
        extra = bool(spec.default_seeds[profile]) and _is_default(raw, profile, figure, spec.schemes[0], x, ov, reading)
        for scheme in spec.schemes:
            # at the default point, the schemes a seed changes (training, a random draw) run every default seed
            seeded = SCHEMES[scheme].trained or SCHEMES[scheme].policy == "random"
            seeds = spec.default_seeds[profile] if extra and seeded else spec.seeds[profile]
            out += [Point(figure, x, scheme, int(seed), ov, reading) for seed in seeds]
    if spec.line:
        out += [Point(figure, None, spec.line, int(seed), (), reading) for seed in spec.seeds[profile]]
    return out


def calibration_points(raw: dict, profile: str) -> list[Point]:
    """The calibration study's points (see the module docstring), under the first reading, whose
    β each point overrides."""
    spec = experiments_config(raw).calibration
    grid = getattr(spec, profile)
    reading = next(iter(readings(raw)))
    base = load_configs(raw, {**(raw["experiments"]["profiles"][profile] or {}), **reading_overrides(raw, reading)})
    sc = base.raw["scenario"]
    default_elements, powers = int(sc["rows"]), list(grid.p_max_dbm)
    # every reading's constants must be a cell of the grid (its distance names the headline reading)
    wants = {"elements": [default_elements], "beta": [], "noise_dbm": [], "z_min_m": []}
    for r in readings(raw):  # each reading's cell: its own constants, the defaults where it sets none
        cell = load_configs(raw, reading_overrides(raw, r)).raw
        wants["beta"].append(cell["channel"]["beta"])
        wants["noise_dbm"].append(cell["scenario"]["noise_dbm"])
        wants["z_min_m"].append(cell["scenario"]["z_min_m"])
    for field, values in wants.items():
        grid_values = [float(v) for v in getattr(grid, field)]
        missing = [v for v in values if not any(abs(float(v) - g) <= 1e-9 * abs(g) for g in grid_values)]
        if missing:
            raise ParamError(
                f"figures.{CALIBRATION}.{profile}.{field}",
                f"must hold {missing} (the default's or a reading's value), so that each reading is a cell",
            )

    def point(scheme, seed, beta, noise, zmin, elements, p):
        x = {"beta": beta, "noise_dbm": noise, "z_min_m": zmin, "elements": elements, "p_max_dbm": p}
        ov = {
            "channel.beta": beta,
            "scenario.noise_dbm": noise,
            "scenario.z_min_m": zmin,
            "scenario.rows": elements,
            "scenario.cols": elements,
            "scenario.p_max_dbm": p,
        }
        return Point(CALIBRATION, x, scheme, int(seed), tuple(sorted(ov.items())), reading)

    out = []
    for seed in grid.seeds:
        for beta in grid.beta:
            for noise in grid.noise_dbm:
                for zmin in grid.z_min_m:
                    cells = [(e, powers[0]) for e in grid.elements] + [(default_elements, p) for p in powers[1:]]
                    out += [point(s, seed, beta, noise, zmin, e, p) for s in spec.schemes for e, p in cells]
            out += [
                point(spec.trap, seed, beta, sc["noise_dbm"], sc["z_min_m"], e, powers[0]) for e in grid.trap_elements
            ]
    return out


def tuning_points(raw: dict, profile: str) -> list[Point]:
    """The tuning search's points: every learned scheme of ``figures.tuning.search`` x its
    configurations (the profile's first ``configs``) x the tuning layouts x the training seeds, at
    the default point of the search's reading (see :mod:`aisle.experiments.tuning`)."""
    spec = experiments_config(raw).tuning
    if spec is None:
        raise ParamError(f"figures.{TUNING}", "missing section (the tuning search)")
    grid = getattr(spec, profile)
    out = []
    for scheme, configs in spec.search.items():
        names = ["default"] + [n for n in configs if n != "default"]  # the default first, the rest as written
        for order, name in enumerate(names[: grid.configs]):
            ov = {f"learning.{k}": v for k, v in configs[name].items()}
            for users_seed in grid.users_seeds:
                items = tuple(sorted({**ov, "scenario.users_seed": int(users_seed)}.items()))
                x = {"config": name, "order": order, "users_seed": int(users_seed)}
                out += [Point(TUNING, x, scheme, int(seed), items, spec.reading) for seed in grid.seeds]
    return out


def scale_overrides(n_users: int, n_irs: int, users_seed: int) -> dict:
    """What a scale point [N, S, users_seed] changes (the table in the module docstring)."""
    return {
        "scenario.n_users": int(n_users),
        "scenario.irs_xyz_m": [[float(v) for v in site] for site in IRS_SITES[n_irs]],
        "scenario.users_seed": int(users_seed),
    }


def scale_points(raw: dict, profile: str) -> list[Point]:
    """The scale study's points: under every reading, each size [N, S] x users seed x scheme x
    training seed (x = [N, S, users_seed])."""
    spec = experiments_config(raw).scale
    if spec is None:
        raise ParamError(f"figures.{SCALE}", "missing section (the scale study)")
    grid = getattr(spec, profile)
    out = []
    for reading in readings(raw):
        for n, s in grid.sizes:
            for users_seed in grid.users_seeds:
                ov = tuple(sorted(scale_overrides(n, s, users_seed).items()))
                x = [int(n), int(s), int(users_seed)]
                out += [Point(SCALE, x, sch, int(seed), ov, reading) for sch in spec.schemes for seed in grid.seeds]
    return out


def all_points(raw: dict, profile: str, study: str = "figures") -> list[Point]:
    """Every figure's points under every reading, reading by reading in figure order
    (``study="figures"``), the calibration study's (``study="calibration"``), the tuning
    search's (``study="tuning"``) or the scale study's (``study="scale"``)."""
    experiments_config(raw)
    if profile not in PROFILES:
        raise ParamError("--profile", f"unknown profile {profile!r}; choose one of {list(PROFILES)}")
    if study == CALIBRATION:
        return calibration_points(raw, profile)
    if study == TUNING:
        return tuning_points(raw, profile)
    if study == SCALE:
        return scale_points(raw, profile)
    if study != "figures":
        raise ParamError("--study", f"unknown study {study!r}; choose one of {list(STUDIES)}")
    return [p for rd in readings(raw) for fig in FIGURES for p in figure_points(raw, profile, fig, rd)]


@dataclasses.dataclass
class Resolved:
    """A point made concrete: its configs (the tree, Scenario, learning and planning configs)."""

    point: Point
    configs: Configs

    @property
    def raw(self) -> dict:
        return self.configs.raw

    @property
    def scenario(self):
        return self.configs.scenario

    @property
    def lcfg(self):
        return self.configs.learning

    @property
    def pcfg(self):
        return self.configs.planning


def resolve(raw: dict, profile: str, point: Point, expert_dir: str | Path | None = None) -> Resolved:
    """The point's parameters: params.yaml, then its scheme's ``learning.tuned`` values (not for
    the tuning search's own points), the profile's overrides, the reading's, the point's."""
    ov = {
        **(tuned_overrides(raw, point.scheme) if point.figure != TUNING else {}),
        **(raw["experiments"]["profiles"][profile] or {}),
        **reading_overrides(raw, point.reading),
        **dict(point.overrides),
    }
    if expert_dir is not None:
        ov["learning.expert_dir"] = str(expert_dir)
    return Resolved(point, load_configs(raw, ov))


def keys(r: Resolved, code: str) -> tuple[str | None, str]:
    """(training key, evaluation key) of a resolved point (:mod:`aisle.identity`); untrained
    schemes have no training key."""
    spec = SCHEMES[r.point.scheme]
    train_key = None
    if spec.trained:
        train_key = training_key(r.point.scheme, r.point.seed, r.lcfg.train_scenario(r.scenario), r.lcfg, code)
    return train_key, evaluation_key(
        r.point.scheme,
        r.point.seed,
        r.scenario,
        r.lcfg,
        code,
        train_key,
        planning=r.pcfg if spec.policy == "plan" else None,
        climb_mps=r.lcfg.dqn.climb_mps if spec.motion == "moves" else None,
    )


def load(params_path: str | Path) -> dict:
    """params.yaml as a validated tree (the experiments and figures sections included)."""
    raw = load_params(params_path)
    experiments_config(raw)
    return raw
