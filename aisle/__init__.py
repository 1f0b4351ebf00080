"""AISLE workbench: multi-IRS assisted UAV NOMA downlink (IEEE TWC 2024), reference implementation.

The package is layered; each layer is a folder and imports only from the layers below it
(docs/architecture.md; ``tests/test_layers.py`` checks it):

``config`` (params.yaml, typed) -> ``model`` (eqs. 1-16, C1-C11) -> ``solvers`` (compiled conic
problems) -> ``slot`` (P2, P3, one slot, the traversal) -> ``learning`` and ``planning`` ->
``schemes`` -> ``analysis`` -> ``experiments`` -> ``cli``.

Importing the package first puts the process in the numeric mode (:mod:`aisle.numeric`): before
anything here loads NumPy, torch or numba.
"""

from . import numeric

numeric.enter()

from .config import ParamError, Scenario, dbm_to_w, w_to_dbm  # noqa: E402  (after the numeric mode)

__all__ = ["Scenario", "ParamError", "dbm_to_w", "w_to_dbm"]
__version__ = "0.1.0"
