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
    """Read elevation samples from ``.csv``, ``.npy`` (N x 3 points) or ``.npz`` (grid)."""
    p = Path(path)
    suf = p.suffix.lower()
    if suf == ".npz":
        with np.load(p) as d:
            missing = {"x", "y", "z"} - set(d.files)
            if missing:
                raise ParameterError(f"{p.name} arrays", sorted(d.files), "to contain x, y, z")
            return ElevationData(d["x"], d["y"], d["z"], gridded=True)
    if suf == ".npy":
        return ElevationData.from_points(np.load(p))
    if suf in (".csv", ".txt"):
        with open(p, encoding="utf-8") as fh:
            lines = [
                (k + 1, [t.strip() for t in ln.split(",")])
                for k, ln in enumerate(fh)
                if ln.strip() and not ln.lstrip().startswith("#")
            ]
        if not lines:
            raise ParameterError(f"{p.name} contents", "no data lines", "a grid or point CSV")
        head = lines[0][1]
        if [t.lower() for t in head] == ["x", "y", "z"]:
            return _points_csv(p, lines[1:])
        if len(head) == 3 and _is_number(head[0]):
            return _points_csv(p, lines)
        return _grid_csv(p, lines)
    raise ParameterError("elevation file suffix", suf, "one of .csv, .txt, .npy, .npz")


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _numbers(p: Path, lineno: int, cells: list[str]) -> list[float]:
    try:
        return [float(t) if t else math.nan for t in cells]
    except ValueError as exc:
        raise ParameterError(
            f"{p.name} line {lineno}", ",".join(cells), "comma-separated numbers"
        ) from exc


def _points_csv(p: Path, lines: list[tuple[int, list[str]]]) -> ElevationData:
    rows = []
    for k, cells in lines:
        if len(cells) != 3:
            raise ParameterError(
                f"{p.name} line {k}", ",".join(cells), "three comma-separated x, y, z"
            )
        rows.append(_numbers(p, k, cells))
    return ElevationData.from_points(np.array(rows, dtype=float).reshape(-1, 3))


def _grid_csv(p: Path, lines: list[tuple[int, list[str]]]) -> ElevationData:
    """Grid CSV: label + x coordinates on the first line, then y + heights per line."""
    k0, head = lines[0]
    x = _numbers(p, k0, head[1:])
    if len(x) < 2:
        raise ParameterError(
            f"{p.name} line {k0} (grid header)", ",".join(head), "a label and >= 2 x coordinates"
        )
    ys, Z = [], []
    for k, cells in lines[1:]:
        if len(cells) != len(x) + 1:
            raise ParameterError(
                f"{p.name} line {k}",
                f"{len(cells)} columns",
                f"{len(x) + 1} columns (a y coordinate and one height per x of the header)",
            )
        vals = _numbers(p, k, cells)
        ys.append(vals[0])
        Z.append(vals[1:])
    if len(ys) < 2:
        raise ParameterError(f"{p.name} grid rows", len(ys), ">= 2 lines of y and heights")
    return ElevationData(np.array(x), np.array(ys), np.array(Z).T, gridded=True)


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
