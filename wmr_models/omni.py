"""The three-omni-wheel robot on flat ground (lecture 1; Balakrishna and Ghosal 1995).

Frames and conventions
----------------------
* {0} is the ground-plane frame, z up (normal to the plane). The platform pose
  is ``(x, y, psi)`` in {0}; its velocity is kept in the **body frame** as
  ``nu = (u, w, psi_dot)`` (the lecture's dynamics carry the body-frame
  Coriolis term ``psi_dot [Q] nu``, so its ``(x_dot, y_dot)`` are body-frame
  components). ``Rot(psi)`` maps body to {0}.
* Wheel ``i`` sits at angle ``a_i`` and distance ``L_i`` from the platform
  centre (the centre of mass), and rolls along ``(-sin a_i, cos a_i)`` in the
  body frame; its barrels let it slide freely along ``(cos a_i, sin a_i)``.
  A row of the lecture's [R] is ``(1/r)(-sin a_i, cos a_i, L_i)``; with
  ``a = (0, 2pi/3, 4pi/3)`` this is the lecture's matrix exactly.
* ``theta_dot = [R] nu`` is ideal rolling; ``sigma = [S] nu`` with rows
  ``(cos a_i, sin a_i, 0)`` are the sliding speeds. [S] has a zero column, so
  it is singular: ``psi_dot`` cannot be produced by sliding, and the robot
  cannot be controlled through the sigma_i.

Dynamics with slip (the lecture's six ODEs, plus optional in-plane gravity
``g_b`` and disturbance ``F_b, M_z`` in the body frame)::

    [M] nu_dot + psi_dot [Q] nu = r [R]^T F_t + (M_p g_b + F_b, M_z)
    [I] theta_ddot + r F_t = tau

with ``[M] = diag(M_p, M_p, I_p)``, ``[Q] = [[0,-M_p,0],[M_p,0,0],[0,0,0]]``,
``[I] = diag(I_w)``. ``M_p`` is the whole robot's mass (wheels included) and
the wheels' spin inertia enters only through ``[I]``.

Ideal rolling (``theta_dot = [R] nu`` enforced, ``F_t`` eliminated)::

    [M*] nu_dot + psi_dot [Q] nu = [R]^T tau + (external),   [M*] = [M] + [R]^T [I] [R]

Power balance ``tau . theta_dot = ([R]^T tau) . nu`` shows that a generalized
force ``F`` on ``nu`` is produced by the torques ``tau = [R]^-T F``: this is
the mapping consistent with the model-based law ``tau = [R]^-T ([M*] tau' + ...)``.
(The slides write ``tau = [R]^T F`` for the PID law; that is not
power-consistent, and we use ``[R]^-T`` for both controllers.)

Load transfer on the plane (used by TerrainContact): the normal loads N_i of the
three wheels follow from the platform not rotating about the in-plane axes::

    sum N_i = M g_n,   sum N_i dx_i = -h M (a_x - g_x),   sum N_i dy_i = -h M (a_y - g_y)

with ``(dx_i, dy_i)`` the contact points relative to the CoM in {0}, ``h`` the CoM
height and ``(g_x, g_y, -g_n)`` gravity in {0}. A negative N_i means that wheel
lifts off; the traction model then gives it zero force.

Traction-load feedback. With the slips fixed, ``F_t = diag(mu) N`` and ``N``
depends on the acceleration that ``F_t`` itself produces: ``N = N0 + K' F_t``.
The consistent forces solve ``(I - K) F_t = diag(mu) N0`` with the loop matrix
``K = diag(mu) dN/dF`` (``wmr_models.omni_sim.solve_traction_loop``). Its *loop margin*
``det(I - K)`` is 1 at zero slip. Where it reaches 0 the loop gain is 1: the
traction the slips demand transfers load onto the wheels that produce it as fast
as it is used, and no finite set of loads carries it. Beyond that
(``det(I - K) < 0``) the algebraic solution still exists but is an *unstable*
equilibrium of any load dynamics (pitch compliance, tyre deflection): with
``eps N' = N0 - (I - K') N`` one eigenvalue of ``I - K'`` is negative, so a real
robot pitches until a wheel unloads. This is a different event from a wheel's
load falling to zero at a stable loop margin. For three omni wheels at distance
``L`` (120 degrees apart) the margin is ``1 + (h/L)^2/3 (mu1 mu2 + mu1 mu3 + mu2 mu3)``,
so it can reach 0 only when ``h_com > sqrt(3) L / mu_max``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from wmr_models.errors import (
    ParameterError,
    SingularGeometryError,
    require_finite,
    require_nonnegative,
    require_positive,
)

G_EARTH = 9.81  #: standard gravity used by the cases [m/s2]


def rot2(psi: float) -> np.ndarray:
    """Planar rotation matrix body -> {0}."""
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s], [s, c]])


def _triple(name: str, value: ArrayLike) -> tuple[float, float, float]:
    arr = np.broadcast_to(np.asarray(value, dtype=float), (3,))
    if not np.all(np.isfinite(arr)):
        raise ParameterError(name, value, "three finite numbers")
    return tuple(float(v) for v in arr)  # type: ignore[return-value]


@dataclass(frozen=True)
class OmniGeometry:
    """Wheel layout of a three-omni-wheel platform.

    r: wheel radius [m] > 0; L: distance of each wheel's contact from the centre
    [m] >= 0 (the lecture's L_i); a: angular position of each wheel [rad].
    """

    r: float = 0.1
    L: tuple[float, float, float] = (0.5, 0.5, 0.5)
    a: tuple[float, float, float] = (0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0)
    R: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        require_positive("r [m]", self.r)
        object.__setattr__(self, "L", _triple("L [m]", self.L))
        object.__setattr__(self, "a", _triple("a [rad]", self.a))
        for i, li in enumerate(self.L):
            require_nonnegative(f"L[{i + 1}] [m]", li)
        a = np.array(self.a)
        R = np.column_stack([-np.sin(a), np.cos(a), np.array(self.L)]) / self.r
        if abs(np.linalg.det(R)) * self.r**3 < 1e-9:
            raise SingularGeometryError(
                f"omni geometry a={self.a}, L={self.L} makes [R] singular: the wheels' rolling "
                "directions and lever arms cannot produce every platform velocity; use three "
                "wheels with distinct rolling directions and non-zero lever arms"
            )
        R.setflags(write=False)
        object.__setattr__(self, "R", R)

    @property
    def rolling_dirs(self) -> np.ndarray:
        """(3, 2) unit rolling directions of the wheels in the body frame."""
        a = np.array(self.a)
        return np.column_stack([-np.sin(a), np.cos(a)])

    @property
    def wheel_positions(self) -> np.ndarray:
        """(3, 2) contact points in the body frame [m]."""
        a = np.array(self.a)
        return np.array(self.L)[:, None] * np.column_stack([np.cos(a), np.sin(a)])

    @property
    def S(self) -> np.ndarray:
        """Sliding map ``sigma = [S] nu`` (rows ``(cos a_i, sin a_i, 0)``); always singular."""
        a = np.array(self.a)
        return np.column_stack([np.cos(a), np.sin(a), np.zeros(3)])

    def inverse_kinematics(self, nu: ArrayLike) -> np.ndarray:
        """Wheel spin rates ``theta_dot = [R] nu`` [rad/s] for body velocity ``nu``."""
        return self.R @ np.asarray(nu, dtype=float)

    def forward_kinematics(self, theta_dot: ArrayLike) -> np.ndarray:
        """Body velocity ``nu = [R]^-1 theta_dot`` under ideal rolling."""
        return np.linalg.solve(self.R, np.asarray(theta_dot, dtype=float))

    def rolling_speeds(self, nu: ArrayLike) -> np.ndarray:
        """Wheel-centre speed along each rolling direction, ``r [R] nu`` [m/s]."""
        return self.r * (self.R @ np.asarray(nu, dtype=float))

    def sliding_speeds(self, nu: ArrayLike) -> np.ndarray:
        """Sliding (barrel) speeds ``sigma_i`` [m/s] along each wheel's axis."""
        return self.S @ np.asarray(nu, dtype=float)

    def contact_points_world(self, x: float, y: float, psi: float) -> np.ndarray:
        """(3, 2) wheel contact points in {0} [m]."""
        return np.array([x, y]) + self.wheel_positions @ rot2(psi).T


@dataclass(frozen=True)
class PlatformInertia:
    """Mass properties: M_p [kg] > 0 (whole robot), I_p [kg m2] > 0 about the
    vertical axis through the CoM, I_w [kg m2] > 0 spin inertia of each wheel."""

    M_p: float = 50.0
    I_p: float = 5.0
    I_w: tuple[float, float, float] = (2.0, 2.0, 2.0)

    def __post_init__(self) -> None:
        require_positive("M_p [kg]", self.M_p)
        require_positive("I_p [kg.m2]", self.I_p)
        object.__setattr__(self, "I_w", _triple("I_w [kg.m2]", self.I_w))
        for i, v in enumerate(self.I_w):
            require_positive(f"I_w[{i + 1}] [kg.m2]", v)

    @property
    def M(self) -> np.ndarray:
        return np.diag([self.M_p, self.M_p, self.I_p])

    @property
    def Q(self) -> np.ndarray:
        """Coriolis matrix per unit psi_dot: ``psi_dot [Q] nu`` is the body-frame term."""
        return np.array([[0.0, -self.M_p, 0.0], [self.M_p, 0.0, 0.0], [0.0, 0.0, 0.0]])


@dataclass(frozen=True)
class OmniRobot:
    """Geometry + mass properties + CoM height h_com [m] >= 0 (for load transfer)."""

    geometry: OmniGeometry = field(default_factory=OmniGeometry)
    inertia: PlatformInertia = field(default_factory=PlatformInertia)
    h_com: float = 0.2

    def __post_init__(self) -> None:
        require_nonnegative("h_com [m]", self.h_com)

    @property
    def M_star(self) -> np.ndarray:
        """Ideal-rolling mass matrix ``[M*] = [M] + [R]^T [I] [R]``."""
        R = self.geometry.R
        return self.inertia.M + R.T @ np.diag(self.inertia.I_w) @ R


# --------------------------------------------------------------------------- frames


def body_to_world_velocity(psi: float, nu: ArrayLike) -> np.ndarray:
    """(vx, vy, psi_dot) in {0} from body velocity ``nu``."""
    nu = np.asarray(nu, dtype=float)
    out = np.empty(3)
    out[:2] = rot2(psi) @ nu[:2]
    out[2] = nu[2]
    return out


def world_to_body_velocity(psi: float, v: ArrayLike) -> np.ndarray:
    """Body velocity ``nu`` from (vx, vy, psi_dot) in {0}."""
    v = np.asarray(v, dtype=float)
    out = np.empty(3)
    out[:2] = rot2(psi).T @ v[:2]
    out[2] = v[2]
    return out


def body_to_world_acceleration(psi: float, nu: ArrayLike, nu_dot: ArrayLike) -> np.ndarray:
    """(ax, ay, psi_ddot) in {0}: ``d/dt(Rot nu) = Rot (nu_dot + psi_dot J nu)``."""
    nu = np.asarray(nu, dtype=float)
    nu_dot = np.asarray(nu_dot, dtype=float)
    wz = nu[2]
    acc_b = nu_dot[:2] + wz * np.array([-nu[1], nu[0]])
    out = np.empty(3)
    out[:2] = rot2(psi) @ acc_b
    out[2] = nu_dot[2]
    return out


def world_to_body_acceleration(psi: float, nu: ArrayLike, acc_world: ArrayLike) -> np.ndarray:
    """Body ``nu_dot`` giving the {0} acceleration ``acc_world`` (inverse of the above)."""
    nu = np.asarray(nu, dtype=float)
    acc_world = np.asarray(acc_world, dtype=float)
    wz = nu[2]
    out = np.empty(3)
    out[:2] = rot2(psi).T @ acc_world[:2] - wz * np.array([-nu[1], nu[0]])
    out[2] = acc_world[2]
    return out


# --------------------------------------------------------------------------- dynamics


def generalized_external_force(
    robot: OmniRobot, psi: float, g_plane: ArrayLike, F_dist: ArrayLike, M_dist: float
) -> np.ndarray:
    """Body-frame generalized force of in-plane gravity and disturbance (both given in {0})."""
    Rt = rot2(psi).T
    f = robot.inertia.M_p * (Rt @ np.asarray(g_plane, dtype=float)) + Rt @ np.asarray(
        F_dist, dtype=float
    )
    return np.array([f[0], f[1], float(M_dist)])


def slip_dynamics(
    robot: OmniRobot,
    psi: float,
    nu: ArrayLike,
    tau: ArrayLike,
    F_t: ArrayLike,
    g_plane: ArrayLike = (0.0, 0.0),
    F_dist: ArrayLike = (0.0, 0.0),
    M_dist: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Right-hand side of the lecture's six ODEs: ``(nu_dot, theta_ddot)``.

    ``tau`` wheel torques [N m], ``F_t`` tractive forces [N] along each rolling
    direction, ``g_plane`` in-plane gravity in {0} [m/s2], ``F_dist`` [N] in {0},
    ``M_dist`` [N m] about z.
    """
    g, m = robot.geometry, robot.inertia
    nu = np.asarray(nu, dtype=float)
    F_t = np.asarray(F_t, dtype=float)
    rhs = g.r * (g.R.T @ F_t) - nu[2] * (m.Q @ nu)
    rhs += generalized_external_force(robot, psi, g_plane, F_dist, M_dist)
    nu_dot = rhs / np.array([m.M_p, m.M_p, m.I_p])
    theta_ddot = (np.asarray(tau, dtype=float) - g.r * F_t) / np.array(m.I_w)
    return nu_dot, theta_ddot


def ideal_rolling_dynamics(
    robot: OmniRobot,
    psi: float,
    nu: ArrayLike,
    tau: ArrayLike,
    g_plane: ArrayLike = (0.0, 0.0),
    F_dist: ArrayLike = (0.0, 0.0),
    M_dist: float = 0.0,
) -> np.ndarray:
    """``nu_dot`` of the ideal-rolling model ``[M*] nu_dot + psi_dot [Q] nu = [R]^T tau + ext``."""
    nu = np.asarray(nu, dtype=float)
    rhs = robot.geometry.R.T @ np.asarray(tau, dtype=float) - nu[2] * (robot.inertia.Q @ nu)
    rhs += generalized_external_force(robot, psi, g_plane, F_dist, M_dist)
    return np.linalg.solve(robot.M_star, rhs)


def ideal_rolling_forces(robot: OmniRobot, tau: ArrayLike, theta_ddot: ArrayLike) -> np.ndarray:
    """Tractive forces the ground must supply under ideal rolling: ``(tau - I theta_ddot)/r``."""
    return (np.asarray(tau, dtype=float) - np.array(robot.inertia.I_w) * theta_ddot) / (
        robot.geometry.r
    )


# --------------------------------------------------------------------------- loads


@dataclass(frozen=True)
class PlaneGravity:
    """Gravity on an inclined plane, split in the plane frame {0}.

    slope [rad] in [0, pi/2): inclination; slope_dir [rad]: direction in {0} of
    steepest *descent*; g [m/s2] > 0.
    """

    slope: float = 0.0
    slope_dir: float = 0.0
    g: float = G_EARTH

    def __post_init__(self) -> None:
        require_nonnegative("slope [rad]", self.slope)
        if self.slope >= math.pi / 2:
            raise ParameterError("slope [rad]", self.slope, "in [0, pi/2)")
        require_finite("slope_dir [rad]", self.slope_dir)
        require_positive("g [m/s2]", self.g)

    @property
    def in_plane(self) -> np.ndarray:
        """(g_x, g_y) in {0} [m/s2]: points down the slope."""
        s = self.g * math.sin(self.slope)
        return np.array([s * math.cos(self.slope_dir), s * math.sin(self.slope_dir)])

    @property
    def normal(self) -> float:
        """g_n [m/s2]: gravity component into the plane (gravity = (g_x, g_y, -g_n))."""
        return self.g * math.cos(self.slope)

    @property
    def vector(self) -> np.ndarray:
        gx, gy = self.in_plane
        return np.array([gx, gy, -self.normal])


def load_transfer_matrix(contacts_rel: ArrayLike) -> np.ndarray:
    """3x3 matrix ``A`` of ``A N = b`` for three contact points relative to the CoM."""
    d = np.asarray(contacts_rel, dtype=float)
    A = np.vstack([np.ones(3), d[:, 0], d[:, 1]])
    if abs(np.linalg.det(A)) < 1e-12:
        raise SingularGeometryError(
            "the three contact points are collinear: normal loads are undetermined"
        )
    return A


def normal_loads(
    contacts_rel: ArrayLike,
    mass: float,
    h_com: float,
    accel: ArrayLike,
    gravity: PlaneGravity,
) -> np.ndarray:
    """Normal loads N_i [N] of three wheels with load transfer (module docstring).

    ``contacts_rel`` (3, 2) contact points minus the CoM, in {0} [m];
    ``accel`` (a_x, a_y) CoM acceleration in {0} [m/s2].
    """
    A = load_transfer_matrix(contacts_rel)
    a = np.asarray(accel, dtype=float)[:2]
    g_in = gravity.in_plane
    b = np.array(
        [mass * gravity.normal, -h_com * mass * (a[0] - g_in[0]), -h_com * mass * (a[1] - g_in[1])]
    )
    return np.linalg.solve(A, b)


def load_sensitivity(contacts_rel: ArrayLike, mass: float, h_com: float) -> np.ndarray:
    """(3, 2) ``dN/da`` of :func:`normal_loads` (constant for given geometry)."""
    A = load_transfer_matrix(contacts_rel)
    B = np.zeros((3, 2))
    B[1, 0] = -h_com * mass
    B[2, 1] = -h_com * mass
    return np.linalg.solve(A, B)


def net_force_moment_planar(
    mass: float,
    I_p: float,
    gravity: PlaneGravity | ArrayLike,
    accel: ArrayLike,
    psi_ddot: float,
    F_dist: ArrayLike = (0.0, 0.0),
    M_dist: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """``f_r, n_r`` at the CoM for the stability measure (support reactions excluded).

    ``f_r = m g + F_dist - m a`` and ``n_r = M_dist - I_p psi_ddot`` (about z; the
    planar motion has no gyroscopic moment), both in {0}. ``gravity`` is a
    :class:`PlaneGravity` or the gravity vector (g_x, g_y, -g_n) in {0} [m/s2].
    """
    g_vec = gravity.vector if isinstance(gravity, PlaneGravity) else np.asarray(gravity, float)
    a = np.asarray(accel, dtype=float)
    Fd = np.asarray(F_dist, dtype=float)
    f = mass * g_vec + np.array([Fd[0], Fd[1], 0.0]) - mass * np.array([a[0], a[1], 0.0])
    n = np.array([0.0, 0.0, float(M_dist) - I_p * float(psi_ddot)])
    return f, n


# --------------------------------------------------------------------------- scalar fast paths
class ScalarSlipDynamics:
    """:func:`slip_dynamics` and the frame maps in scalar ``math`` for one robot.

    The per-step path of the OmniPlatform FMU: the coefficients are computed
    once from ``robot``; every call works on Python floats (no numpy array is
    built per call). Equal to the vector forms to rounding
    (``tests/test_fast_paths.py``).
    """

    def __init__(self, robot: OmniRobot) -> None:
        g, m = robot.geometry, robot.inertia
        R = g.R
        self.r = g.r
        #: rows of [R] (theta_dot = [R] nu) and r [R] (rolling speeds)
        self.R = tuple(tuple(float(v) for v in row) for row in R)
        #: r [R]^T: generalized force of the three tractive forces
        self.rRT = tuple(tuple(float(g.r * R[j, i]) for j in range(3)) for i in range(3))
        a = g.a
        self.cos_a = tuple(math.cos(v) for v in a)
        self.sin_a = tuple(math.sin(v) for v in a)
        self.M_p, self.I_p = m.M_p, m.I_p
        self.I_w = tuple(m.I_w)
        #: (r R_i) M^-1 (r R_i)^T: a unit force along wheel i's rolling direction, seen there
        self._g = tuple(float((g.r * R[i, 0]) ** 2 / m.M_p + (g.r * R[i, 1]) ** 2 / m.M_p
                              + (g.r * R[i, 2]) ** 2 / m.I_p) for i in range(3))

    def rhs(self, psi: float, nu: tuple, tau: tuple, F: tuple, g_plane: tuple,
            F_dist: tuple, M_dist: float) -> tuple[tuple, tuple]:
        """``(nu_dot, theta_ddot)`` as tuples (see :func:`slip_dynamics`)."""
        u, w, wz = nu
        F1, F2, F3 = F
        c, s = math.cos(psi), math.sin(psi)
        Mp = self.M_p
        # body-frame external force: Rot(psi)^T (M_p g + F_dist)
        ex = Mp * g_plane[0] + F_dist[0]
        ey = Mp * g_plane[1] + F_dist[1]
        a0, a1, a2 = self.rRT
        f0 = a0[0] * F1 + a0[1] * F2 + a0[2] * F3 + wz * Mp * w + (c * ex + s * ey)
        f1 = a1[0] * F1 + a1[1] * F2 + a1[2] * F3 - wz * Mp * u + (-s * ex + c * ey)
        f2 = a2[0] * F1 + a2[1] * F2 + a2[2] * F3 + M_dist
        r, Iw = self.r, self.I_w
        return ((f0 / Mp, f1 / Mp, f2 / self.I_p),
                ((tau[0] - r * F1) / Iw[0], (tau[1] - r * F2) / Iw[1], (tau[2] - r * F3) / Iw[2]))

    def state_rate(self, X, tau: tuple, F: tuple, g_plane: tuple, F_dist: tuple,
                   M_dist: float) -> list:
        """d/dt of the platform state ``(x, y, psi, nu, theta_dot)`` (9 values)."""
        _, _, psi, u, w, wz = X[0], X[1], X[2], X[3], X[4], X[5]
        nu_dot, th = self.rhs(psi, (u, w, wz), tau, F, g_plane, F_dist, M_dist)
        c, s = math.cos(psi), math.sin(psi)
        return [c * u - s * w, s * u + c * w, wz, *nu_dot, *th]

    def linearised_forces(self, X0, F0: tuple, dF_domega: tuple, dF_dv: tuple):
        """``F(X) = F0 + dF/domega (omega - omega0) + dF/dv (v_roll - v_roll0)`` about ``X0``.

        The tractive forces to first order in the platform state over one
        communication step (interface Jacobian coupling): the stiff
        slip-traction feedback is then integrated inside the platform's RK4
        instead of being held (zero-order hold) over the step.
        """
        w0 = (X0[6], X0[7], X0[8])
        v0 = self.rolling_speeds((X0[3], X0[4], X0[5]))

        def force(X) -> tuple[float, float, float]:
            v = self.rolling_speeds((X[3], X[4], X[5]))
            return tuple(F0[i] + dF_domega[i] * (X[6 + i] - w0[i]) + dF_dv[i] * (v[i] - v0[i])
                         for i in range(3))

        return force

    def stable_substeps(self, h: float, dF_domega: tuple, dF_dv: tuple, n_min: int = 1,
                        limit: float = 2.0) -> int:
        """RK4 sub-steps over ``h`` for the linearised traction (``rk4_linearised``) to be stable.

        Wheel ``i`` alone adds a rank-one term to the velocity dynamics whose
        eigenvalue is ``dF_dv_i g_i - dF_domega_i r / I_w_i`` with
        ``g_i = (r R_i) M^-1 (r R_i)^T``; the sum of their magnitudes bounds the
        fastest rate (exact where the slip law is a damper on ``r omega - v``,
        and 1.44x the true 4055 1/s of the lecture's robot at standstill).
        Returns ``max(n_min, ceil(h * bound / limit))``; ``limit`` 2.0 leaves a
        margin to RK4's real-axis bound 2.785.
        """
        r = self.r
        bound = sum(abs(dF_dv[i] * self._g[i] - dF_domega[i] * r / self.I_w[i])
                    for i in range(3))
        return max(n_min, math.ceil(h * bound / limit))

    def linearised_state_rate(self, X0, tau: tuple, F0: tuple, dF_domega: tuple, dF_dv: tuple,
                              g_plane: tuple, F_dist: tuple, M_dist: float):
        """``rate(X)``: :meth:`state_rate` with :meth:`linearised_forces` about ``X0``, fused.

        The same arithmetic up to the order of the sums (constants folded once
        per step), for the RK4 sub-steps of one communication step.
        """
        r, R = self.r, self.R
        v0 = self.rolling_speeds((X0[3], X0[4], X0[5]))
        # F_i = c_i + jw_i omega_i + (jv_i r R_i) . nu
        c = [F0[i] - dF_domega[i] * X0[6 + i] - dF_dv[i] * v0[i] for i in range(3)]
        k = [[dF_dv[i] * r * R[i][j] for j in range(3)] for i in range(3)]
        jw1, jw2, jw3 = dF_domega
        c1, c2, c3 = c
        (k11, k12, k13), (k21, k22, k23), (k31, k32, k33) = k
        (a00, a01, a02), (a10, a11, a12), (a20, a21, a22) = self.rRT
        Mp, Ip = self.M_p, self.I_p
        Iw1, Iw2, Iw3 = self.I_w
        t1, t2, t3 = tau
        ex = Mp * g_plane[0] + F_dist[0]
        ey = Mp * g_plane[1] + F_dist[1]
        cos, sin = math.cos, math.sin

        def rate(X) -> list:
            psi, u, w, wz = X[2], X[3], X[4], X[5]
            F1 = c1 + jw1 * X[6] + k11 * u + k12 * w + k13 * wz
            F2 = c2 + jw2 * X[7] + k21 * u + k22 * w + k23 * wz
            F3 = c3 + jw3 * X[8] + k31 * u + k32 * w + k33 * wz
            cp, sp = cos(psi), sin(psi)
            f0 = a00 * F1 + a01 * F2 + a02 * F3 + wz * Mp * w + (cp * ex + sp * ey)
            f1 = a10 * F1 + a11 * F2 + a12 * F3 - wz * Mp * u + (-sp * ex + cp * ey)
            f2 = a20 * F1 + a21 * F2 + a22 * F3 + M_dist
            return [cp * u - sp * w, sp * u + cp * w, wz, f0 / Mp, f1 / Mp, f2 / Ip,
                    (t1 - r * F1) / Iw1, (t2 - r * F2) / Iw2, (t3 - r * F3) / Iw3]

        return rate

    def rk4_linearised(self, X0, h: float, n: int, tau: tuple, F0: tuple, dF_domega: tuple,
                       dF_dv: tuple, g_plane: tuple, F_dist: tuple, M_dist: float) -> list:
        """:func:`rk4_scalar` of :meth:`linearised_state_rate` with the stages unrolled.

        The per-step path of the OmniPlatform FMU (16 sub-steps per 10 ms step):
        the same RK4 arithmetic on nine local floats instead of lists.
        """
        rate = self.linearised_state_rate(X0, tau, F0, dF_domega, dF_dv, g_plane, F_dist, M_dist)
        x, y, p, u, w, z, o1, o2, o3 = X0
        dt = h / n
        hd, w6 = 0.5 * dt, dt / 6.0
        for _ in range(n):
            a = rate((x, y, p, u, w, z, o1, o2, o3))
            b = rate((x + hd * a[0], y + hd * a[1], p + hd * a[2], u + hd * a[3], w + hd * a[4],
                      z + hd * a[5], o1 + hd * a[6], o2 + hd * a[7], o3 + hd * a[8]))
            c = rate((x + hd * b[0], y + hd * b[1], p + hd * b[2], u + hd * b[3], w + hd * b[4],
                      z + hd * b[5], o1 + hd * b[6], o2 + hd * b[7], o3 + hd * b[8]))
            d = rate((x + dt * c[0], y + dt * c[1], p + dt * c[2], u + dt * c[3], w + dt * c[4],
                      z + dt * c[5], o1 + dt * c[6], o2 + dt * c[7], o3 + dt * c[8]))
            x += w6 * (a[0] + 2.0 * b[0] + 2.0 * c[0] + d[0])
            y += w6 * (a[1] + 2.0 * b[1] + 2.0 * c[1] + d[1])
            p += w6 * (a[2] + 2.0 * b[2] + 2.0 * c[2] + d[2])
            u += w6 * (a[3] + 2.0 * b[3] + 2.0 * c[3] + d[3])
            w += w6 * (a[4] + 2.0 * b[4] + 2.0 * c[4] + d[4])
            z += w6 * (a[5] + 2.0 * b[5] + 2.0 * c[5] + d[5])
            o1 += w6 * (a[6] + 2.0 * b[6] + 2.0 * c[6] + d[6])
            o2 += w6 * (a[7] + 2.0 * b[7] + 2.0 * c[7] + d[7])
            o3 += w6 * (a[8] + 2.0 * b[8] + 2.0 * c[8] + d[8])
        out = [x, y, p, u, w, z, o1, o2, o3]
        if not all(math.isfinite(v) for v in out):
            from wmr_models.errors import SimulationError

            raise SimulationError(f"RK4 produced a non-finite state after h = {h!r}", partial=out)
        return out

    @staticmethod
    def world_velocity(psi: float, nu: tuple) -> tuple[float, float, float]:
        """:func:`body_to_world_velocity` in scalars."""
        c, s = math.cos(psi), math.sin(psi)
        return (c * nu[0] - s * nu[1], s * nu[0] + c * nu[1], nu[2])

    @staticmethod
    def world_acceleration(psi: float, nu: tuple, nu_dot: tuple) -> tuple[float, float, float]:
        """:func:`body_to_world_acceleration` in scalars."""
        c, s = math.cos(psi), math.sin(psi)
        bx = nu_dot[0] - nu[2] * nu[1]
        by = nu_dot[1] + nu[2] * nu[0]
        return (c * bx - s * by, s * bx + c * by, nu_dot[2])

    def net_force_moment(self, acc: tuple, g_plane: tuple, g_normal: float, F_dist: tuple,
                         M_dist: float) -> tuple[tuple, tuple]:
        """:func:`net_force_moment_planar` in scalars: ``(f_r, n_r)`` in {0}."""
        Mp = self.M_p
        f = (Mp * g_plane[0] + F_dist[0] - Mp * acc[0], Mp * g_plane[1] + F_dist[1] - Mp * acc[1],
             Mp * -g_normal)
        return f, (0.0, 0.0, M_dist - self.I_p * acc[2])

    def rolling_speeds(self, nu: tuple) -> tuple[float, float, float]:
        """:meth:`OmniGeometry.rolling_speeds` in scalars."""
        r, R = self.r, self.R
        return tuple(r * (row[0] * nu[0] + row[1] * nu[1] + row[2] * nu[2]) for row in R)

    def sliding_speeds(self, nu: tuple) -> tuple[float, float, float]:
        """:meth:`OmniGeometry.sliding_speeds` in scalars."""
        return tuple(ci * nu[0] + si * nu[1] for ci, si in zip(self.cos_a, self.sin_a,
                                                                  strict=True))


class ScalarLoadTransfer:
    """:func:`normal_loads` and contact points for fixed geometry, in scalar ``math``.

    The load-transfer equations hold in any in-plane frame; written in the
    body frame their matrix is constant, so it is inverted once here (the
    vector form solves it in {0} at every call). ``geometry`` gives the contact
    points; ``mass`` [kg] > 0; ``h_com`` [m]; ``gravity`` a :class:`PlaneGravity`.
    Raises :class:`SingularGeometryError` for collinear contacts.
    """

    def __init__(self, geometry: OmniGeometry, mass: float, h_com: float,
                 gravity: PlaneGravity) -> None:
        p = geometry.wheel_positions
        self.p = tuple((float(px), float(py)) for px, py in p)
        Ainv = np.linalg.inv(load_transfer_matrix(p))
        self.Ainv = tuple(tuple(float(v) for v in row) for row in Ainv)
        self.mass, self.h_com = mass, h_com
        self.gx, self.gy = (float(v) for v in gravity.in_plane)
        self.b0 = mass * gravity.normal

    def contacts(self, x: float, y: float, psi: float) -> tuple[tuple[float, float], ...]:
        """The three contact points in {0} (:meth:`OmniGeometry.contact_points_world`)."""
        c, s = math.cos(psi), math.sin(psi)
        return tuple((x + c * px - s * py, y + s * px + c * py) for px, py in self.p)

    def loads(self, psi: float, ax: float, ay: float) -> tuple[float, float, float]:
        """Normal loads N_i [N] for CoM acceleration ``(ax, ay)`` in {0}."""
        k = -self.h_com * self.mass
        bx, by = k * (ax - self.gx), k * (ay - self.gy)
        c, s = math.cos(psi), math.sin(psi)
        b0, b1, b2 = self.b0, c * bx + s * by, -s * bx + c * by
        return tuple(row[0] * b0 + row[1] * b1 + row[2] * b2 for row in self.Ainv)


def rk4_scalar(rate, x0: list, h: float, n: int = 1) -> list:
    """:func:`wmr_models.integrate.rk4_steps` on a list of floats, ``rate(x) -> list``.

    Autonomous right-hand side (inputs held over the step); the same ``n``
    classical RK4 sub-steps. Raises :class:`wmr_models.errors.SimulationError`
    if the state becomes non-finite.
    """
    from wmr_models.errors import SimulationError

    if n < 1:
        raise ValueError(f"n = {n}: the number of RK4 sub-steps must be >= 1")
    x = list(x0)
    dt = h / n
    hd = 0.5 * dt
    w = dt / 6.0
    for _ in range(n):
        k1 = rate(x)
        k2 = rate([a + hd * b for a, b in zip(x, k1, strict=True)])
        k3 = rate([a + hd * b for a, b in zip(x, k2, strict=True)])
        k4 = rate([a + dt * b for a, b in zip(x, k3, strict=True)])
        x = [a + w * (b1 + 2.0 * b2 + 2.0 * b3 + b4)
             for a, b1, b2, b3, b4 in zip(x, k1, k2, k3, k4, strict=True)]
    if not all(math.isfinite(v) for v in x):
        raise SimulationError(f"RK4 produced a non-finite state after h = {h!r}", partial=x)
    return x
