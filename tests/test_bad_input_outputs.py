"""What a run writes and how big it may get: containment, the results stream, size limits.

- A plot file written through a link inside ``--out`` that points out of it is
  refused (``cosim.safefiles.inside`` resolves links); the sandbox's snapshot
  (``badinput_fixtures.harness``) sees any file that escaped.
- ``results.csv`` has its header on disk as soon as the run starts and rows at
  least every second: a run killed with SIGKILL keeps its rows.
- Sizes that grow memory, disk or time are refused before the run with the
  parameter, its size, the limit and the environment variable that raises it
  (tested with small limits, so a missing guard fails rather than fills the
  machine): ``n_out`` / ``t_end`` of ``wmr-cases``, the co-simulation's number
  of macro steps, the scenario file's size.
- A value echoed back in an error is cut (a 2 MB string is not printed whole).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from badinput_fixtures.harness import (
    Box,
    box_env,
    check_cli,
    scenario_text,
    write_fault_ssp,
)

from cosim.cli import main
from cosim.errors import ScenarioError
from cosim.recording import CsvRecorder, read_results
from cosim.safefiles import inside
from wmr_apps.cases import coerce_params, get_case
from wmr_apps.cases.cli import main as cases_main


@pytest.fixture()
def ssp(box: Box) -> Path:
    return write_fault_ssp(box.inp / "faulty.ssp")


# ----------------------------------------------------------------- containment
def test_inside_resolves_links(tmp_path):
    out, away = tmp_path / "out", tmp_path / "away"
    (out / "real").mkdir(parents=True)
    away.mkdir()
    (out / "out-link").symlink_to(away)
    (out / "in-link").symlink_to(out / "real")
    assert inside(out, "in-link/p.png", "plot") == (out / "real" / "p.png").resolve()
    with pytest.raises(ScenarioError, match="leads outside"):
        inside(out, "out-link/p.png", "plot")


def test_plot_through_a_link_out_of_the_output_folder_is_refused(box: Box, capsys, ssp):
    box.out.mkdir()
    (box.root / "elsewhere").mkdir()
    (box.out / "figs").symlink_to(box.root / "elsewhere")
    toml = box.inp / "plot.toml"
    toml.write_text(scenario_text(ssp, "", '[[plots]]\nfile = "figs/p.png"\ny = ["B.y"]\n'))
    check_cli(box, capsys, main, ["run", toml, "--out", box.out, "--no-progress"], 2,
              "plot file", "figs/p.png", "leads outside")
    assert not list((box.root / "elsewhere").iterdir())


# ----------------------------------------------------------------- results stream
def test_header_at_once_and_rows_every_second(tmp_path, monkeypatch):
    now = [100.0]
    monkeypatch.setattr(CsvRecorder, "clock", staticmethod(lambda: now[0]))
    rec = CsvRecorder(tmp_path / "results.csv", ["A.y"], chunk=2000)
    assert (tmp_path / "results.csv").read_text() == "time,A.y\n"  # on disk, not buffered
    for k in range(3):
        rec.append(0.1 * k, np.array([float(k)]))
    assert len((tmp_path / "results.csv").read_text().splitlines()) == 1  # buffered
    now[0] += 1.0
    rec.append(0.3, np.array([3.0]))
    assert len((tmp_path / "results.csv").read_text().splitlines()) == 5  # flushed
    rec.close()


def test_killed_run_keeps_its_rows(box: Box, ssp):
    """SIGKILL 2 s into a long run (20 ms per step): results.csv has the header and
    the rows up to about the last second (chunks of 2000 rows alone would keep none)."""
    slow = write_fault_ssp(box.inp / "slow.ssp", b={"step_delay": 0.02})
    proc = subprocess.Popen([sys.executable, "-m", "cosim.cli", "run", str(slow), "--out",
                             str(box.out), "--no-progress", "--stop-time", "100"],
                            cwd=box.cwd, env=box_env(box), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        csv = box.out / "results.csv"
        while not (csv.exists() and csv.stat().st_size > 0):
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.02)
        assert csv.read_text().startswith("time,")
        time.sleep(2.0)
        proc.send_signal(signal.SIGKILL)
        proc.wait(30)
    finally:
        if proc.poll() is None:
            proc.kill()
    d = read_results(csv)
    assert len(d["time"]) >= 5 and d["time"][-1] < 100.0


# ----------------------------------------------------------------- size limits
@pytest.mark.parametrize("case, key, value, env", [
    ("torus-single-dynamics", "n_out", "101", "WMR_MAX_N_OUT"),
    ("omni-line-pid", "t_end", "101", "WMR_MAX_T_END"),
    ("omni-circle-model-based", "revolutions", "101", "WMR_MAX_REVOLUTIONS"),
], ids=["n_out", "t_end", "revolutions"])
def test_case_size_is_refused_with_its_limit(case, key, value, env, monkeypatch):
    monkeypatch.setenv(env, "100")
    with pytest.raises(ValueError) as ei:
        coerce_params(get_case(case), {key: value})
    msg = str(ei.value)
    assert f"{key} = 101" in msg and "limit 100" in msg and env in msg
    monkeypatch.setenv(env, "200")  # the documented way to raise it
    assert coerce_params(get_case(case), {key: value})[key] == float(value)


def test_case_billion_samples_refused_at_once(box: Box, capsys):
    t0 = time.perf_counter()
    check_cli(box, capsys, cases_main, ["run", "torus-single-dynamics", "--out", box.out,
                                        "--set", "n_out=1000000000"], 2,
              "n_out = 1000000000", "limit", "WMR_MAX_N_OUT")
    check_cli(box, capsys, cases_main, ["run", "omni-line-pid", "--out", box.out,
                                        "--set", "t_end=1e9"], 2,
              "t_end = 1000000000.0", "WMR_MAX_T_END")
    assert time.perf_counter() - t0 < 5.0


def test_cosim_steps_are_bounded(box: Box, capsys, ssp, monkeypatch):
    """stop time 1e9 s at 0.1 s: 1e10 macro steps, refused under the default 1e8; a
    small WMR_MAX_STEPS refuses 1 s at 0.1 s (10 steps) and the 10 steps pass at 10."""
    check_cli(box, capsys, main, ["run", ssp, "--out", box.out, "--no-progress",
                                  "--stop-time", "1e9"], 2, "1e+10 macro steps", "limit 1e+08",
              "WMR_MAX_STEPS")
    monkeypatch.setenv("WMR_MAX_STEPS", "9")
    check_cli(box, capsys, main, ["run", ssp, "--out", box.out, "--no-progress"], 2,
              "10 macro steps", "limit 9")
    monkeypatch.setenv("WMR_MAX_STEPS", "10")
    check_cli(box, capsys, main, ["run", ssp, "--out", box.out, "--no-progress"], 0)


def test_scenario_file_size_is_bounded(box: Box, capsys, ssp, monkeypatch):
    toml = box.inp / "big.toml"
    toml.write_text(scenario_text(ssp) + "#" + "x" * 5000 + "\n")
    monkeypatch.setenv("WMR_MAX_INPUT_BYTES", "4096")
    check_cli(box, capsys, main, ["run", toml, "--out", box.out, "--no-progress"], 2,
              "big.toml", "more than the limit 4096", "WMR_MAX_INPUT_BYTES")


# ----------------------------------------------------------------- echoed values
def test_long_value_is_cut_in_the_error(box: Box, capsys, ssp):
    huge = "9" * 300 + "x" * (2 * 1024**2)
    toml = box.inp / "long.toml"
    toml.write_text(scenario_text(ssp, f'stop_time = "{huge}"'))
    res = check_cli(box, capsys, main, ["run", toml, "--out", box.out, "--no-progress"], 2,
                    "stop_time", "characters)")
    assert len(res.err) < 3000


def test_long_option_value_is_cut(box: Box, capsys, ssp):
    res = check_cli(box, capsys, main, ["run", ssp, "--out", box.out, "--no-progress",
                                        "--set", "A.b=" + "y" * 100_000], 2, "A.b")
    assert len(res.err) < 3000
    res = check_cli(box, capsys, cases_main, ["run", "omni-line-pid", "--out", box.out,
                                              "--set", "t_end=" + "y" * 100_000], 2, "t_end")
    assert len(res.err) < 3000


def test_environment_limit_must_be_a_number(box: Box, capsys, ssp, monkeypatch):
    monkeypatch.setenv("WMR_MAX_STEPS", "lots")
    check_cli(box, capsys, main, ["run", ssp, "--out", box.out, "--no-progress"], 2,
              "WMR_MAX_STEPS", "not a number")


def test_no_limit_variable_left_set():
    assert not any(k.startswith("WMR_MAX_") for k in os.environ)
