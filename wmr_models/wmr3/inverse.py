"""Inverse kinematics of the three-wheeled robot: the actuator rates for (x_c', y_c', gamma').

Zero-slip, index-reduced formulation with a Baumgarte law on the twist error
and a feed-forward of the steering's direct effect (why and how:
:func:`inverse_state_rate`); :func:`consistent_inverse_state` starts it on
the requested twist, :func:`simulate_inverse_kinematics` runs it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from wmr_models.errors import SimulationError, SingularGeometryError
from wmr_models.integrate import sample_times
from wmr_models.surfaces import Surface
from wmr_models.wmr3.constraints import (
    consistent_state,
    constraint_matrix,
    contact_rates,
    null_space_rates,
)
from wmr_models.wmr3.geometry import (
    IX,
    PLANAR,
    Vec,
    WMR3Geometry,
    chain_wheel_pose,
    check_state,
    ground_points,
    wheel_contact_geometry,
)
from wmr_models.wmr3.kinematics import InputFn, KinematicsRun, as_input, run_kinematics

__all__ = [
    "InverseRates",
    "consistent_inverse_state",
    "inverse_residual",
    "inverse_state_rate",
    "simulate_inverse_kinematics",
]


class InverseRates(NamedTuple):
    """Inverse-kinematics rates at one instant.

    xdot: (27,) state rate (zero slip); residual: e0 (m/s), the part of the
    requested twist that the current steering angle cannot produce;
    tracking_error: (3,) achieved minus requested (x_c', y_c', gamma')
    (m/s, m/s, rad/s); phi3_dot: steering rate (rad/s).
    """

    xdot: Vec
    residual: float
    tracking_error: Vec
    phi3_dot: float


#: Row weights of the planar twist (x_c', y_c', L gamma') with L = 1 m.
_PLANAR_W = np.array([1.0, 1.0, 1.0])


def _inverse_split(G: Vec, w: Vec, m_ref: Vec | None) -> tuple[float, Vec]:
    """(e0, m): m the unit left null vector of W G[:, :2], e0 = m^T W w."""
    Gw = _PLANAR_W[:, None] * G[:, :2]
    m = np.cross(Gw[:, 0], Gw[:, 1])
    m = m / float(np.linalg.norm(m))
    if m_ref is not None and float(m @ m_ref) < 0:
        m = -m
    return float(m @ (_PLANAR_W * w)), m


def inverse_residual(
    geom: WMR3Geometry, ground: Surface, x: Vec, w: Vec, m_ref: Vec | None
) -> tuple[float, Vec]:
    """(e0, m) at state x for the requested twist w: the part of w that the current
    steering angle cannot produce (m/s) and the unit normal m (see
    :func:`inverse_state_rate`); ``m_ref`` fixes the sign of m."""
    ch = chain_wheel_pose(geom, x)
    P = ground_points(ground, x)
    N = null_space_rates(constraint_matrix(x, ch, P))
    return _inverse_split(N[list(PLANAR), :], w, m_ref)


class _InversePieces(NamedTuple):
    """The inverse law's ingredients at one (t, x): the no-slip motions for
    phi_3' = 0 and 1 (u0, u1 actuated rates, xd0, xd1 state rates), e0 and the
    unit normal m (see :func:`_inverse_split`), g3 = m^T G[:, 2] (the direct
    effect of phi_3' on the twist), d0 = de0/dt at phi_3' = 0 and
    slope = d(de0/dt)/d(phi_3'); G (3 x 3) the actuated-to-planar map."""

    u0: Vec
    u1: Vec
    xd0: Vec
    xd1: Vec
    e0: float
    m: Vec
    g3: float
    d0: float
    slope: float
    G: Vec
    w: Vec


def _inverse_pieces(
    geom: WMR3Geometry,
    ground: Surface,
    t: float,
    x: Vec,
    inputs: Callable[[float], ArrayLike],
    h: float,
    m_ref: Vec | None = None,
) -> _InversePieces:
    w = np.asarray(inputs(t), dtype=float).reshape(3)
    ch = chain_wheel_pose(geom, x)
    cgs = [wheel_contact_geometry(geom, ground, x[IX.q(i)]) for i in range(3)]
    N = null_space_rates(constraint_matrix(x, ch, [c.P for c in cgs]))
    G = N[list(PLANAR), :]
    e0, m = _inverse_split(G, w, m_ref)
    Gw = _PLANAR_W[:, None] * G

    def u_for(phid: float) -> Vec:
        th, *_ = np.linalg.lstsq(Gw[:, :2], _PLANAR_W * w - Gw[:, 2] * phid, rcond=None)
        return np.array([th[0], th[1], phid])

    def xdot_for(u: Vec) -> Vec:
        sv_ = N @ u
        return np.concatenate((sv_, contact_rates(geom, ground, x, sv_, ch, cgs)))

    wp = np.asarray(inputs(t + h), dtype=float).reshape(3)
    wm = np.asarray(inputs(t - h), dtype=float).reshape(3)

    def e0dot(xd: Vec) -> float:
        ep = inverse_residual(geom, ground, x + h * xd, wp, m)[0]
        em = inverse_residual(geom, ground, x - h * xd, wm, m)[0]
        return (ep - em) / (2 * h)

    u0, u1 = u_for(0.0), u_for(1.0)
    xd0, xd1 = xdot_for(u0), xdot_for(u1)
    d0 = e0dot(xd0)
    slope = e0dot(xd1) - d0
    g3 = float(m @ Gw[:, 2])
    return _InversePieces(u0, u1, xd0, xd1, e0, m, g3, d0, slope, G, w)


def _law_phid(p: _InversePieces, k_stab: float, feedforward: float) -> float:
    """phi_3' with de0/dt = feedforward - k_stab E, E = e0 - g3 phi_3'."""
    den = p.slope - k_stab * p.g3
    if abs(p.slope) < 1e-12 or abs(den) < 1e-12:
        raise SingularGeometryError(
            "inverse kinematics: the steering does not change the achievable twist (platform "
            "at rest?); phi_3' is undetermined"
        )
    if k_stab * p.g3 / p.slope >= 1.0:
        raise SimulationError(
            f"inverse kinematics: k_stab = {k_stab:g} is too large for this motion (the "
            f"steering's zero dynamics has time constant {p.g3 / p.slope:.3g} s; "
            "k_stab must stay below its inverse): lower k_stab"
        )
    return (feedforward - k_stab * p.e0 - p.d0) / den


def _feedforward_phid(geom, ground, t, x, inputs, p, k_stab, h, h_ff, phid1) -> float:
    """phi_3' of the law with D = d(g3 phi_3'^(1))/dt along the motion it produces.

    phi_3'^(1)(x, t) is the D = 0 law; its product with g3 is differentiated
    by central differences (step h_ff) along the state rate for two steering
    rates (phid1 and phid1 + 0.01 rad/s): D is affine in phi_3' (to first
    order), and the law, affine too, is solved for phi_3' with it.
    """

    def d_of(phid: float) -> float:
        xd = p.xd0 + phid * (p.xd1 - p.xd0)
        g3p = []
        for sgn in (1.0, -1.0):
            q = _inverse_pieces(geom, ground, t + sgn * h_ff, x + sgn * h_ff * xd, inputs, h, p.m)
            g3p.append(q.g3 * _law_phid(q, k_stab, 0.0))
        return (g3p[0] - g3p[1]) / (2 * h_ff)

    dp = 0.01
    da = d_of(phid1)
    db = (d_of(phid1 + dp) - da) / dp
    # phid = (da + db (phid - phid1) - k e0 - d0) / (slope - k g3)
    den = p.slope - k_stab * p.g3 - db
    return (da - db * phid1 - k_stab * p.e0 - p.d0) / den


def inverse_state_rate(
    geom: WMR3Geometry,
    ground: Surface,
    t: float,
    x: ArrayLike,
    inputs: Callable[[float], ArrayLike],
    k_stab: float = 2.0,
    h: float = 1e-4,
    feedforward: bool = True,
    h_ff: float = 1e-2,
) -> InverseRates:
    """State rate of the inverse kinematics, given inputs(t) = (x_c', y_c', gamma').

    Why not a plain solve of the no-slip system for the 9 other rates: the
    steering axis passes through the front wheel's centre, so phi_3' changes
    the platform twist only through the small offset of the contact point
    from below the centre (on a plane: not at all). The 3 x 3 map G from
    (theta_1', theta_2', phi_3') to (x_c', y_c', gamma') is nearly singular:
    the requested twist fixes the steering *angle* (the front wheel must roll
    along its centre's velocity), not its rate. The exact inverse's zero
    dynamics (the steering angle while the twist is tracked exactly) has the
    time constant tau = g3 / slope (below); it changes sign with g3, e.g.
    from -0.06 s to +0.05 s along the ``wmr3-inverse-kinematics`` case, so
    the exact inverse is unstable on part of a path.

    Formulation used (zero slip, index reduced): the motion is always the
    no-slip motion s = N(x) u of :func:`body_rates`. For a given phi_3',
    theta_1', theta_2' are the least-squares solution of
    G[:, :2] (theta_1', theta_2') = w - G[:, 2] phi_3' (rows weighted
    (1, 1, 1 m)); with m the unit normal of the range of G[:, :2],
    e0(x, t) = m^T w is the part of the requested twist that the current
    steering angle cannot produce and the twist error is G u - w = -m E with
    E = e0 - g3 phi_3', g3 = m^T G[:, 2]. phi_3' is chosen so that
    de0/dt = D - k_stab E (de0/dt is affine in phi_3' with slope ``slope``,
    taken by central differences with step h along the state rate). Without
    ``feedforward`` D = 0 and E settles near -(1/k_stab) d(g3 phi_3')/dt
    (2.1e-5 at k_stab = 2 in the case); with it (default) D is d(g3 phi_3')/dt
    of the D = 0 law along the motion the law produces
    (:func:`_feedforward_phid`, five times the cost), which leaves a
    second-order remainder (6.2e-7 at k_stab = 2, 4.4e-7 at 5 in the case; D
    taken along the D = 0 law's own motion instead leaves 1.9e-6). Stable for
    k_stab tau < 1 (raises otherwise). With a consistent
    start (E = 0, :func:`consistent_inverse_state` given the input function)
    the twist is tracked to that remainder (``tracking_error``, reported),
    while the no-slip and holonomic constraints hold exactly.
    """
    x = check_state(x)
    p = _inverse_pieces(geom, ground, t, x, inputs, h)
    phid = _law_phid(p, k_stab, 0.0)
    if feedforward:
        phid = _feedforward_phid(geom, ground, t, x, inputs, p, k_stab, h, h_ff, phid)
    u = p.u0 + phid * (p.u1 - p.u0)
    xd = p.xd0 + phid * (p.xd1 - p.xd0)
    return InverseRates(xd, p.e0, p.G @ u - p.w, float(phid))


def consistent_inverse_state(
    geom: WMR3Geometry,
    ground: Surface,
    x_c: float,
    y_c: float,
    gamma: float,
    inputs0: ArrayLike | Callable[[float], ArrayLike],
    joints: ArrayLike = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    tol: float = 1e-12,
    k_stab: float = 2.0,
) -> Vec:
    """:func:`consistent_state` with phi_3 chosen so that the inverse
    kinematics starts on the requested twist.

    ``inputs0`` the twist (x_c', y_c', gamma') at t = 0: then the twist is
    producible by the steering angle alone (e0 = 0, see
    :func:`inverse_state_rate`). ``inputs0`` the input function t -> twist:
    then the twist error of :func:`inverse_state_rate` is zero at t = 0
    (E = 0: e0 equals the direct effect g3 phi_3' of the steering rate the law
    needs; independent of ``k_stab``, which only has to keep the law stable).
    ``joints[5]`` is the initial guess for phi_3 (rad); secant iterations.
    """
    j = np.asarray(joints, dtype=float).reshape(-1).copy()
    if callable(inputs0):
        fn = inputs0
        w = np.asarray(fn(0.0), dtype=float).reshape(3)
    else:
        w = np.asarray(inputs0, dtype=float).reshape(3)
        fn = None

    def state(phi3: float) -> Vec:
        j[5] = phi3
        return consistent_state(geom, ground, x_c, y_c, gamma, j, tol)

    def resid(x: Vec, m_ref: Vec | None) -> tuple[float, Vec]:
        e0, m = inverse_residual(geom, ground, x, w, m_ref)
        if fn is None:
            return e0, m
        err = inverse_state_rate(geom, ground, 0.0, x, fn, k_stab).tracking_error
        return -float(m @ (_PLANAR_W * err)), m

    a = float(j[5])
    xa = state(a)
    ea, m_ref = resid(xa, None)
    b = a + 1e-3
    xb = state(b)
    eb = resid(xb, m_ref)[0]
    # E carries the finite-difference noise of the law's de0/dt (about 1e-12 m/s)
    scale = max(float(np.linalg.norm(w)), 1e-12) * (1e-13 if fn is None else 1e-10)
    for _ in range(40):
        if abs(eb) <= scale:
            return xb
        if eb == ea:
            break
        a, b, ea = b, b - eb * (b - a) / (eb - ea), eb
        xb = state(b)
        eb = resid(xb, m_ref)[0]
    raise SimulationError(
        f"consistent_inverse_state: no steering angle makes the planar twist {w.tolist()} "
        f"producible (residual {eb:.3g} m/s)",
        partial=xb,
    )


def simulate_inverse_kinematics(
    geom: WMR3Geometry,
    ground: Surface,
    x0: ArrayLike,
    inputs: InputFn | ArrayLike,
    t_end: float,
    n_out: int = 201,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    project: bool = False,
    edge_margin: float = 0.05,
    k_stab: float = 2.0,
) -> KinematicsRun:
    """Inverse kinematics: inputs(t) = (x_c', y_c', gamma') -> actuator rates and motion.

    Zero-slip, index-reduced formulation of :func:`inverse_state_rate` (the
    requested twist is tracked up to its ``tracking_error``). The actuator
    rates are ``run.xdot[:, ACTUATED]``; ``run.actuator_rates(t)`` gives them
    at any t (solver's dense output), for the round trip through
    :func:`simulate_direct_kinematics`. Start from :func:`consistent_inverse_state`.
    """
    u = as_input(inputs, "inputs [m/s, m/s, rad/s]")

    def rate(t: float, x: Vec) -> Vec:
        return inverse_state_rate(geom, ground, t, x, u, k_stab).xdot

    return run_kinematics(geom, ground, x0, rate, sample_times(t_end, n_out), rtol=rtol,
                          atol=atol, project=project, fixed=PLANAR, edge_margin=edge_margin,
                          what="inverse kinematics", dense=True)
