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

from wmr_models.cases.wmr3_cases import lecture_like_terrain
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
