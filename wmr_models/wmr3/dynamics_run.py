"""Dynamics runs of the three-wheeled robot with tip-over stability (lecture 3).

:func:`simulate_dynamics` integrates :func:`wmr_models.wmr3.dynamics.dynamics_rhs`
(DOP853, :func:`wmr_models.integrate.integrate`) from a consistent state and
samples every output (:func:`wmr_models.wmr3.outputs.sample_outputs`), the
energy and the force-angle stability measure into a :class:`DynamicsRun`.

Stability (force-angle, :func:`wmr_models.stability.force_angle_measure`):
support points = the three ground contact points in the order wheel 1, 2, 3
(axis 0 = rear axle 1-2, axis 1 = left side 2-3, axis 2 = right side 3-1,
0-based); the CoM is the whole robot's; f_r = sum_b m_b g + F_dist -
sum_b m_b a_b and n_r = M_dist + (p_c - r_G) x F_dist - sum_b [I_b alpha_b +
omega_b x I_b omega_b + (r_b - r_G) x m_b a_b] about the CoM r_G
(d'Alembert for several bodies; support reactions excluded; joint torques
are internal). Tip-over time: first sample with xi <= 0.

Real-time factor (measured on the development machine, 2 cores, Python 3.11):
see :data:`MEASURED_RTF` (simulated seconds per wall-clock second of
:func:`simulate_dynamics`, including the output post-processing).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wmr_models.errors import ParameterError, SimulationError, require_positive
from wmr_models.integrate import TimeResponse, integrate, sample_times
from wmr_models.stability import force_angle_measure_series
from wmr_models.surfaces import Surface
from wmr_models.wmr3.constraints import max_position_residual
from wmr_models.wmr3.dynamics import (
    DisturbanceFn,
    TorqueFn,
    WMR3Inertia,
    body_masses,
    contact_loads,
    dynamics_rhs,
    energy,
    evaluate,
)
from wmr_models.wmr3.geometry import N_STATE, Vec, WMR3Geometry, check_state
from wmr_models.wmr3.kinematics import edge_event
from wmr_models.wmr3.outputs import SLIP_LIMIT, VALID_MU, no_slip_valid, sample_outputs

__all__ = ["MEASURED_RTF", "DynamicsRun", "simulate_dynamics"]

#: Real-time factor (simulated s per wall s of :func:`simulate_dynamics`) measured on the
#: development machine (2-core AMD EPYC, Python 3.11, one process, no other jobs, with the
#: steering link, rotor inertias and steering damper): ``wmr3-dynamics`` 6.8 (4 s in
#: 0.58 s); ``python -m bench.wmr3``'s monolithic runs: ``wmr3-stability-plane`` 4.7,
#: ``-incline`` 5.4, ``-obstacle`` 2.1, ``-uneven`` 2.2.
MEASURED_RTF: float = 6.8


@dataclass
class DynamicsRun(TimeResponse):
    """Sampled dynamics run with stability (all in {0}).

    t (N,) s; X (N, 30) states; contacts, centres (N, 3, 3) m (wheel index
    second); com (N, 3) m; f_r (N, 3) N, n_r (N, 3) N m (net load at the CoM);
    contact_force (N, 3, 3) N (on wheel i from the ground); normal_load (N, 3)
    N; traction_ratio (N, 3); holonomic (N, 18), distance (N, 3) residuals;
    slip (N, 3, 3) m/s (independent chain check); theta (N, 3) rad and xi (N,)
    N (force-angle measure), critical_axis (N,) 0-based; energy (N, 2) J
    (kinetic, potential); wall_s: integration wall time (s); ``status``: the solver's
    message or the stop (event ``"terrain edge"``, ``"tilt limit"`` or ``"lift-off"``;
    how it ended: :class:`TimeResponse`).
    """

    X: Vec
    contacts: Vec
    centres: Vec
    com: Vec
    f_r: Vec
    n_r: Vec
    contact_force: Vec
    normal_load: Vec
    traction_ratio: Vec
    holonomic: Vec
    distance: Vec
    slip: Vec
    theta: Vec
    xi: Vec
    critical_axis: NDArray[np.int64]
    energy: Vec
    wall_s: float

    @property
    def status(self) -> str:
        """The solver's message, or ``stopped by the <event> event at t = ... s``."""
        return self.message

    @property
    def max_holonomic_residual(self) -> float:
        """Largest position residual (m): centre positions and wheel-centre distances."""
        return max_position_residual(self.holonomic, self.distance)

    @property
    def max_slip_speed(self) -> float:
        """max |slip| (m/s)."""
        return float(np.max(np.linalg.norm(self.slip, axis=2)))

    @property
    def tipover_time(self) -> float | None:
        """First sample time with xi <= 0 (s), None when there is none."""
        k = np.flatnonzero(self.xi <= 0)
        return float(self.t[k[0]]) if k.size else None

    def invalid_from(self, mu: float = VALID_MU, slip_limit: float = SLIP_LIMIT) -> float | None:
        """First time (s) where the no-slip model is not valid: a normal load <= 0, a
        traction ratio > mu or a slip speed > slip_limit (m/s); None when none."""
        ok = no_slip_valid(self.normal_load, self.traction_ratio, self.slip, mu, slip_limit)
        k = np.flatnonzero(~ok)
        return float(self.t[k[0]]) if k.size else None


def _torque_fn(torques: TorqueFn | ArrayLike) -> TorqueFn:
    if callable(torques):
        return torques
    c = np.asarray(torques, dtype=float).reshape(-1)
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise ParameterError("torques [N m]", torques, "3 finite torques or a callable")

    def tq(t: float, X: Vec) -> Vec:
        return c

    return tq


def _stop_events(geom, ground, inertia, tq, disturbance, edge_margin: float, max_tilt: float,
                 stop_load: float | None) -> dict[str, Callable[[float, Vec], float]]:
    """The terminal events by name: terrain edge, tilt limit, lift-off."""
    events = {}
    ev_edge = edge_event(ground, edge_margin)
    if ev_edge is not None:
        events["terrain edge"] = ev_edge

    def tilt(t: float, X: Vec) -> float:
        return max_tilt - float(np.max(np.abs(X[9:11])))

    events["tilt limit"] = tilt
    if stop_load is not None:
        weight = inertia.gravity * float(body_masses(geom, inertia).sum())

        def lift(t: float, X: Vec) -> float:
            ev = evaluate(geom, ground, inertia, t, X, tq, disturbance)
            _, _, _, F, nrm = contact_loads(geom, ground, inertia, ev, X[:N_STATE])
            return float(np.min(np.einsum("ij,ij->i", F, nrm))) - stop_load * weight

        events["lift-off"] = lift
    return events


def simulate_dynamics(
    geom: WMR3Geometry,
    ground: Surface,
    inertia: WMR3Inertia,
    x0: ArrayLike,
    torques: TorqueFn | ArrayLike,
    t_end: float,
    u0: ArrayLike = (0.0, 0.0, 0.0),
    n_out: int = 201,
    disturbance: DisturbanceFn | None = None,
    rtol: float = 1e-9,
    atol: float = 1e-11,
    edge_margin: float = 0.05,
    max_tilt: float = 1.2,
    stop_load: float | None = -0.25,
) -> DynamicsRun:
    """Integrate the dynamics from a consistent state x0 (27,) and actuated rates u0.

    ``torques`` is (tau_1, tau_2, tau_3) (N m) or a callable (t, X) -> 3 torques.
    Stops early (status says so) at a bounded terrain's edge (``edge_margin``, m),
    when a tilt exceeds ``max_tilt`` (rad), or, unless ``stop_load`` is None,
    when a normal load falls below ``stop_load`` times the robot's weight (the
    robot is then tipping over and the bilateral no-slip model is far outside
    its validity).
    """
    x0 = check_state(x0)
    u0 = np.asarray(u0, dtype=float).reshape(-1)
    if u0.shape != (3,):
        raise ParameterError("u0 [rad/s]", u0, "3 rates (theta_1', theta_2', phi_3')")
    tq = _torque_fn(torques)
    t_eval = sample_times(t_end, n_out)
    max_tilt = require_positive("max_tilt [rad]", max_tilt)
    rhs = dynamics_rhs(geom, ground, inertia, tq, disturbance)
    events = _stop_events(geom, ground, inertia, tq, disturbance, edge_margin, max_tilt,
                          stop_load)
    t0 = time.perf_counter()
    sol = integrate(rhs, np.concatenate((x0, u0)), t_eval, method="DOP853", rtol=rtol,
                    atol=atol, events=events, what="wmr3 dynamics", catch=(Exception,))
    wall = time.perf_counter() - t0
    if not sol.success:
        raise SimulationError(f"wmr3 dynamics: {sol.message}", partial={"t": sol.t, "y": sol.x.T})
    ending = {"message": sol.message, "event": sol.event, "event_time": sol.event_time}
    if sol.event is not None:
        ending["message"] = f"stopped by the {sol.event} event at t = {sol.t[-1]:.4g} s"
    return _post(geom, ground, inertia, sol.t, sol.x, tq, disturbance, wall, ending)


def _post(geom, ground, inertia, T, X, tq, disturbance, wall, ending: dict) -> DynamicsRun:
    n = len(T)
    smp = [sample_outputs(geom, ground, inertia, T[k], X[k], tq, disturbance) for k in range(n)]

    def stack(name: str) -> Vec:
        return np.array([getattr(s, name) for s in smp])

    En = np.array([energy(geom, ground, inertia, X[k]) for k in range(n)])
    P, com, fr, nr = stack("contacts"), stack("com"), stack("f_r"), stack("n_r")
    fa = force_angle_measure_series(P, com, fr, nr)
    return DynamicsRun(
        T,
        X,
        P,
        stack("centres"),
        com,
        fr,
        nr,
        stack("contact_force"),
        stack("normal_load"),
        stack("traction_ratio"),
        stack("holonomic"),
        stack("distance"),
        stack("slip"),
        fa.theta,
        fa.xi,
        fa.critical_axis,
        En,
        wall,
        **ending,
    )
