"""The Scenario: every value of the system model in SI units, read from the model sections of
params.yaml (``scenario``, ``channel``, ``energy``, ``noma``, ``metrics``, ``traversal``) and
validated.

The YAML side carries dBm and dB; :class:`Scenario` holds W, m, s and linear ratios. Each Scenario
field declares the YAML key it comes from and how it is converted (``_si``), so an error found on
the SI side names the key the user wrote (:meth:`Scenario.from_dict`) or the field a program
passed (:meth:`Scenario.replace`), from one declaration.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .fields import (
    NONNEG,
    POSITIVE,
    REAL,
    Choice,
    Integer,
    Optional,
    Pair,
    ParamError,
    Point,
    Points,
    Section,
    is_int,
    param,
)
from .loading import load_params

__all__ = [
    "Scenario",
    "ScenarioSection",
    "ChannelSection",
    "EnergySection",
    "NomaSection",
    "MetricsSection",
    "TraversalSection",
    "SEARCHES",
    "AUTO_EXHAUSTIVE_MAX",
    "ENERGY_MODELS",
    "SPEED_OF_LIGHT_MPS",
    "IRS_SITES",
    "dbm_to_w",
    "w_to_dbm",
    "db_to_linear",
]

#: The energy models of :func:`aisle.model.energy.flight_power` (docs/model.md, energy).
ENERGY_MODELS = ("paper", "exact")
SPEED_OF_LIGHT_MPS = 299_792_458.0

#: Documented IRS sites (m) for S = 2, 3, 4 beyond the paper (docs/model.md, scenarios beyond the
#: paper): the paper's two (the area's centre and the middle of its south edge, 30 m up), then the
#: middle of the west edge, then of the east edge. No building data exist; the sites are placed
#: where the paper's are, on the area's centre and edges, at the paper's height.
IRS_SITES = {
    2: ((250.0, 250.0, 30.0), (250.0, 0.0, 30.0)),
    3: ((250.0, 250.0, 30.0), (250.0, 0.0, 30.0), (0.0, 250.0, 30.0)),
    4: ((250.0, 250.0, 30.0), (250.0, 0.0, 30.0), (0.0, 250.0, 30.0), (500.0, 250.0, 30.0)),
}


def dbm_to_w(dbm: float) -> float:
    """Convert dBm to W."""
    return 10.0 ** ((dbm - 30.0) / 10.0)


def w_to_dbm(w: float) -> float:
    """Convert W to dBm."""
    return 10.0 * math.log10(w) + 30.0


def db_to_linear(db: float) -> float:
    """Convert a power ratio in dB to linear."""
    return 10.0 ** (db / 10.0)


# ------------------------------------------------------------------------------------------
# the YAML side: six sections
# ------------------------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class ScenarioSection(Section):
    area_m: tuple = param(Pair())
    n_users: int = param(Integer(1))
    users_seed: int = param(Integer(0))
    users_xyz_m: tuple | None = param(Optional(Points()))
    irs_xyz_m: tuple = param(Points())
    rows: int = param(Integer(1))
    cols: int = param(Integer(1))
    carrier_hz: float = param(POSITIVE)
    spacing_wavelengths: float = param(POSITIVE)
    start_xyz_m: tuple = param(Point())
    z_min_m: float = param(NONNEG)
    z_max_m: float = param(POSITIVE)
    v_max_mps: float = param(POSITIVE)
    slot_s: float = param(POSITIVE)
    slots: int = param(Integer(1))
    p_max_dbm: float = param(REAL)
    noise_dbm: float = param(REAL)

    def check(self, key: str) -> None:
        if self.users_xyz_m is not None and len(self.users_xyz_m) != self.n_users:
            raise ParamError(
                f"{key}.users_xyz_m", f"holds {len(self.users_xyz_m)} users but {key}.n_users is {self.n_users}"
            )


@dataclasses.dataclass(frozen=True)
class ChannelSection(Section):
    beta: float = param(POSITIVE)
    amplitude: float = param(POSITIVE)
    rician_ug_db: float = param(REAL)
    rician_rg_db: float = param(REAL)
    pathloss_exp_ug: float = param(POSITIVE)
    pathloss_exp_rg: float = param(POSITIVE)


@dataclasses.dataclass(frozen=True)
class EnergySection(Section):
    model: str = param(Choice("energy model", ENERGY_MODELS))
    eta: float = param(POSITIVE)
    v_min_mps: float = param(POSITIVE)
    p0_w: float = param(POSITIVE)
    pi_w: float = param(POSITIVE)
    u_tip_mps: float = param(POSITIVE)
    v0_mps: float = param(POSITIVE)
    d0: float = param(POSITIVE)
    rho_kgpm3: float = param(POSITIVE)
    solidity: float = param(POSITIVE)
    rotor_area_m2: float = param(POSITIVE)


#: How P3 is solved (:func:`aisle.slot.power.solve_p3`; docs/model.md, P3).
P3_METHODS = ("optimal", "penalty_sca")


@dataclasses.dataclass(frozen=True)
class NomaSection(Section):
    min_rate_bps_hz: float = param(NONNEG)
    p3_method: str = param(Choice("P3 method", P3_METHODS))


@dataclasses.dataclass(frozen=True)
class MetricsSection(Section):
    r_min_bps_hz: float = param(NONNEG)


#: How the traversal searches the associations (:mod:`aisle.slot.traversal`; docs/model.md, the
#: traversal): all S^N, a coordinate ascent, or all while S^N <= :data:`AUTO_EXHAUSTIVE_MAX`.
SEARCHES = ("exhaustive", "local", "auto")
AUTO_EXHAUSTIVE_MAX = 64


@dataclasses.dataclass(frozen=True)
class TraversalSection(Section):
    search: str = param(Choice("traversal search", SEARCHES))


_SECTIONS = {
    "scenario": ScenarioSection,
    "channel": ChannelSection,
    "energy": EnergySection,
    "noma": NomaSection,
    "metrics": MetricsSection,
    "traversal": TraversalSection,
}


# ------------------------------------------------------------------------------------------
# the SI side
# ------------------------------------------------------------------------------------------
def _array(*shape):
    def coerce(name: str, value: Any) -> np.ndarray:
        try:
            arr = np.array(value, dtype=float)
        except (TypeError, ValueError):
            raise ParamError(name, f"must be numeric (got {value!r})") from None
        if arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape, strict=False)):
            want = "(" + ", ".join("n" if s is None else str(s) for s in shape) + ")"
            raise ParamError(name, f"must have shape {want} (got {arr.shape})")
        if arr.size == 0:
            raise ParamError(name, "must not be empty")
        if not np.all(np.isfinite(arr)):
            raise ParamError(name, "must be finite")
        arr.setflags(write=False)
        return arr

    return coerce


def _count(name: str, value: Any) -> int:
    if not (is_int(value) or isinstance(value, np.integer)):
        raise ParamError(name, f"must be an integer (got {value!r})")
    if value < 1:
        raise ParamError(name, f"must be >= 1 (got {value!r})")
    return int(value)


def _real(nonneg: bool):
    def coerce(name: str, value: Any) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
            raise ParamError(name, f"must be a number (got {value!r})")
        value = float(value)
        if not math.isfinite(value):
            raise ParamError(name, f"must be finite (got {value!r})")
        if nonneg and value < 0:
            raise ParamError(name, f"must be >= 0 (got {value!r})")
        if not nonneg and value <= 0:
            raise ParamError(name, f"must be > 0 (got {value!r})")
        return value

    return coerce


def _choice(name: str, value: Any, choices: tuple, label: str) -> str:
    if value not in choices:
        raise ParamError(name, f"unknown {label} {value!r}; choose one of {list(choices)}")
    return value


def _model(name: str, value: Any) -> str:
    return _choice(name, value, ENERGY_MODELS, "energy model")


def _si(key: str, coerce: Callable, convert: Callable | None = float) -> Any:
    """A Scenario field: its YAML key, its SI rule, and the conversion from the YAML value (None: the
    field is derived by :meth:`Scenario.from_dict` itself)."""
    return dataclasses.field(metadata={"key": key, "coerce": coerce, "convert": convert})


_POS, _NONNEG = _real(False), _real(True)


@dataclasses.dataclass(frozen=True, eq=False)
class Scenario:
    """The system model's values, SI units throughout (docs/model.md, the defaults).

    Build it with :meth:`from_dict` / :meth:`from_yaml`; derive variants with :meth:`replace`. Both
    validate. Array fields are read-only copies.

    Attributes
    ----------
    area_m : ndarray, shape (2,)
        x and y extents; the area is [0, area_m[0]] x [0, area_m[1]] (m).
    users_xyz : ndarray, shape (N, 3)
        Ground-user positions L_i (m).
    irs_xyz : ndarray, shape (S, 3)
        IRS positions L_s (m).
    rows, cols : int
        J_b (rows, segmented among an IRS's users) and J_I (columns) of every IRS.
    carrier_hz : float
        Carrier frequency f_c (Hz).
    spacing_m : float
        Element spacing D_b = D_I (m).
    start_xyz : ndarray, shape (3,)
        UAV start L_0 (m), C5.
    z_min_m, z_max_m : float
        Altitude range, C6 (m).
    v_max_mps : float
        Speed limit, C4 (m/s).
    slot_s : float
        Slot length tau (s).
    slots : int
        Number of slots T.
    p_max_w : float
        Total transmit power, C10 (W).
    noise_w : float
        Noise power sigma^2 (W).
    beta : float
        Path gain at 1 m (linear).
    amplitude : float
        IRS reflection amplitude A, in (0, 1].
    rician_ug, rician_rg : float
        Rician factors gamma_UG, gamma_RG (linear).
    pathloss_exp_ug, pathloss_exp_rg : float
        Path-loss exponents xi_UG, xi_RG.
    energy_model : {"paper", "exact"}
        Flight-power model (docs/model.md, energy).
    eta : float
        Power-amplifier factor.
    v_min_mps : float
        Speed floor of the paper energy model (m/s).
    p0_w, pi_w, u_tip_mps, v0_mps, d0, rho_kgpm3, solidity, rotor_area_m2 : float
        Rotary-wing constants (Zeng, Xu, Zhang 2019).
    min_rate_bps_hz : float
        Per-user rate floor of P3 (0 = the paper).
    p3_method : {"optimal", "penalty_sca"}
        How P3 is solved: its optimum in closed form where known (no rate floor), else the paper's
        penalty SCA; or the penalty SCA always.
    r_min_bps_hz : float
        Effective-throughput threshold R_min.
    traversal_search : {"exhaustive", "local", "auto"}
        How the traversal (expert, upper bound, ``planned``) searches the S^N associations
        (:func:`aisle.slot.traversal.search_kind`).
    """

    area_m: np.ndarray = _si("scenario.area_m", _array(2), np.asarray)
    users_xyz: np.ndarray = _si("scenario.users_xyz_m", _array(None, 3), None)
    irs_xyz: np.ndarray = _si("scenario.irs_xyz_m", _array(None, 3), np.asarray)
    rows: int = _si("scenario.rows", _count, int)
    cols: int = _si("scenario.cols", _count, int)
    carrier_hz: float = _si("scenario.carrier_hz", _POS)
    spacing_m: float = _si("scenario.spacing_wavelengths", _POS, None)
    start_xyz: np.ndarray = _si("scenario.start_xyz_m", _array(3), np.asarray)
    z_min_m: float = _si("scenario.z_min_m", _NONNEG)
    z_max_m: float = _si("scenario.z_max_m", _POS)
    v_max_mps: float = _si("scenario.v_max_mps", _POS)
    slot_s: float = _si("scenario.slot_s", _POS)
    slots: int = _si("scenario.slots", _count, int)
    p_max_w: float = _si("scenario.p_max_dbm", _POS, dbm_to_w)
    noise_w: float = _si("scenario.noise_dbm", _POS, dbm_to_w)
    beta: float = _si("channel.beta", _POS)
    amplitude: float = _si("channel.amplitude", _POS)
    rician_ug: float = _si("channel.rician_ug_db", _POS, db_to_linear)
    rician_rg: float = _si("channel.rician_rg_db", _POS, db_to_linear)
    pathloss_exp_ug: float = _si("channel.pathloss_exp_ug", _POS)
    pathloss_exp_rg: float = _si("channel.pathloss_exp_rg", _POS)
    energy_model: str = _si("energy.model", _model, str)
    eta: float = _si("energy.eta", _POS)
    v_min_mps: float = _si("energy.v_min_mps", _POS)
    p0_w: float = _si("energy.p0_w", _POS)
    pi_w: float = _si("energy.pi_w", _POS)
    u_tip_mps: float = _si("energy.u_tip_mps", _POS)
    v0_mps: float = _si("energy.v0_mps", _POS)
    d0: float = _si("energy.d0", _POS)
    rho_kgpm3: float = _si("energy.rho_kgpm3", _POS)
    solidity: float = _si("energy.solidity", _POS)
    rotor_area_m2: float = _si("energy.rotor_area_m2", _POS)
    min_rate_bps_hz: float = _si("noma.min_rate_bps_hz", _NONNEG)
    p3_method: str = _si("noma.p3_method", lambda name, v: _choice(name, v, P3_METHODS, "P3 method"), str)
    r_min_bps_hz: float = _si("metrics.r_min_bps_hz", _NONNEG)
    traversal_search: str = _si("traversal.search", lambda name, v: _choice(name, v, SEARCHES, "traversal search"), str)

    # ---------------------------------------------------------------- construction
    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            object.__setattr__(self, f.name, f.metadata["coerce"](f.name, getattr(self, f.name)))
        self._check()

    @classmethod
    def from_yaml(cls, path: str | Path, overrides: Mapping[str, Any] | None = None) -> Scenario:
        """Load and validate a params file (``overrides``: dotted keys applied first).

        Raises
        ------
        ParamError
            On the first bad value; the message names the YAML key and the rule.
        """
        return cls.from_dict(load_params(path, overrides))

    @classmethod
    def from_dict(cls, raw: Mapping[str, Any]) -> Scenario:
        """Build from a raw parameter tree (as in params.yaml); see :meth:`from_yaml`."""
        sections = {name: kind.parse(raw.get(name), name) for name, kind in _SECTIONS.items()}

        def yaml_value(key: str):
            section, leaf = key.split(".")
            return getattr(sections[section], leaf)

        values = {
            f.name: f.metadata["convert"](yaml_value(f.metadata["key"]))
            for f in dataclasses.fields(cls)
            if f.metadata["convert"] is not None
        }
        sc = sections["scenario"]
        if sc.users_xyz_m is not None:
            values["users_xyz"] = np.asarray(sc.users_xyz_m, dtype=float)
        else:
            area = np.asarray(sc.area_m, dtype=float)
            xy = np.random.default_rng(sc.users_seed).uniform(0.0, 1.0, size=(sc.n_users, 2)) * area
            values["users_xyz"] = np.column_stack([xy, np.zeros(sc.n_users)])
        values["spacing_m"] = sc.spacing_wavelengths * (SPEED_OF_LIGHT_MPS / sc.carrier_hz)
        try:
            return cls(**values)
        except ParamError as err:  # a rule of the SI side: name the YAML key the field comes from
            key = next((f.metadata["key"] for f in dataclasses.fields(cls) if f.name == err.key), err.key)
            raise ParamError(key, err.rule) from None

    def replace(self, **fields: Any) -> Scenario:
        """A validated copy with some fields changed (SI units; field names as attributes)."""
        known = {f.name for f in dataclasses.fields(self)}
        for name in fields:
            if name not in known:
                raise ParamError(name, f"unknown Scenario field; known: {sorted(known)}")
        return dataclasses.replace(self, **fields)

    def _check(self) -> None:
        """Cross-field rules; each names the field that breaks it."""
        if self.z_min_m >= self.z_max_m:
            raise ParamError("z_min_m", f"must be < z_max_m (got {self.z_min_m:g} >= {self.z_max_m:g})")
        if self.amplitude > 1:
            raise ParamError("amplitude", f"must be in (0, 1] (got {self.amplitude:g})")
        if not self.inside(self.start_xyz):
            raise ParamError(
                "start_xyz",
                f"start {self.start_xyz.tolist()} lies outside the area "
                f"[0, {self.area_m[0]:g}] x [0, {self.area_m[1]:g}] m",
            )
        if not self.z_min_m <= self.start_xyz[2] <= self.z_max_m:
            raise ParamError(
                "start_xyz",
                f"start altitude {self.start_xyz[2]:g} m outside "
                f"[z_min_m, z_max_m] = [{self.z_min_m:g}, {self.z_max_m:g}] (C6)",
            )
        for name, pts, what in (("users_xyz", self.users_xyz, "user"), ("irs_xyz", self.irs_xyz, "IRS")):
            out = np.flatnonzero(~self.inside(pts))
            if out.size:
                raise ParamError(name, f"{what} {out[0]} at {pts[out[0]].tolist()} lies outside the area")
            low = np.flatnonzero(pts[:, 2] < 0)
            if low.size:
                raise ParamError(name, f"{what} {low[0]} at {pts[low[0]].tolist()} lies below ground (z < 0)")
        for j in range(1, self.n_irs):
            same = np.flatnonzero(np.all(self.irs_xyz[:j] == self.irs_xyz[j], axis=1))
            if same.size:
                raise ParamError("irs_xyz", f"IRS {j} and IRS {same[0]} share the site {self.irs_xyz[j].tolist()}")
        if self.rows < self.n_users:
            raise ParamError(
                "rows",
                f"an IRS may serve all {self.n_users} users but has only "
                f"{self.rows} rows to segment (C3: users per IRS <= rows)",
            )

    # ---------------------------------------------------------------- derived values
    def inside(self, xyz: np.ndarray) -> np.ndarray:
        """Whether points (..., 3) lie over the area (x, y in [0, area_m]), shape (...)."""
        p = np.asarray(xyz, dtype=float)
        return (p[..., 0] >= 0) & (p[..., 0] <= self.area_m[0]) & (p[..., 1] >= 0) & (p[..., 1] <= self.area_m[1])

    @property
    def n_users(self) -> int:
        """N, the number of ground users."""
        return self.users_xyz.shape[0]

    @property
    def n_irs(self) -> int:
        """S, the number of IRSs."""
        return self.irs_xyz.shape[0]

    @property
    def wavelength_m(self) -> float:
        """Carrier wavelength c / f_c (m)."""
        return SPEED_OF_LIGHT_MPS / self.carrier_hz

    @property
    def max_step_m(self) -> float:
        """Longest move in one slot, tau V_max (m), C4."""
        return self.slot_s * self.v_max_mps

    def summary(self) -> str:
        """One line describing the scenario."""
        return (
            f"N={self.n_users} users, S={self.n_irs} IRSs of {self.rows}x{self.cols} elements, "
            f"p_max {w_to_dbm(self.p_max_w):.1f} dBm, noise {w_to_dbm(self.noise_w):.1f} dBm, "
            f"T={self.slots} slots of {self.slot_s:g} s, start {self.start_xyz.tolist()} m, "
            f"energy model '{self.energy_model}'"
        )
