"""Co-simulation cost of the uneven-terrain scenarios: ``python -m bench.wmr3``.

For each scenario ``scenarios/wmr3_{plane,incline,obstacle,uneven}.toml``, in
one process and one after the other on the same machine:

* monolithic: the ``wmr3-stability-*`` case's computation without its plots
  (:func:`wmr_models.wmr3.simulate_dynamics`, one DOP853 run over the
  whole interval, plus the sampled outputs at the recorded times);
* co-simulation: :func:`cosim.simulate` of the scenario's system (TorqueProfile ->
  WMR3NoSlip -> StabilityMonitor, Jacobi, consistent exchange), recording every
  step into a CSV; wall time of the step loop and in total (loading and
  initialization included).

Writes ``bench/out/wmr3_results.json``: wall times, the ratio co-sim loop /
monolithic, and the real-time factor (simulated s per wall s) of both; CPU times
(``time.process_time``) of the monolithic run and of the whole co-simulation
(loading and initialization included, so ``rtf_cosim_cpu`` is a lower bound of
the loop's); and the machine (CPU model, cores this process may use) with the
load average before and after each scenario. On a loaded machine the wall
figures fall with the load and the CPU figures much less; the idle-machine
real-time factors are the wall ones of a run at a load average below about 1 a
core; on a shared machine the loop's CPU time (``rtf_cosim_loop_cpu``) is the closer
estimate of them. Only the ratios of one run compare.
"""

from __future__ import annotations

import json
import math
import os
import platform
import tempfile
import time
import warnings
from pathlib import Path

from bench import report
from bench.compliant_speed import loop_cpu
from cosim import simulate
from cosim.recording import read_results
from cosim.scenario import apply_overrides, load_scenario
from cosim.ssp import read_ssp
from wmr_apps.views import register_views
from wmr_models.terrain import load_terrain
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia, consistent_state, simulate_dynamics

ROOT = Path(__file__).resolve().parents[1]
OUT = Path(__file__).resolve().parent / "out"
#: scenario key -> (terrain, shape, start pose, torque a, torque b)
SETUPS = {
    "plane": ("plane", {}, (0.0, 0.0), (-0.5, -0.75, 0.0), (0.0, 0.0, -0.004)),
    "incline": ("incline", {"terrain_slope": 0.1}, (0.0, 0.0), (-2.4, -4.0, 0.0),
                (0.0, 0.0, -0.08)),
    "obstacle": ("bump", {"terrain_bump_height": 0.1}, (1 / 3, 0.0), (-4.0, -4.0, 0.0),
                 (0.0, 0.0, 0.0)),
    "uneven": ("two-hills", {"terrain_hill1": 0.2, "terrain_hill2": 0.6}, (1 / 3, 0.0),
               (-4.0, -4.0, 0.0), (0.0, 0.0, 0.0)),
}


def monolithic(key: str, T: float, h: float):
    """(wall time (s), run, CPU time (s)) of the monolithic run recorded every h up to T."""
    import numpy as np

    ter_name, shape, (x0, y0), a, b = SETUPS[key]
    a, b = np.array(a), np.array(b)
    t0, c0 = time.perf_counter(), time.process_time()
    g, inertia = WMR3Geometry(), WMR3Inertia()
    ter = load_terrain(ter_name, shape)
    x = consistent_state(g, ter, x0, y0, math.pi / 2)
    run = simulate_dynamics(g, ter, inertia, x, lambda t, X: a + b * t, T,
                            n_out=int(round(T / h)) + 1)
    return time.perf_counter() - t0, run, time.process_time() - c0


def cosim_run(key: str):
    """(loop wall s, total wall s, stop time, step, recorded data) of the co-simulation;
    ``data["cpu_s"]``: its CPU time, loading and initialization included;
    ``data["loop_cpu_s"]``: the CPU time of the macro steps alone (the scheme's
    ``advance``, as :func:`bench.compliant_speed.loop_cpu` measures it)."""
    register_views()  # the scenario's [animation] table, as wmr-cosim reads it
    sc = load_scenario(ROOT / "scenarios" / f"wmr3_{key}.toml")
    t0, c0 = time.perf_counter(), time.process_time()
    system = read_ssp(sc.ssp)
    apply_overrides(system, sc.parameters, sc.swap)
    with tempfile.TemporaryDirectory() as d, warnings.catch_warnings(), loop_cpu() as acc:
        warnings.simplefilter("ignore")
        res = simulate(system, d, stop_time=sc.stop_time, step_size=sc.step_size,
                       algorithm=sc.algorithm, record_every=sc.record_every)
        total, cpu = time.perf_counter() - t0, time.process_time() - c0
        data = read_results(Path(d) / "results.csv")
        data["cpu_s"], data["loop_cpu_s"] = cpu, acc[0]
    return float(res.summary["wall_time_loop_s"]), total, sc.stop_time, sc.step_size, data


def compare(data, run, mu: float = 1.0) -> dict:
    """Co-sim vs monolithic at the recorded times (the quantities of the issue)."""
    import numpy as np

    def runs(seq):
        out = [int(seq[0])]
        for v in seq[1:]:
            if int(v) != out[-1]:
                out.append(int(v))
        return out

    def first(t, mask):
        k = np.flatnonzero(mask)
        return float(t[k[0]]) if k.size else None

    pos = max(float(np.max(np.abs(data[f"WMR3NoSlip.{c}"] - run.X[:, k])))
              for k, c in enumerate(("x_c", "y_c", "z_c")))
    t = run.t
    return {
        "n_recorded": [len(data["time"]), len(t)],
        "max_position_diff_m": pos,
        "max_xi_diff_N": float(np.max(np.abs(data["StabilityMonitor.xi"] - run.xi))),
        "critical_axes_cosim": runs(data["StabilityMonitor.critical_axis"]),
        "critical_axes_monolithic": runs(run.critical_axis + 1),
        "tipover_s": [first(t, data["StabilityMonitor.tipover"] > 0.5), run.tipover_time],
        "invalid_from_s": [first(t, data["WMR3NoSlip.valid"] < 0.5), run.invalid_from(mu)],
        "min_xi_N": [float(np.min(data["StabilityMonitor.xi"])), float(np.min(run.xi))],
    }


def machine() -> dict:
    """The machine a bench ran on: CPU model, cores usable by this process, Python."""
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            model = next((ln.split(":", 1)[1].strip() for ln in fh
                          if ln.startswith("model name")), model)
    except OSError:
        pass
    return {"cpu": model, "cores": len(os.sched_getaffinity(0)),
            "python": platform.python_version(), "loadavg_start": os.getloadavg()}


def main() -> int:
    OUT.mkdir(parents=True, exist_ok=True)
    host = machine()
    print(f"machine: {host['cpu']}, {host['cores']} cores; load average (1, 5, 15 min) "
          f"{' '.join(f'{v:.2f}' for v in host['loadavg_start'])}", flush=True)
    res = {"machine": host}
    for key in SETUPS:
        load0 = os.getloadavg()
        loop, total, T, h, data = cosim_run(key)
        cpu, loop_cpu_s = data.pop("cpu_s"), data.pop("loop_cpu_s")
        mono, run, mono_cpu = monolithic(key, T, h)
        res[key] = {
            **compare(data, run),
            "stop_time_s": T, "step_s": h, "monolithic_wall_s": mono, "cosim_loop_wall_s": loop,
            "cosim_total_wall_s": total, "ratio_loop": loop / mono, "ratio_total": total / mono,
            "rtf_monolithic": T / mono, "rtf_cosim": T / loop,
            "monolithic_cpu_s": mono_cpu, "cosim_total_cpu_s": cpu,
            "rtf_monolithic_cpu": T / mono_cpu, "rtf_cosim_cpu": T / cpu,
            "cosim_loop_cpu_s": loop_cpu_s, "rtf_cosim_loop_cpu": T / loop_cpu_s,
            "loadavg_before": load0, "loadavg_after": os.getloadavg(),
        }
        r = res[key]
        print(f"{key:9s} T = {T:4.1f} s  h = {h:5.3f} s  mono {mono:6.2f} s  co-sim loop "
              f"{loop:6.2f} s (total {total:6.2f} s)  ratio {r['ratio_loop']:.2f} "
              f"({r['ratio_total']:.2f})  RTF mono {r['rtf_monolithic']:.2f} co-sim "
              f"{r['rtf_cosim']:.2f} (wall); CPU: mono {mono_cpu:.2f} s, co-sim {cpu:.2f} s "
              f"with loading, RTF {r['rtf_monolithic_cpu']:.2f} / >= {r['rtf_cosim_cpu']:.2f}; "
              f"co-sim loop CPU {loop_cpu_s:.2f} s, RTF {r['rtf_cosim_loop_cpu']:.2f}; "
              f"load {r['loadavg_before'][0]:.2f} -> {r['loadavg_after'][0]:.2f}"
              f"\n    {json.dumps(compare(data, run))}", flush=True)
    (OUT / "wmr3_results.json").write_text(json.dumps(res, indent=2))
    report.write("wmr3", res)
    return 0


if __name__ == "__main__":
    import os
    import sys

    rc = main()
    sys.stdout.flush()
    os._exit(rc)  # pythonfmu's exit abort (README)
