"""Dynamics of the three-wheeled torus robot and its tip-over stability (lecture 3).

Formulation (equivalent to the lecture's Lagrangian with 27 coordinates, 24
constraints and 24 multipliers)
------------------------------------------------------------------------
The lecture writes M(q) q'' + C q' + G = tau + Psi^T lambda with the 24
constraints Psi q' = 0 (the inverse-kinematics equations) and eliminates the
multipliers. We eliminate them the equivalent way (Kane / Maggi): the
constrained motion has three velocity DOF, the actuated rates
u = (theta_1', theta_2', phi_3'); every body rate is s = N(x) u where N spans
the null space of the no-slip matrix A (:func:`wmr_models.wmr3.body_rates`),
and the contact-coordinate rates follow from Montana's rolling equations. The
Newton-Euler equations of the four bodies (platform, three wheels) projected
onto N give

    M_u(x) u' = N^T Q_s + sum_b [V_b^T (m_b g + F_b) + W_b^T M_b]
                - sum_b [m_b V_b^T a_b^0 + W_b^T (I_b alpha_b^0 + omega_b x I_b omega_b)]

with V_b, W_b the 3 x 3 velocity maps of body b (v_b = V_b u, omega_b = W_b u),
M_u = sum_b m_b V_b^T V_b + W_b^T I_b W_b, Q_s the joint forces on the body
rates (actuator torques tau_1, tau_2 on theta_1, theta_2 and tau_3 on phi_3;
-k delta_i - c delta_i' on each tilt), and a_b^0, alpha_b^0 the velocity-product
("bias") accelerations d/dt(V_b) u, d/dt(W_b) u along the motion at fixed u, in
closed form (:mod:`wmr_models.wmr3.bias`; ``evaluate(..., fd_step=h)`` gives the
central differences that check them, error O(h^2)).
The state is X = (x (27 coordinates), u (3)): 30 first-order ODEs instead
of the lecture's 27 second-order ones, because the no-slip constraints are
built into the coordinates; the holonomic constraints are integrated in
their differentiated form and drift only by the integrator's error.

The 9 contact forces are recovered afterwards from the unprojected equations,
A^T F_c = sum_b [J_b^T (m_b a_b - m_b g - F_b) + ...] - Q_s (least squares;
consistent by construction), giving each wheel's normal load N_i = F_ci . n_i
and its traction ratio |F_t| / N.

Modelling choices the notes leave open
--------------------------------------
* Bodies: platform 10 kg, uniform thin triangular plate with vertices at the
  wheel centres (inertia about its centroid: m (tr(S) 1 - S) with
  S = (1/12) sum_i b_i b_i^T); wheels 1 kg with the lecture's torus inertia
  (:attr:`wmr_models.torus_wheel.TorusWheel.inertia`), centred at the wheel
  centres; a fifth body, the steering link, rotating with phi_3 about the
  steering axis through C3 (inertia only, :class:`WMR3Inertia`). The actuators
  add their reflected rotor inertias n^2 J_r to the diagonal of M_u (joint-space
  model) and the steering joint has viscous friction; the values are ours (the
  lecture's KE has actuator and link terms without data). Why they matter: on a
  plane the steering axis passes through the front contact point, so without them
  the steering torque acts on the front wheel's 0.033 kg m^2 about a diameter
  only; the incline's -0.08 t N m then spins the wheel to the 90 degree
  singularity within 2 s (measured). The tilt links are massless.
* Gravity 9.81 m/s^2 along -z of {0}; on an incline the terrain itself is
  inclined (a graph surface), {0} stays level.
* Contacts are bilateral (no lift-off model): a negative normal load or a
  traction ratio above ``mu`` marks the instant from which the no-slip model
  is no longer valid (reported, the run continues to its end).

Stability and runs: :mod:`wmr_models.wmr3.dynamics_run`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from wmr_models.constants import G_EARTH
from wmr_models.errors import (
    ParameterError,
    SingularGeometryError,
    require_nonnegative,
    require_positive,
)
from wmr_models.surfaces import Surface
from wmr_models.wmr3.bias import bias_accelerations
from wmr_models.wmr3.constraints import constraint_matrix, contact_rates, null_space_rates
from wmr_models.wmr3.geometry import (
    ACTUATED,
    IX,
    N_STATE,
    Vec,
    WMR3Geometry,
    chain_wheel_pose,
    euler_rate_matrix,
    ground_points,
    platform_rotation,
    wheel_contact_and_partials,
    wheel_contact_geometry,
)

__all__ = [
    "N_BODIES",
    "DisturbanceFn",
    "Evaluation",
    "TorqueFn",
    "Motion",
    "WMR3Inertia",
    "body_masses",
    "contact_loads",
    "dynamics_rhs",
    "energy",
    "evaluate",
    "motion",
]

#: Bodies: platform, wheels 1-3, steering link.
N_BODIES = 5


@dataclass(frozen=True)
class WMR3Inertia:
    """Mass model: platform mass (kg), tilt spring (N m/rad) and damper (N m s/rad),
    steering link and actuator rotors.

    Lecture values: 10 kg, 16.24 N m/rad, 0.57 N m s/rad (wheel masses are in
    :class:`~wmr_models.torus_wheel.TorusWheel`). ``platform_inertia`` (3x3,
    kg m^2, in {p} about the centroid) defaults to the thin triangular plate.

    Ours (the lecture's energy has actuator and link terms but gives no values):
    ``steering_inertia`` (kg m^2): the steering link (fork + steering motor
    housing, about 2 kg at a radius of gyration of 0.1 m) about the steering axis,
    a thin disc about that axis rotating with phi_3 (its mass is counted in the
    platform's 10 kg); ``steering_damping`` (N m s/rad): viscous friction of the
    steering gearbox and bearing, torque -c phi_3' on the steering joint;
    ``rotor_inertias`` (kg m^2): reflected rotor inertias n^2 J_r of the three
    actuators on theta_1, theta_2, phi_3 (J_r = 5e-6 kg m^2, gear ratios 60 for
    the drives and 100 for the steering), kinetic energy 0.5 n^2 J_r q'^2 (the
    rotor's share of the platform's rotation, order 1/n, neglected). Set all to 0
    for the bare four-body model.
    """

    platform_mass: float = 10.0
    tilt_stiffness: float = 16.24
    tilt_damping: float = 0.57
    platform_inertia: Vec | None = None
    gravity: float = G_EARTH
    steering_inertia: float = 0.02
    steering_damping: float = 1.0
    rotor_inertias: tuple[float, float, float] = (0.018, 0.018, 0.05)

    def __post_init__(self) -> None:
        require_positive("WMR3Inertia.platform_mass [kg]", self.platform_mass)
        require_nonnegative("WMR3Inertia.tilt_stiffness [N m/rad]", self.tilt_stiffness)
        require_nonnegative("WMR3Inertia.tilt_damping [N m s/rad]", self.tilt_damping)
        require_nonnegative("WMR3Inertia.gravity [m/s^2]", self.gravity)
        require_nonnegative("WMR3Inertia.steering_inertia [kg m^2]", self.steering_inertia)
        require_nonnegative("WMR3Inertia.steering_damping [N m s/rad]", self.steering_damping)
        ri = tuple(float(r) for r in np.asarray(self.rotor_inertias, dtype=float).reshape(-1))
        if len(ri) != 3 or not all(math.isfinite(r) and r >= 0 for r in ri):
            raise ParameterError(
                "WMR3Inertia.rotor_inertias [kg m^2]", self.rotor_inertias, "3 finite values >= 0"
            )
        object.__setattr__(self, "rotor_inertias", ri)
        if self.platform_inertia is not None:
            J = np.asarray(self.platform_inertia, dtype=float)
            if J.shape != (3, 3) or not np.allclose(J, J.T) or np.any(np.linalg.eigvalsh(J) <= 0):
                raise ParameterError(
                    "WMR3Inertia.platform_inertia [kg m^2]", J, "symmetric positive definite 3x3"
                )

    def plate_inertia(self, geom: WMR3Geometry) -> Vec:
        """Platform inertia in {p} about the centroid (kg m^2)."""
        if self.platform_inertia is not None:
            return np.asarray(self.platform_inertia, dtype=float)
        B = geom.attachments
        S = sum(np.outer(b, b) for b in B) / 12.0
        return self.platform_mass * (np.trace(S) * np.eye(3) - S)


TorqueFn = Callable[[float, Vec], ArrayLike]
DisturbanceFn = Callable[[float, Vec], tuple[ArrayLike, ArrayLike]]


class _Kin:
    """Velocity maps at one state: N, body Jacobians, chain geometry."""

    __slots__ = ("N", "J", "W", "ch", "Rp", "A", "pos")

    def __init__(self, geom: WMR3Geometry, ground: Surface, x: Vec, P=None) -> None:
        ch = chain_wheel_pose(geom, x)
        if P is None:
            P = ground_points(ground, x)
        A = constraint_matrix(x, ch, P)
        self.A = A
        self.N = null_space_rates(A)
        E = euler_rate_matrix(x[3], x[4])
        Rp = platform_rotation(x[3], x[4], x[5])
        # bodies: 0 platform, 1-3 wheels, 4 steering link (rotates with phi_3 about the
        # steering axis through C3)
        J = np.zeros((N_BODIES, 3, 12))
        W = np.zeros((N_BODIES, 3, 12))
        J[:, :, 0:3] = _EYE3
        W[:, :, 3:6] = E
        # wheel i: -[C_i - p]x E, column j = E_j x (C_i - p) (scalar code)
        p0, p1, p2 = x[0:3].tolist()
        Ec = E.T.tolist()
        blocks = []
        for g in ch:
            c0, c1, c2 = g.C_chain.tolist()
            d0, d1, d2 = c0 - p0, c1 - p1, c2 - p2
            cols = [(e1 * d2 - e2 * d1, e2 * d0 - e0 * d2, e0 * d1 - e1 * d0) for e0, e1, e2 in Ec]
            blocks.append([[cols[0][r], cols[1][r], cols[2][r]] for r in range(3)])
        J[1:4, :, 3:6] = blocks
        for i in range(3):
            c0, c1 = IX.joints(i)
            W[1 + i, :, c0] = ch[i].axes[0]
            W[1 + i, :, c1] = ch[i].axes[1]
        J[4] = J[3]
        W[4, :, 11] = ch[2].axes[0]
        self.J, self.W, self.ch, self.Rp = J, W, ch, Rp
        self.pos = np.array([x[0:3]] + [g.C_chain for g in ch] + [ch[2].C_chain])

    def velocities(self, u: Vec) -> tuple[Vec, Vec]:
        s = self.N @ u
        return self.J @ s, self.W @ s


_UNACTUATED = [j for j in range(12) if j not in ACTUATED]
_ACT_IDX = np.array(ACTUATED)
_EYE3 = np.eye(3)


#: the Levi-Civita symbol: (a x b)_i = eps_ijk a_j b_k
_EPS = np.zeros((3, 3, 3))
_EPS[0, 1, 2] = _EPS[1, 2, 0] = _EPS[2, 0, 1] = 1.0
_EPS[0, 2, 1] = _EPS[2, 1, 0] = _EPS[1, 0, 2] = -1.0


def _cross(a: Vec, b: Vec) -> Vec:
    """a x b along the last axis, broadcasting (what np.cross gives, in one einsum: the products
    with the symbol's zeros and ones are exact, so the values are a1 b2 - a2 b1, ...)."""
    return np.einsum("ijk,...j,...k->...i", _EPS, a, b)


def _body_velocities(geom: WMR3Geometry, ground: Surface, x: Vec, u: Vec) -> tuple[Vec, Vec]:
    """(v, omega) (5, 3) of the bodies at x for actuated rates u: what
    ``_Kin(geom, ground, x).velocities(u)`` gives, without the velocity maps (one
    right-hand side of the no-slip system instead of the null space)."""
    ch = chain_wheel_pose(geom, x)
    A = constraint_matrix(x, ch, ground_points(ground, x))
    s = np.zeros(12)
    s[list(ACTUATED)] = u
    try:
        s[_UNACTUATED] = np.linalg.solve(A[:, _UNACTUATED], -(A[:, list(ACTUATED)] @ u))
    except np.linalg.LinAlgError as exc:
        raise SingularGeometryError(
            "no-slip rate system is singular (e.g. the front wheel steered by 90 degrees)"
        ) from exc
    wp = euler_rate_matrix(x[3], x[4]) @ s[3:6]
    v, w = np.empty((N_BODIES, 3)), np.empty((N_BODIES, 3))
    v[0], w[0] = s[0:3], wp
    d = np.array([g.C_chain for g in ch]) - x[0:3]
    v[1:4] = s[0:3] + _cross(wp, d)
    for i in range(3):
        c0, c1 = IX.joints(i)
        w[1 + i] = wp + ch[i].axes[0] * s[c0] + ch[i].axes[1] * s[c1]
    v[4] = v[3]
    w[4] = wp + ch[2].axes[0] * s[11]
    return v, w


def body_masses(geom: WMR3Geometry, inertia: WMR3Inertia) -> Vec:
    """Masses (kg) of the five bodies: platform, wheels 1-3, steering link (massless)."""
    m = geom.wheel.mass
    return np.array([inertia.platform_mass, m, m, m, 0.0])


_FRAME_INERTIAS: dict[tuple[int, int], tuple[WMR3Geometry, WMR3Inertia, Vec]] = {}


def _body_frame_inertias(geom: WMR3Geometry, inertia: WMR3Inertia) -> Vec:
    """(5, 3, 3) inertias of the bodies in their own frames (kg m^2), kept per
    (geometry, inertia) pair (both frozen)."""
    hit = _FRAME_INERTIAS.get((id(geom), id(inertia)))
    if hit is not None and hit[0] is geom and hit[1] is inertia:
        return hit[2]
    Js = inertia.steering_inertia
    # steering link: thin disc about the steering axis z_p (axisymmetric, so R_p suffices)
    out = np.array([inertia.plate_inertia(geom), *([geom.wheel.inertia] * 3),
                    np.diag([Js / 2, Js / 2, Js])])
    out.setflags(write=False)
    if len(_FRAME_INERTIAS) > 64:
        _FRAME_INERTIAS.clear()
    _FRAME_INERTIAS[(id(geom), id(inertia))] = (geom, inertia, out)
    return out


def _body_inertias(geom: WMR3Geometry, inertia: WMR3Inertia, k: _Kin) -> Vec:
    R = np.array([k.Rp, k.ch[0].R_chain, k.ch[1].R_chain, k.ch[2].R_chain, k.Rp])
    return R @ _body_frame_inertias(geom, inertia) @ R.transpose(0, 2, 1)


class Evaluation:
    """Everything at one (t, X): rates, accelerations, loads."""

    __slots__ = (
        "xdot",
        "udot",
        "v",
        "w",
        "a",
        "alpha",
        "I0",
        "masses",
        "pos",
        "kin",
        "Fd",
        "Md",
        "Qs",
        "s",
        "x",
        "contacts",
    )


class Motion:
    """The state-only part of an evaluation at X: contact geometry, velocity maps, body
    rates, x' and the bias accelerations (no torques; :func:`motion`)."""

    __slots__ = ("X", "x", "u", "cps", "kin", "s", "xdot", "v", "w", "a0", "al0", "m", "I0",
                 "V", "Om", "fd_step")


def motion(geom: WMR3Geometry, ground: Surface, inertia: WMR3Inertia, X: ArrayLike,
           fd_step: float | None = None) -> Motion:
    """What :func:`evaluate` computes at X before the torques enter (reusable by
    :func:`evaluate` and the state outputs at the same X)."""
    X = np.asarray(X, dtype=float)
    x, u = X[:N_STATE], X[N_STATE:]
    cps = [wheel_contact_and_partials(geom, ground, x[IX.q(i)]) for i in range(3)]
    kin = _Kin(geom, ground, x, [c.P for c, _ in cps])
    s = kin.N @ u
    xdot = np.concatenate((s, contact_rates(geom, ground, x, s, kin.ch, [c for c, _ in cps])))
    # Bias accelerations: d/dt of (v_b, omega_b) at fixed u
    if fd_step is None:
        a0, al0 = bias_accelerations(x, s, xdot, kin.ch, [c.P for c, _ in cps],
                                     [(pg.f_u, pg.f_v) for _, pg in cps], kin.A)
    else:
        h = fd_step
        vp, wp = _body_velocities(geom, ground, x + h * xdot, u)
        vm, wm = _body_velocities(geom, ground, x - h * xdot, u)
        a0 = (vp - vm) / (2 * h)
        al0 = (wp - wm) / (2 * h)
    mo = Motion()
    mo.X, mo.x, mo.u, mo.cps, mo.kin, mo.s, mo.xdot = X, x, u, cps, kin, s, xdot
    mo.v, mo.w, mo.a0, mo.al0 = kin.J @ s, kin.W @ s, a0, al0
    mo.m, mo.I0 = body_masses(geom, inertia), _body_inertias(geom, inertia, kin)
    mo.V, mo.Om = kin.J @ kin.N, kin.W @ kin.N  # (5, 3, 3)
    mo.fd_step = fd_step
    return mo


def evaluate(
    geom: WMR3Geometry,
    ground: Surface,
    inertia: WMR3Inertia,
    t: float,
    X: ArrayLike,
    torques: TorqueFn,
    disturbance: DisturbanceFn | None = None,
    fd_step: float | None = None,
    motion_at_X: Motion | None = None,
) -> Evaluation:
    """Rates and body accelerations at (t, X) (see module docstring). ``fd_step``:
    None for the closed-form bias accelerations, or the step (s) of the central
    differences that check them. ``motion_at_X``: :func:`motion` at this X (same
    ``fd_step``), computed here when None."""
    X = np.asarray(X, dtype=float)
    mo = motion_at_X
    if mo is None or mo.fd_step != fd_step or not np.array_equal(mo.X, X):
        mo = motion(geom, ground, inertia, X, fd_step)
    x, s, kin, w, m, I0, V, Om = mo.x, mo.s, mo.kin, mo.w, mo.m, mo.I0, mo.V, mo.Om
    tau = np.asarray(torques(t, X), dtype=float).reshape(3)
    Qs = np.zeros(12)
    Qs[_ACT_IDX] = tau
    Qs[9:11] = -inertia.tilt_stiffness * x[9:11] - inertia.tilt_damping * s[9:11]
    Qs[11] -= inertia.steering_damping * s[11]
    g = np.array([0.0, 0.0, -inertia.gravity])
    if disturbance is not None:
        Fd, Md = (np.asarray(a, dtype=float).reshape(3) for a in disturbance(t, X))
    else:
        Fd, Md = np.zeros(3), np.zeros(3)
    # M_u = sum_b m_b V_b^T V_b + Om_b^T I_b Om_b (+ rotors); f as in the module docstring
    Mu = np.diag(inertia.rotor_inertias) + np.einsum("b,bji,bjk->ik", m, V, V) + np.einsum(
        "bji,bjk,bkl->il", Om, I0, Om)
    Iw = np.einsum("bij,bj->bi", I0, w)
    Ia = np.einsum("bij,bj->bi", I0, mo.al0)
    lin = m[:, None] * (g - mo.a0)
    lin[0] += Fd
    rot = -(Ia + _cross(w, Iw))
    rot[0] += Md
    f = kin.N.T @ Qs + np.einsum("bji,bj->i", V, lin) + np.einsum("bji,bj->i", Om, rot)
    udot = np.linalg.solve(Mu, f)
    ev = Evaluation()
    ev.xdot, ev.udot, ev.v, ev.w = mo.xdot, udot, mo.v, w
    ev.a = np.einsum("bij,j->bi", V, udot) + mo.a0
    ev.alpha = np.einsum("bij,j->bi", Om, udot) + mo.al0
    ev.I0, ev.masses, ev.pos, ev.kin, ev.Fd, ev.Md, ev.Qs, ev.s = I0, m, kin.pos, kin, Fd, Md, Qs, s
    ev.x, ev.contacts = x, [c for c, _ in mo.cps]  # each wheel's ContactGeometry
    return ev


def dynamics_rhs(
    geom: WMR3Geometry,
    ground: Surface,
    inertia: WMR3Inertia,
    torques: TorqueFn,
    disturbance: DisturbanceFn | None = None,
) -> Callable[[float, Vec], Vec]:
    """X' = F(t, X), X = (27 coordinates, theta_1', theta_2', phi_3'), for ``solve_ivp``.

    ``torques(t, X)`` returns (tau_1, tau_2, tau_3) (N m); ``disturbance(t, X)``
    returns (F_dist (N), M_dist (N m)) on the platform, in {0}.
    """

    def rhs(t: float, X: Vec) -> Vec:
        ev = evaluate(geom, ground, inertia, t, X, torques, disturbance)
        return np.concatenate((ev.xdot, ev.udot))

    return rhs


def energy(geom: WMR3Geometry, ground: Surface, inertia: WMR3Inertia, X: ArrayLike) -> Vec:
    """(kinetic, gravitational + spring potential) energy (J) at X."""
    X = np.asarray(X, dtype=float)
    x, u = X[:N_STATE], X[N_STATE:]
    kin = _Kin(geom, ground, x)
    v, w = kin.velocities(u)
    m = body_masses(geom, inertia)
    I0 = _body_inertias(geom, inertia, kin)
    ke = 0.5 * sum(m[b] * v[b] @ v[b] + w[b] @ I0[b] @ w[b] for b in range(N_BODIES))
    ke += 0.5 * float(np.asarray(inertia.rotor_inertias) @ (u * u))
    pe = inertia.gravity * float(m @ kin.pos[:, 2]) + 0.5 * inertia.tilt_stiffness * float(
        x[9:11] @ x[9:11]
    )
    return np.array([ke, pe])


def contact_loads(geom, ground, inertia, ev: Evaluation, x: Vec) -> tuple[Vec, Vec, Vec, Vec, Vec]:
    """(f_r, n_r, com, contact forces (3, 3), normals (3, 3)) at one evaluation."""
    m, a, al, I0, w, pos = ev.masses, ev.a, ev.alpha, ev.I0, ev.w, ev.pos
    g = np.array([0.0, 0.0, -inertia.gravity])
    com = (m @ pos) / m.sum()
    f_r = m.sum() * g + ev.Fd - (m[:, None] * a).sum(axis=0)
    n_r = ev.Md + _cross(pos[0] - com, ev.Fd)
    Ia = (I0 @ al[:, :, None])[:, :, 0]
    gyro = _cross(w, (I0 @ w[:, :, None])[:, :, 0])
    ma = m[:, None] * a
    n_r = n_r - (Ia + gyro + _cross(pos - com, ma)).sum(axis=0)
    # Contact forces: A^T F = sum_b J^T (m a - m g - F) + W^T (I al + w x I w - M) - Q_s.
    kin = ev.kin
    r = -ev.Qs.copy()
    r[list(ACTUATED)] += np.asarray(inertia.rotor_inertias) * ev.udot
    lin = ma - m[:, None] * g
    lin[0] -= ev.Fd
    rot = Ia + gyro
    rot[0] -= ev.Md
    r += np.einsum("bji,bj->i", kin.J, lin) + np.einsum("bji,bj->i", kin.W, rot)
    # least squares of the consistent 12 x 9 system A^T F = r by its normal equations
    # (A has full row rank; cond(A) is about 7-10 along the cases, so cond(A A^T) ~ 1e2)
    A = kin.A
    F = np.linalg.solve(A @ A.T, A @ r)
    if ev.contacts is not None and np.array_equal(ev.x, x):
        normals = np.array([c.n_g for c in ev.contacts])
    else:
        normals = np.array(
            [wheel_contact_geometry(geom, ground, x[IX.q(i)]).n_g for i in range(3)]
        )
    return f_r, n_r, com, F.reshape(3, 3), normals
