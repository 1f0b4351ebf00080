"""The C1-C11 verifier: a feasible run passes; each broken constraint is named with its size."""

from __future__ import annotations

import numpy as np
import pytest

from aisle.model.noma import order_to_w
from aisle.model.verify import ConstraintError, verify

T = 5


@pytest.fixture
def run(scenario):
    """A feasible run: 10 m/s along x, ascending-gain-like fixed order, equal powers."""
    steps = np.arange(T + 1)[:, None] * np.array([10.0, 0.0, 0.0])
    positions = scenario.start_xyz + steps
    assoc = np.tile([0, 1, 0], (T, 1))
    orders = np.tile([2, 0, 1], (T, 1))
    powers = np.tile([0.04, 0.02, 0.04], (T, 1))  # non-increasing along [2, 0, 1]
    return dict(positions_xyz=positions, assoc=assoc, decoding=orders, powers_w=powers)


def test_feasible_run_passes(scenario, run):
    report = verify(scenario, **run)
    assert report.ok, str(report)
    report.raise_if_failed()


def test_paper_variables_accepted(scenario, run):
    alpha = (run["assoc"][:, None, :] == np.arange(2)[None, :, None]).astype(int)
    w = order_to_w(run["decoding"])
    assert verify(scenario, run["positions_xyz"], alpha, w, run["powers_w"]).ok


def broken(run, **changes):
    out = {k: np.array(v, copy=True) for k, v in run.items()}
    for k, fn in changes.items():
        out[k] = fn(out[k])
    return out


def set_(index, value):
    def f(a):
        a = a.astype(float) if isinstance(value, float) and a.dtype.kind == "i" else a
        a[index] = value
        return a

    return f


def test_c1_c2_alpha(scenario, run):
    alpha = (run["assoc"][:, None, :] == np.arange(2)[None, :, None]).astype(float)
    half = alpha.copy()
    half[1, :, 0] = 0.5
    rep = verify(scenario, run["positions_xyz"], half, run["decoding"], run["powers_w"])
    assert set(rep.failed()) == {"C1"} and rep.worst("C1") == pytest.approx(0.5, abs=1e-5)
    none = alpha.copy()
    none[2, :, 1] = 0.0
    rep = verify(scenario, run["positions_xyz"], none, run["decoding"], run["powers_w"])
    assert rep.failed() == ["C2"] and rep.violations[0].slot == 2
    bad_index = broken(run, assoc=set_((0, 0), 5))
    assert verify(scenario, **bad_index).failed() == ["C2"]


def test_c3_load(scenario, run):
    s = scenario.replace(rows=3)
    alpha = np.zeros((T, 2, 3))
    alpha[:, 0, :] = 1.0
    assert verify(s, run["positions_xyz"], alpha, run["decoding"], run["powers_w"]).ok
    alpha[3, 0, :] = 2.0  # six "users" on IRS 0 > 3 rows (also breaks C2)
    rep = verify(s, run["positions_xyz"], alpha, run["decoding"], run["powers_w"])
    assert "C3" in rep.failed() and rep.worst("C3") == pytest.approx(3.0, abs=1e-5)


def test_c4_step(scenario, run):
    rep = verify(scenario, **broken(run, positions_xyz=set_((3, 0), run["positions_xyz"][2, 0] + 25.0)))
    assert rep.failed() == ["C4"] and rep.worst("C4") == pytest.approx(5.0, rel=1e-3)


def test_c5_start(scenario, run):
    rep = verify(scenario, **broken(run, positions_xyz=set_((0, 1), 3.0)))
    assert rep.failed() == ["C5"] and rep.worst("C5") == pytest.approx(3.0)


def test_c6_altitude(scenario, run):
    pos = run["positions_xyz"].copy()
    pos[:, 2] = [100.0, 90.0, 75.0, 60.0, 45.0, 45.0]  # steps stay within 20 m
    rep = verify(scenario, **broken(run, positions_xyz=lambda a: pos))
    assert rep.failed() == ["C6"] and rep.worst("C6") == pytest.approx(5.0, rel=1e-3)


def test_c7_c8_decoding(scenario, run):
    w = order_to_w(run["decoding"]).astype(float)
    w_half = w.copy()
    w_half[0, 0, 1] = w_half[0, 1, 0] = 0.5
    assert "C7" in verify(scenario, run["positions_xyz"], run["assoc"], w_half, run["powers_w"]).failed()
    w_both = w.copy()
    w_both[1, 0, 1] = w_both[1, 1, 0] = 1.0
    equal = np.full((T, 3), 0.1 / 3)  # equal powers meet C9 under any w
    assert verify(scenario, run["positions_xyz"], run["assoc"], w_both, equal).failed() == ["C8"]
    cyc = w.copy()
    cyc[2] = [[0, 1, 0], [0, 0, 1], [1, 0, 0]]
    rep = verify(scenario, run["positions_xyz"], run["assoc"], cyc, equal)
    assert rep.failed() == ["C8"]
    dup = broken(run, decoding=set_((4, 0), 0))
    assert "C8" in verify(scenario, **dup).failed()


def test_c9_power_order(scenario, run):
    rep = verify(scenario, **broken(run, powers_w=set_(1, [0.02, 0.04, 0.04])))
    assert rep.failed() == ["C9"] and rep.worst("C9") == pytest.approx(0.02, rel=1e-3)


def test_c10_c11_power_budget(scenario, run):
    rep = verify(scenario, **broken(run, powers_w=set_(0, [0.04, 0.02, 0.05])))
    assert rep.failed() == ["C10"] and rep.worst("C10") == pytest.approx(0.01, rel=1e-3)
    s = scenario
    neg = broken(run, powers_w=set_(0, [0.06, -0.02, 0.06]), decoding=set_(0, [0, 2, 1]))
    rep = verify(s, **neg)
    # C9 with w = 0 reads p_j >= 0, so it flags the negative power as well
    assert rep.failed() == ["C9", "C11"] and rep.worst("C11") == pytest.approx(0.02, rel=1e-3)


def test_nan_is_a_failure(scenario, run):
    rep = verify(scenario, **broken(run, powers_w=set_((2, 1), np.nan)))
    assert not rep.ok and "C10" in rep.failed()
    with pytest.raises(ConstraintError, match="C10"):
        rep.raise_if_failed()


def test_shape_errors_are_reported(scenario, run):
    rep = verify(scenario, run["positions_xyz"][:-1], run["assoc"], run["decoding"], run["powers_w"])
    assert rep.failed() == ["shape"]
