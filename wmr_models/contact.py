"""Montana's kinematics of single-point contact between two surfaces (lecture 2).

Surface 1 is fixed in body 1 (e.g. the wheel, frame {C_r1} = {w}), surface 2
in body 2 (e.g. the ground, {C_r2} = {0}). The contact coordinates are
q = (u1, v1, u2, v2, psi). The contact frames are the surfaces' orthonormal
frames {x, y = n x x, n} at the contact point (:meth:`Surface.frame`):
C_l1 on surface 1, C_l2 on surface 2, related by the slide's rotation

    C_l1 axes in C_l2:  [[cos psi, -sin psi, 0], [-sin psi, -cos psi, 0], [0, 0, -1]]

(the upper 2x2 block is R_psi; n1 = -n2).

Conventions (derived, and checked in tests/test_contact.py against contact
points computed directly from a rigid-body motion):

* ``omega`` = (w_x, w_y, w_z): angular velocity of body 1 relative to body 2,
  ``v`` = (v_x, v_y, v_z): velocity, relative to body 2, of the material point
  of body 1 at the contact; both in components of C_l1.
* Forms (M, K, T) are the generalised ones of :mod:`wmr_models.surfaces`
  (equal to the slide's for orthogonal parametrizations).

Equations (slide "KINEMATICS OF CONTACT"), with K* = R_psi K2 R_psi^T::

    (u1', v1') = M1^-1 (K1 + K*)^-1 [(-w_y, w_x) - K* (v_x, v_y)]
    (u2', v2') = M2^-1 R_psi (K1 + K*)^-1 [(-w_y, w_x) + K1 (v_x, v_y)]
    psi'       = w_z + T1 M1 (u1', v1') + T2 M2 (u2', v2')
    0          = v_z

The slide's second line has an unmatched bracket ("[R_psi][K_1] + [K*])^-1");
the version above, M2^-1 R_psi (K1 + K*)^-1, is the one that follows from the
inverse equations on the next slide (derivation in the docs of
:func:`contact_rates`) and passes the rigid-body check. The single-wheel slide
writes "(K_g + K*)^-1" in the ground line; it must be (K_w + K*)^-1 as above.

Inverse (slide "Can also invert the equations"):

    (v_x, v_y)  = -M1 (u1', v1') + R_psi M2 (u2', v2')
    (w_y, -w_x) = -K1 M1 (u1', v1') - R_psi K2 M2 (u2', v2')
    w_z         = psi' - T1 M1 (u1', v1') - T2 M2 (u2', v2')
    v_z         = 0

Pure rolling: v_x = v_y = 0. Pure sliding: w_x = w_y = 0.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wmr_models.errors import ParameterError, SingularGeometryError
from wmr_models.surfaces import Forms, Surface

__all__ = [
    "ContactRates",
    "R_psi",
    "contact_frame_rotation",
    "contact_ode",
    "contact_rates",
    "contact_velocities",
    "pose_rate",
    "relative_pose",
    "rolling_rates",
    "sliding_rates",
    "twist_from_pose_derivative",
    "twist_from_pose_rate",
]

Vec = NDArray[np.float64]

#: Relative size of det(K1 + K*) (scaled by |K1 + K*|^2) below which the
#: contact is called singular (surfaces osculate: curvature radii match).
SINGULAR_TOL = 1e-10


class ContactRates(NamedTuple):
    """Rates of the contact coordinates: du1 = (u1', v1'), du2 = (u2', v2'), dpsi (rad/s)."""

    du1: Vec
    du2: Vec
    dpsi: float

    def as_array(self) -> Vec:
        """(u1', v1', u2', v2', psi') as one (5,) array."""
        return np.array([self.du1[0], self.du1[1], self.du2[0], self.du2[1], self.dpsi])


def R_psi(psi: float) -> Vec:
    """The slide's 2x2 [R_psi] = [[cos, -sin], [-sin, -cos]] (symmetric, R^2 = I)."""
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s], [-s, -c]])


def contact_frame_rotation(psi: float) -> Vec:
    """3x3 rotation of C_l1 relative to C_l2 (the slide's 1_2[T] rotation block)."""
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s, 0.0], [-s, -c, 0.0], [0.0, 0.0, -1.0]])


def _solve_2x2(A: Vec, b: Vec, what: str) -> Vec:
    det = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
    scale = max(float(np.sum(A * A)), 1e-300)
    if abs(det) <= SINGULAR_TOL * scale:
        raise SingularGeometryError(
            f"{what} is singular (det = {det:.3g}): the two surfaces osculate "
            "(a curvature radius of one matches the other's), so the contact point "
            "velocity is undefined"
        )
    return np.array(
        [(A[1, 1] * b[0] - A[0, 1] * b[1]) / det, (A[0, 0] * b[1] - A[1, 0] * b[0]) / det]
    )


def _vec(name: str, a: ArrayLike, n: tuple[int, ...]) -> Vec:
    x = np.asarray(a, dtype=float).reshape(-1)
    if x.size not in n:
        raise ParameterError(name, a, f"a vector of length {' or '.join(map(str, n))}")
    return x


def contact_rates(
    forms1: Forms, forms2: Forms, psi: float, omega: ArrayLike, v: ArrayLike = (0.0, 0.0)
) -> ContactRates:
    """Contact coordinate rates from the relative motion (Montana, forward direction).

    omega (rad/s, 3 components in C_l1), v (m/s, (v_x, v_y) or (v_x, v_y, v_z)
    in C_l1; v_z must be 0 within 1e-9 |v| + 1e-12, the holonomic contact
    condition).

    Derivation: with a = M1 u1', b = M2 u2' (contact-point velocities on each
    surface in its own frame), differentiating f2(u2) = o1 + R1 f1(u1) gives
    v + a = R_psi b; differentiating n2 = -R1 n1 gives
    (w_y, -w_x) + K1 a = -R_psi K2 b. Eliminating b = R_psi (v + a) yields
    (K1 + K*) a = (-w_y, w_x) - K* v and b = R_psi (K1 + K*)^-1 [(-w_y, w_x) + K1 v].
    """
    w = _vec("omega [rad/s]", omega, (3,))
    vv = _vec("v [m/s]", v, (2, 3))
    if vv.size == 3 and abs(vv[2]) > 1e-9 * float(np.linalg.norm(vv)) + 1e-12:
        raise ParameterError(
            "v_z [m/s]", vv[2], "0", "a normal velocity breaks contact (holonomic v_z = 0)"
        )
    M1, K1, T1 = forms1
    M2, K2, T2 = forms2
    R = R_psi(psi)
    Ks = R @ K2 @ R.T
    A = K1 + Ks
    rhs_w = np.array([-w[1], w[0]])
    vxy = vv[:2]
    a = _solve_2x2(A, rhs_w - Ks @ vxy, "K1 + K*")
    b = R @ _solve_2x2(A, rhs_w + K1 @ vxy, "K1 + K*")
    du1 = _solve_2x2(M1, a, "metric M1")
    du2 = _solve_2x2(M2, b, "metric M2")
    dpsi = float(w[2] + (T1 @ a)[0] + (T2 @ b)[0])
    return ContactRates(du1, du2, dpsi)


def contact_velocities(
    forms1: Forms, forms2: Forms, psi: float, du1: ArrayLike, du2: ArrayLike, dpsi: float
) -> tuple[Vec, Vec]:
    """Relative motion from contact coordinate rates (Montana, inverse direction).

    Returns (v, omega): v = (v_x, v_y, 0) (m/s) and omega (rad/s), both in C_l1.
    """
    M1, K1, T1 = forms1
    M2, K2, T2 = forms2
    R = R_psi(psi)
    a = M1 @ _vec("du1", du1, (2,))
    b = M2 @ _vec("du2", du2, (2,))
    vxy = -a + R @ b
    wy_mwx = -K1 @ a - R @ K2 @ b
    wz = float(dpsi) - (T1 @ a)[0] - (T2 @ b)[0]
    return np.array([vxy[0], vxy[1], 0.0]), np.array([-wy_mwx[1], wy_mwx[0], wz])


def rolling_rates(forms1: Forms, forms2: Forms, psi: float, omega: ArrayLike) -> ContactRates:
    """Pure rolling (v_x = v_y = v_z = 0): rates from omega (3 components in C_l1)."""
    return contact_rates(forms1, forms2, psi, omega, (0.0, 0.0))


def sliding_rates(
    forms1: Forms, forms2: Forms, psi: float, v: ArrayLike, omega_z: float = 0.0
) -> ContactRates:
    """Pure sliding (w_x = w_y = 0): rates from v = (v_x, v_y) and spin w_z (C_l1)."""
    return contact_rates(forms1, forms2, psi, (0.0, 0.0, float(omega_z)), v)


def relative_pose(surface1: Surface, surface2: Surface, q: ArrayLike) -> Vec:
    """4x4 pose of body 1 ({C_r1}) in body 2's frame ({C_r2}) from q = (u1, v1, u2, v2, psi).

    T = [C_l2 frame at (u2, v2)] [C_l1 in C_l2](psi) [C_l1 frame at (u1, v1)]^-1:
    the general form of the lecture's chain {0} -> {1} -> {2} -> ... -> {w}.
    """
    u1, v1, u2, v2, psi = (float(c) for c in _vec("q", q, (5,)))
    E2 = surface2.frame(u2, v2)
    p2 = surface2.point(u2, v2)
    E1 = surface1.frame(u1, v1)
    p1 = surface1.point(u1, v1)
    R = E2 @ contact_frame_rotation(psi) @ E1.T
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p2 - R @ p1
    return T


def contact_ode(
    surface1: Surface,
    surface2: Surface,
    omega: Callable[[float, Vec], ArrayLike],
    v: Callable[[float, Vec], ArrayLike] | None = None,
) -> Callable[[float, Vec], Vec]:
    """Right-hand side q' = F(t, q) of the contact equations for :func:`scipy.integrate.solve_ivp`.

    ``omega(t, q)`` and ``v(t, q)`` (default: pure rolling) give the relative
    motion in C_l1 components.
    """

    def rhs(t: float, q: Vec) -> Vec:
        f1 = surface1.forms(q[0], q[1])
        f2 = surface2.forms(q[2], q[3])
        vv = (0.0, 0.0) if v is None else v(t, q)
        return contact_rates(f1, f2, q[4], omega(t, q), vv).as_array()

    return rhs


def pose_rate(pose: Callable[[Vec], Vec], q: ArrayLike, qdot: ArrayLike) -> Vec:
    """d/dt pose(q(t)) for q' = qdot: 4th-order central difference along qdot.

    ``pose`` maps q to a 4x4 homogeneous matrix. The step is
    h = 2e-3 / max(1, |qdot|) (s): truncation O(h^4), rounding O(eps / h).
    """
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qdot, dtype=float)
    h = 2e-3 / max(1.0, float(np.linalg.norm(qd)))
    return (
        -pose(q + 2 * h * qd) + 8 * pose(q + h * qd) - 8 * pose(q - h * qd) + pose(q - 2 * h * qd)
    ) / (12 * h)


def twist_from_pose_rate(T: Vec, Tdot: Vec, point: ArrayLike) -> tuple[Vec, Vec]:
    """(velocity of the body point at ``point``, angular velocity), frame of T's parent.

    omega from Rdot R^T (its skew part), v = tdot + omega x (point - t).
    """
    R, Rd = T[:3, :3], Tdot[:3, :3]
    W = Rd @ R.T
    W = 0.5 * (W - W.T)
    w = np.array([W[2, 1], W[0, 2], W[1, 0]])
    p = np.asarray(point, dtype=float)
    return Tdot[:3, 3] + np.cross(w, p - T[:3, 3]), w


def twist_from_pose_derivative(
    surface1: Surface, surface2: Surface, q: ArrayLike, qdot: ArrayLike
) -> tuple[Vec, Vec]:
    """Independent check of the contact equations: (v, omega) in C_l1 from q and q'.

    Differentiates :func:`relative_pose` numerically along q' (no use of the
    forms) and returns the velocity of body 1's material point at the contact
    and body 1's angular velocity, both relative to body 2 in C_l1 components.
    For rates from :func:`contact_rates` they must reproduce its inputs.
    """
    q = np.asarray(q, dtype=float)
    T = relative_pose(surface1, surface2, q)
    Td = pose_rate(lambda z: relative_pose(surface1, surface2, z), q, qdot)
    p = surface2.point(q[2], q[3])
    v, w = twist_from_pose_rate(T, Td, p)
    E = surface2.frame(q[2], q[3]) @ contact_frame_rotation(q[4])  # C_l1 axes in body 2
    return E.T @ v, E.T @ w
