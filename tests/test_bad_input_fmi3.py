"""FMI 3.0 archives that cannot run: one line, no temporary folder left; and a mix that runs.

The archives are made here from the fault FMU's interface (``badinput_fixtures``):
an FMI 3.0 model description with the same variables and no binaries. Checked
through ``wmr-cosim run --swap A=...`` in the sandbox
(``badinput_fixtures.harness``): one error line naming the file or the instance,
nothing written outside the output folder, no temporary folder left, no rows.
A model description without ``instantiationToken`` is invalid input (exit 2,
read before anything is loaded). The FMI 3.0 build of a controller of ours in an
FMI 2.0 system used to crash the process; it now runs (slow test).
"""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from badinput_fixtures.harness import Box, box_env, check_cli, write_fault_ssp

from cosim.cli import main
from cosim.recording import read_results

ROOT = Path(__file__).resolve().parents[1]

_REALS = {"k": ("parameter", "1"), "b": ("parameter", "0"), "fail_time": ("parameter", "-1"),
          "event_time": ("parameter", "-1"), "step_delay": ("parameter", "0"),
          "u_limit": ("parameter", "1e300"), "u": ("input", "0")}
_OUTPUTS = ("y", "x", "z", "event")


def fmi3_fmu(path: Path, *, token: bool = True, tool: str = "PythonFMU3 0.3.4") -> Path:
    """An FMI 3.0 co-simulation FMU with the fault FMU's variables and no binaries."""
    vr = iter(range(100))
    rows = ['<Float64 name="time" valueReference="99" causality="independent" '
            'variability="continuous"/>']
    for name, (caus, start) in _REALS.items():
        var = ' variability="tunable"' if caus == "parameter" else ""
        rows.append(f'<Float64 name="{name}" valueReference="{next(vr)}" causality="{caus}"'
                    f'{var} start="{start}"/>')
    rows.append(f'<Int32 name="mode" valueReference="{next(vr)}" causality="parameter" '
                'variability="tunable" start="0"/>')
    outs = []
    for name in _OUTPUTS:
        k = next(vr)
        rows.append(f'<Float64 name="{name}" valueReference="{k}" causality="output"/>')
        outs.append(f'<Output valueReference="{k}"/>')
    tok = ' instantiationToken="{0b6c2a4e-0000-4000-8000-000000000001}"' if token else ""
    xml = (f'<?xml version="1.0" encoding="UTF-8"?>\n<fmiModelDescription fmiVersion="3.0" '
           f'modelName="BadInputFault" generationTool="{tool}"{tok}>\n'
           '<CoSimulation modelIdentifier="BadInputFault" canHandleVariableCommunicationStepSize'
           '="true"/>\n<ModelVariables>\n' + "\n".join(rows) + "\n</ModelVariables>\n"
           "<ModelStructure>\n" + "\n".join(outs) + "\n</ModelStructure>\n"
           "</fmiModelDescription>\n")
    with zipfile.ZipFile(path, "w") as zf:
        zf.writestr("modelDescription.xml", xml)
        zf.writestr("resources/slavemodule.txt", "bi_fault_fmu")
    return path


def _run(box: Box, capsys, fmu: Path, *culprits: str):  # noqa: ANN001, ANN202
    ssp = write_fault_ssp(box.inp / "faulty.ssp")
    res = check_cli(box, capsys, main, ["run", ssp, "--out", box.out, "--no-progress",
                                        "--swap", f"A={fmu}"], 2, *culprits)
    assert not (box.out / "results.csv").exists() or \
        len((box.out / "results.csv").read_text().splitlines()) <= 1
    return res


def test_fmi3_without_instantiation_token_is_named(box: Box, capsys):
    fmu = fmi3_fmu(box.inp / "NoToken.fmu", token=False)
    _run(box, capsys, fmu, "NoToken.fmu", "FMI 3.0", "no instantiationToken")


def test_fmi3_fmu_without_binaries_fails_at_instantiation(box: Box, capsys):
    """An FMI 3.0 archive with no binary for this platform: a failed run (exit 1), one
    line naming the instance and the instantiation, no temporary folder left."""
    fmu = fmi3_fmu(box.inp / "Other3.fmu", tool="SomeTool 1.0")
    ssp = write_fault_ssp(box.inp / "faulty.ssp")
    check_cli(box, capsys, main, ["run", ssp, "--out", box.out, "--no-progress",
                                  "--swap", f"A={fmu}"], 1, "instance 'A'", "Instantiate")


@pytest.mark.slow
@pytest.mark.fmu
def test_fmi3_controller_in_an_fmi2_system_runs(box: Box):
    """The FMI 3.0 build of LQRController swapped into omni3_flat (FMI 2.0 FMUs): this
    crashed the process (pythonfmu3 beside pythonfmu) and left its temporary folders;
    with every FMU carrying its own runtime (wmr_fmi_tools.bundle) it runs, in a
    fresh process with TMPDIR in the sandbox: exit 0, nothing left in TMPDIR, and the
    same rows as the FMI 2.0 controller to 1e-12 (the same Python code on the same
    doubles)."""
    from wmr_apps.systems.omni3_flat import build_system
    from wmr_fmi_tools.builder import build_fmu, discover
    from wmr_fmi_tools.host import ensure_built

    fmus = ensure_built()
    ctl3 = build_fmu("LQRController", discover(ROOT / "fmus")["LQRController"],
                     box.root / "fmi3", fmi=3)
    ssp = build_system(fmus, box.inp / "omni3_flat.ssp")
    outs = {}
    for tag, swap in (("fmi2", fmus / "LQRController.fmu"), ("fmi3", ctl3)):
        out = box.out / tag
        res = subprocess.run([sys.executable, "-m", "cosim.cli", "run", str(ssp), "--out",
                              str(out), "--no-progress", "--stop-time", "0.05", "--swap",
                              f"Controller={swap}"], cwd=box.cwd, env=box_env(box),
                             capture_output=True, text=True, timeout=300)
        assert res.returncode == 0, res.stderr[-2000:]
        assert not list(box.tmp.iterdir()), "temporary folders left behind"
        outs[tag] = read_results(out / "results.csv")
    assert outs["fmi2"].keys() == outs["fmi3"].keys()
    for k, v in outs["fmi2"].items():
        np.testing.assert_allclose(outs["fmi3"][k], v, rtol=1e-12, atol=1e-12, err_msg=k)
