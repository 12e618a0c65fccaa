"""Run one FMU in another tool, in this fresh process, and save the outputs (``.npz``).

    python tests/other_tools.py fmpy|libcosim FMU STOP STEP OUT.npz NAME[,NAME...] [VAR=VALUE ...]

``fmpy``: ``fmpy.simulate_fmu`` with ``output_interval`` = STEP (its
co-simulation step). ``libcosim``: libcosimpy with one local slave at STEP
(integer nanoseconds), a time-series observer per output. ``VAR=VALUE`` are
start values (inputs or parameters). The saved arrays are ``time`` and one per
name. The process leaves with ``os._exit`` once the file is written: an FMU
container unloads the pythonfmu binaries it embeds when it is freed, and
Python may still hold objects they made (PITFALLS).
"""

from __future__ import annotations

import os
import sys

import numpy as np


def run_fmpy(fmu: str, stop: float, step: float, names: list[str],
             start: dict[str, float]) -> dict[str, np.ndarray]:
    from fmpy import simulate_fmu

    r = simulate_fmu(fmu, stop_time=stop, output_interval=step, output=names,
                     start_values=start)
    return {"time": np.asarray(r["time"]), **{n: np.asarray(r[n]) for n in names}}


def run_libcosim(fmu: str, stop: float, step: float, names: list[str],
                 start: dict[str, float]) -> dict[str, np.ndarray]:
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    h_ns = int(round(step * 1e9))
    ex = CosimExecution.from_step_size(step_size=h_ns)
    slave = CosimLocalSlave(fmu_path=fmu, instance_name="system")
    if not slave.ptr():
        raise RuntimeError(f"libcosim could not load {fmu}")
    idx = ex.add_local_slave(local_slave=slave)
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
    for name, value in start.items():
        ex.real_initial_value(idx, refs[name], value)
    obs = CosimObserver.create_time_series()
    ex.add_observer(obs)
    for n in names:
        obs.start_time_series(idx, refs[n], CosimVariableType.REAL)
    n_steps = int(round(stop / step))
    ex.simulate_until(n_steps * h_ns)
    out: dict[str, np.ndarray] = {}
    for n in names:
        t, _, vals = obs.time_series_real_samples(idx, refs[n], 0, n_steps + 1)
        out["time"] = np.asarray(t) * 1e-9
        out[n] = np.asarray(vals)
    return out


def main(argv: list[str]) -> None:
    tool, fmu, stop, step, dest, names, *sets = argv
    start = {k: float(v) for k, v in (s.split("=", 1) for s in sets)}
    run = {"fmpy": run_fmpy, "libcosim": run_libcosim}[tool]
    data = run(fmu, float(stop), float(step), names.split(","), start)
    np.savez(dest, **data)


if __name__ == "__main__":
    main(sys.argv[1:])
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)
