"""Bad parameters are refused with a logged message naming the variable and range;
NaN inputs are reported and never enter the state; library failures are reported.

pythonfmu 0.7.0 maps every Python exception to fmi2Fatal (its C++ layer has no
path to fmi2Error), and frees the Python object: a refused instance is dead. So
each bad-parameter case runs in its own subprocess, and the test accepts
fmi2Error (3) or fmi2Fatal (4) as "refused".
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from wmr_fmi_tools.host import Instance, ensure_built

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.fmu

CHILD = r"""
import json, sys
from wmr_fmi_tools.host import Instance
from cosim.errors import FMUError
from fmpy.fmi1 import FMICallException
fmu, params = sys.argv[1], json.loads(sys.argv[2])
inst = Instance(__import__("pathlib").Path(fmu), "bad", initialize=False)
status, call = 0, ""
try:
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    call = "set"
    inst.set(**params)
    call = "exitInitializationMode"
    inst.fmu.exitInitializationMode()
    call = "ok"
except (FMICallException, FMUError) as e:
    status = int(e.status)
print(json.dumps({"status": status, "call": call, "messages": inst.messages}))
# leave without interpreter teardown: pythonfmu's occasionally aborts at exit
# ("corrupted double-linked list") after all output is written (tests/conftest.py)
sys.stdout.flush()
__import__("os")._exit(0)
"""

#: (FMU, parameters, words the error message must contain, the call that refuses)
CASES = [
    ("WheelTraction", {"r": -0.1}, ["r", "[0.0, 10.0]"], "set"),
    ("WheelTraction", {"slip_peak": 1.0}, ["slip_peak", "(0.0, 1.0)"], "exitInitializationMode"),
    ("WheelTraction", {"model": 7}, ["model", "[0, 3]"], "set"),
    ("OmniPlatform", {"M_p": 0.0}, ["M_p", "> 0"], "exitInitializationMode"),
    ("OmniPlatform", {"I_w": float("nan")}, ["I_w", "finite"], "set"),
    ("TerrainContact", {"slope": 2.0}, ["slope", "[0.0, 1.57"], "set"),
    ("TerrainContact", {"L[1]": 0.0, "L[2]": 0.0, "L[3]": 0.0}, ["singular"],
     "exitInitializationMode"),
    ("Trajectory", {"radius": 0.0}, ["radius", "> 0"], "exitInitializationMode"),
    ("PIDController", {"Kp": -1.0}, ["Kp", "[0.0, 1000000000.0]"], "set"),
    ("LQRController", {"r_tau": 0.0}, ["r_tau", "> 0"], "exitInitializationMode"),
    ("StabilityMonitor", {"mass": -5.0}, ["mass", "[0.0, 1000000.0]"], "set"),
    ("LtiPdController", {"tau_max": 0.0}, ["tau_max", "> 0"], "exitInitializationMode"),
]


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_built()


@pytest.mark.parametrize("name,params,words,call", CASES,
                         ids=[f"{c[0]}-{'-'.join(c[1])}" for c in CASES])
def test_bad_parameter_is_refused_with_named_range(fmu_dir, name, params, words, call):
    proc = subprocess.run(
        [sys.executable, "-c", CHILD, str(fmu_dir / f"{name}.fmu"), json.dumps(params)],
        capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    assert res["status"] in (3, 4), res  # fmi2Error or (pythonfmu) fmi2Fatal
    assert res["call"] == call, res
    errors = [m for s, c, m in res["messages"] if s >= 3 and c == "logStatusError"]
    assert errors, res
    assert all(w in errors[0] for w in words), errors[0]


def test_nan_input_is_reported_and_does_not_enter_the_state(fmu_dir):
    inst = Instance(fmu_dir / "OmniPlatform.fmu", "nan")
    try:
        inst.set(**{"F_t[1]": 10.0})
        assert inst.step(0.01) == 0
        before = inst.getv(["x", "y", "psi", "vx"])
        inst.set(**{"F_t[2]": math.nan})
        assert any("F_t[2]" in m and s == 3 for s, _, m in inst.messages)
        assert math.isnan(inst.get1("ax"))  # feedthrough of the NaN is visible ...
        assert not math.isnan(inst.get1("x"))  # ... the state is not touched
        assert inst.step(0.01) == 2  # fmi2Discard
        assert any("discarded" in m and "F_t[2]" in m for _, _, m in inst.messages)
        inst.set(**{"F_t[2]": 0.0})
        assert np_equal(inst.getv(["x", "y", "psi", "vx"]), before)
        assert inst.step(0.01) == 0  # recovers once the input is finite again
    finally:
        inst.close()


def np_equal(a, b) -> bool:
    return bool((a == b).all())


def test_singular_support_polygon_is_reported_not_crashed(fmu_dir):
    inst = Instance(fmu_dir / "StabilityMonitor.fmu", "sing")
    try:
        # all three contacts on one line
        inst.set(**{"contact[2].y": 0.0, "contact[3].y": 0.0, "contact[3].x": 0.1})
        assert math.isnan(inst.get1("xi"))
        msgs = [m for s, _, m in inst.messages if s == 3]
        assert any("outputs undefined" in m and "collinear" in m for m in msgs), msgs
        assert inst.step(0.01) == 2
        inst.set(**{"contact[2].y": 0.43, "contact[3].y": -0.43, "contact[3].x": -0.25})
        assert inst.get1("xi") > 0
        assert inst.step(0.01) == 0
    finally:
        inst.close()
