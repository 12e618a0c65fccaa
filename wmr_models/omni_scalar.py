"""The omni robot's per-step fast paths in scalar ``math`` (OmniPlatform, TerrainContact FMUs).

:class:`ScalarSlipDynamics` (:func:`wmr_models.omni.slip_dynamics`, its
linearised form and the frame maps), :class:`ScalarLoadTransfer`
(:func:`wmr_models.omni.normal_loads` for fixed geometry) and
:func:`rk4_scalar`: coefficients computed once, every call on Python floats (no
numpy array built per call). Equal to the vector forms of :mod:`wmr_models.omni`
to rounding (``tests/test_fast_paths.py``).
"""

from __future__ import annotations

import math

import numpy as np

from wmr_models.errors import SimulationError
from wmr_models.omni import OmniGeometry, OmniRobot, PlaneGravity, load_transfer_matrix

__all__ = ["ScalarLoadTransfer", "ScalarSlipDynamics", "rk4_scalar"]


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
