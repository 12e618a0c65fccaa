"""The ``wmr3_compliant`` system (8 FMUs) co-simulated, against two independent references.

1. Our Jacobi vs the monolithic :func:`wmr_models.wmr3_compliant.simulate_compliant`
   of the same model (same library functions, one ODE, LSODA at rtol 1e-9):
   the co-simulation differs from it only by the exchange, a zero-order hold
   of the contact and traction forces over the macro step h (the platform
   FMU's RK4 error is O(h^4), far smaller), so the difference is O(h).
   The stiffest coupled mode is the lateral slip of a wheel: slip stiffness
   mu'(0) N / v_eps = 20 x 43 N / 0.1 m/s = 8.6e3 N s/m (mu'(0) = 2 mu_peak /
   slip_peak) on an effective mass below 1 kg, a time constant below 0.12 ms.
   A force held over h is explicit Euler on it: stable only for h < 2 tau_eff.
   Measured: at h = 1e-4 s the lateral force flips sign every step at the
   friction limit (a period-2 limit cycle, +-65 N) while the pose stays within
   3e-6 m (it averages out); at h = 5e-5 s it is smooth. So the system's default step is 5e-5 s.
2. libcosim running the written .ssp vs our Jacobi with libcosim's exchange
   (``exchange="direct"``) and initialization (``init_passes=2``, see
   tests/test_interop_ssp.py): same FMUs, same arithmetic, 1e-9 m (the issue's).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from wmr_apps.systems.wmr3_compliant import DEFAULT_STEP, TORQUES, TRACTION, wmr3_compliant_system
from wmr_fmi_tools.host import ensure_built

# The host's wmr_models first (module level, before any FMU is loaded): an FMU loaded
# in this process imports the wmr_models bundled in its extraction folder if none is
# loaded yet, and that folder is gone after the run, so later imports of other
# wmr_models modules in this process (other tests) would fail.
from wmr_models.surfaces import Plane
from wmr_models.traction import PeakedCurve
from wmr_models.wmr3_compliant import CompliantModel, compliant_equilibrium, simulate_compliant

pytestmark = pytest.mark.fmu

ROOT = Path(__file__).resolve().parents[1]
WHEELS = (1, 2, 3)
REC = (["WMR3Platform.x_c", "WMR3Platform.y_c", "WMR3Platform.z_c", "WMR3Platform.gamma",
        "StabilityMonitor.xi"] + [f"TorusContact{i}.N" for i in WHEELS]
       + [f"WheelTraction{i}.F_lat" for i in WHEELS])  # fmt: skip


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_built()


def _system(fmu_dir: Path, T: float, h: float):
    s = wmr3_compliant_system(fmu_dir)
    s.experiment.stop_time, s.experiment.step_size = T, h
    return s


def _jacobi(fmu_dir: Path, T: float, h: float, **options) -> dict[str, np.ndarray]:
    from cosim import simulate

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = simulate(_system(fmu_dir, T, h), keep_in_memory=True, record=REC,
                     algorithm_options=options or None).data  # fmt: skip
    return {k: np.asarray(v) for k, v in d.items()}


def _reference(T: float, dt: float = 1e-3):
    """The monolithic run with the system's parameters (TorusContact's defaults k_n, c_n
    are ContactLaw's; the traction parameters are the system's TRACTION)."""
    model = CompliantModel(curve=PeakedCurve(TRACTION["mu_peak"], TRACTION["slip_peak"],
                                             TRACTION["slide_ratio"]),
                           v_eps=TRACTION["v_eps"])  # fmt: skip
    a = [TORQUES[f"a[{i}]"] for i in WHEELS]
    b = [TORQUES[f"b[{i}]"] for i in WHEELS]

    def tq(t, X):
        return [a[i] + b[i] * t for i in range(3)]

    X0 = compliant_equilibrium(model, Plane(), 0.0, 0.0, math.pi / 2)  # WMR3Platform's start
    return simulate_compliant(model, Plane(), X0, tq, T, n_out=int(round(T / dt)) + 1,
                              rtol=1e-9, atol=1e-11)  # fmt: skip


def _differences(d: dict[str, np.ndarray], ref) -> dict[str, float]:
    k = np.minimum(np.searchsorted(d["time"], ref.t - 1e-12), len(d["time"]) - 1)
    assert np.allclose(d["time"][k], ref.t, atol=1e-12)
    pose = np.column_stack([d[f"WMR3Platform.{v}"][k] for v in ("x_c", "y_c", "z_c")])
    N = np.column_stack([d[f"TorusContact{i}.N"][k] for i in WHEELS])
    return {"pose": float(np.max(np.linalg.norm(pose - ref.X[:, :3], axis=1))),
            "gamma": float(np.max(np.abs(d["WMR3Platform.gamma"][k] - ref.X[:, 3]))),
            "N": float(np.max(np.abs(N - ref.N))),
            "xi": float(np.max(np.abs(d["StabilityMonitor.xi"][k] - ref.xi)))}  # fmt: skip


def _flip(d: dict[str, np.ndarray]) -> float:
    """Largest step-to-step change of a lateral force (N): the period-2 limit cycle."""
    return max(float(np.max(np.abs(np.diff(d[f"WheelTraction{i}.F_lat"])))) for i in WHEELS)


def test_jacobi_matches_the_monolithic_reference(fmu_dir):
    """20 ms at the system's default step 5e-5 s (400 steps: the drop onto the contact
    springs, the start).

    Measured differences: pose 1e-6 m, N 0.15 N, xi 0.4 N. Tolerances: 1e-5 m
    (40x below the static contact deflection of 0.4 mm), 1 N on loads of 43-66 N
    (1.5 %), 2 N on xi of about 150 N; and no lateral-force flip above 5 N per step
    (at 1e-4 s it is 130 N)."""
    T = 0.02
    d = _jacobi(fmu_dir, T, DEFAULT_STEP)
    diff = _differences(d, _reference(T))
    assert _flip(d) < 5.0
    assert diff["pose"] < 1e-5 and diff["gamma"] < 1e-5, diff
    assert diff["N"] < 1.0 and diff["xi"] < 2.0, diff


@pytest.mark.slow
def test_jacobi_difference_is_first_order_in_h_and_1e4_is_unstable(fmu_dir):
    """50 ms (the largest differences are in the drop onto the contacts, the first
    20 ms; over 0.3 s they were the same): at h = 1e-4 s the lateral slip loop is at
    the stability limit (F_lat flips by more than 50 N per step); at 5e-5 and 2.5e-5 s
    it is smooth and the differences to the monolithic run in pose and N shrink like
    h (measured ratio 2.0 per halving; asserted 1.5-3: first order with a margin)."""
    T = 0.05
    ref = _reference(T)
    assert _flip(_jacobi(fmu_dir, T, 1e-4)) > 50.0
    diffs = []
    for h in (5e-5, 2.5e-5):
        d = _jacobi(fmu_dir, T, h)
        assert _flip(d) < 5.0, h
        diffs.append(_differences(d, ref))
    for key in ("pose", "N"):
        ratio = diffs[0][key] / diffs[1][key]
        assert 1.5 < ratio < 3.0, (key, diffs)
    assert diffs[0]["pose"] < 1e-5 and diffs[0]["N"] < 1.0, diffs


LIBCOSIM_CHILD = r"""
import json, os, sys, tempfile, zipfile
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
log_output_level(CosimLogLevel.ERROR)
ssp, T, signals = sys.argv[1], float(sys.argv[2]), json.loads(sys.argv[3])
d = tempfile.mkdtemp()
zipfile.ZipFile(ssp).extractall(d)
ex = CosimExecution.from_ssp_file(d)
obs = CosimObserver.create_time_series()
ex.add_observer(obs)
refs = {}
for s in signals:
    inst, var = s.split(".", 1)
    i = ex.slave_index_from_instance_name(inst)
    refs[s] = (i, next(v.reference for v in ex.slave_variables(i) if v.name.decode() == var))
    obs.start_time_series(*refs[s], CosimVariableType.REAL)
ex.simulate_until(int(round(T * 1e9)))
out = {}
for s, r in refs.items():
    t, _, vals = obs.time_series_real_samples(*r, 0, 1_000_000)
    out[s] = list(vals)
out["time"] = [x * 1e-9 for x in t]
print(json.dumps(out))
sys.stdout.flush()
os._exit(0)
"""


def test_ssp_in_libcosim_equals_our_jacobi_with_its_exchange(fmu_dir, tmp_path):
    """The written .ssp (10 ms, 200 steps of 5e-5 s) in libcosim with nothing but the
    file, and in our Jacobi with libcosim's exchange: pose to 1e-9 m, loads to 1e-6 N."""
    from cosim.ssp import write_ssp

    T, h = 0.01, 5e-5
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ssp = write_ssp(_system(fmu_dir, T, h), tmp_path / "wmr3_compliant.ssp")
    signals = REC[:3] + [f"TorusContact{i}.N" for i in WHEELS]
    proc = subprocess.run([sys.executable, "-c", LIBCOSIM_CHILD, str(ssp), str(T),
                           json.dumps(signals)], capture_output=True, text=True,
                          cwd=ROOT, timeout=600)  # fmt: skip
    if "No module named 'libcosimpy'" in proc.stderr:
        pytest.skip("libcosimpy not installed")
    assert proc.returncode == 0, proc.stderr[-3000:]
    lc = json.loads(proc.stdout.strip().splitlines()[-1])
    ours = _jacobi(fmu_dir, T, h, exchange="direct", init_passes=2)
    m = len(lc["time"])
    assert m >= round(T / h)
    np.testing.assert_allclose(ours["time"][:m], lc["time"], rtol=0, atol=1e-12)
    for s in signals:
        tol = 1e-6 if s.endswith(".N") else 1e-9
        np.testing.assert_allclose(ours[s][:m], lc[s], rtol=0, atol=tol, err_msg=s)
    assert max(lc["TorusContact1.N"]) > 10.0  # the wheels are loaded
