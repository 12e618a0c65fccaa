"""Constraints of the three-wheeled robot and the motions they allow.

* Holonomic (18): each wheel's chain pose equals its pose from the contact
  coordinates (:func:`holonomic_residuals`); the lecture's three distance
  constraints follow (:func:`distance_residuals`).
* No slip (9): A(x) s = 0 (:func:`constraint_matrix`), solved for the body
  rates (:func:`body_rates`, :func:`null_space_rates`); the contact rates follow
  from Montana's rolling equations (:func:`contact_rates`, :func:`state_rate`).
* Consistent states: :func:`consistent_state` (initial conditions) and
  :func:`project_state` (back onto the holonomic constraints).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import least_squares

from wmr_models.contact import SINGULAR_TOL, pose_rate, rolling_rates
from wmr_models.errors import ParameterError, SimulationError, SingularGeometryError
from wmr_models.surfaces import Forms, GraphSurface, Surface
from wmr_models.wmr3.geometry import (
    ACTUATED,
    IX,
    N_STATE,
    ContactGeometry,
    Vec,
    WheelGeometry,
    WMR3Geometry,
    chain_arrays,
    chain_wheel_pose,
    check_state,
    euler_rate_matrix,
    ground_points,
    torus_frame_forms,
    vee_skew,
    wheel_contact_geometry,
)

__all__ = [
    "body_rates",
    "consistent_state",
    "constraint_matrix",
    "contact_rates",
    "distance_residuals",
    "holonomic_residuals",
    "max_position_residual",
    "null_space_rates",
    "project_state",
    "slip_velocities",
    "state_rate",
    "wheel_omegas",
]

#: Rates larger than this times the inputs flag a near-singular no-slip system.
_RATE_LIMIT = 1e6
_EYE3 = np.eye(3)


def holonomic_residuals(geom: WMR3Geometry, ground: Surface, x: ArrayLike) -> Vec:
    """The 18 holonomic residuals: per wheel C(q) - C(chain) (m) and the
    skew part of R(q)^T R(chain) (rad, small-angle), in that order.
    """
    x = check_state(x)
    cgs = [wheel_contact_geometry(geom, ground, x[IX.q(i)]) for i in range(3)]
    return holonomic_from(chain_wheel_pose(geom, x), cgs)


def holonomic_from(ch: Sequence[WheelGeometry], cgs: Sequence[ContactGeometry]) -> Vec:
    """:func:`holonomic_residuals` from the chain poses and contact geometries of a state."""
    r = np.empty(18)
    for i in range(3):
        cg = cgs[i]
        r[6 * i : 6 * i + 3] = cg.C - ch[i].C_chain
        r[6 * i + 3 : 6 * i + 6] = vee_skew(cg.R.T @ ch[i].R_chain)
    return r


def distance_residuals(geom: WMR3Geometry, ground: Surface, x: ArrayLike) -> Vec:
    """The lecture's constraints |C_i - C_j| - l_ij (m), C_i from contact coordinates only."""
    x = check_state(x)
    return distance_from(geom, [wheel_contact_geometry(geom, ground, x[IX.q(i)]) for i in range(3)])


def distance_from(geom: WMR3Geometry, cgs: Sequence[ContactGeometry]) -> Vec:
    """:func:`distance_residuals` from the contact geometries of a state."""
    C = [cg.C for cg in cgs]
    d = np.array(
        [np.linalg.norm(C[0] - C[1]), np.linalg.norm(C[1] - C[2]), np.linalg.norm(C[2] - C[0])]
    )
    return d - geom.distances


def max_position_residual(holonomic: ArrayLike, distance: ArrayLike) -> float:
    """Largest position residual (m) of one or more samples: the wheel-centre position
    residuals of :func:`holonomic_residuals` (18 a sample) and the distance residuals."""
    pos = np.asarray(holonomic, dtype=float).reshape(-1, 3, 6)[:, :, :3]
    return float(max(np.max(np.abs(pos)), np.max(np.abs(distance))))


# ----------------------------------------------------------------------------- rates


def constraint_matrix(x: Vec, ch: list[WheelGeometry], P: Sequence[Vec]) -> Vec:
    """A (9 x 12): velocity of each wheel's material point at P_i, linear in s.

    Rows 3i..3i+2 (wheel i): the platform translation (identity), omega_p x (P_i - p)
    with omega_p = E (gamma', beta', alpha') (column j: E_j x (P_i - p)), and each joint
    axis a_j x (P_i - C_i) in that joint's column. Scalar code, one array at the end."""
    xl = x[0:5].tolist()
    p0, p1, p2 = xl[0], xl[1], xl[2]
    cg, sg, cb, sb = math.cos(xl[3]), math.sin(xl[3]), math.cos(xl[4]), math.sin(xl[4])
    # the columns of E (euler_rate_matrix)
    cols_e = ((0.0, 0.0, 1.0), (-sg, cg, 0.0), (cb * cg, cb * sg, -sb))
    rows = []
    for i in range(3):
        q0, q1, q2 = P[i].tolist()
        c0, c1, c2 = ch[i].C_chain.tolist()
        (a00, a01, a02), (a10, a11, a12) = ch[i].axes.tolist()
        r0, r1, r2 = q0 - p0, q1 - p1, q2 - p2
        d0, d1, d2 = q0 - c0, q1 - c1, q2 - c2
        # E_j x r for the three Euler-rate columns
        e = [(e1 * r2 - e2 * r1, e2 * r0 - e0 * r2, e0 * r1 - e1 * r0) for e0, e1, e2 in cols_e]
        j0 = (a01 * d2 - a02 * d1, a02 * d0 - a00 * d2, a00 * d1 - a01 * d0)
        j1 = (a11 * d2 - a12 * d1, a12 * d0 - a10 * d2, a10 * d1 - a11 * d0)
        k0, k1 = IX.joints(i)
        for c in range(3):
            row = [0.0] * 12
            row[c] = 1.0
            row[3], row[4], row[5] = e[0][c], e[1][c], e[2][c]
            row[k0], row[k1] = j0[c], j1[c]
            rows.append(row)
    return np.array(rows)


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
    x = check_state(x)
    ch = chain_wheel_pose(geom, x)
    P = ground_points(ground, x)
    return _solve_rates(constraint_matrix(x, ch, P), known, values)


_UNK = np.array([j for j in range(12) if j not in ACTUATED])
_ACT = np.array(ACTUATED)


def null_space_rates(A: Vec) -> Vec:
    """N (12 x 3): body rates s = N u for unit actuated rates u (no slip, A N = 0)."""
    N = np.zeros((12, 3))
    N[_ACT, :] = _EYE3
    try:
        N[_UNK, :] = np.linalg.solve(A[:, _UNK], -A[:, _ACT])
    except np.linalg.LinAlgError as exc:
        raise SingularGeometryError(
            "no-slip rate system is singular (e.g. the front wheel steered by 90 degrees)"
        ) from exc
    return N


def wheel_omegas(x: Vec, s: Vec, ch: list[WheelGeometry]) -> list[Vec]:
    """Angular velocity (rad/s, {0}) of each wheel for body rates s."""
    E = euler_rate_matrix(x[3], x[4])
    wp = E @ s[3:6]
    out = []
    for i in range(3):
        cols = IX.joints(i)
        w = wp + ch[i].axes[0] * s[cols[0]] + ch[i].axes[1] * s[cols[1]]
        out.append(w)
    return out


def _solve2(a00: float, a01: float, a10: float, a11: float, b0: float, b1: float
            ) -> tuple[float, float] | None:
    """The 2x2 solve of :func:`wmr_models.contact.contact_rates` in floats (None where
    that function's singularity test fails: the caller then lets it raise)."""
    det = a00 * a11 - a01 * a10
    if abs(det) <= SINGULAR_TOL * max(a00 * a00 + a01 * a01 + a10 * a10 + a11 * a11, 1e-300):
        return None
    return (a11 * b0 - a01 * b1) / det, (a00 * b1 - a10 * b0) / det


def rolling_rates_scalar(forms_w: Forms, forms_g: Forms, psi: float, omega: Vec) -> list[float]:
    """:func:`wmr_models.contact.rolling_rates` (pure rolling, wheel = surface 1) in floats:
    (u_w', v_w', u_g', v_g', psi'), equal to it to rounding (tested); a singular contact
    raises its error."""
    m1, k1, t1 = (np.asarray(f).ravel().tolist() for f in forms_w)
    m2, k2, t2 = (np.asarray(f).ravel().tolist() for f in forms_g)
    c, sn = math.cos(psi), math.sin(psi)
    # K* = R K2 R^T with R = [[c, -s], [-s, -c]]
    q00, q01, q10, q11 = c * k2[0] - sn * k2[2], c * k2[1] - sn * k2[3], \
        -sn * k2[0] - c * k2[2], -sn * k2[1] - c * k2[3]
    s00, s01 = q00 * c - q01 * sn, -q00 * sn - q01 * c
    s10, s11 = q10 * c - q11 * sn, -q10 * sn - q11 * c
    w0, w1, w2 = (float(v) for v in omega)
    a = _solve2(k1[0] + s00, k1[1] + s01, k1[2] + s10, k1[3] + s11, -w1, w0)
    if a is not None:
        b = (c * a[0] - sn * a[1], -sn * a[0] - c * a[1])
        d1 = _solve2(m1[0], m1[1], m1[2], m1[3], a[0], a[1])
        d2 = _solve2(m2[0], m2[1], m2[2], m2[3], b[0], b[1])
        if d1 is not None and d2 is not None:
            dpsi = w2 + (t1[0] * a[0] + t1[1] * a[1]) + (t2[0] * b[0] + t2[1] * b[1])
            return [d1[0], d1[1], d2[0], d2[1], dpsi]
    return rolling_rates(forms_w, forms_g, psi, omega).as_array().tolist()  # raises


def contact_rates(
    geom: WMR3Geometry, ground: Surface, x: Vec, s: Vec, ch: list[WheelGeometry],
    cgs: Sequence[ContactGeometry],
) -> Vec:
    """The 15 contact-coordinate rates (Montana's pure rolling) for body rates s.

    Each wheel's angular velocity (:func:`wheel_omegas`) in its contact frame C_l1,
    scalar code."""
    sl = s.tolist()
    cg_, sg_, cb, sb = math.cos(x[3]), math.sin(x[3]), math.cos(x[4]), math.sin(x[4])
    gd, bd, ad = sl[3], sl[4], sl[5]
    wp = (-sg_ * bd + cb * cg_ * ad, cg_ * bd + cb * sg_ * ad, gd - sb * ad)
    qd = []
    for i in range(3):
        cg = cgs[i]
        c0, c1 = IX.joints(i)
        (a00, a01, a02), (a10, a11, a12) = ch[i].axes.tolist()
        k0, k1 = sl[c0], sl[c1]
        w = (wp[0] + a00 * k0 + a10 * k1, wp[1] + a01 * k0 + a11 * k1,
             wp[2] + a02 * k0 + a12 * k1)
        R = cg.R02.tolist()
        om = [R[0][k] * w[0] + R[1][k] * w[1] + R[2][k] * w[2] for k in range(3)]
        qd += rolling_rates_scalar(cg.forms_w, cg.forms_g, float(x[IX.psi(i)]), om)
    return np.array(qd)


def state_rate(
    geom: WMR3Geometry,
    ground: Surface,
    x: ArrayLike,
    values: ArrayLike,
    known: Sequence[int] = ACTUATED,
) -> Vec:
    """x' (27,) for given driven rates (see :func:`body_rates`)."""
    x = check_state(x)
    ch = chain_wheel_pose(geom, x)
    cgs = [wheel_contact_geometry(geom, ground, x[IX.q(i)]) for i in range(3)]
    return state_rate_from(geom, ground, x, values, ch, cgs, known)


def state_rate_from(geom: WMR3Geometry, ground: Surface, x: Vec, values: ArrayLike,
                    ch: list[WheelGeometry], cgs: Sequence[ContactGeometry],
                    known: Sequence[int] = ACTUATED) -> Vec:
    """:func:`state_rate` from the chain poses and contact geometries of x."""
    s = _solve_rates(constraint_matrix(x, ch, [c.P for c in cgs]), known, values)
    return np.concatenate((s, contact_rates(geom, ground, x, s, ch, cgs)))


def slip_velocities(geom: WMR3Geometry, ground: Surface, x: ArrayLike, xdot: ArrayLike) -> Vec:
    """(3, 3) velocity (m/s, {0}) of each wheel's material point at its ground contact point.

    Independent check: the chain pose (platform + joints) is differentiated
    numerically along x' and evaluated at f_g(u_gi, v_gi).
    """
    x = check_state(x)
    xd = np.asarray(xdot, dtype=float)

    def poses(z: Vec) -> Vec:
        T = np.zeros((3, 4, 4))
        T[:, 3, 3] = 1.0
        _, T[:, :3, :3], T[:, :3, 3] = chain_arrays(geom, z)
        return T

    # Only the body coordinates enter the chain; differentiate along them (all three
    # wheels' poses in one difference: the same steps as one wheel at a time).
    T = poses(x)
    Td = pose_rate(poses, x, xd)
    # twist_from_pose_rate of each wheel, the three at once
    R, Rd = T[:, :3, :3], Td[:, :3, :3]
    W = Rd @ R.transpose(0, 2, 1)
    W = 0.5 * (W - W.transpose(0, 2, 1))
    w = np.stack((W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]), axis=1)
    P = np.array([ground.point(*x[IX.ground(i)]) for i in range(3)])
    return Td[:, :3, 3] + np.cross(w, P - T[:, :3, 3])


# ----------------------------------------------------------------------------- consistent states



def _initial_guess(geom: WMR3Geometry, ground: Surface, x_body: Vec) -> Vec:
    """Contact coordinates near the chain pose of x_body (platform z, beta, alpha guessed)."""
    x = np.zeros(N_STATE)
    x[:12] = x_body
    ch = chain_wheel_pose(geom, x)
    for i in range(3):
        u, v = _ground_params_below(ground, ch[i].C_chain)
        # The wheel spun by theta about x_w: its lowest point is at v_w = 3 pi/2 - theta.
        v_w = 1.5 * math.pi - x[6 + i]
        _, Ew, _ = torus_frame_forms(geom, math.pi / 2, v_w)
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
        k = IX.psi(i)
        x[k] = math.atan2(math.sin(x[k]), math.cos(x[k]))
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
    x = check_state(x).copy()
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
