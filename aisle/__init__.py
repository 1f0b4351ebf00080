"""AISLE workbench: multi-IRS assisted UAV NOMA downlink (IEEE TWC 2024), reference implementation.

Modules, one per physical concept: :mod:`aisle.config` (the Scenario), :mod:`aisle.channel`
(eqs. 1-12), :mod:`aisle.noma` (eq. 13, C7-C9), :mod:`aisle.energy` (eq. 15, EE),
:mod:`aisle.verify` (C1-C11), :mod:`aisle.association` (the association set).
"""

from . import association, channel, energy, noma, verify
from .config import ParamError, Scenario, dbm_to_w, w_to_dbm

__all__ = ["Scenario", "ParamError", "dbm_to_w", "w_to_dbm", "channel", "noma", "energy",
           "verify", "association"]
__version__ = "0.1.0"
