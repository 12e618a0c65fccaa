"""The whole omni robot as one FMU (``Omni3Flat.fmu``, fmu-manipulation-toolbox's container).

The container is checked against our master running the same system
(``wmr_apps/systems/omni3_flat.py``: the same FMUs, parameters and step) with the
container's exchange scheme (``wmr_fmi_tools.container``): Jacobi with the
direct exchange and two initial passes. The pose, torques and F_t are
compared to 1e-9 m / 1e-9 N.m / 1e-6 N: the issue's bound; the schemes are
the same, so any difference beyond rounding is a difference in the scheme,
the parameters or the wiring (one step of lag already moves x by 1e-5 m
within 0.1 s, one wrong parameter far more). The container's ``xi`` (a
feedthrough output connected to nothing inside) is the value read right after
each step, before the new inputs are set: it equals the master's at the
previous communication point (module docstring of wmr_fmi_tools.container).

FMPy and libcosim run the container in a fresh process (``tests/other_tools.py``):
the container unloads the pythonfmu binaries it embeds when it is freed.
"""

from __future__ import annotations

import subprocess
import sys
import warnings
import zipfile
from pathlib import Path

import numpy as np
import pytest

from cosim import simulate
from wmr_apps.systems import omni3_flat as m
from wmr_fmi_tools.host import ensure_built

pytestmark = pytest.mark.fmu

HERE = Path(__file__).resolve().parent
H = m.DEFAULT_STEP
POSE_TOL = 1e-9  # m (rad for psi): the bound; the runs agree to the last bit here
TAU_TOL = 1e-9  # N.m
F_TOL = 1e-6  # N
#: master recording names of the container outputs
RECORD = dict(m.CONTAINER_OUTPUTS)


@pytest.fixture(scope="module")
def container(tmp_path_factory) -> Path:
    return m.build_container(ensure_built(), tmp_path_factory.mktemp("container") / "Omni3Flat.fmu")


def run_tool(tool: str, fmu: Path, stop: float, tmp: Path, **start: float) -> dict:
    out = tmp / f"{tool}.npz"
    names = ",".join(RECORD)
    cmd = [sys.executable, str(HERE / "other_tools.py"), tool, str(fmu), repr(stop), repr(H),
           str(out), names, *(f"{k}={v!r}" for k, v in start.items())]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0 and out.exists(), proc.stdout + proc.stderr
    with np.load(out) as z:
        return {k: z[k] for k in z.files}


def run_master(stop: float, controller: str = "ComputedTorqueController",
               **disturbance: float) -> dict:
    s = m.omni3_flat_system(ensure_built(), controller)
    for name, value in disturbance.items():
        s.set_parameter("OmniPlatform", name, value)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the unconnected inputs
        r = simulate(s, stop_time=stop, step_size=H, keep_in_memory=True,
                     algorithm_options={"exchange": "direct", "init_passes": 2},
                     record=list(RECORD.values()))
    return r.data


def assert_matches(tool: dict, master: dict) -> None:
    n = len(tool["time"])  # libcosim's observer leaves out the last point
    assert n >= len(master["time"]) - 1
    np.testing.assert_allclose(tool["time"], master["time"][:n], rtol=0, atol=1e-12)
    for name, endpoint in RECORD.items():
        got, want = tool[name], master[endpoint][:n]
        if name == "xi":  # read before the new inputs: the master's value one step earlier
            got, want = got[1:], want[:-1]
        tol = F_TOL if name.startswith("F_t") else TAU_TOL if name.startswith("tau") else POSE_TOL
        err = np.max(np.abs(got - want))
        assert err <= tol, f"{name}: max |container - master| = {err:.3g} > {tol:g}"


def test_container_validates_and_has_the_robot_face(container):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(container)) == []
    md = read_model_description(str(container))
    assert md.fmiVersion == "2.0" and md.coSimulation is not None
    assert md.modelName == m.CONTAINER_NAME
    causality = {v.name: v.causality for v in md.modelVariables}
    assert {n for n, c in causality.items() if c == "output"} == set(m.CONTAINER_OUTPUTS)
    assert {n for n, c in causality.items() if c == "input"} == set(m.CONTAINER_INPUTS)
    ex = md.defaultExperiment
    assert float(ex.stepSize) == H and float(ex.stopTime) == m.CIRCLE_STOP_TIME
    # every parameter of the system travels as a start value of its embedded FMU
    with zipfile.ZipFile(container) as zf:
        starts = start_values(zf.read("resources/container.txt").decode())
    s = m.omni3_flat_system(ensure_built())
    for inst in s.instances.values():  # its own values and those of the system parameters
        values = s.instance_values(inst.name)
        assert len(starts[inst.name]) == len(values), inst.name
        assert sorted(starts[inst.name]) == sorted(float(v) for v in values.values())


def start_values(txt: str) -> dict[str, list[float]]:
    """Instance -> start values (every type) in the container's ``container.txt``."""
    out: dict[str, list[float]] = {}
    lines = txt.splitlines()
    for k, line in enumerate(lines):
        if line.startswith("# Start values of ") and " - string" not in line:
            inst = line[len("# Start values of "):].split(" - ")[0]
            n = int(lines[k + 1].split()[0])
            out.setdefault(inst, []).extend(float(lines[k + 2 + j].split()[-1]) for j in range(n))
    return out


def test_container_refuses_what_it_cannot_run(tmp_path):
    from wmr_fmi_tools.builder import BuildError
    from wmr_fmi_tools.container import build_container

    s = m.omni3_flat_system(ensure_built())
    with pytest.raises(BuildError, match="is not an output"):
        build_container(s, tmp_path / "X.fmu", {"x": "OmniPlatform.tau[1]"})
    s.instances["Controller"].step_multiple = 2
    with pytest.raises(BuildError, match="step_multiple"):
        build_container(s, tmp_path / "X.fmu", {"x": "OmniPlatform.x"})


@pytest.mark.slow
@pytest.mark.parametrize("tool", ["fmpy", "libcosim"])
def test_container_matches_our_master_over_2s(container, tool, tmp_path):
    """2 s of the circle with a disturbance force on the container's input
    (20 N along x from t = 0), in FMPy and in libcosim."""
    got = run_tool(tool, container, 2.0, tmp_path, **{"F_dist.x": 20.0})
    want = run_master(2.0, **{"F_dist.x": 20.0})
    assert_matches(got, want)
    # the disturbance reached the platform: without it the run is elsewhere
    assert np.max(np.abs(run_master(0.5)["OmniPlatform.x"] -
                         want["OmniPlatform.x"][:2001])) > 1e-4


@pytest.mark.slow
def test_controller_swap_when_building(tmp_path):
    """``build_container(..., controller="PIDController")`` embeds the PID law."""
    fmu = m.build_container(ensure_built(), tmp_path / "Omni3FlatPID.fmu", "PIDController")
    with zipfile.ZipFile(fmu) as zf:
        assert any("PIDController" in n for n in zf.namelist())
    got = run_tool("fmpy", fmu, 1.0, tmp_path)
    assert_matches(got, run_master(1.0, "PIDController"))


@pytest.mark.slow
def test_wmr3_noslip_container_matches_our_master(tmp_path):
    """The three-wheeled robot (wmr_apps/systems/wmr3_noslip.py) as one FMU, 2 s of the lecture's
    plane path at h = 0.05 s, in FMPy: pose and torques equal our master's direct Jacobi
    (init_passes=2) to 1e-9 (m, rad, N.m); xi one step shifted, as on omni3_flat."""
    from wmr_apps.systems import wmr3_noslip as w

    fmu = w.build_container(ensure_built(), tmp_path / f"{w.CONTAINER_NAME}.fmu")
    out = tmp_path / "w3.npz"
    proc = subprocess.run([sys.executable, str(HERE / "other_tools.py"), "fmpy", str(fmu), "2.0",
                           repr(w.DEFAULT_STEP), str(out), ",".join(w.CONTAINER_OUTPUTS)],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    with np.load(out) as z:
        got = {k: z[k] for k in z.files}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        want = simulate(w.wmr3_noslip_system(ensure_built()), stop_time=2.0, keep_in_memory=True,
                        algorithm_options={"exchange": "direct", "init_passes": 2},
                        record=list(w.CONTAINER_OUTPUTS.values())).data
    assert len(got["time"]) == len(want["time"]) == 41
    for name, endpoint in w.CONTAINER_OUTPUTS.items():
        a, b = (got[name][1:], want[endpoint][:-1]) if name == "xi" else \
            (got[name], want[endpoint])
        assert np.max(np.abs(a - b)) <= 1e-9, name
    assert np.ptp(want["WMR3NoSlip.gamma"]) > 1e-3  # the robot turned


def test_container_cli_names_a_missing_controller(tmp_path):
    """``build_fmus.py container --controller X`` with no such FMU: exit 2, the file named."""
    root = HERE.parent
    proc = subprocess.run([sys.executable, str(root / "build_fmus.py"), "container",
                           "--controller", "NoSuchController", "--out",
                           str(tmp_path / "X.fmu")], capture_output=True, text=True,
                          timeout=300, cwd=root)
    assert proc.returncode == 2
    assert "NoSuchController.fmu does not exist" in proc.stderr
    assert not (tmp_path / "X.fmu").exists()
