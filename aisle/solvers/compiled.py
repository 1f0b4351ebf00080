"""Compiled DPP problems and one guarded way to re-solve them with Clarabel.

Every subproblem of the project is a DPP cvxpy problem built once, with every number a Parameter,
and re-solved with new values (:class:`ParametricProblem` is the registry of those Parameters that
every solvable problem shares). Three ways to solve one, chosen by ``mode`` (``"fast"``, the
default, is ``"compiled"`` here; P2 has a faster path of its own, :mod:`aisle.slot.kernels`):

``"compiled"`` (:class:`CompiledConic`)
    cvxpy canonicalises the problem a single time; the map from Parameter values to Clarabel's data
    (P, q, A, b) is affine, so it is recorded once as matrices, and a re-solve is four matrix-vector
    products and ``clarabel.DefaultSolver.update`` on a solver kept alive (the sparsity never
    changes). This removes cvxpy's per-solve mapping, which on these small problems costs as much as
    Clarabel itself (docs/benchmarks.md).
``"cvxpy"``
    ``problem.solve`` through cvxpy's own DPP cache: the reference path.
``"rebuild"``
    a new Problem every solve: what not compiling once costs.

The fast path reads cvxpy and Clarabel internals. It is guarded: at compilation it checks the
recorded map against cvxpy's public ``get_problem_data`` at the current values, and if anything it
reads is missing or differs (an internal renamed, a solver without ``update``, a status string it
does not know) the problem falls back, with one warning per process, to the cvxpy path. The
environment variable ``AISLE_SOLVER_MODE`` sets the default mode of a process (CI runs the test
suite once with ``AISLE_SOLVER_MODE=cvxpy``).

:func:`solve` is the one entry: a status other than optimal, an exception or a non-finite value
rejects the step (it returns None and the caller keeps its last feasible point), and
:class:`SolveStats` counts solves, rejections and time.
"""

from __future__ import annotations

import collections
import dataclasses
import time
import warnings
from collections.abc import Mapping

import cvxpy as cp
import numpy as np
import scipy.sparse as sp

from ..config.solver import MODES, solver_mode

__all__ = [
    "SolveStats",
    "ParametricProblem",
    "CompiledConic",
    "CachedProblem",
    "solve",
    "call_solver",
    "clarabel_status",
    "clarabel_settings",
    "MODES",
    "default_mode",
    "CLARABEL_OPTIONS",
    "CLARABEL_STATUS",
    "WARNED",
]

#: The ways a convex step can be solved (see the module docstring). ``fast`` is the fastest path a
#: problem has: for P2 its compiled kernel (:mod:`aisle.slot.kernels`), for every other problem
#: ``compiled``.

#: Clarabel tolerances for every subproblem, every path. 1e-7 instead of the default 1e-8 saves
#: about two interior-point iterations in twenty; the SCA loops accept a step only if the true
#: objective rises, so the looser tolerance cannot mislead them.
#:
#: Equilibration off: Clarabel keeps the equilibration scaling of the data a solver was built with
#: across ``update()``, so with it on a re-solve depends on every earlier solve of the process (seen:
#: 1e-5 relative in P2 positions, enough to make runs differ between one and two worker processes).
#: Without it an updated solver equals a fresh one bit for bit, so a solve is a function of its data
#: alone. The data are scaled to O(1) already; it costs about 3 more interior-point iterations in 20
#: and no measurable time (docs/benchmarks.md).
#:
#: The direct solver QDLDL on every problem: Clarabel's default (``auto``) moves to faer on larger
#: ones (the planner's chained problem), and faer picks its CPU code at run time, with no setting to
#: pin it; QDLDL's plain loops give the same bits on any x86-64 CPU (the numeric mode,
#: :mod:`aisle.numeric`, reads this setting back).
CLARABEL_OPTIONS = {
    "tol_gap_abs": 1e-7,
    "tol_gap_rel": 1e-7,
    "tol_feas": 1e-7,
    "equilibrate_enable": False,
    "direct_solve_method": "qdldl",
}

#: Clarabel's status strings and the cvxpy status each stands for.
CLARABEL_STATUS = {
    "Solved": cp.OPTIMAL,
    "AlmostSolved": cp.OPTIMAL_INACCURATE,
    "PrimalInfeasible": cp.INFEASIBLE,
    "DualInfeasible": cp.UNBOUNDED,
    "AlmostPrimalInfeasible": cp.INFEASIBLE_INACCURATE,
    "AlmostDualInfeasible": cp.UNBOUNDED_INACCURATE,
    "MaxIterations": cp.USER_LIMIT,
    "MaxTime": cp.USER_LIMIT,
    "NumericalError": cp.SOLVER_ERROR,
    "InsufficientProgress": cp.SOLVER_ERROR,
    "CallbackTerminated": cp.USER_LIMIT,
}
#: The reasons a fallback warning was given for in this process (one warning each).
WARNED: set = set()


def default_mode() -> str:
    """The mode of this process (:func:`aisle.config.solver_mode`)."""
    return solver_mode()


def _warn_once(reason: str, message: str) -> None:
    if reason not in WARNED:
        WARNED.add(reason)
        warnings.warn(message, RuntimeWarning, stacklevel=4)


def clarabel_status(sol) -> str | None:
    """A Clarabel solution's status as cvxpy's status string (None: a status this module does not
    know, which makes the caller fall back)."""
    return CLARABEL_STATUS.get(str(sol.status).split(".")[-1])


def clarabel_settings(**overrides):
    """Clarabel settings for every subproblem (:data:`CLARABEL_OPTIONS`, presolve off so that the
    data-update path stays open), with ``overrides``."""
    import clarabel

    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.presolve_enable = False
    for name, value in {**CLARABEL_OPTIONS, **overrides}.items():
        setattr(settings, name, value)
    return settings


#: Clarabel outcomes retried once with equilibration (:meth:`CompiledConic._retry_equilibrated`).
RETRY_STATUSES = (cp.SOLVER_ERROR, cp.OPTIMAL_INACCURATE)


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
    retried : int
        Solves that stalled and were solved again with Clarabel's equilibration on (counted in
        ``solves`` once).
    """

    solves: int = 0
    rejected: int = 0
    statuses: collections.Counter = dataclasses.field(default_factory=collections.Counter)
    wall_s: float = 0.0
    solver_s: float = 0.0
    retried: int = 0

    def merge(self, other: SolveStats) -> None:
        self.solves += other.solves
        self.rejected += other.rejected
        self.statuses.update(other.statuses)
        self.wall_s += other.wall_s
        self.solver_s += other.solver_s
        self.retried += other.retried

    def reject(self, why: str) -> None:
        self.rejected += 1
        self.statuses[why] += 1


class ParametricProblem:
    """What every solvable problem shares: named Parameters to :meth:`set`, a :meth:`run` that
    solves at their current values and returns a cvxpy status string, the variables' :attr:`values`
    after an optimal solve, and :attr:`solve_time_s` of the last solve.

    Parameters
    ----------
    params : mapping of name -> shape
        The Parameters and the shape each value must have.
    """

    def __init__(self, params: Mapping[str, tuple]):
        self.shapes = dict(params)
        self.values: dict[str, np.ndarray] = {}
        self.solve_time_s = 0.0

    def _value(self, name: str, value) -> np.ndarray:
        if name not in self.shapes:
            raise KeyError(f"no parameter {name!r}")
        value = np.asarray(value, dtype=float)
        if value.shape != self.shapes[name]:
            raise ValueError(f"parameter {name!r}: shape {value.shape}, expected {self.shapes[name]}")
        return value

    def set(self, **values) -> None:
        """Give Parameters new values by name."""
        for name, value in values.items():
            self._store(name, self._value(name, value))

    def _store(self, name: str, value: np.ndarray) -> None:  # pragma: no cover - every subclass overrides it
        raise NotImplementedError

    def run(self, mode: str = "fast") -> str:  # pragma: no cover - every subclass overrides it
        raise NotImplementedError


class _CvxpyProblem(ParametricProblem):
    """A DPP cvxpy problem and its Parameters; solved through cvxpy (modes ``cvxpy``, ``rebuild``)."""

    def __init__(self, problem: cp.Problem, variables: Mapping[str, cp.Variable], options: Mapping | None = None):
        if not problem.is_dpp():
            raise ValueError("problem: must be DPP (every Parameter enters affinely; docs/architecture.md)")
        unknown = sorted(set(options or {}) - set(CLARABEL_OPTIONS))
        if unknown:
            raise ValueError(f"options: not Clarabel options of this module: {unknown}")
        if "direct_solve_method" in (options or {}):  # the numeric mode's: the same for every problem
            raise ValueError("options: direct_solve_method is the numeric mode's (CLARABEL_OPTIONS), not a problem's")
        self.problem = problem
        self.variables = dict(variables)
        self._options = dict(options or {})
        self.params = {p.name(): p for p in problem.parameters()}
        if len(self.params) != len(problem.parameters()):
            raise ValueError("problem: parameter names must be unique")
        super().__init__({name: p.shape for name, p in self.params.items()})
        self._pending: dict[str, np.ndarray] = {}

    @property
    def options(self) -> dict:
        """Clarabel's settings for this problem: :data:`CLARABEL_OPTIONS` (read at each use) with
        this problem's own on top."""
        return {**CLARABEL_OPTIONS, **self._options}

    def _store(self, name, value):
        self._pending[name] = value

    def push_to_cvxpy(self) -> None:
        """Hand the values set so far to the cvxpy Parameters (the reference path reads them there)."""
        for name, value in self._pending.items():
            self.params[name].value = value if value.shape else float(value)

    def solve_with_cvxpy(self, rebuild: bool = False) -> str:
        """``problem.solve`` with Clarabel (a fresh Problem if ``rebuild``, so that cvxpy
        canonicalises it from scratch); fills :attr:`values` on "optimal"."""
        self.push_to_cvxpy()
        problem = cp.Problem(self.problem.objective, self.problem.constraints) if rebuild else self.problem
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            problem.solve(solver=cp.CLARABEL, **self.options)
        stats = problem.solver_stats
        self.solve_time_s = float(stats.solve_time or 0.0) if stats is not None else 0.0
        if problem.status == cp.OPTIMAL:
            self.values = {name: np.asarray(v.value, float) for name, v in self.variables.items()}
        return problem.status

    def run(self, mode: str = "fast") -> str:
        return self.solve_with_cvxpy(rebuild=mode == "rebuild")


class CachedProblem(_CvxpyProblem):
    """A DPP problem re-solved through cvxpy's own cached path in every mode: for problems with too
    many parameter entries for :class:`CompiledConic`'s dense data map (the tests' whole-trajectory
    reference of :mod:`aisle.planning`)."""


class CompiledConic(_CvxpyProblem):
    """A DPP cvxpy problem compiled once, re-solved by Clarabel with updated data (``"fast"``).

    Parameters
    ----------
    problem : cvxpy.Problem
        DPP-compliant; its Variables must carry no attributes (nonneg etc.; write those as
        constraints) so that cvxpy keeps them as they are.
    variables : mapping of name -> cvxpy.Variable
        What :meth:`run` reads back.
    options : mapping, optional
        Clarabel settings of this problem over :data:`CLARABEL_OPTIONS` (tighter tolerances, e.g.).
    """

    def __init__(self, problem: cp.Problem, variables: Mapping[str, cp.Variable], options: Mapping | None = None):
        for v in problem.variables():
            if any(v.attributes.get(k) for k in ("nonneg", "nonpos", "pos", "neg", "integer", "boolean")):
                raise ValueError(f"variable {v.name()}: attributes are not supported; use constraints")
        super().__init__(problem, variables, options)
        self._compiled = False
        self.fallback: str | None = None  # why the fast path is off, if it is
        self._solver = None
        self.retried = 0  # solves retried with equilibration

    def _store(self, name, value):
        if self._compiled and self.fallback is None:
            col, size = self._cols[name]
            self._theta[col : col + size] = value.ravel(order="F")
        self._pending[name] = value

    # --------------------------------------------------------------- compilation
    def _compile(self) -> None:
        """Record the data map, or fall back to the cvxpy path (see the module docstring)."""
        missing = sorted(set(self.params) - set(self._pending))
        if missing:
            raise ValueError(f"parameters without a value: {missing}")
        try:
            self._record_map()
        except (AttributeError, ImportError, KeyError, TypeError, ValueError, IndexError, RuntimeError) as exc:
            self._fall_back("internals", f"{type(exc).__name__}: {exc}")
        self._compiled = True

    def _fall_back(self, reason: str, why: str) -> None:
        self.fallback = why
        _warn_once(
            reason,
            f"aisle.solvers: the fast path cannot be used with cvxpy {cp.__version__} here ({why}); "
            f"solving through cvxpy's cached path instead (slower)",
        )

    def _probe_layout(self):
        """cvxpy's parameter layout of the canonical problem (internals; guarded by the caller)."""
        from cvxpy.lin_ops.lin_op import CONSTANT_ID
        from cvxpy.reductions.solvers.conic_solvers.clarabel_conif import dims_to_solver_cones

        self.push_to_cvxpy()
        data, _, _ = self.problem.get_problem_data(cp.CLARABEL)
        pp = data[cp.settings.PARAM_PROB]
        layout = [
            (pp.id_to_param[pid], col, pp.param_id_to_size[pid])
            for pid, col in pp.param_id_to_col.items()
            if pid != CONSTANT_ID
        ]
        return data, pp, layout, pp.param_id_to_col[CONSTANT_ID], dims_to_solver_cones(data["dims"])

    def _record_map(self) -> None:
        """Record the parameter-to-data map column by column, then check it against the public data."""
        data, pp, layout, const_col, cones = self._probe_layout()
        has_p = pp.P is not None
        n_theta = pp.total_param_size + 1

        def probe(col: int | None):
            """Problem data at one unit parameter entry (col) or at the constant alone (None)."""
            values = {p.id: np.zeros(p.shape) for p, _, _ in layout}
            for p, c0, size in layout:
                if col is not None and c0 <= col < c0 + size:
                    flat = np.zeros(size)
                    flat[col - c0] = 1.0
                    values[p.id] = flat.reshape(p.shape, order="F") if p.shape else flat[0]
            out = pp.apply_parameters(
                id_to_param_value=values, zero_offset=col is not None, keep_zeros=True, quad_obj=has_p
            )
            if has_p:
                p_mat, q, _, a_mat, b = out
                p_mat = sp.csc_matrix(sp.triu(p_mat, format="csc"))
            else:
                q, _, a_mat, b = out
                p_mat = sp.csc_matrix((q.size, q.size))
            a_mat = sp.csc_matrix(-a_mat)  # Clarabel: A x + s = b, s in the cones
            p_mat.sort_indices()
            a_mat.sort_indices()
            return p_mat, np.asarray(q, float).ravel(), a_mat, np.asarray(b, float).ravel()

        p0, q0, a0, b0 = probe(None)
        mp, mq = np.zeros((p0.nnz, n_theta)), np.zeros((q0.size, n_theta))
        ma, mb = np.zeros((a0.nnz, n_theta)), np.zeros((b0.size, n_theta))
        for col in range(n_theta):
            pj, qj, aj, bj = (p0, q0, a0, b0) if col == const_col else probe(col)
            if not (
                np.array_equal(pj.indices, p0.indices)
                and np.array_equal(pj.indptr, p0.indptr)
                and np.array_equal(aj.indices, a0.indices)
                and np.array_equal(aj.indptr, a0.indptr)
            ):
                raise RuntimeError("problem data sparsity changed with the parameters")
            mp[:, col], mq[:, col], ma[:, col], mb[:, col] = pj.data, qj, aj.data, bj
        theta = np.zeros(n_theta)
        theta[const_col] = 1.0
        for p, col, size in layout:
            theta[col : col + size] = np.ravel(self._pending[p.name()], order="F")
        self._theta, self._const_col = theta, const_col
        self._cols = {p.name(): (col, size) for p, col, size in layout}
        self._mp, self._mq, self._ma, self._mb = mp, mq, ma, mb
        self._p_pattern, self._a_pattern, self._cones = p0, a0, cones
        self._var_cols = {name: (pp.var_id_to_col[v.id], v.size, v.shape) for name, v in self.variables.items()}
        self._compiled = True
        self._check_against(data)
        self._settings = clarabel_settings(**self.options)

    def recorded_data(self) -> dict:
        """Clarabel's data at the current values by the recorded map: ``P`` (upper triangle), ``q``,
        ``A``, ``b`` (sparse P and A)."""
        if not self._compiled:
            self._compile()
        if self.fallback is not None:
            raise RuntimeError(f"no recorded data map ({self.fallback})")
        p_mat, a_mat = self._p_pattern.copy(), self._a_pattern.copy()
        p_mat.data, a_mat.data = self._mp @ self._theta, self._ma @ self._theta
        return {"P": p_mat, "q": self._mq @ self._theta, "A": a_mat, "b": self._mb @ self._theta}

    def _check_against(self, data: dict) -> None:
        """The recorded map must give cvxpy's public problem data (``get_problem_data``) at the
        current values; else the fast path is not used."""
        rec = self.recorded_data()
        a_ref = sp.csc_matrix(data["A"])
        p_ref = sp.csc_matrix(sp.triu(data["P"])) if data.get("P") is not None else sp.csc_matrix(rec["P"].shape)
        q_ref, b_ref = np.ravel(data["c"]), np.ravel(data["b"])
        if a_ref.shape != rec["A"].shape or q_ref.shape != rec["q"].shape or b_ref.shape != rec["b"].shape:
            raise RuntimeError("the recorded data have other shapes than cvxpy's")
        scale = 1.0 + max(_absmax(a_ref), _absmax(b_ref), _absmax(p_ref))
        err = max(
            _absmax(rec["A"] - a_ref), _absmax(rec["b"] - b_ref), _absmax(rec["q"] - q_ref), _absmax(rec["P"] - p_ref)
        )
        if not err <= 1e-9 * scale:
            raise RuntimeError(f"the recorded parameter-to-data map does not reproduce cvxpy's data ({err:.2g})")

    def data_map(self) -> dict:
        """The recorded affine map from Parameter values to Clarabel's data, for callers that
        assemble bigger problems out of this one (:class:`aisle.solvers.chain.Chain`).

        Returns
        -------
        dict
            ``mp``, ``mq``, ``ma``, ``mb``: dense maps, data = map @ theta, for the nonzeros of P (upper
            triangle) and A in the CSC order of ``p_pattern`` and ``a_pattern``, and for q and b;
            ``cones``: Clarabel's cone list; ``cols``: parameter name -> (first column of theta,
            size), values flattened in Fortran order; ``const_col``: theta's constant column (1);
            ``var_cols``: variable name -> (first column of x, size, shape); ``settings``;
            ``n_theta``.

        Raises
        ------
        RuntimeError
            If the fast path is off (other cvxpy internals): there is no map to give.
        """
        if not self._compiled:
            self._compile()
        if self.fallback is not None:
            raise RuntimeError(f"no recorded data map ({self.fallback})")
        return {
            "mp": self._mp,
            "mq": self._mq,
            "ma": self._ma,
            "mb": self._mb,
            "p_pattern": self._p_pattern,
            "a_pattern": self._a_pattern,
            "cones": self._cones,
            "cols": dict(self._cols),
            "const_col": self._const_col,
            "var_cols": dict(self._var_cols),
            "settings": self._settings,
            "n_theta": self._theta.size,
        }

    # --------------------------------------------------------------- solving
    def run(self, mode: str = "fast") -> str:
        """Solve at the current Parameter values; returns a cvxpy status string.

        On "optimal", :attr:`values` holds the variables' values.
        """
        if mode not in ("fast", "compiled"):
            return self.solve_with_cvxpy(rebuild=mode == "rebuild")
        if not self._compiled:
            self._compile()
        if self.fallback is not None:
            return self.solve_with_cvxpy()
        theta = self._theta
        p_data, q, a_data, b = self._mp @ theta, self._mq @ theta, self._ma @ theta, self._mb @ theta
        try:
            if self._solver is None:
                import clarabel

                p_mat = self._p_pattern.copy()
                p_mat.data = p_data
                a_mat = self._a_pattern.copy()
                a_mat.data = a_data
                self._solver = clarabel.DefaultSolver(p_mat, q, a_mat, b, self._cones, self._settings)
            else:
                self._solver.update(P=p_data, q=q, A=a_data, b=b)
        except (AttributeError, TypeError) as exc:  # a Clarabel without this data-update interface
            self._fall_back("clarabel-update", f"clarabel: {type(exc).__name__}: {exc}")
            return self.solve_with_cvxpy()
        t0 = time.perf_counter()
        sol = self._solver.solve()
        self.solve_time_s = time.perf_counter() - t0
        status = clarabel_status(sol)
        if status is None:  # a status string this module does not know
            self._fall_back("clarabel-status", f"clarabel status {str(sol.status)!r}")
            return self.solve_with_cvxpy()
        if status in RETRY_STATUSES:
            sol, status = self._retry_equilibrated(p_data, q, a_data, b)
        if status != cp.OPTIMAL:
            return status
        x = np.asarray(sol.x, float)
        self.values = {
            name: x[c : c + size].reshape(shape, order="F") for name, (c, size, shape) in self._var_cols.items()
        }
        return cp.OPTIMAL

    def _retry_equilibrated(self, p_data, q, a_data, b):
        """The same data once more, by a fresh solver with Clarabel's equilibration on (a solve that
        stalls without it: data of a wide dynamic range, e.g. P3's penalty step at high SNR); for a
        problem with tighter tolerances of its own (P3's), once more at the common ones if that
        stalls too, so that a step is rejected only where the common tolerances fail, whether or not
        the tighter ones were reached (issue 24: that status decides a failure count, and the reach
        of 1e-9 hangs on the last digits). A fresh solver's equilibration depends on its data alone,
        so the retries keep solves deterministic."""
        import clarabel

        p_mat, a_mat = self._p_pattern.copy(), self._a_pattern.copy()
        p_mat.data, a_mat.data = p_data, a_data
        tries = [self.options] + ([CLARABEL_OPTIONS] if self._options else [])
        for options in tries:
            settings = clarabel_settings(**{**options, "equilibrate_enable": True})
            t0 = time.perf_counter()
            sol = clarabel.DefaultSolver(p_mat, q, a_mat, b, self._cones, settings).solve()
            self.solve_time_s += time.perf_counter() - t0
            self.retried += 1
            status = clarabel_status(sol) or cp.SOLVER_ERROR
            if status not in RETRY_STATUSES:
                break
        return sol, status


def _absmax(x) -> float:
    """Largest absolute entry of a dense or sparse array (0 when it has none)."""
    if sp.issparse(x):
        return float(abs(x).max()) if x.nnz else 0.0
    x = np.asarray(x)
    return float(np.abs(x).max()) if x.size else 0.0


def call_solver(problem: ParametricProblem, mode: str) -> str:
    """Solve and return the status (the seam where tests inject solver failures)."""
    return problem.run(mode)


def solve(problem: ParametricProblem, stats: SolveStats, mode: str | None = None) -> dict | None:
    """Re-solve at the current Parameter values; the variables' values, or None if rejected.

    Parameters
    ----------
    problem : ParametricProblem
    stats : SolveStats
        Updated in place.
    mode : {"fast", "compiled", "cvxpy", "rebuild"}, optional
        Default: :func:`default_mode`; ``"fast"`` is ``"compiled"`` here.

    Returns
    -------
    dict of name -> ndarray, or None
    """
    mode = default_mode() if mode is None else mode
    stats.solves += 1
    t0 = time.perf_counter()
    retried = getattr(problem, "retried", 0)
    try:
        status = call_solver(problem, mode)
    except Exception as exc:  # solver trouble never crashes a run
        status = f"exception:{type(exc).__name__}"
    stats.wall_s += time.perf_counter() - t0
    stats.solver_s += problem.solve_time_s
    stats.retried += getattr(problem, "retried", 0) - retried
    if status != cp.OPTIMAL:
        stats.reject(status)
        return None
    values = {name: np.array(val, dtype=float) for name, val in problem.values.items()}
    if not all(np.all(np.isfinite(v)) for v in values.values()):
        stats.reject("nan")
        return None
    stats.statuses[status] += 1
    return values
