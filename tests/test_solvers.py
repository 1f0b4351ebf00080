"""The compiled fast path against cvxpy, its guards, and solver trouble never breaking a run."""

from __future__ import annotations

import warnings

import cvxpy as cp
import numpy as np
import pytest
import scipy.sparse as sp

import aisle.solvers.compiled as solvers
from aisle.model.channel import composite_gain
from aisle.model.noma import order_by_gain
from aisle.model.verify import verify
from aisle.slot.position import chain_block, position_problem, solve_p2
from aisle.slot.power import fixed_order_problem, penalty_problem, solve_p3
from aisle.slot.run import run_slot
from aisle.slot.traversal import traverse


def test_fast_path_equals_cvxpy(scenario):
    """Same subproblems through CompiledConic.run and through problem.solve give the same answers."""
    rng = np.random.default_rng(0)
    for _ in range(5):
        uav = np.array([*rng.uniform(0, 500, 2), rng.uniform(50, 150)])
        assoc = rng.integers(0, 2, 3)
        gains = composite_gain(scenario, uav, assoc)
        order = order_by_gain(gains)
        powers = np.full(3, scenario.p_max_w / 3)
        out = {}
        for mode in ("fast", "compiled", "cvxpy"):
            one = solve_p2(scenario, uav, None, assoc, powers, order, max_iter=1, solver_mode=mode)  # one subproblem
            p2 = solve_p2(scenario, uav, None, assoc, powers, order, solver_mode=mode)
            p3 = solve_p3(scenario, gains, "penalty_sca", solver_mode=mode)
            fo = solve_p3(scenario, gains, "fixed_order", solver_mode=mode)
            out[mode] = (one.position, p2.ee, p3.powers_w, fo.powers_w, one.ee)
        # the subproblem's optimum is flat, to the solver's tolerance, along some directions:
        # positions agree to a centimetre, objective values to 1e-5
        for mode in ("fast", "compiled"):
            np.testing.assert_allclose(out[mode][0], out["cvxpy"][0], atol=1e-2)  # metres
            assert out[mode][4] == pytest.approx(out["cvxpy"][4], rel=1e-5)
            assert out[mode][1] == pytest.approx(out["cvxpy"][1], rel=1e-6)
            np.testing.assert_allclose(out[mode][2], out["cvxpy"][2], atol=1e-5 * scenario.p_max_w)
            np.testing.assert_allclose(out[mode][3], out["cvxpy"][3], atol=1e-5 * scenario.p_max_w)


def _compiled_problems(scenario):
    solve_p2(
        scenario,
        np.array([100.0, 200.0, 90.0]),
        None,
        np.array([0, 1, 0]),
        np.full(3, scenario.p_max_w / 3),
        np.array([0, 1, 2]),
    )  # compiles P2
    solve_p3(scenario, np.array([1e-11, 2e-11, 3e-11]), "penalty_sca")
    solve_p3(scenario, np.array([1e-11, 2e-11, 3e-11]), "fixed_order")
    blocks = [chain_block(3, m) for m in ("paper", "exact")]
    for b in blocks:
        b.data_map()  # compiles the planning slot blocks
    return [
        position_problem(3, "paper"),
        position_problem(3, "exact"),
        penalty_problem(3),
        fixed_order_problem(3),
    ] + blocks


def test_recorded_data_map_equals_cvxpy_canonicalisation(scenario):
    """The matrices CompiledConic records reproduce cvxpy's problem data at new parameter values."""
    rng = np.random.default_rng(1)
    quadratic = 0
    for compiled in _compiled_problems(scenario):
        assert compiled.fallback is None
        for name, par in compiled.params.items():  # new, valid random values
            value = rng.uniform(0.1, 2.0, par.shape)
            compiled.set(**{name: -value if par.attributes.get("nonpos") else value})
        compiled.push_to_cvxpy()
        data, _, _ = compiled.problem.get_problem_data(cp.CLARABEL)
        rec = compiled.recorded_data()
        np.testing.assert_allclose(rec["A"].toarray(), sp.csc_matrix(data["A"]).toarray(), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(rec["b"], data["b"], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(rec["q"], data["c"], rtol=1e-12, atol=1e-12)
        p_ref = sp.triu(data["P"]).toarray() if "P" in data else np.zeros(rec["P"].shape)
        np.testing.assert_allclose(rec["P"].toarray(), p_ref, rtol=1e-12, atol=1e-12)
        quadratic += int(np.any(p_ref != 0))
    assert quadratic >= 1  # a parameter-dependent P was among them


def test_compiled_problem_rejects_variable_attributes_and_non_dpp():
    x = cp.Variable(2, nonneg=True)
    a = cp.Parameter(2)
    with pytest.raises(ValueError, match="attributes"):
        solvers.CompiledConic(cp.Problem(cp.Minimize(a @ x), [cp.sum(x) == 1]), {"x": x})
    y = cp.Variable(2)
    b, c = cp.Parameter(nonneg=True), cp.Parameter(nonneg=True)
    with pytest.raises(ValueError, match="DPP"):  # a Parameter times a Parameter
        solvers.CompiledConic(cp.Problem(cp.Minimize(b * c * cp.sum(y)), [cp.norm(y) <= 1]), {"y": y})


def _small():
    x = cp.Variable(2, name="x")
    c = cp.Parameter(2, name="c")
    r = cp.Parameter(nonneg=True, name="r")
    cc = solvers.CompiledConic(cp.Problem(cp.Minimize(c @ x), [cp.norm(x) <= r]), {"x": x})
    cc.set(c=[1.0, 2.0], r=3.0)
    return cc


#: The optimum of _small: -r c / ||c||.
_X_STAR = -3.0 * np.array([1.0, 2.0]) / np.sqrt(5.0)


def _fallback_case(monkeypatch, reason):
    """Make one of the fast path's assumptions false; return a problem to solve twice."""
    from cvxpy.reductions.dcp2cone.cone_matrix_stuffing import ParamConeProg

    real = ParamConeProg.apply_parameters
    if reason == "internals":  # an internal the fast path calls changed its signature

        def renamed(self, *args, **kw):
            if "keep_zeros" in kw:
                raise TypeError("apply_parameters() got an unexpected keyword argument 'keep_zeros'")
            return real(self, *args, **kw)

        monkeypatch.setattr(ParamConeProg, "apply_parameters", renamed)
    elif reason == "semantics":  # an internal keeps its name but means something else

        def shifted(self, *args, **kw):
            out = real(self, *args, **kw)
            if kw.get("zero_offset"):  # only the fast path's probes ask for this
                out = tuple(o * 1.5 if isinstance(o, np.ndarray) else o for o in out)
            return out

        monkeypatch.setattr(ParamConeProg, "apply_parameters", shifted)
    elif reason == "update":  # a Clarabel without data updates (cvxpy copes: it checks)
        import clarabel

        real_solver = clarabel.DefaultSolver

        class NoUpdate:
            def __init__(self, *args):
                self._s = real_solver(*args)

            def solve(self):
                return self._s.solve()

        monkeypatch.setattr(clarabel, "DefaultSolver", NoUpdate)
    elif reason == "status":  # a status string the fast path does not know
        monkeypatch.delitem(solvers.CLARABEL_STATUS, "Solved")
    return _small()


@pytest.mark.parametrize("reason", ["internals", "semantics", "update", "status"])
def test_a_broken_fast_path_falls_back_to_cvxpy_with_one_warning(monkeypatch, reason):
    """When an assumption of the fast path fails (cvxpy or Clarabel internals, the meaning of a
    keyword, the data-update call, a status string), solves go through cvxpy with the same answers
    and the process is warned once."""
    monkeypatch.setattr(solvers, "WARNED", set())
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        first, second = _fallback_case(monkeypatch, reason), _small()
        for cc in (first, second):
            for _ in range(2):  # a fresh solver, then an updated one
                assert cc.run() == cp.OPTIMAL
                np.testing.assert_allclose(cc.values["x"], _X_STAR, atol=1e-6)
    assert first.fallback is not None and second.fallback is not None
    assert sum(issubclass(w.category, RuntimeWarning) for w in caught) == 1


def test_the_default_mode_comes_from_the_environment(monkeypatch):
    monkeypatch.setenv("AISLE_SOLVER_MODE", "cvxpy")
    assert solvers.default_mode() == "cvxpy"
    monkeypatch.setenv("AISLE_SOLVER_MODE", "turbo")
    with pytest.raises(ValueError, match="AISLE_SOLVER_MODE"):
        solvers.default_mode()


def _failing(kind, every=1):
    """A call_solver that fails on every ``every``-th call in the given way."""
    real = solvers.call_solver
    count = {"n": 0}

    def call(problem, mode):
        count["n"] += 1
        if count["n"] % every:
            return real(problem, mode)
        if kind == "exception":
            raise ArithmeticError("injected")
        if kind == "inaccurate":
            real(problem, mode)
            return cp.OPTIMAL_INACCURATE
        if kind == "infeasible":
            return cp.INFEASIBLE
        status = real(problem, mode)  # "nan": a solve that returns garbage
        problem.values = {k: np.full_like(v, np.nan) for k, v in problem.values.items()}
        return status

    return call


@pytest.mark.parametrize("kind", ["exception", "inaccurate", "infeasible", "nan"])
@pytest.mark.parametrize("every", [1, 2])
def test_injected_failures_keep_the_slot_feasible(scenario, monkeypatch, kind, every):
    monkeypatch.setattr(solvers, "call_solver", _failing(kind, every))
    uav = np.array([120.0, 330.0, 90.0])
    sca = scenario.replace(p3_method="penalty_sca")
    rec = run_slot(sca, uav, np.array([8.0, -3.0]), np.array([0, 1, 0]), solver_mode="compiled")
    assert rec.rejected > 0
    values = [rec.ee, rec.sum_rate, rec.flight_power_w, *rec.position, *rec.powers_w]
    assert np.all(np.isfinite(values))
    rep = verify(
        scenario.replace(start_xyz=uav),
        np.vstack([uav, rec.position]),
        rec.assoc[None],
        rec.order[None],
        rec.powers_w[None],
    )
    assert rep.ok, str(rep)
    assert sum(v for k, v in rec.statuses.items() if k != cp.OPTIMAL) == rec.rejected


@pytest.mark.parametrize("kind", ["exception", "nan", "status"])
def test_a_failing_kernel_keeps_the_slot_feasible(scenario, monkeypatch, kind):
    """P2's compiled kernel failing (an exception, a non-finite result, a step it cannot take): the
    slot is solved the reference way or keeps its last point, is feasible and finite, and the
    trouble is counted."""
    from aisle.slot import kernels

    real = kernels.p2_kernel

    def broken(*args):
        if kind == "exception":
            raise ZeroDivisionError("injected")
        out = list(real(*args))
        if kind == "nan":
            args[-1][:] = np.nan
        else:
            out[5] = kernels.NO_CONVERGENCE
        return tuple(out)

    monkeypatch.setattr(kernels, "p2_kernel", broken)
    monkeypatch.setenv("AISLE_SOLVER_MODE", "fast")  # the kernel's mode, whatever the suite runs in
    uav = np.array([120.0, 330.0, 90.0])
    rec = run_slot(scenario, uav, np.array([8.0, -3.0]), np.array([0, 1, 0]))
    assert rec.rejected > 0 and np.all(np.isfinite([rec.ee, *rec.position, *rec.powers_w]))
    rep = verify(
        scenario.replace(start_xyz=uav),
        np.vstack([uav, rec.position]),
        rec.assoc[None],
        rec.order[None],
        rec.powers_w[None],
    )
    assert rep.ok, str(rep)
    assert any(k.startswith("kernel:") for k in rec.statuses)


def test_all_solves_failing_keeps_the_start(scenario, monkeypatch):
    """Nothing solves: P2 keeps its best starting candidate, P3 the paper's initial point."""
    monkeypatch.setattr(solvers, "call_solver", _failing("exception"))
    sca = scenario.replace(p3_method="penalty_sca")
    tr = traverse(sca, scenario.start_xyz, None, solver_mode="compiled")
    for rec in tr.records:
        assert rec.ee > 0 and np.isfinite(rec.ee)
        np.testing.assert_allclose(rec.powers_w, scenario.p_max_w / 3)
        assert rec.rejected == rec.p2_solves + rec.p3_solves


def test_a_solve_depends_on_its_data_alone(scenario):
    """The same slot gives the same bits before and after other solves in the process (Clarabel's
    update path kept the first data's equilibration, which made runs depend on their history)."""
    uav, pv, assoc = np.array([201.0, 376.0, 60.0]), np.array([3.0, 4.0]), np.array([0, 1, 0])
    first = run_slot(scenario, uav, pv, assoc, "penalty_sca", solver_mode="compiled")  # P2 and P3 in Clarabel
    rng = np.random.default_rng(0)
    for _ in range(10):
        run_slot(
            scenario,
            np.array([*rng.uniform(0, 500, 2), rng.uniform(50, 150)]),
            rng.uniform(-10, 10, 2),
            rng.integers(0, 2, 3),
            "penalty_sca",
            solver_mode="compiled",
        )
    again = run_slot(scenario, uav, pv, assoc, "penalty_sca", solver_mode="compiled")
    np.testing.assert_array_equal(first.position, again.position)
    np.testing.assert_array_equal(first.powers_w, again.powers_w)
    assert first.ee == again.ee
