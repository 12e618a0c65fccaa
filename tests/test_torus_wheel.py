"""Single torus wheel: frame chain, kinematics closed forms, dynamics, Gruebler counts."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmr_models.contact import relative_pose
from wmr_models.errors import ParameterError
from wmr_models.gruebler import gruebler_dof, three_wheeled_robot
from wmr_models.surfaces import Plane
from wmr_models.terrain import BSplineTerrain, synthetic_elevation
from wmr_models.torus_wheel import (
    G_EARTH,
    TorusWheel,
    initial_rolling_state,
    simulate_dynamics,
    simulate_kinematics,
    slide_chain,
    wheel_pose,
    wheel_state,
)

WHEEL = TorusWheel(0.05, 0.25, 1.0)
R1, R2 = WHEEL.r1, WHEEL.r2


def test_wheel_validation() -> None:
    with pytest.raises(ParameterError, match="r1"):
        TorusWheel(0.3, 0.25)
    with pytest.raises(ParameterError, match="mass"):
        TorusWheel(0.05, 0.25, 0.0)


def test_inertia_is_the_solid_torus_by_quadrature() -> None:
    """Slide's [I_w] vs Gauss quadrature over the solid torus (density m / volume)."""
    s, ws = np.polynomial.legendre.leggauss(12)
    s = 0.5 * R1 * (s + 1)
    ws = 0.5 * R1 * ws
    phi = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    th = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    S, P, Th = np.meshgrid(s, phi, th, indexing="ij")
    W = np.broadcast_to(ws[:, None, None], S.shape) * (2 * np.pi / 64) ** 2
    rho = R2 + S * np.sin(P)
    jac = S * rho
    x, y, z = S * np.cos(P), rho * np.cos(Th), rho * np.sin(Th)
    vol = np.sum(W * jac)
    assert vol == pytest.approx(2 * np.pi**2 * R2 * R1**2, rel=1e-10)
    dens = WHEEL.mass / vol
    Ixx = dens * np.sum(W * jac * (y * y + z * z))
    Iyy = dens * np.sum(W * jac * (x * x + z * z))
    np.testing.assert_allclose(np.diag(WHEEL.inertia), [Ixx, Iyy, Iyy], rtol=1e-10)


@pytest.mark.parametrize(
    "ground", [Plane(), BSplineTerrain.fit(synthetic_elevation(2, amplitude=0.3))]
)
def test_chain_frame_2_is_the_torus_contact_frame_and_matches_relative_pose(ground) -> None:
    rng = np.random.default_rng(0)
    for _ in range(5):
        q = np.array([rng.uniform(0.3, 2.8), rng.uniform(-4, 4), rng.uniform(2, 8),
                      rng.uniform(2, 8), rng.uniform(-4, 4)])
        T01, T12, T23, T34, T4w = slide_chain(WHEEL, ground, q)
        Tw2 = np.linalg.inv(T23 @ T34 @ T4w)  # frame {2} in {w}
        E = WHEEL.surface.frame(q[0], q[1])
        np.testing.assert_allclose(Tw2[:3, :3], E, atol=1e-14)
        np.testing.assert_allclose(Tw2[:3, 3], WHEEL.surface.point(q[0], q[1]), atol=1e-15)
        np.testing.assert_allclose(wheel_pose(WHEEL, ground, q),
                                   relative_pose(WHEEL.surface, ground, q), atol=1e-14)
        st = wheel_state(WHEEL, ground, q)
        np.testing.assert_allclose(st.contact, ground.point(q[2], q[3]), atol=0)
        # centre height above the ground tangent plane: r1 + r2 sin u_w
        n = ground.normal(q[2], q[3])
        assert n @ (st.centre - st.contact) == pytest.approx(R1 + R2 * math.sin(q[0]))


def test_literal_slide_34T_places_the_contact_at_pi_minus_v() -> None:
    """Documents the correction: the slide's 3_4T at v gives the torus point at pi - v."""
    u, v = 1.1, 0.4
    T01, T12, T23, T34, T4w = slide_chain(WHEEL, Plane(), [u, math.pi - v, 0, 0, 0])
    p_lit = np.linalg.inv(T23 @ T34 @ T4w)[:3, 3]  # = slide chain evaluated at v
    rho = R2 + R1 * math.sin(u)
    np.testing.assert_allclose(p_lit, [R1 * math.cos(u), -math.cos(v) * rho, math.sin(v) * rho],
                               atol=1e-15)


def test_upright_torus_rolls_straight_at_r1_plus_r2_times_omega() -> None:
    w = 4.0
    q0 = np.array([math.pi / 2, 0.3, 1.0, 2.0, 0.6])
    tr = simulate_kinematics(WHEEL, Plane(), q0, lambda t, q: (w, 0.0, 0.0), 2.0, n_out=41)
    speed = np.linalg.norm(np.diff(tr.centre, axis=0), axis=1) / np.diff(tr.t)
    np.testing.assert_allclose(speed, (R1 + R2) * w, rtol=1e-9)
    np.testing.assert_allclose(tr.centre[:, 2], R1 + R2, atol=1e-12)
    np.testing.assert_allclose(tr.q[:, 0], math.pi / 2, atol=1e-12)  # stays upright
    np.testing.assert_allclose(tr.q[:, 4], q0[4], atol=1e-12)  # no turning
    np.testing.assert_allclose(tr.q[:, 1], q0[1] + w * tr.t, atol=1e-9)
    d = tr.contact[-1] - tr.contact[0]
    assert np.linalg.norm(d) == pytest.approx((R1 + R2) * w * 2.0, rel=1e-9)
    np.testing.assert_allclose(tr.centre[:, :2] - tr.contact[:, :2], 0.0, atol=1e-12)
    assert tr.max_slip_speed < 1e-9


def _circle_radius(xy: np.ndarray) -> tuple[float, float]:
    """Algebraic least-squares circle fit: (radius, max radial residual)."""
    A = np.column_stack((2 * xy[:, 0], 2 * xy[:, 1], np.ones(len(xy))))
    b = np.sum(xy * xy, axis=1)
    cx, cy, c = np.linalg.lstsq(A, b, rcond=None)[0]
    r = math.sqrt(c + cx * cx + cy * cy)
    return r, float(np.max(np.abs(np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) - r)))


@pytest.mark.parametrize("tilt", [0.3, -0.5])
def test_tilted_torus_traces_the_circle_geometry_predicts(tilt: float) -> None:
    """No spin about the normal: the torus rolls like a cone about the point where its
    axle meets the ground, at distance (r2 + r1 sin u)/|cos u| from the contact."""
    u = math.pi / 2 - tilt
    q0 = np.array([u, 0.0, 0.0, 0.0, 0.2])
    tr = simulate_kinematics(WHEEL, Plane(), q0, lambda t, q: (3.0, 0.0, 0.0), 3.0, n_out=61)
    rho = R2 + R1 * math.sin(u)
    R_contact = rho / abs(math.cos(u))
    R_centre = abs(rho / math.cos(u) - R2 * math.cos(u))
    r, res = _circle_radius(tr.contact[:, :2])
    assert r == pytest.approx(R_contact, rel=1e-9) and res < 1e-9
    r, res = _circle_radius(tr.centre[:, :2])
    assert r == pytest.approx(R_centre, rel=1e-9) and res < 1e-9
    np.testing.assert_allclose(tr.q[:, 0], u, atol=1e-12)
    assert tr.max_slip_speed < 1e-9


def test_initial_rolling_state_has_the_requested_heading_and_speed() -> None:
    terr = BSplineTerrain.fit(synthetic_elevation(2, amplitude=0.3))
    for heading, speed, tilt in [(0.5, 1.0, 0.0), (-2.0, 0.7, 0.2)]:
        x0 = initial_rolling_state(WHEEL, terr, 4.0, 5.0, heading, speed, tilt)
        st = wheel_state(WHEEL, terr, x0[:5])
        vc = np.cross(x0[5:], st.centre - st.contact)
        assert np.linalg.norm(vc) == pytest.approx(speed, rel=1e-12)
        assert math.atan2(vc[1], vc[0]) == pytest.approx(heading, abs=1e-12)
        assert x0[0] == pytest.approx(math.pi / 2 - tilt)


def test_upright_wheel_rolls_down_an_incline_with_the_closed_form_acceleration() -> None:
    """a = g sin(alpha) / (1 + I_axle / (m (r1 + r2)^2)), straight down the slope."""
    alpha = 0.2
    plane = Plane(e1=np.array([math.cos(alpha), 0.0, -math.sin(alpha)]))
    x0 = initial_rolling_state(WHEEL, plane, 0.0, 0.0, 0.0, 0.0)
    tr = simulate_dynamics(WHEEL, plane, x0, 1.0, n_out=11)
    Rr = R1 + R2
    a = G_EARTH * math.sin(alpha) / (1 + WHEEL.inertia[0, 0] / (WHEEL.mass * Rr * Rr))
    e1 = plane.e1
    s = (tr.centre - tr.centre[0]) @ e1
    np.testing.assert_allclose(s, 0.5 * a * tr.t**2, rtol=0, atol=1e-9)
    np.testing.assert_allclose(tr.centre[:, 1], tr.centre[0, 1], atol=1e-9)  # no drift sideways
    assert tr.max_slip_speed < 1e-9
    assert tr.energy_drift_rel() < 1e-8


def test_steady_straight_rolling_on_flat_ground_is_a_solution() -> None:
    x0 = initial_rolling_state(WHEEL, Plane(), 0.0, 0.0, 0.3, 2.0)
    tr = simulate_dynamics(WHEEL, Plane(), x0, 1.0, n_out=11)
    np.testing.assert_allclose(tr.omega, np.broadcast_to(x0[5:], tr.omega.shape), atol=1e-9)
    d = tr.centre[-1] - tr.centre[0]
    np.testing.assert_allclose(d, [2.0 * math.cos(0.3), 2.0 * math.sin(0.3), 0.0], atol=1e-9)


def test_wheel_rolling_down_bspline_terrain_has_no_slip_and_conserves_energy() -> None:
    """Lecture's dynamic analysis (reconstruction): torus rolls and turns on uneven ground.

    Tolerances: slip < 1e-7 m/s (issue); energy drift below 1e-7 of the kinetic
    energy scale, with DOP853 at rtol = 1e-10 (measured ~1e-10).
    """
    terr = BSplineTerrain.fit(synthetic_elevation(3, amplitude=0.15, slope=(-0.1, 0.0)))
    x0 = initial_rolling_state(WHEEL, terr, 1.0, 5.0, 0.0, 1.5, 0.05)
    tr = simulate_dynamics(WHEEL, terr, x0, 1.5, n_out=61, edge_margin=0.5)
    assert tr.t[-1] == pytest.approx(1.5)
    assert tr.max_slip_speed < 1e-7
    assert tr.energy_drift_rel() < 1e-7
    # it really exchanges energy and leaves the straight line / upright pose
    assert tr.kinetic[-1] > 1.1 * tr.kinetic[0]
    assert np.ptp(tr.q[:, 0]) > 0.01 and np.ptp(tr.q[:, 4]) > 0.01


def test_gruebler_counts_of_the_lecture_configurations() -> None:
    assert gruebler_dof(8, [1] * 6 + [3] * 3) == 3
    assert gruebler_dof(11, [1] * 9 + [3] * 3) == 6
    for dof, (N, J, F) in {3: (8, 9, 15), 6: (11, 12, 18)}.items():
        m = three_wheeled_robot(dof)
        assert (m.n_links, m.n_joints, m.sum_freedoms, m.dof) == (N, J, F, dof)
    assert gruebler_dof(4, [1, 1, 1, 1], space_dof=3) == 1  # planar four-bar
    with pytest.raises(ParameterError):
        three_wheeled_robot(4)
    with pytest.raises(ParameterError):
        gruebler_dof(3, [7])


@pytest.mark.slow
def test_torus_cases_run_and_report_their_metrics(tmp_path) -> None:
    from wmr_apps.cases.cli import run_case

    kin = run_case("torus-single-kinematics", tmp_path / "kin")
    assert kin["status"] == "ok" and kin["completed"]
    assert kin["max_slip_speed_mps"] < 1e-7
    dyn = run_case("torus-single-dynamics", tmp_path / "dyn")
    assert dyn["status"] == "ok" and dyn["completed"]
    assert dyn["max_slip_speed_mps"] < 1e-7 and dyn["energy_drift_rel"] < 1e-7
    assert dyn["height_drop_m"] > 0.3  # it rolled downhill
    for name in ("fig21_uw_vw_psi.png", "fig22_traces.png", "trajectory.csv"):
        assert (tmp_path / "kin" / name).stat().st_size > 0
    for name in ("fig24_traces.png", "fig25_uw_vw_psi.png", "fig26_slip_velocity.png"):
        assert (tmp_path / "dyn" / name).stat().st_size > 0
