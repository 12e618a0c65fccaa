"""Compliant contact of a torus wheel on a terrain: geometry, velocities, normal force.

The no-slip models (:mod:`wmr_models.torus_wheel`, :mod:`wmr_models.wmr3`) keep
the wheel on the ground with Montana's contact coordinates. Here the wheel is
a free rigid body (centre C, axle direction a, both in {0}) and the contact is
*computed* from its pose, so that it can open (lift-off) and slip.

Contact geometry (Montana's contact condition, solved for the pose)
------------------------------------------------------------------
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
equations are solved by Newton's method in (u, v) (finite-difference Jacobian;
converged when the step is below 1e-13 m). Then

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
----------------------------------------------------------------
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
from wmr_models.surfaces import GraphSurface, Plane, Surface

__all__ = [
    "ContactLaw",
    "ContactPoint",
    "ContactVelocities",
    "TorusContactResult",
    "contact_velocities",
    "evaluate_contact",
    "torus_contact_point",
]

Vec = NDArray[np.float64]

#: Newton stops when the parameter step (m for a terrain graph) is below this.
NEWTON_TOL = 1e-13
NEWTON_MAX_ITER = 40
_FD_STEP = 1e-7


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


def _tube_point(c: Vec, a: Vec, n: Vec, r2: float) -> Vec:
    """Q(n): point of the tube-centre circle nearest the ground (normal n)."""
    e = n - float(n @ a) * a
    ne = math.sqrt(float(e @ e))
    if ne < 1e-9:
        raise SingularGeometryError(
            "torus contact: the axle is normal to the ground (wheel lying flat), "
            "the contact is a circle, not a point"
        )
    return c - (r2 / ne) * e


def _graph_frame(ground: GraphSurface, x: float, y: float) -> tuple[Vec, Vec]:
    """(frame, point) of a terrain graph: the same {x, y, n} as Surface.frame, in closed form."""
    h, hx, hy = ground.height_partials(x, y)[:3]
    kn = 1.0 / math.sqrt(1.0 + hx * hx + hy * hy)
    kx = 1.0 / math.sqrt(1.0 + hx * hx)
    n = np.array([-hx * kn, -hy * kn, kn])
    ex = np.array([kx, 0.0, hx * kx])
    return np.column_stack((ex, _cross(n, ex), n)), np.array([x, y, h])


def _plane_frame(ground: Plane, u: float, v: float) -> tuple[Vec, Vec]:
    """(frame, point) of a plane: the same {x, y, n} as Surface.frame, in closed form."""
    n = _cross(ground.e1, ground.e2)
    n = n / math.sqrt(float(n @ n))
    ex = ground.e1 / math.sqrt(float(ground.e1 @ ground.e1))
    return np.column_stack((ex, _cross(n, ex), n)), ground.origin + u * ground.e1 + v * ground.e2


def _residual(ground: Surface, c: Vec, a: Vec, r2: float, uv: Vec) -> tuple[Vec, Vec, Vec, Vec]:
    if isinstance(ground, GraphSurface):
        E, P = _graph_frame(ground, float(uv[0]), float(uv[1]))
    elif isinstance(ground, Plane):
        E, P = _plane_frame(ground, float(uv[0]), float(uv[1]))
    else:
        E = ground.frame(uv[0], uv[1])
        P = ground.point(uv[0], uv[1])
    d = _tube_point(c, a, E[:, 2], r2) - P
    return E[:, :2].T @ d, E, P, d


def torus_contact_point(
    r1: float,
    r2: float,
    ground: Surface,
    centre: ArrayLike,
    axle: ArrayLike,
    guess: ArrayLike | None = None,
) -> ContactPoint:
    """Contact point of the torus (r1, r2; centre, axle in {0}) on ``ground``.

    ``guess``: ground parameters (u, v) to start Newton from; default the
    centre's (x, y) (right for terrain graphs and the default ground plane).
    Raises :class:`~wmr_models.errors.SingularGeometryError` when Newton does
    not converge (the terrain curves more than the wheel, or the wheel lies flat).
    """
    r1 = require_positive("torus r1 [m]", r1)
    r2 = require_positive("torus r2 [m]", r2)
    c = _vec3("wheel centre [m]", centre)
    a = _unit3("axle direction", axle)
    uv = c[:2].copy() if guess is None else np.asarray(guess, dtype=float).reshape(2).copy()
    iterations = 0
    for _ in range(NEWTON_MAX_ITER):
        iterations += 1
        r, E, P, d = _residual(ground, c, a, r2, uv)
        J = np.empty((2, 2))
        for k in range(2):
            du = np.zeros(2)
            du[k] = _FD_STEP
            J[:, k] = (_residual(ground, c, a, r2, uv + du)[0] - r) / _FD_STEP
        try:
            step = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError as exc:
            raise SingularGeometryError(
                f"torus contact: singular Newton system at ground parameters {uv.tolist()}"
            ) from exc
        uv = uv + step
        if float(np.max(np.abs(step))) <= NEWTON_TOL * max(1.0, float(np.max(np.abs(uv)))):
            break
    else:
        raise SingularGeometryError(
            f"torus contact: Newton did not converge in {NEWTON_MAX_ITER} iterations near "
            f"ground parameters {uv.tolist()} (terrain curvature above the wheel's?)"
        )
    r, E, P, d = _residual(ground, c, a, r2, uv)
    n = E[:, 2]
    gap = float(n @ d) - r1
    Q = P + d
    t = _cross(n, a)
    t /= float(np.linalg.norm(t))
    lat = _cross(t, n)
    r_eff = float(np.linalg.norm(_cross(a, P - c)))
    return ContactPoint(P, Q - r1 * n, n, t, lat, gap, r_eff, uv, iterations)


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
    cp = torus_contact_point(r1, r2, ground, centre, axle, guess)
    vel = contact_velocities(cp, centre, v_c, w)
    return TorusContactResult(cp, vel, law.normal_force(cp.gap, vel.gap_rate))
