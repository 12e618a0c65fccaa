"""The ``wmr3-stability-*`` cases with ``--set model=compliant``: the monolithic compliant robot.

:func:`wmr_models.wmr3_compliant.simulate_compliant` (unilateral spring-damper
contacts, combined-slip traction on the peaked adhesion curve with
``mu_peak = mu``, :class:`~wmr_models.wmr3_compliant.CompliantModel`'s other
defaults) with the no-slip case's inputs (torques), terrain and start pose
(x_c, y_c, heading), started at rest in static equilibrium on the contact
springs (:func:`~wmr_models.wmr3_compliant.compliant_equilibrium`: no drop).

Integrator: BDF at ``rtol`` (default 1e-5; atol :func:`case_atol`: 1e-2 rtol on
positions and angles, 1e-1 rtol on velocities) with the Jacobian's structure
(:func:`~wmr_models.wmr3_compliant.jacobian_sparsity`), the fastest of
BDF/LSODA/Radau on this stiff model (contact modes about 300 rad/s, slip time
constants about 0.1 ms); the tests' reference is LSODA at rtol 1e-9. Measured
difference of the case from the reference: plane case over 2 s, pose 6.8e-7 m,
normal loads 5.4e-3 N, xi 4.7e-3 N; obstacle over 2 s, 8.3e-6 m, 0.051 N,
0.11 N; two hills over 2.7 s (``--set t_end=2.7``, past the lift-off), 2.0e-5 m,
0.11 N, 0.058 N, and the first lift-off at 2.577255 s vs 2.577252 s
(tests/test_wmr3_compliant_case.py asserts 1e-6 m, 0.01 N, 0.01 N on the plane
over 0.5 s and the lift-off within 1 ms). With atol 1e-2 rtol on the velocities
too the differences are 2-6x smaller at 17-20 % more right-hand sides.

The run stops where a rear wheel's tilt |delta_i| passes ``max_wheel_tilt``
(default :data:`MAX_WHEEL_TILT` = 1.5 rad, the "tilt limit": towards lying flat
the torus contact degenerates to a circle, at pi/2) or where the platform tilts
past 1.2 rad (fallen). On the two hills a rear wheel reaches 1.377 rad at
2.6 s; a limit of 1 rad (the library's default) would stop the run at 2.529 s,
before the lift-off at 2.577 s.

Integration loop, compliant / no-slip case on the same inputs at the cases'
defaults, CPU time in one process, median of 3 (load about 2 on 2 shared cores):
plane 0.73, incline 2.05, obstacle 1.21, two hills 2.07, and 2.22 on the two
hills to 2.7 s (the no-slip run stops at 2.3 s at its lift-off event; 3.09 with
atol 1e-2 rtol on the velocities). The Jacobian's structure saves 7 of its 28
finite-difference evaluations (on the two hills to 2.7 s: about 3500 right-hand
sides instead of 4475 at the same atol). Tried and not taken: a looser contact
Newton tolerance (1e-11 m: more steps; 1e-9 m: the finite-difference Jacobian
turns noisy and the run 4x slower).

``timeseries.csv`` has the no-slip case's columns in the same order (t, the
platform pose, xi, critical_axis (1-based), N1..N3, traction_ratio1..3, valid,
holonomic_residual). For the compliant model ``traction_ratio_i`` is the
resultant |(F_t, F_lat)| / N_i (NaN while wheel i is off the ground), and two
columns are not defined: ``valid`` (the compliant model has no validity limit
of its own) and ``holonomic_residual`` (it has no holonomic constraints) are
NaN. The summary has the no-slip case's keys where they are defined
(``max_holonomic_residual_m`` and ``no_slip_invalid_from_s`` are null;
``max_slip_speed_mps`` is the largest contact slip speed, which a traction
needs) and adds ``model``, ``liftoff_time_s`` (the first lift-off after the
start, some N_i reaching 0, null when none) beside ``tipover_time_s`` (the first
xi <= 0), both located between the output samples on the solver's dense output
(:attr:`~wmr_models.wmr3_compliant.CompliantRun.liftoff_at`, ``tipover_at``),
``min_normal_load_N``, ``nfev``, ``rtol`` and ``max_wheel_tilt``. Plots:
``stability.png`` and ``normal_loads.png`` with the lift-off and tip-over times.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np

from wmr_apps.cases.plotting import plot_series
from wmr_models.stability import force_angle_measure_series
from wmr_models.surfaces import Surface
from wmr_models.traction import PeakedCurve
from wmr_models.wmr3_compliant import (
    CompliantModel,
    CompliantRun,
    compliant_equilibrium,
    simulate_compliant,
)

__all__ = ["MODELS", "compliant_case", "write_compliant_timeseries"]

#: the values of the stability cases' ``model`` parameter
MODELS = ("noslip", "compliant")
#: the case's rear-wheel tilt limit (rad, parameter ``max_wheel_tilt``; module doc)
MAX_WHEEL_TILT = 1.5
HEAD = ("t,x_c,y_c,z_c,gamma,beta,alpha,xi,critical_axis,N1,N2,N3,traction_ratio1,"
        "traction_ratio2,traction_ratio3,valid,holonomic_residual")


def traction_ratios(run: CompliantRun) -> np.ndarray:
    """|(F_t, F_lat)| / N per wheel (T, 3); NaN where N = 0 (off the ground)."""
    F = np.hypot(run.F_t, run.F_lat)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(run.N > 0.0, F / np.where(run.N > 0.0, run.N, 1.0), np.nan)


def write_compliant_timeseries(path: Path, run: CompliantRun) -> None:
    """The no-slip case's ``timeseries.csv`` columns for a compliant run (module doc)."""
    n = len(run.t)
    nan = np.full(n, np.nan)
    cols = [run.t, *run.X[:, 0:6].T, run.xi, run.critical_axis + 1.0, *run.N.T,
            *traction_ratios(run).T, nan, nan]
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=HEAD, comments="",
               fmt="%.17g")  # fmt: skip


def _summary(run: CompliantRun, rtol: float, nfev: int, max_wheel_tilt: float) -> dict[str, Any]:
    E = run.energy.sum(axis=1)
    k = int(np.argmin(run.xi))
    slip = np.hypot(run.v_slip_long, run.v_slip_lat)
    tr = traction_ratios(run)
    return {
        "model": "compliant",
        "max_holonomic_residual_m": None,
        "max_slip_speed_mps": float(slip.max()),
        "t_end_s": float(run.t[-1]),
        "wall_s": run.wall_s,
        "real_time_factor": float(run.t[-1] / run.wall_s),
        "energy_change_J": float(E[-1] - E[0]),
        "min_normal_load_N": float(run.N.min()),
        "max_traction_ratio": float(np.nanmax(tr)) if np.isfinite(tr).any() else None,
        "min_xi": float(run.xi[k]),
        "critical_axis": int(run.critical_axis[k]) + 1,
        "tipover_time_s": run.tipover_at,
        "liftoff_time_s": run.liftoff_at,
        "no_slip_invalid_from_s": None,
        "delta_range_rad": [float(run.X[:, 9:11].min()), float(run.X[:, 9:11].max())],
        "phi3_range_rad": [float(run.X[:, 11].min()), float(run.X[:, 11].max())],
        "critical_axis_start": int(run.critical_axis[0]) + 1,
        "critical_axis_end": int(run.critical_axis[-1]) + 1,
        "xi_start_N": float(run.xi[0]),
        "xi_end_N": float(run.xi[-1]),
        "rtol": rtol,
        "max_wheel_tilt": max_wheel_tilt,
        "nfev": nfev,
        "solver_status": run.status,
    }


def _plots(out: Path, run: CompliantRun, name: str, theta: np.ndarray) -> None:
    vl = [(v, lab) for v, lab in ((run.liftoff_at, "first lift-off (N = 0)"),
                                  (run.tipover_at, "xi <= 0")) if v is not None]
    fr = np.linalg.norm(run.f_r, axis=1)
    names = ("axis 1 (1-2, rear)", "axis 2 (2-3, left)", "axis 3 (3-1, right)")
    plot_series(out / "stability.png", run.t,
                [(theta[:, i] * fr, f"theta_{i} |f_r| {names[i]}") for i in range(3)]
                + [(run.xi, "xi = min")], "stability margin [N]",
                f"{name} (compliant): force-angle measure", vlines=vl)  # fmt: skip
    plot_series(out / "normal_loads.png", run.t,
                [(run.N[:, i], f"wheel {i + 1}") for i in range(3)], "normal load [N]",
                f"{name} (compliant): normal loads", vlines=vl)  # fmt: skip


def case_atol(rtol: float) -> np.ndarray:
    """The case's absolute tolerances (28,): 1e-2 rtol on the positions and angles (m, rad)
    and the four energy quadratures (J), 1e-1 rtol on the velocities (m/s, rad/s; module
    doc)."""
    return np.concatenate((np.full(12, 1e-2 * rtol), np.full(12, 1e-1 * rtol),
                           np.full(4, 1e-2 * rtol)))  # fmt: skip


def compliant_case(out: Path, params: Mapping[str, Any], ground: Surface, pose, torques,
                   name: str):
    """Run the compliant model for a stability case: (summary, run view for the incline's
    weight-only split: t, X, contacts, com, f_r, xi, theta)."""
    model = CompliantModel(curve=PeakedCurve(mu_peak=float(params["mu"])))
    t0 = time.perf_counter()
    X0 = compliant_equilibrium(model, ground, *pose)
    t_start = time.perf_counter() - t0
    rtol = float(params.get("rtol", 1e-5))
    tilt = float(params.get("max_wheel_tilt", MAX_WHEEL_TILT))
    run = simulate_compliant(model, ground, X0, torques, float(params["t_end"]),
                             n_out=int(params["n_out"]), method="BDF", rtol=rtol,
                             atol=case_atol(rtol), max_wheel_tilt=tilt)  # fmt: skip
    write_compliant_timeseries(out / "timeseries.csv", run)
    fa = force_angle_measure_series(run.contacts, run.com, run.f_r, run.n_r)
    _plots(out, run, name, np.asarray(fa.theta))
    s = _summary(run, rtol, run.nfev, tilt)
    s["equilibrium_wall_s"] = t_start
    view = SimpleNamespace(t=run.t, X=run.X, contacts=run.contacts, com=run.com, f_r=run.f_r,
                           xi=run.xi, theta=np.asarray(fa.theta))
    return s, view
