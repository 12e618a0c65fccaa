"""What the three-wheeled robot's no-slip model outputs at one instant.

:func:`sample_outputs` gives every output at one (t, X) (:class:`Sample`):
the state part (:func:`state_outputs`: contacts, CoM, residuals, slip) and
the load part (:func:`load_outputs`: net load at the CoM, contact forces,
normal loads, traction ratios). The monolithic run
(:func:`wmr_models.wmr3.dynamics_run.simulate_dynamics`) and the FMU sample
the same functions; :func:`kinematic_outputs` is the direct kinematics' share.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from wmr_models.surfaces import Surface
from wmr_models.wmr3.constraints import (
    distance_from,
    distance_residuals,
    holonomic_from,
    holonomic_residuals,
    max_position_residual,
    slip_velocities,
    state_rate,
    state_rate_from,
)
from wmr_models.wmr3.dynamics import (
    DisturbanceFn,
    Evaluation,
    Motion,
    TorqueFn,
    WMR3Inertia,
    body_masses,
    contact_loads,
    evaluate,
    motion,
)
from wmr_models.wmr3.geometry import (
    IX,
    N_STATE,
    Vec,
    WMR3Geometry,
    chain_wheel_pose,
    check_state,
    contact_points,
    wheel_contact_geometry,
)

__all__ = [
    "KinematicSample",
    "LoadSample",
    "Sample",
    "StateSample",
    "combine",
    "kinematic_outputs",
    "load_outputs",
    "SLIP_LIMIT",
    "VALID_MU",
    "no_slip_valid",
    "sample_outputs",
    "state_outputs",
]


#: the no-slip model's validity test: friction coefficient [1] and largest slip speed [m/s]
VALID_MU = 1.0
SLIP_LIMIT = 1e-3


def no_slip_valid(normal_load: ArrayLike, traction_ratio: ArrayLike, slip: ArrayLike,
                  mu: float = VALID_MU, slip_limit: float = SLIP_LIMIT) -> np.ndarray:
    """Per sample: is the no-slip model valid (every normal load > 0, traction ratios
    <= mu, slip speeds <= slip_limit (m/s))? Loads and ratios (N, 3) or (3,), slip
    (N, 3, 3) or (3, 3); returns (N,) booleans."""
    nl = np.atleast_2d(np.asarray(normal_load, dtype=float))
    tr = np.atleast_2d(np.asarray(traction_ratio, dtype=float))
    speed = np.linalg.norm(np.asarray(slip, dtype=float).reshape(len(nl), 3, 3), axis=2)
    return np.all(nl > 0, axis=1) & np.all(tr <= mu, axis=1) & (np.max(speed, axis=1) <= slip_limit)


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
        return max_position_residual(self.holonomic, self.distance)

    def valid(self, mu: float = VALID_MU, slip_limit: float = SLIP_LIMIT) -> bool:
        """No-slip model valid here: every normal load > 0, traction ratios <= mu and
        slip speeds <= slip_limit (m/s) (the test of :meth:`DynamicsRun.invalid_from`)."""
        # no_slip_valid of this one sample in floats (the same comparisons; a NaN fails)
        return (all(n > 0 for n in self.normal_load.tolist())
                and all(r <= mu for r in self.traction_ratio.tolist())
                and all(math.sqrt(a * a + b * b + c * c) <= slip_limit
                        for a, b, c in np.asarray(self.slip, dtype=float).reshape(3, 3).tolist()))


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
        return max_position_residual(self.holonomic, self.distance)


def state_outputs(geom: WMR3Geometry, ground: Surface, inertia: WMR3Inertia,
                  X: ArrayLike, motion_at_X: Motion | None = None) -> StateSample:
    """Contacts, centres, CoM, residuals, slip and x' at X (no torques needed).
    ``motion_at_X``: :func:`~wmr_models.wmr3.dynamics.motion` at X, reused (then x' is
    the dynamics' own), else x' from the kinematics (:func:`state_rate`)."""
    X = np.asarray(X, dtype=float)
    x, u = check_state(X[:N_STATE]), X[N_STATE:]
    if motion_at_X is not None and np.array_equal(motion_at_X.X, X):
        cgs = [c for c, _ in motion_at_X.cps]
        ch, xdot = motion_at_X.kin.ch, motion_at_X.xdot
    else:
        cgs = [wheel_contact_geometry(geom, ground, x[IX.q(i)]) for i in range(3)]
        ch = chain_wheel_pose(geom, x)
        xdot = state_rate_from(geom, ground, x, u, ch, cgs)
    P, C = np.array([c.P for c in cgs]), np.array([c.C for c in cgs])
    masses = body_masses(geom, inertia)
    pos = np.array([x[0:3]] + [g.C_chain for g in ch] + [ch[2].C_chain])
    com = (masses @ pos) / masses.sum()
    H = holonomic_from(ch, cgs)
    D = distance_from(geom, cgs)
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
    motion_at_X: Motion | None = None,
) -> LoadSample:
    """Net load at the CoM, contact forces, normal loads and traction ratios at (t, X)
    (``motion_at_X``: as :func:`state_outputs`)."""
    X = np.asarray(X, dtype=float)
    ev = evaluate(geom, ground, inertia, t, X, torques, disturbance, motion_at_X=motion_at_X)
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
    mo = motion(geom, ground, inertia, X)
    return combine(state_outputs(geom, ground, inertia, X, mo),
                   load_outputs(geom, ground, inertia, t, X, torques, disturbance, mo))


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
    res = max_position_residual(holonomic_residuals(geom, ground, x),
                                distance_residuals(geom, ground, x))
    return KinematicSample(P, C, state_rate(geom, ground, x, rates), res)
