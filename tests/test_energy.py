"""Eq. (15), the exact rotary-wing model, EE and effective throughput."""

from __future__ import annotations

import numpy as np
import pytest

from aisle.model.energy import (
    effective_throughput,
    flight_power,
    induced_power,
    min_power_speed,
    slot_energy_efficiency,
    total_power,
    transmit_power,
)


def speed(v):
    return np.array([v, 0.0])


def test_exact_hover_power(scenario):
    p = float(flight_power(scenario, speed(0.0), "exact"))
    assert p == pytest.approx(scenario.p0_w + scenario.pi_w, rel=1e-12)
    assert p == pytest.approx(168.48, abs=0.02)


def test_exact_minimum_power_speed(scenario):
    v = min_power_speed(scenario, "exact")
    assert v == pytest.approx(10.2, abs=0.1)
    assert float(flight_power(scenario, speed(v), "exact")) == pytest.approx(126.0, abs=0.5)
    grid = np.linspace(0, 30, 3001)
    p = flight_power(scenario, np.column_stack([grid, 0 * grid]), "exact")
    assert grid[np.argmin(p)] == pytest.approx(v, abs=0.02)


def test_paper_eq15_known_values(scenario):
    # P0 (1 + 3 V^2/U^2) + Pi v0 / V + d0 rho s A V^3 / 2 at 10 and 20 m/s
    assert float(flight_power(scenario, speed(10.0), "paper")) == pytest.approx(126.484, abs=1e-3)
    assert float(flight_power(scenario, speed(20.0), "paper")) == pytest.approx(178.315, abs=1e-3)


def test_models_agree_at_cruise(scenario):
    paper = float(flight_power(scenario, speed(10.0), "paper"))
    exact = float(flight_power(scenario, speed(10.0), "exact"))
    assert abs(paper / exact - 1) < 0.005
    # and the approximation is poor at low speed (SPEC §4: +6% at 5 m/s)
    assert (
        float(flight_power(scenario, speed(5.0), "paper")) / float(flight_power(scenario, speed(5.0), "exact")) > 1.05
    )


def test_paper_model_speed_floor(scenario):
    v_min = scenario.v_min_mps
    floor = scenario.pi_w * scenario.v0_mps / v_min
    for v in (0.0, 1.0, v_min - 1e-9):
        assert float(induced_power(scenario, v, "paper")) == pytest.approx(floor)
        assert np.isfinite(flight_power(scenario, speed(v), "paper"))
    assert float(induced_power(scenario, 2 * v_min, "paper")) == pytest.approx(floor / 2)


def test_only_horizontal_speed_and_direction_free(scenario):
    a = flight_power(scenario, np.array([6.0, 8.0]))
    b = flight_power(scenario, np.array([-10.0, 0.0]))
    assert a == pytest.approx(b)
    with pytest.raises(ValueError, match="velocity_xy"):
        flight_power(scenario, np.array([1.0, 2.0, 3.0]))


def test_default_model_follows_scenario(scenario):
    v = speed(7.0)
    assert flight_power(scenario, v) == pytest.approx(flight_power(scenario, v, "paper"))
    assert flight_power(scenario.replace(energy_model="exact"), v) == pytest.approx(flight_power(scenario, v, "exact"))


def test_ee_and_transmit_power(scenario):
    p = np.array([0.05, 0.03, 0.02])
    assert transmit_power(scenario, p) == pytest.approx(0.1)
    total = total_power(scenario, speed(10.0), p)
    assert total == pytest.approx(126.484 + 0.1, abs=1e-3)
    assert slot_energy_efficiency(2.0, 126.484, 0.1) == pytest.approx(2.0 / 126.584)


def test_effective_throughput_counts_only_rates_above_floor():
    r = np.array([[0.5, 1.0, 2.0], [3.0, 0.9, 0.0]])
    assert effective_throughput(r, 1.0) == pytest.approx((1.0 + 2.0 + 3.0) / 2)
    assert effective_throughput(r, 0.0) == pytest.approx(r.sum() / 2)
