"""Model faults during a run, through the fault-injection FMU, and an interrupt.

The fault FMU (``badinput_fixtures/bi_fault_fmu.py``) raises, refuses a step,
returns NaN in a connected, a recorded-only or an in-loop output, or refuses
its initialization with a logged reason. Each run goes through ``wmr-cosim
run`` in the sandbox (``badinput_fixtures.harness``): exit status 1 (the run
failed), one error line naming instance, FMI call, variable and time (and
the FMU's own logged reason), no traceback, nothing outside the output and
temp folders, no temporary folder left, and the rows up to the failure kept
in ``results.csv`` (step 0.1 s from 0: a fault in the step ending at 0.6 s
keeps the 6 rows 0 .. 0.5 s).

The interrupt and the exit-time cleanup need a real process: ``python -m
cosim.cli`` is started with ``TMPDIR`` in the sandbox, sent SIGINT while it
runs, and must leave with 130, ``status: "interrupted"``, its rows, and an
empty ``TMPDIR``.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from badinput_fixtures.harness import (
    Box,
    box_env,
    check_cli,
    interrupt_once_started,
    scenario_text,
    snapshot,
    write_fault_ssp,
)

from cosim.cli import main
from cosim.recording import read_results

ROOT = Path(__file__).resolve().parents[1]


def _run(box: Box, capsys, rc: int, culprits: list[str], *options: str, **system):  # noqa: ANN001, ANN003, ANN202
    ssp = write_fault_ssp(box.inp / "faulty.ssp", **system)
    return check_cli(box, capsys, main, ["run", ssp, "--out", box.out, "--no-progress",
                                         *options], rc, *culprits)


# (id, system parameters, culprits, rows kept)
FAULTS = [
    ("exception-in-do-step", {"b": {"mode": 1, "fail_time": 0.5}},
     ["instance 'B'", "fmi2DoStep", "t = 0.5 s", "injected exception"], 6),
    ("do-step-refused", {"b": {"mode": 2, "fail_time": 0.5}},
     ["instance 'B'", "fmi2DoStep", "t = 0.5 s", "step refused"], 6),
    ("nan-connected-output", {"a": {"mode": 4, "fail_time": 0.5}},
     ["instance 'A'", "variable 'y'", "t = 0.6 s", "nan"], 6),
    ("nan-recorded-only-output", {"b": {"mode": 3, "fail_time": 0.5}},
     ["instance 'B'", "variable 'z'", "t = 0.6 s", "recorded output is nan"], 6),
    ("nan-inside-algebraic-loop", {"a": {"mode": 6, "k": 0.25, "u_limit": 3.0}, "loop": True},
     ["instance 'A'", "variable 'y'", "algebraic loop", "t = 0 s"], 0),
    ("init-refused-with-reason", {"a": {"mode": 5, "k": 0.0}},
     ["instance 'A'", "fmi2ExitInitializationMode", "k must be nonzero"], 0),
]


@pytest.mark.parametrize("system, culprits, rows", [c[1:] for c in FAULTS],
                         ids=[c[0] for c in FAULTS])
def test_model_fault(box: Box, capsys, system, culprits, rows):
    res = _run(box, capsys, 1, culprits, **system)
    s = res.summary
    assert s["status"] == "failed" and s["error_kind"] == "fmu" and s["rows"] == rows
    assert all(c in s["error"] for c in culprits)
    if rows:
        d = read_results(box.out / "results.csv")
        assert len(d["time"]) == rows and d["time"][-1] == pytest.approx(0.1 * (rows - 1))


def test_nonfinite_flagged_when_asked(box: Box, capsys):
    """``--nonfinite flag``: the run goes on, the NaN is recorded, flagged in the summary
    and on the terminal as one ``warning:`` line."""
    res = _run(box, capsys, 0, [], "--nonfinite", "flag", b={"mode": 3, "fail_time": 0.5})
    assert res.summary["status"] == "ok" and res.summary["rows"] == 11
    assert res.summary["nonfinite"] == [{"variable": "B.z", "first_time": pytest.approx(0.6)}]
    assert "warning: B.z is not finite from t = 0.6" in res.err


def test_events_are_warnings(box: Box, capsys):
    """An ``[[events]]`` condition (here the fault FMU's ``event`` output, standing for
    lift-off) is reported in the summary and as one terminal warning; the run is ok."""
    ssp = write_fault_ssp(box.inp / "faulty.ssp", a={"event_time": 0.5})
    sc = box.inp / "events.toml"
    sc.write_text(scenario_text(ssp, tables='[[events]]\nname = "lift-off"\n'
                                'when = "A.event > 0.5"\nmessage = "wheel 1 lost contact"\n'))
    res = check_cli(box, capsys, main, ["run", sc, "--out", box.out, "--no-progress"], 0)
    ev = res.summary["events"]
    assert [e["name"] for e in ev] == ["lift-off"] and ev[0]["first_time"] == pytest.approx(0.5)
    assert "warning: lift-off at t = 0.5 s: wheel 1 lost contact" in res.err
    assert "Warning" not in res.err  # no Python warning source lines


def test_interrupt_stops_at_step_boundary(box: Box):
    """SIGINT during the loop: exit 130, summary ``interrupted``, rows kept, temp removed."""
    ssp = write_fault_ssp(box.inp / "slow.ssp", b={"step_delay": 0.02})
    before = snapshot(box.root, (box.out, box.tmp))
    code, out, err = interrupt_once_started(
        box, ["cosim.cli", "run", ssp, "--out", box.out, "--no-progress", "--stop-time", "100"],
        box.out / "results.csv", 0.3)  # results.csv: the loop has started
    assert code == 130, err
    assert "Traceback" not in out + err
    errors = [line for line in err.splitlines() if "error:" in line]
    assert len(errors) == 1 and "interrupted" in errors[0], err
    s = json.loads((box.out / "summary.json").read_text())
    assert s["status"] == "interrupted" and s["error_kind"] == "interrupted"
    d = read_results(box.out / "results.csv")
    assert s["rows"] == len(d["time"]) >= 2 and d["time"][-1] < 100.0
    assert not list(box.tmp.iterdir()), "temporary folders left behind"
    assert snapshot(box.root, (box.out, box.tmp)) == before


@pytest.mark.parametrize("args, rc", [
    (["run", "{ssp}", "--out", "{out}", "--no-progress"], 0),
    (["run", "{ssp}", "--out", "{out}", "--no-progress", "--set", "B.mode=1",
      "--set", "B.fail_time=0.3"], 1),
    (["validate", "{ssp}"], 0),
    (["run", "{ssp}", "--out", "{out}", "--stop-time", "nan"], 2),
], ids=["ok-run", "failed-run", "validate", "invalid"])
def test_console_script_leaves_no_temp(box: Box, args, rc):
    """The console entry point ends through the normal interpreter exit: the SSP and FMU
    extraction folders must be gone, whatever the exit status."""
    ssp = write_fault_ssp(box.inp / "faulty.ssp")
    argv = [a.format(ssp=ssp, out=box.out) for a in args]
    res = subprocess.run([sys.executable, "-m", "cosim.cli", *argv], cwd=box.cwd,
                         env=box_env(box), capture_output=True, text=True, timeout=120)
    assert res.returncode == rc, res.stderr
    assert "Traceback" not in res.stdout + res.stderr
    assert not list(box.tmp.iterdir()), "temporary folders left behind"


FMUS = ROOT / "build" / "fmus"


@pytest.mark.systems
def test_robot_parameter_refused_with_the_fmu_reason(box: Box, capsys):
    """``M_p = 0``: the error quotes the OmniPlatform's own log message (the variable and
    its range), not only "fmi2ExitInitializationMode returned status 4"."""
    res = check_cli(box, capsys, main, [
        "run", ROOT / "build" / "systems" / "omni3_flat.ssp", "--out", box.out,
        "--no-progress", "--stop-time", "0.01", "--set", "M_p=0"], 1,
        "instance 'OmniPlatform'", "fmi2ExitInitializationMode", "M_p", "must be > 0")
    assert res.summary["status"] == "failed"


def test_fmu_log_written_on_request(box: Box, capsys):
    """``--fmu-log``: every category on, each instance's last messages in OUT/fmu_log.txt."""
    res = _run(box, capsys, 1, ["k must be nonzero"], "--fmu-log", a={"mode": 5, "k": 0.0})
    log = (box.out / "fmu_log.txt").read_text().splitlines()
    assert "A [error] BadInputFault: k must be nonzero (got 0)" in log
    assert res.summary["fmu_log"].endswith("fmu_log.txt")


@pytest.mark.slow
@pytest.mark.systems
def test_robot_lift_off_is_a_warning(box: Box, capsys):
    """The omni robot with its CoM 5 m high lifts a wheel within 3 ms (monolithic
    ``omni-curve-stability --set h_com=5``: lift-off and tip-over at 2.7 ms). The
    co-simulation of the same scenario must say so: lift-off and tip-over events as
    warnings and in the summary (negative N and tipover = 1 used to pass silently).
    The events are checked at the recorded points (every 10 ms here). The height is
    the system parameter ``h_com`` (it sets OmniPlatform.h_com and TerrainContact.h_com;
    the instances' own variables are refused, bound to it)."""
    sc = ROOT / "scenarios" / "omni3_curve_stability.toml"
    res = check_cli(box, capsys, main, [
        "run", sc, "--out", box.out, "--no-progress", "--stop-time", "0.02",
        "--set", "h_com=5"], 1, "min_xi")  # the scenario's own xi >= 0 check fails too
    names = [e["name"] for e in res.summary["events"]]
    assert names == ["lift-off", "tip-over"] and res.summary["status"] == "ok"
    assert "warning: lift-off at t = 0.01 s" in res.err
    assert "warning: tip-over at t = 0.01 s" in res.err
