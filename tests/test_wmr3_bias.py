"""Closed-form bias accelerations (wmr_models.wmr3.bias) against central differences.

The central differences of the body velocities along x' at fixed u (the previous
method, still ``evaluate(..., fd_step=h)``) converge to d/dt (v_b, omega_b) as h^2:
with the closed form right, the difference falls about 100x from h = 1e-4 to
1e-5 s (measured 1e-9 -> 1e-10 on these states) until rounding (~eps |v| / h,
1e-11) stops it; a wrong term in the closed form leaves an h-independent gap of
the size of that term (|a| ~ 1 m/s^2 here). States: moving, tilted and steered,
on a B-spline hill, an analytic sinusoid and an inclined plane that is not a graph
parametrization (Plane with skew e1, e2).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmr_models.surfaces import Plane
from wmr_models.terrain import SinusoidTerrain, load_terrain
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia, consistent_state
from wmr_models.wmr3.dynamics import evaluate

GROUNDS = {
    "two-hills": lambda: load_terrain("two-hills", {}),
    "sinusoid": lambda: SinusoidTerrain(0.1, 1.3, 0.7, 0.05, 0.1),
    "skew plane": lambda: Plane(e1=np.array([1.0, 0.2, 0.05]), e2=np.array([0.1, 1.0, 0.08])),
}
STATES = [
    (1 / 3, 2.6, 1.5, (0.1, 0.2, 0.3, 0.05, -0.08, 0.2), (2.0, 1.2, 0.7)),
    (0.5, 5.9, 1.9, (0.0, 0.0, 0.0, 0.1, 0.1, -0.3), (-1.0, 0.4, -0.5)),
]


@pytest.mark.parametrize("name", list(GROUNDS))
def test_closed_form_bias_is_the_limit_of_central_differences(name: str) -> None:
    g, inertia, ground = WMR3Geometry(), WMR3Inertia(), GROUNDS[name]()

    def tq(t, X):
        return np.array([-4.0, -4.0, 0.3])

    for x0, y0, gam, joints, u in STATES:
        X = np.concatenate((consistent_state(g, ground, x0, y0, gam, joints), u))
        ex = evaluate(g, ground, inertia, 0.0, X, tq)
        gaps = []
        for h in (1e-4, 1e-5):
            fd = evaluate(g, ground, inertia, 0.0, X, tq, fd_step=h)
            gaps.append(max(np.max(np.abs(ex.a - fd.a)), np.max(np.abs(ex.alpha - fd.alpha))))
            np.testing.assert_array_equal(ex.xdot, fd.xdot)
        scale = max(np.max(np.abs(ex.a)), np.max(np.abs(ex.alpha)))
        assert scale > 0.1
        assert gaps[1] <= 1e-9 * scale, gaps
        assert gaps[1] <= gaps[0] / 20 or gaps[0] <= 1e-10 * scale, gaps  # O(h^2)
        fd = evaluate(g, ground, inertia, 0.0, X, tq, fd_step=1e-5)
        np.testing.assert_allclose(ex.udot, fd.udot, rtol=0, atol=1e-9 * np.max(np.abs(fd.udot)))


def test_closed_form_bias_on_a_rest_state_is_zero() -> None:
    """At rest (u = 0, s = 0) every bias term is a product of rates: exactly zero."""
    g, ground = WMR3Geometry(), load_terrain("two-hills", {})
    X = np.concatenate((consistent_state(g, ground, 0.4, 3.0, 1.2), np.zeros(3)))
    ev = evaluate(g, ground, WMR3Inertia(), 0.0, X, lambda t, X: np.zeros(3))
    # accelerations then come from gravity alone: a = V u', alpha = Om u'
    V = ev.kin.J @ ev.kin.N
    np.testing.assert_allclose(ev.a, V @ ev.udot, rtol=0, atol=1e-15)
    assert math.isfinite(float(np.sum(ev.udot)))


def test_velocity_maps_equal_the_direct_no_slip_solve() -> None:
    """The bodies' velocities of an evaluation (velocity maps J, W times the null
    space N) against the chain kinematics written out here from one direct solve of
    the no-slip system for the same actuated rates (constraints.body_rates): platform
    v = s[0:3], wheel centre v_p + omega_p x (C_i - p), wheel omega from the joint axes
    (constraints.wheel_omegas); rounding only."""
    from wmr_models.wmr3 import body_rates, chain_wheel_pose
    from wmr_models.wmr3.constraints import wheel_omegas
    from wmr_models.wmr3.geometry import euler_rate_matrix

    g, ground = WMR3Geometry(), load_terrain("two-hills", {})
    for x0, y0, gam, joints, u in STATES:
        x = consistent_state(g, ground, x0, y0, gam, joints)
        ev = evaluate(g, ground, WMR3Inertia(), 0.0, np.concatenate((x, u)),
                      lambda t, X: np.zeros(3))
        s = body_rates(g, ground, x, u)
        np.testing.assert_allclose(ev.s, s, rtol=0, atol=1e-13)
        wp = euler_rate_matrix(x[3], x[4]) @ s[3:6]
        ch = chain_wheel_pose(g, x)
        np.testing.assert_allclose(ev.v[0], s[0:3], rtol=0, atol=1e-13)
        np.testing.assert_allclose(ev.w[0], wp, rtol=0, atol=1e-13)
        for i, w_i in enumerate(wheel_omegas(x, s, ch)):
            vc = s[0:3] + np.cross(wp, ch[i].C_chain - x[0:3])
            np.testing.assert_allclose(ev.v[1 + i], vc, rtol=0, atol=1e-13)
            np.testing.assert_allclose(ev.w[1 + i], w_i, rtol=0, atol=1e-13)
        assert np.max(np.abs(ev.v)) > 0.1
