"""Where the omni robot's planar model stops being valid: the traction/load-transfer
loop's margin, wheel lift-off, and the monolithic run's stop at either event.

Every expected value is a closed form that does not go through the code's matrices:
for three omni wheels at distance L, 120 degrees apart, with CoM height h, the
load change of wheel i under a CoM acceleration a is ``-2 h M (p_i . a) / (3 L^2)``
and the traction of wheel j accelerates the CoM by ``F_j e_j / M`` (e_j its rolling
direction), so the loop matrix is ``K_ij = -(2h/3L^2) mu_i (p_i . e_j)`` with
``p_i . e_j = L sin(a_i - a_j)``, and ``det(I - K) = 1 + (h/L)^2/3 (mu1 mu2 + mu1 mu3 +
mu2 mu3)`` (the 3x3 antisymmetric part has zero determinant and trace).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from wmr_models.errors import ParameterError
from wmr_models.omni import OmniRobot, PlaneGravity
from wmr_models.omni_sim import OmniScenario, simulate, solve_traction_loop
from wmr_models.traction import PeakedCurve, TractionModel
from wmr_models.trajectory import Shape, Trajectory

G = 9.81
L = 0.5
angles = st.floats(0.0, 2 * math.pi)
vel = st.floats(-3.0, 3.0)


def closed_form_margin(mu, h: float) -> float:
    m1, m2, m3 = mu
    return 1.0 + (h / L) ** 2 / 3.0 * (m1 * m2 + m1 * m3 + m2 * m3)


@given(psi=angles, nu=st.tuples(vel, vel, vel), om=st.tuples(*[st.floats(-40, 40)] * 3),
       h=st.floats(0.0, 3.0))
def test_loop_margin_is_the_closed_form(psi, nu, om, h) -> None:
    """det(I - K) of the solve (every wheel on the ground) equals the closed form for any
    pose and slips; 1e-9 covers rounding of a 3x3 determinant with entries up to (h/L) mu = 6."""
    robot = OmniRobot(h_com=h)
    tm = TractionModel(PeakedCurve(), r=0.1)
    F, N, lam, mu, *_, margin = solve_traction_loop(
        robot, tm, PlaneGravity(), psi, np.array(nu), np.array(om), np.zeros(3))
    assert margin == pytest.approx(closed_form_margin(mu, h), rel=0, abs=1e-9)


@given(mu=st.tuples(*[st.floats(-0.8, 0.8)] * 3))
def test_loop_margin_stays_positive_below_the_critical_height(mu) -> None:
    """min over |mu_i| <= mu_peak of (mu1 mu2 + mu1 mu3 + mu2 mu3) is -mu_peak^2, so the loop
    can lose stability only for h > sqrt(3) L / mu_peak (1.083 m at mu_peak 0.8)."""
    h_crit = math.sqrt(3.0) * L / 0.8
    assert closed_form_margin(mu, 0.999 * h_crit) > 0.0
    assert closed_form_margin((0.8, -0.8, 0.0), 1.001 * h_crit) < 0.0


def _circle_run(**kw) -> OmniScenario:
    robot = OmniRobot(h_com=kw.pop("h_com"))
    from wmr_models import controllers as ctl

    return OmniScenario(
        robot=robot, traction=TractionModel(PeakedCurve(mu_peak=0.8), r=0.1),
        trajectory=Trajectory(shape=Shape.CIRCLE, speed=kw.pop("speed"), radius=2.0),
        controller="computed_torque", gains=ctl.Gains(tau_max=100.0), **kw,
    )


def test_wheel_liftoff_is_where_the_closed_form_load_reaches_zero() -> None:
    """A velocity step of 2.5 m/s with CoM height 1 m (loop always stable: h < 1.083 m):
    the start-up acceleration unloads a wheel. The lifted wheel's quasi-static load
    ``M g/3 - 2 h M (p_i . a)/(3 L^2)`` is zero there: ``p_i . a = g L^2 / (2 h)``."""
    sc = _circle_run(h_com=1.0, speed=2.5, t_end=1.0)
    res = simulate(sc)
    assert res.event == "wheel_liftoff" and res.liftoff_time == res.event_time
    assert res.t[-1] == res.event_time and "lift-off" in res.message
    assert np.all(res.loop_margin > 0.5)
    i = int(np.argmin(res.N[-1]))
    p_i = res.contacts[-1, i, :2] - res.pose[-1, :2]
    # the event is located to solve_ivp's root tolerance: 1e-6 relative in the acceleration
    assert p_i @ res.acc[-1, :2] == pytest.approx(G * L**2 / (2 * 1.0), rel=1e-6)


def test_no_stop_when_validity_events_are_off() -> None:
    sc = _circle_run(h_com=1.0, speed=2.5, t_end=0.05, stop_on_liftoff=False)
    res = simulate(sc)
    assert res.event is None and res.liftoff_time is None and res.t[-1] == pytest.approx(0.05)
    assert res.N.min() < 0.0  # it ran on past the lift-off (loads no longer physical)


def test_loop_margin_min_is_validated() -> None:
    with pytest.raises(ParameterError, match="loop_margin_min"):
        OmniScenario(loop_margin_min=0.0)
