"""Compliant vs no-slip robot as co-simulations of FMUs: ``python -m bench.compliant_cosim``.

Runs the scenarios with our master (Jacobi) and writes
``bench/out/compliant_cosim.json`` and ``docs/img/compliant_cosim_uneven.png``:

1. uneven (two hills, tau = -4, -4, 0): ``scenarios/wmr3_uneven.toml`` (no-slip
   system, h = 0.02 s, to 2.3 s) and ``scenarios/wmr3_compliant_uneven.toml``
   (compliant system, h = 0.01 s, to 2.8 s): no-slip invalid-from and xi <= 0,
   compliant first lift-off (some N_i = 0 after 0.1 s) and xi <= 0; the plot
   puts path, xi(t), normal loads and slip speeds side by side with these marked.
   The monolithic compliant run's times (``bench/out/compliant_wmr3.json``, from
   ``python -m bench.compliant_wmr3``) are copied in when that file exists.
2. plane (tau = -0.5, -0.75, -0.004 t): the compliant system for 2 s and the
   no-slip system for the same time: centroid path difference at the end.

Wall time as a real-time factor (simulated time / wall time of the macro-step
loop, one process) for every run, all from this one run on this machine
(``--reuse DIR`` takes a finished scenario run from ``DIR/<scenario>/`` instead,
and the json says so: its timing is then from that run).
"""

from __future__ import annotations

import argparse
import csv
import json
import tempfile
import warnings
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from bench import report
from bench.compliant_wmr3 import plot
from cosim import load_scenario, run_scenario
from wmr_apps.views import register_views

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "bench" / "out"
IMG = ROOT / "docs" / "img"
SCEN = ROOT / "scenarios"
W = (1, 2, 3)
#: xi <= 0 as xi <= 1e-9 N: once the robot pivots on a tip-over axis xi is 0 up to rounding
#: (+-2e-13 N, either sign from one step to the next; tests/test_cosim_compliant.py)
XI_ZERO = 1e-9


def _read(path: Path) -> dict[str, np.ndarray]:
    with open(path, encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    data = np.array(rows[1:], dtype=float)
    return {h: data[:, k] for k, h in enumerate(rows[0])}


#: folder with earlier ``wmr-cosim run scenarios/NAME.toml --out REUSE/NAME`` results
REUSE: list[Path] = []


def run(name: str, out: Path, stop_time: float | None = None):
    """One scenario: (columns, summary with ``real_time_factor`` added).

    Taken from ``REUSE[0]/NAME/`` instead when that holds a finished run of it
    (status ok, final time = ``stop_time`` or the scenario's)."""
    stem = name.removesuffix(".toml")
    register_views()  # the scenarios' [animation] table, as wmr-cosim reads them
    sc = load_scenario(SCEN / name)
    want = stop_time if stop_time is not None else sc.stop_time
    old = REUSE[0] / stem if REUSE else None
    if old is not None and (old / "summary.json").exists():
        s = json.loads((old / "summary.json").read_text())
        if s["status"] == "ok" and abs(s["final_time"] - want) < 1e-9:
            s["reused_from"] = str(old)
            s["real_time_factor"] = float(s["final_time"] / s["wall_time_loop_s"])
            return _read(old / "results.csv"), s
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = run_scenario(sc, out / stem, stop_time=stop_time)
    s = dict(res.summary)
    if "wall_time_loop_s" not in s:
        raise RuntimeError(f"{name}: {s.get('status')}: {s.get('error')}")
    s["real_time_factor"] = float(s["final_time"] / s["wall_time_loop_s"])
    return _read(res.out_dir / "results.csv"), s


def _first(t: np.ndarray, mask: np.ndarray) -> float | None:
    k = np.flatnonzero(mask)
    return float(t[k[0]]) if k.size else None


def _noslip_view(d):
    n = len(d["time"])
    return SimpleNamespace(
        t=d["time"], xi=d["StabilityMonitor.xi"],
        X=np.column_stack((d["WMR3NoSlip.x_c"], d["WMR3NoSlip.y_c"])),
        normal_load=np.column_stack([d[f"WMR3NoSlip.N[{i}]"] for i in W]),
        slip=np.full((n, 3, 1), np.nan))  # fmt: skip


def _compliant_view(d):
    return SimpleNamespace(
        t=d["time"], xi=d["StabilityMonitor.xi"],
        X=np.column_stack((d["WMR3Platform.x_c"], d["WMR3Platform.y_c"])),
        N=np.column_stack([d[f"TorusContact{i}.N"] for i in W]),
        v_slip_long=np.column_stack([d[f"TorusContact{i}.v_slip_long"] for i in W]),
        v_slip_lat=np.column_stack([d[f"TorusContact{i}.v_slip_lat"] for i in W]))  # fmt: skip


def uneven(out: Path, stop: float) -> dict:
    ns, ns_sum = run("wmr3_uneven.toml", out)
    cp, cp_sum = run("wmr3_compliant_uneven.toml", out, stop)
    t = cp["time"]
    N = np.column_stack([cp[f"TorusContact{i}.N"] for i in W])
    slip = np.hypot(*(np.column_stack([cp[f"TorusContact{i}.v_slip_{c}"] for i in W])
                      for c in ("long", "lat")))  # fmt: skip
    res = {
        "noslip_invalid_from_s": _first(ns["time"], ns["WMR3NoSlip.valid"] < 0.5),
        "noslip_tipover_s": _first(ns["time"], ns["StabilityMonitor.xi"] <= 0),
        "noslip_t_end_s": float(ns["time"][-1]),
        "noslip_real_time_factor": ns_sum["real_time_factor"], "noslip_step_s": ns_sum["step_size"],
        "compliant_liftoff_s": _first(t, (t >= 0.1) & np.any(N <= 0.0, axis=1)),
        "compliant_liftoff_wheels": [i + 1 for i in range(3)
                                     if np.any((t >= 0.1) & (N[:, i] <= 0))],
        "compliant_tipover_s": _first(t, cp["StabilityMonitor.xi"] <= XI_ZERO),
        "compliant_t_end_s": float(t[-1]), "compliant_status": cp_sum["status"],
        "compliant_max_roll_rad": float(np.max(np.abs(cp["WMR3Platform.alpha"]))),
        "compliant_max_slip_speed_mps": float(slip.max()),
        "compliant_real_time_factor": cp_sum["real_time_factor"],
        "compliant_step_s": cp_sum["step_size"], "compliant_reused_from": cp_sum.get("reused_from"),
    }  # fmt: skip
    mono = OUT / "compliant_wmr3.json"
    if mono.exists():
        m = json.loads(mono.read_text()).get("uneven", {})
        res["monolithic_compliant_liftoff_s"] = m.get("compliant_liftoff_s")
        res["monolithic_compliant_tipover_s"] = m.get("compliant_tipover_s")
    marks = [(res["noslip_invalid_from_s"], "no-slip invalid", "k"),
             (res["noslip_tipover_s"], "no-slip xi <= 0", "grey"),
             (res["compliant_liftoff_s"], "compliant lift-off", "tab:orange"),
             (res["compliant_tipover_s"], "compliant xi <= 0", "tab:purple")]  # fmt: skip
    plot(IMG / "compliant_cosim_uneven.png", "co-simulation: two hills, tau = (-4, -4, 0)",
         _noslip_view(ns), [_compliant_view(cp)], ["wmr3_compliant.ssp (8 FMUs)"], marks)
    return res


def plane(out: Path, stop: float) -> dict:
    ns, ns_sum = run("wmr3_plane.toml", out, stop)
    cp, cp_sum = run("wmr3_compliant_plane.toml", out, stop)
    x = np.interp(ns["time"], cp["time"], cp["WMR3Platform.x_c"])
    y = np.interp(ns["time"], cp["time"], cp["WMR3Platform.y_c"])
    d = np.hypot(x - ns["WMR3NoSlip.x_c"], y - ns["WMR3NoSlip.y_c"])
    return {"t_end_s": float(cp["time"][-1]), "max_path_diff_m": float(d.max()),
            "compliant_real_time_factor": cp_sum["real_time_factor"],
            "compliant_step_s": cp_sum["step_size"],
            "noslip_real_time_factor": ns_sum["real_time_factor"],
            "rtf_ratio_compliant_to_noslip": cp_sum["real_time_factor"]
            / ns_sum["real_time_factor"]}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="uneven to 2.7 s, plane 0.5 s (default: 2.8 s, 2 s)")
    ap.add_argument("--reuse", type=Path, metavar="DIR",
                    help="take a scenario's results from DIR/<scenario>/ when finished there")
    a = ap.parse_args()
    if a.reuse is not None:
        REUSE.append(a.reuse)
    OUT.mkdir(parents=True, exist_ok=True)
    IMG.mkdir(parents=True, exist_ok=True)
    res = {}
    with tempfile.TemporaryDirectory() as tmp:
        res["plane"] = plane(Path(tmp), 0.5 if a.quick else 2.0)
        res["uneven"] = uneven(Path(tmp), 2.7 if a.quick else 2.8)
    (OUT / "compliant_cosim.json").write_text(json.dumps(res, indent=2))
    report.write("compliant_cosim", res)
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
