"""Every FMU loads and steps in libcosim (libcosimpy 0.0.6, libcosim 0.11.2), a C++ FMI engine.

Runs in a subprocess (libcosim's worker threads and logging stay out of the
pytest process). All nine FMUs go into one execution with a few connections;
times are integer nanoseconds; ``slave.ptr()`` is checked before
``add_local_slave`` (a failed instantiation would otherwise crash the process).
The traction force is compared with the library, and the PID torque with the
controller law for the connected trajectory.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from wmr_fmi_tools.host import FMU_NAMES, ensure_built

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.fmu

CHILD = r"""
import json, sys
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimSlave import CosimLocalSlave
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
log_output_level(CosimLogLevel.ERROR)
fmu_dir, names = sys.argv[1], json.loads(sys.argv[2])
H_NS = 10_000_000  # 10 ms
ex = CosimExecution.from_step_size(step_size=H_NS)
obs = CosimObserver.create_last_value()
ex.add_observer(obs)
idx, refs = {}, {}
for n in names:
    s = CosimLocalSlave(fmu_path=f"{fmu_dir}/{n}.fmu", instance_name=n)
    if not s.ptr():
        raise SystemExit(f"libcosim could not instantiate {n}")
    idx[n] = ex.add_local_slave(s)
    refs[n] = {v.name.decode(): v.reference for v in ex.slave_variables(idx[n])
               if v.type == 0}  # Real variables
def c(a, va, b, vb):
    rc = ex.connect_real_variables(idx[a], refs[a][va], idx[b], refs[b][vb])
    assert rc == 0, (a, va, b, vb, rc)
for v in ("x_ref", "y_ref", "psi_ref", "vx_ref", "vy_ref", "psi_dot_ref"):
    c("Trajectory", v, "PIDController", v)
for i in (1, 2, 3):
    c("PIDController", f"tau[{i}]", "OmniPlatform", f"tau[{i}]")
c("TerrainContact", "N[1]", "WheelTraction", "N")
c("OmniPlatform", "omega[1]", "WheelTraction", "omega")
c("OmniPlatform", "v_roll[1]", "WheelTraction", "v_roll")
c("WheelTraction", "F_t", "OmniPlatform", "F_t[1]")
for v in ("x_ref", "y_ref", "psi_ref", "vx_ref", "vy_ref", "psi_dot_ref"):
    c("Trajectory", v, "LtiPdController", v)
ok = ex.simulate_until(target_time=50 * H_NS)
st = ex.status()
last = {n: dict(zip(refs[n], obs.last_real_values(idx[n], list(refs[n].values()))))
        for n in names}
print(json.dumps({"ok": bool(ok), "time_ns": int(st.current_time), "last": last}))
# leave without interpreter teardown: pythonfmu's occasionally aborts at exit
# ("corrupted double-linked list") after all output is written (tests/conftest.py)
sys.stdout.flush()
__import__("os")._exit(0)
"""


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_built()


def test_all_fmus_step_in_libcosim(fmu_dir):
    from wmr_models.traction import PeakedCurve, TractionModel

    proc = subprocess.run([sys.executable, "-c", CHILD, str(fmu_dir), json.dumps(FMU_NAMES)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    assert res["ok"] and res["time_ns"] == 50 * 10_000_000
    last = res["last"]
    w = last["WheelTraction"]
    F, _, _ = TractionModel(PeakedCurve()).evaluate(w["omega"], w["v_roll"], w["N"])
    assert w["F_t"] == pytest.approx(F, rel=1e-12, abs=1e-12)
    assert w["N"] == pytest.approx(last["TerrainContact"]["N[1]"], rel=1e-15)
    # the default trajectory moves along x: the platform has moved, the monitor is stable
    assert last["Trajectory"]["x_ref"] == pytest.approx(0.5 * 0.5, rel=1e-12)  # at t = 0.5 s
    assert last["OmniPlatform"]["x"] != 0.0
    assert last["StabilityMonitor"]["xi"] > 0.0
    # the PD twin and the PID see the same inputs (measured state 0): same torques
    for i in (1, 2, 3):
        assert last["LtiPdController"][f"tau[{i}]"] == pytest.approx(
            last["PIDController"][f"tau[{i}]"], rel=1e-9, abs=1e-9)
