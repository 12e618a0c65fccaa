"""FMI 3.0 archives that cannot run: refused with one line, before anything is loaded.

The archives are made here from the fault FMU's interface (``badinput_fixtures``):
an FMI 3.0 model description with the same variables and no binaries, so a
refusal that came only after loading would fail the test (there is nothing to
load). Checked through ``wmr-cosim run --swap A=...`` in the sandbox
(``badinput_fixtures.harness``): exit status 2, one error line naming the
file or the instances, nothing written outside the output folder, no
temporary folder left, no rows.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

import pytest
from badinput_fixtures.harness import Box, check_cli, make_box, write_fault_ssp

from cosim.cli import main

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


@pytest.fixture()
def box(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Box:
    return make_box(tmp_path, monkeypatch)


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


def test_fmi3_python_fmu_in_an_fmi2_system_is_refused_before_loading(box: Box, capsys):
    """pythonfmu3 next to pythonfmu FMUs crashed the process after printing an error;
    now refused before extraction (the archive has no binaries: loading it would fail
    differently, and the sandbox's tmp/ must stay empty)."""
    fmu = fmi3_fmu(box.inp / "Controller3.fmu")
    _run(box, capsys, fmu, "instances A (FMI 3.0, pythonfmu3) and B (FMI 2.0, pythonfmu)",
         "cannot run in one process")


def test_fmi3_fmu_of_another_tool_is_not_refused_for_the_mix(box: Box, capsys):
    """The refusal is about the two Python runtimes, not FMI 3.0: another tool's FMI 3.0
    FMU next to pythonfmu FMUs passes the check (and fails here only because this one
    has no binary: a failed run, exit 1, naming the instantiation)."""
    fmu = fmi3_fmu(box.inp / "Other3.fmu", tool="SomeTool 1.0")
    ssp = write_fault_ssp(box.inp / "faulty.ssp")
    res = check_cli(box, capsys, main, ["run", ssp, "--out", box.out, "--no-progress",
                                        "--swap", f"A={fmu}"], 1, "instance 'A'")
    assert "cannot run in one process" not in res.err
