"""The three-wheeled robot's no-slip dynamics and kinematics stepped in time (for co-simulation).

:func:`initial_state` builds the consistent 30-entry state X (27
coordinates + the actuated rates) from a planar pose; :func:`advance`
integrates :func:`wmr_models.wmr3.dynamics.dynamics_rhs` over one
communication step with an error-controlled solver
(:func:`wmr_models.integrate.dop853_step`: DOP853, the solver and tolerances
of :func:`~wmr_models.wmr3.dynamics_run.simulate_dynamics`), the torques
linear in time over the step (``tau + tau_rate (t - t0)``: a first-order hold
that is exact for the lecture's ``a + b t`` profiles) and the disturbance
wrench held; :class:`CarriedAdvance` is :func:`advance` with the solver
carried across communication steps while the inputs continue the same torque
profile (as in the monolithic run: no restart at each point);
:func:`advance_kinematics` does the same for the direct
kinematics. The outputs at a communication point:
:mod:`wmr_models.wmr3.outputs`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from wmr_models.errors import ParameterError
from wmr_models.integrate import CarriedDOP853, dop853_step
from wmr_models.surfaces import GraphSurface, Surface
from wmr_models.wmr3.constraints import consistent_state, state_rate
from wmr_models.wmr3.dynamics import DisturbanceFn, WMR3Inertia, dynamics_rhs
from wmr_models.wmr3.geometry import IX, Vec, WMR3Geometry

__all__ = ["CarriedAdvance", "advance", "advance_kinematics", "check_on_terrain",
           "initial_state"]


def initial_state(
    geom: WMR3Geometry,
    ground: Surface,
    x_c: float,
    y_c: float,
    gamma: float,
    u0: ArrayLike = (0.0, 0.0, 0.0),
) -> Vec:
    """X (30,): the consistent coordinates at planar pose (x_c, y_c, gamma) (m, m, rad),
    then the actuated rates u0 (theta_1', theta_2', phi_3') (rad/s)."""
    u = np.asarray(u0, dtype=float).reshape(-1)
    if u.shape != (3,):
        raise ParameterError("u0 [rad/s]", u0, "3 rates (theta_1', theta_2', phi_3')")
    return np.concatenate((consistent_state(geom, ground, x_c, y_c, gamma), u))


def check_on_terrain(ground: Surface, X: ArrayLike, margin: float = 0.0) -> None:
    """Raise ``ValueError`` naming the wheel and its position when a contact point is
    closer than ``margin`` (m) to the edge of a bounded terrain's domain."""
    if not isinstance(ground, GraphSurface):
        return
    x = np.asarray(X, dtype=float)
    for i in range(3):
        q = x[IX.q(i)]
        if not ground.contains(q[2], q[3], margin):
            x0, x1, y0, y1 = ground.bounds
            raise ValueError(
                f"the contact of wheel {i + 1} at (x, y) = ({q[2]:.6g}, {q[3]:.6g}) m left the "
                f"terrain's domain [{x0:g}, {x1:g}] x [{y0:g}, {y1:g}] m (margin {margin:g} m)"
            )


def advance(
    geom: WMR3Geometry,
    ground: Surface,
    inertia: WMR3Inertia,
    t0: float,
    X: ArrayLike,
    h: float,
    tau: ArrayLike,
    tau_rate: ArrayLike = (0.0, 0.0, 0.0),
    wrench: tuple[ArrayLike, ArrayLike] | None = None,
    rtol: float = 1e-9,
    atol: float = 1e-11,
    first_step: float | None = None,
    method: str = "DOP853",
) -> tuple[Vec, float]:
    """(X at t0 + h, next internal step) (s): torques tau + tau_rate (t - t0) (N m),
    disturbance ``wrench`` = (F_dist (N), M_dist (N m)) in {0} held over the step
    (module docstring). ``first_step``: the solver's first internal step (s), e.g. the
    step proposed at the end of the previous call (None: scipy's own choice); passing
    it on saves the step-size search at every communication point. ``method``: the
    solver (:data:`wmr_models.integrate.STEP_METHODS`).

    Raises :class:`~wmr_models.errors.SimulationError` when the solver fails.
    """
    tau0 = np.asarray(tau, dtype=float).reshape(3)
    rate = np.asarray(tau_rate, dtype=float).reshape(3)

    def torques(t: float, _X: Vec) -> Vec:
        return tau0 + rate * (t - t0)

    dist: DisturbanceFn | None = None
    if wrench is not None:
        F, M = (np.asarray(w, dtype=float).reshape(3) for w in wrench)
        if np.any(F) or np.any(M):

            def dist(t: float, _X: Vec) -> tuple[Vec, Vec]:
                return F, M

    rhs = dynamics_rhs(geom, ground, inertia, torques, dist)
    X0 = np.asarray(X, dtype=float)
    return dop853_step(rhs, t0, X0, h, rtol, atol, first_step, "wmr3 no-slip step", method)


def advance_kinematics(
    geom: WMR3Geometry,
    ground: Surface,
    t0: float,
    x: ArrayLike,
    h: float,
    rates: ArrayLike,
    rtol: float = 1e-10,
    atol: float = 1e-12,
) -> Vec:
    """x (27,) at t0 + h (s) under constant driven rates (theta_1', theta_2', phi_3')
    (rad/s), DOP853 as :func:`wmr_models.wmr3.kinematics.simulate_direct_kinematics`."""
    u = np.asarray(rates, dtype=float).reshape(3)

    def rhs(t: float, z: Vec) -> Vec:
        return state_rate(geom, ground, z, u)

    X, _ = dop853_step(rhs, t0, np.asarray(x, dtype=float), h, rtol, atol, None,
                       "wmr3 kinematics step")
    return X


class CarriedAdvance:
    """:func:`advance` with one DOP853 run carried across communication steps.

    The run goes on while the step's inputs continue its torque profile: the
    same ``tau_rate`` and disturbance wrench, and ``tau`` equal to the profile's
    value at the step's start to 1e-12 (relative; the lecture's ``a + b t`` sent
    as ``tau = a + b t_n``, ``tau_rate = b`` continues exactly up to rounding).
    Any other change of the inputs, a new state ``X`` (a rollback) or
    :meth:`reset` starts a new run at the step's start. The end state of each
    step is the run's dense output there (within the tolerances; the FMU
    option ``carry_solver``, README).
    """

    def __init__(self, geom: WMR3Geometry, ground: Surface, inertia: WMR3Inertia) -> None:
        self.geom, self.ground, self.inertia = geom, ground, inertia
        self._run, self._method = CarriedDOP853(), "DOP853"
        self._profile: tuple[float, Vec, Vec, Vec, Vec] | None = None

    def reset(self) -> None:
        self._run.reset()
        self._profile = None

    def _continues(self, t0: float, tau: Vec, rate: Vec, F: Vec, M: Vec) -> bool:
        if self._profile is None:
            return False
        t_p, tau_p, rate_p, F_p, M_p = self._profile
        now = tau_p + rate_p * (t0 - t_p)
        return bool(np.array_equal(rate, rate_p) and np.array_equal(F, F_p)
                    and np.array_equal(M, M_p)
                    and np.all(np.abs(tau - now) <= 1e-12 * (1.0 + np.abs(tau))))

    def __call__(self, t0: float, X: ArrayLike, h: float, tau: ArrayLike,
                 tau_rate: ArrayLike = (0.0, 0.0, 0.0),
                 wrench: tuple[ArrayLike, ArrayLike] | None = None, rtol: float = 1e-9,
                 atol: float = 1e-11, method: str = "DOP853") -> Vec:
        """X at t0 + h (s) (the arguments of :func:`advance`; another ``method`` than the
        previous step's starts a new run)."""
        if method != self._method:
            self._run, self._method = CarriedDOP853(method), method
        tau0 = np.asarray(tau, dtype=float).reshape(3)
        rate = np.asarray(tau_rate, dtype=float).reshape(3)
        F, M = (np.zeros(3), np.zeros(3)) if wrench is None else \
            (np.asarray(w, dtype=float).reshape(3) for w in wrench)
        same = self._continues(t0, tau0, rate, F, M)
        if not same:
            self._profile = (t0, tau0, rate, F, M)

        def make_rhs():  # noqa: ANN202
            t_p, tau_p, rate_p, F_p, M_p = self._profile
            dist: DisturbanceFn | None = None
            if np.any(F_p) or np.any(M_p):
                def dist(t: float, _X: Vec) -> tuple[Vec, Vec]:
                    return F_p, M_p
            return dynamics_rhs(self.geom, self.ground, self.inertia,
                                lambda t, _X: tau_p + rate_p * (t - t_p), dist)

        return self._run.advance(same, make_rhs, t0, np.asarray(X, dtype=float), h, rtol, atol,
                                 "wmr3 no-slip step")
