"""Studies: many runs of a case through the sweep engine (:mod:`wmr_sweep`), with plots.

* ``wmr3-tipover-point``: one run of the three-wheeled robot (lecture 3) on a
  seeded random B-spline terrain (``terrain.synthetic_elevation``, degree 5,
  on [0, 8] x [-1, 15] m, base height 1 m) of peak roughness ``roughness`` (m)
  and shortest wavelength ``wavelength_min`` (m), from (4, 0.5) heading +y,
  with drive torque ``torque`` (N m) on both rear wheels (applied as
  ``-torque``, the lecture's sign for forward motion), steering torque 0.
  The same ``seed`` gives the same terrain shape at every roughness (the
  roughness scales it). Summary: ``min_xi`` (N), ``tipped`` (true when xi
  reached 0 or the run was stopped by the lift-off event: the bilateral
  contact model then needs a wheel to pull on the ground, i.e. the robot is
  tipping), ``tipover_time_s`` (the first of those times, null when none),
  ``tilt_limit`` (the run stopped because a rear wheel's lateral tilt passed
  ``max_tilt`` = 1.2 rad: the model left its range, which is not counted as a
  tip-over), ``stop_reason``, ``distance_m`` (platform centre, start to end).
  No plots (it is the unit of the map).
* ``wmr3-tipover-map``: the point case over the grid ``roughnesses`` x
  ``torques``; a heatmap of min xi with the tip-over time written in the
  tipped cells (``tipover_map.png``).
* Both take ``--set model=compliant`` (default ``noslip``): the compliant robot
  (slip, lift-off, the actual fall) and, for the map, the no-slip sweep beside it
  and ``tipover_map_compliant.png`` (:mod:`wmr_apps.cases.tipover_compliant`).
* ``omni-mu-montecarlo``: the omni circle (``omni-circle-model-based``, its
  own defaults and start conditions) over ``samples`` seeded uniform draws of
  mu_peak in [``mu_min``, ``mu_max``] and slip_peak in [``slip_min``,
  ``slip_max``]; histogram of the max radial error with the 5/50/95
  percentiles and the error against mu_peak (``mu_montecarlo.png``).

Both studies write ``OUT/sweep.parquet`` (or ``.csv``) and ``OUT/runs/<id>/``
and take the executor as parameters (``executor`` serial / process / dask,
``workers`` (0 = CPUs), ``scheduler`` (Dask address), ``dask_local``,
``retries``, ``timeout_s`` (0 = none), ``resume``, ``overwrite``), also settable
with the ``wmr-cases run`` options ``--executor``, ``--workers``, ``--scheduler``,
``--dask local``, ``--retries``, ``--timeout``, ``--resume``, ``--overwrite``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from wmr_apps.cases.plotting import pyplot
from wmr_apps.cases.registry import register
from wmr_apps.cases.sweep import run_case_sweep
from wmr_apps.cases.tipover_compliant import comparison_plot, compliant_point, disagreements
from wmr_models.terrain import BSplineTerrain, ElevationData, synthetic_elevation
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia, consistent_state, simulate_dynamics
from wmr_sweep import grid, monte_carlo
from wmr_sweep.cli import make_executor

EXECUTOR_DEFAULTS: dict[str, Any] = {"executor": "process", "workers": 0, "scheduler": "",
                                     "dask_local": False, "retries": 2, "timeout_s": 0.0,
                                     "resume": False, "overwrite": False}


def _sweep(case: str, runs: list, out: Path, p: Mapping[str, Any], base: Mapping[str, str]):
    kind = None if p["executor"] == "process" else p["executor"]  # a scheduler implies Dask
    ex = make_executor(kind, workers=p["workers"] or None,
                       scheduler=p["scheduler"] or None, dask_local=bool(p["dask_local"]),
                       retries=p["retries"])
    return run_case_sweep(case, runs, out, base, executor=ex,
                          timeout_s=p["timeout_s"] or None, resume=bool(p["resume"]),
                          overwrite=bool(p["overwrite"]))


# ----------------------------------------------------------------------------- tip-over


def tipover_terrain(roughness: float, seed: int, wavelength_min: float):
    d = synthetic_elevation(int(seed), extent=(0.0, 8.0, -1.0, 15.0), shape=(33, 65),
                            amplitude=float(roughness), wavelength_min=float(wavelength_min))
    return BSplineTerrain.fit(ElevationData(d.x, d.y, d.z + 1.0, gridded=True), degree=5)


POINT_DEFAULTS = {"roughness": 0.2, "torque": 3.0, "seed": 7, "wavelength_min": 2.0,
                  "t_end": 3.0, "n_out": 61, "mu": 1.0, "model": "noslip"}


@register("wmr3-tipover-point",
          "3-wheeled robot on a seeded random terrain: min force-angle margin, tip-over",
          POINT_DEFAULTS)
def run_tipover_point(out: Path, p: Mapping[str, Any]) -> dict[str, Any]:
    ter = tipover_terrain(p["roughness"], p["seed"], p["wavelength_min"])
    if p["model"] == "compliant":
        return compliant_point(ter, p)
    geom = WMR3Geometry()
    x0 = consistent_state(geom, ter, 4.0, 0.5, math.pi / 2)
    tq = float(p["torque"])
    run = simulate_dynamics(geom, ter, WMR3Inertia(), x0, (-tq, -tq, 0.0), float(p["t_end"]),
                            n_out=int(p["n_out"]))
    lifted = "lift-off" in run.status
    times = [t for t in (run.tipover_time, float(run.t[-1]) if lifted else None)
             if t is not None]
    k = int(np.argmin(run.xi))
    return {"model": "noslip", "min_xi": float(run.xi[k]), "min_xi_time_s": float(run.t[k]),
            "critical_axis": int(run.critical_axis[k]) + 1, "tipped": bool(times),
            "tipover_time_s": min(times) if times else None,
            "tilt_limit": "tilt limit" in run.status, "stop_reason": run.status,
            "t_end_s": float(run.t[-1]),
            "distance_m": float(np.linalg.norm(run.X[-1, :2] - run.X[0, :2])),
            "no_slip_invalid_from_s": run.invalid_from(float(p["mu"]))}


MAP_DEFAULTS = {"roughnesses": [0.0, 0.1, 0.2, 0.3, 0.4], "torques": [1.0, 2.0, 3.0, 4.0, 5.0],
                **{k: v for k, v in POINT_DEFAULTS.items() if k not in ("roughness", "torque")},
                **EXECUTOR_DEFAULTS}


def _tipover_plot(out: Path, rough: list[float], torques: list[float], rows: list[dict]) -> None:
    plt = pyplot()
    xi = np.full((len(rough), len(torques)), np.nan)
    for r in rows:
        if r["status"] == "ok":
            xi[rough.index(r["roughness"]), torques.index(r["torque"])] = r["min_xi"]
    fig, ax = plt.subplots(figsize=(7, 5))
    im = ax.imshow(xi, origin="lower", cmap="RdYlGn", aspect="auto",
                   vmin=min(0.0, float(np.nanmin(xi)) if np.isfinite(xi).any() else 0.0))
    for r in rows:
        i, j = rough.index(r["roughness"]), torques.index(r["torque"])
        txt = ("failed" if r["status"] != "ok" else
               f"tip\n{r['tipover_time_s']:.2f} s" if r.get("tipped") else
               f"tilt limit\n{r['t_end_s']:.2f} s" if r.get("tilt_limit") else "")
        ax.text(j, i, txt, ha="center", va="center", fontsize=7)
    ax.set_xticks(range(len(torques)), [f"{t:g}" for t in torques])
    ax.set_yticks(range(len(rough)), [f"{v:g}" for v in rough])
    ax.set_xlabel("drive torque per rear wheel [N m]")
    ax.set_ylabel("terrain roughness (peak height) [m]")
    fig.colorbar(im, ax=ax, label="min force-angle margin xi [N]")
    ax.set_title("3-wheeled robot tip-over map (seeded random terrain; our study)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "tipover_map.png", dpi=110)
    plt.close(fig)


@register("wmr3-tipover-map",
          "tip-over risk map of the 3-wheeled robot: terrain roughness x drive torque (sweep)",
          MAP_DEFAULTS)
def run_tipover_map(out: Path, p: Mapping[str, Any]) -> dict[str, Any]:
    rough = [float(v) for v in p["roughnesses"]]
    torques = [float(v) for v in p["torques"]]
    base = {k: str(p[k]) for k in ("seed", "wavelength_min", "t_end", "n_out", "mu", "model")}
    design = grid({"roughness": rough, "torque": torques})
    res = _sweep("wmr3-tipover-point", design, out, p, base)
    ok = [r for r in res.rows if r["status"] == "ok"]
    s = {"runs": len(res.rows), "failed_runs": res.n_failed, "table": res.table.name,
         "tipped_runs": sum(bool(r.get("tipped")) for r in ok),
         "tilt_limit_runs": sum(bool(r.get("tilt_limit")) for r in ok),
         "min_xi": min((r["min_xi"] for r in ok), default=None), "model": p["model"]}
    if p["model"] != "compliant":
        _tipover_plot(out, rough, torques, res.rows)
        return {**s, "plots": ["tipover_map.png"]}
    # the compliant map: the no-slip sweep of the same grid beside it (tipover_compliant)
    ns = _sweep("wmr3-tipover-point", design, out / "noslip", p, {**base, "model": "noslip"})
    _tipover_plot(out / "noslip", rough, torques, ns.rows)
    comparison_plot(out / "tipover_map_compliant.png", rough, torques, ns.rows, res.rows, pyplot())
    ns_ok = [r for r in ns.rows if r["status"] == "ok"]
    return {**s, "fell_runs": s["tipped_runs"],
            "liftoff_runs": sum(r.get("liftoff_time_s") is not None for r in ok),
            "noslip_tipped_runs": sum(bool(r.get("tipped")) for r in ns_ok),
            "noslip_invalid_runs": sum(r.get("no_slip_invalid_from_s") is not None
                                       for r in ns_ok),
            "noslip_failed_runs": ns.n_failed, "noslip_table": f"noslip/{ns.table.name}",
            "disagreements": disagreements(ns.rows, res.rows),
            "plots": ["tipover_map_compliant.png", "noslip/tipover_map.png"]}


# ----------------------------------------------------------------------------- omni mu MC

MC_DEFAULTS = {"samples": 32, "seed": 2026, "mu_min": 0.08, "mu_max": 0.8, "slip_min": 0.05,
               "slip_max": 0.3, "revolutions": 1.0, **EXECUTOR_DEFAULTS}


def _mc_plot(out: Path, rows: list[dict], pct: dict[str, float]) -> None:
    plt = pyplot()
    ok = [r for r in rows if r["status"] == "ok"]
    err = np.array([r["max_radial_error_m"] for r in ok])
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.5))
    lo, hi = float(err.min()), float(err.max())
    bins = np.geomspace(lo, hi, max(5, 2 * int(math.sqrt(len(err))))) if hi > lo else 5
    axs[0].hist(err, bins=bins, color="C0", alpha=0.8)  # log bins: a few runs lose the circle
    axs[0].set_xscale("log" if hi > 2 * lo else "linear")
    for (name, v), c in zip(pct.items(), ("C1", "C2", "C3"), strict=False):
        axs[0].axvline(v, color=c, ls="--", label=f"{name} = {v:.3f} m")
    axs[0].set_xlabel("max radial error [m]")
    axs[0].set_ylabel("runs")
    axs[0].legend(fontsize=8)
    axs[0].set_title(f"omni circle, {len(err)} runs, random mu_peak and slip_peak", fontsize=9)
    sc = axs[1].scatter([r["mu_peak"] for r in ok], err, c=[r["slip_peak"] for r in ok],
                        cmap="viridis")
    fig.colorbar(sc, ax=axs[1], label="slip_peak [1]")
    axs[1].set_xlabel("mu_peak [1]")
    axs[1].set_ylabel("max radial error [m]")
    axs[1].set_yscale("log" if hi > 2 * lo else "linear")
    axs[1].grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "mu_montecarlo.png", dpi=110)
    plt.close(fig)


@register("omni-mu-montecarlo",
          "omni circle under the model-based law: radial error over random mu_peak, slip_peak",
          MC_DEFAULTS)
def run_mu_montecarlo(out: Path, p: Mapping[str, Any]) -> dict[str, Any]:
    runs = monte_carlo({"mu_peak": {"uniform": [p["mu_min"], p["mu_max"]]},
                        "slip_peak": {"uniform": [p["slip_min"], p["slip_max"]]}},
                       int(p["samples"]), int(p["seed"]))
    res = _sweep("omni-circle-model-based", runs, out, p,
                 {"revolutions": str(p["revolutions"])})
    err = [r["max_radial_error_m"] for r in res.rows if r["status"] == "ok"]
    pct = ({f"p{q}": float(np.percentile(err, q)) for q in (5, 50, 95)} if err else {})
    if err:
        _mc_plot(out, res.rows, pct)
    return {"runs": len(res.rows), "failed_runs": res.n_failed, "table": res.table.name,
            "max_radial_error_percentiles_m": pct,
            "max_radial_error_mean_m": float(np.mean(err)) if err else None,
            "plots": ["mu_montecarlo.png"] if err else []}


# ----------------------------------------------------------------------------- CLI


def add_run_arguments(p: Any) -> None:
    """``wmr-cases run`` options for the studies (they become ``--set`` values)."""
    g = p.add_argument_group("studies (wmr3-tipover-map, omni-mu-montecarlo)")
    g.add_argument("--executor", choices=("serial", "process", "dask"))
    g.add_argument("--workers", type=int, metavar="N")
    g.add_argument("--scheduler", metavar="ADDRESS", help="Dask scheduler, tcp://host:8786")
    g.add_argument("--dask", choices=("local",), help="'local': start a Dask LocalCluster")
    g.add_argument("--retries", type=int, metavar="N")
    g.add_argument("--timeout", type=float, metavar="SECONDS", help="per-run timeout")
    g.add_argument("--resume", action="store_true", help="skip runs already in the table")
    g.add_argument("--overwrite", action="store_true",
                   help="replace the table of an earlier run of the study in --out")


def run_argument_sets(args: Any) -> list[str]:
    """The given study options as ``KEY=VALUE`` strings (a case without them rejects them)."""
    vals = {"executor": args.executor, "workers": args.workers, "scheduler": args.scheduler,
            "dask_local": True if args.dask == "local" else None, "retries": args.retries,
            "timeout_s": args.timeout, "resume": True if args.resume else None,
            "overwrite": True if args.overwrite else None}
    return [f"{k}={v}" for k, v in vals.items() if v is not None]
