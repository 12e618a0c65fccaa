"""wmr-cosim run --animate / --rerun / --real-time / -q, and wmr_apps.views (cosim.views).

The robot test runs the omni3_flat scenario for a few macro steps: the
animation must have one frame per recorded row (fewer than max_frames), the
Rerun recording one row per recorded time. The pacing test uses a fixture FMU:
with ``--real-time F`` the loop cannot take less than (t_stop - t0) / F of
wall time (a lower bound the pacer guarantees, not a timing measurement).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from cosim_fixtures.helpers import decay_ssp as decay_ssp_file

from cosim.errors import ScenarioError
from cosim.recording import read_results
from wmr_apps.cosim_cli import main  # wmr-cosim: the master's CLI with the robot views
from wmr_apps.views import animation_columns, check_spec, motion_from_results

ROOT = Path(__file__).resolve().parents[1]
FMUS = ROOT / "build" / "fmus"
SPEC = {"contacts": ["T.contact[1]", "T.contact[2]", "T.contact[3]"], "com": "T.com",
        "xi": "S.xi", "critical_axis": "S.critical_axis",
        "normal_load": ["T.N[1]", "T.N[2]", "T.N[3]"]}


def _data(n: int = 5) -> dict[str, np.ndarray]:
    d = {"time": np.linspace(0.0, 1.0, n)}
    for c in animation_columns(SPEC):
        d[c] = np.arange(n, dtype=float) + len(c)
    d["S.critical_axis"] = np.array([1, 2, 3, 3, 1][:n], dtype=float)
    return d


def test_motion_from_results_maps_columns():
    m = motion_from_results(_data(), SPEC)
    assert m.contacts.shape == (5, 3, 3) and m.com.shape == (5, 3)
    assert m.contacts[2, 1, 0] == 2 + len("T.contact[2].x")
    assert list(m.critical_axis) == [0, 1, 2, 2, 0]  # the FMU's 1-based axis -> 0-based
    assert m.normal_load.shape == (5, 3)


@pytest.mark.parametrize("spec, message", [
    ({"com": "T.com"}, "'contacts' is required"),
    ({**SPEC, "contacts": ["a", "b"]}, "at least 3 variable prefixes"),
    ({**SPEC, "normal_load": ["T.N[1]"]}, "one variable per contact (3)"),
    ({**SPEC, "colour": "red"}, "unknown key(s) ['colour']"),
])
def test_bad_animation_table(spec, message):
    with pytest.raises(ScenarioError) as e:
        check_spec(spec)
    assert message in str(e.value)


def test_missing_column_is_named():
    d = _data()
    del d["T.com.y"]
    with pytest.raises(ScenarioError, match=r"T\.com\.y"):
        motion_from_results(d, SPEC)


@pytest.fixture()
def decay_ssp(tmp_path):
    return decay_ssp_file(tmp_path / "decay.ssp", stop_time=0.2)


def test_real_time_pacing_is_a_lower_bound_on_wall_time(decay_ssp, tmp_path, capsys):
    out = tmp_path / "paced"
    assert main(["run", str(decay_ssp), "--out", str(out), "--real-time", "0.5",
                 "--no-progress"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["real_time"]["factor"] == 0.5
    assert s["wall_time_loop_s"] >= 0.2 / 0.5 * 0.999  # 0.2 s simulated at half speed
    assert "real time x0.5" in capsys.readouterr().out


def test_real_time_factor_must_be_positive(decay_ssp, tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["run", str(decay_ssp), "--out", str(tmp_path / "x"), "--real-time", "0"])
    assert "must be > 0" in capsys.readouterr().err


def test_animate_needs_an_animation_table(decay_ssp, tmp_path, capsys):
    rc = main(["run", str(decay_ssp), "--out", str(tmp_path / "x"), "--animate"])
    assert rc == 2
    err = capsys.readouterr().err
    assert "has no [animation] table" in err and err.count("\n") == 1


robot = pytest.mark.fmu  # tests/conftest.py builds missing or stale FMUs first


@robot
@pytest.mark.fmu
def test_omni_cosim_animation_and_recording(tmp_path, capsys):
    out = tmp_path / "circle"
    rc = main(["run", str(ROOT / "scenarios" / "omni3_ct_circle.toml"), "--out", str(out),
               "--stop-time", "0.05", "--animate", "robot.gif", "--rerun", "robot.rrd",
               "--no-progress", "-q"])
    io = capsys.readouterr()
    assert rc == 0, io.err
    assert "warning" not in io.err  # -q: the unconnected-input warnings are not printed
    rows = len(read_results(out / "results.csv")["time"])
    from PIL import Image

    assert Image.open(out / "robot.gif").n_frames == rows
    s = json.loads((out / "summary.json").read_text())
    assert s["animation_frames"] == rows
    if (out / "robot.rrd").exists():
        from wmr_apps.rerun_log import read_entities

        ent = read_entities(out / "robot.rrd")
        n, t0, t1 = ent["/series/xi"]
        assert n == rows and t0 == 0.0 and math.isclose(t1, 0.05, rel_tol=1e-9)


@robot
@pytest.mark.fmu
@pytest.mark.parametrize("quiet", [False, True])
def test_warnings_are_single_lines_without_source(tmp_path, quiet):
    """In a real process (pytest captures warnings itself): one line each, or none with -q."""
    import subprocess
    import sys

    cmd = [sys.executable, "-m", "wmr_apps.cosim_cli", "run",
           str(ROOT / "scenarios" / "omni3_ct_circle.toml"), "--out", str(tmp_path / "w"),
           "--stop-time", "0.001", "--no-progress", *(["-q"] if quiet else [])]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    lines = [ln for ln in p.stderr.splitlines() if ln]
    if quiet:
        assert lines == []
    else:
        # F_dist.x/y, M_dist.z and the six traction Jacobian inputs, which the plain
        # (zero-order-hold) system leaves at 0 (wmr_apps/systems/omni3_flat.py), and the three
        # WheelTraction v_lat inputs (lateral slip, 0 on the omni robot)
        assert len(lines) == 12 and all(ln.startswith(("warning: input OmniPlatform.",
                                                       "warning: input WheelTraction"))
                                        for ln in lines)
    assert "CosimWarning" not in p.stderr and ".py:" not in p.stderr


SCENARIOS = sorted((ROOT / "scenarios").glob("*.toml"))


@pytest.mark.fmu
@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_every_scenario_animation_table_names_existing_outputs(path):
    """Every robot scenario carries [animation]; its columns are outputs of its system."""
    import warnings

    from cosim.scenario import load_scenario
    from cosim.ssp import read_ssp

    sc = load_scenario(path)
    assert "animation" in sc.views, f"{path.name} has no [animation] table"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        resolved = read_ssp(sc.ssp).validate()
    outputs = {f"{i}.{o}" for i, info in resolved.infos.items() for o in info.outputs}
    assert set(animation_columns(sc.views["animation"].spec)) <= outputs


@pytest.mark.fmu
def test_wmr3_cosim_animation(tmp_path, capsys):
    out = tmp_path / "plane"
    rc = main(["run", str(ROOT / "scenarios" / "wmr3_plane.toml"), "--out", str(out),
               "--stop-time", "0.2", "--animate", "--no-progress", "-q"])
    assert rc == 0, capsys.readouterr().err
    from PIL import Image

    rows = len(read_results(out / "results.csv")["time"])
    assert rows >= 3 and Image.open(out / "animation.gif").n_frames == rows


def test_the_master_alone_knows_no_robot_view(tmp_path):
    """Without the application's registration (a fresh ``python -m cosim.cli``), a robot
    scenario's [animation] table is an unknown table and ``--animate`` no option: the
    robot views come from wmr_apps, not from the master."""
    import subprocess
    import sys

    def cosim_alone(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "cosim.cli", *args], cwd=ROOT,
                              capture_output=True, text=True, timeout=120)

    p = cosim_alone("run", str(ROOT / "scenarios" / "wmr3_plane.toml"), "--out",
                    str(tmp_path / "x"))
    assert p.returncode == 2 and "unknown table(s) ['animation']" in p.stderr, p.stderr
    assert "wmr-cosim" in p.stderr  # the message names the fix
    h = cosim_alone("run", "--help")
    assert h.returncode == 0 and "--real-time" in h.stdout and "--animate" not in h.stdout


def test_a_view_option_is_registered_once():
    from cosim.views import ViewFile, ViewTable, register

    other = ViewTable(name="other", check=check_spec, columns=animation_columns,
                      files=(ViewFile("animate", (".gif",), lambda d, s, p: {}),))
    with pytest.raises(ValueError, match=r"'animate'.*taken by \[animation\]"):
        register(other)
