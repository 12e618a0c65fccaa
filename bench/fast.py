"""Issue 11: the fast co-simulation of the reference circle, from one run.

``python -m bench --fast`` (also part of ``python -m bench``). Prints and
writes ``bench/out/fast.json``:

* loop time of ``scenarios/omni3_ct_circle_fast.toml`` (one revolution,
  16.76 s simulated; wall and CPU seconds of the stepping loop, loading
  excluded) and its real-time factor (simulated / wall);
* the same FMUs under libcosim (``numWorkerThreads=0``) on the same ``.ssp``
  (``simulate_until`` alone), with its own accuracy (its direct exchange lags
  the load-transfer loop by one step);
* the monolithic reference of the same model
  (:func:`wmr_models.omni_sim.simulate_sampled`, controller sampled at the
  macro step) and its time, plus the continuous-controller monolithic run;
* the maximum F_t and position differences from the reference at every
  recorded time;
* master overhead (time outside FMU calls / loop time, profiled run);
* per-FMU cost in CPU microseconds per macro step (do_step + get + set of
  each instance, measured by timing the master's per-instance primitives with
  the thread's CPU clock; the loop time of that run on the same clock);
* the plain zero-order-hold coupling's run at its accurate step (0.25 ms),
  for the speed-up ratio.

The machine is shared: wall times vary with the load, so CPU seconds of the
loop are reported next to them and the ratios come from this one run.
"""

from __future__ import annotations

import json
import time
import tomllib
import warnings
from collections import defaultdict
from pathlib import Path
from unittest import mock

import numpy as np

from bench import report
from bench.libcosim import libcosim_on
from cosim import master as M
from cosim import read_ssp, simulate
from cosim.loops import LoopOptions
from cosim.scenario import apply_overrides
from cosim.ssp import write_ssp
from wmr_apps.cases.omni_cases import CIRCLE_DEFAULTS as P
from wmr_apps.cases.omni_cases import case_trajectory, omni_scenario
from wmr_models.omni_sim import simulate as simulate_monolithic
from wmr_models.omni_sim import simulate_sampled

ROOT = Path(__file__).resolve().parents[1]
SSP_FAST = ROOT / "build" / "systems" / "omni3_flat_linearised.ssp"
SSP_PLAIN = ROOT / "build" / "systems" / "omni3_flat.ssp"
SCENARIO = ROOT / "scenarios" / "omni3_ct_circle_fast.toml"
NAMES = ["OmniPlatform.x", "OmniPlatform.y"] + [f"WheelTraction{i}.F_t" for i in (1, 2, 3)]


def _scenario() -> dict:
    return tomllib.loads(SCENARIO.read_text())


def _system(ssp: Path, params: dict):
    s = read_ssp(ssp)
    apply_overrides(s, params, {})
    return s


def cosim_run(ssp: Path, T: float, h: float, params: dict, profile: bool = False):
    """One run; returns (RunResult, cpu seconds of the whole simulate call)."""
    loop = LoopOptions(**_scenario()["scenario"].get("loop", {}))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s = _system(ssp, params)
        c0 = time.process_time()
        r = simulate(s, stop_time=T, step_size=h, algorithm="jacobi", keep_in_memory=True,
                     record=NAMES, profile=profile, loop=loop)
    return r, time.process_time() - c0


def loop_cpu_seconds(ssp: Path, T: float, h: float, params: dict) -> float:
    """CPU seconds (this thread) of the stepping loop: ``time.perf_counter``, the clock of
    the run's timings, swapped for ``time.thread_time`` during the run (robust to other
    processes on the shared machine)."""
    with mock.patch("time.perf_counter", time.thread_time):
        r, _ = cosim_run(ssp, T, h, params)
    return r.summary["wall_time_loop_s"]


def per_fmu_costs(ssp: Path, T: float, h: float, params: dict) -> dict:
    """us per macro step spent in each instance's FMU calls (do_step, get, set)."""
    acc: dict[str, float] = defaultdict(float)
    calls: dict[str, int] = defaultdict(int)
    orig_get, orig_set, orig_step = M.Coupling._get, M.Coupling._set, M.Coupling.do_step
    clock = time.thread_time  # CPU time of this thread: robust to the shared machine's load

    def timed(fn, who):
        def wrapper(self, *a):
            t0 = clock()
            fn(self, *a)
            name = who(a)
            acc[name] += clock() - t0
            calls[name] += 1
        return wrapper

    M.Coupling._get = timed(orig_get, lambda a: a[0].slave.name)
    M.Coupling._set = timed(orig_set, lambda a: a[0].slave.name)
    M.Coupling.do_step = timed(orig_step, lambda a: a[0].name)
    try:
        with mock.patch("time.perf_counter", clock):  # loop time on the same clock
            r, _ = cosim_run(ssp, T, h, params)
    finally:
        M.Coupling._get, M.Coupling._set, M.Coupling.do_step = orig_get, orig_set, orig_step
    steps = r.summary["macro_steps"]
    loop = r.summary["wall_time_loop_s"]
    table = {n: {"us_per_step": 1e6 * acc[n] / steps, "calls_per_step": calls[n] / steps}
             for n in sorted(acc, key=acc.get, reverse=True)}
    return {"T_s": T, "steps": steps, "loop_s": loop, "table": table,
            "outside_fmu_calls_share": 1.0 - sum(acc.values()) / loop}


def reference(T: float, period: float | None, dt_out: float):
    """The monolithic circle of the reference parameters (sampled controller if ``period``)."""
    sc = omni_scenario(P, case_trajectory("circle", P), controller="computed_torque", t_end=T,
                       dt_out=dt_out)
    t0 = time.perf_counter()
    res = simulate_sampled(sc, period) if period else simulate_monolithic(sc)
    return res, time.perf_counter() - t0


def errors(t, x, y, F: list, ref) -> dict:
    """Max differences at the given times (reference interpolated; exact on its grid)."""
    rx, ry = np.interp(t, ref.t, ref.pose[:, 0]), np.interp(t, ref.t, ref.pose[:, 1])
    e_f = max(float(np.max(np.abs(F[i] - np.interp(t, ref.t, ref.F_t[:, i])))) for i in range(3))
    return {"max_position_m": float(np.max(np.hypot(x - rx, y - ry))), "max_F_t_N": e_f}


def _libcosim(ssp: Path, T: float, h: float, params: dict):
    import tempfile
    import zipfile

    d = tempfile.mkdtemp(prefix="lc-fast-")
    p = write_ssp(_system(ssp, params), Path(d) / "x.ssp", num_worker_threads=0)
    with zipfile.ZipFile(p) as zf:
        zf.extractall(d)
    return libcosim_on(d, T, h, NAMES)


def run(out_dir: Path) -> dict:
    sc = _scenario()
    T, h = sc["scenario"]["stop_time"], sc["scenario"]["step_size"]
    params = sc["parameters"]
    r, cpu = cosim_run(SSP_FAST, T, h, params)
    loop = r.summary["wall_time_loop_s"]
    d = r.data
    ref, t_ref = reference(T, h, h)
    ref_c, t_ref_c = reference(T, None, h)
    res: dict = {
        "scenario": str(SCENARIO.relative_to(ROOT)), "T_s": T, "h_s": h,
        "steps": r.summary["macro_steps"],
        "loop_wall_s": loop, "loop_cpu_s_incl_setup": cpu, "real_time_factor": T / loop,
        "monolithic_sampled_wall_s": t_ref, "monolithic_continuous_wall_s": t_ref_c,
        "vs_monolithic_sampled": errors(d["time"], d["OmniPlatform.x"], d["OmniPlatform.y"],
                                        [d[n] for n in NAMES[2:]], ref),
        "vs_monolithic_continuous_controller": errors(
            d["time"], d["OmniPlatform.x"], d["OmniPlatform.y"], [d[n] for n in NAMES[2:]],
            ref_c),
    }
    lc, wall_lc = _libcosim(SSP_FAST, T, h, params)
    t_lc = lc[NAMES[0]][0]
    res["libcosim_numWorkerThreads_0"] = {
        "wall_s": wall_lc, "over_ours": wall_lc / loop,
        "vs_monolithic_sampled": errors(t_lc, lc[NAMES[0]][1], lc[NAMES[1]][1],
                                        [lc[n][1] for n in NAMES[2:]], ref)}
    res["loop_cpu_s"] = loop_cpu_seconds(SSP_FAST, T, h, params)
    res["real_time_factor_cpu"] = T / res["loop_cpu_s"]
    rp, _ = cosim_run(SSP_FAST, T, h, params, profile=True)
    tm = rp.summary["timing"]
    res["master_overhead_share"] = 1.0 - (tm["fmu_do_step_s"] + tm["fmu_get_set_s"]) / \
        rp.summary["wall_time_loop_s"]
    res["fmu_calls_per_step"] = tm["fmu_calls"] / rp.summary["macro_steps"]
    res["per_fmu"] = per_fmu_costs(SSP_FAST, T, h, params)
    T_plain = 1.0
    rz, _ = cosim_run(SSP_PLAIN, T_plain, 2.5e-4, params)
    cpu_plain = loop_cpu_seconds(SSP_PLAIN, T_plain, 2.5e-4, params)
    res["plain_coupling_h_0.25ms"] = {
        "T_s": T_plain, "loop_wall_s": rz.summary["wall_time_loop_s"], "loop_cpu_s": cpu_plain,
        "loop_per_simulated_s": rz.summary["wall_time_loop_s"] / T_plain,
        "speedup_fast_over_plain": (rz.summary["wall_time_loop_s"] / T_plain) / (loop / T),
        "speedup_fast_over_plain_cpu": (cpu_plain / T_plain) / (res["loop_cpu_s"] / T)}
    (out_dir / "fast.json").write_text(json.dumps(res, indent=2) + "\n")
    _print(res)
    report.write("fast", res)
    return res


def _print(res: dict) -> None:
    e = res["vs_monolithic_sampled"]
    lc = res["libcosim_numWorkerThreads_0"]
    print(f"ct-circle fast ({res['scenario']}, T = {res['T_s']} s, h = {res['h_s'] * 1e3:g} ms, "
          f"{res['steps']} steps)")
    print(f"  loop time        {res['loop_wall_s']:.3f} s wall  -> {res['real_time_factor']:.1f}x "
          f"real time; CPU {res['loop_cpu_s']:.3f} s -> {res['real_time_factor_cpu']:.1f}x")
    print(f"  libcosim (0 workers, same .ssp) {lc['wall_s']:.3f} s  ({lc['over_ours']:.2f}x ours;"
          f" its direct exchange: {lc['vs_monolithic_sampled']['max_position_m'] * 1e3:.3f} mm, "
          f"{lc['vs_monolithic_sampled']['max_F_t_N']:.2f} N)")
    print(f"  monolithic reference (sampled controller) {res['monolithic_sampled_wall_s']:.2f} s;"
          f" continuous controller {res['monolithic_continuous_wall_s']:.2f} s")
    print(f"  vs reference: max position {e['max_position_m'] * 1e3:.4f} mm, max F_t "
          f"{e['max_F_t_N']:.3f} N  (bounds 1 mm, 10 N)")
    c = res["vs_monolithic_continuous_controller"]
    print(f"  vs continuous-controller run: {c['max_position_m'] * 1e3:.3f} mm, "
          f"{c['max_F_t_N']:.2f} N (the 100 Hz sampling itself)")
    print(f"  master overhead  {100 * res['master_overhead_share']:.1f} % of the loop "
          f"({res['fmu_calls_per_step']:.1f} FMU calls per step)")
    p = res["per_fmu"]
    print(f"  per-FMU cost (CPU us per macro step; timed run {p['loop_s']:.3f} s CPU, outside FMU "
          f"calls {100 * p['outside_fmu_calls_share']:.1f} %):")
    for name, v in p["table"].items():
        print(f"    {name:18s} {v['us_per_step']:8.1f} us  ({v['calls_per_step']:.1f} calls)")
    z = res["plain_coupling_h_0.25ms"]
    print(f"  plain ZOH coupling at 0.25 ms: {z['loop_per_simulated_s']:.2f} s per simulated s "
          f"-> fast/plain speed-up {z['speedup_fast_over_plain']:.1f}x wall, "
          f"{z['speedup_fast_over_plain_cpu']:.1f}x CPU")
