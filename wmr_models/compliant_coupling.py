"""Linearised contact and traction integrated inside the platform's step (compliant robot).

The compliant robot's co-simulation (TorusContact, WheelTraction,
WMR3Platform) exchanges contact forces once per macro step. Held over the
step they are explicit Euler on the stiff modes (contact ~ 300 rad/s, lateral
slip time constant ~ 0.1 ms), which bounds the macro step near 5e-5 s.
Here the platform receives, per wheel, the *local model* of its contact and
traction at the step start and evaluates the forces from its own state at
every stage of a stiffly stable integration:

* ground: the tangent plane at TorusContact's contact point ``p0`` with its
  normal ``n0``, bent by the terrain's second fundamental form ``B`` at p0
  (TorusContact's ``kappa_*``): height ``xi^T B xi / 2`` above the plane and
  normal ``n0 - (B xi, 0)`` at the tangential offset ``xi`` (x, y components)
  of the plane contact point. The torus-plane contact is closed form: with
  ``e = (n - (n.a) a) / |n - (n.a) a|`` and ``Q = C - r2 e`` (the tube-centre
  point nearest the plane), gap ``g = n.(Q - p0) - r1`` less the bend, ground
  point ``p = Q - n n.(Q - p0)`` plus the bend; at the step start this *is*
  TorusContact's contact (same common-normal point), so the start forces are
  the exchanged ones. On a plane the model is exact; on a curved terrain its
  gap error is of third order in the contact travel within the step.
* normal force: ``N = max(0, dN_dgap g + dN_dgap_rate g')`` for ``g < 0``
  (TorusContact's slopes of its law on the contact branch, through the touch
  point: exact for the Kelvin-Voigt law ``max(0, k_n d + c_n d')``);
  ``g' = n.v_m``, ``v_m = v_c + w x (p - C)``.
* traction: ``F = N m(omega, v_roll, v_lat)`` with ``m`` linearised at the
  step start, ``m = m0 + g (v - v0)``: ``m0 = dF/dN`` from WheelTraction
  (:func:`wmr_models.traction.combined_slip_partials`), ``g = (dF/dv)/N0``
  (the tangent) where the curve damps the slip and, on its falling branch,
  the secant through zero slip (:func:`traction_slopes`); ``omega = v_surf / (r1 + r2)``,
  ``v_roll = v_c.t``, ``v_lat = v_m.l`` as TorusContact defines them, ``v0``
  the start state's. A component that would push along its slip velocity is 0
  and the resultant at most ``max(|m0|, mu_max)`` (WheelTraction's ``mu_max``).
  A wheel off the ground at the start (N0 = 0) gets ``F = N m0``.
* force on wheel i: ``F_i = N n + F_t t + F_lat l`` at ``p`` (generalised force
  ``J_m^T F_i``, ``J_m`` the Jacobian of ``v_m``).

Integrator (modelling choice): Verwer's ROS2, the two-stage Rosenbrock
(W-)method of order 2 for any Jacobian approximation, L-stable with
gamma = 1 + 1/sqrt(2). Its matrix is the stiff part only: the contact and
traction force Jacobians mapped through the contact Jacobians,
``C = sum J_m^T dF/dv J``, ``K = sum J_m^T dF/dg n^T J_m`` on the 12 rates and
coordinates, reduced to one 12 x 12 system ``M - gamma h C - gamma^2 h^2 K``
(``M`` the mass matrix) built once per communication step at its start and
used by all ``n_sub`` sub-steps (a W-method keeps order 2 with it), two
right-hand sides per sub-step; the macro step is then set by accuracy, not by
the stability of the slip and contact modes.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray
from scipy.linalg.lapack import dposv

from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia
from wmr_models.wmr3_platform import N_Q, PlatformKinematics
from wmr_models.wmr3_platform_fast import PlatformState

__all__ = ["LocalContact", "StepStart", "WheelInterface", "evaluate_stage", "interface_forces",
           "interface_start", "interface_step", "local_contact", "net_load", "normal_load",
           "start_values", "stiff_matrices", "traction_coefficients", "traction_slopes"]

Vec = NDArray[np.float64]
GAMMA = 1.0 + 1.0 / math.sqrt(2.0)


class WheelInterface(NamedTuple):
    """What a wheel's TorusContact and WheelTraction send at the step start.

    p0, n0 (3,): contact point and ground normal (m, 1, {0}); dN_dgap (N/m),
    dN_dgap_rate (N s/m): slopes of the contact law's branch; jac (2, 3):
    d(F_t, F_lat)/d(omega, v_roll, v_lat); mu (2,): dF_t/dN, dF_lat/dN;
    mu_max: the adhesion curve's largest coefficient (clip of the
    linearised coefficient; inf: none); B (2, 2) (1/m): the ground's second
    fundamental form at p0 in the {0} x, y components of tangent vectors
    (TorusContact's kappa_xx, kappa_xy, kappa_yy; zero: the tangent plane).
    """

    p0: Vec
    n0: Vec
    dN_dgap: float
    dN_dgap_rate: float
    jac: Vec
    mu: Vec
    mu_max: float = math.inf
    B: Vec = np.zeros((2, 2))


class LocalContact(NamedTuple):
    """The local model's contact quantities of one wheel at one state (see module doc)."""

    gap: float
    gap_rate: float
    p: Vec
    t: Vec
    l: Vec
    v: Vec  # (omega, v_roll, v_lat)
    n: Vec  # the local ground's normal at p


def _cross(a, b) -> Vec:
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])  # fmt: skip


def local_contact(r1: float, r2: float, C: Vec, a: Vec, v_c: Vec, w: Vec,
                  wi: WheelInterface) -> LocalContact:
    """Torus (r1, r2; centre C, unit axle a) on the local ground of ``wi``: the plane
    (p0, n0) bent by its second fundamental form B, w = xi^T B xi / 2 above the plane
    at the tangential offset xi of the plane contact point (x, y components); the
    normal there n0 - (B xi, 0), normalised."""
    n = wi.n0
    n_perp = n - float(n @ a) * a
    Q = C - (r2 / math.sqrt(float(n_perp @ n_perp))) * n_perp
    h = float(n @ (Q - wi.p0))
    p = Q - h * n
    B = wi.B
    if B[0, 0] != 0.0 or B[0, 1] != 0.0 or B[1, 1] != 0.0:
        xi = p[:2] - wi.p0[:2]
        Bx = B @ xi
        bend = 0.5 * float(xi @ Bx)
        h -= bend
        p = p + bend * n
        n = n - np.array([Bx[0], Bx[1], 0.0])
        n /= math.sqrt(float(n @ n))
    t = _cross(n, a)
    t /= math.sqrt(float(t @ t))
    lat = _cross(t, n)
    spin = _cross(w, p - C)
    vm = v_c + spin
    v = np.array([-float(spin @ t) / (r1 + r2), float(v_c @ t), float(vm @ lat)])
    return LocalContact(h - r1, float(vm @ n), p, t, lat, v, n)


def traction_slopes(wi: WheelInterface, N0: float, v0: Vec, r: float) -> Vec:
    """d(m_t, m_lat)/d(omega, v_roll, v_lat) (2, 3): the traction slopes per unit load.

    The tangent of the law (WheelTraction's partials / N0) where it damps the slip; a
    row on the falling branch of the curve (friction growing with its own slip velocity:
    dF_t/domega < 0 or dF_lat/dv_lat > 0) takes instead the secant through zero slip,
    m = m0 u / u0 in its slip velocity u (v_slip_long = v_roll - r omega, v_slip_lat):
    the tangent there would be anti-damping and wrong once the slip returns past the
    peak, the secant damps and keeps the force opposing the slip through the step."""
    if N0 <= 0.0:
        return np.zeros((2, 3))
    g = wi.jac / N0
    if g[0, 0] < 0.0:
        u0 = v0[1] - r * v0[0]
        k = wi.mu[0] / u0 if abs(u0) > 1e-12 else 0.0
        g[0] = (-r * k, k, 0.0)
    if g[1, 2] > 0.0:
        k = wi.mu[1] / v0[2] if abs(v0[2]) > 1e-12 else 0.0
        g[1] = (0.0, 0.0, k)
    return g


def traction_coefficients(wi: WheelInterface, lc: LocalContact, v0: Vec, N0: float,
                  r: float) -> Vec:
    """(m_t, m_lat): the linearised traction coefficients, clipped (module doc): a
    component that would push along its slip velocity is 0, the resultant at most
    max(|m0|, mu_max)."""
    m = wi.mu + traction_slopes(wi, N0, v0, r) @ (lc.v - v0)
    if m[0] * (lc.v[1] - r * lc.v[0]) > 0.0:  # v_slip_long = v_roll - r omega
        m[0] = 0.0
    if m[1] * lc.v[2] > 0.0:  # v_slip_lat
        m[1] = 0.0
    cap = max(math.hypot(wi.mu[0], wi.mu[1]), wi.mu_max)
    size = math.hypot(m[0], m[1])
    return m * (cap / size) if size > cap else m


def normal_load(wi: WheelInterface, lc: LocalContact) -> float:
    if lc.gap >= 0.0:
        return 0.0
    return max(0.0, wi.dN_dgap * lc.gap + wi.dN_dgap_rate * lc.gap_rate)


def _wheel_states(geom: WMR3Geometry, kin: PlatformKinematics,
                  wheels: tuple[WheelInterface, ...]) -> list[LocalContact]:
    r1, r2 = geom.wheel.r1, geom.wheel.r2
    return [local_contact(r1, r2, kin.pos[1 + i], kin.axle[i], kin.v[1 + i], kin.w[1 + i],
                          wheels[i]) for i in range(3)]  # fmt: skip


def interface_forces(geom: WMR3Geometry, kin: PlatformKinematics,
                     wheels: tuple[WheelInterface, ...], base: tuple | None = None
                     ) -> tuple[Vec, Vec, Vec]:
    """(F (3, 3) N, p (3, 3) m, N (3,) N) of the local models at the state of ``kin``.

    ``base`` = (v0 (3, 3), N0 (3,)): the traction inputs and loads at the step start
    (:func:`start_values`; None: this state is the step start)."""
    v0, N0 = start_values(geom, kin, wheels) if base is None else base
    r = geom.wheel.r1 + geom.wheel.r2
    F, P, N = np.zeros((3, 3)), np.zeros((3, 3)), np.zeros(3)
    for i, lc in enumerate(_wheel_states(geom, kin, wheels)):
        N[i] = normal_load(wheels[i], lc)
        m = traction_coefficients(wheels[i], lc, v0[i], N0[i], r)
        F[i] = N[i] * (lc.n + m[0] * lc.t + m[1] * lc.l)
        P[i] = lc.p
    return F, P, N


def start_values(geom: WMR3Geometry, kin: PlatformKinematics,
                 wheels: tuple[WheelInterface, ...]) -> tuple[Vec, Vec]:
    """(v0 (3, 3), N0 (3,)): traction inputs (omega, v_roll, v_lat) and loads at ``kin``."""
    lcs = _wheel_states(geom, kin, wheels)
    return (np.array([lc.v for lc in lcs]),
            np.array([normal_load(w, lc) for w, lc in zip(wheels, lcs, strict=True)]))


# ----------------------------------------------------------------------------- fast path
# interface_step evaluates the same local models in scalar arithmetic on
# wmr3_platform.PlatformState (tested equal to local_contact / interface_forces /
# evaluate_platform to 1e-12 in tests/test_compliant_coupling.py): per wheel the
# interface's numbers are unpacked once per step, the traction slopes (traction_slopes) at the
# step start computed once, and the step start's evaluation (StepStart) can be shared
# with the platform's outputs (its net load) and the next step.


class _Wheel:
    """One wheel's local model in scalars for one step (WheelInterface + start values)."""

    __slots__ = ("p0", "n0", "dN", "dNr", "B", "bent", "mu", "cap", "g", "v0", "N0")

    def __init__(self, wi: WheelInterface) -> None:
        self.p0 = tuple(float(x) for x in wi.p0)
        self.n0 = tuple(float(x) for x in wi.n0)
        self.dN, self.dNr = float(wi.dN_dgap), float(wi.dN_dgap_rate)
        B = np.asarray(wi.B, dtype=float)
        self.B = (float(B[0, 0]), float(B[0, 1]), float(B[1, 0]), float(B[1, 1]))
        self.bent = B[0, 0] != 0.0 or B[0, 1] != 0.0 or B[1, 1] != 0.0
        self.mu = (float(wi.mu[0]), float(wi.mu[1]))
        self.cap = max(math.hypot(*self.mu), float(wi.mu_max))
        self.g = self.v0 = None
        self.N0 = 0.0


def _local(r1: float, r2: float, C, a, vc, w, L: _Wheel) -> tuple:
    """:func:`local_contact` in scalars: (gap, gap_rate, p, t, l, (omega, v_roll, v_lat), n)."""
    n = L.n0
    na = n[0] * a[0] + n[1] * a[1] + n[2] * a[2]
    e0, e1, e2 = n[0] - na * a[0], n[1] - na * a[1], n[2] - na * a[2]
    k = r2 / math.sqrt(e0 * e0 + e1 * e1 + e2 * e2)
    Q0, Q1, Q2 = C[0] - k * e0, C[1] - k * e1, C[2] - k * e2
    p0 = L.p0
    h = n[0] * (Q0 - p0[0]) + n[1] * (Q1 - p0[1]) + n[2] * (Q2 - p0[2])
    p = (Q0 - h * n[0], Q1 - h * n[1], Q2 - h * n[2])
    if L.bent:
        x0, x1 = p[0] - p0[0], p[1] - p0[1]
        b00, b01, b10, b11 = L.B
        B0, B1 = b00 * x0 + b01 * x1, b10 * x0 + b11 * x1
        bend = 0.5 * (x0 * B0 + x1 * B1)
        h -= bend
        p = (p[0] + bend * n[0], p[1] + bend * n[1], p[2] + bend * n[2])
        n = (n[0] - B0, n[1] - B1, n[2])
        nn = math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])
        n = (n[0] / nn, n[1] / nn, n[2] / nn)
    t = (n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0])
    tt = math.sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2])
    t = (t[0] / tt, t[1] / tt, t[2] / tt)
    lat = (t[1] * n[2] - t[2] * n[1], t[2] * n[0] - t[0] * n[2], t[0] * n[1] - t[1] * n[0])
    d0, d1, d2 = p[0] - C[0], p[1] - C[1], p[2] - C[2]
    s0, s1, s2 = w[1] * d2 - w[2] * d1, w[2] * d0 - w[0] * d2, w[0] * d1 - w[1] * d0
    m0, m1, m2 = vc[0] + s0, vc[1] + s1, vc[2] + s2
    v = (-(s0 * t[0] + s1 * t[1] + s2 * t[2]) / (r1 + r2),
         vc[0] * t[0] + vc[1] * t[1] + vc[2] * t[2], m0 * lat[0] + m1 * lat[1] + m2 * lat[2])
    return h - r1, m0 * n[0] + m1 * n[1] + m2 * n[2], p, t, lat, v, n


def _force(L: _Wheel, lc: tuple, r: float) -> tuple[float, tuple]:
    """(N, F (3-tuple)) of the local model at ``lc`` (:func:`normal_load`,
    :func:`traction_coefficients`)."""
    gap, rate, _, t, lat, v, n = lc
    if gap >= 0.0:
        return 0.0, (0.0, 0.0, 0.0)
    N = L.dN * gap + L.dNr * rate
    if N <= 0.0:
        return 0.0, (0.0, 0.0, 0.0)
    mt, ml = _clipped(L, lc, r)
    return N, (N * (n[0] + mt * t[0] + ml * lat[0]), N * (n[1] + mt * t[1] + ml * lat[1]),
               N * (n[2] + mt * t[2] + ml * lat[2]))


def _solve(M: Vec, f: Vec) -> Vec:
    """M x = f for the (symmetric positive definite) mass matrix."""
    _, x, info = dposv(M, f)
    return x if info == 0 else np.linalg.solve(M, f)


class StepStart(NamedTuple):
    """The step start's evaluation (:func:`interface_start`): ``state``
    (:class:`~wmr_models.wmr3_platform.PlatformState`), the wheels' scalar local models
    with their start values, the forces F (3 x 3) N at the points P (3 x 3) m, the loads
    N (3,), the mass matrix M and the accelerations sdot (12,)."""

    state: PlatformState
    wheels: tuple
    F: list
    P: list
    N: tuple
    M: Vec
    sdot: Vec


def _stage(st: PlatformState, r1: float, r2: float, tau, Ls) -> tuple:
    r = r1 + r2
    F, P, N = [], [], []
    for i in range(3):
        lc = _local(r1, r2, st.C[i], st.a[i], st.v[i], st.w[i], Ls[i])
        Ni, Fi = _force(Ls[i], lc, r)
        F.append(Fi)
        P.append(lc[2])
        N.append(Ni)
    M, f = st.mass_and_forces(tau, F, P)
    return F, P, N, M, _solve(M, f)


def evaluate_stage(geom: WMR3Geometry, inertia: WMR3Inertia, start: StepStart, X: Vec,
                   tau: Vec) -> tuple[list, list, list, Vec, Vec]:
    """(F (3 x 3) N, P (3 x 3) m, N (3,) N, M (12, 12), sdot (12,)): the local models'
    forces with the step start's linearisation (``start``: :func:`interface_start`), the
    mass matrix and the accelerations at the state X (24,) (one ROS2 stage)."""
    return _stage(PlatformState(geom, inertia, X), geom.wheel.r1, geom.wheel.r2,
                  [float(x) for x in tau], start.wheels)


def interface_start(geom: WMR3Geometry, inertia: WMR3Inertia, X: Vec, tau: Vec,
                    wheels: tuple[WheelInterface, ...],
                    state: PlatformState | None = None) -> StepStart:
    """The evaluation at the step start X (24,) with the local models ``wheels`` and the
    torques ``tau`` (``state``: :class:`~wmr_models.wmr3_platform.PlatformState` at X,
    if known): what :func:`interface_step` begins with and :func:`net_load` reads."""
    st = PlatformState(geom, inertia, X) if state is None else state
    r1, r2 = geom.wheel.r1, geom.wheel.r2
    r = r1 + r2
    tau = [float(x) for x in tau]
    Ls = tuple(_Wheel(w) for w in wheels)
    for i, L in enumerate(Ls):
        lc = _local(r1, r2, st.C[i], st.a[i], st.v[i], st.w[i], L)
        gap, rate = lc[0], lc[1]
        L.v0 = lc[5]
        L.N0 = 0.0 if gap >= 0.0 else max(0.0, L.dN * gap + L.dNr * rate)
        L.g = tuple(tuple(float(x) for x in row)
                    for row in traction_slopes(wheels[i], L.N0, np.array(L.v0), r))
    F, P, N, M, sdot = _stage(st, r1, r2, tau, Ls)
    return StepStart(st, Ls, F, P, tuple(N), M, sdot)


def net_load(start: StepStart) -> tuple[Vec, Vec]:
    """(f_r (3,) N, n_r (3,) N m): the net load at the CoM of :func:`interface_start`'s state
    (contact forces excluded, gravity - inertial; as
    :func:`~wmr_models.wmr3_platform.evaluate_platform`)."""
    return start.state.net_load(start.sdot)


def _jt(E, r, x) -> list:
    """The first six entries of J^T x for a point at r from the centroid (J = [1, -[r]x E]):
    (x, E^T (r x x))."""
    c0, c1, c2 = r[1] * x[2] - r[2] * x[1], r[2] * x[0] - r[0] * x[2], r[0] * x[1] - r[1] * x[0]
    return [x[0], x[1], x[2], c2, E[0][1] * c0 + E[1][1] * c1,
            E[0][2] * c0 + E[1][2] * c1 + E[2][2] * c2]


def stiff_matrices(geom: WMR3Geometry, start: StepStart, dt: float) -> tuple[Vec, Vec]:
    """(C, K) (12, 12): d(generalised contact force)/d(rates, coordinates), stiff part.

    A wheel counts as in contact when it is, or will be within ``dt`` at its current
    gap rate (so that a touch-down inside the sub-step is implicit too).

    With F = N b (b = n + m_t t + m_lat l), N = dN_dgap g + dN_dgap_rate g', the
    material point's Jacobian J_m = [1, -[p - x_c]x E, -(rho x u) e_j, -(rho x a) e_s]
    (rho = p - C; u, a: the wheel's joint and spin axes) and the centre's
    J_c = [1, -[C - x_c]x E, 0]: K = dN_dgap (J_m^T b)(J_m^T n)^T and
    C = N (J_m^T [t, l]) (g D_m J_m + g D_c J_c) + dN_dgap_rate (J_m^T b)(J_m^T n)^T,
    D_m, D_c = d(omega, v_roll, v_lat)/d(v_m, v_c), g the traction slopes per unit load."""
    st, Ls = start.state, start.wheels
    r1, r2 = geom.wheel.r1, geom.wheel.r2
    r = r1 + r2
    lcs = [_local(r1, r2, st.C[i], st.a[i], st.v[i], st.w[i], Ls[i]) for i in range(3)]
    Cm, Km = np.zeros((N_Q, N_Q)), np.zeros((N_Q, N_Q))
    KB, CB, JN, AL, BR = [], [], [], [], []  # rows of the products (module doc)
    E, q = st.E, st.q
    jcol = ((9, 6), (10, 7), (11, 8))
    for i, lc in enumerate(lcs):
        L = Ls[i]
        gap, rate, p, t, lat, _, n = lc
        if gap + dt * min(rate, 0.0) >= 0.0:
            continue
        N = 0.0 if gap >= 0.0 else max(0.0, L.dN * gap + L.dNr * rate)
        mt, ml = _clipped(L, lc, r)
        b = tuple(n[k] + mt * t[k] + ml * lat[k] for k in range(3))
        C = st.C[i]
        rho = (p[0] - C[0], p[1] - C[1], p[2] - C[2])
        rp = (p[0] - q[0], p[1] - q[1], p[2] - q[2])
        rc = st.rho[i]
        u, a = st.u[i], st.a[i]
        ru = (rho[1] * u[2] - rho[2] * u[1], rho[2] * u[0] - rho[0] * u[2],
              rho[0] * u[1] - rho[1] * u[0])
        ra = (rho[1] * a[2] - rho[2] * a[1], rho[2] * a[0] - rho[0] * a[2],
              rho[0] * a[1] - rho[1] * a[0])
        jc, sc = jcol[i]

        def jmt(x, rp=rp, ru=ru, ra=ra, jc=jc, sc=sc):  # J_m^T x
            y = _jt(E, rp, x) + [0.0] * 6
            y[jc] = -(ru[0] * x[0] + ru[1] * x[1] + ru[2] * x[2])
            y[sc] = -(ra[0] * x[0] + ra[1] * x[1] + ra[2] * x[2])
            return y

        jb, jn = jmt(b), jmt(n)
        KB.append([L.dN * x for x in jb])
        CB.append([L.dNr * x for x in jb])
        JN.append(jn)
        if N > 0.0:
            g = L.g
            for k in range(2):
                gm0, gm2 = -g[k][0] / r, g[k][2]
                gc = g[k][0] / r + g[k][1]
                ym = tuple(gm0 * t[j] + gm2 * lat[j] for j in range(3))
                row = jmt(ym)
                for j, x in enumerate(_jt(E, rc, (gc * t[0], gc * t[1], gc * t[2]))):
                    row[j] += x
                BR.append(row)
                AL.append([N * x for x in jmt((t, lat)[k])])  # N J_m^T t, N J_m^T l
    if not KB:
        return Cm, Km
    JN = np.array(JN)
    Km = np.array(KB).T @ JN
    Cm = np.array(CB).T @ JN
    if AL:
        Cm += np.array(AL).T @ np.array(BR)
    return Cm, Km


def _clipped(L: _Wheel, lc: tuple, r: float) -> tuple[float, float]:
    """The clipped traction coefficients (m_t, m_lat) at ``lc`` (:func:`traction_coefficients`)."""
    _, _, _, _, _, v, _ = lc
    g, v0 = L.g, L.v0
    dv = (v[0] - v0[0], v[1] - v0[1], v[2] - v0[2])
    mt = L.mu[0] + g[0][0] * dv[0] + g[0][1] * dv[1] + g[0][2] * dv[2]
    ml = L.mu[1] + g[1][0] * dv[0] + g[1][1] * dv[1] + g[1][2] * dv[2]
    if mt * (v[1] - r * v[0]) > 0.0:
        mt = 0.0
    if ml * v[2] > 0.0:
        ml = 0.0
    size = math.hypot(mt, ml)
    return (mt * (L.cap / size), ml * (L.cap / size)) if size > L.cap else (mt, ml)


def interface_step(geom: WMR3Geometry, inertia: WMR3Inertia, X: Vec, h: float, tau: Vec,
                   wheels: tuple[WheelInterface, ...], n_sub: int = 1,
                   start: StepStart | None = None) -> Vec:
    """Advance the platform state X (24,) over h with the torques ``tau`` held and the
    contact forces of the local models ``wheels`` (module doc): ``n_sub`` ROS2 sub-steps,
    all with the step start's matrix (a W-method: order 2 with any matrix).

    ``start``: :func:`interface_start` at the same X, tau and wheels, if already computed
    (the platform's outputs evaluate it for the net load)."""
    X = np.asarray(X, dtype=float)
    if start is None:
        start = interface_start(geom, inertia, X, tau, wheels)
    Ls = start.wheels
    r1, r2 = geom.wheel.r1, geom.wheel.r2
    tau = [float(x) for x in tau]
    dt = h / int(n_sub)
    gd = GAMMA * dt
    Cm, Km = stiff_matrices(geom, start, h)
    M0 = start.M
    Winv = np.linalg.inv(M0 - gd * Cm - gd * gd * Km)
    WM, WK = Winv @ M0, Winv @ (gd * Km)  # the reduced system's two operators
    sdot = start.sdot
    for k in range(int(n_sub)):
        if k > 0:
            sdot = _stage(PlatformState(geom, inertia, X), r1, r2, tau, Ls)[4]
        s = X[N_Q:]
        # stage 1: f = (s, s'); reduced system for k_s, then k_q = r_q + gamma dt k_s
        k1s = WM @ sdot + WK @ s
        k1q = s + gd * k1s
        X2 = X + dt * np.concatenate((k1q, k1s))
        sdot2 = _stage(PlatformState(geom, inertia, X2), r1, r2, tau, Ls)[4]
        rq, rs = X2[N_Q:] - 2.0 * k1q, sdot2 - 2.0 * k1s
        k2s = WM @ rs + WK @ rq
        k2q = rq + gd * k2s
        X = X + dt * np.concatenate((1.5 * k1q + 0.5 * k2q, 1.5 * k1s + 0.5 * k2s))
    return X
