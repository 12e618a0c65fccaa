"""Benchmarks and evidence for the cosim master: ``python -m bench [--quick]``.

Writes ``bench/out/results.json`` and ``bench/out/error_vs_step.png``. All
ratios come from one run on one machine. Parts:

All parts use the reference parameters of the monolithic lecture cases
(``wmr_apps.cases.omni_cases``: circle R = 2 m at 0.75 m/s, tau_max = 10 N m,
peaked adhesion mu_peak 0.8 / slip_peak 0.1 / slide_ratio 0.7, v_eps 0.1 m/s),
which ``build/systems/omni3_flat.ssp`` carries (wmr_apps/systems/omni3_flat.py).

1. accuracy: omni3_flat (computed torque, reference circle) co-simulated with
   Jacobi and Gauss-Seidel at h = 1, 0.5, 0.25, 0.125 ms vs the monolithic
   LSODA reference (``wmr_models.omni_sim``, rtol 1e-8); max position and
   traction-force error, observed order (plot ``error_vs_step.png``). At 1 ms
   the coupling chatters (module docstring of wmr_apps/systems/omni3_flat.py); the
   order is fitted on the non-chattering steps.
2. libcosim cross-check: the same ``omni3_flat.ssp`` run by libcosim (Jacobi,
   same step) vs our Jacobi with ``exchange="direct"`` (libcosim's exchange),
   with one and with two initial passes, and with the default consistent
   exchange, at h = 1 ms (both chatter) and 0.25 ms (the default). Plot
   ``traction_chatter.png``: F_t of wheel 1 over time, ours, libcosim, the
   monolithic reference.

   Why positions agree to 0.4 mm but F_t differed by 244 N (h = 1 ms): (a) at
   h = 1 ms the explicit coupling of the stiff slip-traction force chatters
   in both masters: F_t alternates between about +-130 N for the first
   0.6 s (the monolithic F_t is 2-8 N there); (b) libcosim iterates get/set
   at initialization, so its first step already sees the controller's t0
   torque, while our single-pass direct exchange steps the platform with the
   torque computed from the start inputs (0): our whole run lags libcosim by
   one step. A one-step shift of a signal that alternates sign each step is a
   difference of twice its amplitude, while the positions move by O(h v).
   With ``init_passes=2`` our direct Jacobi equals libcosim to rounding
   (F_t 1e-11 N, x 1e-16 m) even while both chatter. At the default
   h = 0.25 ms nothing chatters and the remaining difference between our
   consistent exchange and libcosim is the O(h) one-step lag of libcosim's
   direct exchange through the feedthrough loop.
4. sweeps (``bench/sweeps.py``, alone with ``--sweeps-only``): the same
   8-run sweep on 1 and 2 local processes and a 2-worker Dask LocalCluster.
3. speed: wall time per simulated second, ours vs libcosim (numWorkerThreads
   0 from the SSP annotation, and libcosim's default threads) vs FMPy's
   ``fmpy.ssp.simulation.simulate_ssp``; share of our wall time outside FMU
   calls (master overhead).
"""

from __future__ import annotations

import argparse
import json
import math
import tempfile
import time
import warnings
import zipfile
from pathlib import Path

import numpy as np

from bench import fast, report, sweeps
from bench.libcosim import libcosim_on
from cosim import read_ssp, simulate
from cosim.scenario import apply_overrides
from cosim.ssp import write_ssp
from wmr_apps.cases import omni_cases as oc
from wmr_models.omni_sim import simulate as simulate_monolithic

ROOT = Path(__file__).resolve().parents[1]
SSP = ROOT / "build" / "systems" / "omni3_flat.ssp"
OUT = Path(__file__).resolve().parent / "out"
CIRCLE = {"Trajectory.shape": 2, "Trajectory.radius": 2.0, "Trajectory.speed": 0.75}
#: the coupling default of wmr_apps/systems/omni3_flat.py (no traction chatter)
H_DEFAULT = 2.5e-4
NAMES_F = [f"WheelTraction{i}.F_t" for i in (1, 2, 3)]


def _system(params: dict):
    s = read_ssp(SSP)
    apply_overrides(s, params, {})
    return s


def ours(T: float, h: float, alg: str = "jacobi", opts: dict | None = None,
         profile: bool = False, params: dict | None = None, record=None):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s = _system(params or CIRCLE)
        t0 = time.perf_counter()
        r = simulate(s, stop_time=T, step_size=h, algorithm=alg, algorithm_options=opts or {},
                     keep_in_memory=True, profile=profile, record=record)
    return r, time.perf_counter() - t0


def monolithic(T: float, dt_out: float = 1e-3):
    """The reference circle of ``wmr-cases run omni-circle-model-based``, monolithic."""
    P = oc.CIRCLE_DEFAULTS
    return simulate_monolithic(oc.omni_scenario(P, oc.case_trajectory("circle", P), t_end=T,
                                                dt_out=dt_out))


def _errors(d: dict, ref) -> tuple[float, float]:
    t = d["time"]
    x = np.interp(t, ref.t, ref.pose[:, 0])
    y = np.interp(t, ref.t, ref.pose[:, 1])
    e_pos = float(np.max(np.hypot(d["OmniPlatform.x"] - x, d["OmniPlatform.y"] - y)))
    e_f = max(float(np.max(np.abs(d[n] - np.interp(t, ref.t, ref.F_t[:, i]))))
              for i, n in enumerate(NAMES_F))
    return e_pos, e_f


def accuracy(T: float, steps: list[float]) -> dict:
    ref = monolithic(T)
    out = {}
    for alg in ("jacobi", "gauss-seidel"):
        errs, ferrs = [], []
        for h in steps:
            r, _ = ours(T, h, alg, record=["OmniPlatform.x", "OmniPlatform.y", *NAMES_F])
            e_pos, e_f = _errors(r.data, ref)
            errs.append(e_pos)
            ferrs.append(e_f)
        orders = [math.log(errs[i] / errs[i + 1]) / math.log(steps[i] / steps[i + 1])
                  for i in range(len(steps) - 1)]
        stable = [i for i, e in enumerate(ferrs) if e < 10.0]
        fit = (float(np.polyfit(np.log([steps[i] for i in stable]),
                                np.log([errs[i] for i in stable]), 1)[0])
               if len(stable) >= 2 else None)
        out[alg] = {"steps_s": steps, "max_position_error_m": errs,
                    "max_traction_force_error_N": ferrs, "observed_orders": orders,
                    "chattering_steps_s": [steps[i] for i in range(len(steps))
                                           if i not in stable],
                    "observed_order_fit_non_chattering": fit,
                    "error_constant_C_m_per_s": [errs[i] / steps[i] for i in stable]}
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for alg, v in out.items():
        ax.loglog(v["steps_s"], v["max_position_error_m"], "o-", label=alg)
    ax.loglog(steps, [out["jacobi"]["max_position_error_m"][0] * h / steps[0] for h in steps],
              "k:", label="order 1")
    ax.set_xlabel("macro step h [s]")
    ax.set_ylabel("max position error vs monolithic [m]")
    ax.set_title(f"omni3_flat reference circle, T = {T} s\n(1 ms: traction chatter)")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(OUT / "error_vs_step.png", dpi=110)
    return out


def _libcosim_dir(num_workers: int | None) -> str:
    """Extract omni3_flat.ssp with the circle parameters (and worker threads) set."""
    d = tempfile.mkdtemp(prefix="lc-")
    s = _system(CIRCLE)
    p = write_ssp(s, Path(d) / "x.ssp", num_worker_threads=num_workers)
    with zipfile.ZipFile(p) as zf:
        zf.extractall(d)
    return d


def libcosim(T: float, h: float, num_workers: int | None = 0, names=()):
    return libcosim_on(_libcosim_dir(num_workers), T, h, names)


def fmpy_loop(T: float, h: float) -> float:
    from fmpy.ssp.simulation import simulate_ssp

    t0 = time.perf_counter()
    simulate_ssp(str(SSP), stop_time=T, step_size=h)
    return time.perf_counter() - t0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench")
    ap.add_argument("--quick", action="store_true", help="short runs (about 4 minutes)")
    ap.add_argument("--speed-only", action="store_true", help="only part 3")
    ap.add_argument("--fast", action="store_true",
                    help="only part 0: the fast ct-circle co-simulation (bench/fast.py)")
    ap.add_argument("--sweeps-only", action="store_true",
                    help="only the sweep engine speed-up (bench/sweeps.py)")
    args = ap.parse_args(argv)
    OUT.mkdir(parents=True, exist_ok=True)

    if args.sweeps_only:
        return sweeps.main([])
    fast.run(OUT)
    if args.fast:
        return 0
    T_acc = 1.0 if args.quick else 2.0
    T_speed = 0.25 if args.quick else 0.5
    h = H_DEFAULT
    res: dict = {"machine_note": "one run, one machine; FMUs are pythonfmu (Python) FMUs"}
    names = ["OmniPlatform.x", "OmniPlatform.y", "OmniPlatform.psi", "WheelTraction1.F_t"]
    if not args.speed_only:
        _parts_1_2(res, T_acc, T_speed, h, names)
    _part_3(res, T_speed, h, names)
    res["sweeps"] = sweeps.run()  # also bench/out/sweeps.json via python -m bench.sweeps
    report.write("sweeps", res["sweeps"])
    (OUT / "results.json").write_text(json.dumps(res, indent=2) + "\n")
    print(f"written {OUT / 'results.json'}")
    return 0


def _parts_1_2(res: dict, T_acc: float, T_speed: float, h: float, names: list[str]) -> None:
    # 1. accuracy
    steps = [1e-3, 5e-4, 2.5e-4, 1.25e-4]
    res["accuracy"] = accuracy(T_acc, steps)
    print("accuracy", json.dumps(res["accuracy"], indent=1))
    # 2. libcosim cross-check, at 1 ms (chatter) and at the default step
    ref = monolithic(T_speed, dt_out=1e-4)
    cross: dict = {"T_s": T_speed}
    traces = {}
    for hh in (1e-3, H_DEFAULT):
        lc, _ = libcosim(T_speed, hh, 0, names)
        t_lc = lc[names[0]][0]
        diffs: dict = {}
        variants = {"direct_init_passes_1": {"exchange": "direct"},
                    "direct_init_passes_2": {"exchange": "direct", "init_passes": 2},
                    "consistent": {}}
        for label, opts in variants.items():
            r, _ = ours(T_speed, hh, "jacobi", opts, record=names)
            m = min(len(t_lc), len(r.data["time"]))
            assert np.allclose(r.data["time"][:m], t_lc[:m], atol=1e-12)
            diffs[label] = {n: float(np.max(np.abs(r.data[n][:m] - lc[n][1][:m])))
                            for n in names}
            traces[(hh, label)] = (r.data["time"], r.data["WheelTraction1.F_t"])
        traces[(hh, "libcosim")] = (t_lc, lc["WheelTraction1.F_t"][1])
        ferr_lc = float(np.max(np.abs(lc["WheelTraction1.F_t"][1]
                                      - np.interp(t_lc, ref.t, ref.F_t[:, 0]))))
        cross[f"h_{hh:g}_s"] = {"max_abs_difference_to_libcosim": diffs,
                                "libcosim_F_t1_max_error_vs_monolithic_N": ferr_lc}
    res["libcosim_crosscheck"] = cross
    _plot_chatter(traces, ref)
    print("libcosim", json.dumps(res["libcosim_crosscheck"], indent=1))


def _plot_chatter(traces: dict, ref) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for ax, hh in zip(axs, (1e-3, H_DEFAULT), strict=True):
        t, f = traces[(hh, "libcosim")]
        ax.plot(t, f, color="C1", lw=1.6, alpha=0.6, label="libcosim (Jacobi)")
        t, f = traces[(hh, "direct_init_passes_1")]
        ax.plot(t, f, color="C0", lw=0.7, label="ours, direct exchange")
        t, f = traces[(hh, "consistent")]
        ax.plot(t, f, color="C2", lw=0.7, label="ours, consistent exchange (default)")
        ax.plot(ref.t, ref.F_t[:, 0], "k--", lw=1.0, label="monolithic (LSODA)")
        ax.set_ylabel("WheelTraction1.F_t [N]")
        ax.set_title(f"h = {hh * 1e3:g} ms")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    axs[0].set_xlim(0, min(0.15, ref.t[-1]))
    axs[1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(OUT / "traction_chatter.png", dpi=110)
    plt.close(fig)


def _part_3(res: dict, T_speed: float, h: float, names: list[str]) -> None:
    # 3. speed; we record the same 4 variables libcosim observes (each extra
    # recorded output is one more pythonfmu getter call per step)
    kw = {"record": names}
    r, wall_ours = ours(T_speed, h, "jacobi", {"exchange": "direct"}, **kw)
    r_prof, _ = ours(T_speed, h, "jacobi", {"exchange": "direct"}, profile=True, **kw)
    r_cons, wall_cons = ours(T_speed, h, "jacobi", **kw)
    r_cons_prof, _ = ours(T_speed, h, "jacobi", profile=True, **kw)
    _, wall_lc0 = libcosim(T_speed, h, 0, names)
    _, wall_lc = libcosim(T_speed, h, None, names)
    wall_fmpy = fmpy_loop(T_speed, h)

    def overhead(rp):
        tm = rp.summary["timing"]
        loop = rp.summary["wall_time_loop_s"]
        return {"fmu_do_step_share": tm["fmu_do_step_s"] / loop,
                "fmu_all_calls_share": (tm["fmu_do_step_s"] + tm["fmu_get_set_s"]) / loop,
                "master_overhead_share": 1 - (tm["fmu_do_step_s"] + tm["fmu_get_set_s"]) / loop,
                "fmu_calls_per_step": tm["fmu_calls"] / rp.summary["macro_steps"]}

    per = 1.0 / T_speed
    # libcosim's wall is simulate_until alone (instantiation excluded): compare our
    # stepping loop with it; FMPy's figure includes loading (no split available)
    wall_ours = r.summary["wall_time_loop_s"]
    wall_cons = r_cons.summary["wall_time_loop_s"]
    res["speed"] = {
        "T_s": T_speed, "h_s": h,
        "note": "ours and libcosim: stepping loop only (loading excluded); fmpy: whole call",
        "wall_per_sim_second_s": {
            "ours_jacobi_direct": wall_ours * per, "ours_jacobi_consistent": wall_cons * per,
            "libcosim_numWorkerThreads_0": wall_lc0 * per, "libcosim_default_threads":
                wall_lc * per, "fmpy_simulate_ssp": wall_fmpy * per},
        "ratios": {"libcosim0_over_ours_direct": wall_lc0 / wall_ours,
                   "libcosim_default_over_ours_direct": wall_lc / wall_ours,
                   "fmpy_over_ours_direct": wall_fmpy / wall_ours,
                   "consistent_over_direct": wall_cons / wall_ours},
        "overhead_direct": overhead(r_prof), "overhead_consistent": overhead(r_cons_prof),
    }
    print("speed", json.dumps(res["speed"], indent=1))


if __name__ == "__main__":
    raise SystemExit(main())
