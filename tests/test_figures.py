"""Tests for the lecture's result figures (issue 16): the inverse kinematics' twist
tracking (round trip), the omni mu sweep's shape and the incline case's trend.

The references are independent of the code under test: the requested twist
(an input), the direct kinematics (a separate solve of the no-slip system),
closed forms. Tolerances are stated where they are used.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmr_apps.cases.wmr3_cases import lecture_like_terrain
from wmr_models.errors import SimulationError
from wmr_models.wmr3 import (
    ACTUATED,
    PLANAR,
    WMR3Geometry,
    consistent_inverse_state,
    inverse_state_rate,
    simulate_direct_kinematics,
    simulate_inverse_kinematics,
    state_rate,
)

G = WMR3Geometry()


def _w(t: float) -> tuple[float, float, float]:
    return (0.03, 0.15, -0.005 * t)  # the lecture's inverse-kinematics inputs


@pytest.fixture(scope="module")
def terrain():
    return lecture_like_terrain(3)


@pytest.fixture(scope="module")
def x0(terrain) -> np.ndarray:
    return consistent_inverse_state(G, terrain, 3.0, 0.75, math.atan2(0.15, 0.03), _w, k_stab=5.0)


def test_consistent_inverse_start_has_zero_twist_error(terrain, x0):
    """Given the input function, the start makes the twist error itself zero (not
    only the part the steering angle cannot produce). 1e-10 m/s: the
    finite-difference noise of the law's de0/dt is about 1e-12."""
    ir = inverse_state_rate(G, terrain, 0.0, x0, _w, 5.0)
    assert np.max(np.abs(ir.tracking_error)) < 1e-10
    # the same rates through the direct map (an independent solve): same motion
    xd = state_rate(G, terrain, x0, ir.xdot[list(ACTUATED)])
    np.testing.assert_allclose(xd, ir.xdot, atol=1e-12)
    np.testing.assert_allclose(xd[list(PLANAR)], _w(0.0), atol=1e-10)


def test_inverse_round_trip_rates_within_1e6(terrain, x0):
    """Issue 16: the actuator rates of the inverse kinematics, fed to the direct
    kinematics, give back the requested twist to <= 1e-6 (m/s, rad/s).

    2 s of the 8 s case (the full case, measured 4.4e-7, runs in the slow
    test). Without the feed-forward the law's steering rate at the same states
    leaves a twist error above 1e-6 (1.8e-6 measured; along its own motion
    2.1e-5 in the case), which the test also checks, so it would notice the
    feed-forward doing nothing."""
    inv = simulate_inverse_kinematics(G, terrain, x0, _w, 2.0, n_out=11, k_stab=5.0)
    req = np.array([_w(t) for t in inv.t])
    direct = simulate_direct_kinematics(G, terrain, x0, inv.actuator_rates, 2.0, n_out=11)
    assert np.max(np.abs(direct.xdot[:, list(PLANAR)] - req)) <= 1e-6
    assert direct.max_holonomic_residual < 1e-8 and direct.max_slip_speed < 1e-9
    plain = [
        inverse_state_rate(G, terrain, t, x, _w, 5.0, feedforward=False).tracking_error
        for t, x in zip(inv.t[5:], inv.x[5:], strict=True)
    ]
    assert np.max(np.abs(plain)) > 1e-6


def test_inverse_gain_beyond_zero_dynamics_is_refused(terrain, x0):
    """k_stab tau >= 1 (tau = 0.06 s in magnitude here, negative at the start, so a
    negative gain crosses it) would make the law unstable: a clear error."""
    with pytest.raises(SimulationError, match="k_stab"):
        inverse_state_rate(G, terrain, 0.0, x0, _w, -20.0)


# ----------------------------------------------------------------- omni mu sweep start


def test_on_reference_start_is_consistent_with_the_reference():
    """The sweep's start: pose, velocity of the reference at t = 0 and wheels rolling
    without slip (closed form: slip ratio (r theta' - v) / max(...) = 0 to rounding)."""
    from wmr_apps.cases.omni_cases import (
        SWEEP_DEFAULTS,
        circle_path,
        omni_scenario,
        start_state,
    )
    from wmr_models.errors import ParameterError
    from wmr_models.omni import body_to_world_velocity
    from wmr_models.traction import slip_ratio

    p = dict(SWEEP_DEFAULTS)
    traj, t_end = circle_path(p)
    sc = omni_scenario(p, traj, t_end=t_end)
    x = start_state(sc, "on_reference")
    ref = traj.evaluate(0.0)
    np.testing.assert_allclose(x[0:3], ref.pose, atol=1e-15)
    np.testing.assert_allclose(body_to_world_velocity(x[2], x[3:6]), ref.vel, atol=1e-15)
    geo = sc.robot.geometry
    lam = slip_ratio(x[6:9], geo.rolling_speeds(x[3:6]), geo.r, sc.traction.v_eps)
    np.testing.assert_allclose(lam, 0.0, atol=1e-15)
    rest = start_state(sc, "rest")
    np.testing.assert_allclose(rest[3:9], 0.0)
    with pytest.raises(ParameterError, match="start"):
        start_state(sc, "moving")


# ----------------------------------------------------------------- incline (Figs. 49-50)


@pytest.mark.slow
def test_incline_weight_only_gives_the_lectures_trend(tmp_path):
    """Lecture: the critical axis shifts as the robot turns and stability increases.
    Ours: the full measure shifts (rear axle -> left side) but falls, because the robot
    accelerates (2.5 m/s at 4 s) while turning; the weight alone on the same poses
    shifts the same way and rises. Bands: figures rounded to 1 N in the README; the
    rise (6 N) and the fall (38 N) are far above the solver's effect (< 0.01 N)."""
    from wmr_apps.cases.cli import run_case

    s = run_case("wmr3-stability-incline", tmp_path)
    assert s["status"] == "ok", s.get("error")
    assert (s["critical_axis_start"], s["critical_axis_end"]) == (1, 2)
    assert (s["weight_only_critical_axis_start"], s["weight_only_critical_axis_end"]) == (1, 2)
    assert s["xi_end_N"] < s["xi_start_N"] - 30.0
    assert s["weight_only_xi_end_N"] > s["weight_only_xi_start_N"] + 3.0
    assert s["weight_only_xi_start_N"] == pytest.approx(94.0, abs=1.0)
    assert s["weight_only_xi_end_N"] == pytest.approx(100.0, abs=1.0)
    assert s["speed_end_mps"] > 2.0
    # the start from rest: f_r tilted back, so full xi below the weight-only one
    assert s["xi_start_N"] < s["weight_only_xi_start_N"] - 5.0


def test_bad_start_rejected_before_the_run():
    from wmr_apps.cases import coerce_params, get_case

    with pytest.raises(ValueError, match="start"):
        coerce_params(get_case("omni-mu-sweep"), {"start": "moving"})
