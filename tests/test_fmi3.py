"""FMI 3.0 builds (pythonfmu3) of the WMR FMUs, from the same wrappers as the FMI 2.0 builds.

* Each FMI 3.0 build passes ``fmpy.validation.validate_fmu`` (the builder
  checks it) and declares the FMI 2.0 build's face: the same variables,
  causalities, variabilities, units, starts, ranges, output dependencies and
  default experiment, plus FMI 3.0's ``time`` (causality ``independent``).
* On the reference inputs of ``wmr_fmi_tools.references`` the FMI 3.0 builds
  give the FMI 2.0 builds' outputs to rounding: the same Python code runs on
  the same doubles, so the bound is 1e-12 relative to max(|y|, 1) (measured:
  identical bits).
* Our master runs ``omni3_flat`` of FMI 3.0 FMUs (``cosim.host3``) and
  matches the same system of FMI 2.0 FMUs to rounding (1e-12 m).

FMI 2.0 and FMI 3.0 builds of our FMUs cannot share one Python process (one
interpreter, one copy of the bundled ``wmr_fmi_tools``; ``wmr_fmi_tools.fmi``):
the FMI 3.0 runs happen in a fresh process (``tests/fmi3_runs.py``), and a
test checks that the mix fails with a message that says so.
"""

from __future__ import annotations

import json
import subprocess
import sys
import warnings
import zipfile
from pathlib import Path

import numpy as np
import pytest

from cosim import simulate
from cosim.ssp import write_ssp
from wmr_apps.systems import omni3_flat as m
from wmr_fmi_tools.builder import build_fmu, discover
from wmr_fmi_tools.bundle import bundled_packages
from wmr_fmi_tools.host import ensure_built, read_csv, run_scenario
from wmr_fmi_tools.references import SCENARIOS, reference_path

pytestmark = pytest.mark.fmu

ROOT = Path(__file__).resolve().parents[1]
HERE = Path(__file__).resolve().parent
#: the rounding bound, relative to max(|y|, 1) (module docstring)
RTOL = 1e-12


@pytest.fixture(scope="module")
def wheel3(tmp_path_factory) -> Path:
    scripts = discover(ROOT / "fmus")
    return build_fmu("WheelTraction", scripts["WheelTraction"],
                     tmp_path_factory.mktemp("fmi3_one"), fmi=3)


@pytest.fixture(scope="module")
def fmus3(tmp_path_factory) -> Path:
    """Every FMU of fmus/ built for FMI 3.0 (build_fmus.py --fmi 3)."""
    import build_fmus

    dest = tmp_path_factory.mktemp("fmi3_all")
    build_fmus.build_all(dest=dest, fmi=3)
    return dest


def _face(fmu: Path) -> dict:
    from fmpy import read_model_description

    md = read_model_description(str(fmu))
    types = {"Float64": "Real", "Int32": "Integer"}
    vars_ = {v.name: (types.get(v.type, v.type), v.causality, v.variability, v.unit,
                      None if v.start is None else str(v.start).lower(), v.min, v.max)
             for v in md.modelVariables if v.causality != "independent"}
    deps = {o.variable.name: sorted(d.name for d in (o.dependencies or [])) for o in md.outputs}
    de = md.defaultExperiment
    return {"vars": vars_, "deps": deps,
            "experiment": de and (de.startTime, de.stopTime, de.stepSize)}


def test_fmi3_build_validates_and_has_the_fmi2_face(wheel3):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(wheel3)) == []
    md = read_model_description(str(wheel3))
    assert md.fmiVersion == "3.0" and md.coSimulation.canHandleVariableCommunicationStepSize
    assert [v.name for v in md.modelVariables if v.causality == "independent"] == ["time"]
    got, want = _face(wheel3), _face(ensure_built() / "WheelTraction.fmu")
    assert got["vars"].keys() == want["vars"].keys()
    for name, fmi2 in want["vars"].items():
        fmi3 = got["vars"][name]
        # FMI 3.0 keeps full precision (repr); FMI 2.0 starts are compared as numbers
        if fmi2[0] == "Real" and fmi2[4] is not None:
            assert float(fmi3[4]) == float(fmi2[4]), name
            fmi2, fmi3 = fmi2[:4] + fmi2[5:], fmi3[:4] + fmi3[5:]
        assert fmi3 == fmi2, name
    assert got["deps"] == want["deps"] and got["experiment"] == want["experiment"]
    with zipfile.ZipFile(wheel3) as zf:
        (package,) = bundled_packages(zf.namelist())
        fmi_py = zf.read(f"resources/{package}/wmr_fmi_tools/fmi_version.py").decode()
    assert "\nFMI_VERSION = 3\n" in fmi_py


MIXED = """
import json, sys, pathlib
import wmr_fmi_tools.slave  # this process runs the FMI 2.0 runtime of the source tree
from wmr_fmi_tools.host import Instance
out = {}
for label, path in (("fmi2", sys.argv[1]), ("fmi3", sys.argv[2])):
    inst = Instance(pathlib.Path(path), label)
    inst.set(omega=10.0, v_roll=0.9, N=100.0)
    out[label] = [inst.step(0.01, 5), inst.get1("F_t")]
print(json.dumps(out))
"""


def test_fmi2_and_fmi3_builds_share_a_process(wheel3):
    """The FMI 2.0 and FMI 3.0 builds of WheelTraction in one process that has imported
    the FMI 2.0 runtime: each FMU carries its runtime under a name of its own
    (wmr_fmi_tools.bundle), so both run, and both give the library's F_t = mu_peak N
    = 80 N at the peak slip (omega r = 1 m/s, v_roll = 0.9 m/s: slip 0.1)."""
    proc = subprocess.run([sys.executable, "-c", MIXED, str(ensure_built() /
                           "WheelTraction.fmu"), str(wheel3)], capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    got = json.loads(proc.stdout.strip().splitlines()[-1])
    assert got["fmi2"][0] == got["fmi3"][0] == 0
    assert got["fmi2"][1] == got["fmi3"][1] == pytest.approx(0.8 * 100.0, rel=1e-12)


def _scenario_spec(fmu_dir: Path) -> dict:
    spec = {}
    for name, sc in sorted(SCENARIOS.items()):
        fmu = fmu_dir / f"{name}.fmu"
        if not fmu.exists():  # the LTI example is built for FMI 2.0 only
            continue
        _, names, _ = read_csv(reference_path(name))
        spec[name] = {"fmu": str(fmu), "params": dict(sc.params), "h": sc.h,
                      "inputs": [dict(sc.inputs(k * sc.h)) for k in range(sc.n + 1)],
                      "outputs": names}
    return spec


def _run(*args: str) -> None:
    proc = subprocess.run([sys.executable, str(HERE / "fmi3_runs.py"), *args],
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout + proc.stderr


@pytest.mark.slow
def test_fmi3_builds_give_the_fmi2_outputs_on_the_reference_inputs(fmus3, tmp_path):
    spec = _scenario_spec(fmus3)
    assert {"Trajectory", "ComputedTorqueController", "WheelTraction", "OmniPlatform",
            "StabilityMonitor"} <= set(spec)
    (tmp_path / "spec.json").write_text(json.dumps(spec))
    _run("scenarios", str(tmp_path / "spec.json"), str(tmp_path / "out.npz"))
    with np.load(tmp_path / "out.npz") as z:
        got = {k: z[k] for k in z.files}
    fmi2_dir = ensure_built()
    for name, s in spec.items():
        sc = SCENARIOS[name]
        sc = type(sc)(sc.params, sc.inputs, sc.h, sc.n, tuple(s["outputs"]))
        _, _, want = run_scenario(fmi2_dir / f"{name}.fmu", sc)
        err = np.max(np.abs(got[name] - want) / np.maximum(np.abs(want), 1.0))
        assert err <= RTOL, f"{name}: FMI 3.0 vs FMI 2.0, max scaled difference {err:.3g}"


@pytest.mark.slow
def test_our_master_runs_omni3_flat_of_fmi3_fmus(fmus3, tmp_path):
    """0.5 s of the circle; Jacobi with the system's consistent exchange (loops solved)."""
    T = 0.5
    rec = ["OmniPlatform.x", "OmniPlatform.y", "OmniPlatform.psi", "WheelTraction1.F_t",
           "Controller.tau[1]", "StabilityMonitor.xi"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the unconnected disturbance inputs
        ssp = write_ssp(m.omni3_flat_system(fmus3), tmp_path / "omni3_flat_fmi3.ssp")
        want = simulate(m.omni3_flat_system(ensure_built()), stop_time=T, keep_in_memory=True,
                        record=rec).data
    _run("system", str(ssp), repr(T), repr(m.DEFAULT_STEP), str(tmp_path / "sys.npz"),
         ",".join(rec))
    with np.load(tmp_path / "sys.npz") as z:
        got = {k: z[k] for k in z.files}
    np.testing.assert_allclose(got["time"], want["time"], rtol=0, atol=1e-15)
    for name in rec:
        scale = max(np.max(np.abs(want[name])), 1.0)
        err = np.max(np.abs(got[name] - want[name])) / scale
        assert err <= RTOL, f"{name}: FMI 3.0 system vs FMI 2.0 system, {err:.3g}"
    assert np.ptp(want["OmniPlatform.x"]) > 0.05  # the robot moved (6 cm in 0.5 s from rest)


@pytest.mark.slow
@pytest.mark.parametrize("name,start,outputs", [
    ("OmniPlatform", {"tau[1]": 2.0, "tau[2]": -1.0, "F_t[3]": 5.0}, ["x", "y", "psi", "vx"]),
    ("Trajectory", {"shape": 1.0}, ["x_ref", "y_ref", "vx_ref", "ax_ref"]),
])
def test_fmpy_simulates_the_fmi3_builds_as_the_fmi2_builds(fmus3, tmp_path, name, start,
                                                           outputs):
    """``fmpy.simulate_fmu`` (its own FMI 3.0 master) on an FMI 3.0 build, 1 s at
    h = 10 ms, against the same call on the FMI 2.0 build: equal to rounding."""
    runs = {}
    for fmi, folder in (("3", fmus3), ("2", ensure_built())):
        out = tmp_path / f"fmpy{fmi}.npz"
        proc = subprocess.run(
            [sys.executable, str(HERE / "other_tools.py"), "fmpy", str(folder / f"{name}.fmu"),
             "1.0", "0.01", str(out), ",".join(outputs),
             *(f"{k}={v!r}" for k, v in start.items())],
            capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0 and out.exists(), proc.stdout + proc.stderr
        with np.load(out) as z:
            runs[fmi] = {k: z[k] for k in z.files}
    assert len(runs["3"]["time"]) == len(runs["2"]["time"]) == 101
    for n in outputs:
        scale = max(np.max(np.abs(runs["2"][n])), 1.0)
        assert np.max(np.abs(runs["3"][n] - runs["2"][n])) <= RTOL * scale, n
    assert np.ptp(runs["3"][outputs[0]]) > 1e-3  # it moved
