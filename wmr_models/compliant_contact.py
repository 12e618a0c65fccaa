"""Compliant contact of a torus wheel on a terrain: geometry, velocities, normal force.

The no-slip models (:mod:`wmr_models.torus_wheel`, :mod:`wmr_models.wmr3`) keep
the wheel on the ground with Montana's contact coordinates. Here the wheel is
a free rigid body (centre C, axle direction a, both in {0}) and the contact is
*computed* from its pose, so that it can open (lift-off) and slip.

Contact geometry (Montana's contact condition, solved for the pose)
-------------------------------------------------------------------
The torus (tube radius r1, tube-centre circle of radius r2 about the axle) is
the set of points within r1 of its tube-centre circle. Its point with outward
normal -n is Q(n) - r1 n, where Q(n) = C - r2 e(n) is the point of the
tube-centre circle nearest the ground, e(n) = (n - (n.a) a) / |n - (n.a) a|.
The contact is the pair of points with a *common normal* (Montana's
condition: the two contact frames share their normal): the ground point
P = f(u, v) with unit normal n(u, v) such that Q(n(u, v)) - P is parallel to
n(u, v),

    x(u, v) . (Q(n) - P) = 0,   y(u, v) . (Q(n) - P) = 0

with {x, y, n} the ground's contact frame (:meth:`Surface.frame`). The two
equations are solved by Newton's method in (u, v) (exact Jacobian from the
surface's metric, curvature and torsion forms; converged when the step is
below 1e-13 m, typically 2-3 iterations from a warm start). Then

* gap g = n . (Q - P) - r1 (m): signed distance, negative = penetration;
* wheel point P_w = Q - r1 n (on the torus), ground point p = P;
* rolling direction t = n x a / |n x a| (tangent to the ground, normal to
  the axle), lateral direction l = t x n (the axle projected onto the tangent
  plane);
* effective rolling radius r_eff = |a x (p - C)| (m): distance of the contact
  point from the axle line; upright on a plane r_eff = r1 + r2 + g, tilted by
  phi: r2 + (r1 + g) cos phi.

When the wheel touches without penetrating (g = 0) the pair is exactly
Montana's contact point (tested against :mod:`wmr_models.torus_wheel` and
:mod:`wmr_models.wmr3` states on the B-spline terrain).

Velocities (wheel centre velocity v_c and angular velocity w in {0})
---------------------------------------------------------------------
Everything is evaluated for the wheel's material point that coincides with
the ground contact point p (where the contact force acts):
v_m = v_c + w x (p - C). Its normal part is the gap rate, dg/dt = n . v_m
(p and Q move tangentially to n, and w x (p - Q) is normal to n; tested
against a finite difference of g). Outputs: v_long = v_c . t (wheel-centre
speed along the rolling direction, the traction's ``v_roll``),
v_slip_long = v_m . t, v_slip_lat = v_m . l, and the tread's surface speed
v_surf = v_long - v_slip_long = -(w x (p - C)) . t (the traction's r omega).

Normal force (modelling choice: linear spring-damper, unilateral)
-----------------------------------------------------------------
With penetration d = max(0, -g) and its rate d' = -dg/dt (for d > 0):

    N = max(0, k_n d + c_n d')   (N),   N = 0 when g >= 0 (lift-off).

A linear Kelvin-Voigt law (not Hunt-Crossley) because its stiffness and
damping are the two parameters of the interface (``k_n``, ``c_n``) and its
energy is easy to account for: stored ½ k_n d^2, dissipated
D_n = (N - k_n d) d' >= 0 (= c_n d'^2 while N > 0; = -k_n d d' > 0 while the
damper would pull, which the max() forbids). The force jumps to c_n d' at
touch-down; this is the usual price of the linear law.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wmr_models.errors import (
    ParameterError,
    SingularGeometryError,
    require_nonnegative,
    require_positive,
)
from wmr_models.surfaces import Forms, GraphSurface, Plane, Surface

__all__ = [
    "ContactLaw",
    "ContactPoint",
    "ContactVelocities",
    "TorusContactResult",
    "axle_normal_part",
    "contact_velocities",
    "evaluate_contact",
    "graph_frame_and_forms",
    "graph_newton",
    "ground_second_form",
    "torus_contact_point",
]

Vec = NDArray[np.float64]

#: Newton stops when the parameter step (m for a terrain graph) is below this.
NEWTON_TOL = 1e-13
NEWTON_MAX_ITER = 40


class ContactPoint(NamedTuple):
    """Contact geometry of a torus wheel on the ground (all in {0}, m).

    p: ground contact point; p_wheel: the torus point with normal -n;
    n: ground unit normal at p (towards the wheel); t: rolling direction;
    l: lateral direction (t x n); gap (m, negative = penetration);
    r_eff: distance of p from the axle line (m); uv: ground parameters of p
    (for a terrain graph the ground x, y); iterations: Newton iterations used.
    """

    p: Vec
    p_wheel: Vec
    n: Vec
    t: Vec
    l: Vec
    gap: float
    r_eff: float
    uv: Vec
    iterations: int


def axle_normal_part(n0: float, n1: float, n2: float, a0: float, a1: float, a2: float
                     ) -> tuple[float, float, float, float]:
    """(q0, q1, q2, |q|): the part q = n - (n.a) a of the unit ground normal n across the
    unit axle a (the tube point nearest the ground is C - r2 q / |q|). Raises
    SingularGeometryError when |q| < 1e-9: the axle is normal to the ground (the wheel
    lies flat) and the contact is a circle, not a point."""
    na = n0 * a0 + n1 * a1 + n2 * a2
    q0, q1, q2 = n0 - na * a0, n1 - na * a1, n2 - na * a2
    size = math.sqrt(q0 * q0 + q1 * q1 + q2 * q2)
    if size < 1e-9:
        raise SingularGeometryError(
            "torus contact: the axle is normal to the ground (wheel lying flat), "
            "the contact is a circle, not a point"
        )
    return q0, q1, q2, size


def _unit3(name: str, a: ArrayLike) -> Vec:
    v = np.asarray(a, dtype=float).reshape(-1)
    nv = float(np.linalg.norm(v)) if v.shape == (3,) else 0.0
    if v.shape != (3,) or not math.isfinite(nv) or nv < 1e-12:
        raise ParameterError(name, a, "a finite non-zero 3-vector")
    return v / nv


def _vec3(name: str, a: ArrayLike) -> Vec:
    v = np.asarray(a, dtype=float).reshape(-1)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise ParameterError(name, a, "a finite 3-vector")
    return v


def _cross(a: Vec, b: Vec) -> Vec:
    """a x b for 3-vectors (np.cross costs about 20x more per call)."""
    a0, a1, a2 = float(a[0]), float(a[1]), float(a[2])
    b0, b1, b2 = float(b[0]), float(b[1]), float(b[2])
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def graph_frame_and_forms(ground: GraphSurface, x: float, y: float) -> tuple[Vec, Vec, Forms]:
    """(point, frame {x, y, n}, forms) of a terrain graph in closed form.

    Equal to :meth:`Surface.frame_and_forms` (tested) with f_u = (1, 0, h_x),
    f_v = (0, 1, h_y); about 10x cheaper (scalar arithmetic).
    """
    h, hx, hy, hxx, hxy, hyy = ground.height_partials(x, y)
    A = math.sqrt(1.0 + hx * hx)
    W = math.sqrt(1.0 + hx * hx + hy * hy)
    n = (-hx / W, -hy / W, 1.0 / W)
    ex = (1.0 / A, 0.0, hx / A)
    ey = (n[1] * ex[2] - n[2] * ex[1], n[2] * ex[0] - n[0] * ex[2], n[0] * ex[1] - n[1] * ex[0])
    E = np.array([[ex[0], ey[0], n[0]], [ex[1], ey[1], n[1]], [ex[2], ey[2], n[2]]])
    m01, m11 = hx * hy / A, W / A
    Minv = np.array([[1.0 / A, -m01 / (A * m11)], [0.0, 1.0 / m11]])
    II = np.array([[hxx, hxy], [hxy, hyy]]) / W
    K = -Minv.T @ II @ Minv
    K = 0.5 * (K + K.T)
    T = np.array([[ey[2] * hxx / A, ey[2] * hxy / A]]) @ Minv
    return np.array([x, y, h]), E, Forms(np.array([[A, m01], [0.0, m11]]), K, T)


def _residual_jacobian(
    ground: Surface, c: Vec, a: Vec, r2: float, uv: Vec
) -> tuple[Vec, Vec, Vec, Vec, Vec]:
    """(r, J, E, P, d): residual r = E[:, :2]^T d, d = Q(n) - P, its exact Jacobian in (u, v).

    From the surface's forms (:mod:`wmr_models.surfaces`): for a parameter step du
    the point moves by E2 M du, the normal by dn = E2 K M du and the frame turns
    with Omega = (-(K M du)_y, (K M du)_x, T M du) in {x, y, n}; Q moves by
    dQ = -r2/|n_perp| (1 - e e^T)(1 - a a^T) dn.
    """
    if isinstance(ground, GraphSurface):
        P, E, (M, K, T) = graph_frame_and_forms(ground, float(uv[0]), float(uv[1]))
    else:
        p, E, (M, K, T) = ground.frame_and_forms(float(uv[0]), float(uv[1]))
        P = p.f
    x, y, n = E[:, 0], E[:, 1], E[:, 2]
    *q, ne = axle_normal_part(*(float(v) for v in n), *(float(v) for v in a))
    n_perp = np.array(q)
    e = n_perp / ne
    d = c - (r2 / ne) * n_perp - P
    r = np.array([float(x @ d), float(y @ d)])
    J = np.empty((2, 2))
    E2 = E[:, :2]
    for k in range(2):
        Mdu = M[:, k]
        ab = K @ Mdu
        wz = float((T @ Mdu)[0])
        dn = E2 @ ab
        dn_perp = dn - float(dn @ a) * a
        dQ = -(r2 / ne) * (dn_perp - float(e @ dn_perp) * e)
        dd = dQ - E2 @ Mdu
        dx = wz * y - ab[0] * n
        dy = -wz * x - ab[1] * n
        J[0, k] = float(dx @ d) + float(x @ dd)
        J[1, k] = float(dy @ d) + float(y @ dd)
    return r, J, E, P, d


#: largest Newton step (m of the ground parameters; damped beyond it)
MAX_STEP = 0.05


def _newton(
    ground: Surface, c: Vec, a: Vec, r2: float, uv: Vec
) -> tuple[int, Vec, Vec, Vec, Vec]:
    """Damped Newton on the common-normal residual: (iterations, uv, E, P, d) at the root."""
    for it in range(1, NEWTON_MAX_ITER + 1):
        r, J, E, P, d = _residual_jacobian(ground, c, a, r2, uv)
        try:
            step = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError as exc:
            raise SingularGeometryError(
                f"torus contact: singular Newton system at ground parameters {uv.tolist()}"
            ) from exc
        size = float(np.max(np.abs(step)))
        if size <= NEWTON_TOL * max(1.0, float(np.max(np.abs(uv)))):
            return it, uv, E, P, d  # this evaluation is within the tolerance of the root
        uv = uv + (step if size <= MAX_STEP else step * (MAX_STEP / size))
    raise SingularGeometryError(
        f"torus contact: Newton did not converge in {NEWTON_MAX_ITER} iterations near "
        f"ground parameters {uv.tolist()} (terrain curvature above the wheel's?)"
    )


def torus_contact_point(
    r1: float,
    r2: float,
    ground: Surface,
    centre: ArrayLike,
    axle: ArrayLike,
    guess: ArrayLike | None = None,
) -> ContactPoint:
    """Contact point of the torus (r1, r2; centre, axle in {0}) on ``ground``.

    ``guess``: ground parameters (u, v) to start Newton from (if it fails, Newton
    restarts from the default: the centre's (x, y), right for terrain graphs
    and the default ground plane). Steps longer than :data:`MAX_STEP` are damped.
    Raises :class:`~wmr_models.errors.SingularGeometryError` when Newton does
    not converge (the terrain curves more than the wheel, or the wheel lies flat).
    """
    r1 = require_positive("torus r1 [m]", r1)
    r2 = require_positive("torus r2 [m]", r2)
    c = _vec3("wheel centre [m]", centre)
    a = _unit3("axle direction", axle)
    if isinstance(ground, Plane):
        return _plane_contact(r1, r2, ground, c, a)
    if isinstance(ground, GraphSurface):
        return _graph_contact(r1, r2, ground, c, a, guess)
    starts = [c[:2].copy()]
    if guess is not None:
        starts.insert(0, np.asarray(guess, dtype=float).reshape(2).copy())
    for k, uv0 in enumerate(starts):
        try:
            iterations, uv, E, P, d = _newton(ground, c, a, r2, uv0)
            break
        except SingularGeometryError:
            if k == len(starts) - 1:
                raise
    n = E[:, 2]
    gap = float(n @ d) - r1
    Q = P + d
    t = _cross(n, a)
    t /= float(np.linalg.norm(t))
    lat = _cross(t, n)
    r_eff = float(np.linalg.norm(_cross(a, P - c)))
    return ContactPoint(P, Q - r1 * n, n, t, lat, gap, r_eff, uv, iterations)


def graph_newton(ground: GraphSurface, c: Vec, a: Vec, r2: float, x: float, y: float,
                 tol: float = NEWTON_TOL):
    """Damped Newton in the ground (x, y) of a terrain graph, in scalars: the residual is
    Q(n) - P projected on the graph's tangents (1, 0, h_x), (0, 1, h_y) (the same root as
    :func:`_residual_jacobian`'s frame tangents; exact Jacobian from h's second
    derivatives), for a torus of tube radius ``r2`` with centre ``c`` and unit axle ``a``
    from the start (x, y); a step below ``tol`` (relative to max(1, |x|, |y|)) ends it.
    Returns (iterations, (x, y), P, n, d = Q - P) as tuples of floats."""
    ax, ay, az = float(a[0]), float(a[1]), float(a[2])
    cx, cy, cz = float(c[0]), float(c[1]), float(c[2])
    hp = ground.height_partials
    for it in range(1, NEWTON_MAX_ITER + 1):
        h, hx, hy, hxx, hxy, hyy = hp(x, y)
        W = math.sqrt(1.0 + hx * hx + hy * hy)
        n0, n1, n2 = -hx / W, -hy / W, 1.0 / W
        p0, p1, p2, ne = axle_normal_part(n0, n1, n2, ax, ay, az)
        e0, e1, e2 = p0 / ne, p1 / ne, p2 / ne
        d0, d1, d2 = cx - r2 * e0 - x, cy - r2 * e1 - y, cz - r2 * e2 - h
        r_x, r_y = d0 + hx * d2, d1 + hy * d2
        jac = []
        for mx, my, fx, fy in ((-hxx, -hxy, 1.0, 0.0), (-hxy, -hyy, 0.0, 1.0)):
            # dn for this parameter: (dm - (n.dm) n) / W, dm = (mx, my, 0)
            nd = n0 * mx + n1 * my
            dn0, dn1, dn2 = (mx - nd * n0) / W, (my - nd * n1) / W, -nd * n2 / W
            da = dn0 * ax + dn1 * ay + dn2 * az
            q0, q1, q2 = dn0 - da * ax, dn1 - da * ay, dn2 - da * az
            eq = e0 * q0 + e1 * q1 + e2 * q2
            k = -r2 / ne
            dd0 = k * (q0 - eq * e0) - fx
            dd1 = k * (q1 - eq * e1) - fy
            dd2 = k * (q2 - eq * e2) - (hx * fx + hy * fy)
            # d(h_x), d(h_y) for this parameter: -mx, -my
            jac.append((dd0 + hx * dd2 - mx * d2, dd1 + hy * dd2 - my * d2))
        (j00, j10), (j01, j11) = jac
        det = j00 * j11 - j01 * j10
        if det == 0.0 or not math.isfinite(det):
            raise SingularGeometryError(
                f"torus contact: singular Newton system at ground parameters {[x, y]}")
        sx = -(j11 * r_x - j01 * r_y) / det
        sy = -(-j10 * r_x + j00 * r_y) / det
        size = max(abs(sx), abs(sy))
        if size <= tol * max(1.0, abs(x), abs(y)):
            return it, (x, y), (x, y, h), (n0, n1, n2), (d0, d1, d2)
        if size > MAX_STEP:
            sx, sy = sx * (MAX_STEP / size), sy * (MAX_STEP / size)
        x, y = x + sx, y + sy
    raise SingularGeometryError(
        f"torus contact: Newton did not converge in {NEWTON_MAX_ITER} iterations near "
        f"ground parameters {[x, y]} (terrain curvature above the wheel's?)"
    )


def _graph_contact(r1: float, r2: float, ground: GraphSurface, c: Vec, a: Vec,
                   guess: ArrayLike | None) -> ContactPoint:
    """:func:`torus_contact_point` on a terrain graph (:func:`graph_newton`; from the
    guess, then from the centre's (x, y))."""
    starts = [(float(c[0]), float(c[1]))]
    if guess is not None:
        g = np.asarray(guess, dtype=float).reshape(2)
        starts.insert(0, (float(g[0]), float(g[1])))
    for k, (x, y) in enumerate(starts):
        try:
            iterations, uv, P, n, d = graph_newton(ground, c, a, r2, x, y)
            break
        except SingularGeometryError:
            if k == len(starts) - 1:
                raise
    P, n, d = np.array(P), np.array(n), np.array(d)
    gap = float(n @ d) - r1
    Q = P + d
    t = _cross(n, a)
    t /= math.sqrt(float(t @ t))
    lat = _cross(t, n)
    r_eff = math.sqrt(float(np.sum(_cross(a, P - c) ** 2)))
    return ContactPoint(P, Q - r1 * n, n, t, lat, gap, r_eff, np.array(uv), iterations)


def _plane_contact(r1: float, r2: float, ground: Plane, c: Vec, a: Vec) -> ContactPoint:
    """The common-normal contact on a plane in closed form (no Newton; iterations = 0):
    the normal is the plane's, Q = C - r2 e(n), P = Q - n n.(Q - origin)."""
    n = _cross(ground.e1, ground.e2)
    n /= math.sqrt(float(n @ n))
    *q, ne = axle_normal_part(*(float(v) for v in n), *(float(v) for v in a))
    Q = c - (r2 / ne) * np.array(q)
    h = float(n @ (Q - ground.origin))
    P = Q - h * n
    t = _cross(n, a)
    t /= math.sqrt(float(t @ t))
    lat = _cross(t, n)
    # (u, v) of P: the normal equations of P - origin = u e1 + v e2 (2 x 2, closed form)
    e1, e2, d = ground.e1, ground.e2, P - ground.origin
    g11, g12, g22 = float(e1 @ e1), float(e1 @ e2), float(e2 @ e2)
    b1, b2 = float(e1 @ d), float(e2 @ d)
    det = g11 * g22 - g12 * g12
    uv = np.array([(g22 * b1 - g12 * b2) / det, (g11 * b2 - g12 * b1) / det])
    r_eff = math.sqrt(float(np.sum(_cross(a, P - c) ** 2)))
    return ContactPoint(P, Q - r1 * n, n, t, lat, h - r1, r_eff, uv, 0)


def ground_second_form(ground: Surface, p: ArrayLike) -> tuple[float, float, float]:
    """(B_xx, B_xy, B_yy) (1/m): the second fundamental form of a terrain graph at the
    ground point p on the {0} x, y components of tangent vectors, (h_xx, h_xy, h_yy) /
    sqrt(1 + h_x^2 + h_y^2) (positive where the ground bends towards its normal);
    zeros on a :class:`Plane` and on other surfaces (the coupling's tangent plane)."""
    if not isinstance(ground, GraphSurface):
        return 0.0, 0.0, 0.0
    _, hx, hy, hxx, hxy, hyy = ground.height_partials(float(p[0]), float(p[1]))
    W = math.sqrt(1.0 + hx * hx + hy * hy)
    return hxx / W, hxy / W, hyy / W


class ContactVelocities(NamedTuple):
    """Velocities at the contact (m/s): see the module docstring.

    v_m: (3,) velocity of the wheel's material point at p; gap_rate = n . v_m;
    v_long: centre velocity along t; v_surf: tread surface speed along t;
    v_slip_long, v_slip_lat: v_m along t and l.
    """

    v_m: Vec
    gap_rate: float
    v_long: float
    v_surf: float
    v_slip_long: float
    v_slip_lat: float


def contact_velocities(
    cp: ContactPoint, centre: ArrayLike, v_c: ArrayLike, w: ArrayLike
) -> ContactVelocities:
    """Velocities at contact ``cp`` for centre velocity v_c (m/s), angular velocity w (rad/s)."""
    c = _vec3("wheel centre [m]", centre)
    vc = _vec3("wheel centre velocity [m/s]", v_c)
    ww = _vec3("wheel angular velocity [rad/s]", w)
    spin = _cross(ww, cp.p - c)
    vm = vc + spin
    v_long = float(vc @ cp.t)
    return ContactVelocities(
        vm, float(vm @ cp.n), v_long, -float(spin @ cp.t), float(vm @ cp.t), float(vm @ cp.l)
    )


@dataclass(frozen=True)
class ContactLaw:
    """Unilateral linear spring-damper: N = max(0, k_n d + c_n d'), d = max(0, -gap).

    k_n (N/m) > 0, c_n (N s/m) >= 0. Defaults: 1e5 N/m (static deflection
    about 0.4 mm under the three-wheeled robot's 43 N per wheel) and 300 N s/m
    (damping ratio about 0.5 for a 1 kg wheel; ours, the notes give no contact law).
    """

    k_n: float = 1.0e5
    c_n: float = 300.0

    def __post_init__(self) -> None:
        require_positive("ContactLaw.k_n [N/m]", self.k_n)
        require_nonnegative("ContactLaw.c_n [N s/m]", self.c_n)

    def normal_force(self, gap: float, gap_rate: float) -> float:
        """N (N) >= 0; 0 when the wheel is off the ground (gap >= 0)."""
        if gap >= 0.0:
            return 0.0
        return max(0.0, self.k_n * (-gap) - self.c_n * gap_rate)

    def stored_energy(self, gap: float) -> float:
        """Elastic energy ½ k_n d^2 (J)."""
        d = max(0.0, -gap)
        return 0.5 * self.k_n * d * d

    def dissipation(self, gap: float, gap_rate: float) -> float:
        """Dissipated power D_n = (N - k_n d) d' (W), >= 0."""
        if gap >= 0.0:
            return 0.0
        d, dd = -gap, -gap_rate
        return (self.normal_force(gap, gap_rate) - self.k_n * d) * dd


class TorusContactResult(NamedTuple):
    """What the TorusContact FMU outputs: geometry, velocities and the normal force N (N)."""

    point: ContactPoint
    vel: ContactVelocities
    N: float


def _floats3(name: str, a: ArrayLike) -> tuple[float, float, float]:
    """A finite 3-vector as floats (the checks of :func:`_vec3`)."""
    try:
        x, y, z = (float(v) for v in a)
    except (TypeError, ValueError):
        return tuple(float(v) for v in _vec3(name, a))
    if not math.isfinite(x + y + z):
        return tuple(float(v) for v in _vec3(name, a))  # raises naming the input
    return x, y, z


def _fast_contact(r1: float, r2: float, ground: Plane | GraphSurface, law: ContactLaw,
                  centre: ArrayLike, axle: ArrayLike, v_c: ArrayLike, w: ArrayLike,
                  guess: ArrayLike | None) -> TorusContactResult:
    """:func:`evaluate_contact` on a plane or a terrain graph in scalar arithmetic (the
    same formulas as :func:`torus_contact_point` + :func:`contact_velocities`; tested
    equal to 1e-12)."""
    r1 = require_positive("torus r1 [m]", r1)
    r2 = require_positive("torus r2 [m]", r2)
    c0, c1, c2 = _floats3("wheel centre [m]", centre)
    a0, a1, a2 = _floats3("axle direction", axle)
    na = math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
    if not (math.isfinite(na) and na >= 1e-12):
        _unit3("axle direction", axle)  # raises naming the input
    a0, a1, a2 = a0 / na, a1 / na, a2 / na
    v0, v1, v2 = _floats3("wheel centre velocity [m/s]", v_c)
    w0, w1, w2 = _floats3("wheel angular velocity [rad/s]", w)
    if isinstance(ground, Plane):
        e1, e2, o = ground.e1, ground.e2, ground.origin
        n0, n1, n2 = (float(e1[1] * e2[2] - e1[2] * e2[1]), float(e1[2] * e2[0] - e1[0] * e2[2]),
                      float(e1[0] * e2[1] - e1[1] * e2[0]))  # fmt: skip
        nn = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
        n0, n1, n2 = n0 / nn, n1 / nn, n2 / nn
        q0, q1, q2, ne = axle_normal_part(n0, n1, n2, a0, a1, a2)
        k = r2 / ne
        Q0, Q1, Q2 = c0 - k * q0, c1 - k * q1, c2 - k * q2
        h = n0 * (Q0 - float(o[0])) + n1 * (Q1 - float(o[1])) + n2 * (Q2 - float(o[2]))
        P = np.array([Q0 - h * n0, Q1 - h * n1, Q2 - h * n2])
        dd = P - o
        g11, g12, g22 = float(e1 @ e1), float(e1 @ e2), float(e2 @ e2)
        b1, b2 = float(e1 @ dd), float(e2 @ dd)
        det = g11 * g22 - g12 * g12
        uv = np.array([(g22 * b1 - g12 * b2) / det, (g11 * b2 - g12 * b1) / det])
        gap, iterations = h - r1, 0
        P0, P1, P2 = float(P[0]), float(P[1]), float(P[2])
    else:
        starts = [(c0, c1)]
        if guess is not None:
            g = np.asarray(guess, dtype=float).reshape(2)
            starts.insert(0, (float(g[0]), float(g[1])))
        cc, aa = (c0, c1, c2), (a0, a1, a2)
        for j, (x, y) in enumerate(starts):
            try:
                iterations, uv, (P0, P1, P2), (n0, n1, n2), (d0, d1, d2) = graph_newton(
                    ground, cc, aa, r2, x, y)
                break
            except SingularGeometryError:
                if j == len(starts) - 1:
                    raise
        gap = n0 * d0 + n1 * d1 + n2 * d2 - r1
        Q0, Q1, Q2 = P0 + d0, P1 + d1, P2 + d2
        P, uv = np.array([P0, P1, P2]), np.array(uv)
    t0, t1, t2 = n1 * a2 - n2 * a1, n2 * a0 - n0 * a2, n0 * a1 - n1 * a0
    tt = math.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
    t0, t1, t2 = t0 / tt, t1 / tt, t2 / tt
    l0, l1, l2 = t1 * n2 - t2 * n1, t2 * n0 - t0 * n2, t0 * n1 - t1 * n0
    p0, p1, p2 = P0 - c0, P1 - c1, P2 - c2
    x0, x1, x2 = a1 * p2 - a2 * p1, a2 * p0 - a0 * p2, a0 * p1 - a1 * p0
    r_eff = math.sqrt(x0 * x0 + x1 * x1 + x2 * x2)
    cp = ContactPoint(P, np.array([Q0 - r1 * n0, Q1 - r1 * n1, Q2 - r1 * n2]),
                      np.array([n0, n1, n2]), np.array([t0, t1, t2]), np.array([l0, l1, l2]),
                      gap, r_eff, uv, iterations)  # fmt: skip
    s0, s1, s2 = w1 * p2 - w2 * p1, w2 * p0 - w0 * p2, w0 * p1 - w1 * p0  # w x (p - c)
    m0, m1, m2 = v0 + s0, v1 + s1, v2 + s2
    rate = m0 * n0 + m1 * n1 + m2 * n2
    vel = ContactVelocities(np.array([m0, m1, m2]), rate, v0 * t0 + v1 * t1 + v2 * t2,
                            -(s0 * t0 + s1 * t1 + s2 * t2), m0 * t0 + m1 * t1 + m2 * t2,
                            m0 * l0 + m1 * l1 + m2 * l2)  # fmt: skip
    return TorusContactResult(cp, vel, law.normal_force(gap, rate))


def evaluate_contact(
    r1: float,
    r2: float,
    ground: Surface,
    law: ContactLaw,
    centre: ArrayLike,
    axle: ArrayLike,
    v_c: ArrayLike,
    w: ArrayLike,
    guess: ArrayLike | None = None,
) -> TorusContactResult:
    """Contact point, velocities and normal force of one torus wheel (all in {0})."""
    if isinstance(ground, Plane | GraphSurface):
        return _fast_contact(r1, r2, ground, law, centre, axle, v_c, w, guess)
    cp = torus_contact_point(r1, r2, ground, centre, axle, guess)
    vel = contact_velocities(cp, centre, v_c, w)
    return TorusContactResult(cp, vel, law.normal_force(cp.gap, vel.gap_rate))
