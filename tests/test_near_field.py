"""The spherical-wave element model (aisle/model/near_field.py): its point-element and far-field
limits against eq. (12), focusing as the phases' optimum, and eq. (10)'s phases in the near field
against the Fresnel integral."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.special import fresnel

from aisle.model.channel import composite_gain
from aisle.model.near_field import facade_axes, near_field_episode, near_field_gain


def test_a_point_element_is_eq_12_under_either_phase_rule(scenario):
    """Oracle: eq. (12). A single column of three rows, the three users on one IRS, one row each:
    user 1's row is the IRS's centre, with no offset, so its own path is the centre's and both
    rules give the plane-wave model exactly; users 0 and 2 hold the rows one spacing below and
    above, within 1e-4 of it at these distances."""
    column = scenario.replace(rows=3, cols=1)
    uav = np.array([[120.0, 40.0, 80.0], [300.0, 260.0, 60.0]])
    for s in (0, 1):
        assoc = np.full((2, 3), s)
        model = composite_gain(column, uav, assoc)
        for rule in ("focus", "plane"):
            got = near_field_gain(column, uav, assoc, rule)
            np.testing.assert_allclose(got[:, 1], model[:, 1], rtol=1e-12)
            np.testing.assert_allclose(got, model, rtol=1e-4)


def test_far_away_both_rules_are_the_plane_wave_model(scenario):
    """Oracle: eq. (12). A 4 x 4 array (0.25 m across, Fraunhofer distance about 2 m) seen from
    100 m and more: every element's path is the centre's to first order, so both rules give the
    model."""
    small = scenario.replace(rows=4, cols=4)
    uav = np.array([[100.0, 420.0, 120.0], [460.0, 150.0, 60.0]])
    assoc = np.array([[0, 0, 1], [1, 1, 0]])
    model = composite_gain(small, uav, assoc)
    for rule in ("focus", "plane"):
        np.testing.assert_allclose(near_field_gain(small, uav, assoc, rule), model, rtol=1e-3)


def test_focusing_is_the_best_any_phases_do(scenario):
    """|h_d + sum_e c_e e^{j theta_e}| <= |h_d| + sum_e |c_e| for any phases (the triangle
    inequality, with equality when all align): eq. (10)'s phases never beat focusing, at random
    positions and associations of the default 100 x 100 IRSs."""
    rng = np.random.default_rng(5)
    uav = np.column_stack([rng.uniform(0, 500, 12), rng.uniform(0, 500, 12), rng.uniform(50, 150, 12)])
    assoc = rng.integers(0, 2, (12, 3))
    focus, plane = (near_field_gain(scenario, uav, assoc, r) for r in ("focus", "plane"))
    assert np.all(plane <= focus * (1 + 1e-12)) and np.any(plane < 0.9 * focus)


def test_in_the_near_field_the_plane_wave_phases_deliver_the_fresnel_integrals_share(scenario):
    """Oracle: the Fresnel integral. A line of J elements (L = J D) seen broadside by the UAV at
    d1 and the user at d2 in its plane: eq. (10)'s phases leave each element the phase error
    -pi x^2 / (lambda F), 1/F = 1/d1 + 1/d2 (the three rows' vertical offsets, one spacing,
    add a negligible error), so the cascade's power is that of focusing times
    |integral of exp(-j pi x^2 / (lambda F)) over the aperture|^2 / L^2 = (|C(u) + j S(u)| / u)^2,
    u = (L / 2) sqrt(2 / (lambda F)). The direct path is made negligible (a steep exponent)."""
    line = scenario.replace(rows=3, cols=100, pathloss_exp_ug=12.0)  # user 0 alone on IRS 0: its 3 rows
    normal, _, _ = facade_axes(line, 0)
    centre = line.irs_xyz[0]
    d1, d2 = 40.0, 80.0
    line = line.replace(users_xyz=np.tile(centre + d2 * normal, (3, 1)))  # the users' centroid keeps the normal
    assert np.allclose(facade_axes(line, 0)[0], normal)
    uav = (centre + d1 * normal)[None]
    assoc = np.array([[0, 1, 1]])
    ratio = near_field_gain(line, uav, assoc, "plane")[0, 0] / near_field_gain(line, uav, assoc, "focus")[0, 0]
    lam, f = line.wavelength_m, 1.0 / (1.0 / d1 + 1.0 / d2)
    u = (line.cols * line.spacing_m / 2.0) * np.sqrt(2.0 / (lam * f))
    s, c = fresnel(u)
    assert ratio == pytest.approx((abs(c + 1j * s) / u) ** 2, rel=0.02)
    assert ratio < 0.2  # far below the plane-wave model's promise


def test_an_episode_under_the_model_is_the_designs_own_slot_ee(tiny):
    """Oracle: the stored episode. Re-evaluated under the model's gain, a designed episode's slot
    EE is its own (the same rates by eq. 13 over the same powers)."""
    from aisle.schemes import run_scheme

    _, scenario, lcfg = tiny
    ep = run_scheme("upper_bound", scenario, lcfg, seed=0).episode
    ee = near_field_episode(
        scenario, ep.positions[1:], ep.assoc, ep.order, ep.powers_w, ep.flight_power_w + ep.transmit_power_w
    )
    np.testing.assert_allclose(ee["model"], ep.ee, rtol=1e-12)
    assert np.all(ee["plane"] <= ee["focus"] * (1 + 1e-12))
