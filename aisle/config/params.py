"""Scenario: every value of the system model, loaded from ``params.yaml`` and validated.

The YAML file carries dBm/dB at the edge; :class:`Scenario` holds SI units only (W, m, s,
linear ratios). Every bad value raises :class:`ParamError`, whose message names the offending
key (the YAML key for :meth:`Scenario.from_yaml`, the field for :meth:`Scenario.replace`)
and the rule it broke.
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import yaml

__all__ = ["ParamError", "Scenario", "dbm_to_w", "w_to_dbm", "db_to_linear", "load_params", "check_kind",
           "parse_override", "yaml_value"]

#: The energy models of :func:`aisle.energy.flight_power` (SPEC §4).
ENERGY_MODELS = ("paper", "exact")
#: Top-level sections of params.yaml. The first five make the Scenario; the others belong
#: to the learning and planning code and to the notebooks, which read them themselves.
SCENARIO_SECTIONS = ("scenario", "channel", "energy", "noma", "metrics")
OTHER_SECTIONS = ("learning", "planning", "experiments", "figures", "notebooks")

SPEED_OF_LIGHT_MPS = 299_792_458.0


class ParamError(ValueError):
    """A parameter broke a rule. ``key`` names it (dotted YAML key or Scenario field)."""

    def __init__(self, key: str, rule: str):
        self.key = key
        self.rule = rule
        super().__init__(f"{key}: {rule}")


def dbm_to_w(dbm: float) -> float:
    """Convert dBm to W."""
    return 10.0 ** ((dbm - 30.0) / 10.0)


def w_to_dbm(w: float) -> float:
    """Convert W to dBm."""
    return 10.0 * math.log10(w) + 30.0


def db_to_linear(db: float) -> float:
    """Convert a power ratio in dB to linear."""
    return 10.0 ** (db / 10.0)


# --------------------------------------------------------------------------------------
# YAML schema: section -> key -> kind. Kinds are checked before any conversion.
# --------------------------------------------------------------------------------------
_REAL, _POS, _NONNEG, _INT_POS, _INT_NONNEG = "real", "pos", "nonneg", "int_pos", "int_nonneg"
_XY_POS, _XYZ, _XYZ_LIST, _XYZ_LIST_OR_NULL = "xy_pos", "xyz", "xyz_list", "xyz_list_or_null"
_PROB, _UNIT, _BOOL, _STR, _INT_POS_LIST = "prob", "unit", "bool", "str", "int_pos_list"
_ENUM_ENERGY = "enum(energy model):" + "|".join(ENERGY_MODELS)

_SCHEMA: dict[str, dict[str, str]] = {
    "scenario": {
        "area_m": _XY_POS, "n_users": _INT_POS, "users_seed": _INT_NONNEG,
        "users_xyz_m": _XYZ_LIST_OR_NULL, "irs_xyz_m": _XYZ_LIST, "rows": _INT_POS,
        "cols": _INT_POS, "carrier_hz": _POS, "spacing_wavelengths": _POS,
        "start_xyz_m": _XYZ, "z_min_m": _NONNEG, "z_max_m": _POS, "v_max_mps": _POS,
        "slot_s": _POS, "slots": _INT_POS, "p_max_dbm": _REAL, "noise_dbm": _REAL,
    },
    "channel": {
        "beta": _POS, "amplitude": _POS, "rician_ug_db": _REAL, "rician_rg_db": _REAL,
        "pathloss_exp_ug": _POS, "pathloss_exp_rg": _POS,
    },
    "energy": {
        "model": _ENUM_ENERGY, "eta": _POS, "v_min_mps": _POS, "p0_w": _POS, "pi_w": _POS,
        "u_tip_mps": _POS, "v0_mps": _POS, "d0": _POS, "rho_kgpm3": _POS, "solidity": _POS,
        "rotor_area_m2": _POS,
    },
    "noma": {"min_rate_bps_hz": _NONNEG},
    "metrics": {"r_min_bps_hz": _NONNEG},
}


def _is_real(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _is_int(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


def check_kind(key: str, kind: str, x: Any) -> None:
    """Raise ParamError if raw YAML value ``x`` is not of ``kind``.

    Kinds: ``real``, ``pos`` (> 0), ``nonneg``, ``int_pos``, ``int_nonneg``, ``xy_pos``, ``xyz``,
    ``xyz_list``, ``prob`` (in (0, 1)), ``unit`` (in [0, 1]), ``bool``, ``str`` (non-empty),
    ``int_pos_list`` (non-empty list of integers >= 1), ``int_nonneg_list``, ``real_list``,
    ``str_list``, ``mapping``, ``enum(what):a|b|c``; a kind ending in
    ``_or_null`` also admits null.
    """
    if kind.endswith("_or_null"):
        if x is None:
            return
        kind = kind[: -len("_or_null")]
    if kind.startswith("enum"):
        label, _, choices = kind[4:].partition(":")
        choices = choices.split("|")
        if not (isinstance(x, str) and x in choices):
            raise ParamError(key, f"unknown {label.strip('()') or 'value'} {x!r}; choose one of {choices}")
    elif kind in (_REAL, _POS, _NONNEG, _PROB, _UNIT):
        if not _is_real(x):
            raise ParamError(key, f"must be a finite number (got {x!r})")
        rule = {_POS: (x > 0, "> 0"), _NONNEG: (x >= 0, ">= 0"), _PROB: (0 < x < 1, "in (0, 1)"),
                _UNIT: (0 <= x <= 1, "in [0, 1]")}.get(kind)
        if rule is not None and not rule[0]:
            raise ParamError(key, f"must be {rule[1]} (got {x!r})")
    elif kind in (_INT_POS, _INT_NONNEG):
        if not _is_int(x):
            raise ParamError(key, f"must be an integer (got {x!r})")
        if x < (1 if kind == _INT_POS else 0):
            raise ParamError(key, f"must be >= {1 if kind == _INT_POS else 0} (got {x!r})")
    elif kind == _XY_POS:
        if not (isinstance(x, list) and len(x) == 2 and all(_is_real(v) and v > 0 for v in x)):
            raise ParamError(key, f"must be a list of two numbers > 0 (got {x!r})")
    elif kind == _XYZ:
        if not (isinstance(x, list) and len(x) == 3 and all(_is_real(v) for v in x)):
            raise ParamError(key, f"must be a list [x, y, z] of three finite numbers (got {x!r})")
    elif kind == _XYZ_LIST:
        ok = (isinstance(x, list) and len(x) > 0 and all(
            isinstance(p, list) and len(p) == 3 and all(_is_real(v) for v in p) for p in x))
        if not ok:
            raise ParamError(key, f"must be a non-empty list of [x, y, z] points (got {x!r})")
    elif kind == _BOOL:
        if not isinstance(x, bool):
            raise ParamError(key, f"must be true or false (got {x!r})")
    elif kind == _STR:
        if not (isinstance(x, str) and x):
            raise ParamError(key, f"must be a non-empty string (got {x!r})")
    elif kind == _INT_POS_LIST:
        if not (isinstance(x, list) and x and all(_is_int(v) and v >= 1 for v in x)):
            raise ParamError(key, f"must be a non-empty list of integers >= 1 (got {x!r})")
    elif kind == "int_nonneg_list":
        if not (isinstance(x, list) and x and all(_is_int(v) and v >= 0 for v in x)):
            raise ParamError(key, f"must be a non-empty list of integers >= 0 (got {x!r})")
    elif kind == "real_list":
        if not (isinstance(x, list) and x and all(_is_real(v) for v in x)):
            raise ParamError(key, f"must be a non-empty list of finite numbers (got {x!r})")
    elif kind == "str_list":
        if not (isinstance(x, list) and x and all(isinstance(v, str) and v for v in x)):
            raise ParamError(key, f"must be a non-empty list of names (got {x!r})")
    elif kind == "mapping":
        if not isinstance(x, dict):
            raise ParamError(key, f"must be a mapping (got {x!r})")
    else:  # pragma: no cover - schema bug
        raise AssertionError(kind)


def check_section(section: str, body: Any, schema: Mapping[str, Any]) -> None:
    """Check one (possibly nested) params section against ``schema`` (key -> kind or sub-schema):
    unknown keys, missing keys (a ``_or_null`` key may be left out) and each value's kind."""
    if not isinstance(body, Mapping):
        raise ParamError(section, "must be a mapping" if body is not None else "missing section")
    for key in body:
        if key not in schema:
            raise ParamError(f"{section}.{key}", f"unknown key; known: {sorted(schema)}")
    for key, kind in schema.items():
        dotted = f"{section}.{key}"
        if isinstance(kind, Mapping):
            if key not in body:
                raise ParamError(dotted, "missing section")
            check_section(dotted, body[key], kind)
        elif key not in body:
            if not kind.endswith("_or_null"):
                raise ParamError(dotted, "missing key")
        else:
            check_kind(dotted, kind, body[key])


# Scenario field -> the YAML key it comes from (used to name keys in from_yaml errors).
_FIELD_KEY = {
    "area_m": "scenario.area_m", "users_xyz": "scenario.users_xyz_m",
    "irs_xyz": "scenario.irs_xyz_m", "rows": "scenario.rows", "cols": "scenario.cols",
    "carrier_hz": "scenario.carrier_hz", "spacing_m": "scenario.spacing_wavelengths",
    "start_xyz": "scenario.start_xyz_m", "z_min_m": "scenario.z_min_m",
    "z_max_m": "scenario.z_max_m", "v_max_mps": "scenario.v_max_mps",
    "slot_s": "scenario.slot_s", "slots": "scenario.slots", "p_max_w": "scenario.p_max_dbm",
    "noise_w": "scenario.noise_dbm", "beta": "channel.beta", "amplitude": "channel.amplitude",
    "rician_ug": "channel.rician_ug_db", "rician_rg": "channel.rician_rg_db",
    "pathloss_exp_ug": "channel.pathloss_exp_ug", "pathloss_exp_rg": "channel.pathloss_exp_rg",
    "energy_model": "energy.model", "min_rate_bps_hz": "noma.min_rate_bps_hz",
    "r_min_bps_hz": "metrics.r_min_bps_hz",
}
for _k in ("eta", "v_min_mps", "p0_w", "pi_w", "u_tip_mps", "v0_mps", "d0", "rho_kgpm3",
           "solidity", "rotor_area_m2"):
    _FIELD_KEY[_k] = f"energy.{_k}"


class _Loader(yaml.SafeLoader):
    """SafeLoader that also reads YAML 1.2 floats such as ``2.4e9`` (PyYAML's 1.1 rules want ``2.4e+9``)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                   |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                   |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                   |[-+]?\.(?:inf|Inf|INF)
                   |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))


def yaml_value(text: str) -> Any:
    """Read one value as YAML, as params.yaml would (``2.4e9`` is a number, ``[1, 2]`` a list,
    ``null`` None, anything else that parses a string)."""
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError:
        return text


def parse_override(item: str) -> tuple[str, Any]:
    """Split a ``key=value`` command-line override; the value is read by :func:`yaml_value`.

    Raises
    ------
    ParamError
        If there is no ``=`` or the key is empty (the message names the item).
    """
    key, sep, value = item.partition("=")
    key = key.strip()
    if not sep or not key:
        raise ParamError(item, "an override must read key=value (e.g. scenario.slots=50)")
    return key, yaml_value(value.strip())


def load_params(path: str | Path, overrides: Mapping[str, Any] | None = None) -> dict:
    """Read a params file and apply dotted-key overrides; check the known sections' shape.

    Parameters
    ----------
    path : str or Path
        YAML file.
    overrides : mapping, optional
        Dotted keys to values, e.g. ``{"scenario.p_max_dbm": 30}``. Each key must exist.

    Returns
    -------
    dict
        The raw parameter tree (dBm/dB units as in the file).
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ParamError(str(path), f"cannot read file ({exc.strerror})") from None
    try:
        raw = yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        line = getattr(getattr(exc, "problem_mark", None), "line", None)
        where = f" at line {line + 1}" if line is not None else ""
        raise ParamError(str(path), f"not valid YAML{where}") from None
    if not isinstance(raw, dict):
        raise ParamError(str(path), "must be a mapping of sections")
    for section, body in raw.items():
        if section not in SCENARIO_SECTIONS + OTHER_SECTIONS:
            raise ParamError(str(section), f"unknown section; known: {list(SCENARIO_SECTIONS + OTHER_SECTIONS)}")
        if not isinstance(body, dict):
            raise ParamError(str(section), "must be a mapping")
    for dotted, value in (overrides or {}).items():
        node = raw
        parts = str(dotted).split(".")
        for part in parts[:-1]:
            if not isinstance(node.get(part), dict):
                raise ParamError(dotted, "unknown key (override)")
            node = node[part]
        if parts[-1] not in node:
            raise ParamError(dotted, "unknown key (override)")
        node[parts[-1]] = value
    return raw


@dataclasses.dataclass(frozen=True, eq=False)
class Scenario:
    """The system model's values, SI units throughout (SPEC §1).

    Build it with :meth:`from_yaml`; derive variants with :meth:`replace`. Both validate.
    Array fields are read-only copies.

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
        Flight-power model (SPEC §4).
    eta : float
        Power-amplifier factor.
    v_min_mps : float
        Speed floor of the paper energy model (m/s).
    p0_w, pi_w, u_tip_mps, v0_mps, d0, rho_kgpm3, solidity, rotor_area_m2 : float
        Rotary-wing constants (Zeng, Xu, Zhang 2019).
    min_rate_bps_hz : float
        Per-user rate floor of P3 (0 = the paper).
    r_min_bps_hz : float
        Effective-throughput threshold R_min.
    """

    area_m: np.ndarray
    users_xyz: np.ndarray
    irs_xyz: np.ndarray
    rows: int
    cols: int
    carrier_hz: float
    spacing_m: float
    start_xyz: np.ndarray
    z_min_m: float
    z_max_m: float
    v_max_mps: float
    slot_s: float
    slots: int
    p_max_w: float
    noise_w: float
    beta: float
    amplitude: float
    rician_ug: float
    rician_rg: float
    pathloss_exp_ug: float
    pathloss_exp_rg: float
    energy_model: str
    eta: float
    v_min_mps: float
    p0_w: float
    pi_w: float
    u_tip_mps: float
    v0_mps: float
    d0: float
    rho_kgpm3: float
    solidity: float
    rotor_area_m2: float
    min_rate_bps_hz: float
    r_min_bps_hz: float

    # ---------------------------------------------------------------- construction
    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            object.__setattr__(self, f.name, _coerce_field(f.name, getattr(self, f.name)))
        _check_scenario(self)

    @classmethod
    def from_yaml(cls, path: str | Path, overrides: Mapping[str, Any] | None = None) -> "Scenario":
        """Load and validate a params file.

        Parameters
        ----------
        path : str or Path
            The YAML file (``params.yaml``).
        overrides : mapping, optional
            Dotted keys to values applied before validation, e.g. ``{"scenario.p_max_dbm": 30}``.

        Raises
        ------
        ParamError
            On the first bad value; the message names the YAML key and the rule.
        """
        return cls.from_dict(load_params(path, overrides))

    @classmethod
    def from_dict(cls, raw: Mapping[str, Any]) -> "Scenario":
        """Build from a raw parameter tree (as in params.yaml); see :meth:`from_yaml`."""
        for section in SCENARIO_SECTIONS:
            check_section(section, raw.get(section), _SCHEMA[section])
        sc, ch, en = raw["scenario"], raw["channel"], raw["energy"]
        area = np.asarray(sc["area_m"], dtype=float)
        if sc.get("users_xyz_m") is not None:
            users = np.asarray(sc["users_xyz_m"], dtype=float)
            if len(users) != sc["n_users"]:
                raise ParamError("scenario.users_xyz_m",
                                 f"holds {len(users)} users but scenario.n_users is {sc['n_users']}")
        else:
            rng = np.random.default_rng(sc["users_seed"])
            xy = rng.uniform(0.0, 1.0, size=(sc["n_users"], 2)) * area
            users = np.column_stack([xy, np.zeros(sc["n_users"])])
        wavelength = SPEED_OF_LIGHT_MPS / sc["carrier_hz"]
        fields = dict(
            area_m=area, users_xyz=users, irs_xyz=np.asarray(sc["irs_xyz_m"], dtype=float),
            rows=sc["rows"], cols=sc["cols"], carrier_hz=float(sc["carrier_hz"]),
            spacing_m=float(sc["spacing_wavelengths"]) * wavelength,
            start_xyz=np.asarray(sc["start_xyz_m"], dtype=float), z_min_m=sc["z_min_m"],
            z_max_m=sc["z_max_m"], v_max_mps=sc["v_max_mps"], slot_s=sc["slot_s"],
            slots=sc["slots"], p_max_w=dbm_to_w(sc["p_max_dbm"]),
            noise_w=dbm_to_w(sc["noise_dbm"]), beta=ch["beta"], amplitude=ch["amplitude"],
            rician_ug=db_to_linear(ch["rician_ug_db"]), rician_rg=db_to_linear(ch["rician_rg_db"]),
            pathloss_exp_ug=ch["pathloss_exp_ug"], pathloss_exp_rg=ch["pathloss_exp_rg"],
            energy_model=en["model"], eta=en["eta"], v_min_mps=en["v_min_mps"], p0_w=en["p0_w"],
            pi_w=en["pi_w"], u_tip_mps=en["u_tip_mps"], v0_mps=en["v0_mps"], d0=en["d0"],
            rho_kgpm3=en["rho_kgpm3"], solidity=en["solidity"], rotor_area_m2=en["rotor_area_m2"],
            min_rate_bps_hz=raw["noma"]["min_rate_bps_hz"],
            r_min_bps_hz=raw["metrics"]["r_min_bps_hz"],
        )
        try:
            return cls(**fields)
        except ParamError as err:
            raise ParamError(_FIELD_KEY.get(err.key, err.key), err.rule) from None

    def replace(self, **fields: Any) -> "Scenario":
        """A validated copy with some fields changed (SI units; field names as attributes)."""
        known = {f.name for f in dataclasses.fields(self)}
        for name in fields:
            if name not in known:
                raise ParamError(name, f"unknown Scenario field; known: {sorted(known)}")
        return dataclasses.replace(self, **fields)

    # ---------------------------------------------------------------- derived values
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
        return (f"N={self.n_users} users, S={self.n_irs} IRSs of {self.rows}x{self.cols} elements, "
                f"p_max {w_to_dbm(self.p_max_w):.1f} dBm, noise {w_to_dbm(self.noise_w):.1f} dBm, "
                f"T={self.slots} slots of {self.slot_s:g} s, start {self.start_xyz.tolist()} m, "
                f"energy model '{self.energy_model}'")


# Field kinds for coercion and per-field rules (SI values).
_ARRAY_SHAPES = {"area_m": (2,), "users_xyz": (None, 3), "irs_xyz": (None, 3), "start_xyz": (3,)}
_INT_FIELDS = {"rows", "cols", "slots"}
_NONNEG_FIELDS = {"z_min_m", "min_rate_bps_hz", "r_min_bps_hz"}


def _coerce_field(name: str, value: Any) -> Any:
    if name in _ARRAY_SHAPES:
        try:
            arr = np.array(value, dtype=float)
        except (TypeError, ValueError):
            raise ParamError(name, f"must be numeric (got {value!r})") from None
        shape = _ARRAY_SHAPES[name]
        if arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape)):
            want = "(" + ", ".join("n" if s is None else str(s) for s in shape) + ")"
            raise ParamError(name, f"must have shape {want} (got {arr.shape})")
        if arr.size == 0:
            raise ParamError(name, "must not be empty")
        if not np.all(np.isfinite(arr)):
            raise ParamError(name, "must be finite")
        arr.setflags(write=False)
        return arr
    if name == "energy_model":
        if value not in ENERGY_MODELS:
            raise ParamError(name, f"unknown energy model {value!r}; choose one of {list(ENERGY_MODELS)}")
        return value
    if name in _INT_FIELDS:
        if not (_is_int(value) or (isinstance(value, np.integer))):
            raise ParamError(name, f"must be an integer (got {value!r})")
        if value < 1:
            raise ParamError(name, f"must be >= 1 (got {value!r})")
        return int(value)
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise ParamError(name, f"must be a number (got {value!r})")
    value = float(value)
    if not math.isfinite(value):
        raise ParamError(name, f"must be finite (got {value!r})")
    if name in _NONNEG_FIELDS:
        if value < 0:
            raise ParamError(name, f"must be >= 0 (got {value!r})")
    elif value <= 0:
        raise ParamError(name, f"must be > 0 (got {value!r})")
    return value


def _check_scenario(s: Scenario) -> None:
    """Cross-field rules; each names the field that breaks it."""
    if s.z_min_m >= s.z_max_m:
        raise ParamError("z_min_m", f"must be < z_max_m (got {s.z_min_m:g} >= {s.z_max_m:g})")
    if s.amplitude > 1:
        raise ParamError("amplitude", f"must be in (0, 1] (got {s.amplitude:g})")

    def inside(p: np.ndarray) -> np.ndarray:
        return (p[..., 0] >= 0) & (p[..., 0] <= s.area_m[0]) & (p[..., 1] >= 0) & (p[..., 1] <= s.area_m[1])

    if not inside(s.start_xyz):
        raise ParamError("start_xyz", f"start {s.start_xyz.tolist()} lies outside the area "
                                      f"[0, {s.area_m[0]:g}] x [0, {s.area_m[1]:g}] m")
    if not s.z_min_m <= s.start_xyz[2] <= s.z_max_m:
        raise ParamError("start_xyz", f"start altitude {s.start_xyz[2]:g} m outside "
                                      f"[z_min_m, z_max_m] = [{s.z_min_m:g}, {s.z_max_m:g}] (C6)")
    for name, pts, what in (("users_xyz", s.users_xyz, "user"), ("irs_xyz", s.irs_xyz, "IRS")):
        out = np.flatnonzero(~inside(pts))
        if out.size:
            raise ParamError(name, f"{what} {out[0]} at {pts[out[0]].tolist()} lies outside the area")
        low = np.flatnonzero(pts[:, 2] < 0)
        if low.size:
            raise ParamError(name, f"{what} {low[0]} at {pts[low[0]].tolist()} lies below ground (z < 0)")
    if s.rows < s.n_users:
        raise ParamError("rows", f"an IRS may serve all {s.n_users} users but has only "
                                 f"{s.rows} rows to segment (C3: users per IRS <= rows)")
