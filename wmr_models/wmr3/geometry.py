"""Geometry of the three-wheeled robot: the 27-coordinate state, the platform and its wheels.

The state layout (:data:`IX`), :class:`WMR3Geometry`, the platform's ZYX
rotation, each wheel's pose from the serial chain (platform + joints,
:func:`chain_wheel_pose`) and from its Montana contact coordinates
(:func:`wheel_contact_geometry`); frame conventions in :mod:`wmr_models.wmr3`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wmr_models.contact import contact_frame_rotation
from wmr_models.errors import ParameterError, require_positive
from wmr_models.surfaces import Partials, Surface
from wmr_models.torus_wheel import TorusWheel

__all__ = [
    "ACTUATED",
    "IX",
    "N_STATE",
    "PLANAR",
    "ContactGeometry",
    "StateIndex",
    "Vec",
    "WMR3Geometry",
    "WheelGeometry",
    "chain_arrays",
    "chain_wheel_pose",
    "check_state",
    "contact_points",
    "euler_rate_matrix",
    "ground_points",
    "platform_rotation",
    "skew",
    "torus_frame_forms",
    "vee_skew",
    "wheel_contact_and_partials",
    "wheel_contact_geometry",
]

Vec = NDArray[np.float64]

#: Number of generalized coordinates (the lecture's 27).
N_STATE = 27


class StateIndex:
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

    @staticmethod
    def ground(i: int) -> slice:
        """Ground parameters (u_g, v_g) of wheel i's contact (0-based)."""
        return slice(14 + 5 * i, 16 + 5 * i)

    @staticmethod
    def psi(i: int) -> int:
        """Contact angle psi of wheel i (0-based)."""
        return 16 + 5 * i

    @staticmethod
    def joints(i: int) -> tuple[int, int]:
        """Body-rate columns of wheel i's two joints, in the order of
        :attr:`WheelGeometry.axes` (rear: tilt, spin; front: steering, spin)."""
        return (9 + i, 6 + i) if i < 2 else (11, 8)


IX = StateIndex()
#: Body-rate indices of the actuated joints (theta_1, theta_2, phi_3).
ACTUATED = (6, 7, 11)
#: Body-rate indices of the inverse-kinematics inputs (x_c', y_c', gamma').
PLANAR = (0, 1, 3)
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
    """R_p = Rz(gamma) Ry(beta) Rx(alpha) (ZYX Euler angles, rad), multiplied out."""
    cg, sg = math.cos(gamma), math.sin(gamma)
    cb, sb = math.cos(beta), math.sin(beta)
    ca, sa = math.cos(alpha), math.sin(alpha)
    return np.array(
        [
            [cg * cb, cg * sb * sa - sg * ca, cg * sb * ca + sg * sa],
            [sg * cb, sg * sb * sa + cg * ca, sg * sb * ca - cg * sa],
            [-sb, cb * sa, cb * ca],
        ]
    )


def euler_rate_matrix(gamma: float, beta: float) -> Vec:
    """E with omega_p = E (gamma', beta', alpha') in {0} (the lecture's formulas)."""
    cg, sg, cb, sb = math.cos(gamma), math.sin(gamma), math.cos(beta), math.sin(beta)
    return np.array([[0.0, -sg, cb * cg], [0.0, cg, cb * sg], [1.0, 0.0, -sb]])


def vee_skew(R: Vec) -> Vec:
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


def check_state(x: ArrayLike) -> Vec:
    a = np.asarray(x, dtype=float).reshape(-1)
    if a.shape != (N_STATE,):
        raise ParameterError("state x", f"shape {a.shape}", f"({N_STATE},)")
    return a


def _attachments(geom: WMR3Geometry) -> Vec:
    """:attr:`WMR3Geometry.attachments`, computed once per geometry (frozen) and read-only."""
    B = geom.__dict__.get("_attachments_cache")
    if B is None:
        B = geom.attachments
        B.setflags(write=False)
        object.__setattr__(geom, "_attachments_cache", B)
    return B


def chain_arrays(geom: WMR3Geometry, x: ArrayLike) -> tuple[Vec, Vec, Vec]:
    """(R_p (3, 3), wheel orientations R_chain (3, 3, 3), wheel centres C_chain (3, 3)) from
    the platform pose and joint angles: what :func:`chain_wheel_pose` returns, as arrays.

    Per wheel R_w = R_p M with M = Rx(delta_i) R0 Rx(theta_i) (rear) or
    Rz(phi_3) R0 Rx(theta_3) (front) multiplied out (R0 = Rz(-pi/2): the products with
    its zeros and ones are exact, so M is what the three factors give).
    """
    x = np.asarray(x, dtype=float)
    xl = x[:12].tolist()
    Rp = platform_rotation(xl[3], xl[4], xl[5])
    Cs = x[0:3] + _attachments(geom) @ Rp.T
    M = []
    for i in range(3):
        ct, st = math.cos(xl[6 + i]), math.sin(xl[6 + i])
        if i < 2:
            cd, sd = math.cos(xl[9 + i]), math.sin(xl[9 + i])
            M.append(((0.0, ct, -st), (-cd, -sd * st, -sd * ct), (-sd, cd * st, cd * ct)))
        else:
            cp, sp = math.cos(xl[11]), math.sin(xl[11])
            M.append(((sp, cp * ct, -cp * st), (-cp, sp * ct, -sp * st), (0.0, st, ct)))
    return Rp, Rp @ np.array(M), Cs


def chain_wheel_pose(geom: WMR3Geometry, x: ArrayLike) -> list[WheelGeometry]:
    """Wheel poses from the platform pose and joint angles (the serial chains).

    Wheel: platform, then tilt (rear) or steering (front), Rz(-pi/2), then spin
    (:func:`chain_arrays`)."""
    Rp, Rw, Cs = chain_arrays(geom, x)
    ax = np.empty((3, 2, 3))
    ax[0:2, 0] = Rp[:, 0]
    ax[2, 0] = Rp[:, 2]
    ax[:, 1] = Rw[:, :, 0]
    return [WheelGeometry(Rw[i], Cs[i], ax[i]) for i in range(3)]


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


def torus_frame_forms(geom: WMR3Geometry, u: float, v: float) -> tuple[Vec, Vec, object]:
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
    return wheel_contact_and_partials(geom, ground, q)[0]


def wheel_contact_and_partials(
    geom: WMR3Geometry, ground: Surface, q: ArrayLike
) -> tuple[ContactGeometry, Partials]:
    """:func:`wheel_contact_geometry` and the ground's partials at the contact."""
    u_w, v_w, u_g, v_g, psi = np.asarray(q, dtype=float).tolist()  # floats: cheaper scalar code
    fw_pt, Ew, fw = torus_frame_forms(geom, u_w, v_w)
    pg, Eg, fg = ground.frame_and_forms(u_g, v_g)
    R02 = Eg @ contact_frame_rotation(psi)
    R = R02 @ Ew.T
    C = pg.f - R @ fw_pt
    return ContactGeometry(R, C, pg.f, R02, Eg[:, 2], fw, fg), pg


def contact_points(geom: WMR3Geometry, ground: Surface, x: ArrayLike) -> tuple[Vec, Vec]:
    """(P, C): (3, 3) ground contact points and wheel centres from the contact coordinates."""
    x = check_state(x)
    P, C = np.empty((3, 3)), np.empty((3, 3))
    for i in range(3):
        cg = wheel_contact_geometry(geom, ground, x[IX.q(i)])
        P[i], C[i] = cg.P, cg.C
    return P, C


def skew(a: Vec) -> Vec:
    """[a]x with [a]x b = a x b."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def ground_points(ground: Surface, x: Vec) -> list[Vec]:
    """The three ground contact points f_g(u_gi, v_gi) (m) of state x."""
    return [ground.point(*x[IX.ground(i)]) for i in range(3)]
