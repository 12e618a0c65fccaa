"""Scalar fast paths of the per-step library functions vs their vector (numpy) forms.

Issue 11: the FMUs call scalar ``math`` versions of the library functions.
Each is checked here against the numpy form it replaces. Tolerances:

* bit-identical (``==``) where the scalar path performs the same IEEE
  operations in the same order (slip, adhesion curves, traction, RK4 on an
  elementwise right-hand side);
* 1e-12 relative where the order of the sums differs (matrix products,
  the body-frame load-transfer solve, the force-angle measure): a few ulps of
  the largest term, far below any physical effect.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from wmr_models.errors import SingularGeometryError
from wmr_models.integrate import rk4_steps
from wmr_models.omni import (
    OmniGeometry,
    OmniRobot,
    PlaneGravity,
    PlatformInertia,
    body_to_world_acceleration,
    body_to_world_velocity,
    net_force_moment_planar,
    normal_loads,
    slip_dynamics,
)
from wmr_models.omni_scalar import ScalarLoadTransfer, ScalarSlipDynamics, rk4_scalar
from wmr_models.stability import force_angle_3, force_angle_measure
from wmr_models.traction import (
    Burckhardt,
    Dugoff,
    Pacejka,
    PeakedCurve,
    TractionModel,
    TransientTraction,
    slip_ratio,
    traction_partials,
)

RNG = np.random.default_rng(11)


def _samples(n=400, scale=3.0):
    x = RNG.normal(size=n) * scale
    x[:20] = [0.0, -0.0, 1.0, -1.0, 0.1, -0.1, 1e-9, 5.0, -5.0, 0.05, 0.0999, 0.1001, 2.0,
              -2.0, 10.0, 1e-3, -1e-3, 0.3, -0.3, 0.7]
    return [float(v) for v in x]


def test_slip_ratio_scalar_is_bit_identical():
    om, v = _samples(), _samples(scale=0.4)
    vec = slip_ratio(np.array(om), np.array(v), 0.1, 0.1)
    for k in range(len(om)):
        assert slip_ratio(om[k], v[k], 0.1, 0.1) == vec[k]
    assert math.isnan(slip_ratio(math.nan, 0.2, 0.1, 0.1))
    assert math.isnan(slip_ratio(1.0, math.nan, 0.1, 0.1))


@pytest.mark.parametrize("curve", [PeakedCurve(), PeakedCurve(0.3, 0.2, 0.5), Burckhardt(),
                                   Pacejka(), Dugoff(), Dugoff(decay=0.3)])
def test_curves_scalar_path_is_bit_identical(curve):
    lam = np.clip(np.array(_samples(scale=0.5)), -1.2, 1.2)
    mu, dmu = curve.mu(lam), curve.dmu(lam)
    for k, x in enumerate(lam.tolist()):
        assert curve.mu(x) == mu[k]
        if not isinstance(curve, Dugoff):  # Dugoff's dmu is a finite difference of mu
            assert curve.dmu(x) == dmu[k]


def test_traction_evaluate_scalar_is_bit_identical():
    m = TractionModel(PeakedCurve(), r=0.1, v_eps=0.1)
    om, v = _samples(), _samples(scale=0.4)
    N = [float(x) for x in RNG.uniform(-50.0, 300.0, size=len(om))]
    F, lam, mu = m.evaluate(np.array(om), np.array(v), np.array(N))
    for k in range(len(om)):
        assert m.evaluate(om[k], v[k], N[k]) == (F[k], lam[k], mu[k])


def test_traction_partials_match_finite_differences():
    """Central differences (step 1e-7) away from the kinks; 1e-5 relative + 1e-3 N s/m."""
    m = TractionModel(PeakedCurve(), r=0.1, v_eps=0.1)
    checked = 0
    for om, v in zip(_samples(), _samples(scale=0.4), strict=True):
        N, e = 163.0, 1e-7
        dw, dv = traction_partials(m, om, v, N)
        fw = (m.evaluate(om + e, v, N)[0] - m.evaluate(om - e, v, N)[0]) / (2 * e)
        fv = (m.evaluate(om, v + e, N)[0] - m.evaluate(om, v - e, N)[0]) / (2 * e)
        s = om * 0.1
        den = max(abs(s), abs(v), 0.1)
        kinks = [abs(abs(s) - abs(v)), abs(abs(s) - 0.1), abs(abs(v) - 0.1),
                 abs(abs((s - v) / den) - 1.0), abs(abs((s - v) / den) - 0.1)]
        if min(kinks) < 1e-5:
            continue
        checked += 1
        assert dw == pytest.approx(fw, rel=1e-5, abs=1e-3)
        assert dv == pytest.approx(fv, rel=1e-5, abs=1e-3)
    assert checked > 300
    assert traction_partials(m, 1.0, 0.1, -5.0) == (0.0, 0.0)  # lifted off: no force


def _robot():
    return OmniRobot(geometry=OmniGeometry(r=0.12, L=(0.5, 0.45, 0.55), a=(0.1, 2.2, 4.1)),
                     inertia=PlatformInertia(M_p=40.0, I_p=4.0, I_w=(1.5, 2.0, 2.5)))


def test_scalar_slip_dynamics_matches_vector_form():
    robot = _robot()
    dyn = ScalarSlipDynamics(robot)
    for _ in range(200):
        psi = float(RNG.uniform(-4, 4))
        nu, tau, F = (tuple(float(v) for v in RNG.normal(size=3) * s) for s in (1, 10, 100))
        g, Fd = tuple(RNG.normal(size=2).tolist()), tuple((RNG.normal(size=2) * 5).tolist())
        Mz = float(RNG.normal())
        nd, th = slip_dynamics(robot, psi, nu, tau, F, g, Fd, Mz)
        nd_s, th_s = dyn.rhs(psi, nu, tau, F, g, Fd, Mz)
        np.testing.assert_allclose(nd_s, nd, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(th_s, th, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(dyn.world_velocity(psi, nu), body_to_world_velocity(psi, nu),
                                   rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(dyn.world_acceleration(psi, nu, nd),
                                   body_to_world_acceleration(psi, nu, nd), rtol=1e-12,
                                   atol=1e-13)
        geo = robot.geometry
        np.testing.assert_allclose(dyn.rolling_speeds(nu), geo.rolling_speeds(nu), rtol=1e-12,
                                   atol=1e-14)
        np.testing.assert_allclose(dyn.sliding_speeds(nu), geo.sliding_speeds(nu), rtol=1e-12,
                                   atol=1e-14)
        acc = (1.0, -2.0, 0.5)
        f, n = dyn.net_force_moment(acc, g, 9.81, Fd, Mz)
        f_v, n_v = net_force_moment_planar(40.0, 4.0, (g[0], g[1], -9.81), acc[:2], acc[2], Fd,
                                           Mz)
        assert f == tuple(f_v) and n == tuple(n_v)


def test_scalar_load_transfer_matches_vector_form():
    geo = _robot().geometry
    grav = PlaneGravity(slope=0.2, slope_dir=0.7)
    lt = ScalarLoadTransfer(geo, 50.0, 0.3, grav)
    for _ in range(200):
        x, y, psi, ax, ay = (float(v) for v in RNG.normal(size=5) * (1, 1, 3, 2, 2))
        c = geo.contact_points_world(x, y, psi)
        np.testing.assert_allclose(lt.contacts(x, y, psi), c, rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(lt.loads(psi, ax, ay),
                                   normal_loads(c - np.array([x, y]), 50.0, 0.3, (ax, ay), grav),
                                   rtol=1e-12, atol=1e-10)
    with pytest.raises(SingularGeometryError):
        ScalarLoadTransfer(OmniGeometry(L=(0.5, 0.5, 0.5), a=(0.0, 0.0, math.pi)), 50.0, 0.2,
                           grav)


def test_rk4_scalar_equals_rk4_steps():
    """Elementwise right-hand side (same arithmetic either way): bit-identical."""
    k = [1.0, -0.5, 3.0]

    def vec(_t, x):
        return np.array([k[i] * x[i] * x[i] - x[(i + 1) % 3] for i in range(3)])

    def sca(x):
        return [k[i] * x[i] * x[i] - x[(i + 1) % 3] for i in range(3)]

    x0 = [0.1, -0.2, 0.3]
    assert rk4_scalar(sca, x0, 0.01, 7) == rk4_steps(vec, 0.0, np.array(x0), 0.01, 7).tolist()


def test_force_angle_3_matches_vector_form():
    for k in range(500):
        c = RNG.normal(size=(3, 3))
        c[:, 2] *= 0.1
        com = c.mean(0) + np.array([0.0, 0.0, 0.4]) + RNG.normal(size=3) * 0.1
        f = RNG.normal(size=3) * 100.0 + np.array([0.0, 0.0, -400.0])
        n = RNG.normal(size=3) * 10.0
        w = bool(k % 2)
        r = force_angle_measure(c, com, f, n, weighted=w)
        th, xi, crit, tip = force_angle_3(c.tolist(), com.tolist(), f.tolist(), n.tolist(), w)
        np.testing.assert_allclose(th, r.theta, rtol=0, atol=1e-12)
        assert xi == pytest.approx(r.xi, rel=1e-12, abs=1e-10)
        assert (crit, tip) == (r.critical_axis, r.tipover)
    # at rest on level ground: theta_i = atan(d_i / h) (module docstring closed form)
    tri = [(0.5, 0.0, 0.0), (-0.25, 0.4330127018922193, 0.0), (-0.25, -0.4330127018922193, 0.0)]
    th, xi, _, tip = force_angle_3(tri, (0.0, 0.0, 0.2), (0.0, 0.0, -490.5))
    np.testing.assert_allclose(th, [math.atan(0.25 / 0.2)] * 3, rtol=1e-12)
    assert xi == pytest.approx(math.atan(0.25 / 0.2) * 490.5, rel=1e-12) and not tip
    with pytest.raises(SingularGeometryError, match="collinear"):
        force_angle_3([(0, 0, 0), (1, 0, 0), (0.5, 0, 0)], (0, 0, 0.2), (0, 0, -1))


def test_transient_slip_relaxes_to_the_algebraic_slip():
    """advance() is the exact solution (vs solve_ivp of slip_rate, rtol 1e-10);
    steady state = the unclipped lecture slip; tiny sigma reproduces the algebraic force."""
    m = TractionModel(PeakedCurve(), r=0.1, v_eps=0.1)
    tt = TransientTraction(m, 0.05)
    for om, v in ((5.0, 0.4), (-3.0, 0.2), (0.2, -0.01), (0.0, 0.0)):
        k1 = tt.advance(0.02, om, v, 0.03)
        sol = solve_ivp(lambda _t, k, om=om, v=v: [tt.slip_rate(k[0], om, v)], (0, 0.03), [0.02],
                        rtol=1e-12, atol=1e-14)
        assert k1 == pytest.approx(sol.y[0, -1], rel=1e-10, abs=1e-12)
        s = om * 0.1
        steady = (s - v) / max(abs(s), abs(v), 0.1)
        assert tt.advance(0.3, om, v, 100.0) == pytest.approx(steady, abs=1e-12)
        fast = TransientTraction(m, 1e-9)
        assert fast.evaluate(fast.advance(0.0, om, v, 1e-3), 150.0)[0] == pytest.approx(
            m.evaluate(om, v, 150.0)[0], abs=1e-9)


def test_linearised_state_rate_matches_unfused_form():
    robot = _robot()
    dyn = ScalarSlipDynamics(robot)
    for _ in range(50):
        X0 = RNG.normal(size=9).tolist()
        X = (np.array(X0) + RNG.normal(size=9) * 0.1).tolist()
        tau, F0, jw, jv = (tuple((RNG.normal(size=3) * s).tolist()) for s in (10, 100, 2e3, 2e4))
        g, Fd, Mz = (0.3, -0.2), (1.0, 2.0), 0.5
        fused = dyn.linearised_state_rate(X0, tau, F0, jw, jv, g, Fd, Mz)(X)
        F = dyn.linearised_forces(X0, F0, jw, jv)(X)
        np.testing.assert_allclose(fused, dyn.state_rate(X, tau, F, g, Fd, Mz), rtol=1e-10,
                                   atol=1e-9)


def test_rk4_linearised_equals_rk4_scalar_of_the_fused_rate():
    """Same stages and weights, unrolled: equal to rounding (1e-13 relative)."""
    dyn = ScalarSlipDynamics(_robot())
    X0 = RNG.normal(size=9).tolist()
    args = ((1.0, -2.0, 3.0), (50.0, -20.0, 10.0), (300.0, 200.0, 100.0),
            (-3000.0, -2000.0, -1000.0), (0.1, -0.2), (1.0, 2.0), 0.5)
    ref = rk4_scalar(dyn.linearised_state_rate(X0, *args), X0, 0.01, 16)
    np.testing.assert_allclose(dyn.rk4_linearised(X0, 0.01, 16, *args), ref, rtol=1e-13,
                               atol=1e-13)


def test_scalar_computed_torque_matches_vector_form():
    from wmr_models import controllers as ctl

    robot = _robot()
    for tau_max in (1e6, 10.0):
        gains = ctl.Gains(Kp=15.0, Kv=7.7, Ki=0.1, tau_max=tau_max)
        law = ctl.ScalarComputedTorque(robot, gains)
        for _ in range(200):
            a = [tuple(float(v) for v in RNG.normal(size=3) * s) for s in (2, 1, 1, 2, 1)]
            ref = ctl.computed_torque(robot, gains, *a)
            np.testing.assert_allclose(law(*a), ref, rtol=1e-11, atol=1e-10)


def test_stable_substeps_bound_covers_the_fastest_rate():
    """The bound is >= the spectral radius of the linearised (nu, omega) dynamics
    (eigenvalues computed with numpy) for damper-like traction Jacobians."""
    robot = OmniRobot()
    dyn = ScalarSlipDynamics(robot)
    R, r, M, Iw = robot.geometry.R, robot.geometry.r, np.diag([50.0, 50.0, 5.0]), 2.0
    for _ in range(100):
        c = RNG.uniform(0.0, 3e4, size=3)  # damper coefficient on r omega - v [N s/m]
        jv, jw = -c, c * r * RNG.uniform(0.5, 1.0, size=3)
        A = np.zeros((6, 6))
        rR = r * R
        A[:3, :3] = np.linalg.solve(M, rR.T @ (jv[:, None] * rR))
        A[:3, 3:] = np.linalg.solve(M, rR.T * jw)
        A[3:, :3] = -(r / Iw) * jv[:, None] * rR
        A[3:, 3:] = -(r / Iw) * np.diag(jw)
        rate = np.max(np.abs(np.linalg.eigvals(A)))
        n = dyn.stable_substeps(0.01, tuple(jw), tuple(jv), 1, limit=1.0)
        assert n >= 0.01 * rate - 1e-9
    assert dyn.stable_substeps(0.01, (0.0,) * 3, (0.0,) * 3, 4) == 4
