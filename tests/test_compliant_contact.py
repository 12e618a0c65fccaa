"""Compliant torus contact (wmr_models.compliant_contact): closed forms and Montana agreement.

Tolerances: the closed forms are exact geometry evaluated in double precision
(1e-12 m covers rounding on lengths of order 1 m); the Montana agreement is
the issue's 1e-9 m (Newton converges to 1e-13, the Montana states are exact
by construction, so the observed agreement is far below it).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmr_apps.cases.wmr3_cases import lecture_like_terrain
from wmr_models.compliant_contact import (
    ContactLaw,
    contact_velocities,
    evaluate_contact,
    torus_contact_point,
)
from wmr_models.errors import ParameterError, SingularGeometryError
from wmr_models.surfaces import Plane
from wmr_models.terrain import SinusoidTerrain
from wmr_models.torus_wheel import TorusWheel, initial_rolling_state, wheel_state
from wmr_models.wmr3 import WMR3Geometry, consistent_state, wheel_contact_geometry

R1, R2 = 0.05, 0.25


def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]], dtype=float)


def _local_case(h: float, phi: float):
    """Closed form on z = 0: axle (0, cos phi, sin phi), centre (0.3, -0.2, h).

    e = (0, -sin phi, cos phi), Q = C - r2 e, p = (Q_x, Q_y, 0),
    gap = h - r2 cos phi - r1, t = n x a = (-cos phi, 0, 0), r_eff = r2 + (r1 + gap) cos phi.
    """
    C = np.array([0.3, -0.2, h])
    a = np.array([0.0, math.cos(phi), math.sin(phi)])
    gap = h - R2 * math.cos(phi) - R1
    p = np.array([C[0], C[1] + R2 * math.sin(phi), 0.0])
    t = np.array([-1.0, 0.0, 0.0])
    r_eff = R2 + (R1 + gap) * math.cos(phi)
    return C, a, p, gap, t, r_eff


@pytest.mark.parametrize("phi", [0.0, 0.3, -0.5])
@pytest.mark.parametrize("h", [0.3, 0.28, 0.35])
def test_plane_upright_and_tilted_closed_form(h, phi):
    C, a, p, gap, t, r_eff = _local_case(h, phi)
    cp = torus_contact_point(R1, R2, Plane(), C, a)
    assert np.allclose(cp.p, p, atol=1e-12)
    assert np.allclose(cp.n, [0, 0, 1], atol=1e-12)
    assert cp.gap == pytest.approx(gap, abs=1e-12)
    assert np.allclose(cp.t, t, atol=1e-12)
    assert cp.r_eff == pytest.approx(r_eff, abs=1e-12)
    assert np.allclose(cp.p_wheel, p + gap * np.array([0, 0, 1.0]), atol=1e-12)


@pytest.mark.parametrize("phi", [0.0, 0.25])
def test_incline_closed_form(phi):
    """The plane z = 0 case rotated by Rx(alpha): an incline rising along +y."""
    alpha = 0.2
    R = _rx(alpha)
    C, a, p, gap, t, r_eff = _local_case(0.29, phi)
    ground = Plane(e1=np.array([1.0, 0, 0]), e2=R @ np.array([0, 1.0, 0]))
    cp = torus_contact_point(R1, R2, ground, R @ C, R @ a, guess=(0.0, 0.0))
    assert np.allclose(cp.p, R @ p, atol=1e-12)
    assert np.allclose(cp.n, R @ np.array([0, 0, 1.0]), atol=1e-12)
    assert cp.gap == pytest.approx(gap, abs=1e-12)
    assert np.allclose(cp.t, R @ t, atol=1e-12)
    assert cp.r_eff == pytest.approx(r_eff, abs=1e-12)
    # the same incline as a terrain graph h = tan(alpha) y
    graph = SinusoidTerrain(amplitude=0.0, slope_y=math.tan(alpha))
    cg = torus_contact_point(R1, R2, graph, R @ C, R @ a)
    assert np.allclose(cg.p, R @ p, atol=1e-12)
    assert cg.gap == pytest.approx(gap, abs=1e-12)


def test_montana_agreement_single_wheel_bspline():
    """Rolling states of the Montana model (gap 0 by construction) on the B-spline terrain."""
    ter = lecture_like_terrain(3)
    wheel = TorusWheel()
    worst = 0.0
    starts = [(2.0, 2.0, 0.3, 0.0), (3.6, 0.73, 1.5, 0.2), (5.0, 6.0, -2.0, -0.3)]
    for x, y, heading, tilt in starts:
        x0 = initial_rolling_state(wheel, ter, x, y, heading, 0.5, tilt)
        st = wheel_state(wheel, ter, x0[:5])
        cp = torus_contact_point(R1, R2, ter, st.centre, st.R[:, 0])
        worst = max(worst, float(np.max(np.abs(cp.p - st.contact))), abs(cp.gap))
        assert np.allclose(cp.n, ter.normal(x, y), atol=1e-9)
    assert worst < 1e-9


def test_montana_agreement_wmr3_bspline():
    """The three contacts of a consistent wmr3 state on the lecture-like terrain."""
    ter = lecture_like_terrain(3)
    geom = WMR3Geometry()
    x = consistent_state(geom, ter, 3.6, 0.73, math.pi / 2)
    for i in range(3):
        cg = wheel_contact_geometry(geom, ter, x[12 + 5 * i : 17 + 5 * i])
        cp = torus_contact_point(R1, R2, ter, cg.C, cg.R[:, 0])
        assert float(np.max(np.abs(cp.p - cg.P))) < 1e-9
        assert abs(cp.gap) < 1e-9


def test_gap_rate_matches_finite_difference():
    """dg/dt = n . v_m, checked by differencing the gap along a rigid motion (independent)."""
    ter = SinusoidTerrain(amplitude=0.05, kx=1.3, ky=0.7)
    C0 = np.array([0.4, 0.2, 0.29])
    a0 = np.array([0.1, 0.98, 0.15])
    a0 /= np.linalg.norm(a0)
    v = np.array([0.3, -0.1, 0.05])
    w = np.array([0.4, -2.0, 0.7])

    def pose(s):
        th = np.linalg.norm(w) * s
        k = w / np.linalg.norm(w)
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        Rm = np.eye(3) + math.sin(th) * K + (1 - math.cos(th)) * K @ K
        return C0 + v * s, Rm @ a0

    h = 1e-5
    gp = torus_contact_point(R1, R2, ter, *pose(h)).gap
    gm = torus_contact_point(R1, R2, ter, *pose(-h)).gap
    cp = torus_contact_point(R1, R2, ter, C0, a0)
    vel = contact_velocities(cp, C0, v, w)
    assert vel.gap_rate == pytest.approx((gp - gm) / (2 * h), abs=1e-8)


def test_rolling_without_slip_has_zero_slip_velocity():
    """v_c = w x (C - p) (pure rolling): both slip components vanish, v_surf = v_long."""
    C, a, p, gap, t, r_eff = _local_case(0.3, 0.2)
    cp = torus_contact_point(R1, R2, Plane(), C, a)
    w = -3.0 * a + np.array([0.0, 0.0, 0.4])
    vc = np.cross(w, C - cp.p)
    vel = contact_velocities(cp, C, vc, w)
    assert abs(vel.v_slip_long) < 1e-14 and abs(vel.v_slip_lat) < 1e-14
    assert vel.v_surf == pytest.approx(vel.v_long, abs=1e-14)
    # pure spin of an upright wheel in place: slip = surface speed = r_eff * spin
    C, a, *_ = _local_case(0.3, 0.0)
    cp = torus_contact_point(R1, R2, Plane(), C, a)
    vel = contact_velocities(cp, C, np.zeros(3), -2.0 * a)
    assert vel.v_surf == pytest.approx(2.0 * cp.r_eff, abs=1e-14)
    assert vel.v_slip_long == pytest.approx(-2.0 * cp.r_eff, abs=1e-14)


def test_normal_force_and_liftoff():
    law = ContactLaw(k_n=1e5, c_n=300.0)
    C, a, *_ = _local_case(0.299, 0.0)  # 1 mm penetration
    res = evaluate_contact(R1, R2, Plane(), law, C, a, np.zeros(3), np.zeros(3))
    assert res.N == pytest.approx(1e5 * 1e-3, rel=1e-9)
    # moving down at 0.1 m/s adds c_n * 0.1
    res = evaluate_contact(R1, R2, Plane(), law, C, a, [0, 0, -0.1], np.zeros(3))
    assert res.N == pytest.approx(100.0 + 30.0, rel=1e-9)
    # lift-off: above the ground N = 0 exactly, whatever the velocity
    C, a, *_ = _local_case(0.31, 0.0)
    res = evaluate_contact(R1, R2, Plane(), law, C, a, [0, 0, -5.0], np.zeros(3))
    assert res.point.gap > 0 and res.N == 0.0
    # separating fast while still penetrating: the damper may not pull, N = 0
    assert law.normal_force(-1e-4, 1.0) == 0.0
    assert law.dissipation(-1e-4, 1.0) == pytest.approx(1e5 * 1e-4 * 1.0)
    assert law.dissipation(-1e-3, -0.1) == pytest.approx(300.0 * 0.01)


def test_bad_input_is_named():
    with pytest.raises(ParameterError, match="axle"):
        torus_contact_point(R1, R2, Plane(), [0, 0, 0.3], [0, 0, 0])
    with pytest.raises(SingularGeometryError, match="flat"):
        torus_contact_point(R1, R2, Plane(), [0, 0, 0.3], [0, 0, 1.0])
    with pytest.raises(ParameterError, match="k_n"):
        ContactLaw(k_n=0.0)


def test_graph_frame_and_forms_equal_the_generic_ones():
    from wmr_models.compliant_contact import graph_frame_and_forms

    ter = lecture_like_terrain(3)
    for x, y in [(2.0, 2.0), (3.6, 0.73), (5.5, 6.1)]:
        P, E, F = graph_frame_and_forms(ter, x, y)
        p, E0, F0 = ter.frame_and_forms(x, y)
        assert np.allclose(P, p.f, atol=1e-15) and np.allclose(E, E0, atol=1e-14)
        for a, b in zip(F, F0, strict=True):
            assert np.allclose(a, b, atol=1e-12)


def test_newton_converges_in_few_iterations():
    """Exact Jacobian: quadratic convergence, at most 5 iterations from below the centre."""
    ter = lecture_like_terrain(3)
    wheel = TorusWheel()
    x0 = initial_rolling_state(wheel, ter, 3.6, 0.73, 1.5, 0.5, 0.3)
    st = wheel_state(wheel, ter, x0[:5])
    cp = torus_contact_point(R1, R2, ter, st.centre, st.R[:, 0])
    assert cp.iterations <= 5


@pytest.mark.parametrize("terrain", ["two-hills", "bump", "lecture"])
def test_graph_newton_equals_the_frame_newton(terrain):
    """The scalar Newton of terrain graphs (graph tangents) finds the root of the generic
    frame Newton (from the surface's forms, as for any surface): same point, normal and gap to
    1e-12 m at wheels tilted up to 0.4 rad, from the centre's (x, y) and from a guess."""
    from wmr_models.surfaces import GraphSurface

    class Generic:  # the same terrain seen as a generic surface: the frame Newton
        def __init__(self, g):
            self.frame_and_forms = g.frame_and_forms
    from wmr_models.terrain import builtin_terrain

    ter = lecture_like_terrain(3) if terrain == "lecture" else builtin_terrain(terrain)
    assert isinstance(ter, GraphSurface)
    rng = np.random.default_rng(7)
    for _ in range(20):
        lo, hi = ((2.0, 2.0), (6.0, 6.0)) if terrain == "lecture" else ((-1.0, 0.0), (3.0, 10.0))
        x, y = rng.uniform(lo, hi)
        h = ter.height_partials(x, y)[0]
        phi, psi = rng.uniform(-0.4, 0.4), rng.uniform(-math.pi, math.pi)
        a = np.array([math.cos(psi) * math.cos(phi), math.sin(psi) * math.cos(phi),
                      math.sin(phi)])  # fmt: skip
        c = np.array([x, y, h + R1 + R2 - 1e-3])
        cp = torus_contact_point(R1, R2, ter, c, a)
        ref = torus_contact_point(R1, R2, Generic(ter), c, a)
        assert np.max(np.abs(cp.p - ref.p)) < 1e-12 and np.max(np.abs(cp.n - ref.n)) < 1e-12
        assert abs(cp.gap - ref.gap) < 1e-12
        warm = torus_contact_point(R1, R2, ter, c + 1e-3, a, cp.uv)
        cold = torus_contact_point(R1, R2, ter, c + 1e-3, a)
        assert np.max(np.abs(warm.p - cold.p)) < 1e-12 and warm.iterations <= cold.iterations


@pytest.mark.parametrize("terrain", ["plane", "incline", "two-hills", "lecture"])
def test_evaluate_contact_equals_the_point_and_velocities(terrain):
    """evaluate_contact's scalar path (planes, terrain graphs) against torus_contact_point
    + contact_velocities + the law: every field to 1e-12, also off the ground."""
    from wmr_models.terrain import builtin_terrain

    ter = lecture_like_terrain(3) if terrain == "lecture" else builtin_terrain(terrain)
    law = ContactLaw()
    rng = np.random.default_rng(11)
    lo, hi = ((2.0, 2.0), (6.0, 6.0)) if terrain == "lecture" else ((-1.0, 0.0), (3.0, 10.0))
    for k in range(20):
        x, y = rng.uniform(lo, hi)
        phi, psi = rng.uniform(-0.4, 0.4), rng.uniform(-math.pi, math.pi)
        a = 2.0 * np.array([math.cos(psi) * math.cos(phi), math.sin(psi) * math.cos(phi),
                            math.sin(phi)])  # fmt: skip
        z = (ter.height_partials(x, y)[0] if hasattr(ter, "height_partials")
             else torus_contact_point(R1, R2, ter, [x, y, 5.0], a).p[2])  # plane: closed form
        c = np.array([x, y, z + R1 + R2 + (1e-3 if k % 4 == 0 else -1e-3)])
        v, w = rng.normal(size=3), 5.0 * rng.normal(size=3)
        res = evaluate_contact(R1, R2, ter, law, c, a, v, w)
        cp = torus_contact_point(R1, R2, ter, c, a)
        vel = contact_velocities(cp, c, v, w)
        for f, g in zip(res.point, cp, strict=True):
            assert np.max(np.abs(np.asarray(f) - np.asarray(g))) < 1e-12, (f, g)
        for f, g in zip(res.vel, vel, strict=True):
            assert np.max(np.abs(np.asarray(f) - np.asarray(g))) < 1e-12, (f, g)
        assert abs(res.N - law.normal_force(cp.gap, vel.gap_rate)) < 1e-7
    with pytest.raises(ParameterError, match="axle"):
        evaluate_contact(R1, R2, ter, law, c, [0.0, 0.0, 0.0], v, w)
    with pytest.raises(ParameterError, match="centre"):
        evaluate_contact(R1, R2, ter, law, [math.nan, 0.0, 1.0], a, v, w)
