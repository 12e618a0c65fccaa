"""Bias accelerations of the no-slip robot in closed form: d/dt (v_b, omega_b) at fixed u.

With the body rates s = N(x) u, each body's velocity is linear in s:
v_b = J_b(x) s, omega_b = W_b(x) s (:mod:`wmr_models.wmr3.dynamics`). Along the
motion at fixed actuated rates u,

    a_b^0 = (dJ_b/dt)|_s s + J_b s',    alpha_b^0 = (dW_b/dt)|_s s + W_b s',

where s' (zero in the actuated entries) follows from differentiating the no-slip
constraints A(x) s = 0: A_unk s'_unk = -(dA/dt)|_s s. Every term at fixed s is a
rate of the geometry: the platform's Euler-rate matrix E(gamma, beta) changes with
gamma' and beta'; a joint axis fixed in a body turns with that body's angular
velocity (tilt and steering axes with the platform, each spin axis with its tilt
or steering link); the wheel centres move with the platform (C' = p' + omega_p x
(C - p)); the ground contact points move along the terrain,
P' = f_u u_g' + f_v v_g'. A row block of A s is the velocity of wheel i's
material point at P_i: c_i = p' + omega_p x (P_i - p) + sum_j s_j a_j x (P_i - C_i).

This replaces central differences of the velocities along x' (error O(h^2), two
more no-slip solves); the two agree to the differences' truncation and rounding
(tests/test_wmr3_bias.py).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from wmr_models.errors import SingularGeometryError
from wmr_models.wmr3.geometry import ACTUATED, IX, Vec, WheelGeometry

__all__ = ["bias_accelerations"]

_UNACT = [j for j in range(12) if j not in ACTUATED]


def _cross(a: Sequence[float], b: Sequence[float]) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _add(*vs: Sequence[float]) -> tuple[float, float, float]:
    x = y = z = 0.0
    for v in vs:
        x += v[0]
        y += v[1]
        z += v[2]
    return (x, y, z)


def _sub(a: Sequence[float], b: Sequence[float]) -> tuple[float, float, float]:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _mul(k: float, a: Sequence[float]) -> tuple[float, float, float]:
    return (k * a[0], k * a[1], k * a[2])


def _euler(x: Sequence[float], s: Sequence[float]) -> tuple[tuple, tuple, tuple]:
    """(E as rows, omega_p = E s_e, (dE/dt)|_s s_e) for s_e = (gamma', beta', alpha')."""
    cg, sg, cb, sb = math.cos(x[3]), math.sin(x[3]), math.cos(x[4]), math.sin(x[4])
    gd, bd, ad = s[3], s[4], s[5]
    E = ((0.0, -sg, cb * cg), (0.0, cg, cb * sg), (1.0, 0.0, -sb))
    wp = (-sg * bd + cb * cg * ad, cg * bd + cb * sg * ad, gd - sb * ad)
    # dE/dgamma gamma' + dE/dbeta beta', times s_e
    wpd = (
        -cg * gd * bd + (-cb * sg * gd - sb * cg * bd) * ad,
        -sg * gd * bd + (cb * cg * gd - sb * sg * bd) * ad,
        -cb * bd * ad,
    )
    return E, wp, wpd


def bias_accelerations(
    x: Vec, s: Vec, xdot: Vec, ch: Sequence[WheelGeometry], P: Sequence[Vec],
    ground_tangents: Sequence[tuple[Vec, Vec]], A: Vec,
) -> tuple[Vec, Vec]:
    """(a^0, alpha^0), each (5, 3), of the bodies (platform, wheels 1-3, steering link).

    ``x`` (27,), body rates ``s`` (12,), ``xdot`` (27,) with ``xdot[:12] = s``;
    ``ch`` the chain poses, ``P`` the ground contact points, ``ground_tangents`` the
    terrain's (f_u, f_v) there, ``A`` the 9 x 12 no-slip matrix, all at x. Scalar
    code (3-vectors as float tuples); one 9 x 9 solve.
    """
    xl, sl, xd = x.tolist(), s.tolist(), xdot.tolist()
    p0, p1, p2 = xl[0:3]
    v00, v01, v02 = sl[0:3]
    E, (w0, w1, w2), (q0, q1, q2) = _euler(xl, sl)  # E, omega_p, (dE/dt) s_e
    geo = []
    Dc: list[float] = []
    for i in range(3):
        c0, c1 = IX.joints(i)
        (a00, a01, a02), (a10, a11, a12) = ch[i].axes.tolist()
        C0, C1, C2 = ch[i].C_chain.tolist()
        k0, k1 = sl[c0], sl[c1]
        # the tilt / steering axis turns with the platform, the spin axis with that link
        b00, b01, b02 = w1 * a02 - w2 * a01, w2 * a00 - w0 * a02, w0 * a01 - w1 * a00
        l0, l1, l2 = w0 + k0 * a00, w1 + k0 * a01, w2 + k0 * a02
        b10, b11, b12 = l1 * a12 - l2 * a11, l2 * a10 - l0 * a12, l0 * a11 - l1 * a10
        d0, d1, d2 = C0 - p0, C1 - p1, C2 - p2
        Cd0 = v00 + (w1 * d2 - w2 * d1)
        Cd1 = v01 + (w2 * d0 - w0 * d2)
        Cd2 = v02 + (w0 * d1 - w1 * d0)
        (gu0, gu1, gu2), (gv0, gv1, gv2) = (t.tolist() for t in ground_tangents[i])
        j = 12 + 5 * i
        ud, vd = xd[j + 2], xd[j + 3]
        Pd0, Pd1, Pd2 = ud * gu0 + vd * gv0, ud * gu1 + vd * gv1, ud * gu2 + vd * gv2
        P0, P1, P2 = P[i].tolist()
        r0, r1, r2 = P0 - p0, P1 - p1, P2 - p2  # P - p
        e0, e1, e2 = P0 - C0, P1 - C1, P2 - C2  # P - C
        f0, f1, f2 = Pd0 - v00, Pd1 - v01, Pd2 - v02  # P' - p'
        g0, g1, g2 = Pd0 - Cd0, Pd1 - Cd1, Pd2 - Cd2  # P' - C'
        # (dA/dt)|_s s, rows of wheel i: omega_p' x rP + omega_p x (P' - p')
        #   + s_c0 (a0' x rC + a0 x (P' - C')) + s_c1 (a1' x rC + a1 x (P' - C'))
        Dc += (
            (q1 * r2 - q2 * r1) + (w1 * f2 - w2 * f1)
            + k0 * ((b01 * e2 - b02 * e1) + (a01 * g2 - a02 * g1))
            + k1 * ((b11 * e2 - b12 * e1) + (a11 * g2 - a12 * g1)),
            (q2 * r0 - q0 * r2) + (w2 * f0 - w0 * f2)
            + k0 * ((b02 * e0 - b00 * e2) + (a02 * g0 - a00 * g2))
            + k1 * ((b12 * e0 - b10 * e2) + (a12 * g0 - a10 * g2)),
            (q0 * r1 - q1 * r0) + (w0 * f1 - w1 * f0)
            + k0 * ((b00 * e1 - b01 * e0) + (a00 * g1 - a01 * g0))
            + k1 * ((b10 * e1 - b11 * e0) + (a10 * g1 - a11 * g0)),
        )
        geo.append((c0, c1, (a00, a01, a02), (a10, a11, a12), (b00, b01, b02),
                    (b10, b11, b12), (d0, d1, d2)))
    try:
        sol = np.linalg.solve(A[:, _UNACT], -np.array(Dc)).tolist()
    except np.linalg.LinAlgError as exc:
        raise SingularGeometryError(
            "no-slip rate system is singular (e.g. the front wheel steered by 90 degrees)"
        ) from exc
    sd = [0.0] * 12
    for k, j in enumerate(_UNACT):
        sd[j] = sol[k]
    wp, wpd = (w0, w1, w2), (q0, q1, q2)
    # the platform's angular acceleration at fixed u
    alp = tuple(wpd[r] + E[r][0] * sd[3] + E[r][1] * sd[4] + E[r][2] * sd[5] for r in range(3))
    a, al = [tuple(sd[0:3])], [alp]
    wheel_al = []
    for c0, c1, a0, a1, a0d, a1d, d in geo:
        a.append(_add(sd[0:3], _cross(alp, d), _cross(wp, _cross(wp, d))))
        wheel_al.append(_add(alp, _mul(sl[c0], a0d), _mul(sl[c1], a1d), _mul(sd[c0], a0),
                             _mul(sd[c1], a1)))
    al += wheel_al
    a.append(a[3])
    a0f, a0fd = geo[2][2], geo[2][4]
    al.append(_add(alp, _mul(sl[11], a0fd), _mul(sd[11], a0f)))
    return np.array(a), np.array(al)
