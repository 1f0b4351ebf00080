"""The compiled fast path against cvxpy, and solver trouble never breaking a run."""

from __future__ import annotations

import cvxpy as cp
import numpy as np
import pytest

import aisle.solvers.compiled as solvers
from aisle.slot.traversal import traverse
from aisle.model.channel import composite_gain
from aisle.model.noma import order_by_gain
from aisle.slot.power import solve_p3
from aisle.slot.run import run_slot
from aisle.slot.position import solve_p2
from aisle.model.verify import verify


def test_fast_path_equals_cvxpy(scenario, monkeypatch):
    """Same subproblems through CompiledConic.run and through problem.solve give the same answers."""
    rng = np.random.default_rng(0)
    for _ in range(5):
        uav = np.array([*rng.uniform(0, 500, 2), rng.uniform(50, 150)])
        assoc = rng.integers(0, 2, 3)
        gains = composite_gain(scenario, uav, assoc)
        order = order_by_gain(gains)
        powers = np.full(3, scenario.p_max_w / 3)
        out = {}
        for mode in ("fast", "cvxpy"):
            monkeypatch.setitem(solvers.PATH, "mode", mode)
            one = solve_p2(scenario, uav, None, assoc, powers, order, max_iter=1)   # one subproblem
            p2 = solve_p2(scenario, uav, None, assoc, powers, order)
            p3 = solve_p3(scenario, gains, "penalty_sca")
            fo = solve_p3(scenario, gains, "fixed_order")
            out[mode] = (one.position, p2.ee, p3.powers_w, fo.powers_w, one.ee)
        # the subproblem's optimum is flat, to the solver's tolerance, along some directions:
        # positions agree to a centimetre, objective values to 1e-5
        np.testing.assert_allclose(out["fast"][0], out["cvxpy"][0], atol=1e-2)      # metres
        assert out["fast"][4] == pytest.approx(out["cvxpy"][4], rel=1e-5)
        assert out["fast"][1] == pytest.approx(out["cvxpy"][1], rel=1e-6)
        np.testing.assert_allclose(out["fast"][2], out["cvxpy"][2], atol=1e-5 * scenario.p_max_w)
        np.testing.assert_allclose(out["fast"][3], out["cvxpy"][3], atol=1e-5 * scenario.p_max_w)


def test_recorded_data_map_equals_cvxpy_canonicalisation(scenario):
    """The matrices CompiledConic records reproduce cvxpy's problem data at new parameter values."""
    import scipy.sparse as sp

    from aisle.planning.planner import _slot_block
    from aisle.slot.power import _fixed_order_problem, _penalty_problem
    from aisle.slot.position import _trajectory_problem

    rng = np.random.default_rng(1)
    solve_p2(scenario, np.array([100.0, 200.0, 90.0]), None, np.array([0, 1, 0]),
             np.full(3, scenario.p_max_w / 3), np.array([0, 1, 2]))          # compiles P2
    solve_p3(scenario, np.array([1e-11, 2e-11, 3e-11]), "penalty_sca")
    solve_p3(scenario, np.array([1e-11, 2e-11, 3e-11]), "fixed_order")
    blocks = [_slot_block(3, m).compiled for m in ("paper", "exact")]
    for b in blocks:
        b.data_map()                                   # compiles the planning slot blocks
    quadratic = 0
    for compiled in [_trajectory_problem(3, "paper").compiled, _penalty_problem(3, False).compiled,
                     _fixed_order_problem(3, False).compiled] + blocks:
        for name, par in compiled.params.items():      # new, valid random values
            value = rng.uniform(0.1, 2.0, par.shape)
            compiled.set(**{name: -value if par.attributes.get("nonpos") else value})
        compiled._push_to_cvxpy()
        data, _, _ = compiled.problem.get_problem_data(cp.CLARABEL)
        theta = compiled._theta
        a = compiled._a_pattern.copy(); a.data = compiled._ma @ theta
        np.testing.assert_allclose(a.toarray(), sp.csc_matrix(data["A"]).toarray(), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(compiled._mb @ theta, data["b"], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(compiled._mq @ theta, data["c"], rtol=1e-12, atol=1e-12)
        p_rec = compiled._p_pattern.copy(); p_rec.data = compiled._mp @ theta
        p_ref = sp.triu(data["P"]).toarray() if "P" in data else np.zeros(p_rec.shape)
        np.testing.assert_allclose(p_rec.toarray(), p_ref, rtol=1e-12, atol=1e-12)
        quadratic += int(np.any(p_ref != 0))
    assert quadratic >= 1                              # a parameter-dependent P was among them


def test_compiled_problem_rejects_variable_attributes():
    x = cp.Variable(2, nonneg=True)
    a = cp.Parameter(2)
    with pytest.raises(ValueError, match="attributes"):
        solvers.CompiledConic(cp.Problem(cp.Minimize(a @ x), [cp.sum(x) == 1]), {"x": x})


def _failing(kind, every=1):
    """A _call_solver that fails on every ``every``-th call in the given way."""
    real = solvers._call_solver
    count = {"n": 0}

    def call(compiled):
        count["n"] += 1
        if count["n"] % every:
            return real(compiled)
        if kind == "exception":
            raise ArithmeticError("injected")
        if kind == "inaccurate":
            real(compiled)
            return cp.OPTIMAL_INACCURATE
        if kind == "infeasible":
            return cp.INFEASIBLE
        status = real(compiled)                 # "nan": a solve that returns garbage
        compiled.values = {k: np.full_like(v, np.nan) for k, v in compiled.values.items()}
        return status

    return call


@pytest.mark.parametrize("kind", ["exception", "inaccurate", "infeasible", "nan"])
@pytest.mark.parametrize("every", [1, 2])
def test_injected_failures_keep_the_slot_feasible(scenario, monkeypatch, kind, every):
    monkeypatch.setattr(solvers, "_call_solver", _failing(kind, every))
    uav = np.array([120.0, 330.0, 90.0])
    rec = run_slot(scenario, uav, np.array([8.0, -3.0]), np.array([0, 1, 0]))
    assert rec.rejected > 0
    values = [rec.ee, rec.sum_rate, rec.flight_power_w, *rec.position, *rec.powers_w]
    assert np.all(np.isfinite(values))
    rep = verify(scenario.replace(start_xyz=uav), np.vstack([uav, rec.position]), rec.assoc[None],
                 rec.order[None], rec.powers_w[None])
    assert rep.ok, str(rep)
    assert sum(v for k, v in rec.statuses.items() if k != cp.OPTIMAL) == rec.rejected


def test_all_solves_failing_keeps_the_start(scenario, monkeypatch):
    """Nothing solves: P2 keeps its best starting candidate, P3 the paper's initial point."""
    monkeypatch.setattr(solvers, "_call_solver", _failing("exception"))
    tr = traverse(scenario, scenario.start_xyz, None)
    for rec in tr.records:
        assert rec.ee > 0 and np.isfinite(rec.ee)
        np.testing.assert_allclose(rec.powers_w, scenario.p_max_w / 3)
        assert rec.rejected == rec.p2_solves + rec.p3_solves


def test_a_solve_depends_on_its_data_alone(scenario):
    """The same slot gives the same bits before and after other solves in the process (Clarabel's
    update path kept the first data's equilibration, which made runs depend on their history)."""
    uav, pv, assoc = np.array([201.0, 376.0, 60.0]), np.array([3.0, 4.0]), np.array([0, 1, 0])
    first = run_slot(scenario, uav, pv, assoc)
    rng = np.random.default_rng(0)
    for _ in range(10):
        run_slot(scenario, np.array([*rng.uniform(0, 500, 2), rng.uniform(50, 150)]), rng.uniform(-10, 10, 2),
                 rng.integers(0, 2, 3))
    again = run_slot(scenario, uav, pv, assoc)
    np.testing.assert_array_equal(first.position, again.position)
    np.testing.assert_array_equal(first.powers_w, again.powers_w)
    assert first.ee == again.ee


def test_other_cvxpy_internals_fall_back_to_cvxpy_with_one_warning(monkeypatch):
    """If the internals CompiledConic reads are missing, solves go through cvxpy (same answers),
    and the process is warned once."""
    import warnings

    def small_problem():
        x = cp.Variable(2, name="x")
        c = cp.Parameter(2, name="c")
        r = cp.Parameter(nonneg=True, name="r")
        prob = cp.Problem(cp.Minimize(c @ x), [cp.norm(x) <= r])
        return solvers.CompiledConic(prob, {"x": x})

    fast = small_problem()
    fast.set(c=[1.0, 2.0], r=3.0)
    assert fast.run() == cp.OPTIMAL
    monkeypatch.setattr(solvers, "_FALLBACK_WARNED", [])
    def other_internals(self):
        raise AttributeError("'ParamConeProg' object has no attribute 'var_id_to_col'")

    monkeypatch.setattr(solvers.CompiledConic, "_record_map", other_internals)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        slow, other = small_problem(), small_problem()
        for cc in (slow, other):
            cc.set(c=[1.0, 2.0], r=3.0)
            assert cc.run() == cp.OPTIMAL
    assert slow._fallback is not None and "var_id_to_col" in slow._fallback
    assert sum(issubclass(w.category, RuntimeWarning) for w in caught) == 1
    np.testing.assert_allclose(slow.values["x"], fast.values["x"], atol=1e-6)
    np.testing.assert_allclose(fast.values["x"], -3.0 * np.array([1.0, 2.0]) / np.sqrt(5.0), atol=1e-6)
