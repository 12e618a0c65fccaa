"""Compliant vs no-slip co-simulation loop cost and per-FMU cost table.

``python -m bench.compliant_speed [--keys plane ...] [--stop-time 2]``.

For each scenario key (plane, incline, obstacle, uneven) runs, in this one
process and one after the other, ``scenarios/wmr3_compliant_KEY.toml`` and
``scenarios/wmr3_KEY.toml`` (no-slip) to the same simulated time with our
master, and reports

* the loop's wall time and process CPU time (``time.process_time()`` summed
  over the scheme's macro steps; the FMUs run in this process), the
  real-time factor (simulated time / loop wall time) and the ratio
  compliant loop / no-slip loop: the issue's figure;
* the compliant run's per-FMU cost: ``fmi2DoStep`` and the get/set calls of
  each instance (a get of a feedthrough output includes that output's
  computation), the master's own work as the rest of the loop.

``--repeat N`` runs each system N times per scenario, interleaved, and keeps
the fastest loop of each (with its per-FMU table): on a shared machine single
runs of 2 s scatter by tens of percent.

Writes ``bench/out/compliant_speed.json`` and ``bench/out/compliant_speed.md``
(the table) and prints ``uptime``'s load beside the figures: on a shared
machine only the ratios in one run mean much.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
import warnings
from collections import defaultdict
from contextlib import contextmanager
from pathlib import Path

# The project's wmr_models first (before any FMU is loaded): an FMU loaded first would leave
# wmr_models pointing at its extraction folder, deleted after the run (tests/conftest.py).
import wmr_models  # noqa: F401
from bench import report
from cosim import algorithms as _algorithms
from cosim import load_scenario, run_scenario
from cosim import master as _master
from wmr_apps.checks import register_checks
from wmr_apps.views import register_views

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "bench" / "out"
SCEN = ROOT / "scenarios"
KEYS = ("plane", "incline", "obstacle", "uneven")


@contextmanager
def loop_cpu():
    """Process CPU time spent in the Jacobi scheme's ``advance`` (the macro-step loop without
    the recording): yields a one-element list holding the seconds."""
    acc = [0.0]
    cls = _algorithms.Jacobi
    adv = cls.advance

    def advance(self, cs, n):
        c0 = time.process_time()
        try:
            return adv(self, cs, n)
        finally:
            acc[0] += time.process_time() - c0

    cls.advance = advance
    try:
        yield acc
    finally:
        cls.advance = adv


@contextmanager
def per_instance_timing():
    """Attribute the profiled FMI calls of :class:`cosim.master.Coupling` to instances:
    yields a dict instance -> {"do_step_s", "get_set_s", "calls"}."""
    table: dict[str, dict[str, float]] = defaultdict(
        lambda: {"do_step_s": 0.0, "get_set_s": 0.0, "calls": 0})
    cls = _master.Coupling
    timed, step = cls._timed_call, cls.do_step

    def timed_call(self, g):
        t0 = time.perf_counter()
        s = timed(self, g)
        row = table[g.slave.name]
        row["get_set_s"] += time.perf_counter() - t0
        row["calls"] += 1
        return s

    def do_step(self, slave, t, h):
        t0 = time.perf_counter()
        step(self, slave, t, h)
        row = table[slave.name]
        row["do_step_s"] += time.perf_counter() - t0
        row["calls"] += 1

    cls._timed_call, cls.do_step = timed_call, do_step
    try:
        yield table
    finally:
        cls._timed_call, cls.do_step = timed, step


def _run(name: str, out: Path, stop: float, profile: bool = False) -> dict:
    sc = load_scenario(SCEN / name)
    with warnings.catch_warnings(), loop_cpu() as acc:
        warnings.simplefilter("ignore")
        res = run_scenario(sc, out / name.removesuffix(".toml"), stop_time=stop,
                           profile=profile)  # fmt: skip
    cpu = acc[0]
    s = res.summary
    if s.get("status") != "ok":
        raise RuntimeError(f"{name}: {s.get('status')}: {s.get('error')}")
    return {"step_s": s["step_size"] if "step_size" in s else sc.step_size,
            "final_time_s": s["final_time"], "loop_wall_s": s["wall_time_loop_s"],
            "process_cpu_s": cpu, "real_time_factor": s["final_time"] / s["wall_time_loop_s"],
            "cpu_real_time_factor": s["final_time"] / cpu}  # fmt: skip


def compare(key: str, stop: float, out: Path, repeat: int = 1) -> dict:
    """``repeat`` compliant and no-slip runs of scenario ``key`` to ``stop`` s, interleaved;
    the fastest loop (wall) of each system counts, with its per-FMU table (module doc)."""
    comps, noslips = [], []
    for _ in range(max(1, int(repeat))):
        with per_instance_timing() as table:
            comp = _run(f"wmr3_compliant_{key}.toml", out, stop, profile=True)
        comp["per_fmu"] = {k: dict(v) for k, v in sorted(table.items())}
        comps.append(comp)
        noslips.append(_run(f"wmr3_{key}.toml", out, stop))
    comp = min(comps, key=lambda r: r["loop_wall_s"])
    noslip = min(noslips, key=lambda r: r["loop_wall_s"])
    per_fmu = comp.pop("per_fmu")
    return {"compliant": comp, "noslip": noslip,
            "loop_ratio_compliant_to_noslip": comp["loop_wall_s"] / noslip["loop_wall_s"],
            "cpu_ratio_compliant_to_noslip": comp["process_cpu_s"] / noslip["process_cpu_s"],
            "per_fmu": per_fmu, "repeat": len(comps)}  # fmt: skip


def markdown(res: dict) -> str:
    """The per-FMU cost table and the ratios as Markdown."""
    lines = [f"load (uptime): {res['load']}; fastest of {res.get('repeat', 1)} run(s) each", "",
             "| scenario | compliant h [s] | compliant x real time (wall / CPU) | "
             "no-slip x real time (wall / CPU) | loop ratio compliant/no-slip (wall / CPU) |",
             "|---|---|---|---|---|"]  # fmt: skip
    for key, r in res["runs"].items():
        c, n = r["compliant"], r["noslip"]
        lines.append(f"| {key} | {c['step_s']:g} | {c['real_time_factor']:.2f} / "
                     f"{c['cpu_real_time_factor']:.2f} | {n['real_time_factor']:.2f} / "
                     f"{n['cpu_real_time_factor']:.2f} | "
                     f"{r['loop_ratio_compliant_to_noslip']:.2f} / "
                     f"{r['cpu_ratio_compliant_to_noslip']:.2f} |")
    for key, r in res["runs"].items():
        loop = r["compliant"]["loop_wall_s"]
        lines += ["", f"per-FMU cost, compliant {key} (share of the loop's wall time)", "",
                  "| instance | doStep [%] | get/set [%] | calls |", "|---|---|---|---|"]
        fmus = 0.0
        for name, row in r["per_fmu"].items():
            fmus += row["do_step_s"] + row["get_set_s"]
            lines.append(f"| {name} | {100 * row['do_step_s'] / loop:.1f} | "
                         f"{100 * row['get_set_s'] / loop:.1f} | {row['calls']} |")
        lines.append(f"| master (rest of the loop) | {100 * (1 - fmus / loop):.1f} | | |")
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keys", nargs="+", default=list(KEYS), choices=KEYS)
    ap.add_argument("--stop-time", type=float, default=2.0,
                    help="simulated time of every run (s; default 2)")
    ap.add_argument("--repeat", type=int, default=1,
                    help="runs of each system per scenario, interleaved; the fastest loop of "
                         "each counts (default 1; on a shared machine 3 steadies the ratios)")
    a = ap.parse_args()
    register_views()  # the scenarios' [animation] tables (wmr-cosim registers them too)
    register_checks()
    OUT.mkdir(parents=True, exist_ok=True)
    res = {"load": " ".join(f"{x:.2f}" for x in os.getloadavg()), "repeat": a.repeat,
           "runs": {}}
    with tempfile.TemporaryDirectory() as tmp:
        for key in a.keys:
            res["runs"][key] = compare(key, a.stop_time, Path(tmp), a.repeat)
    res["load_after"] = " ".join(f"{x:.2f}" for x in os.getloadavg())
    (OUT / "compliant_speed.json").write_text(json.dumps(res, indent=2))
    (OUT / "compliant_speed.md").write_text(markdown(res))
    print(markdown(res))
    report.write("compliant_speed", res)


if __name__ == "__main__":
    main()
