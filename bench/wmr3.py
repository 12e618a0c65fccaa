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
monolithic, and the real-time factor (simulated s per wall s) of both. The
machine is shared: only the ratios of one run mean something.
"""

from __future__ import annotations

import json
import math
import tempfile
import time
import warnings
from pathlib import Path

from bench import report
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
    """(wall time (s), run) of the monolithic run recorded every h up to T."""
    import numpy as np

    ter_name, shape, (x0, y0), a, b = SETUPS[key]
    a, b = np.array(a), np.array(b)
    t0 = time.perf_counter()
    g, inertia = WMR3Geometry(), WMR3Inertia()
    ter = load_terrain(ter_name, shape)
    x = consistent_state(g, ter, x0, y0, math.pi / 2)
    run = simulate_dynamics(g, ter, inertia, x, lambda t, X: a + b * t, T,
                            n_out=int(round(T / h)) + 1)
    return time.perf_counter() - t0, run


def cosim_run(key: str):
    """(loop wall s, total wall s, stop time, step, recorded data) of the co-simulation."""
    register_views()  # the scenario's [animation] table, as wmr-cosim reads it
    sc = load_scenario(ROOT / "scenarios" / f"wmr3_{key}.toml")
    t0 = time.perf_counter()
    system = read_ssp(sc.ssp)
    apply_overrides(system, sc.parameters, sc.swap)
    with tempfile.TemporaryDirectory() as d, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = simulate(system, d, stop_time=sc.stop_time, step_size=sc.step_size,
                       algorithm=sc.algorithm, record_every=sc.record_every)
        total = time.perf_counter() - t0
        data = read_results(Path(d) / "results.csv")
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


def main() -> int:
    OUT.mkdir(parents=True, exist_ok=True)
    res = {}
    for key in SETUPS:
        loop, total, T, h, data = cosim_run(key)
        mono, run = monolithic(key, T, h)
        res[key] = {
            **compare(data, run),
            "stop_time_s": T, "step_s": h, "monolithic_wall_s": mono, "cosim_loop_wall_s": loop,
            "cosim_total_wall_s": total, "ratio_loop": loop / mono, "ratio_total": total / mono,
            "rtf_monolithic": T / mono, "rtf_cosim": T / loop,
        }
        r = res[key]
        print(f"{key:9s} T = {T:4.1f} s  h = {h:5.3f} s  mono {mono:6.2f} s  co-sim loop "
              f"{loop:6.2f} s (total {total:6.2f} s)  ratio {r['ratio_loop']:.2f} "
              f"({r['ratio_total']:.2f})  RTF mono {r['rtf_monolithic']:.2f} co-sim "
              f"{r['rtf_cosim']:.2f}\n    {json.dumps(compare(data, run))}", flush=True)
    (OUT / "wmr3_results.json").write_text(json.dumps(res, indent=2))
    report.write("wmr3", res)
    return 0


if __name__ == "__main__":
    import os
    import sys

    rc = main()
    sys.stdout.flush()
    os._exit(rc)  # pythonfmu's exit abort (README)
