"""The terrain's scalar evaluation against scipy (the reference) and the generic forms.

:class:`~wmr_models.spline_patches.SplinePatches` evaluates the very polynomial
scipy's FITPACK evaluates (the same knots and coefficients, in a Taylor basis
per cell instead of de Boor's recursion), so the two may differ by rounding only:
the tolerance 1e-12 (relative to max(1, |value|)) is a few hundred ulps of the
terrains' heights and curvatures, and a wrong basis index, cell or derivative
order gives errors of the size of the values themselves.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmr_models.spline_patches import SplinePatches
from wmr_models.surfaces import ParametricSurface, Plane
from wmr_models.terrain import (
    BSplineTerrain,
    OutOfTerrainError,
    SinusoidTerrain,
    TwoPlanesTerrain,
    builtin_terrain,
    lecture_like_terrain,
    synthetic_elevation,
)

ORDERS = ((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2))


def _scattered_terrain(degree: int, smoothing: float | None) -> BSplineTerrain:
    rng = np.random.default_rng(7)
    x, y = rng.uniform(0.0, 4.0, 900), rng.uniform(-1.0, 3.0, 900)
    z = 0.1 * np.sin(1.3 * x) * np.cos(0.9 * y) + 0.02 * x
    return BSplineTerrain.from_scattered(x, y, z, degree=degree, smoothing=smoothing)


TERRAINS = {
    "two-hills (grid, degree 5)": lambda: builtin_terrain("two-hills"),
    "bump (grid, degree 5)": lambda: builtin_terrain("bump"),
    "lecture (grid, degree 5)": lecture_like_terrain,
    "grid, degree 4, smoothing": lambda: BSplineTerrain.fit(
        synthetic_elevation(2, shape=(23, 17)), degree=4, smoothing=1e-4
    ),
    "scattered least squares, degree 4": lambda: _scattered_terrain(4, None),
    "scattered smoothing, degree 5": lambda: _scattered_terrain(5, 0.05),
}


def _points(bounds: tuple[float, float, float, float], n: int = 400) -> list[tuple[float, float]]:
    x0, x1, y0, y1 = bounds
    rng = np.random.default_rng(11)
    pts = list(zip(rng.uniform(x0, x1, n), rng.uniform(y0, y1, n), strict=True))
    # corners, edges and the knot span's ends (the last cell is closed on the right)
    pts += [(x0, y0), (x1, y1), (x0, y1), (x1, y0), (0.5 * (x0 + x1), y1), (x1, 0.5 * (y0 + y1))]
    return [(float(a), float(b)) for a, b in pts]


@pytest.mark.parametrize("name", list(TERRAINS))
def test_scalar_spline_equals_scipy(name: str) -> None:
    ter = TERRAINS[name]()
    ev = ter.spline.ev
    worst = 0.0
    for x, y in _points(ter.bounds):
        ref = [float(ev(x, y, dx=i, dy=j)) for i, j in ORDERS]
        got = ter.height_partials(x, y)
        for r, g in zip(ref, got, strict=True):
            worst = max(worst, abs(g - r) / max(1.0, abs(r)))
        assert ter.height(x, y) == pytest.approx(ref[0], abs=1e-12)
    assert worst <= 1e-12, f"{name}: largest relative difference to scipy {worst:.3g}"


def test_scalar_spline_knots_of_the_knot_vectors() -> None:
    """At every distinct knot (cell boundaries) the value matches scipy's: the cell chosen
    there is the one on the right, as in FITPACK, and the polynomials join there."""
    ter = builtin_terrain("bump")
    tx, ty = ter.spline.get_knots()
    y = 0.37 * ty[0] + 0.63 * ty[-1]
    for x in np.unique(tx):
        for i, j in ORDERS:
            ref = float(ter.spline.ev(x, y, dx=i, dy=j))
            got = ter.height_partials(float(x), y)[ORDERS.index((i, j))]
            assert got == pytest.approx(ref, rel=1e-12, abs=1e-12)


def test_scalar_spline_clamps_like_fitpack_and_terrain_still_refuses_outside() -> None:
    ter = builtin_terrain("two-hills")
    x0, x1, y0, y1 = ter.bounds
    sp = SplinePatches.from_spline(ter.spline)
    for x, y in ((x1 + 0.3, 2.0), (x0 - 1.0, y1 + 2.0)):
        ref = [float(ter.spline.ev(x, y, dx=i, dy=j)) for i, j in ORDERS]
        assert sp.partials(x, y) == pytest.approx(ref, rel=1e-12, abs=1e-12)
    with pytest.raises(OutOfTerrainError, match="outside its data domain"):
        ter.height_partials(x1 + 1e-3, 2.0)
    with pytest.raises(OutOfTerrainError, match="outside its data domain"):
        ter.point(0.0, math.nan)


@pytest.mark.parametrize(
    "ter",
    [
        builtin_terrain("two-hills"),
        SinusoidTerrain(amplitude=0.2, kx=1.7, ky=0.8, slope_x=0.1, slope_y=-0.3),
        TwoPlanesTerrain(slope=0.3, y0=1.0, blend=0.4),
        Plane(e1=np.array([1.0, 0.2, 0.05]), e2=np.array([0.1, 1.0, 0.08])),
    ],
    ids=["bspline", "sinusoid", "two-planes", "skew plane"],
)
def test_graph_frame_and_forms_equal_the_generic_ones(ter) -> None:
    """The graphs' closed-form frame and forms (and the plane's kept ones) against the
    generic construction (ParametricSurface.frame_and_forms: cross products,
    M^-T II M^-1); rounding only."""
    rng = np.random.default_rng(3)
    for _ in range(50):
        x, y = float(rng.uniform(0.0, 3.5)), float(rng.uniform(0.0, 8.0))
        p, E, (M, K, T) = ter.frame_and_forms(x, y)
        p0, E0, (M0, K0, T0) = ParametricSurface.frame_and_forms(ter, x, y)
        for a, b in zip(p, p0, strict=True):
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-15)
        for a, b in ((E, E0), (M, M0), (K, K0), (T, T0)):
            assert a.shape == b.shape
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-13)
        np.testing.assert_allclose(ter.point(x, y), p0.f, rtol=0, atol=1e-15)
    E[:] = 0.0  # the arrays handed out are the caller's: changing them changes nothing kept
    np.testing.assert_allclose(ter.frame_and_forms(x, y)[1], E0, rtol=0, atol=1e-13)
