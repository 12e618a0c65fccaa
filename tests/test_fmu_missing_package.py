"""An FMU in a host whose Python lacks one of its packages fails at instantiation, naming it.

The host is FMPy in a subprocess whose PYTHONPATH starts with a folder holding
a package of the same name that fails to import (``control`` for
LQRController, ``scipy`` for any FMU): only that subprocess loses the package.
What pythonfmu 0.7.0 lets an FMU do (``wmr_fmi_tools.requirements``):
``fmi2Instantiate`` returns NULL (FMPy: "Failed to instantiate model"), the
logger callback gets exactly one message, with status fmi2Fatal (pythonfmu's
status for every Python exception) and only when the host switched logging
on, and one line ``wmr-fmi FMU error: ...`` goes to stderr whatever the host
does. The message names the FMU, the package, the import error and the fix.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FMUS = ROOT / "build" / "fmus"

pytestmark = pytest.mark.fmu

#: the host: FMPy's FMU2Slave with a logger callback that records (status, message)
HOST = r'''
import json, os, sys
from fmpy import extract, read_model_description
from fmpy.fmi2 import (FMU2Slave, defaultCallbacks, fmi2CallbackFunctions,
                       fmi2CallbackLoggerTYPE)
fmu, logging_on = sys.argv[1], sys.argv[2] == "1"
md = read_model_description(fmu)
log = []
def logger(env, instance, status, category, message):
    log.append([int(status), message.decode()])
callbacks = fmi2CallbackFunctions()
callbacks.logger = fmi2CallbackLoggerTYPE(logger)
callbacks.allocateMemory = defaultCallbacks.allocateMemory
callbacks.freeMemory = defaultCallbacks.freeMemory
slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), instanceName="probe",
                  modelIdentifier=md.coSimulation.modelIdentifier)
try:
    slave.instantiate(callbacks=callbacks, loggingOn=logging_on)
    outcome = "instantiated"
except Exception as e:
    outcome = f"{type(e).__name__}: {e}"
print("RESULT " + json.dumps({"outcome": outcome, "log": log}))
sys.stdout.flush()
os._exit(0)
'''
FMI2_FATAL = 4


def instantiate_without(package: str, fmu: str, tmp_path: Path, logging_on: bool = True):
    '''Instantiate ``build/fmus/<fmu>.fmu`` in FMPy in a subprocess where ``package``
    fails to import: (outcome, [(status, message)], stderr).'''
    shadow = tmp_path / "shadow" / package
    shadow.mkdir(parents=True)
    (shadow / "__init__.py").write_text(f"raise ImportError('no {package} here (test shadow)')\n")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(tmp_path / "shadow"), os.environ.get("PYTHONPATH", "")])}
    p = subprocess.run([sys.executable, "-c", HOST, str(FMUS / f"{fmu}.fmu"),
                        "1" if logging_on else "0"], capture_output=True, text=True,
                       timeout=300, env=env, cwd=tmp_path)
    line = next((ln for ln in p.stdout.splitlines() if ln.startswith("RESULT ")), None)
    assert line is not None, f"the host died (status {p.returncode}):\n{p.stdout}\n{p.stderr}"
    r = json.loads(line[len("RESULT "):])
    return r["outcome"], r["log"], p.stderr


def _fix_named(text: str, who: str, package: str) -> None:
    assert f"{who}: the Python package '{package}' does not import in the host's Python" in text
    assert f"ImportError: no {package} here (test shadow)" in text
    assert f"pip install {package}" in text and "python -m wmr_fmi_tools.env" in text


def test_lqr_without_control_fails_at_instantiation_naming_it(tmp_path):
    outcome, log, stderr = instantiate_without("control", "LQRController", tmp_path)
    assert outcome == "Exception: Failed to instantiate model"
    assert len(log) == 1, log  # one message, before anything else happens
    status, message = log[0]
    assert status == FMI2_FATAL  # pythonfmu 0.7.0: every Python exception is fatal
    _fix_named(message, "LQRController FMU", "control")
    errors = [ln for ln in stderr.splitlines() if ln.startswith("wmr-fmi FMU error: ")]
    assert len(errors) == 1
    _fix_named(errors[0], "LQRController FMU", "control")


def test_without_logging_the_message_is_still_on_stderr(tmp_path):
    '''pythonfmu forwards nothing unless loggingOn: the stderr line is what the user sees.'''
    outcome, log, stderr = instantiate_without("control", "LQRController", tmp_path,
                                               logging_on=False)
    assert outcome == "Exception: Failed to instantiate model" and log == []
    assert "wmr-fmi FMU error: LQRController FMU: the Python package 'control'" in stderr


def test_a_controller_that_does_not_need_control_still_instantiates(tmp_path):
    '''The check is per FMU: PIDController does not import python-control.'''
    outcome, log, _ = instantiate_without("control", "PIDController", tmp_path)
    assert outcome == "instantiated", log


def test_any_fmu_without_scipy_names_it(tmp_path):
    '''scipy is checked by wmr_fmi_tools' import, before the wrapper imports wmr_models.'''
    outcome, log, stderr = instantiate_without("scipy", "Trajectory", tmp_path)
    assert outcome == "Exception: Failed to instantiate model"
    assert len(log) == 1 and log[0][0] == FMI2_FATAL
    _fix_named(log[0][1], "wmr-fmi FMU", "scipy")
