"""The benchmarks' page: each bench writes its current table into ``docs/performance.md``.

Every bench calls :func:`write` with its name and result dict at the end of its run (after
its JSON in ``bench/out/``); the section of the page between ``<!-- bench:NAME -->`` and
``<!-- /bench:NAME -->`` is replaced by one table (ratios first, then the absolute times
beside them), headed by the date, the command, the machine and its load average at the
end of the run. Nothing else on the page changes, so the page holds one current table per
benchmark and no history. ``WMR_BENCH_MACHINE`` (environment) adds a description of the
machine (e.g. "2 cores shared with other users").

    python -m bench.report [DIR]

rewrites every section from the JSON files in ``DIR`` (default ``bench/out``) and the
date, machine and load that :func:`write` kept beside each.
"""

from __future__ import annotations

import datetime as _dt
import json
import os
import platform
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "performance.md"
OUT = ROOT / "bench" / "out"

Rows = list[tuple[str, str]]


def machine() -> str:
    """CPU model, core count and the optional description of the machine."""
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    note = os.environ.get("WMR_BENCH_MACHINE", "").strip()
    return f"{cores} cores ({model}, Python {platform.python_version()})" + \
        (f", {note}" if note else "")


def _f(v: Any, fmt: str = ".3g", unit: str = "") -> str:
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return f"{v:{fmt}}{(' ' + unit) if unit else ''}"
    return "n/a" if v is None else str(v)


def _mm(metres: Any, fmt: str) -> str:
    return _f(1e3 * metres, fmt, "mm") if isinstance(metres, (int, float)) else "n/a"


def _g(d: dict, *keys: str) -> Any:
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return None
        d = d[k]
    return d


# ---------------------------------------------------------------------- one formatter each
def fast_rows(r: dict) -> Rows:
    """``python -m bench --fast`` (bench/fast.py)."""
    lc = r.get("libcosim_numWorkerThreads_0", {})
    s, c = r.get("vs_monolithic_sampled", {}), r.get("vs_monolithic_continuous_controller", {})
    z = r.get("plain_coupling_h_0.25ms", {})
    rows = [
        ("real-time factor (simulated s per wall s of the loop)",
         f"{_f(r.get('real_time_factor'))}x wall, {_f(r.get('real_time_factor_cpu'))}x CPU"),
        ("libcosim on the same .ssp / ours (wall)", _f(lc.get("over_ours"))),
        ("fast coupling over the plain coupling at 0.25 ms",
         f"{_f(z.get('speedup_fast_over_plain'))}x wall, "
         f"{_f(z.get('speedup_fast_over_plain_cpu'))}x CPU"),
        ("master overhead (time outside the FMU calls)",
         _f(100 * r["master_overhead_share"], ".1f", "%") if "master_overhead_share" in r
         else "n/a"),
        ("FMU calls per macro step", _f(r.get("fmu_calls_per_step"), ".1f")),
        ("vs its reference (100 Hz sampled controller)",
         f"{_mm(s.get('max_position_m'), '.4f')}, "
         f"{_f(s.get('max_F_t_N'), '.2f', 'N')}"),
        ("vs the monolithic run with the continuous controller",
         f"{_mm(c.get('max_position_m'), '.1f')}, "
         f"{_f(c.get('max_F_t_N'), '.1f', 'N')}"),
        ("loop time (wall / CPU)",
         f"{_f(r.get('loop_wall_s'), '.3f', 's')} / {_f(r.get('loop_cpu_s'), '.3f', 's')} for "
         f"{_f(r.get('T_s'))} s, {_f(r.get('steps'), 'd')} steps of {_f(r.get('h_s'))} s"),
        ("libcosim loop (wall); its direct exchange vs the reference",
         f"{_f(lc.get('wall_s'), '.3f', 's')}; "
         f"{_mm(_g(lc, 'vs_monolithic_sampled', 'max_position_m'), '.1f')}, "
         f"{_f(_g(lc, 'vs_monolithic_sampled', 'max_F_t_N'), '.1f', 'N')}"),
        ("monolithic references (wall: sampled / continuous)",
         f"{_f(r.get('monolithic_sampled_wall_s'), '.2f', 's')} / "
         f"{_f(r.get('monolithic_continuous_wall_s'), '.2f', 's')}"),
    ]
    for name, v in (_g(r, "per_fmu", "table") or {}).items():
        rows.append((f"per-FMU cost: {name}", f"{_f(v.get('us_per_step'), '.0f')} us CPU per step"))
    return rows


def sweeps_rows(r: dict) -> Rows:
    """``python -m bench.sweeps``: the same sweep on 1 and 2 processes and a Dask cluster."""
    m = r.get("speedup_vs_pool_1_mean", {})
    rounds = r.get("rounds", [])
    per = lambda n: ", ".join(_f(_g(x, "speedup_vs_pool_1", n), ".2f") for x in rounds)  # noqa: E731
    wall = lambda n: ", ".join(_f(_g(x, n, "wall_s"), ".1f", "s") for x in rounds)  # noqa: E731
    return [
        ("2 processes vs 1 (speed-up; mean, per round)",
         f"{_f(m.get('pool_2'), '.2f')}x ({per('pool_2')})"),
        ("2-worker Dask LocalCluster vs 1 process, cluster start included",
         f"{_f(m.get('dask_local_2'), '.2f')}x ({per('dask_local_2')})"),
        ("same metrics on every executor", str(r.get("same_metrics_on_every_executor"))),
        ("wall time, 1 process", wall("pool_1")),
        ("wall time, 2 processes", wall("pool_2")),
        ("wall time, Dask", wall("dask_local_2")),
        ("the sweep",
         f"{r.get('runs')} runs of {r.get('case')}, {r.get('revolutions')} revolution each"),
    ]


def wmr3_rows(r: dict) -> Rows:
    """``python -m bench.wmr3``: the no-slip system against the monolithic case."""
    rows = []
    pair = lambda p: " / ".join(  # noqa: E731
        "none" if x is None else _f(x, ".3g") + " s" for x in (p or [None, None]))
    for key, v in r.items():
        if isinstance(v, dict) and "ratio_loop" in v:
            rows.append((f"{key}: co-simulation / monolithic (loop wall time)",
                         f"{_f(v.get('ratio_loop'), '.2f')}; real-time factor co-sim "
                         f"{_f(v.get('rtf_cosim'), '.2f')}x wall, "
                         f"{_f(v.get('rtf_cosim_loop_cpu'), '.2f')}x loop CPU, "
                         f"{_f(v.get('rtf_cosim_cpu'), '.2f')}x CPU (loading included); "
                         f"monolithic {_f(v.get('rtf_monolithic'), '.2f')}x wall, "
                         f"{_f(v.get('rtf_monolithic_cpu'), '.2f')}x CPU "
                         f"({_f(v.get('stop_time_s'))} s at h = {_f(v.get('step_s'))} s)"))
            rows.append((f"{key}: co-simulation vs monolithic (position, xi)",
                         f"{_f(v.get('max_position_diff_m'), '.2g', 'm')}, "
                         f"{_f(v.get('max_xi_diff_N'), '.2g', 'N')}; tip-over (co-sim / "
                         f"monolithic) {pair(v.get('tipover_s'))}, no-slip invalid from "
                         f"{pair(v.get('invalid_from_s'))}"))
    return rows


def compliant_speed_rows(r: dict) -> Rows:
    """``python -m bench.compliant_speed``: the compliant system against the no-slip one."""
    rows: Rows = []
    ratios: Rows = []
    if (r.get("repeat") or 1) > 1:
        ratios.append(("runs per system and scenario", f"{r['repeat']}, interleaved; the "
                       "fastest loop of each counts"))
    for key, v in (r.get("runs") or {}).items():
        c, n = v.get("compliant", {}), v.get("noslip", {})
        ratios.append((f"{key}: compliant loop / no-slip loop (wall / CPU)",
                     f"{_f(v.get('loop_ratio_compliant_to_noslip'), '.2f')} / "
                     f"{_f(v.get('cpu_ratio_compliant_to_noslip'), '.2f')}"))
        rows.append((f"{key}: real-time factor, compliant (wall / CPU)",
                     f"{_f(c.get('real_time_factor'), '.2f')}x / "
                     f"{_f(c.get('cpu_real_time_factor'), '.2f')}x at h = {_f(c.get('step_s'))} s"))
        rows.append((f"{key}: real-time factor, no-slip (wall / CPU)",
                     f"{_f(n.get('real_time_factor'), '.2f')}x / "
                     f"{_f(n.get('cpu_real_time_factor'), '.2f')}x at h = {_f(n.get('step_s'))} s"))
        for inst, f in (v.get("per_fmu") or {}).items():
            rows.append((f"{key}: per-FMU cost {inst} (doStep + get/set)",
                         f"{_f(f.get('do_step_s', 0) + f.get('get_set_s', 0), '.3f', 's')} "
                         f"({_f(f.get('calls'), 'd')} calls)"))
    return ratios + rows


def container_rows(r: dict) -> Rows:
    """``python -m bench.container``: the container FMU in FMPy against our master."""
    names = {"container_fmpy": "FMPy on the container FMU Omni3Flat.fmu",
             "master_direct": "our master on its components, direct exchange (the container's)",
             "master_default": "our master, default consistent exchange"}
    rows = [(f"{names.get(k, k)}: wall time / our master's direct exchange (fastest runs)",
             f"{_f(v.get('ratio_to_master_direct'), '.2f')} (runs: "
             f"{', '.join(_f(s, '.2f', 's') for s in v.get('s', []))})")
            for k, v in r.items() if isinstance(v, dict)]
    return [*rows, ("what", "1 s of the omni circle at h = 0.25 ms, alternating rounds")]


def compliant_case_rows(r: dict) -> Rows:
    """``python -m bench.compliant_case``: the compliant case's loop against the no-slip case's."""
    rows: Rows = []
    for label, c in r.get("cases", {}).items():
        rows.append((f"{label}: compliant case / no-slip case, integration loop (whole case CPU)",
                     f"{_f(c.get('loop_ratio_compliant_to_noslip'), '.2f')} "
                     f"({_f(c.get('case_cpu_ratio_compliant_to_noslip'), '.2f')}); loops "
                     f"{_f(c.get('compliant_loop_s'), '.2f', 's')} / "
                     f"{_f(c.get('noslip_loop_s'), '.2f', 's')}"))
    return [*rows, ("what", f"median of {r.get('repeat', 'n/a')} alternating runs of each "
                    "model, the cases' defaults (inputs, terrain, start, tolerances)")]


def compliant_wmr3_rows(r: dict) -> Rows:
    """``python -m bench.compliant_wmr3``: the monolithic compliant model beside the no-slip one."""
    p, u = r.get("plane", {}), r.get("uneven", {})
    t = _f(p.get("t_end_s"), "g", "s")
    rows: Rows = [(f"plane, {t}: no-slip model, real-time factor (wall)",
                   f"{_f(p.get('noslip_real_time_factor'), '.2f')}x")]
    for lv in p.get("levels", []):
        xi = lv.get("max_xi_rel_diff")
        rows.append((f"plane, {t}: compliant, k_n {_f(lv.get('k_n_N_per_m'), '.3g', 'N/m')}, "
                     f"v_eps {_f(lv.get('v_eps_mps'), 'g', 'm/s')}, slip_peak "
                     f"{_f(lv.get('slip_peak'), 'g')}",
                     f"path {_mm(lv.get('max_path_diff_m'), '.3g')} and xi "
                     f"{_f(None if xi is None else 100 * xi, '.2g')}"
                     f" % from the no-slip model; {_f(lv.get('real_time_factor'), '.2f')}x "
                     "real time"))
    rows += [
        ("two hills, no-slip model: invalid from / xi <= 0",
         f"{_f(u.get('noslip_invalid_from_s'), '.3g', 's')} / "
         f"{_f(u.get('noslip_tipover_s'), '.3g', 's')} ({u.get('noslip_status', 'n/a')})"),
        ("two hills, compliant model: first lift-off / xi <= 0 (output samples)",
         f"{_f(u.get('compliant_liftoff_s'), '.3g', 's')} / "
         f"{_f(u.get('compliant_tipover_s'), '.3g', 's')}"),
        ("two hills, compliant model: end of the run",
         f"{_f(u.get('compliant_t_end_s'), '.3g', 's')} ({u.get('compliant_status', 'n/a')})"),
        ("two hills, compliant model: real-time factor (wall) / largest slip speed",
         f"{_f(u.get('compliant_real_time_factor'), '.2f')}x / "
         f"{_f(u.get('compliant_max_slip_speed_mps'), '.3g', 'm/s')}"),
    ]
    return rows


def compliant_cosim_rows(r: dict) -> Rows:
    """``python -m bench.compliant_cosim``: the compliant and the no-slip systems side by side."""
    p, u = r.get("plane", {}), r.get("uneven", {})
    t = _f(p.get("t_end_s"), "g", "s")
    return [
        (f"plane, {t}: real-time factor compliant / no-slip (loop wall)",
         f"{_f(p.get('compliant_real_time_factor'), '.2f')}x / "
         f"{_f(p.get('noslip_real_time_factor'), '.2f')}x (compliant at h = "
         f"{_f(p.get('compliant_step_s'), 'g', 's')})"),
        (f"plane, {t}: centroid path, compliant vs no-slip system (largest)",
         _mm(p.get("max_path_diff_m"), ".3g")),
        ("two hills: real-time factor compliant / no-slip (loop wall)",
         f"{_f(u.get('compliant_real_time_factor'), '.2f')}x to "
         f"{_f(u.get('compliant_t_end_s'), '.3g', 's')} / "
         f"{_f(u.get('noslip_real_time_factor'), '.2f')}x to "
         f"{_f(u.get('noslip_t_end_s'), '.3g', 's')}"),
        ("two hills, no-slip system: invalid from / xi <= 0",
         f"{_f(u.get('noslip_invalid_from_s'), '.3g', 's')} / "
         f"{_f(u.get('noslip_tipover_s'), '.3g', 's')}"),
        ("two hills, compliant system: first lift-off / xi <= 0 (recorded every step)",
         f"{_f(u.get('compliant_liftoff_s'), '.3g', 's')} / "
         f"{_f(u.get('compliant_tipover_s'), '.3g', 's')}"),
        ("two hills, monolithic compliant model: first lift-off / xi <= 0",
         f"{_f(u.get('monolithic_compliant_liftoff_s'), '.4g', 's')} / "
         f"{_f(u.get('monolithic_compliant_tipover_s'), '.4g', 's')}"),
        ("two hills, compliant system: largest roll / slip speed",
         f"{_f(u.get('compliant_max_roll_rad'), '.3g', 'rad')} / "
         f"{_f(u.get('compliant_max_slip_speed_mps'), '.3g', 'm/s')}"),
    ]


def generic_rows(r: dict, prefix: str = "") -> Rows:
    """Any result dict: its numbers, ratios first (keys naming a ratio, factor or speed-up)."""
    rows: Rows = []
    for k, v in r.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict):
            rows += generic_rows(v, name + ": ")
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            rows.append((name, _f(v, ".4g")))
    ratio = ("ratio", "over", "speedup", "factor", "rtf", "share")
    return sorted(rows, key=lambda kv: not any(w in kv[0] for w in ratio))


#: bench name -> (title, command, formatter)
BENCHES: dict[str, tuple[str, str, Callable[[dict], Rows]]] = {
    "fast": ("The fast co-simulation of the circle", "python -m bench --fast", fast_rows),
    "sweeps": ("Sweeps: process pool and Dask", "python -m bench.sweeps", sweeps_rows),
    "wmr3": ("The no-slip three-wheeled robot as FMUs", "python -m bench.wmr3", wmr3_rows),
    "container": ("The container FMU", "python -m bench.container", container_rows),
    "compliant_wmr3": ("The monolithic compliant model", "python -m bench.compliant_wmr3",
                       compliant_wmr3_rows),
    "compliant_cosim": ("The compliant robot as FMUs", "python -m bench.compliant_cosim",
                        compliant_cosim_rows),
    "compliant_case": ("The compliant case against the no-slip case",
                       "python -m bench.compliant_case", compliant_case_rows),
    "compliant_speed": ("The compliant system against the no-slip system",
                        "python -m bench.compliant_speed", compliant_speed_rows),
}
#: bench name -> its JSON in bench/out/
FILES = {"fast": "fast.json", "sweeps": "sweeps.json", "wmr3": "wmr3_results.json",
         "container": "container.json", "compliant_wmr3": "compliant_wmr3.json",
         "compliant_cosim": "compliant_cosim.json", "compliant_speed": "compliant_speed.json",
         "compliant_case": "compliant_case.json"}


def _meta() -> dict:
    """When, where and under which load a bench ends (stored beside its JSON)."""
    return {"date": f"{_dt.datetime.now(_dt.UTC):%Y-%m-%d}", "machine": machine(),
            "loadavg": list(os.getloadavg())}


def section(name: str, result: dict, meta: dict) -> str:
    """The page's section for bench ``name`` (markers included)."""
    title, command, rows_of = BENCHES[name]
    load = meta.get("loadavg")
    load_text = (f"load average {load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f} (1 / 5 / 15 min) "
                 "at the end of the run") if load else "load average not recorded"
    lines = [f"<!-- bench:{name} -->", f"## {title}", "",
             f"`{command}`, {meta.get('date', 'date not recorded')}, on "
             f"{meta.get('machine', 'a machine not recorded')}; {load_text}. One run; ratios "
             "are measured within it.", "",
             "| quantity | value |", "|---|---|"]
    lines += [f"| {k} | {v} |" for k, v in rows_of(result)]
    return "\n".join([*lines, f"<!-- /bench:{name} -->"])


def write(name: str, result: dict, page: Path = PAGE, meta: dict | None = None) -> None:
    """Replace (or append) bench ``name``'s section of ``page`` with ``result``'s table.

    Called at the end of a bench run (``meta`` then describes now and this machine, and is
    kept in ``bench/out/<name>.meta.json`` for :func:`main`)."""
    if meta is None:
        meta = _meta()
        OUT.mkdir(parents=True, exist_ok=True)
        (OUT / f"{name}.meta.json").write_text(json.dumps(meta) + "\n")
    text = page.read_text(encoding="utf-8") if page.exists() else "# Performance\n"
    new = section(name, result, meta)
    start, end = f"<!-- bench:{name} -->", f"<!-- /bench:{name} -->"
    if start in text and end in text:
        head, rest = text.split(start, 1)
        text = head + new + rest.split(end, 1)[1]
    else:
        text = text.rstrip("\n") + "\n\n" + new + "\n"
    page.write_text(text, encoding="utf-8")
    print(f"bench {name}: table written to {page}")


def main(argv: list[str] | None = None) -> int:
    out = Path((argv or sys.argv[1:] or [str(OUT)])[0])
    for name, file in FILES.items():
        path, meta = out / file, out / f"{name}.meta.json"
        if path.exists():
            result = json.loads(path.read_text())
            m = json.loads(meta.read_text()) if meta.exists() else {
                "date": f"{_dt.datetime.fromtimestamp(path.stat().st_mtime, _dt.UTC):%Y-%m-%d}"}
            if "loadavg" not in m and isinstance(result.get("load"), str):  # "1.0 2.0 3.0"
                m["loadavg"] = [float(x) for x in result["load"].split()[:3]]
            write(name, result, meta=m)
    return 0


if __name__ == "__main__":
    sys.exit(main())
