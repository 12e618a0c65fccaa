"""Every FMU and system we build runs in Ecos' CLI from an empty environment, exit status 0.

Each run is exactly what the README tells a user of a non-Python host to do:
a shell started with ``env -i HOME=$HOME PATH=/usr/bin:/bin`` evaluates the
export lines of ``python -m wmr_fmi_tools.env --shell`` (nothing else of this
process's environment reaches it) and runs ``"$ECOS" simulate`` (ecospy 0.7.2)
on one ``build/fmus/*.fmu`` or ``build/systems/*.ssp``. Checked: exit status
0, and Ecos' CSV holds every step. Two ways this failed before, both measured
with Ecos: without ``PYTHONHOME`` the embedded interpreter took the Python
found on ``PATH`` (``/usr``) and numpy did not import (status 139 or -11, no
rows); and at the end of every run of TorusContact and WMR3Platform (and of
some of LQRController) Ecos wrote its results and then died with SIGSEGV in
``Py_Finalize`` (status 139), which ``wmr_fmi_tools.hostexit`` fixes.

``omni3_flat_io.ssp`` is an expected failure: Ecos 0.7.2 cannot read its
system-level connectors (status 1, a message; no crash).

The FMUs that crashed, and ``wmr3_compliant.ssp``, run in the fast tier; the
others (and the other systems) in the slow tier. Each run is short: 10 steps
of 1 ms for an FMU alone (its inputs at their start values), 20 steps of the
system's step for an ``.ssp`` (its ``default`` parameter set).
"""

from __future__ import annotations

import csv
import os
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from wmr_fmi_tools.env import ecos_binary, tbb_library

ROOT = Path(__file__).resolve().parents[1]
FMUS = ROOT / "build" / "fmus"
SYSTEMS = ROOT / "build" / "systems"
#: the FMUs and the system that crashed Ecos at exit (fast tier)
FAST = ("TorusContact", "WMR3Platform", "LQRController", "wmr3_compliant")
#: every FMU build_fmus.py writes into build/fmus (the two containers included)
ALL_FMUS = ("ComputedTorqueController", "LQRController", "LtiPdController", "Omni3Flat",
            "OmniPlatform", "PIDController", "StabilityMonitor", "TerrainContact",
            "TorqueProfile", "TorusContact", "Trajectory", "WMR3Kinematics", "WMR3NoSlip",
            "WMR3NoSlipRobot", "WMR3Platform", "WheelTraction")
#: system -> its communication step (the step it is built for)
ALL_SYSTEMS = {"omni3_flat": 2.5e-4, "omni3_flat_io": 2.5e-4, "omni3_flat_linearised": 2.5e-4,
               "wmr3_noslip": 1e-3, "wmr3_compliant": 5e-5}
#: systems Ecos 0.7.2 refuses to read (exit status 1, no crash): why
ECOS_CANNOT_READ = {"omni3_flat_io": "its connections from system-level connectors (no "
                    "startElement, valid SSP) stop Ecos 0.7.2 with \"No element named: \""}

pytestmark = [pytest.mark.fmu, pytest.mark.systems]


def _cases():
    for name in ALL_FMUS:
        yield pytest.param(FMUS / f"{name}.fmu", 1e-3, 10, id=name,
                           marks=() if name in FAST else pytest.mark.slow)
    for name, h in ALL_SYSTEMS.items():
        marks = [] if name in FAST else [pytest.mark.slow]
        if name in ECOS_CANNOT_READ:
            marks.append(pytest.mark.xfail(reason=ECOS_CANNOT_READ[name], strict=True))
        yield pytest.param(SYSTEMS / f"{name}.ssp", h, 20, id=f"{name}.ssp", marks=marks)


@pytest.fixture(scope="module")
def exports() -> str:
    """The export lines, from the interpreter running the tests (the README's step)."""
    if ecos_binary() is None or tbb_library() is None:
        pytest.fail("ecospy/tbb not installed: pip install -e .[dev]")
    proc = subprocess.run([sys.executable, "-m", "wmr_fmi_tools.env", "--shell"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "export PYTHONHOME=" in proc.stdout
    ecos = ecos_binary()
    if not os.access(ecos, os.X_OK):  # ecospy 0.7.2 installs it without (README: chmod +x)
        ecos.chmod(ecos.stat().st_mode | 0o111)
    return proc.stdout


@pytest.mark.parametrize("target, h, steps", list(_cases()))
def test_ecos_runs_it_from_an_empty_environment(exports, tmp_path, target, h, steps):
    stop = (steps + 0.5) * h  # Ecos adds h to its time and stops before passing stopTime
    extra = " --parameterSet default" if target.suffix == ".ssp" else ""
    script = (f"{exports}\ncd {shlex.quote(str(tmp_path))} && \"$ECOS\" simulate --path "
              f"{shlex.quote(str(target))} --stepSize {h!r} --stopTime {stop!r} "
              f"--noParallel{extra}")
    proc = subprocess.run(["env", "-i", f"HOME={Path.home()}", "PATH=/usr/bin:/bin",
                           "sh", "-c", script], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, f"Ecos exit status {proc.returncode}:\n{proc.stderr[-3000:]}"
    with open(tmp_path / f"{target.stem}.csv", newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    assert len(rows) == 1 + steps + 1, f"{len(rows) - 1} rows, want the start and {steps} steps"
