"""Runnable cases for the three-wheeled torus robot on uneven terrain (lecture 3, figs 30-54).

All are *reconstructions*: the lecture gives the robot (r1 = 0.05 m,
r2 = 0.25 m, rear axle 1 m, front wheel 1 m ahead, 10 kg platform, 1 kg
wheels, tilt spring 16.24 N m/rad and damper 0.57 N m s/rad), the inputs and
torques, but not its terrain data, so the terrains (seeded synthetic B-spline
terrain of degree 5 "like the lecture's", a plane, an incline, a bump and two
hills) and the start poses are ours; the plots say so.

* ``wmr3-direct-kinematics``: theta_1' = -1, theta_2' = -0.9, phi_3' = 0.005 t rad/s.
* ``wmr3-inverse-kinematics``: x_c' = 0.03, y_c' = 0.15 m/s, gamma' = -0.005 t rad/s;
  the actuator rates found are fed back through the direct kinematics
  (``max_roundtrip_rate_error``: recovered minus requested planar twist, and
  ``max_roundtrip_state_error_m``: direct minus inverse trajectory). The first
  is the inverse law's own tracking error (``max_tracking_error``, about 4e-7
  with the feed-forward law and k_stab = 5, see
  :func:`~wmr_models.wmr3.inverse_state_rate`) plus the integrator's 1e-9.
* ``wmr3-dynamics``: the robot released from rest on the uneven terrain with
  torques (-1, -1, 0) N m; energy balance and real-time factor.
* Terrains come from :func:`wmr_models.terrain.load_terrain` (the same function
  the FMUs use): the stability cases take ``--set terrain=NAME_OR_FILE``
  (a built-in name or an elevation file, e.g. a hand-written grid CSV); empty
  (default) means the case's own built-in terrain with its shape parameters.
* ``wmr3-stability-plane`` (-0.5, -0.75, -0.004 t N m on a plane),
  ``-incline`` (-2.4, -4, -0.08 t on a plane rising along +y, the initial
  heading ``heading_deg`` = 90; 0.1 rad; the robot turns right across the slope;
  ``weight_only_xi_*``/``_critical_axis_*``: the force-angle measure of the
  weight alone on the same poses, ``speed_end_mps``, plot ``stability_split.png``:
  the weight alone gives the lecture's rising margin, the full measure falls with
  the robot's growing speed in the turn),
  ``-obstacle`` (-4, -4, 0 over a bump under the right wheels),
  ``-uneven`` (-4, -4, 0 towards two hills under the right wheels: the robot,
  accelerating under constant torque, tips over about the left side 2-3 while
  its right rear wheel runs over the first hill (the second dip of xi, after
  the front wheel's), before it reaches the second hill).

* The four stability cases take ``--set model=compliant`` (default ``noslip``):
  the monolithic compliant robot (slip, lift-off) with the same inputs, terrain
  and start, at ``rtol`` (default 1e-5), stopping where a rear wheel's tilt passes
  ``max_wheel_tilt`` (default 1.5 rad; the no-slip model keeps its own 1.2 rad);
  columns, summary keys and what is not defined for it:
  :mod:`wmr_apps.cases.wmr3_compliant_case`.

All dynamics cases use :class:`~wmr_models.wmr3.WMR3Inertia`'s defaults,
including our steering link, actuator rotor inertias and steering damper
(without them the incline's steering torque spins the front wheel to the
90 degree singularity within 2 s). Summaries also give ``phi3_range_rad``,
``critical_axis_start``/``_end`` and ``xi_start_N``/``xi_end_N``.

Every summary has ``max_holonomic_residual_m`` (centre positions and
|C_i - C_j| from the contact coordinates) and ``max_slip_speed_mps`` (chain
pose differentiated numerically). Stability cases add ``min_xi`` (N),
``critical_axis`` (1-based like the StabilityMonitor FMU and the omni cases:
axis at the minimum, 1 rear axle 1-2, 2 left side 2-3, 3 right side 3-1),
``tipover_time_s`` (first xi <= 0, null when none)
and ``no_slip_invalid_from_s`` (first negative normal load, traction ratio
above ``mu`` or slip above 1e-3 m/s; null when none).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from wmr_apps.cases.motion import (
    HEIGHT_KEY,
    MOTION_KEY,
    surface_height,
    wmr3_kinematics_motion,
    wmr3_motion,
)
from wmr_apps.cases.plotting import RECON as _RECON
from wmr_apps.cases.plotting import plot_series, pyplot
from wmr_apps.cases.registry import register
from wmr_apps.cases.wmr3_compliant_case import MAX_WHEEL_TILT, compliant_case
from wmr_models.stability import force_angle_measure_series
from wmr_models.surfaces import GraphSurface, Surface
from wmr_models.terrain import (  # noqa: F401  (hills_terrain: re-exported, moved there)
    hills_terrain,
    lecture_like_terrain,
    load_terrain,
)
from wmr_models.wmr3 import (
    ACTUATED,
    PLANAR,
    DynamicsRun,
    KinematicsRun,
    WMR3Geometry,
    WMR3Inertia,
    consistent_inverse_state,
    consistent_state,
    inverse_state_rate,
    simulate_direct_kinematics,
    simulate_dynamics,
    simulate_inverse_kinematics,
)

#: the stability cases' model choice (wmr_apps.cases.wmr3_compliant_case), its rtol and
#: its rear-wheel tilt limit (rad; compliant model only)
MODEL_DEFAULTS = {"model": "noslip", "rtol": 1e-5, "max_wheel_tilt": MAX_WHEEL_TILT}


# ----------------------------------------------------------------------------- plots


def _terrain_grid(ground: Surface, xs: np.ndarray, ys: np.ndarray):
    Z = np.array([[ground.point(a, b)[2] for b in ys] for a in xs])
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    return X, Y, Z


def _plot_loci(path: Path, ground: Surface, contacts, centres, platform, title: str) -> None:
    plt = pyplot()
    allp = np.concatenate((contacts.reshape(-1, 3), centres.reshape(-1, 3)))
    lo, hi = allp.min(axis=0) - 0.6, allp.max(axis=0) + 0.6
    if isinstance(ground, GraphSurface):
        b = ground.bounds
        lo[0], hi[0] = max(lo[0], b[0]), min(hi[0], b[1])
        lo[1], hi[1] = max(lo[1], b[2]), min(hi[1], b[3])
    X, Y, Z = _terrain_grid(ground, np.linspace(lo[0], hi[0], 30), np.linspace(lo[1], hi[1], 30))
    fig = plt.figure(figsize=(7.5, 6))
    ax = fig.add_subplot(projection="3d")
    ax.plot_surface(X, Y, Z, cmap="terrain", alpha=0.45, linewidth=0)
    cols = ("tab:red", "tab:blue", "tab:green")
    for i in range(3):
        ax.plot(*contacts[:, i].T, "-", color=cols[i], lw=1.2, label=f"contact {i + 1}")
        ax.plot(*centres[:, i].T, "--", color=cols[i], lw=1.2, label=f"wheel centre {i + 1}")
    ax.plot(*platform.T, "k-", lw=2, label="platform centre")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(f"{title}\n({_RECON})", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _common_plots(
    out: Path, ground: Surface, t, x, contacts, centres, hol, dist, slip, name: str
) -> None:
    _plot_loci(out / "loci.png", ground, contacts, centres, x[:, 0:3], f"{name}: loci")
    plot_series(
        out / "tilts.png",
        t,
        [(x[:, 9], "delta_1"), (x[:, 10], "delta_2")],
        "lateral tilt [rad]",
        f"{name}: delta_1, delta_2",
    )
    pos = np.max(np.abs(hol.reshape(-1, 3, 6)[:, :, :3]), axis=2)
    ys = [(pos[:, i] + 1e-18, f"|C_{i + 1}(q) - C_{i + 1}(chain)|_inf") for i in range(3)]
    ys += [(dist[:, k] + 1e-18, lab) for k, lab in enumerate(("l_12", "l_23", "l_31"))]
    plot_series(
        out / "constraints.png", t, ys, "residual [m]", f"{name}: holonomic constraints", logy=True
    )
    sp = np.linalg.norm(slip, axis=2)
    plot_series(
        out / "slip.png",
        t,
        [(sp[:, i] + 1e-18, f"wheel {i + 1}") for i in range(3)],
        "slip speed [m/s]",
        f"{name}: slip at the contacts",
        logy=True,
    )


def _kin_summary(run: KinematicsRun) -> dict[str, Any]:
    return {
        "max_holonomic_residual_m": run.max_holonomic_residual,
        "max_orientation_residual_rad": run.max_orientation_residual,
        "max_slip_speed_mps": run.max_slip_speed,
        "t_end_s": float(run.t[-1]),
        "delta_range_rad": [float(run.x[:, 9:11].min()), float(run.x[:, 9:11].max())],
        "solver_status": run.status,
    }


# ----------------------------------------------------------------------------- kinematics


@register(
    "wmr3-direct-kinematics",
    "3-wheeled torus robot, direct kinematics on a B-spline terrain (lecture figs 30-33)",
    defaults={"t_end": 12.0, "n_out": 241, "seed": 3, "project": False},
)
def run_direct(out_dir: Path, params: Mapping[str, Any]) -> dict[str, Any]:
    geom = WMR3Geometry()
    ter = lecture_like_terrain(int(params["seed"]))
    x0 = consistent_state(geom, ter, 3.6, 0.73, math.pi / 2)
    run = simulate_direct_kinematics(
        geom,
        ter,
        x0,
        lambda t: (-1.0, -0.9, 0.005 * t),
        float(params["t_end"]),
        n_out=int(params["n_out"]),
        project=bool(params["project"]),
    )
    _common_plots(
        out_dir,
        ter,
        run.t,
        run.x,
        run.contacts,
        run.centres,
        run.holonomic,
        run.distance,
        run.slip,
        "direct kinematics",
    )
    s = _kin_summary(run)
    s["final_platform_pose"] = run.x[-1, 0:6].tolist()
    s[MOTION_KEY] = wmr3_kinematics_motion(run, "direct kinematics")
    s[HEIGHT_KEY] = surface_height(ter)
    return s


@register(
    "wmr3-inverse-kinematics",
    "3-wheeled torus robot, inverse kinematics and round trip (lecture figs 35-38)",
    defaults={"t_end": 8.0, "n_out": 161, "seed": 3, "k_stab": 5.0},
)
def run_inverse(out_dir: Path, params: Mapping[str, Any]) -> dict[str, Any]:
    geom = WMR3Geometry()
    ter = lecture_like_terrain(int(params["seed"]))

    def w(t: float) -> tuple[float, float, float]:
        return (0.03, 0.15, -0.005 * t)

    gamma0 = math.atan2(0.15, 0.03)  # heading along the initial velocity
    k_stab = float(params["k_stab"])
    # start with zero twist error (E = 0), not only a producible twist (e0 = 0)
    x0 = consistent_inverse_state(geom, ter, 3.0, 0.75, gamma0, w, k_stab=k_stab)
    t_end, n_out = float(params["t_end"]), int(params["n_out"])
    inv = simulate_inverse_kinematics(geom, ter, x0, w, t_end, n_out=n_out, k_stab=k_stab)
    req = np.array([w(t) for t in inv.t])
    track = inv.xdot[:, list(PLANAR)] - req
    direct = simulate_direct_kinematics(geom, ter, x0, inv.actuator_rates, t_end, n_out=n_out)
    n = min(len(direct.t), len(inv.t))
    rt_rate = np.max(np.abs(direct.xdot[:n, list(PLANAR)] - req[:n]))
    rt_state = np.max(np.abs(direct.x[:n, :3] - inv.x[:n, :3]))
    # Actuator rates recovered from the direct run's states by the inverse map.
    rec = np.array(
        [
            inverse_state_rate(geom, ter, direct.t[k], direct.x[k], w, k_stab).xdot[list(ACTUATED)]
            for k in range(n)
        ]
    )
    rt_act = np.max(np.abs(rec - inv.xdot[:n, list(ACTUATED)]))
    _common_plots(
        out_dir,
        ter,
        inv.t,
        inv.x,
        inv.contacts,
        inv.centres,
        inv.holonomic,
        inv.distance,
        inv.slip,
        "inverse kinematics",
    )
    plot_series(
        out_dir / "actuator_rates.png",
        inv.t,
        [(inv.xdot[:, 6], "theta_1'"), (inv.xdot[:, 7], "theta_2'"), (inv.xdot[:, 11], "phi_3'")],
        "rate [rad/s]",
        "inverse kinematics: actuator rates",
    )
    plot_series(
        out_dir / "roundtrip.png",
        direct.t[:n],
        [
            (direct.xdot[:n, p] - req[:n, k], lab)
            for k, (p, lab) in enumerate(zip(PLANAR, ("x_c'", "y_c'", "gamma'"), strict=True))
        ],
        "recovered - requested",
        "round trip through the direct kinematics",
    )
    s = _kin_summary(inv)
    s.update(
        max_roundtrip_rate_error=float(rt_rate),
        max_roundtrip_state_error_m=float(rt_state),
        max_roundtrip_actuator_rate_error=float(rt_act),
        max_tracking_error=float(np.max(np.abs(track))),
        direct_max_slip_speed_mps=direct.max_slip_speed,
        direct_max_holonomic_residual_m=direct.max_holonomic_residual,
    )
    s[MOTION_KEY] = wmr3_kinematics_motion(inv, "inverse kinematics")
    s[HEIGHT_KEY] = surface_height(ter)
    return s


# ----------------------------------------------------------------------------- dynamics


def _dyn_summary(run: DynamicsRun, mu: float) -> dict[str, Any]:
    E = run.energy.sum(axis=1)
    k = int(np.argmin(run.xi))
    return {
        "max_holonomic_residual_m": run.max_holonomic_residual,
        "max_slip_speed_mps": run.max_slip_speed,
        "t_end_s": float(run.t[-1]),
        "wall_s": run.wall_s,
        "real_time_factor": float(run.t[-1] / run.wall_s),
        "energy_change_J": float(E[-1] - E[0]),
        "min_normal_load_N": float(run.normal_load.min()),
        "max_traction_ratio": float(run.traction_ratio.max()),
        "min_xi": float(run.xi[k]),
        "critical_axis": int(run.critical_axis[k]) + 1,
        "tipover_time_s": run.tipover_time,
        "no_slip_invalid_from_s": run.invalid_from(mu),
        "delta_range_rad": [float(run.X[:, 9:11].min()), float(run.X[:, 9:11].max())],
        "phi3_range_rad": [float(run.X[:, 11].min()), float(run.X[:, 11].max())],
        "critical_axis_start": int(run.critical_axis[0]) + 1,
        "critical_axis_end": int(run.critical_axis[-1]) + 1,
        "xi_start_N": float(run.xi[0]),
        "xi_end_N": float(run.xi[-1]),
        "solver_status": run.status,
    }


def _dyn_plots(out: Path, ground: Surface, run: DynamicsRun, name: str, mu: float) -> None:
    _common_plots(
        out,
        ground,
        run.t,
        run.X,
        run.contacts,
        run.centres,
        run.holonomic,
        run.distance,
        run.slip,
        name,
    )
    fr = np.linalg.norm(run.f_r, axis=1)
    vl = []
    if run.tipover_time is not None:
        vl.append((run.tipover_time, "xi <= 0"))
    inv = run.invalid_from(mu)
    if inv is not None:
        vl.append((inv, "no-slip model invalid"))
    names = ("axis 1 (1-2, rear)", "axis 2 (2-3, left)", "axis 3 (3-1, right)")
    plot_series(
        out / "stability.png",
        run.t,
        [(run.theta[:, i] * fr, f"theta_{i} |f_r| {names[i]}") for i in range(3)]
        + [(run.xi, "xi = min")],
        "stability margin [N]",
        f"{name}: force-angle measure per axis",
        vlines=vl,
    )
    plot_series(
        out / "normal_loads.png",
        run.t,
        [(run.normal_load[:, i], f"wheel {i + 1}") for i in range(3)],
        "normal load [N]",
        f"{name}: normal loads",
        vlines=vl,
    )


def case_terrain(params: Mapping[str, Any], name: str, shape: Mapping[str, float]) -> Surface:
    """The case's terrain: ``params["terrain"]`` (a built-in name or an elevation file,
    :func:`wmr_models.terrain.load_terrain`) when set, else the built-in ``name``
    with the case's shape parameters ``shape`` (``terrain_*``)."""
    spec = str(params.get("terrain", "") or name)
    return load_terrain(spec, shape)


def _dyn_run(out: Path, params: Mapping[str, Any], ground: Surface, pose, torques, name: str):
    if params.get("model", "noslip") == "compliant":
        return compliant_case(out, params, ground, pose, torques, name)
    geom = WMR3Geometry()
    inertia = WMR3Inertia()
    x0 = consistent_state(geom, ground, *pose)
    mu = float(params["mu"])
    run = simulate_dynamics(
        geom, ground, inertia, x0, torques, float(params["t_end"]), n_out=int(params["n_out"])
    )
    _dyn_plots(out, ground, run, name, mu)
    write_timeseries(out / "timeseries.csv", run, mu)
    summary = {"model": "noslip", **_dyn_summary(run, mu), MOTION_KEY: wmr3_motion(run, name),
               HEIGHT_KEY: surface_height(ground)}
    return summary, run


def _dyn_case(out: Path, params: Mapping[str, Any], ground: Surface, pose, torques, name: str):
    return _dyn_run(out, params, ground, pose, torques, name)[0]


def write_timeseries(path: Path, run: DynamicsRun, mu: float = 1.0) -> None:
    """CSV of a dynamics run at its output times: t, platform pose, xi, critical axis
    (1-based), normal loads, traction ratios, no-slip validity (1/0, latched as in the
    WMR3NoSlip FMU), holonomic residual (m); the co-simulation tests compare with it."""
    n = len(run.t)
    inv = run.invalid_from(mu)
    valid = np.ones(n) if inv is None else (run.t < inv).astype(float)
    pos = np.max(np.abs(run.holonomic.reshape(n, 3, 6)[:, :, :3]), axis=(1, 2))
    hol = np.maximum(pos, np.max(np.abs(run.distance), axis=1))
    cols = [run.t, *run.X[:, 0:6].T, run.xi, run.critical_axis + 1.0, *run.normal_load.T,
            *run.traction_ratio.T, valid, hol]
    head = ("t,x_c,y_c,z_c,gamma,beta,alpha,xi,critical_axis,N1,N2,N3,traction_ratio1,"
            "traction_ratio2,traction_ratio3,valid,holonomic_residual")
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=head, comments="", fmt="%.17g")


@register(
    "wmr3-dynamics",
    "3-wheeled torus robot dynamics on a B-spline terrain (lecture figs 41-44)",
    defaults={"t_end": 4.0, "n_out": 81, "seed": 3, "mu": 1.0, "tau1": -1.0, "tau2": -1.0},
)
def run_dynamics(out_dir: Path, params: Mapping[str, Any]) -> dict[str, Any]:
    ter = lecture_like_terrain(int(params["seed"]))
    tq = (float(params["tau1"]), float(params["tau2"]), 0.0)
    return _dyn_case(out_dir, params, ter, (3.6, 0.73, math.pi / 2), tq, "dynamics")


@register(
    "wmr3-stability-plane",
    "3-wheeled torus robot: curved path on a plane, force-angle stability (figs 47-48)",
    defaults={"t_end": 10.0, "n_out": 201, "mu": 1.0, "terrain": "", **MODEL_DEFAULTS},
)
def run_plane(out_dir: Path, params: Mapping[str, Any]) -> dict[str, Any]:
    return _dyn_case(
        out_dir,
        params,
        case_terrain(params, "plane", {}),
        (0.0, 0.0, math.pi / 2),
        lambda t, X: (-0.5, -0.75, -0.004 * t),
        "curved path on a plane",
    )


@register(
    "wmr3-stability-incline",
    "3-wheeled torus robot on an inclined plane, force-angle stability (figs 49-50)",
    defaults={
        "t_end": 4.0,
        "n_out": 161,
        "mu": 1.0,
        "slope_rad": 0.1,
        "terrain": "",
        "heading_deg": 90.0,
        **MODEL_DEFAULTS,
    },
)
def run_incline(out_dir: Path, params: Mapping[str, Any]) -> dict[str, Any]:
    # uphill along +y (the initial heading 90 deg); the robot turns right across the slope
    ground = case_terrain(params, "incline", {"terrain_slope": float(params["slope_rad"])})
    heading = math.radians(float(params["heading_deg"]))
    s, run = _dyn_run(
        out_dir,
        params,
        ground,
        (0.0, 0.0, heading),
        lambda t, X: (-2.4, -4.0, -0.08 * t),
        "inclined plane",
    )
    s["slope_rad"] = float(params["slope_rad"])
    s["heading_deg"] = float(params["heading_deg"])
    s.update(_quasi_static_split(out_dir, run))
    return s


def _quasi_static_split(out: Path, run: DynamicsRun) -> dict[str, Any]:
    """The force-angle measure with the weight alone (same contacts and CoM: what the
    slope and the pose do) beside the full one (plus the inertial load: what the
    acceleration and the turn do); the platform's speed. Plot ``stability_split.png``."""
    plt = pyplot()
    geom, inertia = WMR3Geometry(), WMR3Inertia()
    mass = inertia.platform_mass + 3 * geom.wheel.mass
    weight = np.array([0.0, 0.0, -mass * inertia.gravity])
    qs = force_angle_measure_series(run.contacts, run.com, weight, np.zeros(3))
    xi_qs, ax_qs = np.asarray(qs.xi), np.asarray(qs.critical_axis)
    speed = np.linalg.norm(np.gradient(run.com, run.t, axis=0)[:, :2], axis=1)
    fig, axs = plt.subplots(2, 1, figsize=(7.5, 6.5), sharex=True)
    names = ("axis 1 (1-2, rear)", "axis 2 (2-3, left)", "axis 3 (3-1, right)")
    fr = np.linalg.norm(run.f_r, axis=1)
    th_qs = np.asarray(qs.theta)
    for i in range(3):
        axs[0].plot(run.t, run.theta[:, i] * fr, f"C{i}", label=f"{names[i]}, full")
        axs[0].plot(run.t, th_qs[:, i] * mass * inertia.gravity, f"C{i}--", label="weight only")
    axs[0].plot(run.t, run.xi, "k", lw=2, label="xi, full")
    axs[0].plot(run.t, xi_qs, "k--", lw=2, label="xi, weight only")
    axs[0].set_ylabel("theta_i |f| [N]")
    axs[0].legend(fontsize=7, ncol=2)
    axs[0].set_title(f"inclined plane: full vs weight-only force-angle measure ({_RECON})")
    axs[1].plot(run.t, speed, label="platform speed [m/s]")
    axs[1].plot(run.t, run.X[:, 11], label="steering phi_3 [rad]")
    axs[1].set_xlabel("t [s]")
    axs[1].legend(fontsize=8)
    for a in axs:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "stability_split.png", dpi=110)
    plt.close(fig)
    return {
        "weight_only_xi_start_N": float(xi_qs[0]),
        "weight_only_xi_end_N": float(xi_qs[-1]),
        "weight_only_critical_axis_start": int(ax_qs[0]) + 1,
        "weight_only_critical_axis_end": int(ax_qs[-1]) + 1,
        "speed_end_mps": float(speed[-1]),
    }


@register(
    "wmr3-stability-obstacle",
    "3-wheeled torus robot climbing a bump on a straight path (figs 51-52)",
    defaults={"t_end": 2.0, "n_out": 101, "mu": 1.0, "bump_height": 0.1, "terrain": "",
              **MODEL_DEFAULTS},
)
def run_obstacle(out_dir: Path, params: Mapping[str, Any]) -> dict[str, Any]:
    ter = case_terrain(params, "bump", {"terrain_bump_height": float(params["bump_height"])})
    return _dyn_case(
        out_dir,
        params,
        ter,
        (1.0 / 3.0, 0.0, math.pi / 2),
        (-4.0, -4.0, 0.0),
        "obstacle on a straight path",
    )


@register(
    "wmr3-stability-uneven",
    "3-wheeled torus robot over two hills: tip-over (figs 53-54)",
    defaults={
        "t_end": 2.5,
        "n_out": 126,
        "mu": 1.0,
        "hill1": 0.2,
        "hill2": 0.6,
        "terrain": "",
        **MODEL_DEFAULTS,
    },
)
def run_uneven(out_dir: Path, params: Mapping[str, Any]) -> dict[str, Any]:
    shape = {"terrain_hill1": float(params["hill1"]), "terrain_hill2": float(params["hill2"])}
    ter = case_terrain(params, "two-hills", shape)
    return _dyn_case(
        out_dir, params, ter, (1.0 / 3.0, 0.0, math.pi / 2), (-4.0, -4.0, 0.0), "uneven terrain"
    )
