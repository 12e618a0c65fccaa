"""Runnable cases for the single torus wheel on uneven terrain (lecture 2, figures 17-26).

``torus-single-kinematics``: the wheel driven by given angular velocity
components (in the wheel contact frame {2}) on a bicubic surface, like the
lecture's figures 17, 21 and 22. ``torus-single-dynamics``: the wheel rolling
under gravity without slip on a B-spline terrain fitted to seeded synthetic
elevation data, like figures 23-26.

Both are *reconstructions*: the lecture does not give its surfaces' data or
initial conditions, so the surfaces (corner data of the bicubic patch, seed of
the synthetic terrain) and initial states are ours; the wheel is the
lecture's (r1 = 0.05 m, r2 = 0.25 m, m_w = 1 kg). The plots say so.

Summary metrics: ``max_slip_speed_mps`` is the largest speed of the wheel's
material contact point, from the chain pose differentiated numerically
(independent of the contact equations); ``energy_drift_rel`` is
max|E - E(0)| / max(KE).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from wmr_apps.cases.plotting import pyplot
from wmr_apps.cases.registry import register
from wmr_models.surfaces import BicubicPatch, Surface
from wmr_models.terrain import BSplineTerrain, synthetic_elevation
from wmr_models.torus_wheel import (
    TorusWheel,
    WheelTrajectory,
    initial_rolling_state,
    simulate_dynamics,
    simulate_kinematics,
)

_RECON = "reconstruction, not the lecture's data"


def lecture_bicubic_patch(size: float = 6.0) -> BicubicPatch:
    """Our bicubic uneven surface (reconstruction of the lecture's figure 17), size x size m."""
    return BicubicPatch.height_patch(
        size,
        size,
        heights=[[0.0, 0.35], [0.25, -0.15]],
        slopes_x=[[0.15, -0.1], [0.0, 0.1]],
        slopes_y=[[0.1, 0.0], [-0.15, 0.05]],
    )


def _surface_grid(ground: Surface, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, ...]:
    P = np.array([[ground.point(a, b) for b in v] for a in u])
    return P[..., 0], P[..., 1], P[..., 2]


def _plot_surface(path: Path, ground: Surface, u, v, title: str, tr: WheelTrajectory | None):
    plt = pyplot()
    X, Y, Z = _surface_grid(ground, u, v)
    fig = plt.figure(figsize=(7, 5.5))
    ax = fig.add_subplot(projection="3d")
    ax.plot_surface(X, Y, Z, cmap="terrain", alpha=0.6 if tr is not None else 0.9, linewidth=0)
    if tr is not None:
        ax.plot(*tr.contact.T, "r-", lw=1.5, label="ground contact")
        ax.plot(*tr.centre.T, "b-", lw=1.5, label="wheel centre")
        ax.legend()
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _plot_traces(path: Path, tr: WheelTrajectory, title: str) -> None:
    plt = pyplot()
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.5))
    axs[0].plot(tr.centre[:, 0], tr.centre[:, 1], "b-", label="wheel centre")
    axs[0].plot(tr.contact[:, 0], tr.contact[:, 1], "r--", label="ground contact")
    axs[0].plot(*tr.centre[0, :2], "ko", ms=4)
    axs[0].set_xlabel("x [m]")
    axs[0].set_ylabel("y [m]")
    axs[0].set_aspect("equal", adjustable="datalim")
    axs[0].legend()
    axs[0].set_title("plan view")
    axs[1].plot(tr.t, tr.centre[:, 2], "b-", label="wheel centre z")
    axs[1].plot(tr.t, tr.contact[:, 2], "r--", label="ground contact z")
    axs[1].set_xlabel("t [s]")
    axs[1].set_ylabel("z [m]")
    axs[1].legend()
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _plot_coords(path: Path, tr: WheelTrajectory, title: str) -> None:
    plt = pyplot()
    fig, axs = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    for ax, k, lab in zip(axs, (0, 1, 4), ("u_w [rad]", "v_w [rad]", "psi [rad]"), strict=True):
        ax.plot(tr.t, tr.q[:, k])
        ax.set_ylabel(lab)
        ax.grid(True, alpha=0.3)
    axs[-1].set_xlabel("t [s]")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _plot_slip(path: Path, tr: WheelTrajectory, title: str) -> None:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4))
    for k, lab in enumerate(("x", "y", "z")):
        ax.plot(tr.t, tr.slip[:, k], label=f"slip {lab}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("slip velocity in {0} [m/s]")
    ax.legend()
    ax.grid(True, alpha=0.3)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _write_csv(path: Path, tr: WheelTrajectory) -> None:
    cols = [tr.t[:, None], tr.q, tr.omega, tr.centre, tr.contact, tr.slip,
            tr.kinetic[:, None], tr.potential[:, None]]
    head = ("t,u_w,v_w,u_g,v_g,psi,omega_x,omega_y,omega_z,centre_x,centre_y,centre_z,"
            "contact_x,contact_y,contact_z,slip_x,slip_y,slip_z,kinetic,potential")
    np.savetxt(path, np.hstack(cols), delimiter=",", header=head, comments="", fmt="%.12g")


def _common_metrics(tr: WheelTrajectory, t_end: float) -> dict[str, Any]:
    return {
        "max_slip_speed_mps": tr.max_slip_speed,
        "t_final_s": float(tr.t[-1]),
        "completed": bool(abs(tr.t[-1] - t_end) < 1e-9 * max(1.0, t_end)),
        "stop_reason": tr.status,
        "path_length_contact_m": float(np.sum(np.linalg.norm(np.diff(tr.contact, axis=0), axis=1))),
        "path_length_centre_m": float(np.sum(np.linalg.norm(np.diff(tr.centre, axis=0), axis=1))),
        "u_w_range_rad": [float(tr.q[:, 0].min()), float(tr.q[:, 0].max())],
    }


@register(
    "torus-single-kinematics",
    "Torus wheel driven by given omega components on a bicubic surface (lecture figs 17, 21, 22)",
    defaults={
        "r1": 0.05,
        "r2": 0.25,
        "omega_x": 4.0,
        "omega_y": 0.0,
        "omega_z": 0.3,
        "t_end": 3.0,
        "n_out": 301,
        "patch_size": 6.0,
        "start_u": 0.15,
        "start_v": 0.2,
        "heading": 0.7,
    },
)
def run_kinematics(out_dir: Path, params: Mapping[str, Any]) -> dict[str, Any]:
    """omega = (omega_x, omega_y, omega_z) rad/s in {2}, constant; pure rolling."""
    wheel = TorusWheel(params["r1"], params["r2"], 1.0)
    size = float(params["patch_size"])
    ground = lecture_bicubic_patch(size)
    x0 = initial_rolling_state(
        wheel, ground, params["start_u"], params["start_v"], params["heading"]
    )
    w = (float(params["omega_x"]), float(params["omega_y"]), float(params["omega_z"]))
    margin = 1.2 * (wheel.r1 + wheel.r2) / size
    tr = simulate_kinematics(
        wheel, ground, x0[:5], lambda t, q: w, float(params["t_end"]), int(params["n_out"]),
        ground_domain=(0.0, 1.0, 0.0, 1.0), edge_margin=margin,
    )
    uu = np.linspace(0, 1, 31)
    _plot_surface(out_dir / "fig17_bicubic_surface.png", ground, uu, uu,
                  f"Bicubic uneven surface ({_RECON})", None)
    _plot_surface(out_dir / "fig22_traces_3d.png", ground, uu, uu,
                  f"Wheel centre and ground contact traces ({_RECON})", tr)
    _plot_traces(out_dir / "fig22_traces.png", tr,
                 f"Single torus wheel, kinematics: centre vs ground contact ({_RECON})")
    _plot_coords(out_dir / "fig21_uw_vw_psi.png", tr,
                 f"Variation of u_w, v_w and psi with t ({_RECON})")
    _plot_slip(out_dir / "slip_velocity.png", tr, "Slip velocity (independent chain check)")
    _write_csv(out_dir / "trajectory.csv", tr)
    return _common_metrics(tr, float(params["t_end"]))


@register(
    "torus-single-dynamics",
    "Torus wheel rolling under gravity without slip on a B-spline terrain (lecture figs 23-26)",
    defaults={
        "r1": 0.05,
        "r2": 0.25,
        "mass": 1.0,
        "seed": 3,
        "amplitude": 0.15,
        "slope_x": -0.1,
        "slope_y": 0.0,
        "degree": 5,
        "x0": 1.0,
        "y0": 5.0,
        "heading": 0.0,
        "speed0": 1.5,
        "tilt0": 0.05,
        "t_end": 4.0,
        "n_out": 401,
        "rtol": 1e-10,
        "max_tilt": 1.3,
    },
)
def run_dynamics(out_dir: Path, params: Mapping[str, Any]) -> dict[str, Any]:
    """Synthetic 10 m x 10 m terrain (seeded), descending along +x; tau = 0."""
    plt = pyplot()
    wheel = TorusWheel(params["r1"], params["r2"], params["mass"])
    data = synthetic_elevation(
        int(params["seed"]),
        amplitude=float(params["amplitude"]),
        slope=(float(params["slope_x"]), float(params["slope_y"])),
    )
    terr = BSplineTerrain.fit(data, degree=int(params["degree"]))
    x0 = initial_rolling_state(
        wheel, terr, params["x0"], params["y0"], params["heading"], params["speed0"],
        params["tilt0"],
    )
    t_end = float(params["t_end"])
    rtol = float(params["rtol"])
    tr = simulate_dynamics(
        wheel, terr, x0, t_end, int(params["n_out"]), rtol=rtol, atol=rtol * 1e-2,
        edge_margin=1.2 * (wheel.r1 + wheel.r2), max_tilt=float(params["max_tilt"]),
    )
    x0b, x1b, y0b, y1b = terr.bounds
    _plot_surface(out_dir / "fig23_bspline_surface.png", terr,
                  np.linspace(x0b, x1b, 41), np.linspace(y0b, y1b, 41),
                  f"B-spline surface, degree {terr.degree} ({_RECON})", None)
    _plot_surface(out_dir / "fig24_traces_3d.png", terr,
                  np.linspace(x0b, x1b, 41), np.linspace(y0b, y1b, 41),
                  f"Trace of wheel centre and ground contact ({_RECON})", tr)
    _plot_traces(out_dir / "fig24_traces.png", tr,
                 f"Single torus wheel, dynamics: centre vs ground contact ({_RECON})")
    _plot_coords(out_dir / "fig25_uw_vw_psi.png", tr,
                 f"Variation of u_w, v_w and psi with t ({_RECON})")
    _plot_slip(out_dir / "fig26_slip_velocity.png", tr,
               f"Components of slip velocity at the contact point ({_RECON})")
    fig, ax = plt.subplots(figsize=(7, 4))
    E = tr.kinetic + tr.potential
    ax.plot(tr.t, tr.kinetic, label="kinetic")
    ax.plot(tr.t, tr.potential - tr.potential[0], label="potential - PE(0)")
    ax.plot(tr.t, E - E[0], "k--", label="E - E(0)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("energy [J]")
    ax.legend()
    ax.set_title(f"Energy (drift {tr.energy_drift_rel():.2g} of max KE)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out_dir / "energy.png", dpi=120)
    plt.close(fig)
    _write_csv(out_dir / "trajectory.csv", tr)
    m = _common_metrics(tr, t_end)
    m.update(
        energy_drift_rel=tr.energy_drift_rel(),
        height_drop_m=float(tr.centre[0, 2] - tr.centre[-1, 2]),
        final_speed_mps=float(np.linalg.norm(np.cross(tr.omega[-1],
                                                      tr.centre[-1] - tr.contact[-1]))),
        initial_energy_J=float(tr.kinetic[0] + tr.potential[0]),
    )
    if not math.isfinite(m["energy_drift_rel"]):
        raise ValueError("energy drift is not finite")
    return m
