"""Run FMI 3.0 builds of the WMR FMUs in this fresh process and save what they output (``.npz``).

    python tests/fmi3_runs.py scenarios SPEC.json OUT.npz
    python tests/fmi3_runs.py system SYSTEM.ssp STOP STEP OUT.npz NAME[,NAME...] [OPTION=VALUE ...]

This script imports only ``cosim`` and numpy (an FMI 3.0 build carries its own
runtime: ``wmr_fmi_tools.bundle``). ``scenarios``: SPEC maps an FMU name to
``{"fmu", "params", "inputs" (one {name: value} per communication point),
"h", "outputs"}``; each FMU is driven as ``wmr_fmi_tools.host.run_scenario``
does (inputs set at t_k, outputs read, one step of h) and ``OUT`` gets one
array ``(n + 1, m)`` per FMU. ``system``: our master runs the SSP (Jacobi,
the SSP's exchange unless OPTION=VALUE algorithm options are given) and
``OUT`` gets ``time`` and the recorded ``instance.variable`` names. Leaves
with ``os._exit`` (PITFALLS).
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from pathlib import Path

import numpy as np


def run_scenarios(spec_path: str, dest: str) -> None:
    from fmpy import extract

    from cosim.host3 import make_slave
    from cosim.system import load_fmu_info

    spec = json.loads(Path(spec_path).read_text())
    out = {}
    for name, sc in spec.items():
        info = load_fmu_info(sc["fmu"])
        slave = make_slave(name, info, extract(sc["fmu"], tempfile.mkdtemp()), logging_on=True,
                           log_size=None)
        var = info.variables
        slave.setup_experiment(0.0)
        slave.enter_initialization(0.0)
        for k, v in sc["params"].items():
            slave.set_value(var[k], v)
        slave.exit_initialization(0.0)
        h, rows = sc["h"], []
        for k, inputs in enumerate(sc["inputs"]):
            for n, v in inputs.items():
                slave.set_value(var[n], v)
            rows.append([slave.get_value(var[n]) for n in sc["outputs"]])
            if k < len(sc["inputs"]) - 1:
                status = slave.do_step(k * h, h)
                if status > 1:
                    raise RuntimeError(f"{name}: fmi3DoStep at t = {k * h} returned {status}: "
                                       f"{slave.messages}")
        slave.free()
        out[name] = np.array(rows, dtype=float)
    np.savez(dest, **out)


def run_system(ssp: str, stop: str, step: str, dest: str, names: str, *options: str) -> None:
    from cosim import simulate
    from cosim.ssp import read_ssp

    opts = {}
    for o in options:
        k, v = o.split("=", 1)
        opts[k] = int(v) if v.isdigit() else v
    r = simulate(read_ssp(ssp), stop_time=float(stop), step_size=float(step),
                 keep_in_memory=True, record=names.split(","), algorithm_options=opts or None)
    np.savez(dest, **r.data)


if __name__ == "__main__":
    mode, *args = sys.argv[1:]
    {"scenarios": run_scenarios, "system": run_system}[mode](*args)
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)
