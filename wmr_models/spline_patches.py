"""Scalar evaluation of a tensor-product B-spline as polynomial patches (the terrain's hot path).

A scipy/FITPACK bivariate spline of degrees (kx, ky) is, on each cell
[x_a, x_a+1] x [y_b, y_b+1] between distinct knots, one polynomial
h(x, y) = sum_ij A_ij s^i r^j in the offsets s = x - xm_a, r = y - ym_b from the
cell's centre. :class:`SplinePatches` holds the knots and coefficients of such a
spline (what :meth:`scipy.interpolate.BivariateSpline.get_knots` and
``get_coeffs`` return), converts a cell to its A (a (kx+1) x (ky+1) table) the
first time a point falls in it, and evaluates h and its first and second partials
with Horner's rule in plain Python floats: about twenty times cheaper than six
``BivariateSpline.ev`` calls per point, and equal to them to rounding (tested
against scipy to 1e-12).

Conversion: the nonzero basis functions of a cell are polynomials of degree k;
their Taylor coefficients at the cell's centre, B_l^(m)(xm) / m!, come from
:class:`scipy.interpolate.BSpline` (all cells of an axis at once, at
construction), and A = P_x C_block P_y^T with C_block the (kx+1) x (ky+1)
spline coefficients acting on the cell. Points outside the knot span are clamped
to it, as FITPACK's evaluation does.
"""

from __future__ import annotations

import math
from bisect import bisect_right

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import interpolate

__all__ = ["SplinePatches"]

Arr = NDArray[np.float64]


def _axis_tables(t: Arr, k: int) -> tuple[list[float], list[float], list[int], Arr]:
    """(breaks, centres, first basis index, Taylor tables (cells, k+1 powers, k+1 basis))."""
    n = t.size - k - 1
    lo, hi = float(t[k]), float(t[n])
    breaks = [float(b) for b in np.unique(t[k : n + 1])]
    if len(breaks) < 2 or breaks[0] != lo or breaks[-1] != hi:
        raise ValueError(f"knot vector has an empty span [{lo}, {hi}]")
    centres = [0.5 * (a + b) for a, b in zip(breaks[:-1], breaks[1:], strict=True)]
    # span index l of each cell: t[l] <= x < t[l + 1]; basis functions l - k .. l act there
    first = [int(np.searchsorted(t, c, side="right")) - 1 - k for c in centres]
    basis = interpolate.BSpline(t, np.eye(n), k, extrapolate=False)
    xc = np.asarray(centres)
    tab = np.empty((len(centres), k + 1, k + 1))
    for m in range(k + 1):
        vals = basis(xc, nu=m) / math.factorial(m)  # (cells, n)
        for a, f in enumerate(first):
            tab[a, m] = vals[a, f : f + k + 1]
    return breaks, centres, first, tab


class SplinePatches:
    """h, h_x, h_y, h_xx, h_xy, h_yy of a tensor-product spline at one point, in scalar code.

    ``tx``, ``ty``: full knot vectors (FITPACK's, boundary knots repeated k + 1
    times); ``coeffs``: the (len(tx) - kx - 1) * (len(ty) - ky - 1) coefficients,
    x-major (``BivariateSpline.get_coeffs()``); ``kx``, ``ky``: degrees.
    """

    __slots__ = ("_bx", "_by", "_mx", "_my", "_fx", "_fy", "_tx", "_ty", "_C", "_cells",
                 "_x0", "_x1", "_y0", "_y1", "_kx", "_ky")

    def __init__(self, tx: ArrayLike, ty: ArrayLike, coeffs: ArrayLike, kx: int, ky: int) -> None:
        tx, ty = np.asarray(tx, dtype=float), np.asarray(ty, dtype=float)
        kx, ky = int(kx), int(ky)
        nx, ny = tx.size - kx - 1, ty.size - ky - 1
        self._C = np.asarray(coeffs, dtype=float).reshape(nx, ny)
        self._kx, self._ky = kx, ky
        self._bx, self._mx, self._fx, self._tx = _axis_tables(tx, kx)
        self._by, self._my, self._fy, self._ty = _axis_tables(ty, ky)
        self._x0, self._x1 = self._bx[0], self._bx[-1]
        self._y0, self._y1 = self._by[0], self._by[-1]
        self._cells: dict[tuple[int, int], tuple[tuple[float, ...], ...]] = {}

    @classmethod
    def from_spline(cls, spline: interpolate.BivariateSpline) -> SplinePatches:
        """From a fitted scipy :class:`~scipy.interpolate.BivariateSpline`."""
        tx, ty = spline.get_knots()  # full knot vectors, boundary knots repeated k + 1 times
        kx, ky = spline.degrees
        return cls(tx, ty, spline.get_coeffs(), kx, ky)

    def _cell(self, a: int, b: int) -> tuple[tuple[float, ...], ...]:
        fx, fy = self._fx[a], self._fy[b]
        block = self._C[fx : fx + self._kx + 1, fy : fy + self._ky + 1]
        A = self._tx[a] @ block @ self._ty[b].T
        cell = tuple(tuple(float(v) for v in row) for row in A)
        self._cells[(a, b)] = cell
        return cell

    def partials(self, x: float, y: float) -> tuple[float, float, float, float, float, float]:
        """(h, h_x, h_y, h_xx, h_xy, h_yy) at (x, y), clamped to the knot span."""
        x = self._x0 if x < self._x0 else (self._x1 if x > self._x1 else x)
        y = self._y0 if y < self._y0 else (self._y1 if y > self._y1 else y)
        a = min(bisect_right(self._bx, x) - 1, len(self._mx) - 1)
        b = min(bisect_right(self._by, y) - 1, len(self._my) - 1)
        cell = self._cells.get((a, b)) or self._cell(a, b)
        s, r = x - self._mx[a], y - self._my[b]
        # per power of s: the polynomial in r, its r-derivative and half its second
        c0, c1, c2 = [], [], []
        for row in cell:
            p0, p1, p2 = row[-1], 0.0, 0.0
            for c in row[-2::-1]:
                p2 = p2 * r + p1
                p1 = p1 * r + p0
                p0 = p0 * r + c
            c0.append(p0)
            c1.append(p1)
            c2.append(p2)
        h, hx, hxx = c0[-1], 0.0, 0.0
        hy, hxy = c1[-1], 0.0
        hyy = c2[-1]
        for i in range(len(cell) - 2, -1, -1):
            hxx = hxx * s + hx
            hx = hx * s + h
            h = h * s + c0[i]
            hxy = hxy * s + hy
            hy = hy * s + c1[i]
            hyy = hyy * s + c2[i]
        return h, hx, hy, 2.0 * hxx, hxy, 2.0 * hyy

    def height(self, x: float, y: float) -> float:
        """h(x, y) alone (clamped like :meth:`partials`)."""
        x = self._x0 if x < self._x0 else (self._x1 if x > self._x1 else x)
        y = self._y0 if y < self._y0 else (self._y1 if y > self._y1 else y)
        a = min(bisect_right(self._bx, x) - 1, len(self._mx) - 1)
        b = min(bisect_right(self._by, y) - 1, len(self._my) - 1)
        cell = self._cells.get((a, b)) or self._cell(a, b)
        s, r = x - self._mx[a], y - self._my[b]
        h = 0.0
        for row in reversed(cell):
            p = 0.0
            for c in reversed(row):
                p = p * r + c
            h = h * s + p
        return h
