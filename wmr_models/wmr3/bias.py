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


def _cross(a: Vec, b: Vec) -> Vec:
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def _euler_rates(x: Vec, s: Vec) -> tuple[Vec, Vec]:
    """(omega_p, (dE/dt)|_s s_e): the platform's angular velocity and the rate of
    E(gamma, beta) s_e at fixed s_e = (gamma', beta', alpha')."""
    cg, sg, cb, sb = math.cos(x[3]), math.sin(x[3]), math.cos(x[4]), math.sin(x[4])
    gd, bd, ad = float(s[3]), float(s[4]), float(s[5])
    wp = np.array([-sg * bd + cb * cg * ad, cg * bd + cb * sg * ad, gd - sb * ad])
    # dE/dgamma gamma' + dE/dbeta beta', times s_e
    wpd = np.array(
        [
            -cg * gd * bd + (-cb * sg * gd - sb * cg * bd) * ad,
            -sg * gd * bd + (cb * cg * gd - sb * sg * bd) * ad,
            -cb * bd * ad,
        ]
    )
    return wp, wpd


def bias_accelerations(
    x: Vec, s: Vec, xdot: Vec, ch: Sequence[WheelGeometry], P: Sequence[Vec],
    ground_tangents: Sequence[tuple[Vec, Vec]], A: Vec,
) -> tuple[Vec, Vec]:
    """(a^0, alpha^0), each (5, 3), of the bodies (platform, wheels 1-3, steering link).

    ``x`` (27,), body rates ``s`` (12,), ``xdot`` (27,) with ``xdot[:12] = s``;
    ``ch`` the chain poses, ``P`` the ground contact points, ``ground_tangents`` the
    terrain's (f_u, f_v) there, ``A`` the 9 x 12 no-slip matrix, all at x.
    """
    p, v0 = x[0:3], s[0:3]
    wp, wpd = _euler_rates(x, s)
    axes, rates = [], []
    Dc = np.empty(9)
    for i in range(3):
        c0, c1 = IX.joints(i)
        a0, a1 = ch[i].axes[0], ch[i].axes[1]
        # the tilt / steering axis turns with the platform, the spin axis with that link
        a0d = _cross(wp, a0)
        a1d = _cross(wp + a0 * s[c0], a1)
        axes.append((a0, a1))
        rates.append((a0d, a1d))
        C = ch[i].C_chain
        Cd = v0 + _cross(wp, C - p)
        gu, gv = ground_tangents[i]
        j = 12 + 5 * i
        Pd = gu * xdot[j + 2] + gv * xdot[j + 3]
        rP, rC = P[i] - p, P[i] - C
        Dc[3 * i : 3 * i + 3] = (
            _cross(wpd, rP) + _cross(wp, Pd - v0)
            + s[c0] * (_cross(a0d, rC) + _cross(a0, Pd - Cd))
            + s[c1] * (_cross(a1d, rC) + _cross(a1, Pd - Cd))
        )
    sd = np.zeros(12)
    try:
        sd[_UNACT] = np.linalg.solve(A[:, _UNACT], -Dc)
    except np.linalg.LinAlgError as exc:
        raise SingularGeometryError(
            "no-slip rate system is singular (e.g. the front wheel steered by 90 degrees)"
        ) from exc
    cg, sg, cb, sb = math.cos(x[3]), math.sin(x[3]), math.cos(x[4]), math.sin(x[4])
    E = np.array([[0.0, -sg, cb * cg], [0.0, cg, cb * sg], [1.0, 0.0, -sb]])
    alp = wpd + E @ sd[3:6]  # the platform's angular acceleration at fixed u
    a, al = np.empty((5, 3)), np.empty((5, 3))
    a[0], al[0] = sd[0:3], alp
    for i in range(3):
        c0, c1 = IX.joints(i)
        (a0, a1), (a0d, a1d) = axes[i], rates[i]
        d = ch[i].C_chain - p
        a[1 + i] = sd[0:3] + _cross(alp, d) + _cross(wp, _cross(wp, d))
        al[1 + i] = alp + a0d * s[c0] + a1d * s[c1] + a0 * sd[c0] + a1 * sd[c1]
    a[4] = a[3]
    al[4] = alp + rates[2][0] * s[11] + axes[2][0] * sd[11]
    return a, al
