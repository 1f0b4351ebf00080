"""Layer ``config``: every section of params.yaml as typed, validated values.

Holds the :class:`Scenario` (the system model's values in SI units), the learning, planning and
experiments sections, the YAML reader with dotted-key overrides, and :class:`ParamError` (every
bad value names its key). Imports nothing else of the package: every other layer may import it.
"""

from .learning import DQNConfig, IQConfig, LearningConfig
from .params import (ParamError, Scenario, check_kind, check_section, db_to_linear, dbm_to_w, load_params,
                     parse_override, w_to_dbm, yaml_value)
from .planning import PlanningConfig

__all__ = ["ParamError", "Scenario", "LearningConfig", "IQConfig", "DQNConfig", "PlanningConfig", "load_params",
           "parse_override", "yaml_value", "check_kind", "check_section", "dbm_to_w", "w_to_dbm", "db_to_linear"]
