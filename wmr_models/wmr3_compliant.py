"""Monolithic reference of the compliant three-wheeled robot: slip, lift-off, tip-over.

:mod:`wmr_models.wmr3_platform` (bodies without contact constraints) +
:mod:`wmr_models.compliant_contact` (torus contact point, gap, unilateral
spring-damper normal force) + :func:`wmr_models.traction.combined_slip_traction`
(longitudinal and lateral force on a friction circle of an adhesion curve),
integrated as one ODE with ``solve_ivp``. It is the reference for the
co-simulation of the same split (TorusContact, WheelTraction, WMR3Platform).

Per wheel i at every evaluation: contact point p_i, normal n_i, rolling
direction t_i, lateral direction l_i; N_i from the contact law; traction with
``omega = v_surf / r_ref``, ``v_roll = v_long``, ``v_lat = v_slip_lat`` and
``r = r_ref = r1 + r2`` (so ``r omega`` is the tread's surface speed); the
contact force on wheel i, applied at p_i, is F_i = N_i n_i + F_t,i t_i + F_lat,i l_i.

Energy bookkeeping (the passive roll-down test): the state carries four
quadratures, the actuator work, the joint dampers' dissipation, the contact
dissipation D_n = sum (N - k_n d) d' and the friction dissipation
D_f = -sum (F_t v_slip_long + F_lat v_slip_lat) (all >= 0 but the work), so

    E_platform(t) + sum ½ k_n d_i^2 + D_joint + D_n + D_f - W_act = E(0)

up to the integration error (:meth:`CompliantRun.energy_residual`).

Modelling choices: the ones of the three modules above; the no-slip model's
inertia data; tip-over time = first sample with the force-angle measure
xi <= 0 (support points: the three contact points, as the no-slip model);
lift-off time = first sample after ``settle_time`` with some N_i = 0. The first
lift-off and the first xi <= 0 are also located between the samples on the
solver's dense output (:attr:`CompliantRun.liftoff_at`, :attr:`CompliantRun.tipover_at`).
"""

from __future__ import annotations

import bisect
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import BDF, DOP853, LSODA, RK45, Radau
from scipy.optimize import brentq, least_squares

from wmr_models.compliant_contact import ContactLaw, contact_velocities, torus_contact_point
from wmr_models.errors import ParameterError, SimulationError, require_positive
from wmr_models.stability import force_angle_measure_series
from wmr_models.surfaces import Surface
from wmr_models.traction import V_EPS_DEFAULT, AdhesionCurve, PeakedCurve, combined_slip_traction
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia, consistent_state
from wmr_models.wmr3_compliant_rhs import CompliantRHS
from wmr_models.wmr3_platform import energy, evaluate_platform, platform_kinematics

__all__ = ["CompliantModel", "CompliantRun", "WheelLoads", "compliant_equilibrium",
           "simulate_compliant", "wheel_loads"]

Vec = NDArray[np.float64]
N_X = 24
N_AUG = N_X + 4  # + actuator work, joint, contact and friction dissipation
#: the integrators :func:`simulate_compliant` takes
METHODS = {"BDF": BDF, "LSODA": LSODA, "Radau": Radau, "RK45": RK45, "DOP853": DOP853}


def jacobian_sparsity() -> NDArray[np.float64]:
    """Structure of d rhs / d Y (N_AUG, N_AUG) for the implicit methods (BDF, Radau).

    Rows 0-11 (q' = s) are the identity on s; nothing depends on the wheel spin angles
    theta_1..3 (q[6:9]: the wheels are axisymmetric about their axles) or on the four
    quadratures. The finite-difference Jacobian then costs 21 evaluations instead of 28;
    the structure only enters the Newton iteration, not the accepted solution."""
    S = np.ones((N_AUG, N_AUG))
    S[:12] = 0.0
    S[np.arange(12), 12 + np.arange(12)] = 1.0
    S[:, 6:9] = 0.0
    S[:, N_X:] = 0.0
    return S


@dataclass(frozen=True)
class CompliantModel:
    """Robot (geometry, inertia), contact law, adhesion curve, slip regularisation v_eps (m/s)."""

    geom: WMR3Geometry = field(default_factory=WMR3Geometry)
    inertia: WMR3Inertia = field(default_factory=WMR3Inertia)
    law: ContactLaw = field(default_factory=ContactLaw)
    curve: AdhesionCurve = field(default_factory=lambda: PeakedCurve(mu_peak=1.0))
    v_eps: float = V_EPS_DEFAULT

    def __post_init__(self) -> None:
        require_positive("CompliantModel.v_eps [m/s]", self.v_eps)

    @property
    def r_ref(self) -> float:
        """Traction radius r1 + r2 (m)."""
        return self.geom.wheel.r1 + self.geom.wheel.r2


@dataclass(frozen=True)
class WheelLoads:
    """Contact quantities of the three wheels at one instant (rows = wheels, {0}).

    F (3, 3) N, p (3, 3) m, n (3, 3); N, gap, v_slip_long, v_slip_lat, F_t, F_lat (3,);
    stored (J) elastic energy, D_n, D_f (W) dissipation.
    """

    F: Vec
    p: Vec
    n: Vec
    N: Vec
    gap: Vec
    v_slip_long: Vec
    v_slip_lat: Vec
    F_t: Vec
    F_lat: Vec
    stored: float
    D_n: float
    D_f: float


def wheel_loads(
    model: CompliantModel, ground: Surface, X: ArrayLike, guesses=None, kin=None
) -> WheelLoads:
    """Contact forces of the three wheels at platform state X (24,).

    ``guesses``: optional list of three ground-parameter guesses, updated in place;
    ``kin``: :func:`~wmr_models.wmr3_platform.platform_kinematics` at X if known.
    """
    X = np.asarray(X, dtype=float)
    if kin is None:
        kin = platform_kinematics(model.geom, model.inertia, X[:N_X])
    wk = kin.wheels()
    w = model.geom.wheel
    out = {k: np.zeros(3) for k in ("N", "gap", "vl", "vt", "Ft", "Fl")}
    F, P, n = np.zeros((3, 3)), np.zeros((3, 3)), np.zeros((3, 3))
    stored = D_n = D_f = 0.0
    r = model.r_ref
    for i in range(3):
        g = None if guesses is None else guesses[i]
        cp = torus_contact_point(w.r1, w.r2, ground, wk.centre[i], wk.axle[i], g)
        if guesses is not None:
            guesses[i] = cp.uv
        vel = contact_velocities(cp, wk.centre[i], wk.v_c[i], wk.w[i])
        N = model.law.normal_force(cp.gap, vel.gap_rate)
        Ft, Fl, *_ = combined_slip_traction(
            model.curve, vel.v_surf / r, vel.v_long, vel.v_slip_lat, N, r, model.v_eps
        )
        F[i] = N * cp.n + Ft * cp.t + Fl * cp.l
        P[i], n[i] = cp.p, cp.n
        for k, val in zip(
            ("N", "gap", "vl", "vt", "Ft", "Fl"),
            (N, cp.gap, vel.v_slip_long, vel.v_slip_lat, Ft, Fl),
            strict=True,
        ):
            out[k][i] = val
        stored += model.law.stored_energy(cp.gap)
        D_n += model.law.dissipation(cp.gap, vel.gap_rate)
        D_f -= Ft * vel.v_slip_long + Fl * vel.v_slip_lat
    return WheelLoads(
        F, P, n, out["N"], out["gap"], out["vl"], out["vt"], out["Ft"], out["Fl"],
        stored, D_n, D_f,
    )  # fmt: skip


TorqueFn = Callable[[float, Vec], ArrayLike]
#: N (N) below which a wheel counts as off the ground when the lift-off is located (N is
#: exactly 0 off the ground, never negative: the root of N - LOAD_ZERO is the lift-off)
LOAD_ZERO = 1e-9
#: xi (N) at or below which the robot counts as tipping when xi <= 0 is located: on two
#: wheels (one lifted) the resultant passes through their axis and xi is 0 to round-off
#: (+-1e-13 N on the two hills), so "xi <= 0" at a sample is decided by that noise
XI_ZERO = 1e-9


def _rhs(model: CompliantModel, ground: Surface, torques: TorqueFn):
    guesses: list = [None, None, None]

    def rhs(t: float, Y: Vec) -> Vec:
        X = Y[:N_X]
        tau = np.asarray(torques(t, X), dtype=float).reshape(3)
        kin = platform_kinematics(model.geom, model.inertia, X)
        wl = wheel_loads(model, ground, X, guesses, kin)
        ev = evaluate_platform(model.geom, model.inertia, X, tau, wl.F, wl.p, kin)
        s = X[12:]
        ine = model.inertia
        act = float(tau @ s[[6, 7, 11]])
        dj = ine.tilt_damping * float(s[9:11] @ s[9:11]) + ine.steering_damping * s[11] ** 2
        return np.concatenate((s, ev.sdot, [act, dj, wl.D_n, wl.D_f]))

    return rhs


@dataclass(frozen=True)
class CompliantRun:
    """Sampled compliant run (all in {0}; wheel index second).

    t (T,) s; X (T, 24) platform states; work (T, 4) J: actuator work, joint,
    contact and friction dissipation; contacts (T, 3, 3) m; N, gap, v_slip_long,
    v_slip_lat, F_t, F_lat (T, 3); com, f_r, n_r (T, 3); xi (T,) N,
    critical_axis (T,) 0-based; energy (T, 3) J: kinetic, potential (gravity
    + tilt springs), contact elastic; wall_s; status; nfev (right-hand side evaluations);
    liftoff_at, tipover_at (s): the first lift-off (some N_i reaching 0) and the first
    xi <= 0 after t = 0 located between the samples that bracket it (root on the
    solver's dense output, to 1e-9 s; thresholds :data:`LOAD_ZERO`, :data:`XI_ZERO`),
    None when no sample has it.
    """

    t: Vec
    X: Vec
    work: Vec
    contacts: Vec
    N: Vec
    gap: Vec
    v_slip_long: Vec
    v_slip_lat: Vec
    F_t: Vec
    F_lat: Vec
    com: Vec
    f_r: Vec
    n_r: Vec
    xi: Vec
    critical_axis: NDArray[np.int64]
    energy: Vec
    wall_s: float
    status: str
    nfev: int = 0
    liftoff_at: float | None = None
    tipover_at: float | None = None

    def energy_residual(self) -> Vec:
        """E(t) + dissipation - actuator work - E(0) (J), (T,)."""
        E = self.energy.sum(axis=1) + self.work[:, 1:].sum(axis=1) - self.work[:, 0]
        return E - E[0]

    @property
    def tipover_time(self) -> float | None:
        """First sample time with xi <= 0 (s), None when none."""
        k = np.flatnonzero(self.xi <= 0)
        return float(self.t[k[0]]) if k.size else None

    def liftoff_time(self, settle_time: float = 0.2) -> float | None:
        """First sample time after ``settle_time`` (s) with some N_i = 0, None when none."""
        k = np.flatnonzero((self.t >= settle_time) & np.any(self.N <= 0.0, axis=1))
        return float(self.t[k[0]]) if k.size else None


def simulate_compliant(
    model: CompliantModel,
    ground: Surface,
    X0: ArrayLike,
    torques: TorqueFn | ArrayLike,
    t_end: float,
    n_out: int = 201,
    method: str = "LSODA",
    rtol: float = 1e-7,
    atol: float | ArrayLike = 1e-8,
    max_tilt: float = 1.2,
    max_wheel_tilt: float = 1.0,
) -> CompliantRun:
    """Integrate from the platform state X0 (24,) = (q, s) (see :mod:`wmr_models.wmr3_platform`).

    ``X0``: for a start on the springs use :func:`compliant_equilibrium`. ``atol``: a
    number or one per component of (X, the four quadratures) (28,).
    ``torques``: 3 constants (N m) or a callable (t, X) -> 3. ``method``: a
    :func:`scipy.integrate.solve_ivp` method (``BDF`` is the fastest on this
    stiff model, LSODA next; the right-hand side is
    :class:`~wmr_models.wmr3_compliant_rhs.CompliantRHS`, equal to
    :func:`wheel_loads` + :func:`~wmr_models.wmr3_platform.evaluate_platform`).
    Stops early (status says so) when |beta| or |alpha| (platform pitch, roll)
    exceeds ``max_tilt`` (rad): the robot has fallen over, and when a rear wheel's
    tilt |delta_i| exceeds ``max_wheel_tilt`` (rad, "tilt limit": the wheel folds
    towards lying flat on its passive tilt joint, where the torus contact becomes a
    circle; the no-slip model stops at its tilt limit too); a failure of the
    contact geometry or of the solver also stops the run, keeping the samples
    so far (``status`` names the error).
    """
    X0 = np.asarray(X0, dtype=float).reshape(-1)
    if X0.shape != (N_X,):
        raise ParameterError("X0", f"shape {X0.shape}", f"({N_X},) platform state (q, s)")
    if callable(torques):
        tq = torques
    else:
        c = np.asarray(torques, dtype=float).reshape(3)

        def tq(t: float, X: Vec) -> Vec:
            return c

    t_end = require_positive("t_end [s]", t_end)
    t_eval = t_end * np.arange(int(n_out)) / (int(n_out) - 1)
    rhs = CompliantRHS(model, ground, tq, newton_tol=1e-13)

    def fallen(t: float, Y: Vec) -> float:
        return max_tilt - float(max(abs(Y[4]), abs(Y[5])))

    def folded(t: float, Y: Vec) -> float:
        return max_wheel_tilt - float(max(abs(Y[9]), abs(Y[10])))

    stops = ((fallen, "the platform tilted past max_tilt (fallen)"),
             (folded, "a rear wheel tilted past max_wheel_tilt (tilt limit)"))

    t0 = time.perf_counter()
    T, Y, status, steps = _integrate(rhs, np.concatenate((X0, np.zeros(4))), t_eval, stops,
                                     method, rtol, atol)  # fmt: skip
    wall = time.perf_counter() - t0
    run = _post(model, ground, tq, T, Y, wall, status, rhs.nfev)
    return _locate_instants(model, ground, tq, run, steps)


def _min_load(model: CompliantModel, ground: Surface, tq, t: float, Y: Vec) -> float:
    return float(wheel_loads(model, ground, Y[:N_X]).N.min())


def _xi(model: CompliantModel, ground: Surface, tq, t: float, Y: Vec) -> float:
    X = Y[:N_X]
    wl = wheel_loads(model, ground, X)
    ev = evaluate_platform(model.geom, model.inertia, X, tq(t, X), wl.F, wl.p)
    fa = force_angle_measure_series(wl.p[None], ev.com[None], ev.f_r[None], ev.n_r[None])
    return float(fa.xi[0])


def _locate_instants(model, ground, tq, run: CompliantRun, steps) -> CompliantRun:
    """``run`` with liftoff_at / tipover_at: the first sample k > 0 with min N <= LOAD_ZERO
    (xi <= XI_ZERO), refined by brentq on the dense output over [t_{k-1}, t_k] (the root
    of min N - LOAD_ZERO, of xi - XI_ZERO)."""
    ends = [b for _, b, _ in steps]

    def state(t: float) -> Vec:
        j = min(bisect.bisect_left(ends, t), len(steps) - 1)
        return steps[j][2](t)

    def locate(samples: Vec, fn, level: float) -> float | None:
        k = np.flatnonzero(samples[1:] <= level)
        if not k.size or not steps:
            return None
        k = int(k[0]) + 1
        a, b = float(run.t[k - 1]), float(run.t[k])
        try:
            return float(brentq(lambda t: fn(model, ground, tq, t, state(t)) - level, a, b,
                                xtol=1e-9))  # fmt: skip
        except (ValueError, RuntimeError, SimulationError):
            return b  # no sign change on the interpolant (or no contact): the sample

    return replace(run, liftoff_at=locate(run.N.min(axis=1), _min_load, LOAD_ZERO),
                   tipover_at=locate(run.xi, _xi, XI_ZERO))  # fmt: skip


def _integrate(rhs, Y0: Vec, t_eval: Vec, stops, method: str, rtol: float, atol: float):
    """One solver (scipy's OdeSolver ``method``) stepped to t_eval[-1], sampled at t_eval
    with its dense output, so that a failure (a contact the geometry cannot resolve, a
    solver breakdown) keeps the samples already computed: (times, states, status, steps:
    (t_old, t, dense output) per step)."""
    if method not in METHODS:
        raise ParameterError("method", method, f"one of {', '.join(METHODS)}")
    T, Y = [float(t_eval[0])], [Y0]
    steps: list = []  # (t_old, t, dense output) of every step: the instants' location
    status = "The solver successfully reached the end of the integration interval."
    try:
        extra = {"jac_sparsity": jacobian_sparsity()} if method in ("BDF", "Radau") else {}
        solver = METHODS[method](rhs, float(t_eval[0]), Y0, float(t_eval[-1]), rtol=rtol,
                                 atol=atol, **extra)  # fmt: skip
        k = 1
        while k < len(t_eval):
            msg = solver.step()
            if solver.status == "failed":
                return (np.array(T), np.array(Y), f"stopped after t = {T[-1]:.4g} s: {msg}",
                        steps)  # fmt: skip
            sol = solver.dense_output()
            steps.append((solver.t_old, solver.t, sol))
            hit = [(fn, what) for fn, what in stops if fn(solver.t, solver.y) < 0]
            if hit:
                fn, what = hit[0]
                te = brentq(lambda t, f=sol, g=fn: g(t, f(t)), solver.t_old, solver.t)
                while k < len(t_eval) and t_eval[k] < te:
                    T.append(float(t_eval[k]))
                    Y.append(sol(t_eval[k]))
                    k += 1
                T.append(te)
                Y.append(sol(te))
                return np.array(T), np.array(Y), f"stopped at t = {te:.4g} s: {what}", steps
            while k < len(t_eval) and t_eval[k] <= solver.t:
                T.append(float(t_eval[k]))
                Y.append(solver.y.copy() if t_eval[k] == solver.t else sol(t_eval[k]))
                k += 1
    except Exception as exc:
        return np.array(T), np.array(Y), (
            f"stopped after t = {T[-1]:.4g} s: {type(exc).__name__}: {exc}"), steps
    return np.array(T), np.array(Y), status, steps


def compliant_equilibrium(
    model: CompliantModel,
    ground: Surface,
    x_c: float,
    y_c: float,
    gamma: float,
    joints: ArrayLike = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    tol: float = 1e-10,
) -> Vec:
    """Platform state X (24,) at rest on the contact springs ("start on the springs").

    x_c, y_c (m), heading gamma (rad) and the joint angles ``joints`` (theta_1..3,
    delta_1, delta_2, phi_3; the tilts are the first guess) are kept; solved
    (:func:`scipy.optimize.least_squares`, from the no-slip model's consistent
    pose lowered by the static deflection): the platform height z_c, pitch beta,
    roll alpha and the rear tilts delta_1, delta_2 at which, with zero velocities
    and zero torques, the three gap accelerations and the two tilt accelerations
    vanish: the springs carry the weight and nothing starts to fall or ring.
    At rest the traction is zero (no slip velocity), so on a slope the contact
    forces are normal only and the robot starts to slide along the ground until
    the slip builds the traction (within milliseconds); the normal loads are then
    those of the weight's normal component (frictionless split), which differs
    from the no-slip model's split with friction held by the moment of the
    tangential weight about the contacts (m g sin(slope) h / l, 0.75 N per rear
    wheel on the 0.1 rad incline case). On a plane both are the same static split.
    Raises :class:`~wmr_models.errors.SimulationError` when no equilibrium with
    all three wheels loaded is found (residual above ``tol``, m/s^2).
    """
    geom, ine = model.geom, model.inertia
    q0 = consistent_state(geom, ground, x_c, y_c, gamma, joints)[:12].copy()
    mass = ine.platform_mass + 3 * geom.wheel.mass
    q0[2] -= mass * ine.gravity / (3 * model.law.k_n)
    rhs = CompliantRHS(model, ground, lambda t, X: (0.0, 0.0, 0.0), newton_tol=1e-13)
    free = [2, 4, 5, 9, 10]
    s0 = np.zeros(12)

    def residual(u: Vec) -> Vec:
        q = q0.copy()
        q[free] = u
        kin = rhs.kinematics(q, s0)
        F, P, _, _ = rhs.contacts(kin[5], kin[6], kin[7], kin[8])
        sd = rhs.accelerations(q, s0, np.zeros(3), F, P, kin)
        J2, W2, pos, n = kin[0], kin[1], kin[5], rhs.normals
        a = (J2 @ sd).reshape(5, 3)[1:4]
        al = (W2 @ sd).reshape(5, 3)[1:4]
        acc = a + np.cross(al, P - pos[1:4])
        return np.concatenate((np.einsum("ij,ij->i", n, acc), sd[9:11]))

    sol = least_squares(residual, q0[free], x_scale=np.array([1e-4, 1e-3, 1e-3, 1e-3, 1e-3]),
                        xtol=1e-15, ftol=1e-15, gtol=1e-15, method="lm")  # fmt: skip
    q = q0.copy()
    q[free] = sol.x
    X = np.concatenate((q, s0))
    loads = wheel_loads(model, ground, X)
    if float(np.max(np.abs(sol.fun))) > tol or np.any(loads.N <= 0.0):
        raise SimulationError(
            f"compliant_equilibrium at x_c = {x_c:g}, y_c = {y_c:g}, gamma = {gamma:g}: "
            f"no rest state on the springs (residual {float(np.max(np.abs(sol.fun))):.3g} "
            f"m/s^2, loads {loads.N.round(2).tolist()} N); start elsewhere")
    return X


def _post(model, ground, tq, T, Y, wall, status, nfev) -> CompliantRun:
    n = len(T)
    P = np.empty((n, 3, 3))
    arr = {k: np.empty((n, 3)) for k in ("N", "gap", "vl", "vt", "Ft", "Fl", "com", "fr", "nr")}
    En = np.empty((n, 3))
    for k in range(n):
        X = Y[k, :N_X]
        wl = wheel_loads(model, ground, X)
        ev = evaluate_platform(model.geom, model.inertia, X, tq(T[k], X), wl.F, wl.p)
        P[k] = wl.p
        vals = (wl.N, wl.gap, wl.v_slip_long, wl.v_slip_lat, wl.F_t, wl.F_lat,
                ev.com, ev.f_r, ev.n_r)  # fmt: skip
        for key, v in zip(arr, vals, strict=True):
            arr[key][k] = v
        En[k, :2] = energy(model.geom, model.inertia, X)
        En[k, 2] = wl.stored
    fa = force_angle_measure_series(P, arr["com"], arr["fr"], arr["nr"])
    return CompliantRun(
        T, Y[:, :N_X], Y[:, N_X:], P, arr["N"], arr["gap"], arr["vl"], arr["vt"], arr["Ft"],
        arr["Fl"], arr["com"], arr["fr"], arr["nr"], fa.xi, fa.critical_axis, En, wall, status,
        nfev,
    )  # fmt: skip
