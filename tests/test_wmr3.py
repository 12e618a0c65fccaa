"""Tests for the three-wheeled torus robot (lecture 3): geometry, kinematics, dynamics, stability.

Tolerances: closed forms on a plane are exact up to rounding (1e-12 scaled);
integrated runs use rtol 1e-10 (kinematics) / 1e-9 (dynamics), so constraint
drift and round-trip errors are checked at 1e-8 (well inside the issue's
1e-7 m); the slip check is a 4th-order finite difference (about 1e-10).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmr_models.errors import ParameterError, SimulationError
from wmr_models.surfaces import Plane
from wmr_models.terrain import BSplineTerrain, ElevationData, synthetic_elevation
from wmr_models.torus_wheel import TorusWheel
from wmr_models.wmr3 import (
    ACTUATED,
    PLANAR,
    WMR3Geometry,
    WMR3Inertia,
    body_rates,
    consistent_inverse_state,
    consistent_state,
    distance_residuals,
    dynamics_rhs,
    holonomic_residuals,
    inverse_state_rate,
    project_state,
    simulate_direct_kinematics,
    simulate_dynamics,
    simulate_inverse_kinematics,
    slip_velocities,
    state_rate,
)
from wmr_models.wmr3.dynamics import energy
from wmr_models.wmr3.geometry import torus_frame_forms
from wmr_models.wmr3.inverse import inverse_residual

G = WMR3Geometry()
R = G.wheel.r1 + G.wheel.r2


@pytest.fixture(scope="module")
def terrain() -> BSplineTerrain:
    d = synthetic_elevation(
        3, extent=(0.0, 8.0, -1.0, 8.0), shape=(37, 37), amplitude=0.15, wavelength_min=3.0
    )
    return BSplineTerrain.fit(ElevationData(d.x, d.y, d.z + 1.9, gridded=True), degree=5)


@pytest.fixture(scope="module")
def x_terrain(terrain) -> np.ndarray:
    return consistent_state(G, terrain, 3.6, 0.73, math.pi / 2)


# ----------------------------------------------------------------------------- geometry


def test_geometry_lecture_values():
    B = G.attachments
    np.testing.assert_allclose(B.mean(axis=0), 0.0, atol=1e-15)  # centre at the centroid
    np.testing.assert_allclose(G.distances, [1.0, math.sqrt(1.25), math.sqrt(1.25)], rtol=1e-15)
    assert (G.wheel.r1, G.wheel.r2) == (0.05, 0.25)


@pytest.mark.parametrize(
    "kw",
    [{"axle_length": -1.0}, {"axle_length": 0.5}, {"front_offset": 0.0}, {"front_offset": 0.4}],
)
def test_bad_geometry_rejected(kw):
    with pytest.raises(ParameterError):
        WMR3Geometry(**kw)


def test_bad_wheel_and_inertia_rejected():
    with pytest.raises(ParameterError):
        TorusWheel(r1=0.3, r2=0.25)
    with pytest.raises(ParameterError):
        WMR3Inertia(platform_mass=0.0)
    with pytest.raises(ParameterError):
        WMR3Inertia(tilt_stiffness=-1.0)
    with pytest.raises(ParameterError):
        WMR3Inertia(platform_inertia=np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(ParameterError):
        WMR3Inertia(steering_damping=-0.1)
    with pytest.raises(ParameterError):
        WMR3Inertia(steering_inertia=-0.1)
    with pytest.raises(ParameterError):
        WMR3Inertia(rotor_inertias=(0.1, 0.1))
    with pytest.raises(ParameterError):
        WMR3Inertia(rotor_inertias=(0.1, -0.1, 0.0))


@pytest.mark.parametrize("u,v", [(1.5, 4.7), (1.2, 0.3), (2.0, 3.0)])
def test_closed_form_torus_frame_matches_surfaces(u, v):
    f, E, F = torus_frame_forms(G, u, v)
    p, E2, F2 = G.wheel.surface.frame_and_forms(u, v)
    np.testing.assert_allclose(f, p.f, atol=1e-15)
    np.testing.assert_allclose(E, E2, atol=1e-14)
    for a, b in zip(F, F2, strict=True):
        np.testing.assert_allclose(a, b, atol=1e-12)


# ----------------------------------------------------------------------------- constraints


def test_consistent_state_on_plane_closed_form():
    x = consistent_state(G, Plane(), 0.0, 0.0, 0.0)
    assert x[2] == pytest.approx(R, abs=1e-12)
    np.testing.assert_allclose(x[3:6], 0.0, atol=1e-12)
    for i in range(3):
        u_w, v_w, u_g, v_g, psi = x[12 + 5 * i : 17 + 5 * i]
        assert u_w == pytest.approx(math.pi / 2, abs=1e-10)
        assert v_w == pytest.approx(1.5 * math.pi, abs=1e-10)
        np.testing.assert_allclose([u_g, v_g], G.attachments[i, :2], atol=1e-10)
    assert np.max(np.abs(holonomic_residuals(G, Plane(), x))) < 1e-12


def test_consistent_state_on_terrain(terrain, x_terrain):
    assert np.max(np.abs(holonomic_residuals(G, terrain, x_terrain))) < 1e-12
    assert np.max(np.abs(distance_residuals(G, terrain, x_terrain))) < 1e-12
    # heading +y: psi near +-pi as in the lecture's initial conditions
    for i in range(3):
        assert abs(abs(x_terrain[16 + 5 * i]) - math.pi) < 0.1


def test_bad_state_and_joints_rejected(terrain):
    with pytest.raises(ParameterError):
        holonomic_residuals(G, terrain, np.zeros(12))
    with pytest.raises(ParameterError):
        consistent_state(G, terrain, 3.6, 0.7, 1.57, joints=(0.0, 0.0))


def test_projection_restores_constraints(terrain, x_terrain):
    x = x_terrain.copy()
    x[12:27] += 1e-5
    assert np.max(np.abs(holonomic_residuals(G, terrain, x))) > 1e-7
    y = project_state(G, terrain, x)
    assert np.max(np.abs(holonomic_residuals(G, terrain, y))) < 1e-12
    np.testing.assert_array_equal(y[list(ACTUATED)], x[list(ACTUATED)])


# ----------------------------------------------------------------------------- rates


def test_plane_rates_closed_form():
    """On a plane with phi_3 = 0: gamma' = (v_1 - v_2)/axle, no lateral motion of C3."""
    x = consistent_state(G, Plane(), 0.0, 0.0, 0.0)
    s = body_rates(G, Plane(), x, (-1.0, -0.9, 0.0))
    v1, v2 = R * 1.0, R * 0.9
    assert s[3] == pytest.approx((v1 - v2) / 1.0, rel=1e-12)
    assert s[0] == pytest.approx((v1 + v2) / 2, rel=1e-12)  # forward = x_p at gamma = 0
    assert s[1] == pytest.approx(-s[3] * 2.0 / 3.0, rel=1e-12)  # C3 has no lateral velocity
    np.testing.assert_allclose(s[[2, 4, 5]], 0.0, atol=1e-14)
    # straight: equal rates, nothing else moves
    s = body_rates(G, Plane(), x, (-1.0, -1.0, 0.0))
    np.testing.assert_allclose(s[[1, 2, 3, 4, 5, 9, 10]], 0.0, atol=1e-14)
    assert s[8] == pytest.approx(-1.0, rel=1e-12)


def test_no_slip_rates_have_zero_slip_and_wrong_ones_do_not(terrain, x_terrain):
    xd = state_rate(G, terrain, x_terrain, (-1.0, -0.9, 0.05))
    assert np.max(np.abs(slip_velocities(G, terrain, x_terrain, xd))) < 1e-9
    bad = xd.copy()
    bad[0] += 1e-3  # platform moved without the wheels rolling
    assert np.max(np.abs(slip_velocities(G, terrain, x_terrain, bad))) > 5e-4


def test_inverse_then_direct_pointwise(terrain, x_terrain):
    """The inverse map's actuator rates fed to the direct map give the same motion."""

    def w(t):
        return (0.03, 0.15, -0.005 * t)

    x0 = consistent_inverse_state(G, terrain, 3.0, 0.75, math.atan2(0.15, 0.03), w(0.0))
    assert abs(inverse_residual(G, terrain, x0, np.array(w(0.0)), None)[0]) < 1e-12
    ir = inverse_state_rate(G, terrain, 0.0, x0, w)
    xd = state_rate(G, terrain, x0, ir.xdot[list(ACTUATED)])
    np.testing.assert_allclose(xd, ir.xdot, atol=1e-12)
    np.testing.assert_allclose(ir.xdot[list(PLANAR)], w(0.0), atol=1e-3)


# ----------------------------------------------------------------------------- runs


def test_direct_kinematics_run_holds_constraints(terrain, x_terrain):
    run = simulate_direct_kinematics(
        G, terrain, x_terrain, lambda t: (-1.0, -0.9, 0.005 * t), 3.0, n_out=16
    )
    assert run.t[-1] == pytest.approx(3.0)
    assert run.max_holonomic_residual < 1e-8
    assert run.max_orientation_residual < 1e-8
    assert run.max_slip_speed < 1e-9
    np.testing.assert_allclose(run.xdot[:, 6], -1.0)
    np.testing.assert_allclose(run.xdot[:, 11], 0.005 * run.t, atol=1e-15)
    # the robot moved forward about 0.28 m/s along +y
    assert 0.7 < run.x[-1, 1] - run.x[0, 1] < 1.0


def test_inverse_kinematics_round_trip(terrain):
    def w(t):
        return (0.03, 0.15, -0.005 * t)

    x0 = consistent_inverse_state(G, terrain, 3.0, 0.75, math.atan2(0.15, 0.03), w(0.0))
    inv = simulate_inverse_kinematics(G, terrain, x0, w, 2.0, n_out=11)
    assert inv.max_holonomic_residual < 1e-8 and inv.max_slip_speed < 1e-9
    req = np.array([w(t) for t in inv.t])
    assert np.max(np.abs(inv.xdot[:, list(PLANAR)] - req)) < 5e-4  # tracking error
    direct = simulate_direct_kinematics(G, terrain, x0, inv.actuator_rates, 2.0, n_out=11)
    np.testing.assert_allclose(direct.x[:, :12], inv.x[:, :12], atol=1e-7)
    np.testing.assert_allclose(direct.xdot[:, list(PLANAR)], inv.xdot[:, list(PLANAR)],
                               atol=1e-7)


def test_bad_run_parameters_rejected(terrain, x_terrain):
    with pytest.raises(ParameterError):
        simulate_direct_kinematics(G, terrain, x_terrain, (1.0, 2.0), 1.0)
    with pytest.raises(ParameterError):
        simulate_direct_kinematics(G, terrain, x_terrain, (1.0, 2.0, 0.0), -1.0)
    with pytest.raises(ParameterError):
        simulate_dynamics(G, terrain, WMR3Inertia(), x_terrain, (1.0, 2.0), 1.0)


def test_off_terrain_start_fails_clearly(terrain):
    with pytest.raises(SimulationError):
        consistent_state(G, terrain, 7.9, 0.0, 0.0)


# ----------------------------------------------------------------------------- dynamics


def test_static_loads_and_force_angle_at_rest_on_plane():
    """At rest on a plane: each wheel carries 1/3 of the weight (CoM at the centroid) and
    xi = m g atan(d / h) with d the centroid's distance to a side, h = r1 + r2."""
    x = consistent_state(G, Plane(), 0.0, 0.0, 0.0)
    inertia = WMR3Inertia()
    run = simulate_dynamics(G, Plane(), inertia, x, (0.0, 0.0, 0.0), 0.05, n_out=3)
    W = (10.0 + 3.0) * 9.81
    np.testing.assert_allclose(run.normal_load, W / 3, rtol=1e-9)
    np.testing.assert_allclose(run.X[:, 27:], 0.0, atol=1e-12)
    d_side = 1.0 / (3.0 * math.sqrt(1.25))
    assert run.xi[0] == pytest.approx(W * math.atan(d_side / R), rel=1e-9)
    assert run.critical_axis[0] in (1, 2)
    assert run.tipover_time is None and run.invalid_from() is None


def test_energy_conserved_without_damping(terrain, x_terrain):
    inertia = WMR3Inertia(tilt_damping=0.0, steering_damping=0.0)
    run = simulate_dynamics(
        G, terrain, inertia, x_terrain, (0.0, 0.0, 0.0), 1.5, u0=(-1.0, -1.0, 0.0), n_out=7
    )
    E = run.energy.sum(axis=1)
    assert np.max(np.abs(E - E[0])) < 1e-6 * max(1.0, run.energy[:, 0].max())
    assert run.max_holonomic_residual < 1e-8
    assert run.max_slip_speed < 1e-9
    # damping dissipates
    run2 = simulate_dynamics(
        G, terrain, WMR3Inertia(), x_terrain, (0.0, 0.0, 0.0), 1.5, u0=(-1.0, -1.0, 0.0), n_out=7
    )
    E2 = run2.energy.sum(axis=1)
    assert E2[-1] < E2[0] - 1e-4


def test_torque_power_balance(terrain, x_terrain):
    """dE/dt = tau . u - c |delta'|^2 - c_s phi_3'^2 (actuator power minus damper losses);
    E includes the steering link and the reflected rotor inertias."""
    inertia = WMR3Inertia()
    tau = np.array([-1.0, -0.5, 0.02])
    rhs = dynamics_rhs(G, terrain, inertia, lambda t, X: tau)
    X = np.concatenate((x_terrain, [-0.8, -1.0, 0.01]))
    Xd = rhs(0.0, X)
    h = 1e-5
    dE = (energy(G, terrain, inertia, X + h * Xd).sum()
          - energy(G, terrain, inertia, X - h * Xd).sum()) / (2 * h)
    power = (
        float(tau @ X[27:])
        - inertia.tilt_damping * float(Xd[9:11] @ Xd[9:11])
        - inertia.steering_damping * float(Xd[11]) ** 2
    )
    assert dE == pytest.approx(power, abs=1e-6)


def test_steering_inertia_and_damping_on_a_plane():
    """On a plane at phi_3 = 0 the steering axis passes through the front contact point,
    so phi_3' = 1 alone moves nothing else: 2 KE = I_w,diam + J_link + n^2 J_r exactly
    (the link and rotor terms are what the steering torque acts on). With the steering
    damper, phi_3' = tau_3 / c_s is an equilibrium of the rate equations."""
    x = consistent_state(G, Plane(), 0.0, 0.0, 0.0)
    X1 = np.concatenate((x, [0.0, 0.0, 1.0]))
    bare = WMR3Inertia(steering_inertia=0.0, rotor_inertias=(0.0, 0.0, 0.0))
    for inr in (WMR3Inertia(), bare):
        I_s = G.wheel.inertia[1, 1] + inr.steering_inertia + inr.rotor_inertias[2]
        assert 2 * energy(G, Plane(), inr, X1)[0] == pytest.approx(I_s, rel=1e-12)
    assert WMR3Inertia().steering_inertia + WMR3Inertia().rotor_inertias[2] > 0.05
    tau3 = 0.08
    inr = WMR3Inertia()
    rhs = dynamics_rhs(G, Plane(), inr, lambda t, X: (0.0, 0.0, tau3))
    Xd = rhs(0.0, np.concatenate((x, [0.0, 0.0, tau3 / inr.steering_damping])))
    np.testing.assert_allclose(Xd[27:], 0.0, atol=1e-9)
    # from rest the steering accelerates at about tau_3 / I_s (rear wheels barely react)
    Xd = rhs(0.0, np.concatenate((x, [0.0, 0.0, 0.0])))
    I_s = G.wheel.inertia[1, 1] + inr.steering_inertia + inr.rotor_inertias[2]
    assert Xd[29] == pytest.approx(tau3 / I_s, rel=0.01)


@pytest.mark.slow
@pytest.mark.parametrize(
    "name",
    [
        "wmr3-direct-kinematics",
        "wmr3-inverse-kinematics",
        "wmr3-dynamics",
        "wmr3-stability-plane",
        "wmr3-stability-incline",
        "wmr3-stability-obstacle",
        "wmr3-stability-uneven",
    ],
)
def test_cases_run(name, tmp_path):
    from wmr_apps.cases.cli import run_case

    s = run_case(name, tmp_path)
    assert s["status"] == "ok", s.get("error")
    # measured (LSODA/Radau at the cases' tolerances): residual <= 3.2e-8 m (obstacle;
    # the README quotes < 3.3e-8), slip <= 3.0e-11 m/s (plane). The slip speed is read off
    # a 4th-order finite difference of the contact points, good to about 1e-10 m/s, so
    # 1e-10 is the finest bound the method supports; 5e-8 m leaves 1.5x on the residual.
    assert s["max_holonomic_residual_m"] < 5e-8
    assert s["max_slip_speed_mps"] < 1e-10
    if name.startswith("wmr3-stability"):
        assert {"min_xi", "critical_axis", "tipover_time_s"} <= set(s)
        # the steering stays away from the 90 degree singularity
        assert max(abs(a) for a in s["phi3_range_rad"]) < 1.0
    if name == "wmr3-stability-plane":  # the margin falls as the robot turns
        assert s["xi_end_N"] < s["xi_start_N"] - 10.0 and s["no_slip_invalid_from_s"] is None
    if name == "wmr3-stability-incline":  # rear axle critical first, then the left side
        assert (s["critical_axis_start"], s["critical_axis_end"]) == (1, 2)
    if name == "wmr3-stability-obstacle":
        assert s["tipover_time_s"] is None and s["no_slip_invalid_from_s"] is None
    if name == "wmr3-stability-uneven":  # tip-over about the left side, after slip starts
        assert s["tipover_time_s"] is not None and s["critical_axis"] == 2
        assert s["no_slip_invalid_from_s"] <= s["tipover_time_s"]
    if name == "wmr3-inverse-kinematics":
        # the inverse's own tracking error (issue 16: <= 1e-6; measured 4.4e-7)
        assert s["max_roundtrip_rate_error"] <= 1e-6
        assert s["max_roundtrip_state_error_m"] < 1e-7
        assert s["max_roundtrip_actuator_rate_error"] < 1e-6
