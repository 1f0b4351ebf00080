"""Layer ``config``: every section of params.yaml as typed, validated values.

- :mod:`~aisle.config.fields`: the declarative field kinds and :class:`Section`, the base of every
  section; :class:`ParamError` (every bad value names its dotted key);
- :mod:`~aisle.config.loading`: the YAML reader and dotted-key overrides;
- :mod:`~aisle.config.scenario`: :class:`Scenario`, the system model's values in SI units;
- :mod:`~aisle.config.learning`, :mod:`~aisle.config.planning`: the learning and planning sections;
- :mod:`~aisle.config.schemes`: the schemes compared, as declarations;
- :mod:`~aisle.config.solver`: the solver mode of a process.

:func:`load_configs` reads a file (or a tree) once into all of them. Imports nothing else of the
package: every other layer may import it.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .fields import ParamError, Section
from .learning import DDPGConfig, DQNConfig, IQConfig, LearningConfig
from .loading import SECTIONS, apply_overrides, load_params, parse_override, yaml_value
from .planning import PlanningConfig
from .scenario import Scenario, db_to_linear, dbm_to_w, w_to_dbm
from .schemes import SCHEMES, SchemeSpec
from .solver import MODES, solver_mode

__all__ = [
    "ParamError",
    "Section",
    "Scenario",
    "SCHEMES",
    "SchemeSpec",
    "MODES",
    "solver_mode",
    "LearningConfig",
    "IQConfig",
    "DQNConfig",
    "DDPGConfig",
    "PlanningConfig",
    "Configs",
    "load_configs",
    "tuned_overrides",
    "load_params",
    "apply_overrides",
    "parse_override",
    "yaml_value",
    "SECTIONS",
    "dbm_to_w",
    "w_to_dbm",
    "db_to_linear",
]


@dataclasses.dataclass(frozen=True)
class Configs:
    """A params file read once: the raw tree (as written, dBm and dB, overrides applied) and the
    typed configs built from it.

    Attributes
    ----------
    raw : dict
    scenario : Scenario
    learning : LearningConfig
    planning : PlanningConfig
    """

    raw: dict
    scenario: Scenario
    learning: LearningConfig
    planning: PlanningConfig


def load_configs(source: str | Path | Mapping, overrides: Mapping[str, Any] | None = None) -> Configs:
    """Read params (a YAML file, or a tree already read) with dotted-key overrides into
    :class:`Configs`; the one way every entry point (CLI, pipeline, notebooks) builds its configs.

    Raises
    ------
    ParamError
        On the first bad value, naming its key.
    """
    raw = apply_overrides(source, overrides) if isinstance(source, Mapping) else load_params(source, overrides)
    scenario = Scenario.from_dict(raw)
    learning = LearningConfig.from_dict(raw, scenario)
    for scheme in learning.tuned:  # every scheme's tuned values are valid values of their keys
        try:
            LearningConfig.from_dict(apply_overrides(raw, tuned_overrides(raw, scheme)), scenario)
        except ParamError as err:
            raise ParamError(f"learning.tuned.{scheme}.{err.key.removeprefix('learning.')}", err.rule) from None
    return Configs(raw, scenario, learning, PlanningConfig.from_dict(raw))


def tuned_overrides(raw: Mapping, scheme: str) -> dict:
    """The dotted overrides (``learning.<key>``) that ``learning.tuned.<scheme>`` sets: what a run of
    ``scheme`` applies before its profile's, reading's and point's own overrides. Empty for a
    scheme with no entry."""
    entry = ((raw.get("learning") or {}).get("tuned") or {}).get(scheme) or {}
    return {f"learning.{k}": v for k, v in entry.items()}
