"""Three-wheeled robot with torus wheels on uneven terrain: geometry and kinematics (lecture 3).

The robot of Chakraborty & Ghosal (2004/2005) as the lecture describes it: a
rigid triangular platform on three torus wheels (r1 = 0.05 m, r2 = 0.25 m).
Rear wheels 1 (right) and 2 (left): actuated rotation theta_i and passive
lateral tilt delta_i; front wheel 3: actuated steering phi_3 and free rolling
theta_3. Rear axle 1 m, front wheel centre 1 m ahead of the axle middle,
platform centre at the centroid of the three wheel centres C1, C2, C3.

Coordinates (27, the lecture's count)
-------------------------------------
``x = (x_c, y_c, z_c, gamma, beta, alpha, theta_1, theta_2, theta_3,
delta_1, delta_2, phi_3, q_1, q_2, q_3)`` with q_i = (u_wi, v_wi, u_gi, v_gi,
psi_i) the Montana contact coordinates of wheel i (:mod:`wmr_models.contact`,
surface 1 = the wheel's :class:`~wmr_models.surfaces.Torus`, surface 2 = the
ground). (gamma, beta, alpha) are ZYX Euler angles of the platform,
R_p = Rz(gamma) Ry(beta) Rx(alpha). The first 12 are the "body" coordinates;
their rates s = x'[0:12] are the body rates.

Frame chain of each wheel (modelling choices the notes leave open)
-----------------------------------------------------------------
* Platform frame {p}: origin at the centroid, x_p forward (towards the front
  wheel), y_p left, z_p up. Wheel centres in {p}: C1 = (-1/3, -1/2, 0),
  C2 = (-1/3, +1/2, 0), C3 = (2/3, 0, 0) m (wheel 1 on the right, as the
  lecture's initial contact points u_g1 = 4.089 > u_g2 = 3.1 with the robot
  heading +y imply).
* The tilt and steering axes pass through the wheel centres, so the centres
  are platform points and the lecture's holonomic constraints
  |C_i - C_j| = l_ij hold for a rigid platform (no link offsets; the "links"
  and actuator bodies of the lecture's energy are not modelled).
* Wheel frame {w} (the torus' own frame, axle = x_w): upright and unsteered,
  x_w = -y_p, y_w = x_p, z_w = z_p, i.e. R0 = Rz(-pi/2). Then with the robot
  heading +y of {0} the contact is at (u_w, v_w, psi) = (pi/2, 3 pi/2, +-pi),
  the lecture's initial values, and theta_i' < 0 drives the robot forward
  (theta' = -1 rad/s gives 0.3 m/s), as the lecture's inputs imply.
* Rear wheel i: R_wi = R_p Rx(delta_i) R0 Rx(theta_i): tilt about the
  platform's forward axis x_p through C_i, then spin about the tilted axle.
  Front wheel: R_w3 = R_p Rz(phi_3) R0 Rx(theta_3): steering about z_p
  through C3, then free spin.

Constraints
-----------
* Holonomic (18): for each wheel the pose from the chain (platform + joints)
  equals the pose from its contact coordinates,
  ``relative_pose(torus, ground, q_i)`` (3 position + 3 orientation
  equations). They imply the lecture's three distance constraints, which
  :func:`distance_residuals` evaluates from the contact coordinates alone.
* No slip (9): the velocity of each wheel's material point at its contact
  P_i is zero, v_Ci + omega_wi x (P_i - C_i) = 0 (v_x = v_y = 0 and the
  contact condition v_z = 0). Linear in s: A(x) s = 0, A is 9 x 12.

Kinematics (index reduction)
----------------------------
The holonomic constraints are used differentiated: at each instant the no-slip
system A s = 0 is solved for the 9 unknown body rates (direct: given
theta_1', theta_2', phi_3'; inverse: given x_c', y_c', gamma'), and the
contact-coordinate rates follow from Montana's pure-rolling equations with
each wheel's angular velocity (:func:`wmr_models.contact.rolling_rates`).
That is an ODE in all 27 coordinates; it is integrated with ``solve_ivp``
(DOP853, rtol 1e-10 by default). Optionally (``project=True``) the state is
projected back onto the holonomic constraints at every output time
(minimum-norm Gauss-Newton on the 18 residuals, keeping the three driven
coordinates fixed); without it the drift is the integrator's error only
(typically < 1e-9 m over 20 s, measured in the tests).

Slip check (independent of the solve): the chain pose of each wheel is
differentiated numerically along x' (4th-order central difference,
:func:`wmr_models.contact.pose_rate`) and the velocity of its material point
at the contact point f_g(u_gi, v_gi) is reported.

Inverse kinematics (given x_c', y_c', gamma'): the steering axis passes
through the front wheel's centre, so the 3 x 3 map from the actuator rates to
the planar twist is nearly singular in phi_3' and its exact inverse is
unstable where the steering's zero dynamics is (its time constant changes sign
along a path); the requested twist fixes the steering *angle*. We use a
zero-slip, index-reduced formulation with a Baumgarte law on the twist error
and a feed-forward of the steering's direct effect (:func:`inverse_state_rate`);
from a consistent start the twist is then tracked to about 4e-7 (m/s, rad/s)
(the plain Baumgarte law on the steering consistency alone: 1.4e-4) while the
no-slip and holonomic constraints hold exactly.

Initial conditions (:func:`consistent_state`): x_c, y_c, gamma (and the joint
angles, default 0) are chosen; z_c, beta, alpha and the 15 contact coordinates
follow from the 18 holonomic equations (``scipy.optimize.least_squares``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp
from scipy.optimize import least_squares

from wmr_models.contact import (
    contact_frame_rotation,
    pose_rate,
    rolling_rates,
    twist_from_pose_rate,
)
from wmr_models.errors import (
    ParameterError,
    SimulationError,
    SingularGeometryError,
    require_positive,
)
from wmr_models.surfaces import GraphSurface, Surface
from wmr_models.torus_wheel import TorusWheel

__all__ = [
    "ACTUATED",
    "IX",
    "N_STATE",
    "PLANAR",
    "KinematicsRun",
    "WMR3Geometry",
    "WheelGeometry",
    "body_rates",
    "chain_wheel_pose",
    "InverseRates",
    "consistent_inverse_state",
    "consistent_state",
    "inverse_state_rate",
    "contact_points",
    "distance_residuals",
    "holonomic_residuals",
    "platform_rotation",
    "project_state",
    "simulate_direct_kinematics",
    "simulate_inverse_kinematics",
    "slip_velocities",
    "state_rate",
    "wheel_contact_geometry",
]

Vec = NDArray[np.float64]

#: Number of generalized coordinates (the lecture's 27).
N_STATE = 27


class _Index:
    """Indices into the 27-coordinate state (see module docstring)."""

    pos = slice(0, 3)
    euler = slice(3, 6)  # gamma, beta, alpha
    theta = slice(6, 9)
    delta = slice(9, 11)
    phi3 = 11
    body = slice(0, 12)

    @staticmethod
    def q(i: int) -> slice:
        """Contact coordinates (u_w, v_w, u_g, v_g, psi) of wheel i (0-based)."""
        return slice(12 + 5 * i, 17 + 5 * i)


IX = _Index()
#: Body-rate indices of the actuated joints (theta_1, theta_2, phi_3).
ACTUATED = (6, 7, 11)
#: Body-rate indices of the inverse-kinematics inputs (x_c', y_c', gamma').
PLANAR = (0, 1, 3)
#: Rates larger than this times the inputs flag a near-singular no-slip system.
_RATE_LIMIT = 1e6
_R0 = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # Rz(-pi/2)


@dataclass(frozen=True)
class WMR3Geometry:
    """Geometry of the three-wheeled robot (lecture 3), lengths in m.

    axle_length: rear axle (distance C1 C2), front_offset: distance from the
    middle of the rear axle to the front wheel centre C3; wheel: the torus
    wheel (r1, r2, mass) used for all three wheels.
    """

    axle_length: float = 1.0
    front_offset: float = 1.0
    wheel: TorusWheel = field(default_factory=TorusWheel)

    def __post_init__(self) -> None:
        a = require_positive("WMR3Geometry.axle_length [m]", self.axle_length)
        f = require_positive("WMR3Geometry.front_offset [m]", self.front_offset)
        if not isinstance(self.wheel, TorusWheel):
            raise ParameterError("WMR3Geometry.wheel", self.wheel, "a TorusWheel")
        r = self.wheel.r1 + self.wheel.r2
        if a <= 2 * r:
            raise ParameterError(
                "WMR3Geometry.axle_length [m]",
                a,
                f"> 2 (r1 + r2) = {2 * r:g}",
                "the rear wheels would intersect",
            )
        if f <= 2 * r:
            raise ParameterError(
                "WMR3Geometry.front_offset [m]",
                f,
                f"> 2 (r1 + r2) = {2 * r:g}",
                "the front wheel would hit the rear axle",
            )
        object.__setattr__(self, "axle_length", a)
        object.__setattr__(self, "front_offset", f)

    @property
    def attachments(self) -> Vec:
        """(3, 3) wheel centres C1, C2, C3 in {p} (rows), relative to the centroid (m)."""
        a, f = self.axle_length, self.front_offset
        return np.array(
            [[-f / 3, -a / 2, 0.0], [-f / 3, a / 2, 0.0], [2 * f / 3, 0.0, 0.0]], dtype=float
        )

    @property
    def distances(self) -> Vec:
        """(l_12, l_23, l_31): distances between wheel centres (m)."""
        b = self.attachments
        return np.array(
            [np.linalg.norm(b[0] - b[1]), np.linalg.norm(b[1] - b[2]), np.linalg.norm(b[2] - b[0])]
        )


# ----------------------------------------------------------------------------- rotations


def _rx(a: float) -> Vec:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _ry(a: float) -> Vec:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _rz(a: float) -> Vec:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def platform_rotation(gamma: float, beta: float, alpha: float) -> Vec:
    """R_p = Rz(gamma) Ry(beta) Rx(alpha) (ZYX Euler angles, rad)."""
    return _rz(gamma) @ _ry(beta) @ _rx(alpha)


def _euler_rate_matrix(gamma: float, beta: float) -> Vec:
    """E with omega_p = E (gamma', beta', alpha') in {0} (the lecture's formulas)."""
    cg, sg, cb, sb = math.cos(gamma), math.sin(gamma), math.cos(beta), math.sin(beta)
    return np.array([[0.0, -sg, cb * cg], [0.0, cg, cb * sg], [1.0, 0.0, -sb]])


def _vee_skew(R: Vec) -> Vec:
    """Axial vector of the skew part of R (sin(angle) times the axis for a rotation)."""
    return 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])


# ----------------------------------------------------------------------------- geometry


class WheelGeometry(NamedTuple):
    """Chain geometry of one wheel at a state (all in {0}).

    R_chain: wheel orientation from platform + joints; C_chain: wheel centre
    (m); axes: (2, 3) unit axes of the wheel's two joints (rear: tilt, spin;
    front: steering, spin), in body-rate order.
    """

    R_chain: Vec
    C_chain: Vec
    axes: Vec


def _check_state(x: ArrayLike) -> Vec:
    a = np.asarray(x, dtype=float).reshape(-1)
    if a.shape != (N_STATE,):
        raise ParameterError("state x", f"shape {a.shape}", f"({N_STATE},)")
    return a


def chain_wheel_pose(geom: WMR3Geometry, x: ArrayLike) -> list[WheelGeometry]:
    """Wheel poses from the platform pose and joint angles (the serial chains)."""
    x = np.asarray(x, dtype=float)
    Rp = platform_rotation(x[3], x[4], x[5])
    p = x[0:3]
    B = geom.attachments
    out = []
    for i in range(3):
        C = p + Rp @ B[i]
        if i < 2:
            Rt = Rp @ _rx(x[9 + i])
            Rw = Rt @ _R0 @ _rx(x[6 + i])
            axes = np.array([Rp[:, 0], Rw[:, 0]])
        else:
            Rs = Rp @ _rz(x[11])
            Rw = Rs @ _R0 @ _rx(x[8])
            axes = np.array([Rp[:, 2], Rw[:, 0]])
        out.append(WheelGeometry(Rw, C, axes))
    return out


class ContactGeometry(NamedTuple):
    """Geometry of one wheel from its contact coordinates (all in {0}).

    R: wheel orientation; C: centre; P: contact point on the ground;
    R02: axes of the wheel contact frame C_l1; n_g: ground normal (up);
    forms_w, forms_g: the wheel's and ground's (M, K, T) at the contact.
    """

    R: Vec
    C: Vec
    P: Vec
    R02: Vec
    n_g: Vec
    forms_w: object
    forms_g: object


def _torus_frame_forms(geom: WMR3Geometry, u: float, v: float) -> tuple[Vec, Vec, object]:
    """Torus point, frame {f_u/|f_u|, f_v/|f_v|, n} and the slide's closed-form forms.

    The torus parametrization is orthogonal, so these equal the generalised
    frame and forms of :mod:`wmr_models.surfaces` (tested there and in
    tests/test_wmr3.py); closed forms are used for speed.
    """
    tor = geom.wheel.surface
    su, cu, sv, cv = math.sin(u), math.cos(u), math.sin(v), math.cos(v)
    rho = tor.r2 + tor.r1 * su
    f = np.array([tor.r1 * cu, cv * rho, sv * rho])
    E = np.array([[-su, 0.0, cu], [cu * cv, -sv, su * cv], [cu * sv, cv, su * sv]])
    return f, E, tor.closed_forms(u)


def wheel_contact_geometry(geom: WMR3Geometry, ground: Surface, q: ArrayLike) -> ContactGeometry:
    """Wheel pose from contact coordinates q = (u_w, v_w, u_g, v_g, psi)."""
    fw_pt, Ew, fw = _torus_frame_forms(geom, q[0], q[1])
    pg, Eg, fg = ground.frame_and_forms(q[2], q[3])
    R02 = Eg @ contact_frame_rotation(q[4])
    R = R02 @ Ew.T
    C = pg.f - R @ fw_pt
    return ContactGeometry(R, C, pg.f, R02, Eg[:, 2], fw, fg)


def holonomic_residuals(geom: WMR3Geometry, ground: Surface, x: ArrayLike) -> Vec:
    """The 18 holonomic residuals: per wheel C(q) - C(chain) (m) and the
    skew part of R(q)^T R(chain) (rad, small-angle), in that order.
    """
    x = _check_state(x)
    ch = chain_wheel_pose(geom, x)
    r = np.empty(18)
    for i in range(3):
        cg = wheel_contact_geometry(geom, ground, x[IX.q(i)])
        r[6 * i : 6 * i + 3] = cg.C - ch[i].C_chain
        r[6 * i + 3 : 6 * i + 6] = _vee_skew(cg.R.T @ ch[i].R_chain)
    return r


def distance_residuals(geom: WMR3Geometry, ground: Surface, x: ArrayLike) -> Vec:
    """The lecture's constraints |C_i - C_j| - l_ij (m), C_i from contact coordinates only."""
    x = _check_state(x)
    C = [wheel_contact_geometry(geom, ground, x[IX.q(i)]).C for i in range(3)]
    d = np.array(
        [np.linalg.norm(C[0] - C[1]), np.linalg.norm(C[1] - C[2]), np.linalg.norm(C[2] - C[0])]
    )
    return d - geom.distances


def contact_points(geom: WMR3Geometry, ground: Surface, x: ArrayLike) -> tuple[Vec, Vec]:
    """(P, C): (3, 3) ground contact points and wheel centres from the contact coordinates."""
    x = _check_state(x)
    P, C = np.empty((3, 3)), np.empty((3, 3))
    for i in range(3):
        cg = wheel_contact_geometry(geom, ground, x[IX.q(i)])
        P[i], C[i] = cg.P, cg.C
    return P, C


# ----------------------------------------------------------------------------- rates


def _skew(a: Vec) -> Vec:
    """[a]x with [a]x b = a x b."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def _constraint_matrix(x: Vec, ch: list[WheelGeometry], P: Sequence[Vec]) -> Vec:
    """A (9 x 12): velocity of each wheel's material point at P_i, linear in s."""
    E = _euler_rate_matrix(x[3], x[4])
    p = x[0:3]
    A = np.zeros((9, 12))
    for i in range(3):
        r0 = 3 * i
        A[r0 : r0 + 3, 0:3] = np.eye(3)
        # omega x d = -[d]x omega
        A[r0 : r0 + 3, 3:6] = -_skew(P[i] - p) @ E
        Jr = -_skew(P[i] - ch[i].C_chain) @ ch[i].axes.T
        c0, c1 = (9 + i, 6 + i) if i < 2 else (11, 8)
        A[r0 : r0 + 3, c0] = Jr[:, 0]
        A[r0 : r0 + 3, c1] = Jr[:, 1]
    return A


def _solve_rates(A: Vec, known: Sequence[int], values: ArrayLike) -> Vec:
    known = list(known)
    unk = [j for j in range(12) if j not in known]
    s = np.zeros(12)
    s[known] = np.asarray(values, dtype=float)
    Au = A[:, unk]
    rhs = -A[:, known] @ s[known]
    try:
        sol = np.linalg.solve(Au, rhs)
    except np.linalg.LinAlgError as exc:
        raise SingularGeometryError(
            "no-slip rate system is singular (the wheel configuration does not determine "
            "the motion, e.g. the front wheel steered by 90 degrees)"
        ) from exc
    if not np.all(np.isfinite(sol)) or float(np.max(np.abs(sol))) > _RATE_LIMIT * max(
        1.0, float(np.max(np.abs(rhs)))
    ):
        raise SingularGeometryError(
            f"no-slip rate system is near-singular (rates up to {np.max(np.abs(sol)):.3g}); "
            "e.g. the front wheel steered near 90 degrees or a wheel lying on its side"
        )
    s[unk] = sol
    return s


def body_rates(
    geom: WMR3Geometry,
    ground: Surface,
    x: ArrayLike,
    values: ArrayLike,
    known: Sequence[int] = ACTUATED,
) -> Vec:
    """Body rates s (12,) satisfying the no-slip constraints with s[known] = values.

    ``known = ACTUATED`` (default): direct kinematics, values = (theta_1',
    theta_2', phi_3') (rad/s). ``known = PLANAR``: inverse kinematics,
    values = (x_c', y_c', gamma') (m/s, m/s, rad/s).
    """
    x = _check_state(x)
    ch = chain_wheel_pose(geom, x)
    P = [ground.point(x[14 + 5 * i], x[15 + 5 * i]) for i in range(3)]
    return _solve_rates(_constraint_matrix(x, ch, P), known, values)


def _wheel_omegas(x: Vec, s: Vec, ch: list[WheelGeometry]) -> list[Vec]:
    E = _euler_rate_matrix(x[3], x[4])
    wp = E @ s[3:6]
    out = []
    for i in range(3):
        cols = (9 + i, 6 + i) if i < 2 else (11, 8)
        w = wp + ch[i].axes[0] * s[cols[0]] + ch[i].axes[1] * s[cols[1]]
        out.append(w)
    return out


def _contact_rates(
    geom: WMR3Geometry, ground: Surface, x: Vec, s: Vec, ch: list[WheelGeometry], cgs
) -> Vec:
    om = _wheel_omegas(x, s, ch)
    qd = np.empty(15)
    for i in range(3):
        cg = cgs[i]
        rates = rolling_rates(cg.forms_w, cg.forms_g, x[16 + 5 * i], cg.R02.T @ om[i])
        qd[5 * i : 5 * i + 5] = rates.as_array()
    return qd


def state_rate(
    geom: WMR3Geometry,
    ground: Surface,
    x: ArrayLike,
    values: ArrayLike,
    known: Sequence[int] = ACTUATED,
) -> Vec:
    """x' (27,) for given driven rates (see :func:`body_rates`)."""
    x = _check_state(x)
    ch = chain_wheel_pose(geom, x)
    cgs = [wheel_contact_geometry(geom, ground, x[IX.q(i)]) for i in range(3)]
    s = _solve_rates(_constraint_matrix(x, ch, [c.P for c in cgs]), known, values)
    return np.concatenate((s, _contact_rates(geom, ground, x, s, ch, cgs)))


def slip_velocities(geom: WMR3Geometry, ground: Surface, x: ArrayLike, xdot: ArrayLike) -> Vec:
    """(3, 3) velocity (m/s, {0}) of each wheel's material point at its ground contact point.

    Independent check: the chain pose (platform + joints) is differentiated
    numerically along x' and evaluated at f_g(u_gi, v_gi).
    """
    x = _check_state(x)
    xd = np.asarray(xdot, dtype=float)
    out = np.empty((3, 3))
    for i in range(3):

        def pose(z: Vec, i: int = i) -> Vec:
            g = chain_wheel_pose(geom, z)[i]
            T = np.eye(4)
            T[:3, :3] = g.R_chain
            T[:3, 3] = g.C_chain
            return T

        # Only the body coordinates enter the chain; differentiate along them.
        T = pose(x)
        Td = pose_rate(pose, x, xd)
        P = ground.point(x[14 + 5 * i], x[15 + 5 * i])
        out[i], _ = twist_from_pose_rate(T, Td, P)
    return out


# ----------------------------------------------------------------------------- initial state


def _initial_guess(geom: WMR3Geometry, ground: Surface, x_body: Vec) -> Vec:
    """Contact coordinates near the chain pose of x_body (platform z, beta, alpha guessed)."""
    x = np.zeros(N_STATE)
    x[:12] = x_body
    ch = chain_wheel_pose(geom, x)
    for i in range(3):
        u, v = _ground_params_below(ground, ch[i].C_chain)
        # The wheel spun by theta about x_w: its lowest point is at v_w = 3 pi/2 - theta.
        v_w = 1.5 * math.pi - x[6 + i]
        _, Ew, _ = _torus_frame_forms(geom, math.pi / 2, v_w)
        M = ground.frame(u, v).T @ ch[i].R_chain @ Ew
        psi = math.atan2(-M[1, 0], M[0, 0])
        x[IX.q(i)] = (math.pi / 2, v_w, u, v, psi)
    return x


def _ground_params_below(ground: Surface, C: Vec) -> tuple[float, float]:
    if isinstance(ground, GraphSurface):
        return float(C[0]), float(C[1])
    # Generic surface: Newton on the tangential offset from the wheel centre.
    u, v = 0.0, 0.0
    for _ in range(50):
        p = ground.partials(u, v)
        J = np.column_stack((p.f_u, p.f_v))
        duv, *_ = np.linalg.lstsq(J, C - p.f, rcond=None)
        u, v = u + duv[0], v + duv[1]
        if np.linalg.norm(duv) < 1e-13:
            break
    return float(u), float(v)


def consistent_state(
    geom: WMR3Geometry,
    ground: Surface,
    x_c: float,
    y_c: float,
    gamma: float,
    joints: ArrayLike = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    tol: float = 1e-12,
) -> Vec:
    """A state satisfying the 18 holonomic constraints (the consistent-initial-conditions solver).

    Chosen: the platform centre's x_c, y_c (m) and heading gamma (rad), and the
    joint angles ``joints`` = (theta_1, theta_2, theta_3, delta_1, delta_2,
    phi_3) (rad). Solved (``scipy.optimize.least_squares``): z_c, beta, alpha
    and the 15 contact coordinates. Raises :class:`SimulationError` if the
    residual does not reach ``tol`` (m / rad).
    """
    j = np.asarray(joints, dtype=float).reshape(-1)
    if j.shape != (6,) or not np.all(np.isfinite(j)):
        raise ParameterError("joints [rad]", joints, "6 finite angles")
    if np.any(np.abs(j[3:5]) >= 1.2):
        raise ParameterError("delta_1, delta_2 [rad]", j[3:5], "|delta| < 1.2")
    body = np.zeros(12)
    body[0], body[1], body[3] = float(x_c), float(y_c), float(gamma)
    body[6:12] = j
    r = geom.wheel.r1 + geom.wheel.r2
    # Platform height/tilt guess from the terrain plane under the three centres.
    ch = chain_wheel_pose(geom, np.concatenate((body, np.zeros(15))))
    try:
        pts = np.array([ground.point(*_ground_params_below(ground, g.C_chain)) for g in ch])
        body[2] = float(np.mean(pts[:, 2])) + r
        x0 = _initial_guess(geom, ground, body)
    except Exception as exc:  # e.g. a wheel outside the terrain's data
        raise SimulationError(f"consistent_state failed: {type(exc).__name__}: {exc}") from exc
    free = [2, 4, 5] + list(range(12, 27))

    def fun(z: Vec) -> Vec:
        xx = x0.copy()
        xx[free] = z
        return holonomic_residuals(geom, ground, xx)

    try:
        sol = least_squares(fun, x0[free], method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15)
    except Exception as exc:  # geometry errors (off terrain, degenerate)
        raise SimulationError(f"consistent_state failed: {type(exc).__name__}: {exc}") from exc
    x = x0.copy()
    x[free] = sol.x
    res = float(np.max(np.abs(holonomic_residuals(geom, ground, x))))
    if res > tol:
        raise SimulationError(
            f"consistent_state: holonomic residual {res:.3g} > tol {tol:g} (no contact "
            "configuration found near the chosen pose)",
            partial=x,
        )
    # Wrap psi and v_w into (-pi, pi] / [0, 2 pi) for readability.
    for i in range(3):
        x[16 + 5 * i] = math.atan2(math.sin(x[16 + 5 * i]), math.cos(x[16 + 5 * i]))
    return x


def project_state(
    geom: WMR3Geometry,
    ground: Surface,
    x: ArrayLike,
    fixed: Sequence[int] = ACTUATED,
    tol: float = 1e-13,
    max_iter: int = 8,
) -> Vec:
    """Minimum-norm Gauss-Newton projection onto the 18 holonomic constraints.

    ``fixed`` coordinates (default the driven joints) are kept; the Jacobian is
    a forward difference (step 1e-7).
    """
    x = _check_state(x).copy()
    free = [k for k in range(N_STATE) if k not in set(fixed)]
    for _ in range(max_iter):
        r = holonomic_residuals(geom, ground, x)
        if float(np.max(np.abs(r))) <= tol:
            break
        h = 1e-7
        J = np.empty((18, len(free)))
        for c, k in enumerate(free):
            xp = x.copy()
            xp[k] += h
            J[:, c] = (holonomic_residuals(geom, ground, xp) - r) / h
        dx, *_ = np.linalg.lstsq(J, -r, rcond=None)
        x[free] += dx
    return x


# ----------------------------------------------------------------------------- runs


@dataclass(frozen=True)
class KinematicsRun:
    """Sampled kinematics run.

    t (N,) s; x (N, 27) states; xdot (N, 27) rates; contacts, centres (N, 3, 3)
    m (contact points and wheel centres from contact coordinates, wheel index
    second); holonomic (N, 18) residuals (m / rad); distance (N, 3) residuals
    of |C_i - C_j| (m); slip (N, 3, 3) m/s; status: solver message.
    """

    t: Vec
    x: Vec
    xdot: Vec
    contacts: Vec
    centres: Vec
    holonomic: Vec
    distance: Vec
    slip: Vec
    status: str
    dense: Callable[[float], Vec] | None = None

    def actuator_rates(self, t: float) -> Vec:
        """(theta_1', theta_2', phi_3') at time t from the dense solution (rad/s)."""
        if self.dense is None:
            raise ParameterError("KinematicsRun.dense", None, "a run made with dense output")
        return self.dense(t)[list(ACTUATED)]

    @property
    def max_holonomic_residual(self) -> float:
        """Largest position residual of the holonomic constraints (m): the 9
        centre-position residuals and the 3 distance residuals."""
        pos = self.holonomic.reshape(-1, 3, 6)[:, :, :3]
        return float(max(np.max(np.abs(pos)), np.max(np.abs(self.distance))))

    @property
    def max_orientation_residual(self) -> float:
        """Largest orientation residual (rad)."""
        return float(np.max(np.abs(self.holonomic.reshape(-1, 3, 6)[:, :, 3:])))

    @property
    def max_slip_speed(self) -> float:
        """max over time and wheels of |slip| (m/s)."""
        return float(np.max(np.linalg.norm(self.slip, axis=2)))


InputFn = Callable[[float], ArrayLike]


def _edge_event(ground: Surface, margin: float):
    if not isinstance(ground, GraphSurface):
        return None
    x0, x1, y0, y1 = ground.bounds
    if not all(math.isfinite(b) for b in (x0, x1, y0, y1)):
        return None

    def edge(t: float, x: Vec) -> float:
        u = x[[14, 19, 24]]
        v = x[[15, 20, 25]]
        return float(min(np.min(u - x0), np.min(x1 - u), np.min(v - y0), np.min(y1 - v)) - margin)

    edge.terminal = True  # type: ignore[attr-defined]
    return edge


def _times(t_end: float, n_out: int) -> Vec:
    t_end = require_positive("t_end [s]", t_end)
    n = int(n_out)
    if n < 2:
        raise ParameterError("n_out", n_out, ">= 2")
    return t_end * np.arange(n) / (n - 1)


def _postprocess(geom, ground, T, X, rate_fn, status, dense=None) -> KinematicsRun:
    n = len(T)
    Xd = np.empty_like(X)
    Pc, Cc = np.empty((n, 3, 3)), np.empty((n, 3, 3))
    H, D, S = np.empty((n, 18)), np.empty((n, 3)), np.empty((n, 3, 3))
    for k in range(n):
        Xd[k] = rate_fn(T[k], X[k])
        Pc[k], Cc[k] = contact_points(geom, ground, X[k])
        H[k] = holonomic_residuals(geom, ground, X[k])
        D[k] = distance_residuals(geom, ground, X[k])
        S[k] = slip_velocities(geom, ground, X[k], Xd[k])
    return KinematicsRun(T, X, Xd, Pc, Cc, H, D, S, status, dense)


def _run(
    geom,
    ground,
    x0,
    rate_fn,
    t_end,
    n_out,
    rtol,
    atol,
    project,
    fixed,
    edge_margin,
    what,
    dense=False,
):
    x0 = _check_state(x0)
    t_eval = _times(t_end, n_out)
    ev = _edge_event(ground, edge_margin)
    events = [ev] if ev is not None else None
    try:
        if not project:
            sol = solve_ivp(
                rate_fn,
                (0.0, t_eval[-1]),
                x0,
                method="DOP853",
                t_eval=t_eval,
                rtol=rtol,
                atol=atol,
                events=events,
                dense_output=dense,
            )
            if sol.status < 0:
                raise SimulationError(f"{what}: {sol.message}", partial={"t": sol.t, "y": sol.y})
            T, X, status = sol.t, sol.y.T, sol.message
            pieces = [(0.0, sol.sol)] if dense else []
        else:
            Ts, Xs = [0.0], [x0.copy()]
            pieces = []
            x = x0.copy()
            status = "The solver successfully reached the end of the integration interval."
            for k in range(1, len(t_eval)):
                sol = solve_ivp(
                    rate_fn,
                    (t_eval[k - 1], t_eval[k]),
                    x,
                    method="DOP853",
                    rtol=rtol,
                    atol=atol,
                    events=events,
                    dense_output=dense,
                )
                if dense:
                    pieces.append((float(t_eval[k - 1]), sol.sol))
                if sol.status < 0:
                    raise SimulationError(
                        f"{what}: {sol.message}",
                        partial={"t": np.array(Ts), "y": np.array(Xs).T},
                    )
                x = project_state(geom, ground, sol.y[:, -1], fixed=fixed)
                if sol.status == 1:
                    status = f"stopped by the terrain-edge event at t = {sol.t[-1]:.4g} s"
                    break
                Ts.append(float(t_eval[k]))
                Xs.append(x)
            T, X = np.array(Ts), np.array(Xs)
    except SimulationError:
        raise
    except Exception as exc:
        raise SimulationError(f"{what} failed: {type(exc).__name__}: {exc}") from exc
    dense_fn = None
    if dense:
        starts = np.array([p[0] for p in pieces])

        def dense_fn(t: float) -> Vec:
            k = max(0, int(np.searchsorted(starts, t, side="right")) - 1)
            return rate_fn(t, pieces[k][1](t))

    return _postprocess(geom, ground, T, X, rate_fn, status, dense_fn)


def _as_input(fn: InputFn | ArrayLike, name: str) -> InputFn:
    if callable(fn):
        return fn
    c = np.asarray(fn, dtype=float).reshape(-1)
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise ParameterError(name, fn, "3 finite rates or a callable t -> 3 rates")
    return lambda t: c


def simulate_direct_kinematics(
    geom: WMR3Geometry,
    ground: Surface,
    x0: ArrayLike,
    inputs: InputFn | ArrayLike,
    t_end: float,
    n_out: int = 201,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    project: bool = False,
    edge_margin: float = 0.05,
) -> KinematicsRun:
    """Direct kinematics: inputs(t) = (theta_1', theta_2', phi_3') (rad/s) -> motion.

    Stops early (status says so) when a contact comes within ``edge_margin``
    (m) of a bounded terrain's edge.
    """
    u = _as_input(inputs, "inputs [rad/s]")

    def rate(t: float, x: Vec) -> Vec:
        return state_rate(geom, ground, x, u(t), ACTUATED)

    return _run(
        geom,
        ground,
        x0,
        rate,
        t_end,
        n_out,
        rtol,
        atol,
        project,
        ACTUATED,
        edge_margin,
        "direct kinematics",
    )


class InverseRates(NamedTuple):
    """Inverse-kinematics rates at one instant.

    xdot: (27,) state rate (zero slip); residual: e0 (m/s), the part of the
    requested twist that the current steering angle cannot produce;
    tracking_error: (3,) achieved minus requested (x_c', y_c', gamma')
    (m/s, m/s, rad/s); phi3_dot: steering rate (rad/s).
    """

    xdot: Vec
    residual: float
    tracking_error: Vec
    phi3_dot: float


#: Row weights of the planar twist (x_c', y_c', L gamma') with L = 1 m.
_PLANAR_W = np.array([1.0, 1.0, 1.0])


def _null_space_rates(A: Vec) -> Vec:
    """N (12 x 3): body rates s = N u for unit actuated rates u (no slip, A N = 0)."""
    unk = [j for j in range(12) if j not in ACTUATED]
    N = np.zeros((12, 3))
    N[list(ACTUATED), :] = np.eye(3)
    try:
        N[unk, :] = np.linalg.solve(A[:, unk], -A[:, list(ACTUATED)])
    except np.linalg.LinAlgError as exc:
        raise SingularGeometryError(
            "no-slip rate system is singular (e.g. the front wheel steered by 90 degrees)"
        ) from exc
    return N


def _inverse_split(G: Vec, w: Vec, m_ref: Vec | None) -> tuple[float, Vec]:
    """(e0, m): m the unit left null vector of W G[:, :2], e0 = m^T W w."""
    Gw = _PLANAR_W[:, None] * G[:, :2]
    m = np.cross(Gw[:, 0], Gw[:, 1])
    m = m / float(np.linalg.norm(m))
    if m_ref is not None and float(m @ m_ref) < 0:
        m = -m
    return float(m @ (_PLANAR_W * w)), m


def _inverse_residual(
    geom: WMR3Geometry, ground: Surface, x: Vec, w: Vec, m_ref: Vec | None
) -> tuple[float, Vec]:
    ch = chain_wheel_pose(geom, x)
    P = [ground.point(x[14 + 5 * i], x[15 + 5 * i]) for i in range(3)]
    N = _null_space_rates(_constraint_matrix(x, ch, P))
    return _inverse_split(N[list(PLANAR), :], w, m_ref)


class _InversePieces(NamedTuple):
    """The inverse law's ingredients at one (t, x): the no-slip motions for
    phi_3' = 0 and 1 (u0, u1 actuated rates, xd0, xd1 state rates), e0 and the
    unit normal m (see :func:`_inverse_split`), g3 = m^T G[:, 2] (the direct
    effect of phi_3' on the twist), d0 = de0/dt at phi_3' = 0 and
    slope = d(de0/dt)/d(phi_3'); G (3 x 3) the actuated-to-planar map."""

    u0: Vec
    u1: Vec
    xd0: Vec
    xd1: Vec
    e0: float
    m: Vec
    g3: float
    d0: float
    slope: float
    G: Vec
    w: Vec


def _inverse_pieces(
    geom: WMR3Geometry,
    ground: Surface,
    t: float,
    x: Vec,
    inputs: Callable[[float], ArrayLike],
    h: float,
    m_ref: Vec | None = None,
) -> _InversePieces:
    w = np.asarray(inputs(t), dtype=float).reshape(3)
    ch = chain_wheel_pose(geom, x)
    cgs = [wheel_contact_geometry(geom, ground, x[IX.q(i)]) for i in range(3)]
    N = _null_space_rates(_constraint_matrix(x, ch, [c.P for c in cgs]))
    G = N[list(PLANAR), :]
    e0, m = _inverse_split(G, w, m_ref)
    Gw = _PLANAR_W[:, None] * G

    def u_for(phid: float) -> Vec:
        th, *_ = np.linalg.lstsq(Gw[:, :2], _PLANAR_W * w - Gw[:, 2] * phid, rcond=None)
        return np.array([th[0], th[1], phid])

    def xdot_for(u: Vec) -> Vec:
        sv_ = N @ u
        return np.concatenate((sv_, _contact_rates(geom, ground, x, sv_, ch, cgs)))

    wp = np.asarray(inputs(t + h), dtype=float).reshape(3)
    wm = np.asarray(inputs(t - h), dtype=float).reshape(3)

    def e0dot(xd: Vec) -> float:
        ep = _inverse_residual(geom, ground, x + h * xd, wp, m)[0]
        em = _inverse_residual(geom, ground, x - h * xd, wm, m)[0]
        return (ep - em) / (2 * h)

    u0, u1 = u_for(0.0), u_for(1.0)
    xd0, xd1 = xdot_for(u0), xdot_for(u1)
    d0 = e0dot(xd0)
    slope = e0dot(xd1) - d0
    g3 = float(m @ Gw[:, 2])
    return _InversePieces(u0, u1, xd0, xd1, e0, m, g3, d0, slope, G, w)


def _law_phid(p: _InversePieces, k_stab: float, feedforward: float) -> float:
    """phi_3' with de0/dt = feedforward - k_stab E, E = e0 - g3 phi_3'."""
    den = p.slope - k_stab * p.g3
    if abs(p.slope) < 1e-12 or abs(den) < 1e-12:
        raise SingularGeometryError(
            "inverse kinematics: the steering does not change the achievable twist (platform "
            "at rest?); phi_3' is undetermined"
        )
    if k_stab * p.g3 / p.slope >= 1.0:
        raise SimulationError(
            f"inverse kinematics: k_stab = {k_stab:g} is too large for this motion (the "
            f"steering's zero dynamics has time constant {p.g3 / p.slope:.3g} s; "
            "k_stab must stay below its inverse): lower k_stab"
        )
    return (feedforward - k_stab * p.e0 - p.d0) / den


def _feedforward_phid(geom, ground, t, x, inputs, p, k_stab, h, h_ff, phid1) -> float:
    """phi_3' of the law with D = d(g3 phi_3'^(1))/dt along the motion it produces.

    phi_3'^(1)(x, t) is the D = 0 law; its product with g3 is differentiated
    by central differences (step h_ff) along the state rate for two steering
    rates (phid1 and phid1 + 0.01 rad/s): D is affine in phi_3' (to first
    order), and the law, affine too, is solved for phi_3' with it.
    """

    def d_of(phid: float) -> float:
        xd = p.xd0 + phid * (p.xd1 - p.xd0)
        g3p = []
        for sgn in (1.0, -1.0):
            q = _inverse_pieces(geom, ground, t + sgn * h_ff, x + sgn * h_ff * xd, inputs, h, p.m)
            g3p.append(q.g3 * _law_phid(q, k_stab, 0.0))
        return (g3p[0] - g3p[1]) / (2 * h_ff)

    dp = 0.01
    da = d_of(phid1)
    db = (d_of(phid1 + dp) - da) / dp
    # phid = (da + db (phid - phid1) - k e0 - d0) / (slope - k g3)
    den = p.slope - k_stab * p.g3 - db
    return (da - db * phid1 - k_stab * p.e0 - p.d0) / den


def inverse_state_rate(
    geom: WMR3Geometry,
    ground: Surface,
    t: float,
    x: ArrayLike,
    inputs: Callable[[float], ArrayLike],
    k_stab: float = 2.0,
    h: float = 1e-4,
    feedforward: bool = True,
    h_ff: float = 1e-2,
) -> InverseRates:
    """State rate of the inverse kinematics, given inputs(t) = (x_c', y_c', gamma').

    Why not a plain solve of the no-slip system for the 9 other rates: the
    steering axis passes through the front wheel's centre, so phi_3' changes
    the platform twist only through the small offset of the contact point
    from below the centre (on a plane: not at all). The 3 x 3 map G from
    (theta_1', theta_2', phi_3') to (x_c', y_c', gamma') is nearly singular:
    the requested twist fixes the steering *angle* (the front wheel must roll
    along its centre's velocity), not its rate. The exact inverse's zero
    dynamics (the steering angle while the twist is tracked exactly) has the
    time constant tau = g3 / slope (below); it changes sign with g3, e.g.
    from -0.06 s to +0.05 s along the ``wmr3-inverse-kinematics`` case, so
    the exact inverse is unstable on part of a path.

    Formulation used (zero slip, index reduced): the motion is always the
    no-slip motion s = N(x) u of :func:`body_rates`. For a given phi_3',
    theta_1', theta_2' are the least-squares solution of
    G[:, :2] (theta_1', theta_2') = w - G[:, 2] phi_3' (rows weighted
    (1, 1, 1 m)); with m the unit normal of the range of G[:, :2],
    e0(x, t) = m^T w is the part of the requested twist that the current
    steering angle cannot produce and the twist error is G u - w = -m E with
    E = e0 - g3 phi_3', g3 = m^T G[:, 2]. phi_3' is chosen so that
    de0/dt = D - k_stab E (de0/dt is affine in phi_3' with slope ``slope``,
    taken by central differences with step h along the state rate). Without
    ``feedforward`` D = 0 and E settles near -(1/k_stab) d(g3 phi_3')/dt
    (2.1e-5 at k_stab = 2 in the case); with it (default) D is d(g3 phi_3')/dt
    of the D = 0 law along the motion the law produces
    (:func:`_feedforward_phid`, five times the cost), which leaves a
    second-order remainder (6.2e-7 at k_stab = 2, 4.4e-7 at 5 in the case; D
    taken along the D = 0 law's own motion instead leaves 1.9e-6). Stable for
    k_stab tau < 1 (raises otherwise). With a consistent
    start (E = 0, :func:`consistent_inverse_state` given the input function)
    the twist is tracked to that remainder (``tracking_error``, reported),
    while the no-slip and holonomic constraints hold exactly.
    """
    x = _check_state(x)
    p = _inverse_pieces(geom, ground, t, x, inputs, h)
    phid = _law_phid(p, k_stab, 0.0)
    if feedforward:
        phid = _feedforward_phid(geom, ground, t, x, inputs, p, k_stab, h, h_ff, phid)
    u = p.u0 + phid * (p.u1 - p.u0)
    xd = p.xd0 + phid * (p.xd1 - p.xd0)
    return InverseRates(xd, p.e0, p.G @ u - p.w, float(phid))


def consistent_inverse_state(
    geom: WMR3Geometry,
    ground: Surface,
    x_c: float,
    y_c: float,
    gamma: float,
    inputs0: ArrayLike | Callable[[float], ArrayLike],
    joints: ArrayLike = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    tol: float = 1e-12,
    k_stab: float = 2.0,
) -> Vec:
    """:func:`consistent_state` with phi_3 chosen so that the inverse
    kinematics starts on the requested twist.

    ``inputs0`` the twist (x_c', y_c', gamma') at t = 0: then the twist is
    producible by the steering angle alone (e0 = 0, see
    :func:`inverse_state_rate`). ``inputs0`` the input function t -> twist:
    then the twist error of :func:`inverse_state_rate` is zero at t = 0
    (E = 0: e0 equals the direct effect g3 phi_3' of the steering rate the law
    needs; independent of ``k_stab``, which only has to keep the law stable).
    ``joints[5]`` is the initial guess for phi_3 (rad); secant iterations.
    """
    j = np.asarray(joints, dtype=float).reshape(-1).copy()
    if callable(inputs0):
        fn = inputs0
        w = np.asarray(fn(0.0), dtype=float).reshape(3)
    else:
        w = np.asarray(inputs0, dtype=float).reshape(3)
        fn = None

    def state(phi3: float) -> Vec:
        j[5] = phi3
        return consistent_state(geom, ground, x_c, y_c, gamma, j, tol)

    def resid(x: Vec, m_ref: Vec | None) -> tuple[float, Vec]:
        e0, m = _inverse_residual(geom, ground, x, w, m_ref)
        if fn is None:
            return e0, m
        err = inverse_state_rate(geom, ground, 0.0, x, fn, k_stab).tracking_error
        return -float(m @ (_PLANAR_W * err)), m

    a = float(j[5])
    xa = state(a)
    ea, m_ref = resid(xa, None)
    b = a + 1e-3
    xb = state(b)
    eb = resid(xb, m_ref)[0]
    # E carries the finite-difference noise of the law's de0/dt (about 1e-12 m/s)
    scale = max(float(np.linalg.norm(w)), 1e-12) * (1e-13 if fn is None else 1e-10)
    for _ in range(40):
        if abs(eb) <= scale:
            return xb
        if eb == ea:
            break
        a, b, ea = b, b - eb * (b - a) / (eb - ea), eb
        xb = state(b)
        eb = resid(xb, m_ref)[0]
    raise SimulationError(
        f"consistent_inverse_state: no steering angle makes the planar twist {w.tolist()} "
        f"producible (residual {eb:.3g} m/s)",
        partial=xb,
    )


def simulate_inverse_kinematics(
    geom: WMR3Geometry,
    ground: Surface,
    x0: ArrayLike,
    inputs: InputFn | ArrayLike,
    t_end: float,
    n_out: int = 201,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    project: bool = False,
    edge_margin: float = 0.05,
    k_stab: float = 2.0,
) -> KinematicsRun:
    """Inverse kinematics: inputs(t) = (x_c', y_c', gamma') -> actuator rates and motion.

    Zero-slip, index-reduced formulation of :func:`inverse_state_rate` (the
    requested twist is tracked up to its ``tracking_error``). The actuator
    rates are ``run.xdot[:, ACTUATED]``; ``run.actuator_rates(t)`` gives them
    at any t (solver's dense output), for the round trip through
    :func:`simulate_direct_kinematics`. Start from :func:`consistent_inverse_state`.
    """
    u = _as_input(inputs, "inputs [m/s, m/s, rad/s]")

    def rate(t: float, x: Vec) -> Vec:
        return inverse_state_rate(geom, ground, t, x, u, k_stab).xdot

    run = _run(
        geom,
        ground,
        x0,
        rate,
        t_end,
        n_out,
        rtol,
        atol,
        project,
        PLANAR,
        edge_margin,
        "inverse kinematics",
        dense=True,
    )
    return run
