"""libcosim (libcosimpy, the ``crosscheck`` extra) running an extracted SSP: the benchmarks'
reference tool."""

from __future__ import annotations

import time

import numpy as np


def libcosim_on(ssp_dir: str, T: float, h: float, names=()):
    """Run an extracted SSP with libcosim; ``(series, wall of simulate_until)``."""
    from libcosimpy.CosimEnums import CosimVariableType  # optional (crosscheck extra)
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(ssp_dir, step_size=int(round(h * 1e9)))
    obs = CosimObserver.create_time_series(buffer_size=int(round(T / h)) + 10)
    ex.add_observer(obs)
    refs = []
    for name in names:
        inst, _, var = name.partition(".")
        idx = ex.slave_index_from_instance_name(inst)
        vr = next(v.reference for v in ex.slave_variables(idx) if v.name.decode() == var)
        obs.start_time_series(idx, vr, CosimVariableType.REAL)
        refs.append((idx, vr))
    t0 = time.perf_counter()
    ex.simulate_until(int(round(T * 1e9)))
    wall = time.perf_counter() - t0
    n = int(round(T / h)) + 1
    series = {}
    for name, (idx, vr) in zip(names, refs, strict=True):
        t_ns, _, vals = obs.time_series_real_samples(idx, vr, 0, n)
        series[name] = (np.array(t_ns) * 1e-9, np.array(vals))
    return series, wall
