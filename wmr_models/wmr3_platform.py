"""The three-wheeled robot's bodies without contact constraints (for compliant contact).

The bodies, joints and mass model of :mod:`wmr_models.wmr3.dynamics`
(platform, two rear wheels on passive tilt joints with the lecture's springs
and dampers, the front wheel on the steering joint with its steering link,
three wheel spins, reflected rotor inertias, steering damper; the same
:class:`~wmr_models.wmr3.WMR3Geometry` and
:class:`~wmr_models.wmr3.WMR3Inertia` records), but *no* contact
coordinates and no contact constraints: the ground acts only through the
contact forces F_c[i] applied at given points p[i] of wheel i.

Coordinates (12, the body coordinates of :mod:`wmr_models.wmr3`)
----------------------------------------------------------------
q = (x_c, y_c, z_c, gamma, beta, alpha, theta_1, theta_2, theta_3, delta_1,
delta_2, phi_3): platform centroid, ZYX Euler angles, wheel spins, rear tilts,
steering; the state is X = (q, s), s = q' (24 first-order ODEs). The wheel
chains are :func:`wmr_models.wmr3.chain_wheel_pose`.

Equations of motion (Newton-Euler projected on the 12 coordinates)
------------------------------------------------------------------
With v_b = J_b s, omega_b = W_b s for the five bodies (platform, wheels 1-3,
steering link; J_b, W_b 3 x 12 in {0}),

    M(q) s' = Q_joint + sum_b [J_b^T m_b (g - a0_b) - W_b^T (I_b alpha0_b + omega_b x I_b omega_b)]
              + sum_i [J_Ci^T F_i + W_wi^T ((p_i - C_i) x F_i)]

M = sum_b m_b J_b^T J_b + W_b^T I_b W_b + diag(rotor inertias on theta_1,
theta_2, phi_3). The velocity-product accelerations a0_b = J_b' s,
alpha0_b = W_b' s are in closed form: with the Euler-rate matrix E (omega_p =
E (gamma', beta', alpha')), alpha0_p = E' (gamma', beta', alpha'); a wheel
centre at rho = C_i - p has a0 = alpha0_p x rho + omega_p x (omega_p x rho);
rear wheel omega = omega_p + delta_i' x_p + theta_i' a_i with
alpha0 = alpha0_p + delta_i' omega_p x x_p + theta_i' (omega_p + delta_i' x_p) x a_i;
front wheel (steering axis z_p) likewise. Q_joint: tau_1, tau_2 on theta_1,
theta_2, tau_3 on phi_3, -k_s delta_i - c_s delta_i' on the tilts, -c phi_3'
on the steering. Gravity 9.81 m/s^2 along -z of {0}.

Energy: E = sum_b ½ (m_b |v_b|^2 + omega_b . I_b omega_b) + ½ rotor terms
+ g sum_b m_b z_b + ½ k_s |delta|^2 (:func:`energy`); its rate is the power
of the actuators and contact forces minus the joint dampers' dissipation
(:func:`power_balance`, checked in the tests).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from typing import NamedTuple, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wmr_models.errors import ParameterError
from wmr_models.integrate import rk4_steps
from wmr_models.wmr3 import (
    WMR3Geometry,
    WMR3Inertia,
    chain_wheel_pose,
    consistent_state,
    platform_rotation,
)

__all__ = [
    "N_Q",
    "PlatformEval",
    "PlatformKinematics",
    "WheelKinematics",
    "energy",
    "evaluate_platform",
    "initial_platform_state",
    "mass_and_forces",
    "per_records",
    "platform_accelerations",
    "platform_kinematics",
    "power_balance",
    "step",
    "wheel_kinematics",
]

Vec = NDArray[np.float64]
#: Number of coordinates q (and rates s).
N_Q = 12
N_BODIES = 5  # platform, wheels 1-3, steering link
T = TypeVar("T")
_ACT = (6, 7, 11)


def _euler_rate(gamma: float, beta: float, gd: float, bd: float) -> tuple[Vec, Vec]:
    """(E, E'): omega_p = E (gamma', beta', alpha') and its time derivative."""
    cg, sg, cb, sb = math.cos(gamma), math.sin(gamma), math.cos(beta), math.sin(beta)
    E = np.array([[0.0, -sg, cb * cg], [0.0, cg, cb * sg], [1.0, 0.0, -sb]])
    Ed = np.array(
        [
            [0.0, -cg * gd, -sb * cg * bd - cb * sg * gd],
            [0.0, -sg * gd, -sb * sg * bd + cb * cg * gd],
            [0.0, 0.0, -cb * bd],
        ]
    )
    return E, Ed


def _cross(a: Vec, b: Vec) -> Vec:
    """a x b for 3-vectors (np.cross costs about 20x more per call)."""
    a0, a1, a2 = float(a[0]), float(a[1]), float(a[2])
    b0, b1, b2 = float(b[0]), float(b[1]), float(b[2])
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def _skew(a: Vec) -> Vec:
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


class WheelKinematics(NamedTuple):
    """Per-wheel kinematics in {0}: centres (3, 3) m, axles (3, 3) unit, centre
    velocities v_c (3, 3) m/s, wheel angular velocities w (3, 3) rad/s (wheel index first)."""

    centre: Vec
    axle: Vec
    v_c: Vec
    w: Vec


def per_records(fn: Callable[[WMR3Geometry, WMR3Inertia], T]
                ) -> Callable[[WMR3Geometry, WMR3Inertia], T]:
    """``fn(geom, inertia)`` computed once per pair of record objects (both frozen; keyed
    on their identity, as they hold arrays and do not hash), for constants derived from
    the records on a hot path; at most 64 pairs are kept."""
    cache: dict = {}

    @functools.wraps(fn)
    def cached(geom: WMR3Geometry, inertia: WMR3Inertia) -> T:
        hit = cache.get((id(geom), id(inertia)))
        if hit is not None and hit[0] is geom and hit[1] is inertia:
            return hit[2]
        value = fn(geom, inertia)
        if len(cache) > 64:
            cache.clear()
        cache[(id(geom), id(inertia))] = (geom, inertia, value)
        return value

    return cached


@per_records
def _body_inertias(geom: WMR3Geometry, inertia: WMR3Inertia) -> tuple[Vec, Vec]:
    """(5, 3, 3) inertias in the body frames (platform, wheels 1-3, steering link) and the
    masses (5,)."""
    Js = inertia.steering_inertia
    Ib = np.array([inertia.plate_inertia(geom), geom.wheel.inertia, geom.wheel.inertia,
                   geom.wheel.inertia, np.diag([Js / 2, Js / 2, Js])])  # fmt: skip
    return Ib, _masses(geom, inertia)


def _cross_rows(a: Vec, b: Vec) -> Vec:
    """Row-wise a x b for (n, 3) arrays."""
    return np.stack((a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]), axis=1)  # fmt: skip


class PlatformKinematics:
    """At one state: Jacobians J, W (5, 3, 12), bias accelerations a0, alpha0 (5, 3),
    inertias I0 (5, 3, 3) in {0}, body positions (5, 3), wheel axles (3, 3), v, w (5, 3);
    masses m (5,)."""

    __slots__ = ("J", "W", "a0", "al0", "I0", "pos", "axle", "v", "w", "m")

    def __init__(self, geom: WMR3Geometry, inertia: WMR3Inertia, q: Vec, s: Vec) -> None:
        ch = chain_wheel_pose(geom, q)
        E, Ed = _euler_rate(q[3], q[4], s[3], s[4])
        Rp = platform_rotation(q[3], q[4], q[5])
        wp = E @ s[3:6]
        alp = Ed @ s[3:6]
        J = np.zeros((N_BODIES, 3, N_Q))
        W = np.zeros((N_BODIES, 3, N_Q))
        J[:, :, 0:3] = np.eye(3)
        W[:, :, 3:6] = E
        a0 = np.zeros((N_BODIES, 3))
        al0 = np.empty((N_BODIES, 3))
        al0[:] = alp
        pos = np.empty((N_BODIES, 3))
        pos[0] = q[0:3]
        axle = np.empty((3, 3))
        R = np.empty((N_BODIES, 3, 3))
        R[0] = R[4] = Rp
        for i in range(3):
            rho = ch[i].C_chain - q[0:3]
            pos[1 + i] = ch[i].C_chain
            J[1 + i, :, 3:6] = -_skew(rho) @ E
            a0[1 + i] = _cross(alp, rho) + _cross(wp, _cross(wp, rho))
            j_axis, a_i = ch[i].axes  # tilt (x_p) or steering (z_p) axis; spin axis
            jc, sc = (9 + i, 6 + i) if i < 2 else (11, 8)
            W[1 + i, :, jc] = j_axis
            W[1 + i, :, sc] = a_i
            w_joint = wp + s[jc] * j_axis
            al0[1 + i] += s[jc] * _cross(wp, j_axis) + s[sc] * _cross(w_joint, a_i)
            axle[i] = a_i
            R[1 + i] = ch[i].R_chain
        J[4], a0[4], pos[4] = J[3], a0[3], pos[3]
        W[4, :, 11] = Rp[:, 2]
        al0[4] += s[11] * _cross(wp, Rp[:, 2])
        Ib, self.m = _body_inertias(geom, inertia)
        self.I0 = R @ Ib @ R.transpose(0, 2, 1)
        self.J, self.W, self.a0, self.al0 = J, W, a0, al0
        self.pos, self.axle = pos, axle
        self.v, self.w = J @ s, W @ s

    def wheels(self) -> WheelKinematics:
        """Wheel centres, axles, centre velocities and angular velocities."""
        return WheelKinematics(
            self.pos[1:4].copy(), self.axle, self.v[1:4].copy(), self.w[1:4].copy()
        )


def _split(X: ArrayLike) -> tuple[Vec, Vec]:
    X = np.asarray(X, dtype=float).reshape(-1)
    if X.shape != (2 * N_Q,) or not np.all(np.isfinite(X)):
        raise ParameterError("platform state X", f"shape {X.shape}", f"finite ({2 * N_Q},)")
    return X[:N_Q], X[N_Q:]


def _masses(geom: WMR3Geometry, inertia: WMR3Inertia) -> Vec:
    m = geom.wheel.mass
    return np.array([inertia.platform_mass, m, m, m, 0.0])


def platform_kinematics(
    geom: WMR3Geometry, inertia: WMR3Inertia, X: ArrayLike
) -> PlatformKinematics:
    """:class:`PlatformKinematics` at state X (24,)."""
    q, s = _split(X)
    return PlatformKinematics(geom, inertia, q, s)


def wheel_kinematics(geom: WMR3Geometry, inertia: WMR3Inertia, X: ArrayLike) -> WheelKinematics:
    """Wheel centres, axles, centre velocities and angular velocities at state X (in {0})."""
    return platform_kinematics(geom, inertia, X).wheels()


class PlatformEval(NamedTuple):
    """One evaluation: sdot (12,) (rad/s^2, m/s^2); wheels (kinematics); com (3,) m;
    f_r (3,) N and n_r (3,) N m (net load at the CoM, contact forces excluded,
    gravity - inertial, as :mod:`wmr_models.wmr3.dynamics`); Qj (12,) joint forces;
    M (12, 12) the mass matrix."""

    sdot: Vec
    wheels: WheelKinematics
    com: Vec
    f_r: Vec
    n_r: Vec
    Qj: Vec
    M: Vec


def _joint_forces(inertia: WMR3Inertia, q: Vec, s: Vec, tau: Vec) -> Vec:
    Q = np.zeros(N_Q)
    Q[list(_ACT)] = tau
    Q[9:11] = -inertia.tilt_stiffness * q[9:11] - inertia.tilt_damping * s[9:11]
    Q[11] -= inertia.steering_damping * s[11]
    return Q


def _mass_and_forces(inertia: WMR3Inertia, k: PlatformKinematics, q: Vec, s: Vec, tau: Vec,
                     F: Vec, P: Vec) -> tuple[Vec, Vec, Vec, Vec]:
    """(M, f, Q_joint, I0 w): M s' = f (module docstring) at the state of ``k``."""
    m = k.m
    g = np.array([0.0, 0.0, -inertia.gravity])
    Qj = _joint_forces(inertia, q, s, tau)
    M = np.einsum("b,bki,bkj->ij", m, k.J, k.J) + np.einsum("bki,bkl,blj->ij", k.W, k.I0, k.W)
    M[_ACT, _ACT] += inertia.rotor_inertias
    Iw = np.einsum("bij,bj->bi", k.I0, k.w)
    f = (Qj + np.einsum("bki,bk->i", k.J, m[:, None] * (g - k.a0))
         - np.einsum("bki,bk->i", k.W, np.einsum("bij,bj->bi", k.I0, k.al0)
                     + _cross_rows(k.w, Iw)))
    f += np.einsum("bki,bk->i", k.J[1:4], F) + np.einsum(
        "bki,bk->i", k.W[1:4], _cross_rows(P - k.pos[1:4], F))
    return M, f, Qj, Iw


def mass_and_forces(geom: WMR3Geometry, inertia: WMR3Inertia, kin: PlatformKinematics,
                    X: Vec, tau: Vec, F_c: Vec, p: Vec) -> tuple[Vec, Vec]:
    """(M (12, 12), f (12,)) with M s' = f at X (``kin``: its kinematics), for torques
    ``tau`` and contact forces F_c at p (:func:`evaluate_platform` without its loads)."""
    M, f, _, _ = _mass_and_forces(inertia, kin, X[:N_Q], X[N_Q:], tau, F_c, p)
    return M, f


def evaluate_platform(
    geom: WMR3Geometry,
    inertia: WMR3Inertia,
    X: ArrayLike,
    tau: ArrayLike,
    F_c: ArrayLike,
    p: ArrayLike,
    kin: PlatformKinematics | None = None,
) -> PlatformEval:
    """Accelerations and loads at X for torques tau (3,) N m and contact forces
    F_c (3, 3) N on wheel i applied at points p (3, 3) m (rows = wheels, {0}).
    ``kin``: :func:`platform_kinematics` at the same X, if already computed."""
    q, s = _split(X)
    tau = np.asarray(tau, dtype=float).reshape(3)
    F = np.asarray(F_c, dtype=float).reshape(3, 3)
    P = np.asarray(p, dtype=float).reshape(3, 3)
    k = PlatformKinematics(geom, inertia, q, s) if kin is None else kin
    m = k.m
    g = np.array([0.0, 0.0, -inertia.gravity])
    M, f, Qj, Iw = _mass_and_forces(inertia, k, q, s, tau, F, P)
    sdot = np.linalg.solve(M, f)
    a = np.einsum("bij,j->bi", k.J, sdot) + k.a0
    al = np.einsum("bij,j->bi", k.W, sdot) + k.al0
    com = (m @ k.pos) / m.sum()
    f_r = m.sum() * g - (m[:, None] * a).sum(axis=0)
    n_r = -(np.einsum("bij,bj->i", k.I0, al) + _cross_rows(k.w, Iw).sum(axis=0)
            + _cross_rows(k.pos - com, m[:, None] * a).sum(axis=0))
    return PlatformEval(sdot, k.wheels(), com, f_r, n_r, Qj, M)


def platform_accelerations(
    geom: WMR3Geometry,
    inertia: WMR3Inertia,
    X: ArrayLike,
    tau: ArrayLike,
    F_c: ArrayLike,
    p: ArrayLike,
) -> Vec:
    """X' = (s, s') (24,) for :func:`scipy.integrate.solve_ivp` (see :func:`evaluate_platform`)."""
    ev = evaluate_platform(geom, inertia, X, tau, F_c, p)
    return np.concatenate((np.asarray(X, dtype=float)[N_Q:], ev.sdot))


def energy(geom: WMR3Geometry, inertia: WMR3Inertia, X: ArrayLike,
           kin: PlatformKinematics | None = None) -> Vec:
    """(kinetic, gravitational + tilt-spring potential) energy (J) at X (``kin``: its
    kinematics, if already computed)."""
    q, s = _split(X)
    k = PlatformKinematics(geom, inertia, q, s) if kin is None else kin
    m = _masses(geom, inertia)
    ke = 0.5 * sum(m[b] * k.v[b] @ k.v[b] + k.w[b] @ k.I0[b] @ k.w[b] for b in range(N_BODIES))
    ke += 0.5 * float(np.asarray(inertia.rotor_inertias) @ (s[list(_ACT)] ** 2))
    pe = inertia.gravity * float(m @ k.pos[:, 2]) + 0.5 * inertia.tilt_stiffness * float(
        q[9:11] @ q[9:11]
    )
    return np.array([float(ke), pe])


def power_balance(
    geom: WMR3Geometry,
    inertia: WMR3Inertia,
    X: ArrayLike,
    tau: ArrayLike,
    F_c: ArrayLike,
    p: ArrayLike,
) -> tuple[float, float, float]:
    """(actuator power, contact-force power, joint-damper dissipation) (W) at X.

    dE/dt = actuator + contact - dissipation (:func:`energy`); the contact
    power is sum_i F_i . (v_Ci + w_i x (p_i - C_i)).
    """
    q, s = _split(X)
    tau = np.asarray(tau, dtype=float).reshape(3)
    F = np.asarray(F_c, dtype=float).reshape(3, 3)
    P = np.asarray(p, dtype=float).reshape(3, 3)
    k = PlatformKinematics(geom, inertia, q, s)
    act = float(tau @ s[list(_ACT)])
    con = sum(
        float(F[i] @ (k.v[1 + i] + _cross(k.w[1 + i], P[i] - k.pos[1 + i]))) for i in range(3)
    )
    diss = inertia.tilt_damping * float(s[9:11] @ s[9:11]) + inertia.steering_damping * s[11] ** 2
    return act, con, float(diss)


def initial_platform_state(
    geom: WMR3Geometry,
    ground,
    x_c: float,
    y_c: float,
    gamma: float,
    joints: ArrayLike = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
) -> Vec:
    """Platform state X (24,) at rest with the three wheels touching ``ground`` (gap 0).

    The pose is the no-slip model's consistent state
    (:func:`wmr_models.wmr3.consistent_state`) for x_c, y_c (m), heading gamma
    (rad) and the joint angles ``joints`` = (theta_1..3, delta_1, delta_2, phi_3).
    """
    x = consistent_state(geom, ground, x_c, y_c, gamma, joints)
    return np.concatenate((x[:N_Q], np.zeros(N_Q)))


def step(
    geom: WMR3Geometry,
    inertia: WMR3Inertia,
    t: float,
    X: ArrayLike,
    h: float,
    tau: ArrayLike,
    F_c: ArrayLike,
    p: ArrayLike,
    n_sub: int = 1,
) -> Vec:
    """Advance X over [t, t + h] with tau, F_c, p held (zero-order hold): ``n_sub``
    classical RK4 sub-steps (:func:`wmr_models.integrate.rk4_steps`)."""
    tau = np.asarray(tau, dtype=float).reshape(3)
    F = np.asarray(F_c, dtype=float).reshape(3, 3)
    P = np.asarray(p, dtype=float).reshape(3, 3)

    def f(_t: float, x: Vec) -> Vec:
        return platform_accelerations(geom, inertia, x, tau, F, P)

    return rk4_steps(f, t, np.asarray(X, dtype=float), h, int(n_sub))
