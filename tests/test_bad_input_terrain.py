"""Bad terrain (elevation) files: refused before the run, named, never echoed, bounded.

``wmr-cases run ... --set terrain=FILE`` reads and fits the file before the case
runs: every bad file is exit status 2 with one ``error:`` line naming the file
(as given) and the problem, no traceback, nothing written outside the output
folder (``badinput_fixtures.harness``). A file that is not an elevation file at
all (a system file behind a link, a binary) must not be echoed: its first line
never appears in the message. Sizes are checked before reading, with the
limit's environment variable in the message (tested with small limits, so a
missing guard fails the test rather than filling memory). From an FMU
(``load_terrain(..., search=[resources])``) a relative path may not climb out of
the resources or the working folder, and messages never show the FMU's
temporary extraction folder.
"""

from __future__ import annotations

import io
import zipfile
from pathlib import Path

import numpy as np
import pytest
from badinput_fixtures.harness import Box, check_cli

from cosim.cli import main as main_cosim
from wmr_apps.cases.cli import main
from wmr_models.terrain import TerrainFileError, load_elevation, load_terrain

GRID6 = "y\\x,0,1,2,3,4,5\n" + "".join(f"{j},0,0,0,{0.1 * j},0,0\n" for j in range(6))
SECRET = "root:x:0:0:SECRET-FIRST-LINE"


def _npy_bad_header() -> bytes:
    buf = io.BytesIO()
    np.save(buf, np.zeros((4, 3)))
    raw = bytearray(buf.getvalue())
    raw[10:20] = b"{'descr': "[::-1]  # the header dict scrambled
    return bytes(raw)


def _npz(**arrays: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    return buf.getvalue()


# (id, file name, content, culprits)
FILES = [
    ("ragged-row", "t.csv", GRID6.replace("2,0,0,0,0.2,0,0", "2,0,0,0,0.2,0"),
     ["line 4", "6 columns", "7 columns expected"]),
    ("not-a-number", "t.csv", GRID6.replace("2,0,0,0,0.2,0,0", "2,0,abc,0,0.2,0,0"),
     ["line 4, column 3", "not a number"]),
    ("nan-height", "t.csv", GRID6.replace("2,0,0,0,0.2,0,0", "2,0,nan,0,0.2,0,0"), ["finite"]),
    ("unsorted-x", "t.csv", GRID6.replace("y\\x,0,1,2", "y\\x,0,2,1"), ["strictly increasing"]),
    ("too-few-lines", "t.csv", "y\\x,0,1,2,3\n" + "".join(f"{j},0,0,0,0\n" for j in range(6)),
     [">= 6"]),
    ("points-extra-column", "p.csv", "x,y,z,w\n0,0,0,1\n1,0,0,1\n", ["4 columns",
                                                                   "exactly three"]),
    ("points-row-extra", "p.csv", "x,y,z\n0,0,0\n1,0,0,5\n", ["line 3", "4 columns", "three"]),
    ("no-data", "t.csv", "# nothing\n\n", ["no data lines"]),
    ("suffix", "t.xlsx", GRID6, ["suffix", ".xlsx"]),
    ("binary", "t.csv", b"\x89PNG\r\n\x1a\n\xff\xfe\x00", ["not a UTF-8 text file"]),
    ("npy-bad-header", "t.npy", _npy_bad_header(), ["no valid .npy header"]),
    ("npy-not-numpy", "t.npy", b"hello world, this is text", ["no valid .npy header"]),
    ("npy-wrong-shape", "t.npy", None, ["shape (4, 2)", "(N, 3)"]),
    ("npz-missing-z", "t.npz", _npz(x=np.arange(6.0), y=np.arange(6.0)), ["no array(s) z"]),
    ("npz-not-zip", "t.npz", b"PK-not-really", ["not a .npz archive"]),
]


@pytest.mark.parametrize("name, content, culprits", [f[1:] for f in FILES],
                         ids=[f[0] for f in FILES])
def test_bad_terrain_file_is_invalid_input(box: Box, capsys, name, content, culprits):
    p = box.inp / name
    if content is None:
        np.save(p, np.zeros((4, 2)))
    else:
        (p.write_bytes if isinstance(content, bytes) else p.write_text)(content)
    res = check_cli(box, capsys, main, ["run", "wmr3-stability-plane", "--out", box.out,
                                        "--set", f"terrain={p}", "--set", "t_end=0.1"], 2,
                    f"terrain file '{p}'", *culprits)
    assert res.summary is None  # refused before the run


def test_missing_terrain_file_is_invalid_input(box: Box, capsys):
    check_cli(box, capsys, main, ["run", "wmr3-stability-plane", "--out", box.out, "--set",
                                  "terrain=missing.csv"], 2, "missing.csv", "no such file")


def test_link_to_a_system_file_is_not_echoed(box: Box, capsys):
    secret = box.root / "secret.txt"  # stands for /etc/passwd: a text file, not a grid
    secret.write_text(SECRET + "\nsecond line\n")
    link = box.inp / "terrain.csv"
    link.symlink_to(secret)
    res = check_cli(box, capsys, main, ["run", "wmr3-stability-plane", "--out", box.out,
                                        "--set", f"terrain={link}"], 2, "terrain.csv")
    assert "SECRET" not in res.err and "root:x" not in res.err, res.err


@pytest.mark.parametrize("env, value, culprits", [
    ("WMR_MAX_TERRAIN_BYTES", "1000", ["bytes, more than the limit 1000",
                                       "WMR_MAX_TERRAIN_BYTES"]),
    ("WMR_MAX_TERRAIN_SAMPLES", "30", ["more than the limit 30", "WMR_MAX_TERRAIN_SAMPLES"]),
], ids=["bytes", "samples"])
def test_terrain_size_is_refused_before_reading(box: Box, capsys, monkeypatch, env, value,
                                                culprits):
    """A 100 MB grid or a 200 MB one-line file is refused the same way by the default
    limits (32 MiB, 1e6 samples); here the limits are small and the file is a 6 x 6
    grid padded to 2 kB with comment lines."""
    p = box.inp / "big.csv"
    p.write_text("# padding\n" * 200 + GRID6)
    monkeypatch.setenv(env, value)
    check_cli(box, capsys, main, ["run", "wmr3-stability-plane", "--out", box.out, "--set",
                                  f"terrain={p}"], 2, "big.csv", *culprits)
    monkeypatch.delenv(env)
    assert load_elevation(p).z.shape == (6, 6)  # the same file, under the default limits


def test_one_line_file_is_bounded_by_its_cells(tmp_path, monkeypatch):
    """One line of 40 cells under a 30-sample limit: refused while reading the line, before
    its cells are split into a list."""
    monkeypatch.setenv("WMR_MAX_TERRAIN_SAMPLES", "10")
    p = tmp_path / "one.csv"
    p.write_text(",".join(["0"] * 40))
    with pytest.raises(TerrainFileError, match="more than the limit 10"):
        load_terrain(str(p))


def test_npy_shape_is_checked_from_the_header(tmp_path, monkeypatch):
    monkeypatch.setenv("WMR_MAX_TERRAIN_SAMPLES", "10")
    p = tmp_path / "pts.npy"
    np.save(p, np.zeros((11, 3)))
    with pytest.raises(TerrainFileError, match="11 samples, more than the limit 10"):
        load_terrain(str(p))


def test_byte_order_mark_is_accepted(tmp_path):
    """Spreadsheets save CSV with a UTF-8 BOM: the same grid as without it."""
    plain, bom = tmp_path / "plain.csv", tmp_path / "bom.csv"
    plain.write_text(GRID6)
    bom.write_bytes(b"\xef\xbb\xbf" + GRID6.encode())
    a, b = load_elevation(plain), load_elevation(bom)
    assert np.array_equal(a.x, b.x) and np.array_equal(a.z, b.z)
    pts = tmp_path / "pts.csv"
    pts.write_bytes(b"\xef\xbb\xbfx,y,z\n" + "".join(
        f"{i},{j},{0.1 * i}\n" for i in range(6) for j in range(6)).encode())
    assert load_elevation(pts).gridded


# ----------------------------------------------------------------- from an FMU
@pytest.fixture()
def fmu_like(tmp_path, monkeypatch) -> tuple[Path, Path]:
    """An FMU's extracted ``resources/`` in a temporary folder, and the working folder."""
    res = tmp_path / "cosim-xyz" / "1_Body" / "resources"
    res.mkdir(parents=True)
    cwd = tmp_path / "work"
    cwd.mkdir()
    monkeypatch.chdir(cwd)
    (tmp_path / "host.csv").write_text(GRID6)  # a host file outside both
    return res, cwd


def test_relative_path_from_an_fmu_may_not_climb_out(fmu_like):
    res, _ = fmu_like
    for spec in ("../host.csv", "../../../../host.csv", "sub/../../host.csv"):
        with pytest.raises(TerrainFileError) as ei:
            load_terrain(spec, search=[res])
        assert "climb out" in str(ei.value) and str(res) not in str(ei.value)


def test_link_in_the_resources_may_not_lead_out(fmu_like, tmp_path):
    res, _ = fmu_like
    (res / "link.csv").symlink_to(tmp_path / "host.csv")
    with pytest.raises(TerrainFileError, match="no such file") as ei:
        load_terrain("link.csv", search=[res])
    assert str(res) not in str(ei.value) and str(tmp_path / "cosim-xyz") not in str(ei.value)


def test_bad_file_in_the_resources_names_it_as_given(fmu_like):
    res, _ = fmu_like
    (res / "dem.csv").write_text(GRID6.replace("2,0,0,0,0.2,0,0", "2,0"))
    with pytest.raises(TerrainFileError) as ei:
        load_terrain("dem.csv", search=[res])
    msg = str(ei.value)
    assert msg.startswith("terrain file 'dem.csv': ") and "line 4" in msg
    assert str(res.parent) not in msg and "cosim-xyz" not in msg
    (res / "ok.csv").write_text(GRID6)
    good = load_terrain("ok.csv", search=[res])  # a good file there loads, the same surface
    assert good.height(2.5, 2.5) == load_terrain(str(res / "ok.csv")).height(2.5, 2.5)


def test_npz_members_are_checked_before_loading(tmp_path, monkeypatch):
    p = tmp_path / "g.npz"
    with zipfile.ZipFile(p, "w") as zf:
        for k, n in (("x", 6), ("y", 6)):
            buf = io.BytesIO()
            np.save(buf, np.arange(float(n)))
            zf.writestr(f"{k}.npy", buf.getvalue())
        buf = io.BytesIO()
        np.save(buf, np.zeros((6, 6)))
        zf.writestr("z.npy", buf.getvalue())
    assert load_elevation(p).z.shape == (6, 6)
    monkeypatch.setenv("WMR_MAX_TERRAIN_SAMPLES", "35")
    with pytest.raises(TerrainFileError, match="36 samples"):
        load_terrain(str(p))


@pytest.fixture()
def noslip_ssp(box: Box) -> Path:
    from wmr_apps.systems.wmr3_noslip import build_system

    root = Path(__file__).resolve().parents[1]
    return build_system(root / "build" / "fmus", box.inp / "wmr3_noslip.ssp")


@pytest.mark.fmu
def test_fmu_terrain_binding_may_not_read_a_host_file(box: Box, capsys, noslip_ssp,
                                                      monkeypatch):
    """The real WMR3NoSlip FMU with ``terrain = ../../..../host.csv`` (a system parameter
    here, an archive's binding in general), with the master's pre-run checks off (a
    host without wmr_apps): refused by the FMU at initialization, the message names the
    path as given and neither the FMU's extraction folder nor the host file's contents;
    the run fails (exit 1: the FMU refused its parameters)."""
    import cosim.checks

    monkeypatch.setattr(cosim.checks, "_CHECKS", {})
    ssp = noslip_ssp
    host = box.root / "host.csv"
    host.write_text(SECRET + "\n")
    spec = "../" * 12 + str(host).lstrip("/")
    res = check_cli(box, capsys, main_cosim, ["run", ssp, "--out", box.out, "--no-progress",
                                              "--stop-time", "0.01", "--set",
                                              f"terrain={spec}"], 1,
                    "WMR3NoSlip", f"terrain file '{spec}'", "may not climb out")
    assert "SECRET" not in res.err and "cosim-" not in res.err and str(box.tmp) not in res.err


@pytest.mark.fmu
@pytest.mark.parametrize("spec, culprits", [
    ("{inp}/ragged.csv", ["line 4", "7 columns expected"]),
    ("{inp}/missing.csv", ["no such file"]),
    ("../../x/host.csv", ["may not climb out"]),
], ids=["ragged-file", "missing-absolute", "climbs-out"])
def test_wmr_cosim_refuses_a_bad_terrain_file_before_the_run(box: Box, capsys, noslip_ssp,
                                                             spec, culprits):
    """``wmr-cosim`` (wmr_apps.cosim_cli, with the robots' checks): a bad terrain file of
    an instance is invalid input, exit 2, named with the instance, before any FMU
    loads (no results.csv)."""
    from wmr_apps.cosim_cli import main as wmr_cosim

    (box.inp / "ragged.csv").write_text(GRID6.replace("2,0,0,0,0.2,0,0", "2,0,0"))
    spec = spec.format(inp=box.inp)
    check_cli(box, capsys, wmr_cosim, ["run", noslip_ssp, "--out", box.out, "--no-progress",
                                       "--stop-time", "0.01", "--set", f"terrain={spec}"], 2,
              "instance WMR3NoSlip", f"terrain file '{spec}'", *culprits)
    assert not (box.out / "results.csv").exists()
