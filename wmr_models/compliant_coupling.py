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
  the secant through zero slip (:func:`_slopes`); ``omega = v_surf / (r1 + r2)``,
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

from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia
from wmr_models.wmr3_platform import N_Q, PlatformKinematics, mass_and_forces

__all__ = ["LocalContact", "WheelInterface", "interface_forces", "interface_step",
           "local_contact", "start_values"]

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


def _slopes(wi: WheelInterface, N0: float, v0: Vec, r: float) -> Vec:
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


def _coefficients(wi: WheelInterface, lc: LocalContact, v0: Vec, N0: float,
                  r: float) -> Vec:
    """(m_t, m_lat): the linearised traction coefficients, clipped (module doc): a
    component that would push along its slip velocity is 0, the resultant at most
    max(|m0|, mu_max)."""
    m = wi.mu + _slopes(wi, N0, v0, r) @ (lc.v - v0)
    if m[0] * (lc.v[1] - r * lc.v[0]) > 0.0:  # v_slip_long = v_roll - r omega
        m[0] = 0.0
    if m[1] * lc.v[2] > 0.0:  # v_slip_lat
        m[1] = 0.0
    cap = max(math.hypot(wi.mu[0], wi.mu[1]), wi.mu_max)
    size = math.hypot(m[0], m[1])
    return m * (cap / size) if size > cap else m


def _normal(wi: WheelInterface, lc: LocalContact) -> float:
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
        N[i] = _normal(wheels[i], lc)
        m = _coefficients(wheels[i], lc, v0[i], N0[i], r)
        F[i] = N[i] * (lc.n + m[0] * lc.t + m[1] * lc.l)
        P[i] = lc.p
    return F, P, N


def start_values(geom: WMR3Geometry, kin: PlatformKinematics,
                 wheels: tuple[WheelInterface, ...]) -> tuple[Vec, Vec]:
    """(v0 (3, 3), N0 (3,)): traction inputs (omega, v_roll, v_lat) and loads at ``kin``."""
    lcs = _wheel_states(geom, kin, wheels)
    return (np.array([lc.v for lc in lcs]),
            np.array([_normal(w, lc) for w, lc in zip(wheels, lcs, strict=True)]))


def _stiff_matrices(geom: WMR3Geometry, kin: PlatformKinematics,
                    wheels: tuple[WheelInterface, ...], base: tuple, dt: float
                    ) -> tuple[Vec, Vec]:
    """(C, K) (12, 12): d(generalised contact force)/d(rates, coordinates), stiff part.

    A wheel counts as in contact when it is, or will be within ``dt`` at its current
    gap rate (so that a touch-down inside the sub-step is implicit too)."""
    v0, N0 = base
    r = geom.wheel.r1 + geom.wheel.r2
    Cm, Km = np.zeros((N_Q, N_Q)), np.zeros((N_Q, N_Q))
    for i, lc in enumerate(_wheel_states(geom, kin, wheels)):
        wi = wheels[i]
        if lc.gap + dt * min(lc.gap_rate, 0.0) >= 0.0:
            continue
        N = _normal(wi, lc)
        n, t, lat = lc.n, lc.t, lc.l
        rho = lc.p - kin.pos[1 + i]
        Jc = kin.J[1 + i]
        Jm = Jc - np.array([[0.0, -rho[2], rho[1]], [rho[2], 0.0, -rho[0]],
                            [-rho[1], rho[0], 0.0]]) @ kin.W[1 + i]  # fmt: skip
        m = _coefficients(wi, lc, v0[i], N0[i], r)
        b = n + m[0] * t + m[1] * lat
        g = _slopes(wi, N0[i], v0[i], r)
        # d(omega, v_roll, v_lat)/dv_m and /dv_c (3 x 3 each)
        dvm = np.array([-t / r, np.zeros(3), lat])
        dvc = np.array([t / r, t, np.zeros(3)])
        tl = np.column_stack((t, lat))  # 3 x 2
        Gm = N * tl @ (g @ dvm) + wi.dN_dgap_rate * np.outer(b, n)
        Gc = N * tl @ (g @ dvc)
        Km += Jm.T @ (wi.dN_dgap * np.outer(b, n)) @ Jm
        Cm += Jm.T @ (Gm @ Jm + Gc @ Jc)
    return Cm, Km


def _accel(geom, inertia, X, tau, wheels, base, kin=None):
    """(kin, M, s') at X with the local models' forces."""
    if kin is None:
        kin = PlatformKinematics(geom, inertia, X[:N_Q], X[N_Q:])
    F, P, _ = interface_forces(geom, kin, wheels, base)
    M, f = mass_and_forces(geom, inertia, kin, X, tau, F, P)
    return kin, M, np.linalg.solve(M, f)


def interface_step(geom: WMR3Geometry, inertia: WMR3Inertia, X: Vec, h: float, tau: Vec,
                   wheels: tuple[WheelInterface, ...], n_sub: int = 1) -> Vec:
    """Advance the platform state X (24,) over h with the torques ``tau`` held and the
    contact forces of the local models ``wheels`` (module doc): ``n_sub`` ROS2 sub-steps,
    all with the step start's matrix (a W-method: order 2 with any matrix)."""
    X = np.asarray(X, dtype=float)
    kin = PlatformKinematics(geom, inertia, X[:N_Q], X[N_Q:])
    base = start_values(geom, kin, wheels)
    dt = h / int(n_sub)
    gd = GAMMA * dt
    Cm, Km = _stiff_matrices(geom, kin, wheels, base, h)
    for k in range(int(n_sub)):
        kin, M, sdot = _accel(geom, inertia, X, tau, wheels, base, kin if k == 0 else None)
        if k == 0:
            M0 = M
            Winv = np.linalg.inv(M - gd * Cm - gd * gd * Km)
            gK = gd * Km
        s = X[N_Q:]
        # stage 1: f = (s, s'); reduced system for k_s, then k_q = r_q + gamma dt k_s
        k1s = Winv @ (M0 @ sdot + gK @ s)
        k1q = s + gd * k1s
        X2 = X + dt * np.concatenate((k1q, k1s))
        _, _, sdot2 = _accel(geom, inertia, X2, tau, wheels, base)
        rq, rs = X2[N_Q:] - 2.0 * k1q, sdot2 - 2.0 * k1s
        k2s = Winv @ (M0 @ rs + gK @ rq)
        k2q = rq + gd * k2s
        X = X + dt * np.concatenate((1.5 * k1q + 0.5 * k2q, 1.5 * k1s + 0.5 * k2s))
    return X
