"""WMR3Platform bodies without contact constraints (wmr_models.wmr3_platform).

Two independent checks:
* the no-slip model's motion (wmr_models.wmr3.dynamics, a different
  formulation: Kane projection on 3 DOF, finite-difference bias terms) with its
  contact forces applied at its contact points must satisfy these 12 free-body
  equations: same body-rate accelerations (1e-6 relative: wmr3.dynamics' bias
  terms are central differences with h = 1e-5, error ~1e-10, and the contact
  forces come from a least-squares solve; the observed agreement is 1e-8) and
  the same net load f_r, n_r at the CoM;
* energy: integrated with arbitrary torques and contact forces, E(t) equals
  E(0) + the integrated actuator and contact power - the joint dampers'
  dissipation (rtol 1e-10 integration; 1e-6 J on a 5 J scale).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from wmr_models.surfaces import Plane
from wmr_models.terrain import SinusoidTerrain
from wmr_models.wmr3 import (
    WMR3Geometry,
    WMR3Inertia,
    body_rates,
    consistent_state,
    contact_points,
    dynamics_rhs,
)
from wmr_models.wmr3_platform import (
    energy,
    evaluate_platform,
    platform_accelerations,
    power_balance,
    wheel_kinematics,
)

GEOM = WMR3Geometry()
INERTIA = WMR3Inertia()


def _noslip_contact_forces(ground, X27, tau):
    """Contact forces of the no-slip model from its public DynamicsRun at one instant."""
    from wmr_models.wmr3 import simulate_dynamics

    run = simulate_dynamics(GEOM, ground, INERTIA, X27[:27], tau, 1e-6, u0=X27[27:], n_out=2)
    return run.contact_force[0], run.contacts[0], run.f_r[0], run.n_r[0]


def test_noslip_motion_satisfies_the_free_body_equations():
    ground = SinusoidTerrain(amplitude=0.05, kx=0.8, ky=0.6)
    x = consistent_state(GEOM, ground, 0.2, 0.1, math.pi / 2 + 0.2, (0, 0, 0, 0.05, -0.03, 0.1))
    u = np.array([-1.5, -1.2, 0.3])
    tau = (-0.5, -0.75, -0.1)
    X27 = np.concatenate((x, u))
    rhs = dynamics_rhs(GEOM, ground, INERTIA, lambda t, X: tau)
    Xd = rhs(0.0, X27)
    s = body_rates(GEOM, ground, x, u)
    h = 1e-5

    def s_at(Xk):
        return body_rates(GEOM, ground, Xk[:27], Xk[27:])

    sdot_ref = (s_at(X27 + h * Xd) - s_at(X27 - h * Xd)) / (2 * h)
    F, P, f_r, n_r = _noslip_contact_forces(ground, X27, tau)
    ev = evaluate_platform(GEOM, INERTIA, np.concatenate((x[:12], s)), tau, F, P)
    scale = float(np.max(np.abs(sdot_ref)))
    assert float(np.max(np.abs(ev.sdot - sdot_ref))) < 1e-6 * scale
    assert np.allclose(ev.f_r, f_r, atol=1e-6 * np.linalg.norm(f_r))
    assert np.allclose(ev.n_r, n_r, atol=1e-6 * max(np.linalg.norm(n_r), 1.0))
    # the wheel kinematics agree with the no-slip contact points: the material point
    # of each wheel at its contact has zero velocity (no slip)
    wk = wheel_kinematics(GEOM, INERTIA, np.concatenate((x[:12], s)))
    Pc, C = contact_points(GEOM, ground, x)
    assert np.allclose(wk.centre, C, atol=1e-9)
    for i in range(3):
        vm = wk.v_c[i] + np.cross(wk.w[i], Pc[i] - wk.centre[i])
        assert np.linalg.norm(vm) < 1e-9


def test_energy_balance_with_forces_and_torques():
    x = consistent_state(GEOM, Plane(), 0.0, 0.0, math.pi / 2)
    s0 = np.zeros(12)
    s0[[0, 1, 2, 5, 6, 9, 10, 11]] = (0.1, 0.4, 0.2, 0.3, -2.0, 0.5, -0.4, 0.2)
    X0 = np.concatenate((x[:12], s0, [0.0]))

    def loads(t, X):
        wk = wheel_kinematics(GEOM, INERTIA, X[:24])
        P = wk.centre + np.array([[0.0, 0.05, -0.3], [0.1, 0.0, -0.29], [0.0, -0.02, -0.3]])
        F = np.array([[3.0 * math.sin(t), 1.0, 40.0], [0.0, -2.0, 45.0], [1.0, 0.5, 30.0]])
        return (0.3 * math.cos(3 * t), -0.2, 0.05), F, P

    def rhs(t, X):
        tau, F, P = loads(t, X)
        act, con, diss = power_balance(GEOM, INERTIA, X[:24], tau, F, P)
        return np.concatenate((platform_accelerations(GEOM, INERTIA, X[:24], tau, F, P),
                               [act + con - diss]))

    sol = solve_ivp(rhs, (0, 1.0), X0, method="DOP853", rtol=1e-11, atol=1e-12)
    assert sol.status == 0
    E0 = energy(GEOM, INERTIA, X0[:24]).sum()
    E1 = energy(GEOM, INERTIA, sol.y[:24, -1]).sum()
    work = sol.y[24, -1]
    assert abs(work) > 1.0  # the check is not trivial
    assert abs(E1 - E0 - work) < 1e-6
