"""Controllers: computed torque gives the exact linear error dynamics on the ideal-rolling
model, the torque map is power-consistent, LQR is stable and tracks, saturation."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from wmr_models import controllers as ctl
from wmr_models.errors import ParameterError
from wmr_models.omni import (
    OmniGeometry,
    OmniRobot,
    PlatformInertia,
    body_to_world_velocity,
    ideal_rolling_dynamics,
    world_to_body_velocity,
)
from wmr_models.trajectory import Shape, Trajectory

ROBOT = OmniRobot()
angles = st.floats(-math.pi, math.pi)
vals = st.floats(-10.0, 10.0)


def _closed_loop_ideal(traj: Trajectory, law, x0: np.ndarray, t_end: float, t_eval):
    """Ideal-rolling robot (pose in {0}, body velocity) under ``law`` (+ integral state)."""

    def f(t, x):
        pose, nu, integ = x[0:3], x[3:6], x[6:9]
        psi = pose[2]
        vel = body_to_world_velocity(psi, nu)
        ref = traj.evaluate(t)
        tau = law(ref, pose, vel, integ)
        dx = np.empty(9)
        dx[0:3] = vel
        dx[3:6] = ideal_rolling_dynamics(ROBOT, psi, nu, tau)
        dx[6:9] = ctl.integral_rate(ref.pose, pose)
        return dx

    return solve_ivp(f, (0.0, t_end), x0, t_eval=t_eval, rtol=1e-11, atol=1e-12)


def _start(traj: Trajectory, e0, ed0) -> np.ndarray:
    ref = traj.evaluate(0.0)
    pose = ref.pose - np.asarray(e0)
    vel = ref.vel - np.asarray(ed0)
    return np.concatenate([pose, world_to_body_velocity(pose[2], vel), np.zeros(3)])


ASYMMETRIC = OmniRobot(geometry=OmniGeometry(L=(0.4, 0.5, 0.6), a=(0.1, 2.0, 4.3)),
                       inertia=PlatformInertia(M_p=40.0, I_p=4.0, I_w=(1.0, 2.0, 3.0)))


def _newton_plant(robot: OmniRobot, q, qd, tau) -> np.ndarray:
    """q_ddot of the ideal-rolling robot by Newton-Euler in {0} coordinates q = (x, y, psi),
    written here from the wheel layout alone (none of the library's [R], [M*], [Q] or
    body-frame maps). Wheel i pushes the platform with F_i along its rolling direction
    e_i = (-sin(a_i + psi), cos(a_i + psi)) at lever arm L_i:

        M_p x_ddot = sum F_i e_i,   I_p psi_ddot = sum F_i L_i,   I_i theta_ddot_i = tau_i - r F_i

    and rolls without slip, r theta_dot_i = e_i . x_dot + L_i psi_dot, differentiated:
    r theta_ddot_i = e_i . x_ddot + psi_dot e_i' . x_dot + L_i psi_ddot. (Substituting the
    constraint into the Lagrangian instead would be wrong: it is nonholonomic.)"""
    g, m = robot.geometry, robot.inertia
    a, L, r, Iw = np.array(g.a), np.array(g.L), g.r, np.array(m.I_w)
    c, s = np.cos(a + q[2]), np.sin(a + q[2])
    E = np.column_stack([-s, c])  # rows e_i
    dE = np.column_stack([-c, -s])  # rows de_i/dpsi
    # r (tau_i - r F_i) / I_i = e_i . (E^T F / M_p) + psi_dot e_i' . x_dot + L_i (L . F / I_p)
    A = E @ E.T / m.M_p + np.outer(L, L) / m.I_p + np.diag(r * r / Iw)
    F = np.linalg.solve(A, r * tau / Iw - qd[2] * (dE @ qd[:2]))
    return np.concatenate([E.T @ F / m.M_p, [L @ F / m.I_p]])


@pytest.mark.parametrize("robot", [ROBOT, ASYMMETRIC], ids=["lecture", "asymmetric"])
@pytest.mark.parametrize("shape", [Shape.CIRCLE, Shape.FIGURE_EIGHT])
def test_computed_torque_gives_exact_critically_damped_error(shape, robot) -> None:
    """e_ddot + Kv e_dot + Kp e = 0 with Kv = 2 sqrt(Kp): e = (e0 + (ed0 + w e0) t) exp(-w t).

    The plant is the test's own Newton-Euler model in {0} coordinates (_newton_plant), not the
    library model the controller inverts, so a sign or frame error in the shared model
    no longer cancels (plant: flip PlatformInertia.Q, i.e. the body-frame Coriolis term in
    both ideal_rolling_dynamics and the controller -> 8e-5 m off after 0.1 s; the old test,
    with the library model as plant, passes with it). The asymmetric robot (unequal L_i,
    I_i, irregular angles) couples translation and rotation, so the velocity terms act.
    Tolerance 1e-8 m: the solver runs at rtol 1e-11 over O(1) states.
    """
    gains = ctl.Gains()  # the lecture's Kp = 15, Kv = 2 sqrt(15)
    traj = Trajectory(shape=shape, speed=0.8, radius=2.0, psi0=0.3, heading=0.4)
    e0, ed0 = np.array([0.3, -0.2, 0.15]), np.array([0.1, 0.05, -0.4])
    T = np.linspace(0.0, 6.0, 61)

    def f(t, x):
        ref = traj.evaluate(t)
        tau = ctl.computed_torque(robot, gains, ref.pose, ref.vel, ref.acc, x[0:3], x[3:6])
        return np.concatenate([x[3:6], _newton_plant(robot, x[0:3], x[3:6], tau)])

    ref0 = traj.evaluate(0.0)
    x0 = np.concatenate([ref0.pose - e0, ref0.vel - ed0])
    sol = solve_ivp(f, (0.0, 6.0), x0, t_eval=T, rtol=1e-11, atol=1e-12)
    assert sol.success
    w = math.sqrt(gains.Kp)
    assert gains.Kv == pytest.approx(2 * w)
    for k, t in enumerate(T):
        ref = traj.evaluate(t)
        e = ref.pose - sol.y[0:3, k]
        expect = (e0 + (ed0 + w * e0) * t) * math.exp(-w * t)
        np.testing.assert_allclose(e, expect, rtol=0, atol=1e-8)
    # the heading does turn (psi_dot up to ~0.4 rad/s), so the velocity terms act
    assert np.abs(sol.y[5]).max() > 0.3


@settings(max_examples=100)
@given(psi=angles, v=st.tuples(vals, vals, vals), F=st.tuples(vals, vals, vals))
def test_force_to_torque_is_power_consistent(psi, v, F) -> None:
    """tau . theta_dot = F . X_dot for tau = [R]^-T F_body, theta_dot = [R] nu."""
    tau = ctl.force_to_torque(ROBOT, psi, F)
    nu = world_to_body_velocity(psi, v)
    theta_dot = ROBOT.geometry.inverse_kinematics(nu)
    scale = 1.0 + np.abs(tau).max() * np.abs(theta_dot).max()
    assert tau @ theta_dot == pytest.approx(np.dot(F, v), abs=1e-11 * scale)


def test_slides_R_transpose_map_is_not_power_consistent() -> None:
    """Documents the deviation from the slide's tau = [R]^T F (module docstring)."""
    F, v = np.array([10.0, 0.0, 0.0]), np.array([1.0, 0.0, 0.0])
    tau_slide = ROBOT.geometry.R.T @ F
    assert tau_slide @ ROBOT.geometry.inverse_kinematics(v) != pytest.approx(F @ v, rel=0.1)


def test_pid_terms_and_heading_wrap() -> None:
    g = ctl.Gains(Kp=2.0, Kv=3.0, Ki=5.0)
    pose, vel = np.array([1.0, 2.0, -math.pi + 0.1]), np.array([0.5, 0.0, 0.0])
    ref_pose = np.array([1.5, 1.0, math.pi - 0.1])  # heading error wraps to -0.2
    integ = np.array([0.1, 0.2, 0.3])
    tau = ctl.pid_torques(ROBOT, g, ref_pose, np.zeros(3), pose, vel, integ)
    F = 3.0 * (np.zeros(3) - vel) + 2.0 * np.array([0.5, -1.0, -0.2]) + 5.0 * integ
    np.testing.assert_allclose(tau, ctl.force_to_torque(ROBOT, pose[2], F), rtol=1e-12)
    assert ctl.wrap_angle(math.pi) == pytest.approx(math.pi)
    assert ctl.wrap_angle(-math.pi) == pytest.approx(math.pi)
    assert ctl.wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)


def test_lqr_gain_solves_the_riccati_equation_and_is_stable() -> None:
    design = ctl.LQRDesign(ROBOT)
    A, B = ctl.ideal_rolling_linear_model(ROBOT)
    Q = np.diag([design.q_int] * 3 + [design.q_pos] * 3 + [design.q_vel] * 3)
    Rw = design.r_tau * np.eye(3)
    P = scipy.linalg.solve_continuous_are(A, B, Q, Rw)
    np.testing.assert_allclose(design.K, np.linalg.solve(Rw, B.T @ P), rtol=1e-6,
                               atol=1e-8 * np.abs(design.K).max())
    eig = np.linalg.eigvals(A - B @ design.K)
    assert np.all(eig.real < -1e-3)


def _lqr_closed_loop(design: ctl.LQRDesign) -> tuple[np.ndarray, np.ndarray]:
    A, B = ctl.ideal_rolling_linear_model(ROBOT)
    return A, B @ design.K


def test_lqr_tracks_a_line_on_the_ideal_model() -> None:
    design = ctl.LQRDesign(ROBOT)
    traj = Trajectory(shape=Shape.LINE, speed=0.5, heading=0.7)
    T = np.linspace(0.0, 8.0, 81)

    def law(ref, pose, vel, integ):
        return ctl.lqr_torques(design, ref.pose, ref.vel, ref.acc, pose, vel, integ)

    sol = _closed_loop_ideal(traj, law, _start(traj, [0.2, -0.1, 0.2], [0.5, 0.0, 0.0]), 8.0, T)
    assert sol.success
    err = np.array([traj.evaluate(t).pose - sol.y[0:3, k] for k, t in enumerate(T)])
    assert np.abs(err[0]).max() > 0.1
    # the design's slowest closed-loop pole (the integral mode) sets the tail
    slow = -np.max(np.linalg.eigvals(np.subtract(*_lqr_closed_loop(design))).real)
    assert 0.05 < slow < 0.2  # measured 0.100: a 10 s integral time constant
    assert np.abs(err[-1]).max() < 0.01
    ratio = np.abs(err[-1]).max() / np.abs(err[-21]).max()  # over 2 s
    assert ratio == pytest.approx(math.exp(-2.0 * slow), rel=0.05)
    # the robot did travel along the line
    assert np.hypot(*(sol.y[0:2, -1] - sol.y[0:2, 0])) > 3.5


def test_torque_saturation() -> None:
    big = ctl.Gains(tau_max=1e9)
    small = ctl.Gains(tau_max=5.0)
    args = (np.array([5.0, -3.0, 1.0]), np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3))
    raw = ctl.computed_torque(ROBOT, big, *args)
    sat = ctl.computed_torque(ROBOT, small, *args)
    assert np.abs(raw).max() > 5.0
    np.testing.assert_array_equal(sat, np.clip(raw, -5.0, 5.0))
    raw_p = ctl.pid_torques(ROBOT, ctl.Gains(Kp=1e3, tau_max=1e9), args[0], *args[2:4],
                            args[3], np.zeros(3))
    sat_p = ctl.pid_torques(ROBOT, ctl.Gains(Kp=1e3, tau_max=5.0), args[0], *args[2:4],
                            args[3], np.zeros(3))
    np.testing.assert_array_equal(sat_p, np.clip(raw_p, -5.0, 5.0))
    d = ctl.LQRDesign(ROBOT, tau_max=5.0)
    tau = ctl.lqr_torques(d, args[0], np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3),
                          np.zeros(3))
    assert np.abs(tau).max() == pytest.approx(5.0)


@pytest.mark.parametrize(
    "factory, match",
    [
        (lambda: ctl.Gains(Kp=-1.0), "Kp"),
        (lambda: ctl.Gains(tau_max=0.0), "tau_max"),
        (lambda: ctl.LQRDesign(ROBOT, r_tau=0.0), "r_tau"),
        (lambda: ctl.LQRDesign(ROBOT, q_pos=-1.0), "q_pos"),
    ],
)
def test_bad_parameters_raise(factory, match) -> None:
    with pytest.raises(ParameterError, match=match):
        factory()
