"""Each FMU's ``DefaultExperiment`` is that of the reference system it belongs to.

The values live in :mod:`wmr_fmi_tools.experiments`; here they are compared with
the systems' own constants (``wmr_apps.systems.omni3_flat``, ``wmr_apps.systems.wmr3_noslip``,
``wmr_apps.systems.wmr3_compliant``),
read from the built model descriptions with FMPy (exact: the same decimal
numbers), and FMPy's ``simulate_fmu``, told no step, is checked to use it.
"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from fmpy import read_model_description

from wmr_apps.systems import omni3_flat, wmr3_compliant, wmr3_noslip
from wmr_fmi_tools.host import ensure_built

pytestmark = pytest.mark.fmu

OMNI = ("Trajectory", "ComputedTorqueController", "PIDController", "LQRController",
        "LtiPdController", "OmniPlatform", "WheelTraction", "TerrainContact",
        "StabilityMonitor")
WMR3 = ("TorqueProfile", "WMR3NoSlip")
COMPLIANT = ("TorusContact", "WMR3Platform")


@pytest.fixture(scope="module")
def fmu_dir():
    return ensure_built()


@pytest.mark.parametrize("name", OMNI + WMR3 + COMPLIANT)
def test_default_experiment_is_the_reference_systems(fmu_dir, name):
    if name in OMNI:
        stop, step = omni3_flat.CIRCLE_STOP_TIME, omni3_flat.DEFAULT_STEP
    elif name in WMR3:
        stop, step = wmr3_noslip.STOP_TIME, wmr3_noslip.DEFAULT_STEP
    else:
        stop, step = wmr3_compliant.STOP_TIME, wmr3_compliant.DEFAULT_STEP
    de = read_model_description(str(fmu_dir / f"{name}.fmu")).defaultExperiment
    assert de is not None, f"{name}: no DefaultExperiment"
    assert (float(de.startTime), float(de.stopTime), float(de.stepSize)) == (0.0, stop, step)


def test_kinematics_fmu_has_none(fmu_dir):
    """WMR3Kinematics is in no reference system: no default is claimed."""
    assert read_model_description(str(fmu_dir / "WMR3Kinematics.fmu")).defaultExperiment is None


def test_fmpy_uses_the_default_step(fmu_dir):
    """FMPy given no step takes the FMU's (without it: stop/100 = 1e-4 s here).
    A fresh interpreter, which leaves with os._exit (TEAM.md, pythonfmu exit abort)."""
    code = ("import os, numpy as np, fmpy, sys; "
            f"r = fmpy.simulate_fmu({str(fmu_dir / 'Trajectory.fmu')!r}, stop_time=0.01); "
            "print(repr(float(np.diff(r['time']).max()))); sys.stdout.flush(); os._exit(0)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=300, env=os.environ.copy())
    assert out.returncode == 0, out.stderr
    assert abs(float(out.stdout.strip().splitlines()[-1]) - omni3_flat.DEFAULT_STEP) < 1e-12
