"""Fast right-hand side of the monolithic compliant robot (:mod:`wmr_models.wmr3_compliant`).

The same model as :func:`wmr_models.wmr3_compliant.wheel_loads` +
:func:`wmr_models.wmr3_platform.evaluate_platform` (tested equal to 1e-9),
written for speed:

* the platform's Jacobians J_b, W_b (5 bodies x 3 x 12) are built once per
  evaluation with batched numpy and the mass matrix and generalised forces
  are two (15 x 12) products each; the wheel inertias use their symmetry
  about the axle (I = I_d 1 + (I_a - I_d) a a^T), so no wheel rotation matrix
  is formed; nothing the integrator does not need (CoM, net load) is computed;
* the contact point is found in scalar arithmetic: in closed form on a
  :class:`~wmr_models.surfaces.Plane` (the foot of the tube-circle point Q on
  the plane), by Newton in the ground (x, y) on a
  :class:`~wmr_models.surfaces.GraphSurface` (residual: the graph tangents
  (1, 0, h_x), (0, 1, h_y) normal to Q(n) - P, the same common-normal root as
  :func:`~wmr_models.compliant_contact.torus_contact_point`; exact Jacobian
  from h's second derivatives), warm-started from the previous evaluation, so
  usually two terrain evaluations per wheel (one when the warm start is
  already within ``newton_tol``); any other surface falls back to
  :func:`~wmr_models.compliant_contact.torus_contact_point`.

``newton_tol`` (m): the Newton step below which the point is accepted. The
gap is stationary in the point's position (the common normal is an extremal
distance), so a point error e changes the gap by O(kappa e^2) and the force
direction by O(kappa e): 1e-9 m is far below what rtol 1e-6 resolves; the
reference (rtol 1e-9) uses 1e-13 m, as the contact module.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from wmr_models.compliant_contact import axle_normal_part, graph_newton, torus_contact_point
from wmr_models.errors import SingularGeometryError
from wmr_models.surfaces import GraphSurface, Plane, Surface
from wmr_models.traction import combined_slip_traction

__all__ = ["CompliantRHS"]

Vec = NDArray[np.float64]


def _cross_rows(a: Vec, b: Vec) -> Vec:
    """Row-wise a x b of (n, 3) arrays."""
    c = np.empty_like(a)
    c[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    c[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    c[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return c


class CompliantRHS:
    """``rhs(t, Y)`` of the compliant robot (Y = platform state (24,) + 4 quadratures).

    ``model``: a :class:`~wmr_models.wmr3_compliant.CompliantModel`; ``torques``:
    (t, X) -> 3 torques (N m). ``nfev`` counts the evaluations.
    """

    def __init__(self, model, ground: Surface, torques, newton_tol: float = 1e-9) -> None:
        geom, ine = model.geom, model.inertia
        w = geom.wheel
        self.model, self.ground, self.torques = model, ground, torques
        self.tol = float(newton_tol)
        self.r1, self.r2, self.r = w.r1, w.r2, model.r_ref
        self.k_n, self.c_n = model.law.k_n, model.law.c_n
        self.curve, self.v_eps = model.curve, model.v_eps
        self.B = geom.attachments
        self.m = np.array([ine.platform_mass, w.mass, w.mass, w.mass, 0.0])
        Iw = w.inertia
        self.Ia, self.Id = float(Iw[0, 0]), float(Iw[1, 1])
        self.Ip = ine.plate_inertia(geom)
        self.Js = ine.steering_inertia
        self.rotor = np.asarray(ine.rotor_inertias, dtype=float)
        self.k_s, self.c_s, self.c_st = ine.tilt_stiffness, ine.tilt_damping, ine.steering_damping
        self.g = np.array([0.0, 0.0, -ine.gravity])
        self.guess: list = [None, None, None]
        self.nfev = 0
        if isinstance(ground, Plane):
            nrm = np.cross(ground.e1, ground.e2)
            self._plane = (ground.origin.copy(), nrm / np.linalg.norm(nrm))
        else:
            self._plane = None
        self._graph = isinstance(ground, GraphSurface)

    # ------------------------------------------------------------------ platform

    def kinematics(self, q: Vec, s: Vec):
        """(J (15, 12), W (15, 12), a0, al0, I0, pos, axle, v, w): the body Jacobians, bias
        accelerations, inertias, positions, axles and velocities of
        :class:`~wmr_models.wmr3_platform.PlatformKinematics`."""
        cg, sg = math.cos(q[3]), math.sin(q[3])
        cb, sb = math.cos(q[4]), math.sin(q[4])
        ca, sa = math.cos(q[5]), math.sin(q[5])
        Rp = np.array([[cg * cb, cg * sb * sa - sg * ca, cg * sb * ca + sg * sa],
                       [sg * cb, sg * sb * sa + cg * ca, sg * sb * ca - cg * sa],
                       [-sb, cb * sa, cb * ca]])  # fmt: skip
        gd, bd = s[3], s[4]
        E = np.array([[0.0, -sg, cb * cg], [0.0, cg, cb * sg], [1.0, 0.0, -sb]])
        Ed = np.array([[0.0, -cg * gd, -sb * cg * bd - cb * sg * gd],
                       [0.0, -sg * gd, -sb * sg * bd + cb * cg * gd],
                       [0.0, 0.0, -cb * bd]])  # fmt: skip
        wp = E @ s[3:6]
        alp = Ed @ s[3:6]
        xp, zp = Rp[:, 0], Rp[:, 2]
        d1, d2, ph = q[9], q[10], q[11]
        axle = np.array([[0.0, -math.cos(d1), -math.sin(d1)], [0.0, -math.cos(d2), -math.sin(d2)],
                         [math.sin(ph), -math.cos(ph), 0.0]]) @ Rp.T  # fmt: skip
        rho = np.zeros((5, 3))
        rho[1:4] = self.B @ Rp.T
        rho[4] = rho[3]
        pos = rho + q[0:3]
        S = np.zeros((5, 3, 3))
        S[:, 0, 1], S[:, 0, 2], S[:, 1, 2] = -rho[:, 2], rho[:, 1], -rho[:, 0]
        S[:, 1, 0], S[:, 2, 0], S[:, 2, 1] = rho[:, 2], -rho[:, 1], rho[:, 0]
        J = np.zeros((5, 3, 12))
        J[:, 0, 0] = J[:, 1, 1] = J[:, 2, 2] = 1.0
        J[:, :, 3:6] = -S @ E
        W = np.zeros((5, 3, 12))
        W[:, :, 3:6] = E
        W[1, :, 9], W[1, :, 6] = xp, axle[0]
        W[2, :, 10], W[2, :, 7] = xp, axle[1]
        W[3, :, 11], W[3, :, 8] = zp, axle[2]
        W[4, :, 11] = zp
        wpr = np.tile(wp, (5, 1))
        a0 = _cross_rows(np.tile(alp, (5, 1)), rho) + _cross_rows(wpr, _cross_rows(wpr, rho))
        jax = np.array([xp, xp, zp])
        sj = np.array([s[9], s[10], s[11]])
        ss = np.array([s[6], s[7], s[8]])
        w3 = wpr[:3]
        al0 = np.tile(alp, (5, 1))
        al0[1:4] += (sj[:, None] * _cross_rows(w3, jax)
                     + ss[:, None] * _cross_rows(w3 + sj[:, None] * jax, axle))
        al0[4] += s[11] * _cross_rows(wp[None], zp[None])[0]
        I0 = np.empty((5, 3, 3))
        I0[0] = Rp @ self.Ip @ Rp.T
        I0[1:4] = self.Id * np.eye(3) + (self.Ia - self.Id) * axle[:, :, None] * axle[:, None, :]
        I0[4] = 0.5 * self.Js * (np.eye(3) + np.outer(zp, zp))
        J2, W2 = J.reshape(15, 12), W.reshape(15, 12)
        v = (J2 @ s).reshape(5, 3)
        w = (W2 @ s).reshape(5, 3)
        return J2, W2, a0, al0, I0, pos, axle, v, w

    def accelerations(self, q: Vec, s: Vec, tau: Vec, F: Vec, P: Vec, kin=None) -> Vec:
        """s' (12,) for torques tau (3,), contact forces F (3, 3) at points P (3, 3)."""
        J2, W2, a0, al0, I0, pos, _, v, w = self.kinematics(q, s) if kin is None else kin
        m = self.m
        I0W = (I0 @ W2.reshape(5, 3, 12)).reshape(15, 12)
        M = (J2 * np.repeat(m, 3)[:, None]).T @ J2 + W2.T @ I0W
        M[6, 6] += self.rotor[0]
        M[7, 7] += self.rotor[1]
        M[11, 11] += self.rotor[2]
        Ft = m[:, None] * (self.g - a0)
        Ft[1:4] += F
        Iw = np.einsum("bij,bj->bi", I0, w)
        Mt = -(np.einsum("bij,bj->bi", I0, al0) + _cross_rows(w, Iw))
        Mt[1:4] += _cross_rows(P - pos[1:4], F)
        f = J2.T @ Ft.reshape(15) + W2.T @ Mt.reshape(15)
        f[6] += tau[0]
        f[7] += tau[1]
        f[11] += tau[2] - self.c_st * s[11]
        f[9] -= self.k_s * q[9] + self.c_s * s[9]
        f[10] -= self.k_s * q[10] + self.c_s * s[10]
        return np.linalg.solve(M, f)

    # ------------------------------------------------------------------ contact

    def _graph_point(self, i: int, c: Vec, a: Vec):
        """(P, n, d) of wheel i on a terrain graph: Newton in the ground (x, y)
        (:func:`~wmr_models.compliant_contact.graph_newton` from the last point, at this
        right-hand side's ``newton_tol``)."""
        g = self.guess[i]
        x, y = (float(c[0]), float(c[1])) if g is None else (float(g[0]), float(g[1]))
        _, self.guess[i], P, n, d = graph_newton(self.ground, c, a, self.r2, x, y, self.tol)
        return P, n, d

    def _point(self, i: int, c: Vec, a: Vec):
        if self._plane is not None:
            o, n = self._plane
            *e, ne = axle_normal_part(*(float(v) for v in n), *(float(v) for v in a))
            Q = c - (self.r2 / ne) * np.array(e)
            hq = float(n @ (Q - o))
            return Q - hq * n, n, hq * n
        if self._graph:
            try:
                P, n, d = self._graph_point(i, c, a)
                return np.array(P), np.array(n), np.array(d)
            except SingularGeometryError:
                if self.guess[i] is None:
                    raise
                self.guess[i] = None  # retry from the centre's (x, y), as the contact module
                P, n, d = self._graph_point(i, c, a)
                return np.array(P), np.array(n), np.array(d)
        cp = torus_contact_point(self.r1, self.r2, self.ground, c, a, self.guess[i])
        self.guess[i] = cp.uv
        return cp.p, cp.n, cp.p_wheel + self.r1 * cp.n - cp.p

    def contacts(self, pos: Vec, axle: Vec, v: Vec, w: Vec):
        """(F (3, 3), P (3, 3), D_n, D_f) at the wheel kinematics (rows = wheels);
        the contact normals are left in ``normals`` (3, 3)."""
        F, Pm, Nm = np.empty((3, 3)), np.empty((3, 3)), np.empty((3, 3))
        D_n = D_f = 0.0
        r = self.r
        for i in range(3):
            c, a = pos[1 + i], axle[i]
            P, n, d = self._point(i, c, a)
            gap = float(n @ d) - self.r1
            t = np.array([n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2],
                          n[0] * a[1] - n[1] * a[0]])  # fmt: skip
            t /= math.sqrt(float(t @ t))
            lat = np.array([t[1] * n[2] - t[2] * n[1], t[2] * n[0] - t[0] * n[2],
                            t[0] * n[1] - t[1] * n[0]])  # fmt: skip
            rp = P - c
            wi = w[1 + i]
            spin = np.array([wi[1] * rp[2] - wi[2] * rp[1], wi[2] * rp[0] - wi[0] * rp[2],
                             wi[0] * rp[1] - wi[1] * rp[0]])  # fmt: skip
            vm = v[1 + i] + spin
            rate = float(vm @ n)
            v_long = float(v[1 + i] @ t)
            vsl, vlat = float(vm @ t), float(vm @ lat)
            N = 0.0
            if gap < 0.0:
                N = max(0.0, -self.k_n * gap - self.c_n * rate)
                D_n += (N + self.k_n * gap) * (-rate)
            Ft, Fl, *_ = combined_slip_traction(self.curve, (v_long - vsl) / r, v_long, vlat, N,
                                                r, self.v_eps)  # fmt: skip
            F[i] = N * n + Ft * t + Fl * lat
            Pm[i], Nm[i] = P, n
            D_f -= Ft * vsl + Fl * vlat
        self.normals = Nm
        return F, Pm, D_n, D_f

    # ------------------------------------------------------------------ ODE

    def __call__(self, t: float, Y: Vec) -> Vec:
        self.nfev += 1
        q, s = Y[:12], Y[12:24]
        tau = np.asarray(self.torques(t, Y[:24]), dtype=float).reshape(3)
        kin = self.kinematics(q, s)
        F, P, D_n, D_f = self.contacts(kin[5], kin[6], kin[7], kin[8])
        sdot = self.accelerations(q, s, tau, F, P, kin)
        act = tau[0] * s[6] + tau[1] * s[7] + tau[2] * s[11]
        dj = self.c_s * (s[9] * s[9] + s[10] * s[10]) + self.c_st * s[11] * s[11]
        out = np.empty(28)
        out[:12] = s
        out[12:24] = sdot
        out[24], out[25], out[26], out[27] = act, dj, D_n, D_f
        return out
