"""Single torus-shaped wheel on uneven terrain: frames, kinematics, dynamics (lecture 2).

Contact coordinates q = (u_w, v_w, u_g, v_g, psi): (u_w, v_w) are the
parameters of the lecture's torus :class:`~wmr_models.surfaces.Torus` at the
contact point, (u_g, v_g) those of the ground surface (for a terrain graph
the ground x, y of {0}), psi the angle of the slide's {1} -> {2} transform.
The contact equations are :mod:`wmr_models.contact` with surface 1 = wheel,
surface 2 = ground; omega is the wheel's angular velocity relative to the
ground, in components of the wheel contact frame {2} (= C_l1).

Frame chain (slide "KINEMATIC ANALYSIS (CONTD.)")
--------------------------------------------------
0_w[T] = 0_1[T] 1_2[T] 2_3[T] 3_4[T] 4_w[T] with the slide's matrices, where
0_1[T] has the ground frame {f_u/|f_u|, n x f_u/|f_u|, n} and origin f(u_g, v_g)
(= (u_g, v_g, h) for a graph). One correction: with the slide's 3_4[T] at
v = v_w, the contact point in {w} is (r1 cos u, -cos v rho, sin v rho), the
torus parameterised at pi - v_w, not the torus of the slide's parametric
equation. We evaluate 3_4[T] at v = pi - v_w, so the chain's {2} is exactly
the Gauss frame of the slide's torus at (u_w, v_w) (tested). With that, the
chain equals :func:`wmr_models.contact.relative_pose` (tested).

Dynamics formulation (the slides name a Lagrangian with multipliers)
--------------------------------------------------------------------
Newton-Euler of the rigid torus with the no-slip constraint eliminated, which
is the same motion as the Lagrangian one with the constraint forces as
multipliers:

* state x = (q, omega_0): q the five contact coordinates, omega_0 the wheel's
  angular velocity in {0} (rad/s). Three velocity DOF, as the lecture says.
* configuration: q' from Montana's pure-rolling equations (v_x = v_y = v_z = 0),
  so the contact and no-slip constraints hold by construction and do not drift;
  the pose follows from the chain.
* balance of angular momentum about the centre C with contact force F
  (m a_C = F + m g + F_ext) and no-slip v_C = omega x (C - P):

      (I_0 + m(|r|^2 1 - r r^T)) omega' = -omega x I_0 omega - m r x (omega x (omega x r))
                                          - m r x (omega x p') - r x (m g + F_ext) + tau_ext

  with r = P - C (centre to contact), I_0 = R I_w R^T, p' the velocity of the
  geometric contact point on the ground. The contact force does no work
  (no slip), so E = 1/2 omega.I_0 omega + 1/2 m |v_C|^2 + m g z_C is conserved
  when F_ext = tau_ext = 0; the integrator's error is the only drift.
* gravity g = 9.81 m/s^2 along -z of {0}. The normal force is not checked for
  sign (no lift-off model): :func:`contact_force` returns it for inspection.

Slip check: :func:`slip_velocity` differentiates the chain pose numerically
along q' (4th-order central difference) and returns the velocity of the wheel's
material point at the contact, independent of the contact equations' forms.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wmr_models.constants import G_EARTH
from wmr_models.contact import (
    contact_frame_rotation,
    pose_rate,
    rolling_rates,
    twist_from_pose_rate,
)
from wmr_models.errors import ParameterError, SimulationError, require_positive
from wmr_models.integrate import Solution, TimeResponse, integrate, sample_times
from wmr_models.surfaces import GraphSurface, Surface, Torus

__all__ = [
    "TorusWheel",
    "WheelState",
    "WheelTrajectory",
    "contact_force",
    "dynamics_rhs",
    "energy",
    "initial_rolling_state",
    "kinematics_rhs",
    "simulate_dynamics",
    "simulate_kinematics",
    "slide_chain",
    "slip_velocity",
    "wheel_pose",
    "wheel_state",
]

Vec = NDArray[np.float64]



@dataclass(frozen=True)
class TorusWheel:
    """Torus-shaped wheel: tube radius r1 (m) < centre-circle radius r2 (m), mass (kg).

    Lecture values: r1 = 0.05 m, r2 = 0.25 m, m_w = 1 kg. The axle is the x
    axis of {w}; the tread (outer equator) is u_w = pi/2.
    """

    r1: float = 0.05
    r2: float = 0.25
    mass: float = 1.0
    surface: Torus = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "mass", require_positive("TorusWheel.mass [kg]", self.mass))
        # Torus validates r1, r2 > 0 and r1 < r2.
        surf = Torus(self.r1, self.r2)
        object.__setattr__(self, "r1", surf.r1)
        object.__setattr__(self, "r2", surf.r2)
        object.__setattr__(self, "surface", surf)

    @property
    def inertia(self) -> Vec:
        """Slide's [I_w] about the centre in {w} (kg m^2): solid torus, axle along x.

        diag(m (3 r1^2 + 4 r2^2)/4, m (5 r1^2 + 4 r2^2)/8, m (5 r1^2 + 4 r2^2)/8).
        """
        m, a, b = self.mass, self.r1, self.r2
        d = m * (5 * a * a + 4 * b * b) / 8
        return np.diag([m * (3 * a * a + 4 * b * b) / 4, d, d])


def slide_chain(wheel: TorusWheel, ground: Surface, q: ArrayLike) -> list[Vec]:
    """The slide's five 4x4 matrices [0_1T, 1_2T, 2_3T, 3_4T, 4_wT] at q.

    3_4T is evaluated at v = pi - v_w (see module docstring).
    """
    u_w, v_w, u_g, v_g, psi = (float(c) for c in q)
    T01 = np.eye(4)
    T01[:3, :3] = ground.frame(u_g, v_g)
    T01[:3, 3] = ground.point(u_g, v_g)
    T12 = np.eye(4)
    T12[:3, :3] = contact_frame_rotation(psi)
    su, cu = math.sin(u_w), math.cos(u_w)
    T23 = np.array(
        [[su, 0.0, cu, 0.0], [0.0, 1.0, 0.0, 0.0], [-cu, 0.0, su, -wheel.r1], [0.0, 0.0, 0.0, 1.0]]
    )
    v34 = math.pi - v_w
    sv, cv = math.sin(v34), math.cos(v34)
    T34 = np.array(
        [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, -sv, cv, 0.0],
            [0.0, -cv, -sv, -wheel.r2],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )
    T4w = np.diag([-1.0, 1.0, -1.0, 1.0])
    return [T01, T12, T23, T34, T4w]


def wheel_pose(wheel: TorusWheel, ground: Surface, q: ArrayLike) -> Vec:
    """0_w[T]: 4x4 pose of the wheel frame {w} (centre, axle = x) in {0}."""
    T01, T12, T23, T34, T4w = slide_chain(wheel, ground, q)
    return T01 @ T12 @ T23 @ T34 @ T4w


class WheelState(NamedTuple):
    """Geometry at one configuration (all in {0}, m)."""

    R: Vec  # 3x3 orientation of {w}
    centre: Vec  # wheel centre C
    contact: Vec  # contact point P (on the ground)
    R02: Vec  # axes of the wheel contact frame {2} (= C_l1)
    ground_frame: Vec  # axes of the ground contact frame {1} (= C_l2)


def wheel_state(wheel: TorusWheel, ground: Surface, q: ArrayLike) -> WheelState:
    """Pose and contact frames at q (fast path, no 4x4 products)."""
    _, Eg, _ = ground.frame_and_forms(q[2], q[3])
    return _state(wheel, ground, q, Eg)


def _state(wheel: TorusWheel, ground: Surface, q: ArrayLike, Eg: Vec) -> WheelState:
    pw, Ew, _ = wheel.surface.frame_and_forms(q[0], q[1])
    P = ground.point(q[2], q[3])
    R02 = Eg @ contact_frame_rotation(q[4])
    R = R02 @ Ew.T
    C = P - R @ pw.f
    return WheelState(R, C, P, R02, Eg)


def kinematics_rhs(
    wheel: TorusWheel, ground: Surface, omega: Callable[[float, Vec], ArrayLike]
) -> Callable[[float, Vec], Vec]:
    """q' = F(t, q) for pure rolling with ``omega(t, q)`` given in {2} (rad/s)."""
    ws = wheel.surface

    def rhs(t: float, q: Vec) -> Vec:
        fw = ws.forms(q[0], q[1])
        fg = ground.forms(q[2], q[3])
        return rolling_rates(fw, fg, q[4], omega(t, q)).as_array()

    return rhs


def _dyn_terms(
    wheel: TorusWheel,
    ground: Surface,
    x: Vec,
    F_ext: Vec | None = None,
    tau_ext: Vec | None = None,
) -> tuple[Vec, Vec, WheelState, Vec]:
    q, w = x[:5], x[5:8]
    _, Eg, fg = ground.frame_and_forms(q[2], q[3])
    fw = wheel.surface.forms(q[0], q[1])
    st = _state(wheel, ground, q, Eg)
    rates = rolling_rates(fw, fg, q[4], st.R02.T @ w)
    pdot = Eg[:, :2] @ (fg.M @ rates.du2)
    m = wheel.mass
    r = st.contact - st.centre
    I0 = st.R @ wheel.inertia @ st.R.T
    A = I0 + m * (float(r @ r) * np.eye(3) - np.outer(r, r))
    grav = np.array([0.0, 0.0, -m * G_EARTH])
    if F_ext is not None:
        grav = grav + F_ext
    b = (
        -np.cross(w, I0 @ w)
        - m * np.cross(r, np.cross(w, np.cross(w, r)))
        - m * np.cross(r, np.cross(w, pdot))
        - np.cross(r, grav)
    )
    if tau_ext is not None:
        b = b + tau_ext
    wdot = np.linalg.solve(A, b)
    return rates.as_array(), wdot, st, pdot


def dynamics_rhs(
    wheel: TorusWheel,
    ground: Surface,
    force: Callable[[float, Vec], tuple[ArrayLike, ArrayLike]] | None = None,
) -> Callable[[float, Vec], Vec]:
    """x' = F(t, x), x = (q, omega_0) (8,), for :func:`scipy.integrate.solve_ivp`.

    ``force(t, x)`` may return (F_ext, tau_ext) in {0} (N at the centre, N m);
    default none (the lecture's tau = 0).
    """

    def rhs(t: float, x: Vec) -> Vec:
        if force is None:
            qd, wd, _, _ = _dyn_terms(wheel, ground, x)
        else:
            F, tau = force(t, x)
            qd, wd, _, _ = _dyn_terms(
                wheel, ground, x, np.asarray(F, float), np.asarray(tau, float)
            )
        return np.concatenate((qd, wd))

    return rhs


def contact_force(wheel: TorusWheel, ground: Surface, x: ArrayLike) -> Vec:
    """Contact force on the wheel F = m a_C - m g (N, in {0}), no external load."""
    x = np.asarray(x, dtype=float)
    _, wdot, st, pdot = _dyn_terms(wheel, ground, x)
    w = x[5:8]
    r = st.contact - st.centre
    a_c = -np.cross(wdot, r) - np.cross(w, np.cross(w, r)) - np.cross(w, pdot)
    return wheel.mass * (a_c - np.array([0.0, 0.0, -G_EARTH]))


def energy(wheel: TorusWheel, ground: Surface, x: ArrayLike) -> tuple[float, float]:
    """(kinetic, potential) energy (J) of state x = (q, omega_0); PE = m g z_C."""
    x = np.asarray(x, dtype=float)
    st = wheel_state(wheel, ground, x[:5])
    w = x[5:8]
    I0 = st.R @ wheel.inertia @ st.R.T
    vc = np.cross(w, st.centre - st.contact)
    ke = 0.5 * float(w @ I0 @ w) + 0.5 * wheel.mass * float(vc @ vc)
    return ke, wheel.mass * G_EARTH * float(st.centre[2])


def slip_velocity(
    wheel: TorusWheel, ground: Surface, q: ArrayLike, qdot: ArrayLike
) -> tuple[Vec, Vec]:
    """Independent slip check from the chain: (slip velocity (m/s), omega (rad/s)), in {0}.

    The wheel pose 0_w[T](q) is differentiated numerically along q'; the slip
    is the velocity of the wheel's material point at the contact point.
    """
    q = np.asarray(q, dtype=float)
    T = wheel_pose(wheel, ground, q)
    Td = pose_rate(lambda z: wheel_pose(wheel, ground, z), q, qdot)
    return twist_from_pose_rate(T, Td, ground.point(q[2], q[3]))


def initial_rolling_state(
    wheel: TorusWheel,
    ground: Surface,
    x: float,
    y: float,
    heading: float,
    speed: float = 0.0,
    tilt: float = 0.0,
    v_w: float = 0.0,
) -> Vec:
    """State x0 = (q0, omega_0) of a wheel rolling without slip on ``ground``.

    Contact at ground parameters (x, y) (for a terrain graph: ground x, y in m),
    wheel tilt ``tilt`` (rad; contact at u_w = pi/2 - tilt), contact direction of
    travel ``heading`` (rad, angle of its projection on the x-y plane of {0}),
    centre speed ``speed`` (m/s) with angular velocity along the contact-frame
    x axis only (no spin about the normal, no tilting rate). The constraints
    hold exactly: they are built into the coordinates.
    """
    u_w = math.pi / 2 - float(tilt)
    if not 0 < u_w < math.pi:
        raise ParameterError("tilt [rad]", tilt, "in (-pi/2, pi/2)")
    Eg = ground.frame(x, y)
    # Tangent direction t = alpha x_g + beta y_g whose x-y projection is along heading.
    P2 = Eg[:2, :2]
    ab = np.linalg.solve(P2, np.array([math.cos(heading), math.sin(heading)]))
    ab /= np.linalg.norm(ab)
    # In the slides' convention the wheel's y axis {2} is -sin psi x_g - cos psi y_g.
    psi = math.atan2(-ab[0], -ab[1])
    q0 = np.array([u_w, float(v_w), float(x), float(y), psi])
    st = wheel_state(wheel, ground, q0)
    # Centre velocity omega x (C - P) along +y_2 for omega = w_x x_2 (checked in tests).
    arm = float(np.linalg.norm(np.cross(st.R02[:, 0], st.centre - st.contact)))
    w2 = np.array([float(speed) / arm, 0.0, 0.0])
    return np.concatenate((q0, st.R02 @ w2))


@dataclass
class WheelTrajectory(TimeResponse):
    """Sampled single-wheel run (all in {0}; how it ended: :class:`TimeResponse`).

    t (N,) s; q (N, 5); omega (N, 3) rad/s, wheel angular velocity in {0};
    centre, contact (N, 3) m; slip (N, 3) m/s (independent chain check);
    kinetic, potential (N,) J (dynamics only, else NaN); ``status``: why it stopped.
    """

    q: Vec
    omega: Vec
    centre: Vec
    contact: Vec
    slip: Vec
    kinetic: Vec
    potential: Vec

    @property
    def status(self) -> str:
        """The solver's message, or ``stopped early at t = ... s: <event>``."""
        return self.message

    @property
    def max_slip_speed(self) -> float:
        """max_t |slip| (m/s)."""
        return float(np.max(np.linalg.norm(self.slip, axis=1)))

    def energy_drift_rel(self) -> float:
        """max|E - E(0)| / max(KE): energy drift relative to the run's kinetic energy scale."""
        E = self.kinetic + self.potential
        return float(np.max(np.abs(E - E[0])) / max(float(np.max(self.kinetic)), 1e-300))


def _events(
    ground: Surface,
    margin: float,
    domain: tuple[float, float, float, float] | None,
    max_tilt: float,
) -> dict[str, Callable[[float, Vec], float]]:
    """Terminal events by name: contact near the ground domain's edge; wheel tilted past
    max_tilt."""
    evs: dict[str, Callable[[float, Vec], float]] = {}
    if domain is None and isinstance(ground, GraphSurface):
        domain = ground.bounds
    if domain is not None and all(math.isfinite(b) for b in domain):
        x0, x1, y0, y1 = domain

        def edge(t: float, x: Vec) -> float:
            return min(x[2] - x0, x1 - x[2], x[3] - y0, y1 - x[3]) - margin

        evs["the contact reached the edge of the ground domain"] = edge
    if math.isfinite(max_tilt):

        def tilt(t: float, x: Vec) -> float:
            return max_tilt - abs(x[0] - math.pi / 2)

        evs["the wheel tilt |u_w - pi/2| exceeded max_tilt"] = tilt
    return evs


def _ending(sol: Solution) -> dict:
    """How the run ended, as :class:`TimeResponse` keywords."""
    msg = sol.message
    if sol.event is not None:
        msg = f"stopped early at t = {sol.event_time:.6g} s: {sol.event}"
    return {"message": msg, "event": sol.event, "event_time": sol.event_time}


def _integrate(rhs: Callable[[float, Vec], Vec], x0: Vec, t_eval: Vec,
               events: dict[str, Callable[[float, Vec], float]], rtol: float, atol: float,
               what: str) -> Solution:
    """DOP853 with geometry errors turned into SimulationError."""
    sol = integrate(rhs, x0, t_eval, method="DOP853", rtol=rtol, atol=atol, events=events,
                    what=what, catch=(Exception,))
    if not sol.success:
        raise SimulationError(f"{what} failed: {sol.message}", partial={"t": sol.t, "y": sol.x.T})
    return sol


def _contact_samples(wheel: TorusWheel, ground: Surface, rhs: Callable[[float, Vec], Vec],
                     sol: Solution) -> tuple[Vec, Vec, Vec]:
    """Wheel centre, contact point and slip velocity (each (N, 3)) along a solution whose
    first five states are the contact coordinates q."""
    n = len(sol.t)
    C, P, S = (np.empty((n, 3)) for _ in range(3))
    for k in range(n):
        q, qd = sol.x[k, :5], rhs(sol.t[k], sol.x[k])[:5]
        st = wheel_state(wheel, ground, q)
        C[k], P[k] = st.centre, st.contact
        S[k], _ = slip_velocity(wheel, ground, q, qd)
    return C, P, S


def simulate_kinematics(
    wheel: TorusWheel,
    ground: Surface,
    q0: ArrayLike,
    omega: Callable[[float, Vec], ArrayLike],
    t_end: float,
    n_out: int = 301,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    edge_margin: float = 0.0,
    ground_domain: tuple[float, float, float, float] | None = None,
    max_tilt: float = math.inf,
) -> WheelTrajectory:
    """Integrate the pure-rolling contact equations with ``omega(t, q)`` in {2} (rad/s).

    Stops early (``status`` says why) when the contact comes within
    ``edge_margin`` of the ground parameter domain ``ground_domain`` =
    (u_min, u_max, v_min, v_max) (default: a terrain graph's ``bounds``), or
    when |u_w - pi/2| (the tilt, rad) exceeds ``max_tilt``.
    """
    t_eval = sample_times(t_end, n_out)
    rhs = kinematics_rhs(wheel, ground, omega)
    ev = _events(ground, edge_margin, ground_domain, max_tilt)
    sol = _integrate(rhs, np.asarray(q0, float), t_eval, ev, rtol, atol, "torus kinematics")
    Q = sol.x
    C, P, S = _contact_samples(wheel, ground, rhs, sol)
    W = np.array([wheel_state(wheel, ground, q).R02 @ np.asarray(omega(t, q), float)
                  for t, q in zip(sol.t, Q, strict=True)]).reshape(-1, 3)
    nan = np.full(len(sol.t), np.nan)
    return WheelTrajectory(sol.t, Q, W, C, P, S, nan, nan.copy(), **_ending(sol))


def simulate_dynamics(
    wheel: TorusWheel,
    ground: Surface,
    x0: ArrayLike,
    t_end: float,
    n_out: int = 301,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    edge_margin: float = 0.0,
    ground_domain: tuple[float, float, float, float] | None = None,
    max_tilt: float = math.inf,
) -> WheelTrajectory:
    """Integrate the wheel's equations of motion under gravity from x0 = (q0, omega_0).

    Stopping rules as in :func:`simulate_kinematics`. A wheel that falls flat
    makes the contact singular (line contact): use ``max_tilt`` (e.g. 1.2 rad)
    to stop before that.
    """
    t_eval = sample_times(t_end, n_out)
    rhs = dynamics_rhs(wheel, ground)
    ev = _events(ground, edge_margin, ground_domain, max_tilt)
    sol = _integrate(rhs, np.asarray(x0, float), t_eval, ev, rtol, atol, "torus dynamics")
    X = sol.x
    C, P, S = _contact_samples(wheel, ground, rhs, sol)
    E = np.array([energy(wheel, ground, x) for x in X], dtype=float).reshape(-1, 2)
    KE, PE = E[:, 0].copy(), E[:, 1].copy()
    return WheelTrajectory(sol.t, X[:, :5], X[:, 5:8], C, P, S, KE, PE, **_ending(sol))
