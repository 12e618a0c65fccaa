"""Load FMUs into one fresh process in a given order and print each one's outputs (JSON).

    python tests/two_builds_runs.py cosim|fmpy|libcosim '[["label", "path.fmu"], ...]'

Every FMU is instantiated (in the order given), its inputs set from
:data:`INPUTS` by model name, and stepped 5 x 10 ms; the printed JSON maps
each label to ``{"F_t": ..., "ok": ...}`` (WheelTraction) or
``{"x": ..., "ok": ...}`` (OmniPlatform). The process ends through the normal
interpreter exit.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

#: model name -> (the inputs set before stepping, the output reported)
INPUTS = {"WheelTraction": ({"omega": 10.0, "v_roll": 0.9, "N": 100.0}, "F_t"),
          "OmniPlatform": ({"F_t[1]": 5.0}, "x")}
H, N = 0.01, 5


def _model(path: str) -> str:
    from fmpy import read_model_description

    return read_model_description(path).coSimulation.modelIdentifier


def run_cosim(order: list[tuple[str, str]]) -> dict:
    from wmr_fmi_tools.host import Instance

    out, insts = {}, []
    for label, path in order:
        inputs, name = INPUTS[_model(path)]
        inst = Instance(Path(path), label)
        insts.append(inst)
        inst.set(**inputs)
        rc = inst.step(H, N)
        out[label] = {name: float(inst.get1(name)), "ok": rc == 0}
    for inst in insts:
        inst.close()
    return out


def run_fmpy(order: list[tuple[str, str]]) -> dict:
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    out, slaves = {}, []
    for label, path in order:
        md = read_model_description(path)
        inputs, name = INPUTS[md.coSimulation.modelIdentifier]
        vr = {v.name: v.valueReference for v in md.modelVariables}
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName=label)
        fmu.instantiate()
        slaves.append(fmu)
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.setReal([vr[k] for k in inputs], list(inputs.values()))
        for k in range(N):  # fmpy raises FMICallException on a status above warning
            fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        out[label] = {name: fmu.getReal([vr[name]])[0], "ok": True}
    for fmu in slaves:  # no freeInstance: it unloads the binary (cosim/host.py)
        fmu.terminate()
    return out


def run_libcosim(order: list[tuple[str, str]]) -> dict:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    h_ns = int(H * 1e9)
    ex = CosimExecution.from_step_size(step_size=h_ns)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    added = []
    for label, path in order:
        slave = CosimLocalSlave(fmu_path=path, instance_name=label)
        if not slave.ptr():
            raise SystemExit(f"libcosim could not instantiate {label} ({path})")
        idx = ex.add_local_slave(slave)
        refs = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
        inputs, name = INPUTS[_model(path)]
        for k, value in inputs.items():
            ex.real_initial_value(idx, refs[k], value)
        added.append((label, idx, refs[name], name))
    ok = bool(ex.simulate_until(target_time=N * h_ns))
    return {label: {name: obs.last_real_values(idx, [ref])[0], "ok": ok}
            for label, idx, ref, name in added}


if __name__ == "__main__":
    tool, spec = sys.argv[1], json.loads(sys.argv[2])
    result = {"cosim": run_cosim, "fmpy": run_fmpy, "libcosim": run_libcosim}[tool](spec)
    print(json.dumps(result))
    sys.stdout.flush()
