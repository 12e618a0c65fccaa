"""Reading elevation files with bounded memory and errors that name the file and the problem.

:func:`read_elevation` is :func:`wmr_models.elevation.load_elevation` (formats:
:mod:`wmr_models.terrain`). Every problem raises :class:`ElevationFileError`
naming the file (as given, its name only) and the problem, never the file's
contents: a file that is not an elevation file (a system file behind a link,
a binary) must not be echoed back.

Limits, checked before the data is read (a huge file would otherwise grow to
gigabytes of Python objects): the file's size (``WMR_MAX_TERRAIN_BYTES``,
default 32 MiB) and the number of samples (x, y, z triples;
``WMR_MAX_TERRAIN_SAMPLES``, default 1,000,000, a 1000 x 1000 grid). Set the
environment variable to raise a limit. ``.npy`` / ``.npz`` arrays are checked
from their headers before they are loaded. A UTF-8 byte order mark (as
spreadsheets save CSV) is skipped.
"""

from __future__ import annotations

import math
import os
import zipfile
from pathlib import Path
from typing import IO

import numpy as np

from wmr_models.errors import ParameterError, WMRError

SUFFIXES = (".csv", ".txt", ".npy", ".npz")
DEFAULT_MAX_BYTES = 32 * 1024**2
DEFAULT_MAX_SAMPLES = 1_000_000


class ElevationFileError(ParameterError):
    """An elevation file that cannot be read; ``problem`` says why (without the file's text).

    A :class:`~wmr_models.errors.ParameterError` (the file is a bad parameter value)."""

    def __init__(self, path: str | Path, problem: str) -> None:  # noqa: D107
        self.path = str(path)
        self.problem = problem
        self.name, self.value, self.allowed = Path(path).name, None, problem
        WMRError.__init__(self, f"{Path(path).name}: {problem}")


def limit(name: str, default: int) -> int:
    """The limit in environment variable ``name`` (a whole number > 0), else ``default``."""
    text = os.environ.get(name, "").strip()
    if not text:
        return default
    try:
        value = int(float(text))
    except ValueError:
        raise ParameterError(name, text, "a whole number > 0 (an environment variable)") \
            from None
    if value <= 0:
        raise ParameterError(name, text, "a whole number > 0 (an environment variable)")
    return value


def _too_many(p: Path, n: int) -> ElevationFileError:
    cap = limit("WMR_MAX_TERRAIN_SAMPLES", DEFAULT_MAX_SAMPLES)
    return ElevationFileError(p, f"{n} samples, more than the limit {cap} (set the "
                                 "environment variable WMR_MAX_TERRAIN_SAMPLES to raise it)")


def _check_samples(p: Path, n: int) -> None:
    if n > limit("WMR_MAX_TERRAIN_SAMPLES", DEFAULT_MAX_SAMPLES):
        raise _too_many(p, n)


#: what a file holds: ("points", (N, 3) array) or ("grid", x, y, z)
Samples = tuple


def read_elevation(path: str | Path) -> Samples:
    """Read elevation samples from ``.csv`` / ``.txt``, ``.npy`` (N x 3) or ``.npz`` (grid):
    ``("points", P)`` or ``("grid", x, y, z)`` (checked into ElevationData by
    :func:`wmr_models.elevation.load_elevation`)."""
    p = Path(path)
    suf = p.suffix.lower()
    if suf not in SUFFIXES:
        raise ElevationFileError(p, f"suffix {suf!r} is not an elevation file's; use one of "
                                    f"{', '.join(SUFFIXES)}")
    try:
        size = p.stat().st_size
        if not p.is_file():
            raise ElevationFileError(p, "is not a regular file")
    except OSError as e:
        raise ElevationFileError(p, f"cannot be read ({e.strerror or type(e).__name__})") \
            from None
    cap = limit("WMR_MAX_TERRAIN_BYTES", DEFAULT_MAX_BYTES)
    if size > cap:
        raise ElevationFileError(p, f"{size} bytes, more than the limit {cap} (set the "
                                    "environment variable WMR_MAX_TERRAIN_BYTES to raise it)")
    try:
        if suf == ".npz":
            return _npz(p)
        if suf == ".npy":
            return _npy(p)
        return _csv(p)
    except OSError as e:
        raise ElevationFileError(p, f"cannot be read ({e.strerror or type(e).__name__})") \
            from None
    except UnicodeDecodeError:
        raise ElevationFileError(p, "is not a UTF-8 text file (a CSV of numbers)") from None


# ------------------------------------------------------------------ numpy files
def _npy_header(p: Path, f: IO[bytes], what: str) -> tuple[tuple[int, ...], np.dtype]:
    """Shape and dtype of the ``.npy`` stream ``f`` from its header (nothing else read)."""
    try:
        version = np.lib.format.read_magic(f)
        if version == (1, 0):
            shape, _, dtype = np.lib.format.read_array_header_1_0(f)
        else:
            shape, _, dtype = np.lib.format.read_array_header_2_0(f)
    except Exception as e:  # noqa: BLE001 - ValueError, EOFError, SyntaxError on bad headers
        raise ElevationFileError(p, f"{what} has no valid .npy header "
                                    f"({type(e).__name__}); write it with numpy.save") from None
    if dtype.kind not in "fiu":
        raise ElevationFileError(p, f"{what} holds {dtype} values; it must hold numbers "
                                    "(float or integer)")
    return shape, dtype


def _npy(p: Path) -> Samples:
    with p.open("rb") as f:
        shape, _ = _npy_header(p, f, "the array")
    if len(shape) != 2 or shape[1] != 3:
        raise ElevationFileError(p, f"array of shape {shape}; a .npy elevation file is an "
                                    "(N, 3) array of points x, y, z")
    _check_samples(p, shape[0])
    try:
        arr = np.load(p, allow_pickle=False)
    except Exception as e:  # noqa: BLE001 - truncated data
        raise ElevationFileError(p, f"the array cannot be read ({type(e).__name__}); is the "
                                    "file truncated?") from None
    return ("points", arr)


def _npz(p: Path) -> Samples:
    try:
        zf = zipfile.ZipFile(p)
    except zipfile.BadZipFile:
        raise ElevationFileError(p, "is not a .npz archive (write it with numpy.savez)") \
            from None
    with zf:
        names = {n.removesuffix(".npy"): n for n in zf.namelist()}
        missing = sorted({"x", "y", "z"} - set(names))
        if missing:
            raise ElevationFileError(p, f"has no array(s) {', '.join(missing)}; a .npz "
                                        "elevation file holds x (nx,), y (ny,), z (nx, ny)")
        shapes = {}
        for k in ("x", "y", "z"):
            with zf.open(names[k]) as f:
                shapes[k], _ = _npy_header(p, f, f"array {k}")
    n = math.prod(shapes["z"]) if shapes["z"] else 1
    _check_samples(p, max(n, *(math.prod(shapes[k]) for k in "xy")))
    try:
        with np.load(p, allow_pickle=False) as d:
            x, y, z = d["x"], d["y"], d["z"]
    except Exception as e:  # noqa: BLE001 - corrupt members
        raise ElevationFileError(p, f"an array cannot be read ({type(e).__name__})") from None
    return ("grid", x, y, z)


# ------------------------------------------------------------------ CSV
def _numbers(p: Path, lineno: int, cells: list[str]) -> list[float]:
    out = []
    for k, t in enumerate(cells):
        if not t:
            out.append(math.nan)
            continue
        try:
            out.append(float(t))
        except ValueError:
            raise ElevationFileError(p, f"line {lineno}, column {k + 1} is not a number "
                                        "(comma-separated numbers expected)") from None
    return out


def _csv_lines(p: Path) -> list[tuple[int, list[float] | None, list[str]]]:
    """(line number, numbers or None when the line is not all numbers, lowercase cells)."""
    cap = 3 * limit("WMR_MAX_TERRAIN_SAMPLES", DEFAULT_MAX_SAMPLES) + 3
    lines, cells_seen = [], 0
    with p.open(encoding="utf-8-sig") as fh:
        for k, ln in enumerate(fh, start=1):
            if not ln.strip() or ln.lstrip().startswith("#"):
                continue
            cells_seen += ln.count(",") + 1
            if cells_seen > cap:
                raise _too_many(p, cells_seen // 3)
            cells = [t.strip() for t in ln.split(",")]
            try:
                nums = [float(t) if t else math.nan for t in cells]
            except ValueError:
                nums = None
            lines.append((k, nums, [c.lower() for c in cells] if nums is None else []))
    return lines


def _csv(p: Path) -> Samples:
    lines = _csv_lines(p)
    if not lines:
        raise ElevationFileError(p, "no data lines (a grid or point CSV)")
    k0, nums0, head = lines[0]
    if head[:3] == ["x", "y", "z"]:
        if len(head) != 3:
            raise ElevationFileError(p, f"line {k0}: the header has {len(head)} columns; a "
                                        "point CSV has exactly three: x, y, z")
        return _points(p, lines[1:])
    if nums0 is not None and len(nums0) == 3:
        return _points(p, lines)
    return _grid(p, lines)


def _row(p: Path, line: tuple[int, list[float] | None, list[str]], n: int, what: str) \
        -> list[float]:
    k, nums, cells = line
    if nums is None:
        _numbers(p, k, cells)  # raises, naming the column
    assert nums is not None
    if len(nums) != n:
        raise ElevationFileError(p, f"line {k}: {len(nums)} columns; {what}")
    return nums


def _points(p: Path, lines: list) -> Samples:
    _check_samples(p, len(lines))
    rows = [_row(p, ln, 3, "a point CSV has three comma-separated x, y, z") for ln in lines]
    if not rows:
        raise ElevationFileError(p, "no points after the header x, y, z")
    return ("points", np.array(rows, dtype=float).reshape(-1, 3))


def _grid(p: Path, lines: list) -> Samples:
    """Grid CSV: label + x coordinates on the first line, then y + heights per line."""
    k0, nums0, head = lines[0]
    x = nums0[1:] if nums0 is not None else _numbers(p, k0, head[1:])
    if len(x) < 2:
        raise ElevationFileError(p, f"line {k0} (grid header): {len(x) + 1} columns; a grid "
                                    "CSV starts with a label and >= 2 x coordinates")
    _check_samples(p, len(x) * (len(lines) - 1))
    want = f"{len(x) + 1} columns expected (a y coordinate and one height per x of the header)"
    rows = [_row(p, ln, len(x) + 1, want) for ln in lines[1:]]
    if len(rows) < 2:
        raise ElevationFileError(p, f"{len(rows)} grid row(s); a grid CSV needs >= 2 lines "
                                    "of y and heights")
    a = np.array(rows, dtype=float)
    return ("grid", np.array(x), a[:, 0], a[:, 1:].T)
