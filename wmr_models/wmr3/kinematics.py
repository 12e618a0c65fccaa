"""Kinematics runs of the three-wheeled robot: the sampled result and the direct kinematics.

:func:`run_kinematics` integrates a 27-coordinate state rate with DOP853
(:func:`wmr_models.integrate.integrate`), optionally projecting the state back
onto the holonomic constraints at every output time, and samples contacts,
residuals and the independent slip check (:class:`KinematicsRun`); the direct
(:func:`simulate_direct_kinematics`) and inverse
(:func:`wmr_models.wmr3.inverse.simulate_inverse_kinematics`) kinematics use it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from wmr_models.errors import ParameterError, SimulationError
from wmr_models.integrate import TimeResponse, integrate, sample_times
from wmr_models.surfaces import GraphSurface, Surface
from wmr_models.wmr3.constraints import (
    distance_residuals,
    holonomic_residuals,
    max_position_residual,
    project_state,
    slip_velocities,
    state_rate,
)
from wmr_models.wmr3.geometry import (
    ACTUATED,
    IX,
    Vec,
    WMR3Geometry,
    check_state,
    contact_points,
)

__all__ = [
    "InputFn",
    "KinematicsRun",
    "as_input",
    "edge_event",
    "run_kinematics",
    "simulate_direct_kinematics",
]

RateFn = Callable[[float, Vec], Vec]


@dataclass
class KinematicsRun(TimeResponse):
    """Sampled kinematics run (how it ended: :class:`TimeResponse`).

    t (N,) s; x (N, 27) states; xdot (N, 27) rates; contacts, centres (N, 3, 3)
    m (contact points and wheel centres from contact coordinates, wheel index
    second); holonomic (N, 18) residuals (m / rad); distance (N, 3) residuals
    of |C_i - C_j| (m); slip (N, 3, 3) m/s; ``status``: the solver's message or
    the terrain-edge stop (event ``"terrain edge"``).
    """

    x: Vec
    xdot: Vec
    contacts: Vec
    centres: Vec
    holonomic: Vec
    distance: Vec
    slip: Vec
    dense: Callable[[float], Vec] | None = None

    @property
    def status(self) -> str:
        """The solver's message, or ``stopped by the terrain-edge event at t = ... s``."""
        return self.message

    def actuator_rates(self, t: float) -> Vec:
        """(theta_1', theta_2', phi_3') at time t from the dense solution (rad/s)."""
        if self.dense is None:
            raise ParameterError("KinematicsRun.dense", None, "a run made with dense output")
        return self.dense(t)[list(ACTUATED)]

    @property
    def max_holonomic_residual(self) -> float:
        """Largest position residual of the holonomic constraints (m): the 9
        centre-position residuals and the 3 distance residuals."""
        return max_position_residual(self.holonomic, self.distance)

    @property
    def max_orientation_residual(self) -> float:
        """Largest orientation residual (rad)."""
        return float(np.max(np.abs(self.holonomic.reshape(-1, 3, 6)[:, :, 3:])))

    @property
    def max_slip_speed(self) -> float:
        """max over time and wheels of |slip| (m/s)."""
        return float(np.max(np.linalg.norm(self.slip, axis=2)))


InputFn = Callable[[float], ArrayLike]


def edge_event(ground: Surface, margin: float) -> Callable[[float, Vec], float] | None:
    """Event function: positive while every contact is more than ``margin`` (m) inside a
    bounded terrain's domain; None for an unbounded ground."""
    if not isinstance(ground, GraphSurface):
        return None
    x0, x1, y0, y1 = ground.bounds
    if not all(math.isfinite(b) for b in (x0, x1, y0, y1)):
        return None
    iu = [IX.ground(i).start for i in range(3)]
    iv = [k + 1 for k in iu]

    def edge(t: float, x: Vec) -> float:
        u, v = x[iu], x[iv]
        return float(min(np.min(u - x0), np.min(x1 - u), np.min(v - y0), np.min(y1 - v)) - margin)

    edge.terminal = True  # type: ignore[attr-defined]
    return edge


def _sampled(geom, ground, T, X, rate_fn: RateFn, ending: dict, dense=None) -> KinematicsRun:
    n = len(T)
    Xd = np.empty_like(X)
    Pc, Cc = np.empty((n, 3, 3)), np.empty((n, 3, 3))
    H, D, S = np.empty((n, 18)), np.empty((n, 3)), np.empty((n, 3, 3))
    for k in range(n):
        Xd[k] = rate_fn(T[k], X[k])
        Pc[k], Cc[k] = contact_points(geom, ground, X[k])
        H[k] = holonomic_residuals(geom, ground, X[k])
        D[k] = distance_residuals(geom, ground, X[k])
        S[k] = slip_velocities(geom, ground, X[k], Xd[k])
    return KinematicsRun(T, X, Xd, Pc, Cc, H, D, S, dense, **ending)


def _ending(message: str, event_time: float | None) -> dict:
    """How the run ended, as :class:`TimeResponse` keywords: the solver's ``message``,
    or the terrain-edge stop at ``event_time`` (s)."""
    if event_time is None:
        return {"message": message}
    return {"message": f"stopped by the terrain-edge event at t = {event_time:.4g} s",
            "event": "terrain edge", "event_time": event_time}


def _solve_free(rate_fn, x0, t_eval, events, rtol, atol, what, dense):
    """One DOP853 run over t_eval: (T, X, ending, dense pieces)."""
    sol = integrate(rate_fn, x0, t_eval, method="DOP853", rtol=rtol, atol=atol,
                    events=events, what=what, dense_output=dense)
    if not sol.success:
        raise SimulationError(f"{what}: {sol.message}", partial={"t": sol.t, "y": sol.x.T})
    ending = _ending(sol.message, sol.event_time if sol.event else None)
    return sol.t, sol.x, ending, [(0.0, sol.dense)] if dense else []


def _solve_projected(geom, ground, rate_fn, x0, t_eval, events, rtol, atol, fixed, what, dense):
    """DOP853 output interval by output interval, projected onto the holonomic
    constraints after each: (T, X, ending, dense pieces)."""
    Ts, Xs, pieces = [0.0], [x0.copy()], []
    x = x0.copy()
    ending = _ending("The solver successfully reached the end of the integration interval.",
                     None)
    for k in range(1, len(t_eval)):
        sol = integrate(rate_fn, x, t_eval[k - 1 : k + 1], method="DOP853", rtol=rtol,
                        atol=atol, events=events, what=what,
                        dense_output=dense)
        if dense:
            pieces.append((float(t_eval[k - 1]), sol.dense))
        if not sol.success:
            raise SimulationError(f"{what}: {sol.message}",
                                  partial={"t": np.array(Ts), "y": np.array(Xs).T})
        end = sol.event_state if sol.event else sol.x[-1]
        x = project_state(geom, ground, end, fixed=fixed)
        if sol.event:
            ending = _ending("", sol.event_time)
            break
        Ts.append(float(t_eval[k]))
        Xs.append(x)
    return np.array(Ts), np.array(Xs), ending, pieces


def run_kinematics(
    geom: WMR3Geometry,
    ground: Surface,
    x0: ArrayLike,
    rate_fn: RateFn,
    t_eval: Vec,
    *,
    rtol: float,
    atol: float,
    project: bool,
    fixed: Sequence[int],
    edge_margin: float,
    what: str,
    dense: bool = False,
) -> KinematicsRun:
    """Integrate x' = rate_fn(t, x) from x0 (27,) over ``t_eval`` and sample the run.

    ``project``: integrate output interval by output interval and project onto
    the holonomic constraints after each, keeping the coordinates ``fixed``.
    Stops at a bounded terrain's edge (``edge_margin``, m; the status says so).
    ``dense``: the run's :meth:`KinematicsRun.actuator_rates` at any time.
    Raises :class:`SimulationError` (``what`` names the run) when the solver fails.
    """
    x0 = check_state(x0)
    ev = edge_event(ground, edge_margin)
    events = {"terrain edge": ev} if ev is not None else None
    try:
        if project:
            T, X, ending, pieces = _solve_projected(geom, ground, rate_fn, x0, t_eval, events,
                                                    rtol, atol, fixed, what, dense)
        else:
            T, X, ending, pieces = _solve_free(rate_fn, x0, t_eval, events, rtol, atol, what,
                                               dense)
    except SimulationError:
        raise
    except Exception as exc:
        raise SimulationError(f"{what} failed: {type(exc).__name__}: {exc}") from exc
    dense_fn = None
    if dense:
        starts = np.array([p[0] for p in pieces])

        def dense_fn(t: float) -> Vec:
            k = max(0, int(np.searchsorted(starts, t, side="right")) - 1)
            return rate_fn(t, pieces[k][1](t))

    return _sampled(geom, ground, T, X, rate_fn, ending, dense_fn)


def as_input(fn: InputFn | ArrayLike, name: str) -> InputFn:
    """``fn`` itself when callable, else the constant function of its 3 finite rates."""
    if callable(fn):
        return fn
    c = np.asarray(fn, dtype=float).reshape(-1)
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise ParameterError(name, fn, "3 finite rates or a callable t -> 3 rates")
    return lambda t: c


def simulate_direct_kinematics(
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
) -> KinematicsRun:
    """Direct kinematics: inputs(t) = (theta_1', theta_2', phi_3') (rad/s) -> motion.

    Stops early (status says so) when a contact comes within ``edge_margin``
    (m) of a bounded terrain's edge.
    """
    u = as_input(inputs, "inputs [rad/s]")

    def rate(t: float, x: Vec) -> Vec:
        return state_rate(geom, ground, x, u(t), ACTUATED)

    return run_kinematics(geom, ground, x0, rate, sample_times(t_end, n_out), rtol=rtol,
                          atol=atol, project=project, fixed=ACTUATED, edge_margin=edge_margin,
                          what="direct kinematics")
