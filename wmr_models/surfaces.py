"""Parametric surfaces f(u, v) in R^3 with their contact frame and forms (lecture 2).

Every surface is an object with ``partials(u, v)`` returning
``Partials(f, f_u, f_v, f_uu, f_uv, f_vv)`` (each a ``(3,)`` array, metres per
parameter unit); the base class :class:`ParametricSurface` derives from that:

- ``point(u, v)``: f (m);
- ``normal(u, v)``: n = f_u x f_v / |f_u x f_v|;
- ``frame(u, v)``: the 3x3 matrix with columns {x, y, n} where
  x = f_u/|f_u|, y = n x x (the orthonormal contact frame of the slide's
  footnote; when f_u is orthogonal to f_v, y = f_v/|f_v|);
- ``forms(u, v)``: ``Forms(M, K, T)``, the metric (2x2), curvature (2x2) and
  torsion (1x2) forms.

Modelling choices (the slides leave them open)
----------------------------------------------
* Forms for a non-orthogonal parametrization. The slide's formulas
  (M = diag(|f_u|, |f_v|), K_ij = f_i . n_j / (|f_i| |f_j|),
  T = [f_v . f_uu / (|f_u|^2 |f_v|), f_v . f_uv / (|f_v|^2 |f_u|)]) hold for an
  orthogonal parametrization (f_u . f_v = 0), which Montana's equations assume.
  For a general one (a terrain graph (u, v, h(u, v)) is not orthogonal where
  h_u h_v != 0) we use the generalisation that keeps Montana's equations
  valid in the frame {x, y, n} above:

      M = E^T [f_u f_v]            (upper triangular; E = [x y], 3x2)
      K = E^T [n_u n_v] M^-1       (symmetric: the shape operator in {x, y})
      T = y^T [x_u x_v] M^-1

  so that M (u', v') is the contact-point velocity in {x, y}, K M (u', v') the
  rate of n and T M (u', v') the rate of rotation of x about n. For an
  orthogonal parametrization these are exactly the slide's formulas (this is
  tested); :func:`slide_forms` evaluates the slide's formulas literally.
* Sign of K: with n the *outward* normal (f_u x f_v), a convex surface has
  positive curvature (torus: K_w = diag(1/r1, sin u/(r2 + r1 sin u))), as in
  Montana (1988). A terrain graph has its normal pointing up (+z), so a valley
  has negative K.
* Sphere parametrization: f = R (sin u cos v, sin u sin v, cos u) + c
  (u = polar angle, v = azimuth; outward normal; singular at u = 0, pi).
* Bicubic patch: f(u, v) = sum_{i,j=0..3} a_ij u^i v^j with vector a_ij; the
  constructor from corner data is the Hermite (Ferguson/Coons) form of
  Mortenson (1985): corner points, u- and v-tangents and twists (zero twists
  by default).
* Scalar (u, v) only: the ODE right-hand sides evaluate one point at a time.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import NamedTuple, Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wmr_models.errors import ParameterError, SingularGeometryError, require_positive

Vec = NDArray[np.float64]
#: (h, h_x, h_y, h_xx, h_xy, h_yy) of a terrain graph (m, 1, 1, 1/m, 1/m, 1/m).
HeightPartials = tuple[float, float, float, float, float, float]

__all__ = [
    "BicubicPatch",
    "Forms",
    "GraphSurface",
    "HeightPartials",
    "ParametricSurface",
    "Partials",
    "Plane",
    "Sphere",
    "Surface",
    "Torus",
    "numerical_partials",
    "slide_forms",
]


class Partials(NamedTuple):
    """Point and first/second partial derivatives of f(u, v), each shape (3,)."""

    f: Vec
    f_u: Vec
    f_v: Vec
    f_uu: Vec
    f_uv: Vec
    f_vv: Vec


class Forms(NamedTuple):
    """Metric M (2x2), curvature K (2x2) and torsion T (1x2) forms at a point.

    Units: M in m per parameter unit; K in 1/m; T in 1/m.
    """

    M: Vec
    K: Vec
    T: Vec


@runtime_checkable
class Surface(Protocol):
    """What the contact kinematics needs from a surface (see module docstring)."""

    def point(self, u: float, v: float) -> Vec: ...

    def partials(self, u: float, v: float) -> Partials: ...

    def normal(self, u: float, v: float) -> Vec: ...

    def frame(self, u: float, v: float) -> Vec: ...

    def forms(self, u: float, v: float) -> Forms: ...

    def frame_and_forms(self, u: float, v: float) -> tuple[Partials, Vec, Forms]: ...


_EPS_DEGENERATE = 1e-12


class ParametricSurface(ABC):
    """Base class: implement :meth:`partials`, get point, normal, frame and forms."""

    @abstractmethod
    def partials(self, u: float, v: float) -> Partials:
        """Return f and its first and second partials at (u, v)."""

    def point(self, u: float, v: float) -> Vec:
        """Surface point f(u, v) (m)."""
        return self.partials(u, v).f

    def normal(self, u: float, v: float) -> Vec:
        """Unit normal n = f_u x f_v / |f_u x f_v|."""
        return self.frame(u, v)[:, 2]

    def frame(self, u: float, v: float) -> Vec:
        """Orthonormal contact frame: 3x3 matrix with columns x, y = n x x, n."""
        return self.frame_and_forms(u, v)[1]

    def forms(self, u: float, v: float) -> Forms:
        """Metric, curvature and torsion forms (generalised; see module docstring)."""
        return self.frame_and_forms(u, v)[2]

    def frame_and_forms(self, u: float, v: float) -> tuple[Partials, Vec, Forms]:
        """Partials, frame and forms in one evaluation (what the ODEs call)."""
        p = self.partials(u, v)
        return (p, *_frame_and_forms(p, type(self).__name__, u, v))


def _frame_and_forms(p: Partials, name: str, u: float, v: float) -> tuple[Vec, Forms]:
    fu, fv = p.f_u, p.f_v
    nfu = math.sqrt(float(fu @ fu))
    cr = np.cross(fu, fv)
    ncr = math.sqrt(float(cr @ cr))
    scale = max(nfu * math.sqrt(float(fv @ fv)), 1e-300)
    if nfu < _EPS_DEGENERATE or ncr < _EPS_DEGENERATE * scale:
        raise SingularGeometryError(
            f"{name}: parametrization is degenerate at (u, v) = ({u:.6g}, {v:.6g}) "
            f"(|f_u| = {nfu:.3g}, |f_u x f_v| = {ncr:.3g}); frame and forms are undefined there"
        )
    n = cr / ncr
    x = fu / nfu
    y = np.cross(n, x)
    E = np.column_stack((x, y, n))
    # M = E^T [f_u f_v]: upper triangular, diagonal |f_u| and |f_u x f_v|/|f_u|.
    M = np.array([[nfu, float(x @ fv)], [0.0, ncr / nfu]])
    Minv = np.array([[1.0 / M[0, 0], -M[0, 1] / (M[0, 0] * M[1, 1])], [0.0, 1.0 / M[1, 1]]])
    # Second fundamental form II and K = -M^-T II M^-1.
    L, Mm, N = float(n @ p.f_uu), float(n @ p.f_uv), float(n @ p.f_vv)
    II = np.array([[L, Mm], [Mm, N]])
    K = -Minv.T @ II @ Minv
    K = 0.5 * (K + K.T)
    # T = y^T [x_u x_v] M^-1 with y . x_u = y . f_uu / |f_u|.
    T = (np.array([[float(y @ p.f_uu), float(y @ p.f_uv)]]) / nfu) @ Minv
    return E, Forms(M, K, T)


def slide_forms(surface: Surface, u: float, v: float) -> Forms:
    """The slide's literal formulas for M, K, T (valid for orthogonal f_u, f_v).

    n_u, n_v are computed from the second partials: n_u = (N_u - n (n . N_u))/|N|,
    N = f_u x f_v. Used by the tests to check :meth:`ParametricSurface.forms`.
    """
    p = surface.partials(u, v)
    fu, fv = p.f_u, p.f_v
    N = np.cross(fu, fv)
    nN = float(np.linalg.norm(N))
    n = N / nN
    Nu = np.cross(p.f_uu, fv) + np.cross(fu, p.f_uv)
    Nv = np.cross(p.f_uv, fv) + np.cross(fu, p.f_vv)
    nu = (Nu - n * float(n @ Nu)) / nN
    nv = (Nv - n * float(n @ Nv)) / nN
    a, b = float(np.linalg.norm(fu)), float(np.linalg.norm(fv))
    M = np.diag([a, b])
    K = np.array(
        [[fu @ nu / a**2, fu @ nv / (a * b)], [fv @ nu / (a * b), fv @ nv / b**2]], dtype=float
    )
    T = np.array([[fv @ p.f_uu / (a**2 * b), fv @ p.f_uv / (b**2 * a)]], dtype=float)
    return Forms(M, K, T)


def numerical_partials(surface: Surface, u: float, v: float, h: float = 1e-4) -> Partials:
    """Central-difference partials of ``surface.point`` (for tests and checks).

    Truncation error O(h^2); rounding error O(eps |f| / h^2) for second partials.
    """

    def f(a: float, b: float) -> Vec:
        return np.asarray(surface.point(a, b), dtype=float)

    f0 = f(u, v)
    fpu, fmu, fpv, fmv = f(u + h, v), f(u - h, v), f(u, v + h), f(u, v - h)
    f_uv = (f(u + h, v + h) - f(u + h, v - h) - f(u - h, v + h) + f(u - h, v - h)) / (4 * h * h)
    return Partials(
        f0,
        (fpu - fmu) / (2 * h),
        (fpv - fmv) / (2 * h),
        (fpu - 2 * f0 + fmu) / (h * h),
        f_uv,
        (fpv - 2 * f0 + fmv) / (h * h),
    )


def _vec3(name: str, value: ArrayLike) -> Vec:
    a = np.asarray(value, dtype=float).reshape(-1)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ParameterError(name, value, "a finite 3-vector")
    return a


@dataclass(frozen=True)
class Plane(ParametricSurface):
    """Plane f(u, v) = origin + u e1 + v e2 (m); default the z = 0 plane of {0}.

    Normal n = e1 x e2 / |e1 x e2|. e1, e2 need not be unit or orthogonal.
    """

    origin: Vec = field(default_factory=lambda: np.zeros(3))
    e1: Vec = field(default_factory=lambda: np.array([1.0, 0.0, 0.0]))
    e2: Vec = field(default_factory=lambda: np.array([0.0, 1.0, 0.0]))

    def __post_init__(self) -> None:
        object.__setattr__(self, "origin", _vec3("Plane.origin [m]", self.origin))
        object.__setattr__(self, "e1", _vec3("Plane.e1 [m]", self.e1))
        object.__setattr__(self, "e2", _vec3("Plane.e2 [m]", self.e2))
        c = np.cross(self.e1, self.e2)
        if np.linalg.norm(c) <= 1e-12 * max(np.linalg.norm(self.e1) * np.linalg.norm(self.e2), 1):
            raise ParameterError("Plane.e1, e2", (self.e1, self.e2), "linearly independent")
        # frame and forms do not depend on (u, v): computed once (generic construction)
        object.__setattr__(self, "_frame_forms", super().frame_and_forms(0.0, 0.0)[1:])

    def partials(self, u: float, v: float) -> Partials:
        z = np.zeros(3)
        return Partials(self.origin + u * self.e1 + v * self.e2, self.e1, self.e2, z, z, z)

    def frame_and_forms(self, u: float, v: float) -> tuple[Partials, Vec, Forms]:
        """Partials, frame and forms; the frame and forms are the plane's constant ones
        (fresh copies)."""
        E, (M, K, T) = self._frame_forms
        return self.partials(u, v), E.copy(), Forms(M.copy(), K.copy(), T.copy())


@dataclass(frozen=True)
class Sphere(ParametricSurface):
    """Sphere f = centre + radius (sin u cos v, sin u sin v, cos u).

    u: polar angle (rad, singular at 0 and pi), v: azimuth (rad). Outward normal.
    Closed forms: M = diag(R, R sin u), K = diag(1/R, 1/R), T = [0, cot(u)/R].
    """

    radius: float
    centre: Vec = field(default_factory=lambda: np.zeros(3))

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", require_positive("Sphere.radius [m]", self.radius))
        object.__setattr__(self, "centre", _vec3("Sphere.centre [m]", self.centre))

    def partials(self, u: float, v: float) -> Partials:
        R = self.radius
        su, cu, sv, cv = math.sin(u), math.cos(u), math.sin(v), math.cos(v)
        f = R * np.array([su * cv, su * sv, cu])
        return Partials(
            self.centre + f,
            R * np.array([cu * cv, cu * sv, -su]),
            R * np.array([-su * sv, su * cv, 0.0]),
            -f,
            R * np.array([-cu * sv, cu * cv, 0.0]),
            R * np.array([-su * cv, -su * sv, 0.0]),
        )


@dataclass(frozen=True)
class Torus(ParametricSurface):
    """The lecture's torus: x = r1 cos u, y = cos v (r2 + r1 sin u), z = sin v (r2 + r1 sin u).

    r1: tube radius (m), r2: radius of the tube-centre circle (m), 0 < r1 < r2.
    Symmetry axis: x. Outward normal n = (cos u, sin u cos v, sin u sin v);
    u = pi/2 is the outer equator (the tread). Closed forms (slide):
    M_w = diag(r1, r2 + r1 sin u), K_w = diag(1/r1, sin u/(r2 + r1 sin u)),
    T_w = [0, cos u/(r2 + r1 sin u)].
    """

    r1: float
    r2: float

    def __post_init__(self) -> None:
        r1 = require_positive("Torus.r1 [m]", self.r1)
        r2 = require_positive("Torus.r2 [m]", self.r2)
        if not r1 < r2:
            raise ParameterError(
                "Torus.r1 [m]", r1, f"< r2 = {r2}", "a torus needs r1 < r2 (no self-intersection)"
            )
        object.__setattr__(self, "r1", r1)
        object.__setattr__(self, "r2", r2)

    def partials(self, u: float, v: float) -> Partials:
        r1, r2 = self.r1, self.r2
        su, cu, sv, cv = math.sin(u), math.cos(u), math.sin(v), math.cos(v)
        rho = r2 + r1 * su
        return Partials(
            np.array([r1 * cu, cv * rho, sv * rho]),
            np.array([-r1 * su, r1 * cu * cv, r1 * cu * sv]),
            np.array([0.0, -sv * rho, cv * rho]),
            np.array([-r1 * cu, -r1 * su * cv, -r1 * su * sv]),
            np.array([0.0, -r1 * cu * sv, r1 * cu * cv]),
            np.array([0.0, -cv * rho, -sv * rho]),
        )

    def closed_forms(self, u: float) -> Forms:
        """The slide's [M_w], [K_w], [T_w] at u (they do not depend on v)."""
        su, cu = math.sin(u), math.cos(u)
        rho = self.r2 + self.r1 * su
        return Forms(
            np.array([[self.r1, 0.0], [0.0, rho]]),
            np.array([[1.0 / self.r1, 0.0], [0.0, su / rho]]),
            np.array([[0.0, cu / rho]]),
        )


# Monomial -> Hermite basis: H(u) = _HERMITE.T @ (1, u, u^2, u^3) with
# H = (h00, h01, h10, h11): value at 0, value at 1, slope at 0, slope at 1.
_HERMITE = np.array(
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [-3.0, 3.0, -2.0, -1.0],
        [2.0, -2.0, 1.0, 1.0],
    ]
)


@dataclass(frozen=True)
class BicubicPatch(ParametricSurface):
    """Bicubic patch f(u, v) = sum_{i,j=0..3} a_ij u^i v^j, (u, v) in [0, 1]^2.

    ``coeffs`` has shape (4, 4, 3): ``coeffs[i, j]`` is the vector a_ij (m).
    Outside [0, 1]^2 the polynomial is evaluated as is (extrapolation).
    """

    coeffs: Vec

    def __post_init__(self) -> None:
        a = np.asarray(self.coeffs, dtype=float)
        if a.shape != (4, 4, 3) or not np.all(np.isfinite(a)):
            raise ParameterError(
                "BicubicPatch.coeffs [m]", f"array of shape {a.shape}", "finite, shape (4, 4, 3)"
            )
        a = a.copy()
        a.setflags(write=False)
        object.__setattr__(self, "coeffs", a)

    @classmethod
    def from_hermite(
        cls,
        corners: ArrayLike,
        tangents_u: ArrayLike,
        tangents_v: ArrayLike,
        twists: ArrayLike | None = None,
    ) -> BicubicPatch:
        """Patch from corner data (Mortenson's Hermite form).

        Each argument has shape (2, 2, 3); index [i, j] is the corner (u, v) = (i, j):
        ``corners`` f, ``tangents_u`` f_u, ``tangents_v`` f_v, ``twists`` f_uv
        (zero if None: the Ferguson patch).
        """
        P = np.asarray(corners, dtype=float)
        Pu = np.asarray(tangents_u, dtype=float)
        Pv = np.asarray(tangents_v, dtype=float)
        Puv = np.zeros_like(P) if twists is None else np.asarray(twists, dtype=float)
        for nm, arr in (("corners", P), ("tangents_u", Pu), ("tangents_v", Pv), ("twists", Puv)):
            if arr.shape != (2, 2, 3) or not np.all(np.isfinite(arr)):
                raise ParameterError(f"BicubicPatch.{nm}", f"shape {arr.shape}", "finite (2, 2, 3)")
        B = np.empty((4, 4, 3))
        B[:2, :2] = P
        B[:2, 2:] = Pv
        B[2:, :2] = Pu
        B[2:, 2:] = Puv
        A = np.einsum("ia,abk,jb->ijk", _HERMITE, B, _HERMITE)
        return cls(A)

    @classmethod
    def height_patch(
        cls,
        size_x: float,
        size_y: float,
        heights: ArrayLike,
        slopes_x: ArrayLike | None = None,
        slopes_y: ArrayLike | None = None,
    ) -> BicubicPatch:
        """A terrain patch over [0, size_x] x [0, size_y] (m) from corner heights.

        x = size_x u and y = size_y v exactly (Hermite reproduces linear data);
        ``heights[i, j]`` (m) and ``slopes_x/y[i, j]`` (dz/dx, dz/dy, 1) at corner
        (u, v) = (i, j). The patch parameters are then ground (x, y) / size.
        """
        Lx = require_positive("size_x [m]", size_x)
        Ly = require_positive("size_y [m]", size_y)
        H = np.asarray(heights, dtype=float).reshape(2, 2)
        Sx = np.zeros((2, 2)) if slopes_x is None else np.asarray(slopes_x, float).reshape(2, 2)
        Sy = np.zeros((2, 2)) if slopes_y is None else np.asarray(slopes_y, float).reshape(2, 2)
        P = np.zeros((2, 2, 3))
        Pu = np.zeros((2, 2, 3))
        Pv = np.zeros((2, 2, 3))
        for i in range(2):
            for j in range(2):
                P[i, j] = (Lx * i, Ly * j, H[i, j])
                Pu[i, j] = (Lx, 0.0, Lx * Sx[i, j])
                Pv[i, j] = (0.0, Ly, Ly * Sy[i, j])
        return cls.from_hermite(P, Pu, Pv)

    def partials(self, u: float, v: float) -> Partials:
        U = np.array([1.0, u, u * u, u**3])
        dU = np.array([0.0, 1.0, 2 * u, 3 * u * u])
        ddU = np.array([0.0, 0.0, 2.0, 6 * u])
        V = np.array([1.0, v, v * v, v**3])
        dV = np.array([0.0, 1.0, 2 * v, 3 * v * v])
        ddV = np.array([0.0, 0.0, 2.0, 6 * v])
        A = self.coeffs

        def ev(a: Vec, b: Vec) -> Vec:
            return np.einsum("i,ijk,j->k", a, A, b)

        return Partials(ev(U, V), ev(dU, V), ev(U, dV), ev(ddU, V), ev(dU, dV), ev(U, ddV))


class GraphSurface(ParametricSurface):
    """Terrain as a graph f(u, v) = (u, v, h(u, v)): u, v are ground x, y of {0} (m).

    Subclasses implement :meth:`height_partials` and set ``bounds`` =
    (x_min, x_max, y_min, y_max) (m), the domain where h is valid (use
    +-inf for an unbounded one). The normal points up (+z).
    """

    #: (x_min, x_max, y_min, y_max) (m); subclasses set it (a dataclass field).
    bounds: tuple[float, float, float, float]

    @abstractmethod
    def height_partials(self, x: float, y: float) -> HeightPartials:
        """Return (h, h_x, h_y, h_xx, h_xy, h_yy) at ground point (x, y) (m, 1, 1/m)."""

    def height(self, x: float, y: float) -> float:
        """Elevation h(x, y) (m)."""
        return self.height_partials(x, y)[0]

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """True when (x, y) lies inside ``bounds`` shrunk by ``margin`` (m)."""
        x0, x1, y0, y1 = self.bounds
        return (x0 + margin <= x <= x1 - margin) and (y0 + margin <= y <= y1 - margin)

    def point(self, u: float, v: float) -> Vec:
        """Surface point (u, v, h(u, v)) (m): the height alone."""
        return np.array([u, v, self.height(u, v)], dtype=float)

    def frame_and_forms(self, u: float, v: float) -> tuple[Partials, Vec, Forms]:
        """Partials, frame and forms of the graph in closed form (scalar code; equal to the
        generic :meth:`ParametricSurface.frame_and_forms` to rounding, tested).

        With f_u = (1, 0, h_u), f_v = (0, 1, h_v): |f_u| = a = sqrt(1 + h_u^2),
        |f_u x f_v| = w = sqrt(1 + h_u^2 + h_v^2), n = (-h_u, -h_v, 1)/w, x = f_u/a,
        y = n x x = (-h_u h_v, a^2, h_v)/(a w); M = [[a, h_u h_v/a], [0, w/a]];
        II = (h_uu, h_uv, h_vv)/w.
        """
        h, hu, hv, huu, huv, hvv = self.height_partials(u, v)
        a = math.sqrt(1.0 + hu * hu)
        w = math.sqrt(1.0 + hu * hu + hv * hv)
        aw = a * w
        E = np.array(
            [[1.0 / a, -hu * hv / aw, -hu / w], [0.0, a / w, -hv / w], [hu / a, hv / aw, 1.0 / w]]
        )
        m01, m11 = hu * hv / a, w / a
        # M^-1 = [[i00, i01], [0, i11]]
        i00, i01, i11 = 1.0 / a, -m01 / (a * m11), 1.0 / m11
        L, Mm, N = huu / w, huv / w, hvv / w
        k01 = -i00 * (L * i01 + Mm * i11)
        # T = [y . f_uu, y . f_uv] / |f_u| M^-1, y . f_uu = y_z h_uu, y_z = h_v / (a w)
        yz = hv / aw
        t0, t1 = yz * huu / a, yz * huv / a
        # M, K, T as views of one array (one allocation)
        k11 = -(i01 * i01 * L + 2.0 * i01 * i11 * Mm + i11 * i11 * N)
        forms = np.array([[a, m01], [0.0, m11], [-i00 * i00 * L, k01], [k01, k11],
                          [t0 * i00, t0 * i01 + t1 * i11]])
        M, K, T = forms[0:2], forms[2:4], forms[4:5]
        rows = np.array(
            [[u, v, h], [1.0, 0.0, hu], [0.0, 1.0, hv], [0.0, 0.0, huu], [0.0, 0.0, huv],
             [0.0, 0.0, hvv]], dtype=float,
        )
        return Partials(*rows), E, Forms(M, K, T)

    def partials(self, u: float, v: float) -> Partials:
        h, hu, hv, huu, huv, hvv = self.height_partials(u, v)
        return Partials(
            np.array([u, v, h]),
            np.array([1.0, 0.0, hu]),
            np.array([0.0, 1.0, hv]),
            np.array([0.0, 0.0, huu]),
            np.array([0.0, 0.0, huv]),
            np.array([0.0, 0.0, hvv]),
        )
