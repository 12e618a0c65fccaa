"""The three-wheeled robot's no-slip dynamics stepped in time (for co-simulation).

:func:`initial_state` builds the consistent 30-entry state X (27
coordinates + the actuated rates) from a planar pose; :func:`advance`
integrates :func:`wmr_models.wmr3_dynamics.dynamics_rhs` over one
communication step with an error-controlled solver (DOP853, the solver and
tolerances of :func:`~wmr_models.wmr3_dynamics.simulate_dynamics`), the
torques linear in time over the step (``tau + tau_rate (t - t0)``: a
first-order hold that is exact for the lecture's ``a + b t`` profiles) and
the disturbance wrench held; :func:`sample_outputs` gives every output at
one (t, X) (:class:`Sample`; the monolithic run samples the same function).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import DOP853

from wmr_models.errors import ParameterError, SimulationError
from wmr_models.surfaces import GraphSurface, Surface
from wmr_models.wmr3 import (
    IX,
    N_STATE,
    WMR3Geometry,
    chain_wheel_pose,
    consistent_state,
    contact_points,
    distance_residuals,
    holonomic_residuals,
    slip_velocities,
    state_rate,
)
from wmr_models.wmr3_dynamics import (
    DisturbanceFn,
    Evaluation,
    TorqueFn,
    WMR3Inertia,
    contact_loads,
    dynamics_rhs,
    evaluate,
)

__all__ = [
    "KinematicSample",
    "LoadSample",
    "Sample",
    "StateSample",
    "advance",
    "advance_kinematics",
    "check_on_terrain",
    "initial_state",
    "combine",
    "kinematic_outputs",
    "load_outputs",
    "sample_outputs",
    "state_outputs",
]

Vec = NDArray[np.float64]


class Sample(NamedTuple):
    """Everything the no-slip model outputs at one (t, X) (all in {0}).

    contacts, centres (3, 3) m (wheel i in row i); com (3,) m; f_r (3,) N, n_r
    (3,) N m (net load at the CoM, support reactions excluded); contact_force
    (3, 3) N (on wheel i from the ground); normal_load (3,) N; traction_ratio
    (3,) = |F_t| / |N|; holonomic (18,) and distance (3,) residuals; slip (3, 3)
    m/s (independent chain check); ev: the evaluation (rates, accelerations).
    """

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
    ev: Evaluation

    @property
    def holonomic_residual(self) -> float:
        """Largest position residual (m): centre positions and wheel-centre distances."""
        pos = self.holonomic.reshape(3, 6)[:, :3]
        return float(max(np.max(np.abs(pos)), np.max(np.abs(self.distance))))

    def valid(self, mu: float = 1.0, slip_limit: float = 1e-3) -> bool:
        """No-slip model valid here: every normal load > 0, traction ratios <= mu and
        slip speeds <= slip_limit (m/s) (the test of :meth:`DynamicsRun.invalid_from`)."""
        return bool(
            np.all(self.normal_load > 0)
            and np.all(self.traction_ratio <= mu)
            and np.max(np.linalg.norm(self.slip, axis=1)) <= slip_limit
        )


class StateSample(NamedTuple):
    """The outputs that depend on the state alone (as in :class:`Sample`) and x' (27,)."""

    contacts: Vec
    centres: Vec
    com: Vec
    holonomic: Vec
    distance: Vec
    slip: Vec
    xdot: Vec

    @property
    def holonomic_residual(self) -> float:
        """Largest position residual (m): centre positions and wheel-centre distances."""
        pos = self.holonomic.reshape(3, 6)[:, :3]
        return float(max(np.max(np.abs(pos)), np.max(np.abs(self.distance))))


def state_outputs(geom: WMR3Geometry, ground: Surface, inertia: WMR3Inertia,
                  X: ArrayLike) -> StateSample:
    """Contacts, centres, CoM, residuals, slip and x' at X (no torques needed)."""
    X = np.asarray(X, dtype=float)
    x, u = X[:N_STATE], X[N_STATE:]
    P, C = contact_points(geom, ground, x)
    ch = chain_wheel_pose(geom, x)
    m = geom.wheel.mass
    masses = np.array([inertia.platform_mass, m, m, m, 0.0])  # + massless steering link
    pos = np.array([x[0:3]] + [g.C_chain for g in ch] + [ch[2].C_chain])
    com = (masses @ pos) / masses.sum()
    xdot = state_rate(geom, ground, x, u)
    H = holonomic_residuals(geom, ground, x)
    D = distance_residuals(geom, ground, x)
    S = slip_velocities(geom, ground, x, xdot)
    return StateSample(P, C, com, H, D, S, xdot)


class LoadSample(NamedTuple):
    """The outputs that depend on the torques and the disturbance too (as in :class:`Sample`)."""

    f_r: Vec
    n_r: Vec
    contact_force: Vec
    normal_load: Vec
    traction_ratio: Vec
    ev: Evaluation


def load_outputs(
    geom: WMR3Geometry,
    ground: Surface,
    inertia: WMR3Inertia,
    t: float,
    X: ArrayLike,
    torques: TorqueFn,
    disturbance: DisturbanceFn | None = None,
) -> LoadSample:
    """Net load at the CoM, contact forces, normal loads and traction ratios at (t, X)."""
    X = np.asarray(X, dtype=float)
    ev = evaluate(geom, ground, inertia, t, X, torques, disturbance)
    fr, nr, _com, Fc, nrm = contact_loads(geom, ground, inertia, ev, X[:N_STATE])
    Nl = np.einsum("ij,ij->i", Fc, nrm)
    Ft = Fc - Nl[:, None] * nrm
    Tr = np.linalg.norm(Ft, axis=1) / np.maximum(np.abs(Nl), 1e-12)
    return LoadSample(fr, nr, Fc, Nl, Tr, ev)


def combine(st: StateSample, ld: LoadSample) -> Sample:
    """The :class:`Sample` of a state part and a load part at the same (t, X)."""
    return Sample(st.contacts, st.centres, st.com, ld.f_r, ld.n_r, ld.contact_force,
                  ld.normal_load, ld.traction_ratio, st.holonomic, st.distance, st.slip, ld.ev)


def sample_outputs(
    geom: WMR3Geometry,
    ground: Surface,
    inertia: WMR3Inertia,
    t: float,
    X: ArrayLike,
    torques: TorqueFn,
    disturbance: DisturbanceFn | None = None,
) -> Sample:
    """The model's outputs at (t, X) (:class:`Sample`; what :class:`DynamicsRun` samples):
    :func:`state_outputs` and :func:`load_outputs` together."""
    return combine(state_outputs(geom, ground, inertia, X),
                   load_outputs(geom, ground, inertia, t, X, torques, disturbance))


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


def _integrate(rhs, t0: float, X0: Vec, h: float, rtol: float, atol: float,
               first_step: float | None, what: str) -> tuple[Vec, float]:
    """DOP853 from t0 to t0 + h; returns (X, proposed next internal step)."""
    if first_step is not None and not (0.0 < first_step):
        first_step = None
    try:
        solver = DOP853(rhs, t0, X0, t0 + h, rtol=rtol, atol=atol,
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
) -> tuple[Vec, float]:
    """(X at t0 + h, next internal step) (s): torques tau + tau_rate (t - t0) (N m),
    disturbance ``wrench`` = (F_dist (N), M_dist (N m)) in {0} held over the step
    (module docstring). ``first_step``: the solver's first internal step (s), e.g. the
    step proposed at the end of the previous call (None: scipy's own choice); passing
    it on saves the step-size search at every communication point.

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
    return _integrate(rhs, t0, X0, h, rtol, atol, first_step, "wmr3 no-slip step")


class KinematicSample(NamedTuple):
    """Direct-kinematics outputs at one state: contacts, centres (3, 3) m, xdot (27,),
    holonomic_residual (m, as :attr:`Sample.holonomic_residual`)."""

    contacts: Vec
    centres: Vec
    xdot: Vec
    holonomic_residual: float


def kinematic_outputs(
    geom: WMR3Geometry, ground: Surface, x: ArrayLike, rates: ArrayLike
) -> KinematicSample:
    """Contacts, centres, x' for driven rates (theta_1', theta_2', phi_3') (rad/s), residual."""
    x = np.asarray(x, dtype=float)
    P, C = contact_points(geom, ground, x)
    H = holonomic_residuals(geom, ground, x).reshape(3, 6)[:, :3]
    D = distance_residuals(geom, ground, x)
    res = float(max(np.max(np.abs(H)), np.max(np.abs(D))))
    return KinematicSample(P, C, state_rate(geom, ground, x, rates), res)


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
    (rad/s), DOP853 as :func:`wmr_models.wmr3.simulate_direct_kinematics`."""
    u = np.asarray(rates, dtype=float).reshape(3)

    def rhs(t: float, z: Vec) -> Vec:
        return state_rate(geom, ground, z, u)

    X, _ = _integrate(rhs, t0, np.asarray(x, dtype=float), h, rtol, atol, None,
                      "wmr3 kinematics step")
    return X
