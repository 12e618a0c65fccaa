"""Terrain as data: built-in terrains by name, elevation files, bad-file messages,
and ``wmr-cases --set terrain=FILE`` with a hand-written grid CSV.

Independent references: a degree-5 interpolating spline reproduces a linear
height field exactly (it lies in the spline space), so a hand-written ramp
must give the closed-form plane z = s y to rounding (1e-12 m); the built-in
``incline`` is that plane by construction in ``SinusoidTerrain``.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from wmr_models.surfaces import Plane
from wmr_models.terrain import (
    BUILTIN_TERRAINS,
    BSplineTerrain,
    ElevationData,
    TerrainFileError,
    TwoPlanesTerrain,
    load_terrain,
    save_elevation,
)

SLOPE = math.tan(0.1)


def write_ramp(path: Path, slope: float = SLOPE, nx: int = 6, ny: int = 7) -> Path:
    """A grid CSV as a user would type it: label + x header, then y and heights."""
    xs = np.linspace(-3.0, 3.0, nx)
    ys = np.linspace(-2.0, 4.0, ny)
    lines = ["# ramp rising along +y", "y\\x," + ",".join(f"{x:g}" for x in xs)]
    lines += [f"{y:g}," + ",".join(repr(float(slope * y)) for _ in xs) for y in ys]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_hand_written_grid_csv_is_the_closed_form_plane(tmp_path: Path) -> None:
    ter = load_terrain(str(write_ramp(tmp_path / "ramp.csv")))
    assert isinstance(ter, BSplineTerrain) and ter.degree == 5
    assert ter.bounds == (-3.0, 3.0, -2.0, 4.0)
    rng = np.random.default_rng(0)
    for x, y in zip(rng.uniform(-3, 3, 20), rng.uniform(-2, 4, 20), strict=True):
        h, hx, hy, hxx, hxy, hyy = ter.height_partials(x, y)
        assert h == pytest.approx(SLOPE * y, abs=1e-12)
        assert (hx, hy) == pytest.approx((0.0, SLOPE), abs=1e-11)
        assert max(abs(hxx), abs(hxy), abs(hyy)) < 1e-9


def test_point_csv_written_by_save_elevation_loads_the_same(tmp_path: Path) -> None:
    x, y = np.linspace(0, 5, 8), np.linspace(0, 4, 7)
    Z = 0.3 * x[:, None] - 0.1 * y[None, :]
    save_elevation(ElevationData(x, y, Z, gridded=True), tmp_path / "pts.csv")
    assert (tmp_path / "pts.csv").read_text().startswith("x,y,z")
    ter = load_terrain("pts.csv", search=[tmp_path])  # relative: found in the search folder
    assert ter.height(2.2, 1.3) == pytest.approx(0.3 * 2.2 - 0.1 * 1.3, abs=1e-12)


@pytest.mark.parametrize("name", BUILTIN_TERRAINS)
def test_every_builtin_loads_and_is_smooth(name: str) -> None:
    ter = load_terrain(name)
    # derivatives consistent with the heights (central differences, O(h^2) = 1e-8)
    x, y, h = 0.4, 1.2, 1e-4
    p = ter.partials(x, y)
    fx = (ter.point(x + h, y)[2] - ter.point(x - h, y)[2]) / (2 * h)
    fy = (ter.point(x, y + h)[2] - ter.point(x, y - h)[2]) / (2 * h)
    assert fx == pytest.approx(p.f_u[2], abs=1e-6)
    assert fy == pytest.approx(p.f_v[2], abs=1e-6)


def test_builtins_match_their_closed_forms() -> None:
    assert isinstance(load_terrain("plane"), Plane)
    inc = load_terrain("incline", {"terrain_slope": 0.2})
    assert inc.height(1.0, 2.0) == pytest.approx(2.0 * math.tan(0.2), abs=1e-15)
    tp = load_terrain("two-planes", {"terrain_slope": 0.1, "terrain_y0": 2.0})
    assert isinstance(tp, TwoPlanesTerrain)
    assert tp.height_partials(0.0, -10.0)[2] == pytest.approx(0.0, abs=1e-8)  # level far before
    assert tp.height_partials(0.0, 12.0)[2] == pytest.approx(math.tan(0.1), rel=1e-8)
    bump = load_terrain("bump", {"terrain_bump_height": 0.1})
    assert bump.height(0.6, 1.5) == pytest.approx(0.1, abs=1e-4)  # hill top (grid 0.1 m)


def _expect(tmp_path: Path, text: str, words: list[str], name: str = "bad.csv") -> None:
    p = tmp_path / name
    p.write_text(text)
    with pytest.raises(TerrainFileError) as ei:
        load_terrain(str(p))
    msg = str(ei.value)
    assert str(p) in msg
    for w in words:
        assert w in msg, msg


GRID6 = "y\\x,0,1,2,3,4,5\n" + "".join(f"{j},0,0,0,0,0,0\n" for j in range(6))


def test_bad_files_name_the_file_and_the_problem(tmp_path: Path) -> None:
    with pytest.raises(TerrainFileError, match="no such file"):
        load_terrain(str(tmp_path / "missing.csv"))
    _expect(tmp_path, GRID6.replace("2,0,0,0,0,0,0", "2,0,0,0,0,0"), ["line 4", "7 columns"])
    _expect(tmp_path, GRID6.replace("y\\x,0,1,2", "y\\x,0,2,1"), ["strictly increasing", "x"])
    _expect(tmp_path, GRID6.replace("3,0,0,0,0,0,0", "1,0,0,0,0,0,0"), ["strictly increasing"])
    _expect(tmp_path, GRID6.replace("2,0,0,0,0,0,0", "2,0,nan,0,0,0,0"), ["finite"])
    _expect(tmp_path, GRID6.replace("2,0,0,0,0,0,0", "2,0,,0,0,0,0"), ["finite"])
    _expect(tmp_path, GRID6.replace("2,0,0,0,0,0,0", "2,0,abc,0,0,0,0"), ["line 4", "numbers"])
    short = "y\\x,0,1,2,3\n" + "".join(f"{j},0,0,0,0\n" for j in range(6))
    _expect(tmp_path, short, ["degree-5", ">= 6"])
    _expect(tmp_path, "x,y,z\n0,0,0\n1,0\n", ["line 3", "three"])
    _expect(tmp_path, "# only a comment\n", ["no data"])
    _expect(tmp_path, GRID6, ["suffix"], name="bad.dat")
    with pytest.raises(ValueError, match="built-in"):
        load_terrain("")


def test_wmr_cases_runs_a_hand_written_csv_like_the_builtin_incline(tmp_path: Path) -> None:
    """The same robot run on the built-in incline and on a hand-written ramp CSV of the
    same slope: the surfaces are equal to rounding (first test), so the runs agree to
    the integrator's reproducibility (1e-8 m, rtol 1e-9 over 1 s)."""
    ramp = write_ramp(tmp_path / "ramp.csv")
    res = {}
    for tag, extra in (("builtin", []), ("file", ["--set", f"terrain={ramp}"])):
        out = tmp_path / tag
        cmd = [sys.executable, "-m", "wmr_apps.cases.cli", "run", "wmr3-stability-incline",
               "--out", str(out), "--set", "t_end=1.0", "--set", "n_out=11", *extra]
        subprocess.run(cmd, check=True, capture_output=True, text=True)
        res[tag] = json.loads((out / "summary.json").read_text())
    assert res["file"]["status"] == "ok", res["file"]
    assert res["file"]["params"]["terrain"] == str(ramp)
    a, b = res["builtin"], res["file"]
    assert b["min_xi"] == pytest.approx(a["min_xi"], abs=1e-6)
    assert b["xi_end_N"] == pytest.approx(a["xi_end_N"], abs=1e-6)


def test_wmr_cases_reports_a_bad_terrain_file(tmp_path: Path) -> None:
    bad = tmp_path / "bad.csv"
    bad.write_text("y\\x,0,1\n0,0,0\n1,0\n")
    cmd = [sys.executable, "-m", "wmr_apps.cases.cli", "run", "wmr3-stability-plane",
           "--out", str(tmp_path / "o"), "--set", f"terrain={bad}"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 2  # invalid input, found before the run
    assert str(bad) in proc.stderr and "columns" in proc.stderr
    assert not (tmp_path / "o" / "summary.json").exists()
