"""The calibration study: its grid of points, the claims of a cell, the distance and the readings."""

from __future__ import annotations

import copy

import numpy as np
import pandas as pd
import pytest

from aisle.config import ParamError
from aisle.experiments import calibration as C
from aisle.experiments.points import CALIBRATION, all_points, experiments_config, load, resolve

from .conftest import PARAMS


def test_the_grid_has_every_cell_and_each_point_runs_its_constants():
    """Count: per seed, |β| |σ²| |Z_min| (|elements| + |powers| - 1) upper-bound runs and |β|
    |trap_elements| trap runs. Each point's scenario holds the cell's β, σ² (in W, from dBm by
    10^((dBm - 30)/10)), Z_min, elements and power, whatever the reading."""
    raw = load(PARAMS)
    grid = raw["figures"]["calibration"]["quick"]
    pts = all_points(raw, "quick", CALIBRATION)
    cells = len(grid["beta"]) * len(grid["noise_dbm"]) * len(grid["z_min_m"])
    per_cell = len(grid["elements"]) + len(grid["p_max_dbm"]) - 1
    want = len(grid["seeds"]) * (cells * per_cell + len(grid["beta"]) * len(grid["trap_elements"]))
    assert len(pts) == want
    assert {p.scheme for p in pts} == {"upper_bound", raw["figures"]["calibration"]["trap"]}
    for p in pts[:: max(1, len(pts) // 9)] + [pts[-1]]:
        sc = resolve(raw, "quick", p).scenario
        x = p.x
        assert sc.beta == x["beta"] and sc.z_min_m == x["z_min_m"]
        assert sc.noise_w == pytest.approx(10 ** ((x["noise_dbm"] - 30) / 10), rel=1e-12)
        assert sc.p_max_w == pytest.approx(10 ** ((x["p_max_dbm"] - 30) / 10), rel=1e-12)
        assert sc.rows == sc.cols == x["elements"]
    # the trap runs at the default sigma^2 and Z_min only
    trap = [p for p in pts if p.scheme != "upper_bound"]
    assert {(p.x["noise_dbm"], p.x["z_min_m"]) for p in trap} == {
        (raw["scenario"]["noise_dbm"], raw["scenario"]["z_min_m"])
    }


@pytest.mark.parametrize(
    "change, key",
    [
        ({"trap_elements": [75]}, "figures.calibration.quick.trap_elements"),
        ({"beta": [0.0, 1e-4]}, "figures.calibration.quick.beta"),
    ],
)
def test_a_bad_grid_is_refused_naming_its_key(change, key):
    raw = load(PARAMS)
    bad = copy.deepcopy(raw)
    bad["figures"]["calibration"]["quick"].update(change)
    with pytest.raises(ParamError) as err:
        experiments_config(bad)
    assert err.value.key == key


@pytest.mark.parametrize(
    "field, value",
    [
        ("beta", [1e-5, 1e-3]),  # the free-space reading's 1e-4 is no cell
        ("z_min_m", [100.0]),  # the default altitude floor (50 m) is no cell
        ("noise_dbm", [-90.0]),  # nor the default noise (-80 dBm)
        ("elements", [50, 250]),  # nor the default 100 x 100 elements
    ],
)
def test_a_grid_without_a_readings_cell_is_refused(field, value):
    """Each reading's constants (the defaults where it sets none) must be a cell of the grid, else
    the study could not score it; a grid without it is refused naming the field."""
    bad = copy.deepcopy(load(PARAMS))
    bad["figures"]["calibration"]["quick"][field] = value
    if field == "elements":
        bad["figures"]["calibration"]["quick"]["trap_elements"] = value
    with pytest.raises(ParamError) as err:
        all_points(bad, "quick", CALIBRATION)
    assert err.value.key == f"figures.calibration.quick.{field}"


@pytest.mark.parametrize("field, value", [("schemes", ["aisle"]), ("trap", "tdq"), ("trap", "greedy")])
def test_a_trained_or_unknown_scheme_cannot_be_calibrated(field, value):
    bad = copy.deepcopy(load(PARAMS))
    bad["figures"]["calibration"][field] = value
    with pytest.raises(ParamError) as err:
        experiments_config(bad)
    assert err.value.key == f"figures.calibration.{field}" and "aisle" not in err.value.rule.split("one of")[1]


def test_the_distance_is_the_rms_relative_error():
    assert C.distance(dict(C.PAPER)) == 0.0
    claims = {"power_gain_pct": 2 * C.PAPER["power_gain_pct"], "settled_slot_ee": 0.0}  # errors 1 and -1
    assert C.distance(claims) == pytest.approx(1.0)
    claims = {"power_gain_pct": 1.5 * C.PAPER["power_gain_pct"]}
    assert C.distance(claims) == pytest.approx(0.5)
    # unequal errors 0.3 and -0.1: RMS sqrt(0.05) = 0.2236, which the mean absolute error (0.2) and
    # the plain mean (0.1) are not
    claims = {"power_gain_pct": 1.3 * C.PAPER["power_gain_pct"], "settled_slot_ee": 0.9 * C.PAPER["settled_slot_ee"]}
    assert C.distance(claims) == pytest.approx(np.sqrt(0.05))
    assert np.isnan(C.distance({}))


def _synthetic():
    """Two cells of upper-bound points with numbers picked so each claim has a known value."""
    rows = []
    for beta, scale in ((1e-5, 1.0), (1e-4, 3.0)):
        ee = {50: 1.0, 100: 2.0, 150: 2.5, 200: 2.8, 250: 3.1}
        thr = {50: 0.5, 100: 1.9, 150: 2.6, 200: 3.0, 250: 3.9}
        for e in ee:
            rows.append((beta, e, 20.0, scale * ee[e], scale * thr[e], 0.01 * scale))
        rows.append((beta, 100, 30.0, scale * 2.0 * 1.556, 0.0, 0.0))
    df = pd.DataFrame(
        rows, columns=["beta", "elements", "p_max_dbm", "total_ee", "avg_effective_throughput", "settled_slot_ee"]
    )
    return df.assign(noise_dbm=-80.0, z_min_m=50.0, scheme="upper_bound", seed=0)


def test_a_cells_claims_recompute_by_hand():
    claims = C.cell_claims(_synthetic()).set_index("beta")
    for beta, scale in ((1e-5, 1.0), (1e-4, 3.0)):
        c = claims.loc[beta]
        assert c.power_gain_pct == pytest.approx(55.6)
        assert c.elements_gain_pct == pytest.approx(100 * (3.1 / 2.0 - 1))
        assert c.throughput_step_first == pytest.approx(scale * 1.4)
        assert c.throughput_step_last == pytest.approx(scale * 0.9)
        assert c.settled_slot_ee == pytest.approx(0.01 * scale)  # the default elements' run
        assert bool(c.ee_rises_with_elements)
    # beta 1e-5 matches the paper but in the elements' gain (+55 % against +49.9 %) and the settled
    # slot EE (0.01 against 0.035): the RMS of those two relative errors and three zeros
    errors = [0.0, (55.0 - 49.9) / 49.9, 0.0, 0.0, (0.01 - 0.035) / 0.035]
    assert claims.loc[1e-5].distance == pytest.approx(np.sqrt(np.mean(np.square(errors))))


def test_the_nearest_reading_is_the_cell_nearest_the_paper():
    claims = C.cell_claims(_synthetic())
    readings = {"low": {"channel.beta": 1e-5}, "high": {"channel.beta": 1e-4}, "other": {"energy.eta": 0.5}}
    got = C.best_reading(claims, readings, {"beta": 1e-5, "noise_dbm": -80.0, "z_min_m": 50.0})
    assert set(got["readings"]) == {"low", "high"}  # "other" sets a constant the grid does not span
    d = claims.set_index("beta").distance
    assert got["readings"]["low"]["distance"] == pytest.approx(d[1e-5])
    assert got["best"] == ("low" if d[1e-5] < d[1e-4] else "high")


def test_the_trap_is_the_plan_over_the_greedy_run():
    df = _synthetic()
    plan = df[(df.elements == 100) & (df.p_max_dbm == 20.0)].assign(
        scheme="planned", total_ee=lambda d: d.total_ee * 1.5
    )
    t = C.trap_table(pd.concat([df, plan]))
    assert len(t) == 2 and np.allclose(t.ratio, 1.5) and set(t.elements) == {100}
