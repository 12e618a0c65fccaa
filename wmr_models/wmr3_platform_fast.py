"""The platform's kinematics, mass matrix and generalised forces in scalar arithmetic.

The same quantities as :class:`wmr_models.wmr3_platform.PlatformKinematics` and
:func:`wmr_models.wmr3_platform.mass_and_forces` (tested equal to 1e-12 in
tests/test_compliant_coupling.py), written for the linearised coupling's many
evaluations per step (:mod:`wmr_models.compliant_coupling`): 3-vectors are tuples
of floats and the matrices are built on the structure of the Jacobians.

The bodies' Jacobians are J_b = [1, -[rho_b]x E, 0] (wheel centres; platform
rho = 0) and W_b = [0, E, u_j e_j^T ...] (platform: none; wheel i: its joint
axis u (tilt x_p or steering z_p) and spin axis a; steering link: z_p), so with
the composite inertia about the centroid

    I_c = I_p + sum_i (I_i + m_i (|rho_i|^2 1 - rho_i rho_i^T)) + I_s

M[0:3, 0:3] = m 1, M[0:3, 3:6] = -[sum m_i rho_i]x E, M[3:6, 3:6] = E^T I_c E,
M[3:6, j] = E^T I_b u_j, M[j, k] = u_j . I_b u_k (same body), and a body force
F_b and torque T_b give f[0:3] += F_b, f[3:6] += E^T (rho_b x F_b + T_b),
f[j] += u_j . T_b. The wheels are symmetric about their axle
(TorusWheel.inertia: diag(I_a, I_d, I_d)), I_i = I_d 1 + (I_a - I_d) a a^T; the
steering link's inertia is diag(J/2, J/2, J) about z_p.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from wmr_models.errors import ParameterError
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia
from wmr_models.wmr3_platform import N_Q, PlatformKinematics, per_records

__all__ = ["PlatformState"]

Vec = NDArray[np.float64]
_JOINTS = ((9, 6), (10, 7), (11, 8))  # (joint, spin) columns of wheels 1-3


class _Constants(NamedTuple):
    B: tuple  # attachments (3 x 3-tuples) in {p}
    m_p: float
    m_w: float
    m: float  # total
    Ia: float
    Id: float
    Ip: tuple  # plate inertia (3 x 3-tuples) in {p}
    Js: float
    rotor: tuple
    k_s: float
    c_s: float
    c_st: float
    g: float


@per_records
def _constants(geom: WMR3Geometry, inertia: WMR3Inertia) -> _Constants:
    """The records' numbers that PlatformState reads, as floats and tuples."""
    Iw = np.asarray(geom.wheel.inertia, dtype=float)
    if not (Iw[1, 1] == Iw[2, 2] and np.count_nonzero(Iw - np.diag(np.diag(Iw))) == 0):
        raise ParameterError("wheel inertia", "not diag(I_a, I_d, I_d)",
                             "symmetric about the axle")  # fmt: skip
    m_p, m_w = float(inertia.platform_mass), float(geom.wheel.mass)
    c = _Constants(tuple(tuple(float(x) for x in b) for b in geom.attachments), m_p, m_w,
                   m_p + 3.0 * m_w, float(Iw[0, 0]), float(Iw[1, 1]),
                   tuple(tuple(float(x) for x in r) for r in inertia.plate_inertia(geom)),
                   float(inertia.steering_inertia),
                   tuple(float(r) for r in inertia.rotor_inertias),
                   float(inertia.tilt_stiffness), float(inertia.tilt_damping),
                   float(inertia.steering_damping), float(inertia.gravity))  # fmt: skip
    return c


def _xp(a, b) -> tuple:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


class PlatformState:
    """Kinematics at one state X (24,) in scalar form (the fast path of
    :class:`PlatformKinematics`; 3-vectors are tuples, rows = wheels 1-3).

    q, s: the coordinates and rates (lists); Rp: platform rotation (rows); E: the Euler-rate
    matrix (rows); wp, alp: platform angular velocity and bias acceleration; rho, C: wheel
    centres relative to the centroid and in {0}; a: spin axles; u: joint axes (x_p, x_p,
    z_p); v: centre velocities; w: wheel angular velocities, ws: the steering link's;
    a0: centre bias accelerations; al0: wheel bias angular accelerations, al0s: the
    steering link's; Ipw: the platform inertia in {0} (rows)."""

    __slots__ = ("c", "q", "s", "Rp", "E", "wp", "alp", "rho", "C", "a", "u", "v", "w",
                 "ws", "a0", "al0", "al0s", "Ipw", "_kin")

    def __init__(self, geom: WMR3Geometry, inertia: WMR3Inertia, X) -> None:
        c = self.c = _constants(geom, inertia)
        Xl = X.tolist() if isinstance(X, np.ndarray) else [float(x) for x in X]
        q, s = self.q, self.s = Xl[:N_Q], Xl[N_Q:]
        self._kin = None
        cg, sg = math.cos(q[3]), math.sin(q[3])
        cb, sb = math.cos(q[4]), math.sin(q[4])
        ca, sa = math.cos(q[5]), math.sin(q[5])
        R0 = (cg * cb, cg * sb * sa - sg * ca, cg * sb * ca + sg * sa)
        R1 = (sg * cb, sg * sb * sa + cg * ca, sg * sb * ca - cg * sa)
        R2 = (-sb, cb * sa, cb * ca)
        self.Rp = (R0, R1, R2)
        xp, zp = (R0[0], R1[0], R2[0]), (R0[2], R1[2], R2[2])
        gd, bd, ad = s[3], s[4], s[5]
        self.E = ((0.0, -sg, cb * cg), (0.0, cg, cb * sg), (1.0, 0.0, -sb))
        wp = self.wp = (-sg * bd + cb * cg * ad, cg * bd + cb * sg * ad, gd - sb * ad)
        alp = self.alp = (-cg * gd * bd + (-sb * cg * bd - cb * sg * gd) * ad,
                          -sg * gd * bd + (-sb * sg * bd + cb * cg * gd) * ad, -cb * bd * ad)
        rho, C, A, U, V, Wv, A0, AL0 = [], [], [], [], [], [], [], []
        ang = (q[9], q[10], q[11])
        v0 = (s[0], s[1], s[2])
        for i in range(3):
            b = c.B[i]
            r = (R0[0] * b[0] + R0[1] * b[1] + R0[2] * b[2],
                 R1[0] * b[0] + R1[1] * b[1] + R1[2] * b[2],
                 R2[0] * b[0] + R2[1] * b[1] + R2[2] * b[2])
            rho.append(r)
            C.append((q[0] + r[0], q[1] + r[1], q[2] + r[2]))
            # spin axle: Rp Rj Rz(-pi/2) e_x, Rj = Rx(delta_i) (rear) or Rz(phi_3) (front)
            if i < 2:
                ax = (0.0, -math.cos(ang[i]), -math.sin(ang[i]))
                u, sj = xp, s[9 + i]
            else:
                ax = (math.sin(ang[2]), -math.cos(ang[2]), 0.0)
                u, sj = zp, s[11]
            a = (R0[0] * ax[0] + R0[1] * ax[1] + R0[2] * ax[2],
                 R1[0] * ax[0] + R1[1] * ax[1] + R1[2] * ax[2],
                 R2[0] * ax[0] + R2[1] * ax[1] + R2[2] * ax[2])
            A.append(a)
            U.append(u)
            ss = s[6 + i]
            w0, w1, w2 = wp
            r0, r1, r2 = r
            x0, x1, x2 = w1 * r2 - w2 * r1, w2 * r0 - w0 * r2, w0 * r1 - w1 * r0  # wp x r
            V.append((v0[0] + x0, v0[1] + x1, v0[2] + x2))
            j0, j1, j2 = w0 + sj * u[0], w1 + sj * u[1], w2 + sj * u[2]
            Wv.append((j0 + ss * a[0], j1 + ss * a[1], j2 + ss * a[2]))
            l0, l1, l2 = alp
            A0.append((l1 * r2 - l2 * r1 + w1 * x2 - w2 * x1,
                       l2 * r0 - l0 * r2 + w2 * x0 - w0 * x2,
                       l0 * r1 - l1 * r0 + w0 * x1 - w1 * x0))
            AL0.append((l0 + sj * (w1 * u[2] - w2 * u[1]) + ss * (j1 * a[2] - j2 * a[1]),
                        l1 + sj * (w2 * u[0] - w0 * u[2]) + ss * (j2 * a[0] - j0 * a[2]),
                        l2 + sj * (w0 * u[1] - w1 * u[0]) + ss * (j0 * a[1] - j1 * a[0])))
        self.rho, self.C, self.a, self.u, self.v, self.w = rho, C, A, U, V, Wv
        self.a0, self.al0 = A0, AL0
        s11 = s[11]
        self.ws = (wp[0] + s11 * zp[0], wp[1] + s11 * zp[1], wp[2] + s11 * zp[2])
        wz = _xp(wp, zp)
        self.al0s = (alp[0] + s11 * wz[0], alp[1] + s11 * wz[1], alp[2] + s11 * wz[2])
        # platform inertia in {0}: Rp Ip Rp^T (symmetric)
        (p00, p01, p02), (p10, p11, p12), (p20, p21, p22) = c.Ip
        Rp = self.Rp
        RI = [(r0 * p00 + r1 * p10 + r2 * p20, r0 * p01 + r1 * p11 + r2 * p21,
               r0 * p02 + r1 * p12 + r2 * p22) for r0, r1, r2 in Rp]
        i00, i01, i02 = (_dot(RI[0], Rp[j]) for j in range(3))
        i11, i12, i22 = _dot(RI[1], Rp[1]), _dot(RI[1], Rp[2]), _dot(RI[2], Rp[2])
        self.Ipw = ((i00, i01, i02), (i01, i11, i12), (i02, i12, i22))

    def kinematics(self, geom: WMR3Geometry, inertia: WMR3Inertia) -> PlatformKinematics:
        """:class:`PlatformKinematics` at the same state (computed once)."""
        if self._kin is None:
            self._kin = PlatformKinematics(geom, inertia, np.array(self.q), np.array(self.s))
        return self._kin

    def wheel_jacobians(self, i: int) -> tuple[Vec, Vec]:
        """(J_c, W) (3, 12) of wheel i's centre velocity and angular velocity."""
        J = np.zeros((3, N_Q))
        W = np.zeros((3, N_Q))
        E = np.array(self.E)
        r0, r1, r2 = self.rho[i]
        J[:, 0:3] = np.eye(3)
        J[:, 3:6] = -np.array([[0.0, -r2, r1], [r2, 0.0, -r0], [-r1, r0, 0.0]]) @ E
        W[:, 3:6] = E
        jc, sc = _JOINTS[i]
        W[:, jc] = self.u[i]
        W[:, sc] = self.a[i]
        return J, W

    def _wheel_inertia_times(self, i: int, x) -> tuple:
        """I_i x for wheel i (symmetric about its axle)."""
        c, a = self.c, self.a[i]
        k = (c.Ia - c.Id) * _dot(a, x)
        return (c.Id * x[0] + k * a[0], c.Id * x[1] + k * a[1], c.Id * x[2] + k * a[2])

    def _steer_inertia_times(self, x) -> tuple:
        R = self.Rp
        z = (R[0][2], R[1][2], R[2][2])
        k = 0.5 * self.c.Js
        d = _dot(z, x)
        return (k * (x[0] + d * z[0]), k * (x[1] + d * z[1]), k * (x[2] + d * z[2]))

    def mass_and_forces(self, tau, F, P) -> tuple[Vec, Vec]:
        """(M (12, 12), f (12,)) with M s' = f for torques tau (3,) and contact forces
        F (3 x 3) at points P (3 x 3) (rows = wheels; sequences of floats; module doc)."""
        M = [0.0] * (N_Q * N_Q)
        f = [0.0] * N_Q
        acc = self._platform_terms()
        for i in range(3):
            self._wheel_terms(i, F[i], P[i], M, f, acc)
        self._steering_terms(M, f, acc)
        self._assemble(M, f, acc, tau)
        return np.array(M).reshape(N_Q, N_Q), np.array(f)

    def _platform_terms(self) -> list:
        """The sums the bodies add to: [F (3), T (3) about the centroid, I_c's xx, yy, zz,
        xy, xz, yz without its diagonal part, the diagonal part, first moment sum m rho (3)],
        started with the platform's: force m_p g, torque -(I_p alp + wp x I_p wp), I_p."""
        Ipw, wp, alp = self.Ipw, self.wp, self.alp
        Iw = (_dot(Ipw[0], wp), _dot(Ipw[1], wp), _dot(Ipw[2], wp))
        return [0.0, 0.0, -self.c.m_p * self.c.g,
                -(_dot(Ipw[0], alp) + wp[1] * Iw[2] - wp[2] * Iw[1]),
                -(_dot(Ipw[1], alp) + wp[2] * Iw[0] - wp[0] * Iw[2]),
                -(_dot(Ipw[2], alp) + wp[0] * Iw[1] - wp[1] * Iw[0]),
                Ipw[0][0], Ipw[1][1], Ipw[2][2], Ipw[0][1], Ipw[0][2], Ipw[1][2],
                0.0, 0.0, 0.0, 0.0]

    def _wheel_terms(self, i: int, Fi, Pi, M: list, f: list, acc: list) -> None:
        """Wheel i: its force m (g - a0) + F and torque -(I al0 + w x I w) + (p - C) x F into
        ``acc`` and f, its inertia into I_c, its joint columns M[3:6, j] = E^T I u and
        M[j, k] = u . I u' into M (flat, row-major)."""
        c, E = self.c, self.E
        e01, e11, e02, e12, e22 = E[0][1], E[1][1], E[0][2], E[1][2], E[2][2]
        m_w, Ia, Id = c.m_w, c.Ia, c.Id
        kA = Ia - Id
        r0, r1, r2 = self.rho[i]
        a0_, a1_, a2_ = self.a[i]
        u = self.u[i]
        acc[12] += m_w * (r0 * r0 + r1 * r1 + r2 * r2) + Id
        acc[6] += kA * a0_ * a0_ - m_w * r0 * r0
        acc[7] += kA * a1_ * a1_ - m_w * r1 * r1
        acc[8] += kA * a2_ * a2_ - m_w * r2 * r2
        acc[9] += kA * a0_ * a1_ - m_w * r0 * r1
        acc[10] += kA * a0_ * a2_ - m_w * r0 * r2
        acc[11] += kA * a1_ * a2_ - m_w * r1 * r2
        acc[13] += m_w * r0
        acc[14] += m_w * r1
        acc[15] += m_w * r2
        b0, Ci, wi, al = self.a0[i], self.C[i], self.w[i], self.al0[i]
        F0, F1, F2 = Fi[0] - m_w * b0[0], Fi[1] - m_w * b0[1], Fi[2] - m_w * (c.g + b0[2])
        acc[0] += F0
        acc[1] += F1
        acc[2] += F2
        k = kA * (a0_ * al[0] + a1_ * al[1] + a2_ * al[2])
        I0, I1, I2 = Id * al[0] + k * a0_, Id * al[1] + k * a1_, Id * al[2] + k * a2_
        k = kA * (a0_ * wi[0] + a1_ * wi[1] + a2_ * wi[2])
        J0, J1, J2 = Id * wi[0] + k * a0_, Id * wi[1] + k * a1_, Id * wi[2] + k * a2_
        d0, d1, d2 = Pi[0] - Ci[0], Pi[1] - Ci[1], Pi[2] - Ci[2]
        Tb0 = d1 * Fi[2] - d2 * Fi[1] - I0 - (wi[1] * J2 - wi[2] * J1)
        Tb1 = d2 * Fi[0] - d0 * Fi[2] - I1 - (wi[2] * J0 - wi[0] * J2)
        Tb2 = d0 * Fi[1] - d1 * Fi[0] - I2 - (wi[0] * J1 - wi[1] * J0)
        acc[3] += r1 * F2 - r2 * F1 + Tb0
        acc[4] += r2 * F0 - r0 * F2 + Tb1
        acc[5] += r0 * F1 - r1 * F0 + Tb2
        jc, sc = _JOINTS[i]
        f[sc] += a0_ * Tb0 + a1_ * Tb1 + a2_ * Tb2
        f[jc] += u[0] * Tb0 + u[1] * Tb1 + u[2] * Tb2
        au = a0_ * u[0] + a1_ * u[1] + a2_ * u[2]
        k = kA * au
        U0, U1, U2 = Id * u[0] + k * a0_, Id * u[1] + k * a1_, Id * u[2] + k * a2_
        M[3 * N_Q + jc] += U2
        M[4 * N_Q + jc] += e01 * U0 + e11 * U1
        M[5 * N_Q + jc] += e02 * U0 + e12 * U1 + e22 * U2
        M[3 * N_Q + sc] += Ia * a2_
        M[4 * N_Q + sc] += Ia * (e01 * a0_ + e11 * a1_)
        M[5 * N_Q + sc] += Ia * (e02 * a0_ + e12 * a1_ + e22 * a2_)
        M[jc * N_Q + jc] += Id + kA * au * au
        M[sc * N_Q + sc] += Ia
        M[jc * N_Q + sc] += Ia * au
        M[sc * N_Q + jc] += Ia * au

    def _steering_terms(self, M: list, f: list, acc: list) -> None:
        """The steering link (no mass): torque -(I_s al0s + ws x I_s ws), axis z_p on phi_3."""
        E, Js = self.E, self.c.Js
        z0, z1, z2 = z = self.u[2]
        h = 0.5 * Js
        ws, al = self.ws, self.al0s
        k = _dot(z, al)
        I0, I1, I2 = h * (al[0] + k * z0), h * (al[1] + k * z1), h * (al[2] + k * z2)
        k = _dot(z, ws)
        J0, J1, J2 = h * (ws[0] + k * z0), h * (ws[1] + k * z1), h * (ws[2] + k * z2)
        Ts0 = -I0 - (ws[1] * J2 - ws[2] * J1)
        Ts1 = -I1 - (ws[2] * J0 - ws[0] * J2)
        Ts2 = -I2 - (ws[0] * J1 - ws[1] * J0)
        acc[3] += Ts0
        acc[4] += Ts1
        acc[5] += Ts2
        f[11] += z0 * Ts0 + z1 * Ts1 + z2 * Ts2
        acc[12] += h
        acc[6] += h * z0 * z0
        acc[7] += h * z1 * z1
        acc[8] += h * z2 * z2
        acc[9] += h * z0 * z1
        acc[10] += h * z0 * z2
        acc[11] += h * z1 * z2
        M[3 * N_Q + 11] += Js * z2
        M[4 * N_Q + 11] += Js * (E[0][1] * z0 + E[1][1] * z1)
        M[5 * N_Q + 11] += Js * (E[0][2] * z0 + E[1][2] * z1 + E[2][2] * z2)
        M[11 * N_Q + 11] += Js

    def _assemble(self, M: list, f: list, acc: list, tau) -> None:
        """Mirror the joint columns, the translation block and its coupling -[S]x E
        (column k: e_k x S), E^T I_c E, the rotors; the generalised forces."""
        c, q, s, E = self.c, self.q, self.s, self.E
        M[11 * N_Q + 11] += c.rotor[2]
        M[6 * N_Q + 6] += c.rotor[0]
        M[7 * N_Q + 7] += c.rotor[1]
        for j in range(6, N_Q):
            M[j * N_Q + 3] = M[3 * N_Q + j]
            M[j * N_Q + 4] = M[4 * N_Q + j]
            M[j * N_Q + 5] = M[5 * N_Q + j]
        mt = c.m
        M[0] = M[N_Q + 1] = M[2 * N_Q + 2] = mt
        S0, S1, S2 = acc[13], acc[14], acc[15]
        for k in range(3):
            x0, x1, x2 = E[0][k], E[1][k], E[2][k]
            M[3 + k] = M[(3 + k) * N_Q] = x1 * S2 - x2 * S1
            M[N_Q + 3 + k] = M[(3 + k) * N_Q + 1] = x2 * S0 - x0 * S2
            M[2 * N_Q + 3 + k] = M[(3 + k) * N_Q + 2] = x0 * S1 - x1 * S0
        d = acc[12]
        c00, c11, c22, c01, c02, c12 = acc[6] + d, acc[7] + d, acc[8] + d, acc[9], acc[10], acc[11]
        Ie = []
        for k in range(3):
            x0, x1, x2 = E[0][k], E[1][k], E[2][k]
            Ie.append((c00 * x0 + c01 * x1 + c02 * x2, c01 * x0 + c11 * x1 + c12 * x2,
                       c02 * x0 + c12 * x1 + c22 * x2))
        for k in range(3):
            y = Ie[k]
            for j in range(k, 3):
                v = E[0][j] * y[0] + E[1][j] * y[1] + E[2][j] * y[2]
                M[(3 + j) * N_Q + 3 + k] = M[(3 + k) * N_Q + 3 + j] = v
        T0, T1, T2 = acc[3], acc[4], acc[5]
        f[0], f[1], f[2] = acc[0], acc[1], acc[2]
        f[3] = T2
        f[4] = E[0][1] * T0 + E[1][1] * T1
        f[5] = E[0][2] * T0 + E[1][2] * T1 + E[2][2] * T2
        f[6] += tau[0]
        f[7] += tau[1]
        f[11] += tau[2] - c.c_st * s[11]
        f[9] -= c.k_s * q[9] + c.c_s * s[9]
        f[10] -= c.k_s * q[10] + c.c_s * s[10]

    def net_load(self, sdot) -> tuple[Vec, Vec]:
        """(f_r (3,) N, n_r (3,) N m) at the CoM for the accelerations sdot (12,): gravity -
        inertial, contact forces excluded (:class:`PlatformEval`)."""
        c, E = self.c, self.E
        sd = [float(x) for x in sdot]
        e = (E[0][1] * sd[4] + E[0][2] * sd[5], E[1][1] * sd[4] + E[1][2] * sd[5],
             sd[3] + E[2][2] * sd[5])  # E sdot[3:6]
        m_p, m_w, mt = c.m_p, c.m_w, c.m
        q = self.q
        com = [(m_p * q[k] + m_w * (self.C[0][k] + self.C[1][k] + self.C[2][k])) / mt
               for k in range(3)]
        ap = (sd[0], sd[1], sd[2])
        alp = self.alp
        Ipw = self.Ipw
        al = (e[0] + alp[0], e[1] + alp[1], e[2] + alp[2])
        Iw = (_dot(Ipw[0], self.wp), _dot(Ipw[1], self.wp), _dot(Ipw[2], self.wp))
        wI = _xp(self.wp, Iw)
        n = [_dot(Ipw[k], al) + wI[k] for k in range(3)]
        ma = [m_p * ap[k] for k in range(3)]
        d = (q[0] - com[0], q[1] - com[1], q[2] - com[2])
        x = _xp(d, ma)
        n = [n[k] + x[k] for k in range(3)]
        fsum = list(ma)
        for i in range(3):
            jc, sc = _JOINTS[i]
            er = _xp(e, self.rho[i])
            a0 = self.a0[i]
            mai = [m_w * (ap[k] + er[k] + a0[k]) for k in range(3)]
            u, a, al0 = self.u[i], self.a[i], self.al0[i]
            ali = tuple(e[k] + u[k] * sd[jc] + a[k] * sd[sc] + al0[k] for k in range(3))
            Ial = self._wheel_inertia_times(i, ali)
            wIw = _xp(self.w[i], self._wheel_inertia_times(i, self.w[i]))
            Ci = self.C[i]
            x = _xp((Ci[0] - com[0], Ci[1] - com[1], Ci[2] - com[2]), mai)
            for k in range(3):
                n[k] += Ial[k] + wIw[k] + x[k]
                fsum[k] += mai[k]
        z, als = self.u[2], self.al0s
        als = tuple(e[k] + z[k] * sd[11] + als[k] for k in range(3))
        Ial = self._steer_inertia_times(als)
        wIs = _xp(self.ws, self._steer_inertia_times(self.ws))
        for k in range(3):
            n[k] += Ial[k] + wIs[k]
        f_r = np.array([-fsum[0], -fsum[1], -mt * c.g - fsum[2]])
        return f_r, -np.array(n)

    def com(self) -> Vec:
        """Centre of mass (3,) m."""
        c, q = self.c, self.q
        return np.array([(c.m_p * q[k] + c.m_w * (self.C[0][k] + self.C[1][k] + self.C[2][k]))
                         / c.m for k in range(3)])

    def energy(self) -> tuple[float, float]:
        """(kinetic, gravitational + tilt-spring potential) energy (J), as :func:`energy`."""
        c, s, q = self.c, self.s, self.q
        Ipw, wp = self.Ipw, self.wp
        ke = c.m_p * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2])
        ke += _dot(wp, (_dot(Ipw[0], wp), _dot(Ipw[1], wp), _dot(Ipw[2], wp)))
        for i in range(3):
            v, w = self.v[i], self.w[i]
            ke += c.m_w * _dot(v, v) + _dot(w, self._wheel_inertia_times(i, w))
        ke += _dot(self.ws, self._steer_inertia_times(self.ws))
        ke = 0.5 * ke + 0.5 * (c.rotor[0] * s[6] ** 2 + c.rotor[1] * s[7] ** 2
                               + c.rotor[2] * s[11] ** 2)
        pe = c.g * (c.m_p * q[2] + c.m_w * (self.C[0][2] + self.C[1][2] + self.C[2][2]))
        return ke, pe + 0.5 * c.k_s * (q[9] * q[9] + q[10] * q[10])
