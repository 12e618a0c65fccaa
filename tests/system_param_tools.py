"""Run an ``.ssp`` in libcosim (libcosimpy), Ecos (ecospy) or our master, in the calling
(fresh) process: :mod:`test_system_parameters`, :mod:`test_scenario_values`.

:func:`run` returns {"ok": bool, "error": text, signal: [...]} for the Real signals
``"Inst.var"`` asked for: the samples at 0, h, 2h, ... (libcosim: its time-series
observer, and "time": its sample times in s; Ecos: ``get_real`` before the first and
after each step, with the file's parameter set ``default``; ours: :func:`cosim.simulate`
with libcosim's exchange, ``exchange="direct"``, and ``init_passes``).
"""

from __future__ import annotations

import tempfile
import zipfile


def _libcosim(ssp: str, stop: float, step: float, signals: list[str], _: int) -> dict:
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    d = tempfile.mkdtemp()
    with zipfile.ZipFile(ssp) as zf:
        zf.extractall(d)
    ex = CosimExecution.from_ssp_file(d)
    obs = CosimObserver.create_time_series()
    ex.add_observer(obs)
    refs = {}
    for s in signals:
        inst, var = s.split(".", 1)
        idx = ex.slave_index_from_instance_name(inst)
        vr = next(v.reference for v in ex.slave_variables(idx) if v.name.decode() == var)
        obs.start_time_series(idx, vr, CosimVariableType.REAL)
        refs[s] = (idx, vr)
    n = int(round(stop / step))
    ex.simulate_until(n * int(round(step * 1e9)))
    out = {}
    for s, ref in refs.items():
        t, _, vals = obs.time_series_real_samples(*ref, 0, n + 1)
        out[s] = [float(v) for v in vals]
    out["time"] = [x * 1e-9 for x in t]
    return out


def _ecos(ssp: str, stop: float, step: float, signals: list[str], _: int) -> dict:
    from wmr_fmi_tools.env import preload_tbb

    preload_tbb()
    from ecospy import EcosSimulation

    sim = EcosSimulation(step_size=step, ssp_path=ssp)
    sim.init(parameter_set="default")
    out: dict[str, list[float]] = {s: [] for s in signals}
    for k in range(int(round(stop / step)) + 1):
        if k:
            sim.step()
        for s in signals:
            out[s].append(sim.get_real(s.replace(".", "::", 1)))
    sim.terminate()
    return out


def _ours(ssp: str, stop: float, step: float, signals: list[str], init_passes: int) -> dict:
    import warnings

    from cosim import read_ssp, simulate

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = simulate(read_ssp(ssp), stop_time=stop, step_size=step, keep_in_memory=True,
                     algorithm_options={"exchange": "direct", "init_passes": init_passes},
                     record=signals).data
    return {s: [float(v) for v in d[s]] for s in signals}


def run(tool: str, ssp: str, stop: float, step: float, signals: list[str],
        init_passes: int = 1) -> dict:
    try:
        data = {"libcosim": _libcosim, "ecos": _ecos, "ours": _ours}[tool](
            ssp, stop, step, signals, init_passes)
    except Exception as e:  # noqa: BLE001 - the refusal is a result here
        return {"ok": False, "error": f"{type(e).__name__}: {e}"}
    return {"ok": True, "error": "", **data}


def run_tool(tool: str, ssp, stop: float, step: float, signals: list[str],
             init_passes: int = 1) -> dict:
    """:func:`run` in a fresh interpreter (an FMU host may not unload cleanly; PITFALLS)."""
    import json
    import os
    import re
    import subprocess
    import sys
    from pathlib import Path

    code = (f"import json, os, sys; sys.path.insert(0, {str(Path(__file__).parent)!r}); "
            "from system_param_tools import run; "
            f"print('RESULT ' + json.dumps(run({tool!r}, {str(ssp)!r}, {stop!r}, {step!r}, "
            f"{signals!r}, {init_passes!r}))); sys.stdout.flush(); os._exit(0)")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=600, env={k: v for k, v in os.environ.items()
                                         if k != "LD_PRELOAD"})
    found = re.search(r"^RESULT (.*)$", p.stdout, re.M)
    if not found:
        raise AssertionError(f"{tool} gave no result:\n{p.stdout}\n{p.stderr[-3000:]}")
    return json.loads(found.group(1))
