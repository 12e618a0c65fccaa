"""Elevation samples and their files (the data behind a B-spline terrain).

:class:`ElevationData` (gridded or scattered samples), :func:`load_elevation`
and :func:`save_elevation` (file formats: see :mod:`wmr_models.terrain`) and
:func:`synthetic_elevation` (seeded smooth uneven terrain). Re-exported by
:mod:`wmr_models.terrain`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wmr_models.elevation_files import ElevationFileError, read_elevation
from wmr_models.errors import ParameterError, require_positive

__all__ = ["ElevationData", "load_elevation", "save_elevation", "synthetic_elevation"]

Arr = NDArray[np.float64]


def _strictly_increasing(name: str, a: Arr) -> None:
    d = np.diff(a)
    if np.any(d <= 0):
        i = int(np.argmax(d <= 0))
        raise ParameterError(
            name,
            f"... {a[i]!r}, {a[i + 1]!r} ... (index {i})",
            "strictly increasing",
            "sort the grid and remove duplicate coordinates",
        )


@dataclass(frozen=True)
class ElevationData:
    """Measured or synthetic elevation samples (m).

    Gridded: ``x`` (nx,), ``y`` (ny,) strictly increasing, ``z`` (nx, ny) with
    z[i, j] at (x[i], y[j]). Scattered: ``x``, ``y``, ``z`` all shape (N,).
    """

    x: Arr
    y: Arr
    z: Arr
    gridded: bool

    def __post_init__(self) -> None:
        x = np.asarray(self.x, dtype=float)
        y = np.asarray(self.y, dtype=float)
        z = np.asarray(self.z, dtype=float)
        for nm, a in (("x", x), ("y", y), ("z", z)):
            bad = ~np.isfinite(a)
            if np.any(bad):
                idx = tuple(int(i) for i in np.argwhere(bad)[0])
                raise ParameterError(
                    f"ElevationData.{nm} [m]",
                    f"{a[idx]!r} at index {idx}",
                    "finite everywhere",
                    "fill or drop missing samples (NaN/inf) before fitting",
                )
        if self.gridded:
            if x.ndim != 1 or y.ndim != 1 or z.shape != (x.size, y.size):
                raise ParameterError(
                    "ElevationData shapes",
                    f"x {x.shape}, y {y.shape}, z {z.shape}",
                    "x (nx,), y (ny,), z (nx, ny)",
                )
            if x.size < 2 or y.size < 2:
                raise ParameterError(
                    "ElevationData grid size", (x.size, y.size), "at least 2 x 2 (see fit degree)"
                )
            _strictly_increasing("ElevationData.x [m]", x)
            _strictly_increasing("ElevationData.y [m]", y)
        else:
            if not (x.ndim == y.ndim == z.ndim == 1 and x.size == y.size == z.size):
                raise ParameterError(
                    "ElevationData shapes",
                    f"x {x.shape}, y {y.shape}, z {z.shape}",
                    "three 1-D arrays of equal length",
                )
            if np.ptp(x) <= 0 or np.ptp(y) <= 0:
                raise ParameterError("ElevationData extent", (np.ptp(x), np.ptp(y)), "> 0 in x, y")
        for nm, a in (("x", x), ("y", y), ("z", z)):
            a = a.copy()
            a.setflags(write=False)
            object.__setattr__(self, nm, a)

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) of the samples (m)."""
        return (float(self.x.min()), float(self.x.max()), float(self.y.min()), float(self.y.max()))

    def points(self) -> Arr:
        """All samples as an (N, 3) array of x, y, z (m)."""
        if self.gridded:
            X, Y = np.meshgrid(self.x, self.y, indexing="ij")
            return np.column_stack((X.ravel(), Y.ravel(), self.z.ravel()))
        return np.column_stack((self.x, self.y, self.z))

    @classmethod
    def from_points(cls, pts: ArrayLike) -> ElevationData:
        """From an (N, 3) array; rows that fill a rectangular grid become gridded data."""
        P = np.asarray(pts, dtype=float)
        if P.ndim != 2 or P.shape[1] != 3:
            raise ParameterError("elevation points", f"shape {P.shape}", "an (N, 3) array x, y, z")
        if not np.all(np.isfinite(P)):
            r = int(np.argwhere(~np.isfinite(P))[0, 0])
            raise ParameterError(
                "elevation points", f"row {r}: {P[r].tolist()}", "finite x, y, z in every row"
            )
        xs, ys = np.unique(P[:, 0]), np.unique(P[:, 1])
        if xs.size * ys.size == P.shape[0] and xs.size >= 2 and ys.size >= 2:
            ix = np.searchsorted(xs, P[:, 0])
            iy = np.searchsorted(ys, P[:, 1])
            Z = np.full((xs.size, ys.size), np.nan)
            Z[ix, iy] = P[:, 2]
            if np.all(np.isfinite(Z)):
                return cls(xs, ys, Z, gridded=True)
        return cls(P[:, 0], P[:, 1], P[:, 2], gridded=False)


def load_elevation(path: str | Path) -> ElevationData:
    """Read elevation samples from ``.csv``, ``.npy`` (N x 3 points) or ``.npz`` (grid).

    Bounded and checked by :func:`wmr_models.elevation_files.read_elevation`: a bad
    file raises :class:`~wmr_models.elevation_files.ElevationFileError` naming the
    file and the problem (sizes above ``WMR_MAX_TERRAIN_BYTES`` /
    ``WMR_MAX_TERRAIN_SAMPLES`` are refused before reading)."""
    kind, *arrays = read_elevation(path)
    try:
        if kind == "points":
            return ElevationData.from_points(arrays[0])
        return ElevationData(*arrays, gridded=True)
    except ParameterError as e:
        raise ElevationFileError(path, str(e)) from None


def save_elevation(data: ElevationData, path: str | Path) -> None:
    """Write elevation samples: ``.npz`` keeps a grid, ``.csv``/``.npy`` write points."""
    p = Path(path)
    suf = p.suffix.lower()
    if suf == ".npz":
        if not data.gridded:
            raise ParameterError("save_elevation", "scattered data", "gridded data for .npz")
        np.savez(p, x=data.x, y=data.y, z=data.z)
    elif suf == ".npy":
        np.save(p, data.points())
    elif suf in (".csv", ".txt"):
        np.savetxt(p, data.points(), delimiter=",", header="x,y,z", comments="", fmt="%.17g")
    else:
        raise ParameterError("elevation file suffix", suf, "one of .csv, .txt, .npy, .npz")


def synthetic_elevation(
    seed: int,
    extent: tuple[float, float, float, float] = (0.0, 10.0, 0.0, 10.0),
    shape: tuple[int, int] = (41, 41),
    amplitude: float = 0.15,
    wavelength_min: float = 3.0,
    slope: tuple[float, float] = (0.0, 0.0),
    n_modes: int = 6,
) -> ElevationData:
    """Seeded smooth uneven terrain on a grid (see module docstring).

    extent (m), shape (samples per axis), amplitude: peak |h - slope plane| (m),
    wavelength_min (m), slope (dz/dx, dz/dy).
    """
    x0, x1, y0, y1 = (float(e) for e in extent)
    if not (x1 > x0 and y1 > y0):
        raise ParameterError("extent [m]", extent, "x_min < x_max and y_min < y_max")
    amp = float(amplitude)
    if not (math.isfinite(amp) and amp >= 0):
        raise ParameterError("amplitude [m]", amplitude, ">= 0")
    lam = require_positive("wavelength_min [m]", wavelength_min)
    nx, ny = int(shape[0]), int(shape[1])
    rng = np.random.default_rng(seed)
    x = np.linspace(x0, x1, nx)
    y = np.linspace(y0, y1, ny)
    X, Y = np.meshgrid(x, y, indexing="ij")
    bumps = np.zeros_like(X)
    for _ in range(int(n_modes)):
        wl = lam * rng.uniform(1.0, 3.0)
        ang = rng.uniform(0.0, 2 * math.pi)
        k = 2 * math.pi / wl
        bumps += rng.uniform(0.3, 1.0) * np.cos(
            k * (math.cos(ang) * X + math.sin(ang) * Y) + rng.uniform(0, 2 * math.pi)
        )
    peak = float(np.max(np.abs(bumps)))
    if peak > 0:
        bumps *= amp / peak
    Z = bumps + float(slope[0]) * (X - x0) + float(slope[1]) * (Y - y0)
    return ElevationData(x, y, Z, gridded=True)
