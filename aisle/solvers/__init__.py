"""Layer ``solvers``: DPP cvxpy problems compiled once and re-solved by Clarabel, the cvxpy reference
path beside them, and the guard that turns solver trouble into a rejected step.

Knows nothing of the model: imports only ``config``.
"""
