"""Run an ``.ssp`` of :mod:`test_system_parameters` (outputs ``I1.y``, ``I2.y``) in
libcosim (libcosimpy) or Ecos (ecospy), in the calling (fresh) process.

:func:`run` returns {"ok": bool, "error": text, "y1": [...], "y2": [...]}: the samples
at 0, h, 2h, ... (libcosim: its time-series observer; Ecos: ``get_real`` before the
first and after each step, with the file's parameter set ``default``).
"""

from __future__ import annotations

import tempfile
import zipfile


def _libcosim(ssp: str, stop: float, step: float) -> dict:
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
    for inst in ("I1", "I2"):
        idx = ex.slave_index_from_instance_name(inst)
        vr = next(v.reference for v in ex.slave_variables(idx) if v.name.decode() == "y")
        obs.start_time_series(idx, vr, CosimVariableType.REAL)
        refs[inst] = (idx, vr)
    n = int(round(stop / step))
    ex.simulate_until(n * int(round(step * 1e9)))
    out = {}
    for key, inst in (("y1", "I1"), ("y2", "I2")):
        _, _, vals = obs.time_series_real_samples(*refs[inst], 0, n + 1)
        out[key] = [float(v) for v in vals]
    return out


def _ecos(ssp: str, stop: float, step: float) -> dict:
    from wmr_fmi_tools.env import preload_tbb

    preload_tbb()
    from ecospy import EcosSimulation

    sim = EcosSimulation(step_size=step, ssp_path=ssp)
    sim.init(parameter_set="default")
    out: dict[str, list[float]] = {"y1": [], "y2": []}
    for k in range(int(round(stop / step)) + 1):
        if k:
            sim.step()
        out["y1"].append(sim.get_real("I1::y"))
        out["y2"].append(sim.get_real("I2::y"))
    sim.terminate()
    return out


def run(tool: str, ssp: str, stop: float, step: float) -> dict:
    try:
        data = {"libcosim": _libcosim, "ecos": _ecos}[tool](ssp, stop, step)
    except Exception as e:  # noqa: BLE001 - the refusal is a result here
        return {"ok": False, "error": f"{type(e).__name__}: {e}", "y1": [], "y2": []}
    return {"ok": True, "error": "", **data}
