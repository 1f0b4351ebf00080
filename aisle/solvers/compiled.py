"""Compiled DPP problems and one guarded way to re-solve them with Clarabel.

:class:`CompiledConic` takes a DPP cvxpy problem built once. cvxpy canonicalises it a single time;
the map from Parameter values to Clarabel's problem data (P, q, A, b) is affine, so it is recorded
once as matrices, and a re-solve is a matrix-vector product plus ``clarabel.DefaultSolver.update``
on a solver kept alive between solves (the sparsity pattern never changes). This removes cvxpy's
per-solve parameter mapping, which on these tiny problems costs as much as Clarabel itself
(docs/benchmarks.md). ``CompiledConic.solve_with_cvxpy`` is the plain cvxpy path, used by the
benchmark for comparison and by the tests as the reference.

Every subproblem of the project goes through :func:`solve`. A status other than optimal, an
exception, or a non-finite value rejects the step: :func:`solve` returns None and the caller keeps
its last feasible point. :class:`SolveStats` counts solves, rejections and time.
"""

from __future__ import annotations

import collections
import dataclasses
import time
import warnings
from typing import Mapping

import cvxpy as cp
import numpy as np
import scipy.sparse as sp

__all__ = ["SolveStats", "CompiledConic", "CachedProblem", "solve"]

_CONSTANT_ID = -1     # cvxpy's id of the constant column in the parameter vector
_FALLBACK_WARNED: list = []   # one warning per process when the fast path cannot be used

#: Clarabel tolerances for every subproblem, both paths. 1e-7 instead of the default 1e-8 saves
#: about two interior-point iterations in twenty; the SCA loops accept a step only if the true
#: objective rises, so the looser tolerance cannot mislead them.
#:
#: Equilibration off: Clarabel keeps the equilibration scaling of the data a solver was built with
#: across ``update()``, so with it on a re-solve depends on every earlier solve of the process (seen:
#: 1e-5 relative in P2 positions, enough to make runs differ between one and two worker processes).
#: Without it an updated solver equals a fresh one bit for bit, so a solve is a function of its data
#: alone. The data are scaled to O(1) already; it costs about 3 more interior-point iterations in 20
#: and no measurable time (docs/benchmarks.md).
CLARABEL_OPTIONS = {"tol_gap_abs": 1e-7, "tol_gap_rel": 1e-7, "tol_feas": 1e-7, "equilibrate_enable": False}


@dataclasses.dataclass
class SolveStats:
    """Counts of subproblem solves.

    Attributes
    ----------
    solves : int
        Calls to the solver.
    rejected : int
        Steps rejected (bad status, exception, non-finite value, or no ascent).
    statuses : Counter
        Outcomes seen (``"exception:<type>"`` for exceptions, ``"nan"`` for non-finite values).
    wall_s : float
        Wall time inside :func:`solve` (s), parameter mapping included.
    solver_s : float
        Time inside Clarabel's solve call (s); the rest of ``wall_s`` is parameter mapping.
    """

    solves: int = 0
    rejected: int = 0
    statuses: collections.Counter = dataclasses.field(default_factory=collections.Counter)
    wall_s: float = 0.0
    solver_s: float = 0.0

    def merge(self, other: "SolveStats") -> None:
        self.solves += other.solves
        self.rejected += other.rejected
        self.statuses.update(other.statuses)
        self.wall_s += other.wall_s
        self.solver_s += other.solver_s

    def reject(self, why: str) -> None:
        self.rejected += 1
        self.statuses[why] += 1


class CompiledConic:
    """A DPP cvxpy problem compiled once, re-solved by Clarabel with updated data.

    Parameters
    ----------
    problem : cvxpy.Problem
        DPP-compliant (asserted); its Variables must carry no attributes (nonneg etc.; write
        those as constraints) so that cvxpy keeps them as they are.
    variables : mapping of name -> cvxpy.Variable
        What :meth:`run` reads back.
    """

    def __init__(self, problem: cp.Problem, variables: Mapping[str, cp.Variable]):
        assert problem.is_dpp(), "problem must be DPP"
        for v in problem.variables():
            if any(v.attributes.get(k) for k in ("nonneg", "nonpos", "pos", "neg", "integer", "boolean")):
                raise ValueError(f"variable {v.name()}: attributes are not supported; use constraints")
        self.problem = problem
        self.variables = dict(variables)
        self.params = {p.name(): p for p in problem.parameters()}
        if len(self.params) != len(problem.parameters()):
            raise ValueError("parameter names must be unique")
        self._pending: dict[str, np.ndarray] = {}
        self._compiled = False
        self._fallback: str | None = None      # why the fast path is off, if it is
        self._solver = None
        self.values: dict[str, np.ndarray] = {}
        self.solve_time_s = 0.0

    def set(self, **values) -> None:
        """Give Parameters new values by name (no cvxpy validation on the fast path)."""
        for name, value in values.items():
            if name not in self.params:
                raise KeyError(f"no parameter {name!r}")
            value = np.asarray(value, dtype=float)
            if value.shape != self.params[name].shape:
                raise ValueError(f"parameter {name!r}: shape {value.shape}, expected {self.params[name].shape}")
            if self._compiled and self._fallback is None:
                col, size = self._cols[name]
                self._theta[col:col + size] = value.ravel(order="F")
            self._pending[name] = value

    def _push_to_cvxpy(self) -> None:
        for name, value in self._pending.items():
            self.params[name].value = value if value.shape else float(value)

    # --------------------------------------------------------------- compilation
    def _compile(self) -> None:
        """Record the data map; if cvxpy's internals are not what it expects, fall back (one warning
        per process) to cvxpy's own cached path, :meth:`solve_with_cvxpy`."""
        missing = sorted(set(self.params) - set(self._pending))
        if missing:
            raise ValueError(f"parameters without a value: {missing}")
        try:
            self._record_map()
        except (AttributeError, ImportError, KeyError, TypeError, ValueError, IndexError, RuntimeError) as exc:
            self._fallback = f"{type(exc).__name__}: {exc}"
            if not _FALLBACK_WARNED:
                _FALLBACK_WARNED.append(True)
                warnings.warn(f"aisle.solvers: cvxpy {cp.__version__} internals differ from those CompiledConic "
                              f"reads ({self._fallback}); solving through cvxpy's cached path instead (slower)",
                              RuntimeWarning, stacklevel=3)
        self._compiled = True

    def _record_map(self) -> None:
        """Record the parameter-to-data map from cvxpy's internals and check it once."""
        import clarabel
        from cvxpy.reductions.solvers.conic_solvers.clarabel_conif import dims_to_solver_cones

        self._push_to_cvxpy()
        data, _, _ = self.problem.get_problem_data(cp.CLARABEL)
        pp = data[cp.settings.PARAM_PROB]
        self._cones = dims_to_solver_cones(data["dims"])
        self._layout = [(pp.id_to_param[pid], col, pp.param_id_to_size[pid])
                        for pid, col in pp.param_id_to_col.items() if pid != _CONSTANT_ID]
        self._theta = np.zeros(pp.total_param_size + 1)
        self._theta[pp.param_id_to_col[_CONSTANT_ID]] = 1.0
        self._cols = {p.name(): (col, size) for p, col, size in self._layout}
        for p, col, size in self._layout:
            self._theta[col:col + size] = np.ravel(self._pending[p.name()], order="F")
        self._has_p = pp.P is not None

        def probe(col: int | None):
            """Problem data at one unit parameter entry (col) or at the constant alone (None)."""
            values = {p.id: np.zeros(p.shape) for p, _, _ in self._layout}
            for p, c0, size in self._layout:
                if col is not None and c0 <= col < c0 + size:
                    flat = np.zeros(size)
                    flat[col - c0] = 1.0
                    values[p.id] = flat.reshape(p.shape, order="F") if p.shape else flat[0]
            out = pp.apply_parameters(id_to_param_value=values, zero_offset=col is not None,
                                      keep_zeros=True, quad_obj=self._has_p)
            if self._has_p:
                p_mat, q, _, a_mat, b = out
                p_mat = sp.csc_matrix(sp.triu(p_mat, format="csc"))
            else:
                q, _, a_mat, b = out
                p_mat = sp.csc_matrix((q.size, q.size))
            a_mat = sp.csc_matrix(-a_mat)      # Clarabel: A x + s = b, s in the cones
            p_mat.sort_indices(); a_mat.sort_indices()
            return p_mat, np.asarray(q, float).ravel(), a_mat, np.asarray(b, float).ravel()

        p0, q0, a0, b0 = probe(None)
        n_theta = self._theta.size
        const_col = pp.param_id_to_col[_CONSTANT_ID]
        self._const_mask = np.zeros(n_theta, bool)
        self._const_mask[const_col] = True
        self._mp = np.zeros((p0.nnz, n_theta)); self._mq = np.zeros((q0.size, n_theta))
        self._ma = np.zeros((a0.nnz, n_theta)); self._mb = np.zeros((b0.size, n_theta))
        for col in range(n_theta):
            if col == const_col:
                pj, qj, aj, bj = p0, q0, a0, b0
            else:
                pj, qj, aj, bj = probe(col)
            if not (np.array_equal(pj.indices, p0.indices) and np.array_equal(pj.indptr, p0.indptr)
                    and np.array_equal(aj.indices, a0.indices) and np.array_equal(aj.indptr, a0.indptr)):
                raise RuntimeError("problem data sparsity changed with the parameters")
            self._mp[:, col], self._mq[:, col] = pj.data, qj
            self._ma[:, col], self._mb[:, col] = aj.data, bj
        self._p_pattern, self._a_pattern = p0, a0
        # self-check at the actual parameter values: the recorded map must give cvxpy's data
        values = {p.id: np.asarray(self._pending[p.name()], float) for p, _, _ in self._layout}
        out = pp.apply_parameters(id_to_param_value=values, keep_zeros=True, quad_obj=self._has_p)
        q_ref, a_ref, b_ref = (out[1], out[3], out[4]) if self._has_p else (out[0], out[2], out[3])
        p_ref = sp.csc_matrix(sp.triu(out[0], format="csc")) if self._has_p else sp.csc_matrix(self._p_pattern.shape)
        a_ref = sp.csc_matrix(-a_ref)
        a_ref.sort_indices()
        a_rec = self._a_pattern.copy()
        a_rec.data = self._ma @ self._theta
        p_rec = self._p_pattern.copy()
        p_rec.data = self._mp @ self._theta
        scale = 1.0 + max(np.abs(a_ref.data).max(initial=0.0), np.abs(b_ref).max(initial=0.0),
                          np.abs(p_ref.data).max(initial=0.0))
        if not (np.allclose(self._mq @ self._theta, np.ravel(q_ref), atol=1e-9 * scale)
                and np.allclose(self._mb @ self._theta, np.ravel(b_ref), atol=1e-9 * scale)
                and abs(a_rec - a_ref).max() <= 1e-9 * scale
                and (p_rec.nnz == 0 and p_ref.nnz == 0 or abs(p_rec - p_ref).max() <= 1e-9 * scale)):
            raise RuntimeError("the recorded parameter-to-data map does not reproduce cvxpy's data")
        self._var_cols = {name: (pp.var_id_to_col[v.id], v.size, v.shape) for name, v in self.variables.items()}
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        settings.presolve_enable = False       # keeps the data-update path open
        for name, value in CLARABEL_OPTIONS.items():
            setattr(settings, name, value)
        self._settings = settings
        self._clarabel = clarabel

    def data_map(self) -> dict:
        """The recorded affine map from Parameter values to Clarabel's data, for callers that
        assemble bigger problems out of this one (:mod:`aisle.planning` chains T one-slot blocks).

        Returns
        -------
        dict
            ``mp``, ``mq``, ``ma``, ``mb``: dense maps, data = map @ theta, for the nonzeros of P (upper
            triangle) and A in the CSC order of ``p_pattern`` and ``a_pattern``, and for q and b;
            ``cones``: Clarabel's cone list; ``cols``: parameter name -> (first column of theta,
            size), values flattened in Fortran order; ``const_col``: theta's constant column (1);
            ``var_cols``: variable name -> (first column of x, size, shape); ``settings``.

        Raises
        ------
        RuntimeError
            If the fast path is off (other cvxpy internals): there is no map to give.
        """
        if not self._compiled:
            self._compile()
        if self._fallback is not None:
            raise RuntimeError(f"no recorded data map ({self._fallback})")
        return {"mp": self._mp, "mq": self._mq, "ma": self._ma, "mb": self._mb, "p_pattern": self._p_pattern,
                "a_pattern": self._a_pattern, "cones": self._cones, "cols": dict(self._cols),
                "const_col": int(np.flatnonzero(self._const_mask)[0]), "var_cols": dict(self._var_cols),
                "settings": self._settings, "n_theta": self._theta.size}

    # --------------------------------------------------------------- solving
    def run(self) -> str:
        """Solve at the current Parameter values; returns a cvxpy status string.

        On "optimal", :attr:`values` holds the variables' values.
        """
        if not self._compiled:
            self._compile()
        if self._fallback is not None:
            return self.solve_with_cvxpy()
        theta = self._theta
        p_data, q, a_data, b = self._mp @ theta, self._mq @ theta, self._ma @ theta, self._mb @ theta
        if self._solver is None:
            p_mat = self._p_pattern.copy(); p_mat.data = p_data
            a_mat = self._a_pattern.copy(); a_mat.data = a_data
            self._solver = self._clarabel.DefaultSolver(p_mat, q, a_mat, b, self._cones, self._settings)
        else:
            self._solver.update(P=p_data, q=q, A=a_data, b=b)
        t0 = time.perf_counter()
        sol = self._solver.solve()
        self.solve_time_s = time.perf_counter() - t0
        status = clarabel_status(sol)
        if status != cp.OPTIMAL:
            return status
        x = np.asarray(sol.x, float)
        self.values = {name: x[c:c + size].reshape(shape, order="F") for name, (c, size, shape) in self._var_cols.items()}
        return cp.OPTIMAL

    def solve_with_cvxpy(self, rebuild: bool = False) -> str:
        """The reference path: ``problem.solve`` through cvxpy (values read back the same way).

        With ``rebuild=True`` a new Problem is made from the same objective and constraints, so
        cvxpy canonicalises it from scratch: the cost of not compiling once.
        """
        self._push_to_cvxpy()
        return _solve_through_cvxpy(self, rebuild)


def clarabel_status(sol) -> str:
    """A Clarabel solution's status as cvxpy's status string (what :func:`solve` checks)."""
    return {"Solved": cp.OPTIMAL, "AlmostSolved": cp.OPTIMAL_INACCURATE, "PrimalInfeasible": cp.INFEASIBLE,
            "DualInfeasible": cp.UNBOUNDED}.get(str(sol.status), cp.SOLVER_ERROR)


def _solve_through_cvxpy(owner, rebuild: bool) -> str:
    """``owner.problem.solve`` with Clarabel (a fresh Problem if ``rebuild``); fills ``owner.values``
    and ``owner.solve_time_s`` as the compiled path does."""
    problem = cp.Problem(owner.problem.objective, owner.problem.constraints) if rebuild else owner.problem
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        problem.solve(solver=cp.CLARABEL, **CLARABEL_OPTIONS)
    stats = problem.solver_stats
    owner.solve_time_s = float(stats.solve_time or 0.0) if stats is not None else 0.0
    if problem.status == cp.OPTIMAL:
        owner.values = {name: np.asarray(v.value, float) for name, v in owner.variables.items()}
    return problem.status


class CachedProblem:
    """A DPP cvxpy problem built once and re-solved through cvxpy's own cached path.

    For problems with too many parameter entries for :class:`CompiledConic`'s dense data map; the
    whole-trajectory problem of :mod:`aisle.planning` uses it as the tests' reference. Same interface:
    :meth:`set`, :meth:`run`, :attr:`values`, :attr:`solve_time_s`, so :func:`solve` takes either.
    """

    def __init__(self, problem: cp.Problem, variables: Mapping[str, cp.Variable]):
        assert problem.is_dpp(), "problem must be DPP"
        self.problem = problem
        self.variables = dict(variables)
        self.params = {p.name(): p for p in problem.parameters()}
        if len(self.params) != len(problem.parameters()):
            raise ValueError("parameter names must be unique")
        self.values: dict[str, np.ndarray] = {}
        self.solve_time_s = 0.0

    def set(self, **values) -> None:
        for name, value in values.items():
            if name not in self.params:
                raise KeyError(f"no parameter {name!r}")
            par = self.params[name]
            value = np.asarray(value, dtype=float)
            if value.shape != par.shape:
                raise ValueError(f"parameter {name!r}: shape {value.shape}, expected {par.shape}")
            par.value = value if value.shape else float(value)

    def run(self) -> str:
        return self.solve_with_cvxpy()

    def solve_with_cvxpy(self, rebuild: bool = False) -> str:
        return _solve_through_cvxpy(self, rebuild)


#: How :func:`solve` calls the solver: "fast" (CompiledConic.run), "cvxpy" (problem.solve with
#: cvxpy's DPP cache) or "rebuild" (a new Problem every solve). The last two exist for the
#: benchmark and the tests.
PATH = {"mode": "fast"}


def _call_solver(compiled: CompiledConic) -> str:
    """Solve and return the status (tests patch this to inject failures)."""
    mode = PATH["mode"]
    if mode == "fast":
        return compiled.run()
    return compiled.solve_with_cvxpy(rebuild=mode == "rebuild")


def solve(compiled: CompiledConic, stats: SolveStats) -> dict | None:
    """Re-solve at the current Parameter values; the variables' values, or None if rejected.

    Parameters
    ----------
    compiled : CompiledConic
    stats : SolveStats
        Updated in place.

    Returns
    -------
    dict of name -> ndarray, or None
    """
    stats.solves += 1
    t0 = time.perf_counter()
    try:
        status = _call_solver(compiled)
    except Exception as exc:   # solver trouble never crashes a run
        status = f"exception:{type(exc).__name__}"
    stats.wall_s += time.perf_counter() - t0
    stats.solver_s += compiled.solve_time_s
    if status != cp.OPTIMAL:
        stats.reject(status)
        return None
    values = {name: np.array(val, dtype=float) for name, val in compiled.values.items()}
    if not all(np.all(np.isfinite(v)) for v in values.values()):
        stats.reject("nan")
        return None
    stats.statuses[status] += 1
    return values
