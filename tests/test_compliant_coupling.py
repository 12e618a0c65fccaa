"""The linearised coupling's fast path (:mod:`wmr_models.compliant_coupling` on
:class:`wmr_models.wmr3_platform_fast.PlatformState`) against the readable numpy forms.

* PlatformState's mass matrix, generalised forces, net load, CoM and energy against
  PlatformKinematics + mass_and_forces / evaluate_platform / energy at random states
  (1e-12 relative: the same sums in another order);
* the scalar local models (contact, clipped traction, loads; evaluate_stage) against
  local_contact + interface_forces, on the tangent plane and on a bent ground, traction on
  its rising and falling branch (1e-12);
* interface_step against the ROS2 W-method written with those numpy forms
  (:func:`_reference_step`, the coupling's first implementation), 4 sub-steps of 2.5 ms
  (1e-11 in the state after a 0.01 s step that moves it by 1e-2).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmr_models.compliant_coupling import (
    GAMMA,
    WheelInterface,
    evaluate_stage,
    interface_forces,
    interface_start,
    interface_step,
    local_contact,
    net_load,
    normal_load,
    start_values,
    stiff_matrices,
    traction_coefficients,
    traction_slopes,
)
from wmr_models.surfaces import Plane
from wmr_models.wmr3_compliant import CompliantModel, compliant_equilibrium
from wmr_models.wmr3_platform import (
    N_Q,
    PlatformKinematics,
    energy,
    evaluate_platform,
    mass_and_forces,
)
from wmr_models.wmr3_platform_fast import PlatformState

MODEL = CompliantModel()
GEOM, INERTIA = MODEL.geom, MODEL.inertia


def _rel(a, b) -> float:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(a)))))


@pytest.mark.parametrize("seed", range(5))
def test_platform_state_equals_platform_kinematics(seed):
    rng = np.random.default_rng(seed)
    for _ in range(10):
        X = rng.normal(size=2 * N_Q)
        tau, F, P = rng.normal(size=3), 30.0 * rng.normal(size=(3, 3)), rng.normal(size=(3, 3))
        k = PlatformKinematics(GEOM, INERTIA, X[:N_Q], X[N_Q:])
        st = PlatformState(GEOM, INERTIA, X)
        M0, f0 = mass_and_forces(GEOM, INERTIA, k, X, tau, F, P)
        M1, f1 = st.mass_and_forces(tau, F.tolist(), P.tolist())
        assert _rel(M0, M1) < 1e-12 and _rel(f0, f1) < 1e-12
        assert np.array_equal(M1, M1.T)
        for a, b in ((k.pos[1:4], st.C), (k.axle, st.a), (k.v[1:4], st.v), (k.w[1:4], st.w)):
            assert _rel(a, b) < 1e-12
        ev = evaluate_platform(GEOM, INERTIA, X, tau, F, P)
        f_r, n_r = st.net_load(ev.sdot)
        assert _rel(ev.f_r, f_r) < 1e-12 and _rel(ev.n_r, n_r) < 1e-12
        assert _rel(ev.com, st.com()) < 1e-12
        assert _rel(energy(GEOM, INERTIA, X), st.energy()) < 1e-12


def _state_and_wheels(bent: bool, falling: bool, seed: int = 0):
    """A state on the plane's springs with some motion and local models under the wheels:
    the wheels' plane contact points, the law's slopes, traction partials on the rising
    (or, ``falling``, the falling) branch; ``bent``: a curved ground (kappa ~ 1/m)."""
    rng = np.random.default_rng(seed)
    X = compliant_equilibrium(MODEL, Plane(), 0.0, 0.0, math.pi / 2).copy()
    X[N_Q:] = 0.05 * rng.normal(size=N_Q)
    X[N_Q + 6:N_Q + 9] += 3.0  # rolling
    k = PlatformKinematics(GEOM, INERTIA, X[:N_Q], X[N_Q:])
    r2 = GEOM.wheel.r2
    wheels = []
    for i in range(3):
        c = k.pos[1 + i]
        n = np.array([0.02 * i, -0.01, 1.0]) if bent else np.array([0.0, 0.0, 1.0])
        n /= np.linalg.norm(n)
        p0 = c - (r2 + GEOM.wheel.r1 - 1e-3) * n + 1e-3 * rng.normal(size=3) * [1, 1, 0]
        jac = 40.0 * rng.normal(size=(2, 3))
        jac[0, 0] = -abs(jac[0, 0]) if falling else abs(jac[0, 0])
        jac[1, 2] = abs(jac[1, 2]) if falling else -abs(jac[1, 2])
        B = np.array([[0.8, 0.3], [0.3, -0.5]]) if bent else np.zeros((2, 2))
        wheels.append(WheelInterface(p0, n, -MODEL.law.k_n, -MODEL.law.c_n, jac,
                                     np.array([0.3, -0.2]) * (1 + i), 1.0, B))
    return X, k, tuple(wheels)


@pytest.mark.parametrize("bent", [False, True])
@pytest.mark.parametrize("falling", [False, True])
def test_scalar_local_models_equal_the_numpy_forms(bent, falling):
    X, k, wheels = _state_and_wheels(bent, falling)
    tau = np.array([1.0, -2.0, 0.3])
    start = interface_start(GEOM, INERTIA, X, tau, wheels)
    F, P, N = interface_forces(GEOM, k, wheels)
    assert np.all(N > 0.0)  # all three on the ground
    assert _rel(F, start.F) < 1e-12 and _rel(P, start.P) < 1e-12 and _rel(N, start.N) < 1e-12
    # a moved state: the start's linearisation, the numpy forms with the same base
    base = start_values(GEOM, k, wheels)
    X1 = X + 1e-3 * np.random.default_rng(3).normal(size=2 * N_Q)
    k1 = PlatformKinematics(GEOM, INERTIA, X1[:N_Q], X1[N_Q:])
    F1, P1, N1 = interface_forces(GEOM, k1, wheels, base)
    F2, P2, N2, _, _ = evaluate_stage(GEOM, INERTIA, start, X1, tau)
    assert _rel(F1, F2) < 1e-12 and _rel(P1, P2) < 1e-12 and _rel(N1, N2) < 1e-12
    ev = evaluate_platform(GEOM, INERTIA, X, tau, F, P, k)
    assert _rel(ev.sdot, start.sdot) < 1e-10
    f_r, n_r = net_load(start)
    assert _rel(ev.f_r, f_r) < 1e-10 and _rel(ev.n_r, n_r) < 1e-10


def _reference_stiff(kin, wheels, base, dt):
    v0, N0 = base
    r = GEOM.wheel.r1 + GEOM.wheel.r2
    Cm, Km = np.zeros((N_Q, N_Q)), np.zeros((N_Q, N_Q))
    r1, r2 = GEOM.wheel.r1, GEOM.wheel.r2
    lcs = [local_contact(r1, r2, kin.pos[1 + i], kin.axle[i], kin.v[1 + i], kin.w[1 + i],
                         wheels[i]) for i in range(3)]  # fmt: skip
    for i, lc in enumerate(lcs):
        wi = wheels[i]
        if lc.gap + dt * min(lc.gap_rate, 0.0) >= 0.0:
            continue
        N = normal_load(wi, lc)
        n, t, lat = lc.n, lc.t, lc.l
        rho = lc.p - kin.pos[1 + i]
        Jc = kin.J[1 + i]
        Jm = Jc - np.array([[0.0, -rho[2], rho[1]], [rho[2], 0.0, -rho[0]],
                            [-rho[1], rho[0], 0.0]]) @ kin.W[1 + i]  # fmt: skip
        m = traction_coefficients(wi, lc, v0[i], N0[i], r)
        b = n + m[0] * t + m[1] * lat
        g = traction_slopes(wi, N0[i], v0[i], r)
        dvm = np.array([-t / r, np.zeros(3), lat])
        dvc = np.array([t / r, t, np.zeros(3)])
        tl = np.column_stack((t, lat))
        Gm = N * tl @ (g @ dvm) + wi.dN_dgap_rate * np.outer(b, n)
        Gc = N * tl @ (g @ dvc)
        Km += Jm.T @ (wi.dN_dgap * np.outer(b, n)) @ Jm
        Cm += Jm.T @ (Gm @ Jm + Gc @ Jc)
    return Cm, Km


def _reference_accel(X, tau, wheels, base):
    kin = PlatformKinematics(GEOM, INERTIA, X[:N_Q], X[N_Q:])
    F, P, _ = interface_forces(GEOM, kin, wheels, base)
    M, f = mass_and_forces(GEOM, INERTIA, kin, X, tau, F, P)
    return kin, M, np.linalg.solve(M, f)


def _reference_step(X, h, tau, wheels, n_sub):
    """The ROS2 W-method of the module doc in the numpy forms (the first implementation)."""
    kin = PlatformKinematics(GEOM, INERTIA, X[:N_Q], X[N_Q:])
    base = start_values(GEOM, kin, wheels)
    dt = h / n_sub
    gd = GAMMA * dt
    Cm, Km = _reference_stiff(kin, wheels, base, h)
    for k in range(n_sub):
        _, M, sdot = _reference_accel(X, tau, wheels, base)
        if k == 0:
            M0, Winv, gK = M, np.linalg.inv(M - gd * Cm - gd * gd * Km), gd * Km
        s = X[N_Q:]
        k1s = Winv @ (M0 @ sdot + gK @ s)
        k1q = s + gd * k1s
        X2 = X + dt * np.concatenate((k1q, k1s))
        _, _, sdot2 = _reference_accel(X2, tau, wheels, base)
        rq, rs = X2[N_Q:] - 2.0 * k1q, sdot2 - 2.0 * k1s
        k2s = Winv @ (M0 @ rs + gK @ rq)
        k2q = rq + gd * k2s
        X = X + dt * np.concatenate((1.5 * k1q + 0.5 * k2q, 1.5 * k1s + 0.5 * k2s))
    return X


@pytest.mark.parametrize("bent", [False, True])
@pytest.mark.parametrize("falling", [False, True])
def test_interface_step_equals_the_reference_w_method(bent, falling):
    X, _, wheels = _state_and_wheels(bent, falling, seed=1)
    tau = np.array([-0.5, -0.75, 0.1])
    ref = _reference_step(X, 0.01, tau, wheels, 4)
    out = interface_step(GEOM, INERTIA, X, 0.01, tau, wheels, 4)
    assert float(np.max(np.abs(ref - X))) > 1e-3  # it moved
    assert float(np.max(np.abs(out - ref))) < 1e-11
    start = interface_start(GEOM, INERTIA, X, tau, wheels)  # a shared start: the same step
    assert np.array_equal(interface_step(GEOM, INERTIA, X, 0.01, tau, wheels, 4, start), out)


@pytest.mark.parametrize("bent", [False, True])
@pytest.mark.parametrize("falling", [False, True])
def test_stiff_matrices_equal_the_numpy_forms(bent, falling):
    """The W matrix's contact and traction Jacobians in their rank-one / rank-two form
    against the products J_m^T dF/dv J of the numpy forms (1e-12 relative)."""
    X, k, wheels = _state_and_wheels(bent, falling, seed=1)
    C0, K0 = _reference_stiff(k, wheels, start_values(GEOM, k, wheels), 0.01)
    C1, K1 = stiff_matrices(GEOM, interface_start(GEOM, INERTIA, X, np.zeros(3), wheels), 0.01)
    assert np.max(np.abs(C0)) > 300.0 and np.max(np.abs(K0)) > 1e4  # the contact damping, k_n
    assert _rel(C0, C1) < 1e-12 and _rel(K0, K1) < 1e-12
