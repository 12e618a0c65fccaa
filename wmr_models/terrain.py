r"""Uneven terrain: elevation data, synthetic terrain and B-spline terrain surfaces.

A terrain is a :class:`~wmr_models.surfaces.GraphSurface`
f(u, v) = (u, v, h(u, v)): the parameters (u_g, v_g) are the ground x, y of
{0}, as in the lecture's transform {0} -> {1}. The elevation h is a tensor
product B-spline fitted with scipy (FITPACK):

- gridded data: :class:`scipy.interpolate.RectBivariateSpline` (interpolating
  when ``smoothing = 0``);
- scattered data: a least-squares :class:`scipy.interpolate.LSQBivariateSpline`
  on evenly spaced interior knots (default), or
  :class:`scipy.interpolate.SmoothBivariateSpline` when ``smoothing`` is given.

Modelling choices
-----------------
* Degree 5 by default (C4 surface, so curvature and torsion forms are C2 and
  the contact ODE right-hand side is smooth); degree 4 is the lowest allowed
  (C3), as asked by the lecture's need for smooth curvature.
* Outside the data's bounding box the spline is not evaluated:
  :class:`OutOfTerrainError` is raised. Simulations stop with a terminal event
  before the contact point reaches the edge.
* Elevation files (read by :func:`load_elevation`, and through it by
  :func:`load_terrain`, ``wmr-cases --set terrain=FILE`` and the FMUs'
  ``terrain`` parameter); ``#`` starts a comment line, blank lines are skipped:

  - **grid CSV** (the format to write by hand, from a spreadsheet or a DEM
    export): the first line is a label cell (anything, e.g. ``y\x``, or
    empty) followed by the x coordinates (m, strictly increasing); every
    further line is a y coordinate (m, strictly increasing down the file)
    followed by the heights z (m) at those x::

        y\x, 0,    1,    2,    3,    4
        0,   0.00, 0.00, 0.00, 0.00, 0.00
        1,   0.05, 0.05, 0.05, 0.05, 0.05
        ...

  - **point CSV** (what :func:`save_elevation` writes): a header ``x,y,z``
    (optional) and one point x, y, z (m) per line; points that fill a
    rectangular grid are fitted as a grid, others as scattered data;
  - ``.npy``: an (N, 3) array of points; ``.npz``: arrays ``x`` (nx,),
    ``y`` (ny,), ``z`` (nx, ny), a grid (z[i, j] at (x[i], y[j])).

  A degree-k spline needs at least k + 1 grid lines per axis (6 for the
  default degree 5).
* Built-in terrains (:data:`BUILTIN_TERRAINS`, :func:`builtin_terrain`): the
  terrains of the ``wmr3-stability-*`` cases, with shape parameters
  ``terrain_*`` (:data:`TERRAIN_PARAMETERS`).
* Synthetic terrain: a seeded sum of random cosine modes with wavelengths in
  [wavelength_min, 3 wavelength_min], scaled to a given peak amplitude, plus an
  optional constant slope. Its curvature is at most about
  amplitude (2 pi / wavelength_min)^2 (1/m), which must stay well below the
  wheel's 1/(r1 + r2) for the contact equations to stay regular.
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import interpolate

from wmr_models.elevation import (
    ElevationData,
    load_elevation,
    save_elevation,
    synthetic_elevation,
)
from wmr_models.errors import ParameterError, WMRError
from wmr_models.spline_patches import SplinePatches
from wmr_models.surfaces import GraphSurface, HeightPartials, Plane, Surface

__all__ = [
    "BUILTIN_TERRAINS",
    "TERRAIN_PARAMETERS",
    "BSplineTerrain",
    "ElevationData",
    "OutOfTerrainError",
    "SinusoidTerrain",
    "TerrainFileError",
    "builtin_terrain",
    "hills_terrain",
    "lecture_like_terrain",
    "load_elevation",
    "load_terrain",
    "save_elevation",
    "synthetic_elevation",
]

Arr = NDArray[np.float64]


class OutOfTerrainError(WMRError, ValueError):
    """A terrain was evaluated outside the domain of its elevation data."""


class TerrainFileError(WMRError, ValueError):
    """An elevation file is missing or malformed; the message names the file and the problem."""

    def __init__(self, path: str | Path, problem: str) -> None:
        self.path = str(path)
        self.problem = problem
        text = str(path)
        shown = text if len(text) <= 200 else f"{text[:200]}... ({len(text)} characters)"
        super().__init__(f"terrain file {shown!r}: {problem}")


@dataclass(frozen=True)
class BSplineTerrain(GraphSurface):
    """Terrain h(x, y) given by a scipy tensor-product B-spline (degree kx = ky).

    Build with :meth:`fit`, :meth:`from_grid` or :meth:`from_scattered`.
    ``spline`` is any :class:`scipy.interpolate.BivariateSpline`;
    ``bounds`` (m) is the data's bounding box. scipy fits the spline and stays the
    reference; points are evaluated from its knots and coefficients in scalar code
    (:class:`~wmr_models.spline_patches.SplinePatches`, equal to ``spline.ev`` to
    rounding).
    """

    spline: interpolate.BivariateSpline
    bounds: tuple[float, float, float, float]
    degree: int

    def __post_init__(self) -> None:
        if self.degree < 4:
            raise ParameterError("BSplineTerrain.degree", self.degree, ">= 4 (C3 or better)")
        object.__setattr__(self, "_patches", SplinePatches.from_spline(self.spline))

    @classmethod
    def fit(
        cls, data: ElevationData, degree: int = 5, smoothing: float | None = None
    ) -> BSplineTerrain:
        """Fit gridded or scattered :class:`ElevationData` (dispatches on ``data.gridded``)."""
        if data.gridded:
            return cls.from_grid(data.x, data.y, data.z, degree, smoothing or 0.0)
        return cls.from_scattered(data.x, data.y, data.z, degree, smoothing)

    @classmethod
    def from_grid(
        cls, x: ArrayLike, y: ArrayLike, z: ArrayLike, degree: int = 5, smoothing: float = 0.0
    ) -> BSplineTerrain:
        """Interpolating (smoothing = 0) or smoothing spline on a rectangular grid."""
        k = _check_degree(degree)
        d = ElevationData(x, y, z, gridded=True)
        if d.x.size < k + 1 or d.y.size < k + 1:
            raise ParameterError(
                "elevation grid size",
                (d.x.size, d.y.size),
                f">= {k + 1} samples per axis for a degree-{k} spline",
            )
        s = float(smoothing)
        if not (math.isfinite(s) and s >= 0):
            raise ParameterError("smoothing [m^2]", smoothing, ">= 0")
        spl = interpolate.RectBivariateSpline(d.x, d.y, d.z, kx=k, ky=k, s=s)
        return cls(spl, d.bounds, k)

    @classmethod
    def from_scattered(
        cls,
        x: ArrayLike,
        y: ArrayLike,
        z: ArrayLike,
        degree: int = 4,
        smoothing: float | None = None,
        n_knots: tuple[int, int] | None = None,
    ) -> BSplineTerrain:
        """Spline through scattered samples.

        ``smoothing`` None: least-squares fit on ``n_knots`` evenly spaced
        interior knots per axis (default about sqrt(N)/4, at least 1).
        Otherwise :class:`~scipy.interpolate.SmoothBivariateSpline` with s = smoothing.
        FITPACK warnings (rank deficiency, bad knots) become a ParameterError.
        """
        k = _check_degree(degree)
        d = ElevationData(x, y, z, gridded=False)
        need = (k + 1) ** 2
        if d.x.size < need:
            raise ParameterError(
                "number of scattered elevation samples",
                d.x.size,
                f">= {need} for a degree-{k} spline",
            )
        x0, x1, y0, y1 = d.bounds
        bbox = [x0, x1, y0, y1]
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            try:
                if smoothing is not None:
                    spl = interpolate.SmoothBivariateSpline(
                        d.x, d.y, d.z, kx=k, ky=k, s=float(smoothing), bbox=bbox
                    )
                else:
                    if n_knots is None:
                        m = max(1, int(math.sqrt(d.x.size) / 4))
                        n_knots = (m, m)
                    tx = np.linspace(x0, x1, int(n_knots[0]) + 2)[1:-1]
                    ty = np.linspace(y0, y1, int(n_knots[1]) + 2)[1:-1]
                    spl = interpolate.LSQBivariateSpline(
                        d.x, d.y, d.z, tx, ty, kx=k, ky=k, bbox=bbox
                    )
            except (UserWarning, RuntimeWarning, ValueError) as exc:
                raise ParameterError(
                    "scattered elevation fit",
                    f"{d.x.size} samples",
                    "well-posed for FITPACK",
                    f"{exc}; use fewer knots, more samples or a larger smoothing",
                ) from exc
        return cls(spl, (x0, x1, y0, y1), k)

    def _check_inside(self, x: float, y: float) -> None:
        x0, x1, y0, y1 = self.bounds
        tol = 1e-9 * max(1.0, x1 - x0, y1 - y0)
        if not (x0 - tol <= x <= x1 + tol and y0 - tol <= y <= y1 + tol):
            raise OutOfTerrainError(
                f"terrain evaluated at (x, y) = ({x:.6g}, {y:.6g}) m, outside its data domain "
                f"[{x0:g}, {x1:g}] x [{y0:g}, {y1:g}] m"
            )

    def height_partials(self, x: float, y: float) -> HeightPartials:
        x, y = float(x), float(y)
        self._check_inside(x, y)
        return self._patches.partials(x, y)

    def height(self, x: float, y: float) -> float:
        x, y = float(x), float(y)
        self._check_inside(x, y)
        return self._patches.height(x, y)


def _check_degree(degree: int) -> int:
    k = int(degree)
    if k != degree or not 4 <= k <= 5:
        raise ParameterError(
            "B-spline degree", degree, "4 or 5", "degree >= 4 gives C3; FITPACK allows at most 5"
        )
    return k


@dataclass(frozen=True)
class SinusoidTerrain(GraphSurface):
    """Analytic terrain h = z0 + sx x + sy y + a sin(kx x) cos(ky y) (m), for tests.

    kx, ky in rad/m; unbounded domain.
    """

    amplitude: float = 0.1
    kx: float = 1.0
    ky: float = 1.0
    slope_x: float = 0.0
    slope_y: float = 0.0
    z0: float = 0.0
    bounds: tuple[float, float, float, float] = (-math.inf, math.inf, -math.inf, math.inf)

    def height_partials(self, x: float, y: float) -> HeightPartials:
        a, kx, ky = self.amplitude, self.kx, self.ky
        sx, cx, sy, cy = math.sin(kx * x), math.cos(kx * x), math.sin(ky * y), math.cos(ky * y)
        return (
            self.z0 + self.slope_x * x + self.slope_y * y + a * sx * cy,
            self.slope_x + a * kx * cx * cy,
            self.slope_y - a * ky * sx * sy,
            -a * kx * kx * sx * cy,
            -a * kx * ky * cx * sy,
            -a * ky * ky * sx * cy,
        )


@dataclass(frozen=True)
class TwoPlanesTerrain(GraphSurface):
    """Level ground for y << y0 meeting a plane rising along +y at ``slope`` (rad).

    h = tan(slope) w softplus((y - y0) / w): the two planes joined by a smooth
    (C-infinity) transition of width ``blend`` = w (m); curvature at most
    tan(slope) / (4 w) (1/m). Unbounded domain.
    """

    slope: float = 0.1
    y0: float = 2.0
    blend: float = 0.5
    bounds: tuple[float, float, float, float] = (-math.inf, math.inf, -math.inf, math.inf)

    def height_partials(self, x: float, y: float) -> HeightPartials:
        m, w = math.tan(self.slope), self.blend
        s = (y - self.y0) / w
        sig = 0.5 * (1.0 + math.tanh(0.5 * s))  # logistic, overflow-free
        softplus = max(s, 0.0) + math.log1p(math.exp(-abs(s)))
        return (m * w * softplus, 0.0, m * sig, 0.0, 0.0, m * sig * (1.0 - sig) / w)


def lecture_like_terrain(seed: int = 3) -> BSplineTerrain:
    """Seeded smooth uneven terrain on [0, 8] x [-1, 8] m, base height 1.9 m, degree-5 B-spline."""
    d = synthetic_elevation(
        seed, extent=(0.0, 8.0, -1.0, 8.0), shape=(37, 37), amplitude=0.15, wavelength_min=3.0
    )
    return BSplineTerrain.fit(ElevationData(d.x, d.y, d.z + 1.9, gridded=True), degree=5)


def hills_terrain(hills: Sequence[tuple[float, float, float, float]]) -> BSplineTerrain:
    """Flat ground with Gaussian hills (x0, y0, height, sigma) (m), degree-5 B-spline on
    [-2, 4] x [-1, 12] m."""
    x = np.linspace(-2.0, 4.0, 61)
    y = np.linspace(-1.0, 12.0, 131)
    X, Y = np.meshgrid(x, y, indexing="ij")
    Z = np.zeros_like(X)
    for x0, y0, h, s in hills:
        Z += h * np.exp(-((X - x0) ** 2 + (Y - y0) ** 2) / (2 * s * s))
    return BSplineTerrain.fit(ElevationData(x, y, Z, gridded=True), degree=5)


#: shape parameters of each built-in terrain with their defaults (SI: m, rad; seed a number)
TERRAIN_PARAMETERS: dict[str, dict[str, float]] = {
    "plane": {},
    "incline": {"terrain_slope": 0.1},
    "two-planes": {"terrain_slope": 0.1, "terrain_y0": 2.0, "terrain_blend": 0.5},
    "bump": {
        "terrain_bump_x": 0.6,
        "terrain_bump_y": 1.5,
        "terrain_bump_height": 0.1,
        "terrain_bump_sigma": 0.35,
    },
    "two-hills": {"terrain_hill1": 0.2, "terrain_hill2": 0.6},
    "lecture": {"terrain_seed": 3.0},
}
#: names accepted by :func:`builtin_terrain` and :func:`load_terrain`
BUILTIN_TERRAINS: tuple[str, ...] = tuple(TERRAIN_PARAMETERS)


def builtin_terrain(name: str, params: Mapping[str, float] | None = None) -> Surface:
    """The built-in terrain ``name`` (:data:`BUILTIN_TERRAINS`), shape parameters from
    ``params`` (missing ones take :data:`TERRAIN_PARAMETERS`' defaults, others are ignored).

    ``plane``: z = 0; ``incline``: a plane rising along +y at ``terrain_slope``
    (the ``wmr3-stability-incline`` case); ``two-planes``: level, then rising
    (:class:`TwoPlanesTerrain`); ``bump``: one Gaussian hill (the obstacle case);
    ``two-hills``: two Gaussian hills at x = 0.7 m, y = 3 and 6.5 m (the uneven
    case); ``lecture``: seeded synthetic terrain (the dynamics and kinematics cases).
    """
    if name not in TERRAIN_PARAMETERS:
        raise ParameterError(
            "terrain", name, f"a built-in name ({', '.join(BUILTIN_TERRAINS)}) or a file"
        )
    p = {**TERRAIN_PARAMETERS[name], **{k: float(v) for k, v in (params or {}).items()}}
    for k in TERRAIN_PARAMETERS[name]:
        if not math.isfinite(p[k]):
            raise ParameterError(k, p[k], "a finite number")
    if name == "plane":
        return Plane()
    if name == "incline":
        return SinusoidTerrain(amplitude=0.0, slope_y=math.tan(p["terrain_slope"]))
    if name == "two-planes":
        if not p["terrain_blend"] > 0:
            raise ParameterError("terrain_blend [m]", p["terrain_blend"], "> 0")
        return TwoPlanesTerrain(p["terrain_slope"], p["terrain_y0"], p["terrain_blend"])
    if name == "bump":
        if not p["terrain_bump_sigma"] > 0:
            raise ParameterError("terrain_bump_sigma [m]", p["terrain_bump_sigma"], "> 0")
        keys = ("terrain_bump_x", "terrain_bump_y", "terrain_bump_height", "terrain_bump_sigma")
        return hills_terrain([tuple(p[k] for k in keys)])
    if name == "two-hills":
        return hills_terrain(
            [(0.7, 3.0, p["terrain_hill1"], 0.5), (0.7, 6.5, p["terrain_hill2"], 0.6)]
        )
    seed = p["terrain_seed"]
    if seed != int(seed) or seed < 0:
        raise ParameterError("terrain_seed", seed, "a whole number >= 0")
    return lecture_like_terrain(int(seed))


def _within(base: Path, rel: Path) -> Path | None:
    """``base / rel`` if it exists as a file and does not leave ``base`` (links resolved)."""
    root = base.resolve()
    target = (root / rel).resolve()
    if (target == root or root in target.parents) and target.is_file():
        return target
    return None


def _find_file(spec: str, search: Sequence[str | Path]) -> Path:
    """The file ``spec``: absolute as given; relative inside a ``search`` folder (an FMU's
    ``resources/``, links and ``..`` may not lead out of it), then in the working folder
    (with ``search``, i.e. from an FMU, ``..`` may not climb out of it). Messages show
    ``spec`` as given, never the search folders (an FMU's temporary extraction folder)."""
    p = Path(spec).expanduser()
    if p.is_absolute():
        if p.is_file():
            return p
        raise TerrainFileError(spec, "no such file; give an existing elevation file or a "
                                     f"built-in terrain name ({', '.join(BUILTIN_TERRAINS)})")
    if search and ".." in Path(os.path.normpath(p)).parts:
        raise TerrainFileError(spec, "a relative terrain path may not climb out of the FMU's "
                                     "resources or the working folder with '..'; give a path "
                                     "inside them or an absolute path")
    for d in search:
        found = _within(Path(d), p)
        if found is not None:
            return found
    if p.is_file():
        return p
    where = "the FMU's resources/ nor " if search else ""
    raise TerrainFileError(spec, f"no such file in {where}the working folder {Path.cwd()}; "
                                 "give an existing elevation file or a built-in terrain name "
                                 f"({', '.join(BUILTIN_TERRAINS)})")


def load_terrain(
    spec: str,
    params: Mapping[str, float] | None = None,
    search: Sequence[str | Path] = (),
    degree: int = 5,
) -> Surface:
    """The terrain named by ``spec``: a built-in name or the path of an elevation file.

    Built-in names and their ``terrain_*`` parameters: :func:`builtin_terrain`.
    A file (formats in the module docstring) is fitted with an interpolating
    B-spline of ``degree`` (:meth:`BSplineTerrain.fit`); a relative path is
    looked up in each folder of ``search`` first (an FMU passes its
    ``resources/``), then relative to the working directory. Every problem
    with the file (missing, unreadable, wrong columns, non-monotonic grid,
    NaN, too few points for the degree) raises :class:`TerrainFileError`
    naming the file and the problem.
    """
    spec = str(spec).strip()
    if spec in TERRAIN_PARAMETERS:
        return builtin_terrain(spec, params)
    if not spec:
        raise ParameterError(
            "terrain", spec, f"a built-in name ({', '.join(BUILTIN_TERRAINS)}) or a file"
        )
    path = _find_file(spec, search)
    try:
        data = load_elevation(path)
        return BSplineTerrain.fit(data, degree=degree)
    except (ParameterError, OSError, UnicodeDecodeError, ValueError) as exc:
        raise TerrainFileError(spec, getattr(exc, "problem", None) or str(exc)) from None
