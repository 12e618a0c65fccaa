"""Monolithic reference simulation of the omni robot with slip (scipy ``solve_ivp``).

This is the reference every co-simulation of ``omni3_flat`` is compared with:
the same equations as the FMUs (trajectory -> controller -> platform with slip
-> traction with load transfer), integrated as one ODE with a stiff solver.

State (12): ``x, y, psi`` in {0}; body velocity ``u, w, psi_dot``; wheel spin
rates ``theta_dot[1..3]``; controller integral ``int(X_d - X)`` (3). With
``relaxation_length > 0`` the slips are states too
(:class:`wmr_models.traction.TransientTraction`, the WheelTraction FMU's
``sigma``): three more, ``kappa[1..3]``, starting at 0 (robot at rest).

The algebraic loop acceleration -> load transfer -> traction -> acceleration is
solved exactly at every evaluation: with the slips fixed by the state, F_t is
linear in N, N affine in the {0} acceleration and the acceleration affine in
F_t, so one 3x3 linear solve gives the consistent set (wheels that would carry
a negative load are lifted off and the solve is repeated without them).

The run ends where the planar model stops being valid (``stop_on_liftoff``),
at the first of two events, reported as ``OmniResult.event``:

* ``"wheel_liftoff"``: a wheel's normal load reaches zero while the loop is
  well conditioned (loop margin above ``loop_margin_min``);
* ``"traction_load_instability"``: the loop margin ``det(I - K)`` falls to
  ``loop_margin_min`` (default 0.01: loads amplified 100-fold by the feedback).
  At margin 0 the traction the slips demand cannot be carried by any finite
  loads, and beyond it the consistent loads are an unstable equilibrium: a real
  robot pitches until a wheel unloads (wmr_models.omni, "Traction-load
  feedback"). Near margin 0 the loads pass through a pole (they reach 1e12 N
  within 1e-8 of it), so a load-zero test there would report a spurious
  lift-off; the lift-off event is therefore only evaluated above the margin.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from wmr_models import controllers as ctl
from wmr_models.errors import ParameterError, SimulationError, require_positive
from wmr_models.integrate import TimeResponse, integrate
from wmr_models.omni import (
    OmniRobot,
    PlaneGravity,
    body_to_world_acceleration,
    body_to_world_velocity,
    load_sensitivity,
    net_force_moment_planar,
    normal_loads,
    rot2,
    slip_dynamics,
)
from wmr_models.traction import PeakedCurve, TractionModel, TransientTraction, slip_ratio
from wmr_models.trajectory import Trajectory

ControllerKind = Literal["pid", "computed_torque", "lqr"]
CONTROLLERS: tuple[str, ...] = ("pid", "computed_torque", "lqr")


@dataclass(frozen=True)
class OmniScenario:
    """Everything a monolithic run needs. t_end [s] > 0, output step dt_out [s] > 0."""

    robot: OmniRobot = field(default_factory=OmniRobot)
    traction: TractionModel = field(default_factory=lambda: TractionModel(PeakedCurve()))
    trajectory: Trajectory = field(default_factory=Trajectory)
    controller: str = "pid"
    gains: ctl.Gains = field(default_factory=ctl.Gains)
    lqr: ctl.LQRDesign | None = None
    gravity: PlaneGravity = field(default_factory=PlaneGravity)
    F_dist: tuple[float, float] = (0.0, 0.0)
    M_dist: float = 0.0
    t_end: float = 20.0
    dt_out: float = 0.01
    rtol: float = 1e-8
    atol: float = 1e-9
    stop_on_liftoff: bool = True
    loop_margin_min: float = 0.01
    #: relaxation length sigma [m] of the transient slip (0: the lecture's algebraic slip)
    relaxation_length: float = 0.0

    def __post_init__(self) -> None:
        if not 0.0 < self.loop_margin_min < 1.0:
            raise ParameterError("loop_margin_min", self.loop_margin_min, "in (0, 1)")
        if self.controller not in CONTROLLERS:
            raise ParameterError("controller", self.controller, f"one of {CONTROLLERS}")
        require_positive("t_end [s]", self.t_end)
        require_positive("dt_out [s]", self.dt_out)
        if self.controller == "lqr" and self.lqr is None:
            object.__setattr__(self, "lqr", ctl.LQRDesign(self.robot, tau_max=self.gains.tau_max))
        if abs(self.traction.r - self.robot.geometry.r) > 1e-12:
            raise ParameterError(
                "traction.r [m]", self.traction.r,
                f"equal to the wheel radius {self.robot.geometry.r}",
            )
        if self.relaxation_length < 0.0 or not math.isfinite(self.relaxation_length):
            raise ParameterError("relaxation_length [m]", self.relaxation_length,
                                 ">= 0 (0: algebraic slip)")

    @property
    def transient(self) -> TransientTraction | None:
        """The transient-slip model, or None for the algebraic slip."""
        if self.relaxation_length == 0.0:
            return None
        return TransientTraction(self.traction, self.relaxation_length)

    @property
    def n_states(self) -> int:
        return 12 if self.relaxation_length == 0.0 else 15


@dataclass
class OmniResult(TimeResponse):
    """Time series of a run (arrays over ``t``); all vectors in {0} unless stated.

    ``success``, ``message``, ``event`` (``"wheel_liftoff"``,
    ``"traction_load_instability"`` or None) and ``event_time`` come from
    :class:`wmr_models.integrate.TimeResponse`.
    """

    pose: np.ndarray  # (T, 3) x, y, psi
    vel: np.ndarray  # (T, 3) vx, vy, psi_dot
    acc: np.ndarray  # (T, 3)
    omega: np.ndarray  # (T, 3) wheel spin rates
    v_roll: np.ndarray  # (T, 3)
    v_slide: np.ndarray  # (T, 3)
    slip: np.ndarray  # (T, 3)
    F_t: np.ndarray  # (T, 3)
    N: np.ndarray  # (T, 3)
    tau: np.ndarray  # (T, 3)
    ref_pose: np.ndarray  # (T, 3)
    contacts: np.ndarray  # (T, 3, 3) contact points in {0}
    com: np.ndarray  # (T, 3)
    f_r: np.ndarray  # (T, 3)
    n_r: np.ndarray  # (T, 3)
    loop_margin: np.ndarray | None = None  # (T,) det(I - K) of the traction/load loop
    liftoff_time: float | None = None  # a wheel's load reached zero (event "wheel_liftoff")

    @property
    def error(self) -> np.ndarray:
        """Tracking error X_d - X, heading wrapped."""
        e = self.ref_pose - self.pose
        e[:, 2] = (e[:, 2] + math.pi) % (2 * math.pi) - math.pi
        return e


def solve_traction_loop(
    robot: OmniRobot,
    traction: TractionModel,
    gravity: PlaneGravity,
    psi: float,
    nu: np.ndarray,
    omega: np.ndarray,
    tau: np.ndarray,
    F_dist=(0.0, 0.0),
    M_dist: float = 0.0,
    kappa: np.ndarray | None = None,
):
    """Consistent ``(F_t, N, slip, mu, nu_dot, theta_ddot)`` at one instant (module docstring)
    and the loop margin ``det(I - K)`` with every wheel on the ground.

    ``kappa``: slip states of the transient model (None: the algebraic slip).

    The margin (wmr_models.omni, "Traction-load feedback") is 1 at zero slip; at
    0 the loop gain is 1 and the loads are undetermined, below 0 the consistent
    loads are an unstable equilibrium (the robot would pitch until a wheel unloads).
    """
    geo, m = robot.geometry, robot.inertia
    if kappa is None:
        v_roll = geo.rolling_speeds(nu)
        lam = slip_ratio(omega, v_roll, traction.r, traction.v_eps)
    else:
        lam = np.clip(np.asarray(kappa, dtype=float), -1.0, 1.0)
    mu = np.asarray(traction.curve.mu(lam), dtype=float)
    rel = geo.wheel_positions @ rot2(psi).T
    S = load_sensitivity(rel, m.M_p, robot.h_com)  # dN/da (3, 2)
    # acceleration in {0} is affine in F_t: a = a0 + G F_t
    zero = np.zeros(3)
    nu_dot0, _ = slip_dynamics(robot, psi, nu, tau, zero, gravity.in_plane, F_dist, M_dist)
    a0 = body_to_world_acceleration(psi, nu, nu_dot0)[:2]
    G = rot2(psi) @ (geo.r * geo.R.T[:2, :] / m.M_p)
    N0 = normal_loads(rel, m.M_p, robot.h_com, a0, gravity)
    SG = S @ G
    margin = float(np.linalg.det(np.eye(3) - mu[:, None] * SG))  # all wheels on the ground
    active = np.ones(3, dtype=bool)
    for _ in range(4):
        mu_a = np.where(active, mu, 0.0)
        F = np.linalg.solve(np.eye(3) - mu_a[:, None] * SG, mu_a * N0)
        N = N0 + S @ (G @ F)
        lifted = active & (N < 0.0)
        if not lifted.any():
            break
        active &= ~lifted
    nu_dot, theta_ddot = slip_dynamics(robot, psi, nu, tau, F, gravity.in_plane, F_dist, M_dist)
    return F, N, lam, mu, nu_dot, theta_ddot, margin


def traction_loop(*args, **kwargs):
    """:func:`solve_traction_loop` (same arguments) without the loop margin:
    ``(F_t, N, slip, mu, nu_dot, theta_ddot)``."""
    return solve_traction_loop(*args, **kwargs)[:6]


def _controller_torques(sc: OmniScenario, t: float, pose, vel, integral):
    ref = sc.trajectory.evaluate(t)
    if sc.controller == "pid":
        tau = ctl.pid_torques(sc.robot, sc.gains, ref.pose, ref.vel, pose, vel, integral)
    elif sc.controller == "computed_torque":
        tau = ctl.computed_torque(sc.robot, sc.gains, ref.pose, ref.vel, ref.acc, pose, vel)
    else:
        assert sc.lqr is not None
        tau = ctl.lqr_torques(sc.lqr, ref.pose, ref.vel, ref.acc, pose, vel, integral)
    return tau, ref


def initial_state(sc: OmniScenario) -> np.ndarray:
    """Robot at rest at the trajectory's start pose (wheels not spinning)."""
    ref = sc.trajectory.evaluate(0.0)
    x = np.zeros(sc.n_states)
    x[0:3] = ref.pose
    return x


def rhs(sc: OmniScenario, t: float, x: np.ndarray, held: tuple | None = None) -> np.ndarray:
    """Right-hand side of the 12-state closed loop.

    ``held = (tau, integral_rate)``: a sampled controller's output and
    integral-state rate, held over the sample period (see :func:`simulate_sampled`).
    """
    psi = x[2]
    nu = x[3:6]
    omega = x[6:9]
    pose = x[0:3]
    vel = body_to_world_velocity(psi, nu)
    if held is None:
        tau, ref = _controller_torques(sc, t, pose, vel, x[9:12])
    else:
        tau = held[0]
    kappa = x[12:15] if sc.relaxation_length else None
    _, _, _, _, nu_dot, theta_ddot = traction_loop(
        sc.robot, sc.traction, sc.gravity, psi, nu, omega, tau, sc.F_dist, sc.M_dist, kappa
    )
    dx = np.empty(len(x))
    dx[0:3] = vel
    dx[3:6] = nu_dot
    dx[6:9] = theta_ddot
    dx[9:12] = ctl.integral_rate(ref.pose, pose) if held is None else held[1]
    if kappa is not None:
        dx[12:15] = sc.transient.slip_rate(kappa, omega, sc.robot.geometry.rolling_speeds(nu))
    return dx


def outputs(sc: OmniScenario, t: np.ndarray, X: np.ndarray,
            taus: np.ndarray | None = None) -> OmniResult:
    """Evaluate every recorded quantity on the solution ``X`` (T, 12).

    ``taus`` (T, 3): the torques applied at each row (a sampled controller's
    held output); None: the continuous controller at ``t``.
    """
    T = len(t)
    z3 = lambda: np.zeros((T, 3))  # noqa: E731
    res = OmniResult(
        t=t, pose=X[:, 0:3].copy(), vel=z3(), acc=z3(), omega=X[:, 6:9].copy(), v_roll=z3(),
        v_slide=z3(), slip=z3(), F_t=z3(), N=z3(), tau=z3(), ref_pose=z3(),
        contacts=np.zeros((T, 3, 3)), com=z3(), f_r=z3(), n_r=z3(), loop_margin=np.zeros(T),
    )
    geo = sc.robot.geometry
    for k in range(T):
        x = X[k]
        psi, nu = x[2], x[3:6]
        vel = body_to_world_velocity(psi, nu)
        tau, ref = _controller_torques(sc, t[k], x[0:3], vel, x[9:12])
        if taus is not None:
            tau = taus[k]
        F, N, lam, _, nu_dot, _, res.loop_margin[k] = solve_traction_loop(
            sc.robot, sc.traction, sc.gravity, psi, nu, x[6:9], tau, sc.F_dist, sc.M_dist,
            x[12:15] if sc.relaxation_length else None,
        )
        acc = body_to_world_acceleration(psi, nu, nu_dot)
        res.vel[k], res.acc[k], res.tau[k] = vel, acc, tau
        res.v_roll[k] = geo.rolling_speeds(nu)
        res.v_slide[k] = geo.sliding_speeds(nu)
        res.slip[k], res.F_t[k], res.N[k], res.ref_pose[k] = lam, F, N, ref.pose
        res.contacts[k, :, :2] = geo.contact_points_world(x[0], x[1], psi)
        res.com[k] = (x[0], x[1], sc.robot.h_com)
        res.f_r[k], res.n_r[k] = net_force_moment_planar(
            sc.robot.inertia.M_p, sc.robot.inertia.I_p, sc.gravity, acc[:2], acc[2],
            sc.F_dist, sc.M_dist,
        )
    return res


def load_state(sc: OmniScenario, t: float, x: np.ndarray) -> tuple[float, float]:
    """``(smallest wheel load [N], loop margin det(I - K))`` at state ``x``."""
    psi, nu = x[2], x[3:6]
    vel = body_to_world_velocity(psi, nu)
    tau, _ = _controller_torques(sc, t, x[0:3], vel, x[9:12])
    _, N, *_, margin = solve_traction_loop(sc.robot, sc.traction, sc.gravity, psi, nu, x[6:9],
                                           tau, sc.F_dist, sc.M_dist,
                                           x[12:15] if sc.relaxation_length else None)
    return float(np.min(N)), margin


def min_normal_load(sc: OmniScenario, t: float, x: np.ndarray) -> float:
    """Smallest wheel load [N] at state ``x`` (zero crossing = a wheel lifts off)."""
    return load_state(sc, t, x)[0]


def _validity_events(sc: OmniScenario) -> list:
    """Terminal events of :func:`simulate`: wheel lift-off, traction/load-loop instability."""
    static = sc.robot.inertia.M_p * sc.gravity.normal

    def wheel_liftoff(t: float, x: np.ndarray) -> float:
        n_min, margin = load_state(sc, t, x)
        # near the loop's pole the loads are meaningless; the instability event stops first
        return n_min if margin > 0.5 * sc.loop_margin_min else static

    def traction_load_instability(t: float, x: np.ndarray) -> float:
        return load_state(sc, t, x)[1] - sc.loop_margin_min

    for ev in (wheel_liftoff, traction_load_instability):
        ev.terminal = True  # type: ignore[attr-defined]
        ev.direction = -1  # type: ignore[attr-defined]
    return [wheel_liftoff, traction_load_instability]


EVENT_MESSAGES = {
    "wheel_liftoff": "wheel lift-off (a normal load reached 0)",
    "traction_load_instability": (
        "traction/load-transfer loop unstable (loop margin det(I - K) fell to {m:g}: the "
        "traction the slips demand cannot be carried without the robot pitching until a "
        "wheel unloads)"
    ),
}


def simulate(sc: OmniScenario, x0: np.ndarray | None = None) -> OmniResult:
    """Integrate the closed loop with LSODA; on solver failure the partial result is kept.

    With ``sc.stop_on_liftoff`` the run ends at the first validity event (module
    docstring): a wheel's normal load reaches zero (``event = "wheel_liftoff"``,
    ``liftoff_time`` set) or the traction/load loop becomes unstable
    (``event = "traction_load_instability"``); the result ends there and
    ``event_time`` is set.

    Raises :class:`SimulationError` (with ``partial`` = the :class:`OmniResult`
    up to the failure) if the solver fails or the state turns non-finite.
    """
    x0 = initial_state(sc) if x0 is None else np.asarray(x0, dtype=float)
    n_out = int(round(sc.t_end / sc.dt_out))
    t_eval = np.arange(n_out + 1) * sc.dt_out
    t_eval[-1] = min(t_eval[-1], sc.t_end)
    events = {ev.__name__: ev for ev in _validity_events(sc)} if sc.stop_on_liftoff else {}
    sol = integrate(lambda t, x: rhs(sc, t, x), x0, t_eval, method="LSODA", rtol=sc.rtol,
                    atol=sc.atol, max_step=0.05, events=events).with_event_point()
    res = outputs(sc, sol.t, sol.x)
    res.event, res.event_time = sol.event, sol.event_time
    res.liftoff_time = sol.event_time if sol.event == "wheel_liftoff" else None
    if sol.event is not None:
        text = EVENT_MESSAGES[sol.event].format(m=sc.loop_margin_min)
        res.message = f"{text} at t = {sol.event_time:.4g} s"
        return res
    if not sol.success:
        res.success, res.message = False, sol.message
        raise SimulationError(res.message, partial=res)
    return res


def simulate_sampled(sc: OmniScenario, period: float, x0: np.ndarray | None = None
                     ) -> OmniResult:
    """The closed loop with a **sampled** controller: evaluated at ``t_k = k period``, held.

    The model of a digital controller (and of a co-simulation whose
    controller steps every ``period``): at each ``t_k`` the controller reads
    the reference and the state, its torques are held (zero-order hold) until
    ``t_(k+1)`` and its integral state grows by ``period * e(t_k)`` (as in the
    controller FMUs' ``doStep``). Between samples the plant (platform, wheels,
    traction, load transfer) is integrated with LSODA like :func:`simulate`.
    ``t_end`` must be a whole number of periods and ``dt_out`` of a period
    divide into it (outputs land on samples). Lift-off is checked at the
    samples only. Raises :class:`SimulationError` (with ``partial``) on a
    solver failure.
    """
    require_positive("period [s]", period)
    n = int(round(sc.t_end / period))
    per_out = int(round(period / sc.dt_out)) if period >= sc.dt_out else 0
    if abs(n * period - sc.t_end) > 1e-9 * sc.t_end or n < 1:
        raise ParameterError("period [s]", period, f"a whole fraction of t_end = {sc.t_end}")
    x = initial_state(sc) if x0 is None else np.asarray(x0, dtype=float)
    ts, xs, taus = [0.0], [x], []  # taus[i]: the torque applied at row i
    every = max(1, int(round(sc.dt_out / period)))
    message, lift_t = "", None
    for k in range(n + 1):
        tk = k * period
        vel = body_to_world_velocity(x[2], x[3:6])
        tau, ref = _controller_torques(sc, tk, x[0:3], vel, x[9:12])
        if len(taus) < len(ts):
            taus.append(tau)
        if k == n:
            break
        if sc.stop_on_liftoff and min_normal_load(sc, tk, x) <= 0.0:
            lift_t, message = tk, f"wheel lift-off (a normal load reached 0) at t = {tk:.4g} s"
            break
        held = (tau, ctl.integral_rate(ref.pose, x[0:3]))
        t_in = [tk + j * sc.dt_out for j in range(1, per_out)] if per_out > 1 else []
        sol = integrate(lambda t, y, held=held: rhs(sc, t, y, held), x,
                        np.array([tk, *t_in, tk + period]), method="LSODA", rtol=sc.rtol,
                        atol=sc.atol, max_step=0.05)
        if not (sol.success and sol.complete):
            message = f"in [{tk:.4g}, {tk + period:.4g}] s: {sol.message}"
            break
        t_new, x_new = sol.t[1:], sol.x[1:]
        x = x_new[-1]
        keep = len(t_new) if (per_out > 1 or (k + 1) % every == 0 or k == n - 1) else 0
        ts.extend(t_new[:keep])
        xs.extend(x_new[:keep])
        taus.extend([tau] * max(keep - 1, 0))
    rows = len(taus)
    res = outputs(sc, np.array(ts[:rows]), np.array(xs[:rows]), np.array(taus))
    res.liftoff_time, res.message = lift_t, message
    if lift_t is not None:
        res.event, res.event_time = "wheel_liftoff", lift_t
    if message and lift_t is None:
        res.success = False
        raise SimulationError(message, partial=res)
    return res
