"""Controllers of the omni robot (lecture 1, "Control"): Cartesian PID, the
model-based (computed-torque) law and an LQR, all on one face.

Face (INTERFACES.md): the reference ``(X_d, X_d_dot, X_d_ddot)`` and the
measured ``(X, X_dot)``, all in {0} with ``X = (x, y, psi)``; output the
three wheel torques ``tau`` [N m], each clipped to ``[-tau_max, tau_max]``.

Modelling choices:

* Errors are ``e = X_d - X`` in {0}; the heading error is wrapped to (-pi, pi].
* A Cartesian generalized force ``F`` in {0} is rotated into the body frame and
  mapped to torques with ``tau = [R]^-T F_body`` (power balance, see
  :mod:`wmr_models.omni`; the slides' ``[R]^T`` is not power-consistent).
* PID: ``F = Kv e_dot + Kp e + Ki int(e)`` with scalar gains applied to all
  three axes (the lecture's equal gains, in N/m, N s/m, N/(m s) and the
  rotational counterparts), integral state ``int(e)``.
* Computed torque (the lecture's model-based law with ideal rolling):
  ``tau' = X_d_ddot + Kv e_dot + Kp e`` is the desired acceleration in {0};
  it is converted exactly to body-frame ``nu_dot`` and
  ``tau = [R]^-T ([M*] nu_dot + psi_dot [Q] nu)``. ``Ki`` is not used by this
  law (the lecture's tau' has no integral term).
* LQR: designed with ``control.lqr`` on the ideal-rolling model linearised at
  ``psi_dot = 0``, in body-frame error coordinates ``z = (int e, e, e_dot)``
  (body-rotated), plus the computed-torque feed-forward of ``X_d_ddot``. The
  weights ``Q = diag(q_int, q_pos, q_vel)`` per axis and ``R = r_tau I``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from wmr_models.errors import require_nonnegative, require_positive
from wmr_models.omni import OmniRobot, rot2, world_to_body_acceleration, world_to_body_velocity

KP_LECTURE = 15.0
KV_LECTURE = 2.0 * math.sqrt(15.0)
KI_LECTURE = 0.1
#: the default torque limit [N m]: high enough to be no limit
TAU_MAX_NONE = 1.0e6


def wrap_angle(a: float) -> float:
    """Wrap an angle to (-pi, pi]."""
    return math.pi - (math.pi - a) % (2.0 * math.pi)


@dataclass(frozen=True)
class Gains:
    """Equal gains on x, y, psi (lecture: Kp = 15, Kv = 2 sqrt(15), Ki = 0.1); tau_max [N m] > 0."""

    Kp: float = KP_LECTURE
    Kv: float = KV_LECTURE
    Ki: float = KI_LECTURE
    tau_max: float = TAU_MAX_NONE

    def __post_init__(self) -> None:
        require_nonnegative("Kp", self.Kp)
        require_nonnegative("Kv", self.Kv)
        require_nonnegative("Ki", self.Ki)
        require_positive("tau_max [N.m]", self.tau_max)


def tracking_error(ref_pose: ArrayLike, ref_vel: ArrayLike, pose: ArrayLike, vel: ArrayLike):
    """``(e, e_dot)`` in {0}, heading error wrapped."""
    e = np.asarray(ref_pose, dtype=float) - np.asarray(pose, dtype=float)
    e[2] = wrap_angle(e[2])
    e_dot = np.asarray(ref_vel, dtype=float) - np.asarray(vel, dtype=float)
    return e, e_dot


def force_to_torque(robot: OmniRobot, psi: float, F_world: ArrayLike) -> np.ndarray:
    """``tau = [R]^-T F_body`` for a generalized force (Fx, Fy, Mz) given in {0}."""
    F = np.asarray(F_world, dtype=float)
    Fb = np.array([*(rot2(psi).T @ F[:2]), F[2]])
    return np.linalg.solve(robot.geometry.R.T, Fb)


def saturate(tau: np.ndarray, tau_max: float) -> np.ndarray:
    return np.clip(tau, -tau_max, tau_max)


def pid_torques(
    robot: OmniRobot, gains: Gains, ref_pose, ref_vel, pose, vel, integral
) -> np.ndarray:
    """Cartesian PID torques; ``integral`` is the state ``int(X_d - X) dt``."""
    e, e_dot = tracking_error(ref_pose, ref_vel, pose, vel)
    F = gains.Kv * e_dot + gains.Kp * e + gains.Ki * np.asarray(integral, dtype=float)
    return saturate(force_to_torque(robot, float(pose[2]), F), gains.tau_max)


def integral_rate(ref_pose, pose) -> np.ndarray:
    """Time derivative of the PID/LQR integral state: the pose error (heading wrapped)."""
    e = np.asarray(ref_pose, dtype=float) - np.asarray(pose, dtype=float)
    e[2] = wrap_angle(e[2])
    return e


def inverse_dynamics_torques(robot: OmniRobot, pose, vel, acc_world) -> np.ndarray:
    """Ideal-rolling torques that produce the {0} acceleration ``acc_world``."""
    psi = float(pose[2])
    nu = world_to_body_velocity(psi, vel)
    nu_dot = world_to_body_acceleration(psi, nu, acc_world)
    gen = robot.M_star @ nu_dot + nu[2] * (robot.inertia.Q @ nu)
    return np.linalg.solve(robot.geometry.R.T, gen)


def computed_torque(
    robot: OmniRobot, gains: Gains, ref_pose, ref_vel, ref_acc, pose, vel
) -> np.ndarray:
    """The lecture's model-based law ``tau = [R]^-T [M*] tau' + beta`` (module docstring)."""
    e, e_dot = tracking_error(ref_pose, ref_vel, pose, vel)
    tau_prime = np.asarray(ref_acc, dtype=float) + gains.Kv * e_dot + gains.Kp * e
    return saturate(inverse_dynamics_torques(robot, pose, vel, tau_prime), gains.tau_max)


@dataclass(frozen=True)
class LQRDesign:
    """LQR weights and the resulting gain (3 x 9, on body-frame ``(int e, e, e_dot)``)."""

    robot: OmniRobot
    q_int: float = 100.0
    q_pos: float = 1.0e4
    q_vel: float = 1.0e3
    r_tau: float = 1.0e-2
    tau_max: float = TAU_MAX_NONE
    K: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        for name in ("q_int", "q_pos", "q_vel"):
            require_nonnegative(name, getattr(self, name))
        require_positive("r_tau", self.r_tau)
        require_positive("tau_max [N.m]", self.tau_max)
        object.__setattr__(self, "K", lqr_gain(self.robot, self.q_int, self.q_pos, self.q_vel,
                                               self.r_tau))


def ideal_rolling_linear_model(robot: OmniRobot):
    """(A, B) of the ideal-rolling model at psi_dot = 0 in error coordinates.

    State ``z = (int e, e, e_dot)`` (9), input ``tau`` (3): ``e_ddot = -M*^-1 R^T tau`` (+ ref).
    """
    Minv_RT = np.linalg.solve(robot.M_star, robot.geometry.R.T)
    I3, Z3 = np.eye(3), np.zeros((3, 3))
    A = np.block([[Z3, I3, Z3], [Z3, Z3, I3], [Z3, Z3, Z3]])
    B = np.vstack([Z3, Z3, -Minv_RT])
    return A, B


def lqr_gain(robot: OmniRobot, q_int: float, q_pos: float, q_vel: float, r_tau: float):
    """State-feedback gain ``K`` (tau = -K z) from ``control.lqr``."""
    import control  # local import: python-control is slow to import

    A, B = ideal_rolling_linear_model(robot)
    Q = np.diag([q_int] * 3 + [q_pos] * 3 + [q_vel] * 3)
    K, _, _ = control.lqr(A, B, Q, r_tau * np.eye(3))
    return np.asarray(K)


def lqr_torques(design: LQRDesign, ref_pose, ref_vel, ref_acc, pose, vel, integral) -> np.ndarray:
    """LQR feedback (body-rotated errors) plus ideal-rolling feed-forward of ``X_d_ddot``."""
    psi = float(pose[2])
    e, e_dot = tracking_error(ref_pose, ref_vel, pose, vel)
    Rt = rot2(psi).T

    def body(v):
        v = np.asarray(v, dtype=float)
        return np.array([*(Rt @ v[:2]), v[2]])

    z = np.concatenate([body(integral), body(e), body(e_dot)])
    tau_ff = inverse_dynamics_torques(design.robot, pose, vel, ref_acc)
    return saturate(tau_ff - design.K @ z, design.tau_max)


class ScalarComputedTorque:
    """:func:`computed_torque` for one robot and gain set in scalar ``math`` (per-step path).

    ``[M*]`` and ``[R]^-T`` are formed once; each call works on Python floats.
    Equal to the vector form to rounding (``tests/test_fast_paths.py``).
    """

    def __init__(self, robot: OmniRobot, gains: Gains) -> None:
        self.Ms = tuple(tuple(float(v) for v in row) for row in robot.M_star)
        self.RinvT = tuple(tuple(float(v) for v in row)
                           for row in np.linalg.inv(robot.geometry.R.T))
        self.M_p = robot.inertia.M_p
        self.Kp, self.Kv, self.tau_max = gains.Kp, gains.Kv, gains.tau_max

    def __call__(self, ref_pose, ref_vel, ref_acc, pose, vel) -> tuple[float, float, float]:
        Kp, Kv = self.Kp, self.Kv
        e2 = wrap_angle(ref_pose[2] - pose[2])
        acc = [ref_acc[k] + Kv * (ref_vel[k] - vel[k]) + Kp * (ref_pose[k] - pose[k])
               for k in range(2)]
        acc.append(ref_acc[2] + Kv * (ref_vel[2] - vel[2]) + Kp * e2)
        c, s = math.cos(pose[2]), math.sin(pose[2])
        u, w, wz = c * vel[0] + s * vel[1], -s * vel[0] + c * vel[1], vel[2]
        # body-frame nu_dot from the {0} acceleration (world_to_body_acceleration)
        nd = (c * acc[0] + s * acc[1] + wz * w, -s * acc[0] + c * acc[1] - wz * u, acc[2])
        Mp = self.M_p
        q = (-Mp * w * wz, Mp * u * wz, 0.0)  # psi_dot [Q] nu
        gen = [row[0] * nd[0] + row[1] * nd[1] + row[2] * nd[2] + q[k]
               for k, row in enumerate(self.Ms)]
        tm = self.tau_max
        return tuple(min(max(row[0] * gen[0] + row[1] * gen[1] + row[2] * gen[2], -tm), tm)
                     for row in self.RinvT)
