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

from wmr_models.constants import G_EARTH
from wmr_models.errors import (
    ParameterError,
    SingularGeometryError,
    require_finite,
    require_nonnegative,
    require_positive,
)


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


#: the lecture's robot: the library's one record of its geometry, inertia and CoM height
#: (what the FMUs' defaults, the systems and the cases start from)
LECTURE_ROBOT = OmniRobot()


# --------------------------------------------------------------------------- frames


def body_to_world_velocity(psi: float, nu: ArrayLike) -> np.ndarray:
    """(vx, vy, psi_dot) in {0} from body velocity ``nu``."""
    nu = np.asarray(nu, dtype=float)
    return np.append(rot2(psi) @ nu[:2], nu[2])


def world_to_body_velocity(psi: float, v: ArrayLike) -> np.ndarray:
    """Body velocity ``nu`` from (vx, vy, psi_dot) in {0}."""
    v = np.asarray(v, dtype=float)
    return np.append(rot2(psi).T @ v[:2], v[2])


def _transport(nu: np.ndarray) -> np.ndarray:
    """psi_dot J nu: the in-plane rate of the body frame's rotation acting on ``nu``."""
    return nu[2] * np.array([-nu[1], nu[0]])


def body_to_world_acceleration(psi: float, nu: ArrayLike, nu_dot: ArrayLike) -> np.ndarray:
    """(ax, ay, psi_ddot) in {0}: ``d/dt(Rot nu) = Rot (nu_dot + psi_dot J nu)``."""
    nu, nu_dot = np.asarray(nu, dtype=float), np.asarray(nu_dot, dtype=float)
    return np.append(rot2(psi) @ (nu_dot[:2] + _transport(nu)), nu_dot[2])


def world_to_body_acceleration(psi: float, nu: ArrayLike, acc_world: ArrayLike) -> np.ndarray:
    """Body ``nu_dot`` giving the {0} acceleration ``acc_world`` (inverse of the above)."""
    nu, acc_world = np.asarray(nu, dtype=float), np.asarray(acc_world, dtype=float)
    return np.append(rot2(psi).T @ acc_world[:2] - _transport(nu), acc_world[2])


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
