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

import numpy as np
import pytest

from wmr_fmi_tools.host import FMU_NAMES, ensure_built

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.fmu
N_STEPS = 10

_REF = ("x_ref", "y_ref", "psi_ref", "vx_ref", "vy_ref", "psi_dot_ref")
#: (from instance, output, to instance, input)
CONNECTIONS = (
    [("Trajectory", v, "PIDController", v) for v in _REF]
    + [("PIDController", f"tau[{i}]", "OmniPlatform", f"tau[{i}]") for i in (1, 2, 3)]
    + [("TerrainContact", "N[1]", "WheelTraction", "N"),
       ("OmniPlatform", "omega[1]", "WheelTraction", "omega"),
       ("OmniPlatform", "v_roll[1]", "WheelTraction", "v_roll"),
       ("WheelTraction", "F_t", "OmniPlatform", "F_t[1]")]
    + [("Trajectory", v, "LtiPdController", v) for v in _REF]
)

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
for con in json.loads(sys.argv[3]):
    c(*con)
N_STEPS = int(sys.argv[4])
ok = ex.simulate_until(target_time=N_STEPS * H_NS)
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


def _our_master_run(fmu_dir: Path) -> dict:
    """The same nine FMUs and connections through our master, libcosim's way: Jacobi with
    the direct exchange and two initial exchange passes (cosim.algorithms: what libcosim
    0.11 does; equal to it to rounding on omni3_flat, tests/test_cosim_libcosim.py)."""
    import warnings

    from cosim import System, simulate

    s = System("all9")
    for n in FMU_NAMES:
        s.add_instance(n, fmu_dir / f"{n}.fmu")
    for a, va, b, vb in CONNECTIONS:
        s.connect(f"{a}.{va}", f"{b}.{vb}")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # unconnected inputs (measured states) are intended
        d = simulate(s, stop_time=N_STEPS * 0.01, step_size=0.01, keep_in_memory=True,
                     algorithm_options={"exchange": "direct", "init_passes": 2}).data
    return d


def test_all_fmus_step_in_libcosim(fmu_dir):
    """All nine FMUs step in libcosim, and every Real libcosim reports after 10 steps of
    10 ms equals our master's libcosim-style run of the same system to 1e-9 (times
    max(1, |value|)): both hosts call the same FMU code in the same order, only the time
    arithmetic rounds differently. (Longer runs drift apart: at h = 10 ms the explicit
    coupling of the stiff traction chatters and amplifies those roundings to 1e-5 by
    0.5 s.) Exception, measured and left for the master's owner: LtiPdController.tau
    leads libcosim's by one step of the reference (0.0043 N m): our direct exchange
    records it after its inputs of t_n+1 are set, libcosim before.

    The host comparison catches host faults (exchange order, init passes, a lost
    connection) but not an FMU's physics, which both hosts share; for that, the free
    wheels' spin-up is checked against I_w omega' = tau. Planted fault caught (scratch
    run, OmniPlatform rebuilt with theta_ddot = (-tau - r F_t)/I_w): the old checks
    (x != 0, xi > 0) pass, the spin-up check fails."""
    from wmr_models.traction import PeakedCurve, TractionModel

    proc = subprocess.run([sys.executable, "-c", CHILD, str(fmu_dir), json.dumps(FMU_NAMES),
                           json.dumps(CONNECTIONS), str(N_STEPS)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    assert res["ok"] and res["time_ns"] == N_STEPS * 10_000_000
    last = res["last"]
    w = last["WheelTraction"]
    F, _, _ = TractionModel(PeakedCurve()).evaluate(w["omega"], w["v_roll"], w["N"])
    assert w["F_t"] == pytest.approx(F, rel=1e-12, abs=1e-12)
    assert w["N"] == pytest.approx(last["TerrainContact"]["N[1]"], rel=1e-15)
    assert last["Trajectory"]["x_ref"] == pytest.approx(0.5 * 0.1, rel=1e-12)  # at t = 0.1 s
    # the PD twin and the PID see the same inputs (measured state 0): same torques
    for i in (1, 2, 3):
        assert last["LtiPdController"][f"tau[{i}]"] == pytest.approx(
            last["PIDController"][f"tau[{i}]"], rel=1e-9, abs=1e-9)
    series = _our_master_run(fmu_dir)
    ours = {k: float(v[-1]) for k, v in series.items() if k != "time"}
    compared = 0
    for inst, values in last.items():
        for var, v in values.items():
            key = f"{inst}.{var}"
            if key in ours and not key.startswith("LtiPdController.tau"):
                assert abs(ours[key] - v) <= 1e-9 * max(1.0, abs(v)), (key, ours[key], v)
                compared += 1
    assert compared > 50
    # physics, independent of the library: wheels 2 and 3 carry no traction (F_t[2], F_t[3]
    # unconnected = 0), so each spins up freely, I_w omega' = tau, under the torque held
    # over each step (recorded row k is the input of step k): omega(t_N) = h/I_w sum tau_k
    for i in (2, 3):
        tau = series[f"PIDController.tau[{i}]"][:-1]
        expect = 0.01 / 2.0 * float(np.sum(tau))  # I_w = 2 kg m2 (the FMU default)
        assert abs(expect) > 1e-3
        assert last["OmniPlatform"][f"omega[{i}]"] == pytest.approx(expect, rel=1e-9)
