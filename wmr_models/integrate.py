"""Time integration of the library: one ``solve_ivp`` helper and the fixed-step RK4 of the FMUs.

* :func:`integrate` runs :func:`scipy.integrate.solve_ivp` for the library's
  reference simulations (``omni_sim``, ``single_wheel``, ``torus_wheel``, ``wmr3``):
  named terminal events, the samples where the state is still finite, errors
  raised inside the right-hand side turned into :class:`SimulationError`, and
  one result type, :class:`TimeResponse` (the base of the simulations' own
  result types).
* :func:`output_times`, :func:`sample_times`: output grids by integer counting
  (``k * dt``; ``n_out`` samples over ``[0, t_end]``).
* :func:`dop853_step`: one error-controlled step (DOP853, or :data:`STEP_METHODS`'
  RK45) for the FMUs that keep the reference's solver; :class:`CarriedDOP853` carries
  one run across their communication steps.
* :func:`rk4_steps`: the FMU wrappers hold no physics; they call it with the
  model's right-hand side and the inputs held constant over the step
  (zero-order hold, the FMI 2.0 co-simulation default).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import DOP853, RK45, solve_ivp

from wmr_models.errors import ParameterError, SimulationError, require_positive

Event = Callable[[float, np.ndarray], float]


@dataclass
class TimeResponse:
    """A sampled time response: times ``t`` (N,) [s] and how the run ended.

    ``success`` is False when the solver failed; ``event`` names the terminal
    event that ended the run (``event_time`` when), ``message`` says why it
    stopped (the solver's message for a run to the end). The simulations' result
    types (:class:`wmr_models.omni_sim.OmniResult`,
    :class:`wmr_models.single_wheel.SingleWheelResult`,
    :class:`wmr_models.torus_wheel.WheelTrajectory`,
    :class:`wmr_models.wmr3.KinematicsRun`, :class:`wmr_models.wmr3.DynamicsRun`)
    extend it with their signals; :func:`integrate` returns it with the states
    ``x`` (N, n).
    """

    t: np.ndarray
    success: bool = field(default=True, kw_only=True)
    message: str = field(default="", kw_only=True)
    event: str | None = field(default=None, kw_only=True)
    event_time: float | None = field(default=None, kw_only=True)


@dataclass
class Solution(TimeResponse):
    """:class:`TimeResponse` with the states ``x`` (N, n); ``event_state`` at ``event_time``."""

    x: np.ndarray = field(default_factory=lambda: np.empty((0, 0)))
    event_state: np.ndarray | None = field(default=None, kw_only=True)
    complete: bool = field(default=True, kw_only=True)  #: every requested sample reached
    #: the solver's continuous solution t -> x (with ``dense_output=True``), else None
    dense: Callable[[float], np.ndarray] | None = field(default=None, kw_only=True)

    def with_event_point(self) -> Solution:
        """The samples plus the state at the terminal event (if one ended the run)."""
        if self.event_state is None:
            return self
        return Solution(np.append(self.t, self.event_time), np.vstack([self.x, self.event_state]),
                        success=self.success, message=self.message, event=self.event,
                        event_time=self.event_time, complete=self.complete)


def output_times(t_end: float, dt: float, include_end: bool = True) -> np.ndarray:
    """``k * dt`` for k = 0, 1, ... up to ``t_end`` (integer counting); ``t_end`` itself
    appended when it is not a multiple of ``dt`` and ``include_end``."""
    n = int(math.floor(t_end / dt + 1e-9))
    t = np.arange(n + 1) * dt
    if include_end and t_end - t[-1] > 1e-9 * dt:
        t = np.append(t, t_end)
    return t


def sample_times(t_end: float, n_out: int) -> np.ndarray:
    """``n_out`` (>= 2) equally spaced times ``t_end * k / (n_out - 1)`` over ``[0, t_end]``."""
    t_end = require_positive("t_end [s]", t_end)
    n = int(n_out)
    if n < 2:
        raise ParameterError("n_out", n_out, ">= 2")
    return t_end * np.arange(n) / (n - 1)


def integrate(
    rhs: Callable[..., np.ndarray],
    x0: np.ndarray,
    t_eval: np.ndarray,
    *,
    method: str = "LSODA",
    rtol: float = 1e-9,
    atol: float = 1e-11,
    events: Mapping[str, Event] | None = None,
    args: Sequence = (),
    what: str = "simulation",
    catch: tuple[type[BaseException], ...] = (),
    **options,
) -> Solution:
    """``solve_ivp`` from ``t_eval[0]`` to ``t_eval[-1]``, sampled at ``t_eval``.

    ``events``: name -> terminal event function (``direction`` attributes are
    kept). Exceptions of the types in ``catch`` raised by ``rhs`` become a
    :class:`SimulationError` naming ``what``. Samples from the first
    non-finite state on are dropped (``complete`` is then False). The solver
    status is reported, not raised: ``success`` False when it failed;
    ``message`` is ``"solve_ivp (<method>) stopped at t = ... s: ..."`` for a
    failed or incomplete run, the event's name when one fired, the solver's
    message otherwise. ``dense_output=True`` (an option of ``solve_ivp``) fills
    :attr:`Solution.dense`.
    """
    names = list(events or {})
    evs = []
    for name in names:
        ev = events[name]
        ev.terminal = True  # type: ignore[attr-defined]
        evs.append(ev)
    try:
        sol = solve_ivp(rhs, (float(t_eval[0]), float(t_eval[-1])), x0, method=method,
                        t_eval=t_eval, rtol=rtol, atol=atol, events=evs or None,
                        args=tuple(args) or None, **options)
    except catch as exc:
        raise SimulationError(f"{what} failed: {type(exc).__name__}: {exc}") from exc
    X = sol.y.T
    finite = np.all(np.isfinite(X), axis=1)
    if not finite.all():
        X = X[: int(np.argmin(finite))]
    out = Solution(sol.t[: len(X)], X, success=sol.status >= 0,
                   complete=len(X) == len(t_eval), dense=sol.sol)
    if sol.status == 1 and sol.t_events:
        fired = [(float(te[0]), k) for k, te in enumerate(sol.t_events) if len(te)]
        out.event_time, k = min(fired)
        out.event, out.event_state = names[k], sol.y_events[k][0]
        out.message = names[k]
    elif not out.success or not out.complete:
        t_stop = out.t[-1] if len(out.t) else float(t_eval[0])
        out.success = False
        out.message = f"solve_ivp ({method}) stopped at t = {t_stop:.4g} s: {sol.message}"
    else:
        out.message = str(sol.message)
    return out

Rhs = Callable[[float, np.ndarray], np.ndarray]


def rk4_steps(f: Rhs, t0: float, x0: np.ndarray, h: float, n: int = 1) -> np.ndarray:
    """Integrate ``x' = f(t, x)`` from ``t0`` over ``h`` with ``n`` classical RK4 sub-steps.

    Sub-step times are ``t0 + k*h/n`` (integer counting). Raises
    :class:`SimulationError` if the state becomes non-finite.
    """
    if n < 1:
        raise ValueError(f"n = {n}: the number of RK4 sub-steps must be >= 1")
    x = np.array(x0, dtype=float)
    dt = h / n
    for k in range(n):
        t = t0 + k * dt
        k1 = f(t, x)
        k2 = f(t + 0.5 * dt, x + 0.5 * dt * k1)
        k3 = f(t + 0.5 * dt, x + 0.5 * dt * k2)
        k4 = f(t + dt, x + dt * k3)
        x = x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    if not np.all(np.isfinite(x)):
        raise SimulationError(f"RK4 produced a non-finite state at t = {t0 + h!r}", partial=x)
    return x


#: The error-controlled Runge-Kutta pairs of :func:`dop853_step` and :class:`CarriedDOP853`
#: by name: DOP853 (order 8, the reference's; its dense output costs 3 right-hand sides
#: per internal step) and RK45 (Dormand-Prince 5(4), 6 right-hand sides a step, a free
#: 4th-order dense output; cheaper at loose tolerances).
STEP_METHODS = {"DOP853": DOP853, "RK45": RK45}


def _step_method(method: str):
    try:
        return STEP_METHODS[method]
    except KeyError:
        raise ParameterError("step method", method, f"one of {sorted(STEP_METHODS)}") from None


def dop853_step(rhs: Rhs, t0: float, X0: np.ndarray, h: float, rtol: float, atol: float,
                first_step: float | None, what: str,
                method: str = "DOP853") -> tuple[np.ndarray, float]:
    """Error-controlled DOP853 (or another of :data:`STEP_METHODS`) from t0 to t0 + h (one
    communication step of an FMU): (X at t0 + h, the solver's proposed next internal
    step). ``first_step``: the first internal step (e.g. the one proposed at the end of
    the previous call; None or <= 0: scipy's own choice). Failures become
    :class:`SimulationError` naming ``what``."""
    solver_cls = _step_method(method)
    if first_step is not None and not (0.0 < first_step):
        first_step = None
    try:
        solver = solver_cls(rhs, t0, X0, t0 + h, rtol=rtol, atol=atol,
                        first_step=None if first_step is None else min(first_step, (t0 + h) - t0))
        while solver.status == "running":
            msg = solver.step()
            if solver.status == "failed":
                raise SimulationError(f"{what} at t = {t0!r} failed: {msg}")
    except SimulationError:
        raise
    except Exception as exc:
        raise SimulationError(f"{what} at t = {t0!r} failed: {type(exc).__name__}: {exc}") from exc
    return solver.y.copy(), float(solver.h_abs)


class CarriedDOP853:
    """DOP853 carried across communication points: one error-controlled run through
    many FMU steps, as in a monolithic run, each step's end state read from the
    dense output (7th order, within the tolerances). ``method``: another of
    :data:`STEP_METHODS` instead (RK45: 4th-order dense output).

    :meth:`advance` goes on with the running solver when it stands at ``(t0, X0)``
    from the previous call with the same tolerances and ``same_rhs`` is true;
    otherwise it starts a new solver there with ``make_rhs()`` (first internal step:
    the last one the previous solver took). The solver runs past the end of a step,
    so the right-hand side is evaluated beyond it: ``same_rhs`` must mean the same
    function of time, not only the same values at ``t0``. :meth:`reset` forgets the
    run (after a rollback, or to make the next step start afresh).
    """

    def __init__(self, method: str = "DOP853") -> None:
        self._method = method
        self._cls = _step_method(method)
        self._h: float | None = None
        self.reset()

    def reset(self) -> None:
        self._solver = None
        self._end: tuple[float, np.ndarray, tuple[float, float]] | None = None
        # the dense output of the solver's last step, built once per internal step (DOP853
        # spends 3 right-hand sides on it) however many communication points it spans
        self._dense: tuple[float, Callable[[float], np.ndarray]] | None = None

    def _continues(self, t0: float, X0: np.ndarray, rtol: float, atol: float) -> bool:
        if self._solver is None or self._end is None:
            return False
        t, X, tol = self._end
        return tol == (rtol, atol) and abs(t - t0) <= 1e-12 * max(1.0, abs(t0)) and \
            np.array_equal(X, X0)

    def advance(self, same_rhs: bool, make_rhs: Callable[[], Rhs], t0: float,
                X0: np.ndarray, h: float, rtol: float, atol: float, what: str) -> np.ndarray:
        """X at ``t0 + h`` (class docstring); failures become :class:`SimulationError`.

        The carried run's last internal step ends beyond ``t0 + h``; where it fails
        (the right-hand side refuses a stage, e.g. a state past a tip-over off the
        terrain), the step is taken again by a new solver bounded by ``t0 + h``
        (:func:`dop853_step`) and the next step starts a new run. Only when that fails
        too does the step fail."""
        t1 = t0 + h
        try:
            if not (same_rhs and self._continues(t0, X0, rtol, atol)):
                first = None if self._h is None else min(self._h, h)
                self._solver = self._cls(make_rhs(), t0, np.array(X0, dtype=float), math.inf,
                                         rtol=rtol, atol=atol, first_step=first)
                self._dense = None
            s = self._solver
            while s.t < t1:
                msg = s.step()
                if s.status == "failed":
                    raise SimulationError(f"{what} at t = {t0!r} failed: {msg}")
            X = s.y.copy() if s.t == t1 else self._dense_at(s, t1)
        except Exception:  # noqa: BLE001 - retried bounded below, which raises if it fails
            first = None if self._h is None else min(self._h, h)
            self.reset()
            X, self._h = dop853_step(make_rhs(), t0, np.array(X0, dtype=float), h, rtol, atol,
                                     first, what, self._method)
            return X
        self._h = float(s.h_abs)
        self._end = (t1, X, (rtol, atol))
        return X

    def _dense_at(self, s, t: float) -> np.ndarray:
        if self._dense is None or self._dense[0] != s.t:
            self._dense = (s.t, s.dense_output())
        return self._dense[1](t)
