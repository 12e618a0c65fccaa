"""The tip-over study with ``--set model=compliant``: slip, lift-off and the actual fall.

* ``wmr3-tipover-point --set model=compliant``: the monolithic compliant robot
  (:func:`wmr_models.wmr3_compliant.simulate_compliant`, BDF at rtol 1e-6, peaked
  adhesion curve with ``mu_peak = mu``) on the point's terrain, from the same
  (x_c, y_c, heading), started in equilibrium on its springs, same torques.
  Summary: ``liftoff_time_s`` (first output time with some N_i = 0),
  ``fell`` / ``fall_time_s`` (the platform pitch or roll passed 1.2 rad: the
  robot actually fell over), ``tilt_limit`` (the run stopped because a rear
  wheel's tilt passed 1.0 rad, the wheel folding flat: not a fall, as in the
  no-slip point case), ``tipover_time_s`` (first xi <= 0), ``tipped`` (=
  ``fell``: for the compliant robot a tip-over is a fall, a lifted wheel that
  lands again is not one), ``min_xi``, ``distance_m``, ``max_slip_speed_mps``.
* ``wmr3-tipover-map --set model=compliant``: the compliant sweep in OUT and the
  no-slip sweep of the same grid in OUT/noslip/ (the same executor), the no-slip
  map ``tipover_map.png`` (of the no-slip runs) and ``tipover_map_compliant.png``:
  per cell, where the no-slip model declares itself invalid (``NS invalid``) and
  where it tips (``NS tip``), where the compliant robot first lifts a wheel
  (``C lift``), where it falls (``C fell``) and where its run ends at the tilt
  limit (``tilt limit``); cells where the two models
  disagree (one tips, the other does not) are framed, and the summary lists them
  (``disagreements``) with the reason read from the runs: the no-slip model
  tips after it has become invalid (a load below zero or a traction above
  mu N: the ground would have to pull or the wheels would slip), while the
  compliant robot lifts a wheel and lands again (its slip and lift-off take the
  load the no-slip constraints would need), or its run ends at the tilt limit (a
  rear wheel folding flat, ``tilt_limit``) without falling.

At the map's defaults (5 x 5: roughness 0-0.4 m, torque 1-5 N m, seed 7, 3 s;
``docs/img/tipover_map_compliant.png``): 9 cells agree with nothing happening
(roughness 0, and 0.1 m up to 4 N m); at 0.2 m both models end without a tip
(the no-slip run at its own tilt limit in 3 cells, the compliant one at its
wheel-tilt limit in all 5). The 11 cells that disagree are 0.1 m at 5 N m and
all of 0.3 and 0.4 m: the no-slip model tips (a load would have to pull, after
it became invalid 0.05-1.45 s earlier), the compliant robot does not fall but
its run ends at the tilt limit within -0.08..+0.18 s of the no-slip tip: a rear
wheel folds on its soft passive tilt joint (16.24 N m/rad) under the lateral
friction force while all three loads stay positive (7 cells) or just after a
wheel lifts (4 cells: 0.3 m at 5 N m, 0.4 m at 3-5 N m). Both models see the
loss of stability at the same time; they differ in how: the bilateral contact
makes it a tip, the compliant one a collapse of the rear suspension, after
which neither model applies (the torus contact degenerates as a wheel lies flat).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from wmr_models.traction import PeakedCurve
from wmr_models.wmr3_compliant import CompliantModel, compliant_equilibrium, simulate_compliant

__all__ = ["compliant_point", "comparison_plot", "disagreements"]

START = (4.0, 0.5, math.pi / 2)


def compliant_point(ter, p) -> dict[str, Any]:
    """The point case's summary for the compliant robot on terrain ``ter`` (module doc)."""
    model = CompliantModel(curve=PeakedCurve(mu_peak=float(p["mu"])))
    X0 = compliant_equilibrium(model, ter, *START)
    tq = float(p["torque"])
    run = simulate_compliant(model, ter, X0, (-tq, -tq, 0.0), float(p["t_end"]),
                             n_out=int(p["n_out"]), method="BDF", rtol=1e-6, atol=1e-8)
    fell = "fallen" in run.status
    k = int(np.argmin(run.xi))
    lift = run.liftoff_time(0.0)
    after = run.t > (lift if lift is not None else np.inf)
    landed = bool(np.any(np.all(run.N[after] > 0.0, axis=1)))
    loaded = run.N > 0.0  # a lifted wheel spins freely: its "slip" is no traction
    slip = np.where(loaded, np.hypot(run.v_slip_long, run.v_slip_lat), 0.0)
    return {"model": "compliant", "min_xi": float(run.xi[k]), "min_xi_time_s": float(run.t[k]),
            "critical_axis": int(run.critical_axis[k]) + 1, "tipped": fell, "fell": fell,
            "fall_time_s": float(run.t[-1]) if fell else None,
            "tipover_time_s": run.tipover_time, "liftoff_time_s": lift, "landed": landed,
            "lifted_at_end": bool(np.any(run.N[-1] <= 0.0)),
            "tilt_limit": "tilt limit" in run.status, "stop_reason": run.status,
            "t_end_s": float(run.t[-1]),
            "distance_m": float(np.linalg.norm(run.X[-1, :2] - run.X[0, :2])),
            "max_slip_speed_mps": float(slip.max()),
            "min_normal_load_N": float(run.N.min()), "no_slip_invalid_from_s": None,
            "wall_s": run.wall_s, "nfev": run.nfev}  # fmt: skip


def _fmt(v) -> str:
    return "-" if v is None else f"{v:.2f}"


def _lift_story(c: dict) -> str:
    if c.get("liftoff_time_s") is None:
        return "keeps its three wheels loaded"
    if c.get("lifted_at_end") and not c.get("landed"):
        return (f"lifts a wheel at {_fmt(c['liftoff_time_s'])} s and is still on two "
                f"wheels at the end ({_fmt(c['t_end_s'])} s) without falling")
    return f"lifts a wheel at {_fmt(c['liftoff_time_s'])} s and lands again"


def _stop_story(c: dict) -> str:
    if c.get("tilt_limit"):
        return (f"; its run stops at {_fmt(c['t_end_s'])} s at the tilt limit (a rear wheel "
                "folds towards flat on its tilt joint), not fallen")
    if "stopped" in str(c.get("stop_reason", "")) and not c.get("fell"):
        return f"; its run stops at {_fmt(c['t_end_s'])} s ({c['stop_reason'][:80]}), not fallen"
    return ""


def disagreements(ns_rows: list[dict], c_rows: list[dict]) -> list[dict[str, Any]]:
    """Cells where one model tips and the other does not, with the reason (module doc)."""
    c_by = {(r["roughness"], r["torque"]): r for r in c_rows if r["status"] == "ok"}
    out = []
    for n in ns_rows:
        c = c_by.get((n["roughness"], n["torque"]))
        if n["status"] != "ok" or c is None or bool(n.get("tipped")) == bool(c.get("tipped")):
            continue
        if n.get("tipped"):
            why = (f"the no-slip model tips at {_fmt(n['tipover_time_s'])} s, after it became "
                   f"invalid at {_fmt(n.get('no_slip_invalid_from_s'))} s; the compliant robot "
                   + _lift_story(c) + f" (loaded wheels' slip up to "
                   f"{c['max_slip_speed_mps']:.2f} m/s)" + _stop_story(c))
        else:
            why = (f"the compliant robot falls at {_fmt(c['fall_time_s'])} s (lift-off "
                   f"{_fmt(c['liftoff_time_s'])} s); the no-slip model does not tip (min xi "
                   f"{n['min_xi']:.1f} N, invalid from {_fmt(n.get('no_slip_invalid_from_s'))} s)")
        out.append({"roughness": n["roughness"], "torque": n["torque"],
                    "noslip_tipped": bool(n.get("tipped")),
                    "compliant_fell": bool(c.get("tipped")), "why": why})
    return out


def comparison_plot(path: Path, rough: list[float], torques: list[float], ns_rows: list[dict],
                    c_rows: list[dict], plt) -> None:
    """``tipover_map_compliant.png``: both models' min xi side by side, the times per cell."""
    fig, axs = plt.subplots(1, 2, figsize=(13, 5.2), sharey=True)
    bad = {(d["roughness"], d["torque"]) for d in disagreements(ns_rows, c_rows)}
    vals = [r["min_xi"] for r in ns_rows + c_rows if r["status"] == "ok"]
    lo, hi = (min(0.0, min(vals)), max(vals)) if vals else (0.0, 1.0)
    for ax, rows, title in ((axs[0], ns_rows, "no-slip model"),
                            (axs[1], c_rows, "compliant model (slip, lift-off)")):
        xi = np.full((len(rough), len(torques)), np.nan)
        for r in rows:
            if r["status"] == "ok":
                xi[rough.index(r["roughness"]), torques.index(r["torque"])] = r["min_xi"]
        im = ax.imshow(xi, origin="lower", cmap="RdYlGn", aspect="auto", vmin=lo, vmax=hi)
        for r in rows:
            i, j = rough.index(r["roughness"]), torques.index(r["torque"])
            if r["status"] != "ok":
                txt = "failed"
            elif r.get("model") == "compliant":
                txt = (f"C lift {_fmt(r.get('liftoff_time_s'))}\n"
                       f"C fell {_fmt(r.get('fall_time_s'))}"
                       + (f"\ntilt limit {_fmt(r['t_end_s'])}" if r.get("tilt_limit") else ""))
            else:
                txt = (f"NS invalid {_fmt(r.get('no_slip_invalid_from_s'))}\n"
                       f"NS tip {_fmt(r.get('tipover_time_s') if r.get('tipped') else None)}")
            ax.text(j, i, txt, ha="center", va="center", fontsize=6.5)
            if (r["roughness"], r["torque"]) in bad:
                ax.add_patch(plt.Rectangle((j - 0.48, i - 0.48), 0.96, 0.96, fill=False,
                                           ec="k", lw=2.2))  # fmt: skip
        ax.set_xticks(range(len(torques)), [f"{t:g}" for t in torques])
        ax.set_yticks(range(len(rough)), [f"{v:g}" for v in rough])
        ax.set_xlabel("drive torque per rear wheel [N m]")
        ax.set_title(f"{title}: min xi [N], times [s]", fontsize=9)
        fig.colorbar(im, ax=ax)
    axs[0].set_ylabel("terrain roughness (peak height) [m]")
    fig.suptitle("tip-over map, no-slip vs compliant (seeded random terrain; our study); "
                 "framed: the models disagree", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
