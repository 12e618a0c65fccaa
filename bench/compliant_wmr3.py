"""Compliant vs no-slip three-wheeled robot (monolithic): ``python -m bench.compliant_wmr3``.

Writes ``bench/out/compliant_wmr3.json`` and the side-by-side plots
``docs/img/compliant_plane.png``, ``docs/img/compliant_uneven.png``.

1. plane (``wmr3-stability-plane``: tau = -0.5, -0.75, -0.004 t N m, 10 s,
   mu_peak = 1): the compliant model (wmr_models.wmr3_compliant) at three
   stiffness levels, contact k_n = 2.5e4, 1e5, 4e5 N/m (c_n scaled with
   sqrt(k_n)) together with the slip regularisation v_eps = 0.4, 0.1,
   0.025 m/s (slip stiffness mu'(0) N / v_eps x 4 per level, but only below
   |v| = v_eps: at speed the slip stiffness is mu'(0) N / |v| with mu'(0) =
   2 mu_peak / slip_peak, which v_eps does not change), then two levels with
   the adhesion curve 4x steeper (slip_peak 0.025 instead of 0.1) at k_n =
   1e5 and 4e5 N/m; max path difference of the platform centroid and max
   relative xi difference from t = 0.2 s against the no-slip model; wall time
   as a real-time factor.
2. uneven (``wmr3-stability-uneven``: two hills, tau = -4, -4, 0): the no-slip
   model (stops when a load falls below -0.25 of the weight) and the compliant
   model run past that instant: first lift-off (some N_i = 0), tip-over
   (xi <= 0) and the time the platform rolls past 1.2 rad (fallen).

Every compliant run starts at rest in static equilibrium on its contact springs
(:func:`wmr_models.wmr3_compliant.compliant_equilibrium`), the no-slip runs from the
same pose; LSODA at rtol 1e-7.

All timings come from this one run on this machine (2 shared cores).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bench import report  # noqa: E402
from wmr_models.compliant_contact import ContactLaw  # noqa: E402
from wmr_models.surfaces import Plane  # noqa: E402
from wmr_models.terrain import builtin_terrain  # noqa: E402
from wmr_models.traction import PeakedCurve  # noqa: E402
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia, consistent_state, simulate_dynamics  # noqa: E402
from wmr_models.wmr3_compliant import (  # noqa: E402
    CompliantModel,
    compliant_equilibrium,
    simulate_compliant,
)

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "bench" / "out"
IMG = ROOT / "docs" / "img"
#: (k_n N/m, v_eps m/s, slip_peak)
LEVELS = [(2.5e4, 0.4, 0.1), (1e5, 0.1, 0.1), (4e5, 0.025, 0.1), (1e5, 0.1, 0.025),
          (4e5, 0.025, 0.025)]


def _model(k_n: float, v_eps: float, slip_peak: float = 0.1) -> CompliantModel:
    return CompliantModel(law=ContactLaw(k_n, 300.0 * math.sqrt(k_n / 1e5)),
                          curve=PeakedCurve(mu_peak=1.0, slip_peak=slip_peak),
                          v_eps=v_eps)  # fmt: skip


def plane(t_end: float, n_out: int) -> tuple[dict, tuple]:
    g = Plane()
    geom = WMR3Geometry()
    x0 = consistent_state(geom, g, 0.0, 0.0, math.pi / 2)

    def tq(t, X):
        return (-0.5, -0.75, -0.004 * t)

    t0 = time.perf_counter()
    ref = simulate_dynamics(geom, g, WMR3Inertia(), x0, tq, t_end, n_out=n_out)
    ref_wall = time.perf_counter() - t0
    rows, runs = [], []
    settled = ref.t >= 0.2
    for k_n, v_eps, slip_peak in LEVELS:
        model = _model(k_n, v_eps, slip_peak)
        X0 = compliant_equilibrium(model, g, 0.0, 0.0, math.pi / 2)  # at rest on its springs
        run = simulate_compliant(model, g, X0, tq, t_end, n_out=n_out)
        runs.append(run)
        n = min(len(run.t), len(ref.t))
        d = np.linalg.norm(run.X[:n, :2] - ref.X[:n, :2], axis=1)
        dxi = np.abs(run.xi[:n] - ref.xi[:n])[settled[:n]] / np.abs(ref.xi[:n][settled[:n]])
        rows.append({"k_n_N_per_m": k_n, "v_eps_mps": v_eps, "slip_peak": slip_peak,
                     "max_path_diff_m": float(d.max()),
                     "max_xi_rel_diff": float(dxi.max()), "final_path_diff_m": float(d[-1]),
                     "max_slip_speed_mps": float(np.max(np.hypot(run.v_slip_long,
                                                                 run.v_slip_lat))),
                     "real_time_factor": float(run.t[-1] / run.wall_s),
                     "energy_residual_J": float(np.max(np.abs(run.energy_residual()))),
                     "status": run.status})  # fmt: skip
    res = {"t_end_s": t_end, "noslip_real_time_factor": float(ref.t[-1] / ref_wall),
           "levels": rows}  # fmt: skip
    return res, (ref, runs)


def uneven(t_end: float, n_out: int) -> tuple[dict, tuple]:
    g = builtin_terrain("two-hills")
    geom = WMR3Geometry()
    x0 = consistent_state(geom, g, 1.0 / 3.0, 0.0, math.pi / 2)
    tq = (-4.0, -4.0, 0.0)
    ref = simulate_dynamics(geom, g, WMR3Inertia(), x0, tq, 2.5, n_out=126)
    model = _model(1e5, 0.1)
    # at rest on its springs; no rear-wheel tilt stop below 1.5 rad (a rear wheel tilts to
    # 1.38 rad before the lift-off, the library's default stop is 1 rad)
    X0 = compliant_equilibrium(model, g, 1.0 / 3.0, 0.0, math.pi / 2)
    run = simulate_compliant(model, g, X0, tq, t_end, n_out=n_out, max_wheel_tilt=1.5)
    res = {"noslip_invalid_from_s": ref.invalid_from(1.0), "noslip_tipover_s": ref.tipover_time,
           "noslip_status": ref.status, "compliant_liftoff_s": run.liftoff_time(),
           "compliant_tipover_s": run.tipover_time, "compliant_status": run.status,
           "compliant_t_end_s": float(run.t[-1]),
           "compliant_real_time_factor": float(run.t[-1] / run.wall_s),
           "compliant_max_slip_speed_mps": float(np.max(np.hypot(run.v_slip_long,
                                                                 run.v_slip_lat))),
           "energy_residual_J": float(np.max(np.abs(run.energy_residual())))}  # fmt: skip
    return res, (ref, [run])


def _vlines(ax, marks):
    for t, lab, c in marks:
        if t is not None:
            ax.axvline(t, color=c, ls=":", lw=1.2, label=lab)


def plot(path: Path, title: str, ref, runs, labels, marks) -> None:
    fig, axs = plt.subplots(2, 2, figsize=(11, 8))
    ax = axs[0, 0]
    ax.plot(ref.X[:, 0], ref.X[:, 1], "k-", lw=2, label="no-slip")
    for run, lab in zip(runs, labels, strict=True):
        ax.plot(run.X[:, 0], run.X[:, 1], "--", label=lab)
    ax.set_xlabel("x_c [m]")
    ax.set_ylabel("y_c [m]")
    ax.set_title("platform path")
    ax.axis("equal")
    ax.legend(fontsize=7)
    ax = axs[0, 1]
    ax.plot(ref.t, ref.xi, "k-", lw=2, label="no-slip")
    for run, lab in zip(runs, labels, strict=True):
        ax.plot(run.t, run.xi, "--", label=lab)
    ax.axhline(0.0, color="grey", lw=0.8)
    _vlines(ax, marks)
    ax.set_ylabel("xi [N]")
    ax.set_title("force-angle stability margin")
    ax.legend(fontsize=7)
    ax = axs[1, 0]
    run = runs[len(runs) // 2]
    for i, c in enumerate(("tab:red", "tab:blue", "tab:green")):
        ax.plot(ref.t, ref.normal_load[:, i], "-", color=c, lw=2, label=f"N{i + 1} no-slip")
        ax.plot(run.t, run.N[:, i], "--", color=c, label=f"N{i + 1} compliant")
    _vlines(ax, marks)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("normal load [N]")
    ax.set_title("normal loads")
    ax.legend(fontsize=7)
    ax = axs[1, 1]
    for i, c in enumerate(("tab:red", "tab:blue", "tab:green")):
        ax.semilogy(run.t, np.hypot(run.v_slip_long[:, i], run.v_slip_lat[:, i]) + 1e-12, "--",
                    color=c, label=f"wheel {i + 1} compliant")  # fmt: skip
        ax.semilogy(ref.t, np.linalg.norm(ref.slip[:, i], axis=1) + 1e-12, "-", color=c, lw=0.8,
                    label=f"wheel {i + 1} no-slip")  # fmt: skip
    _vlines(ax, marks)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("slip speed [m/s]")
    ax.set_title("slip speed at the contacts")
    ax.legend(fontsize=7)
    fig.suptitle(f"{title} (terrain and inputs: reconstruction, not the lecture's data)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="plane 2 s, uneven 2.5 s")
    ap.add_argument("--plane-only", action="store_true",
                    help="only the plane part (the uneven part kept from the last json)")
    a = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    IMG.mkdir(parents=True, exist_ok=True)
    old = OUT / "compliant_wmr3.json"
    if a.plane_only and old.exists():
        res = {"uneven": json.loads(old.read_text())["uneven"]}
    else:
        res = {}
        _uneven_part(res, a.quick)
    res["plane"], (ref, runs) = plane(2.0 if a.quick else 10.0, 101 if a.quick else 201)
    labels = [f"compliant k_n {k:.3g}, v_eps {v:g}, slip_peak {sp:g}" for k, v, sp in LEVELS]
    plot(IMG / "compliant_plane.png", "plane, tau = (-0.5, -0.75, -0.004 t)", ref, runs, labels,
         [])  # fmt: skip
    (OUT / "compliant_wmr3.json").write_text(json.dumps(res, indent=2))
    print(json.dumps(res, indent=2))
    report.write("compliant_wmr3", res)


def _uneven_part(res: dict, quick: bool) -> None:
    res["uneven"], (ref, runs) = uneven(2.5 if quick else 3.5, 141 if quick else 176)
    u = res["uneven"]
    marks = [(u["noslip_invalid_from_s"], "no-slip invalid", "k"),
             (u["noslip_tipover_s"], "no-slip xi <= 0", "grey"),
             (u["compliant_liftoff_s"], "compliant lift-off", "tab:orange"),
             (u["compliant_tipover_s"], "compliant xi <= 0", "tab:purple")]  # fmt: skip
    plot(IMG / "compliant_uneven.png", "two hills, tau = (-4, -4, 0)", ref, runs,
         ["compliant k_n 1e5, v_eps 0.1"], marks)  # fmt: skip
    (OUT / "compliant_wmr3.json").write_text(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
