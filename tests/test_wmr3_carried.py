"""The wmr3 no-slip step with the DOP853 run carried across communication steps.

Reference: :func:`wmr_models.wmr3.stepping.advance`, which restarts the solver
at every step (an independent path through the same equations). Both are
error-controlled at rtol 1e-9 / atol 1e-11, so over 1 s on the plane they
agree to far better than 1e-7 m (measured 2.5e-10 over 2 s); the bound is
1e-7 (the scenario tests' bound is 1e-4 m). A torque step is not a continuation
of the profile: the carried run must restart there (else it would integrate
the old torque past the jump: measured, a run that never restarts ends with
states 0.9 (m, rad, rad/s) away).
"""

from __future__ import annotations

import math

import numpy as np

from wmr_models.terrain import load_terrain
from wmr_models.wmr3.dynamics import WMR3Inertia
from wmr_models.wmr3.geometry import WMR3Geometry
from wmr_models.wmr3.stepping import CarriedAdvance, advance, initial_state

H, N = 0.05, 20
A, B = np.array([-0.5, -0.75, 0.0]), np.array([0.0, 0.0, -0.004])


def _setup():
    g, inertia = WMR3Geometry(), WMR3Inertia()
    ground = load_terrain("plane", {})
    return g, ground, inertia, initial_state(g, ground, 0.0, 0.0, math.pi / 2)


def _restarted(g, ground, inertia, X, torque):
    out, h_next = [], None
    for n in range(N):
        tau, rate = torque(n * H)
        X, h_next = advance(g, ground, inertia, n * H, X, H, tau, rate, first_step=h_next)
        out.append(X)
    return np.array(out)


def _carried(c, X, torque):
    out = []
    for n in range(N):
        tau, rate = torque(n * H)
        X = c(n * H, X, H, tau, rate)
        out.append(X)
    return np.array(out)


def test_carried_run_matches_restarted_steps_and_restarts_at_a_torque_step():
    g, ground, inertia, X0 = _setup()

    def profile(t):
        return A + B * t, B

    def jump(t):  # the rear torques change sign at t = 0.5 s (zero-order hold)
        return (A if t < 0.5 - 1e-9 else -A), np.zeros(3)

    for torque in (profile, jump):
        ref = _restarted(g, ground, inertia, X0, torque)
        got = _carried(CarriedAdvance(g, ground, inertia), X0, torque)
        assert np.max(np.abs(got - ref)) < 1e-7, torque.__name__


def test_reset_reproduces_a_step_bit_for_bit():
    """After reset (what a get/set FMU state does) the same step gives the same bits."""
    g, ground, inertia, X0 = _setup()
    c = CarriedAdvance(g, ground, inertia)
    X = X0
    for n in range(3):
        X = c(n * H, X, H, A + B * n * H, B)
    c.reset()
    first = c(3 * H, X, H, A + B * 3 * H, B)
    c.reset()
    again = c(3 * H, X, H, A + B * 3 * H, B)
    np.testing.assert_array_equal(first, again)


def test_a_failure_past_the_step_end_retries_the_step_bounded():
    """The carried run's internal steps end beyond the communication point; where the
    right-hand side refuses a stage there (as past the two hills' tip-over, off the
    terrain) the step is taken again by a solver bounded by its end. Reference: the
    closed form exp(-t) of x' = -x, to the tolerance's order (rtol 1e-6)."""
    from wmr_models.integrate import CarriedDOP853

    refused = []

    def rhs(t, x):
        if t > 0.3 + 1e-12:
            refused.append(t)
            raise ValueError(f"t = {t} is past the end of the data")
        return -x

    run = CarriedDOP853()
    x = np.array([1.0])
    for n in range(3):
        x = run.advance(True, lambda: rhs, 0.1 * n, x, 0.1, 1e-6, 1e-9, "test step")
    assert refused, "the carried run never stepped past t = 0.3: the test tests nothing"
    assert abs(float(x[0]) - math.exp(-0.3)) < 1e-6


def test_carried_rk45_at_the_scenarios_tolerance_matches_tight_dop853():
    """step_method 1 of the FMU (the wmr3 scenarios' setting): a carried RK45 run at
    rtol 1e-6 / atol 1e-8 against the restarted DOP853 at 1e-9 / 1e-11 over 1 s on the
    plane. Bound 1e-5 (m, rad, rad/s), a tenth of the scenario tests' 1e-4 m: the
    looser run's error is of the order of its tolerance (measured ~1e-7)."""
    g, ground, inertia, X0 = _setup()

    def profile(t):
        return A + B * t, B

    ref = _restarted(g, ground, inertia, X0, profile)
    c = CarriedAdvance(g, ground, inertia)
    got, X = [], X0
    for n in range(N):
        tau, rate = profile(n * H)
        X = c(n * H, X, H, tau, rate, None, 1e-6, 1e-8, "RK45")
        got.append(X)
    err = float(np.max(np.abs(np.array(got) - ref)))
    assert 0.0 < err < 1e-5, err  # > 0: it is another solver, not the reference again
