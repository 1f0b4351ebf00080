"""Layer ``planning``: the trajectory-level scheme ``planned`` (beyond the paper), all T positions
at once. Imports ``config``, ``model``, ``solvers`` and ``slot``; not ``learning``.
"""
