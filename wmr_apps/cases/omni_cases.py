"""Lecture-1 reference cases of the omni robot (Balakrishna and Ghosal 1995), monolithic.

The paper's speeds, durations, actuator limits and adhesion curve are not in
the notes. Our choices (also in the README), all settable with ``--set``:

* robot: the lecture's L = 0.5 m, r = 0.1 m, M_p = 50 kg, I_p = 5 kg m2,
  I_w = 2 kg m2, gains Kp = 15, Kv = 2 sqrt(15), Ki = 0.1; CoM height 0.2 m;
  motor torque limit ``tau_max`` = 10 N m (the notes give none; without a limit
  a wheel that loses grip is spun up without bound by the ideal-rolling law).
* adhesion: the lecture-style peaked curve (traction.PeakedCurve) with
  slip_peak = 0.1, slide_ratio = 0.7; regularisation v_eps = 0.1 m/s.
* the robot starts at rest on the reference's start point; the reference moves
  at full speed from t = 0 (a velocity step), holding psi_ref = 0. Exception:
  ``omni-mu-sweep`` (the lecture's Fig. 12) starts on the reference (its pose and
  velocity, wheels rolling without slip, ``start = on_reference``) at 1 m/s with
  tau_max = 20 N m, so that the error at high adhesion measures tracking (from
  rest the torque limit dominates it: 0.46 m at mu_peak 0.8, see the README);
  ``omni-mu-sweep-rest-start`` is the rest-start sweep.
* straight line: 0.12 m/s at heading atan(2/5) = 21.8 deg for 20 s. The
  heading is a reconstruction chosen so that the x and y errors split like
  the lecture's (about 0.5 m and 0.2 m).
* circle: radius 2 m at 0.75 m/s, one revolution (16.8 s).
* curved path with stability: figure eight (half-width 2 m, parameter speed
  1 m/s), CoM height 0.5 m to make the margin move visibly. The run stops at
  the end of the planar model's validity, reported as ``event``:
  ``wheel_liftoff`` (a load reaches zero) or ``traction_load_instability``
  (the traction/load-transfer loop gain reaches one, see wmr_models.omni). With
  the CoM at 3 m the figure eight ends in the latter: the force-angle margin
  stays positive (the acceleration alone would not tip the robot), but the
  slips' traction cannot be carried without the robot pitching.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

from wmr_apps.cases.motion import MOTION_KEY, omni_motion
from wmr_apps.cases.plotting import pyplot
from wmr_apps.cases.registry import register
from wmr_models import controllers as ctl
from wmr_models.errors import ParameterError, SimulationError
from wmr_models.omni import LECTURE_ROBOT, OmniRobot, PlatformInertia, world_to_body_velocity
from wmr_models.omni_sim import OmniResult, OmniScenario, initial_state, simulate
from wmr_models.stability import force_angle_measure_series
from wmr_models.traction import PeakedCurve, TractionModel
from wmr_models.trajectory import Shape, Trajectory

ROBOT_DEFAULTS: dict[str, Any] = {
    "M_p": LECTURE_ROBOT.inertia.M_p,
    "I_p": LECTURE_ROBOT.inertia.I_p,
    "I_w": LECTURE_ROBOT.inertia.I_w[0],
    "h_com": LECTURE_ROBOT.h_com,
    "Kp": ctl.KP_LECTURE,
    "Kv": ctl.KV_LECTURE,
    "Ki": ctl.KI_LECTURE,
    "tau_max": 10.0,
    "mu_peak": 0.8,
    "slip_peak": 0.1,
    "slide_ratio": 0.7,
    "v_eps": 0.1,
}


def omni_scenario(
    p: Mapping[str, Any],
    trajectory: Trajectory,
    controller: str | None = None,
    t_end: float | None = None,
    mu_peak: float | None = None,
    **options: Any,
) -> OmniScenario:
    """The monolithic scenario of the case parameters ``p`` (the one place they are assembled).

    ``controller`` and ``t_end`` default to ``p["controller"]`` and ``p["t_end"]``;
    ``mu_peak`` overrides ``p["mu_peak"]``; ``options`` go to :class:`OmniScenario`
    (e.g. ``dt_out``).
    """
    robot = OmniRobot(
        inertia=PlatformInertia(M_p=p["M_p"], I_p=p["I_p"], I_w=(p["I_w"],) * 3),
        h_com=p["h_com"],
    )
    curve = PeakedCurve(
        mu_peak=p["mu_peak"] if mu_peak is None else mu_peak,
        slip_peak=p["slip_peak"],
        slide_ratio=p["slide_ratio"],
    )
    return OmniScenario(
        robot=robot,
        traction=TractionModel(curve, r=robot.geometry.r, v_eps=p["v_eps"]),
        trajectory=trajectory,
        controller=p["controller"] if controller is None else controller,
        gains=ctl.Gains(Kp=p["Kp"], Kv=p["Kv"], Ki=p["Ki"], tau_max=p["tau_max"]),
        t_end=p["t_end"] if t_end is None else t_end,
        **options,
    )


def case_trajectory(case: str, p: Mapping[str, Any]) -> Trajectory:
    """The reference path of case ``"line"``, ``"circle"`` or ``"curve"`` (figure eight)."""
    if case == "line":
        return Trajectory(shape=Shape.LINE, speed=p["speed"],
                          heading=math.radians(p["heading_deg"]))
    shape = {"circle": Shape.CIRCLE, "curve": Shape.FIGURE_EIGHT}[case]
    return Trajectory(shape=shape, speed=p["speed"], radius=p["radius"])


#: Start options of the circle cases: ``rest`` (robot at rest on the reference's
#: start, reference at full speed from t = 0: a velocity step that saturates the
#: torques) or ``on_reference`` (robot on the reference with its velocity, wheels
#: rolling without slip: consistent with the reference).
STARTS = ("rest", "on_reference")


def start_state(sc: OmniScenario, start: str) -> np.ndarray:
    """Initial state of :func:`~wmr_models.omni_sim.simulate` for a ``start`` of STARTS."""
    if start not in STARTS:
        raise ParameterError("start", start, f"one of {STARTS}")
    x = initial_state(sc)
    if start == "on_reference":
        ref = sc.trajectory.evaluate(0.0)
        nu = world_to_body_velocity(ref.pose[2], ref.vel)
        x[3:6] = nu
        x[6:9] = sc.robot.geometry.rolling_speeds(nu) / sc.robot.geometry.r
    return x


def _run(sc: OmniScenario, x0: np.ndarray | None = None) -> tuple[OmniResult, str]:
    """Simulate; on solver failure keep the partial result and report the message."""
    try:
        return simulate(sc, x0), ""
    except SimulationError as exc:
        if isinstance(exc.partial, OmniResult) and len(exc.partial.t) > 1:
            return exc.partial, str(exc)
        raise


def plot_tracking(res: OmniResult, out: Path, title: str, stem: str) -> list[str]:
    """Path vs reference, errors, slip, traction, loads. Returns the written file names."""
    plt = pyplot()
    files = []
    fig, ax = plt.subplots(figsize=(5.5, 5))
    ax.plot(res.ref_pose[:, 0], res.ref_pose[:, 1], "k--", label="reference")
    ax.plot(res.pose[:, 0], res.pose[:, 1], "C0", label="robot centre")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.axis("equal")
    ax.legend()
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out / f"{stem}_path.png", dpi=110)
    files.append(f"{stem}_path.png")
    plt.close(fig)

    fig, axs = plt.subplots(4, 1, figsize=(7, 9), sharex=True)
    e = res.error
    for k, lab in enumerate(("x", "y")):
        axs[0].plot(res.t, e[:, k], label=f"e_{lab} [m]")
    axs[0].plot(res.t, e[:, 2], label="e_psi [rad]")
    axs[0].set_ylabel("error")
    for i in range(3):
        axs[1].plot(res.t, res.slip[:, i], label=f"wheel {i + 1}")
        axs[2].plot(res.t, res.F_t[:, i], label=f"wheel {i + 1}")
        axs[3].plot(res.t, res.tau[:, i], label=f"wheel {i + 1}")
    axs[1].set_ylabel("slip lambda [1]")
    axs[2].set_ylabel("F_t [N]")
    axs[3].set_ylabel("tau [N m]")
    axs[3].set_xlabel("t [s]")
    for a in axs:
        a.legend(fontsize=7, loc="upper right")
        a.grid(alpha=0.3)
    axs[0].set_title(title)
    fig.tight_layout()
    fig.savefig(out / f"{stem}_signals.png", dpi=110)
    files.append(f"{stem}_signals.png")
    plt.close(fig)
    return files


def radial_error(res: OmniResult, traj: Trajectory) -> np.ndarray:
    c = traj.circle_centre
    return np.hypot(res.pose[:, 0] - c[0], res.pose[:, 1] - c[1]) - traj.radius


LINE_DEFAULTS = {
    **ROBOT_DEFAULTS,
    "speed": 0.12,
    "heading_deg": math.degrees(math.atan2(2, 5)),
    "t_end": 20.0,
    "controller": "pid",
}


@register(
    "omni-line-pid",
    "straight line under Cartesian PID (lecture Fig. 11, reconstruction)",
    LINE_DEFAULTS,
)
def run_line(out: Path, p: Mapping[str, Any]) -> dict[str, Any]:
    traj = case_trajectory("line", p)
    res, msg = _run(omni_scenario(p, traj))
    files = plot_tracking(res, out, f"straight line, {p['controller']} (reconstruction)", "line")
    e = np.abs(res.error)
    return {
        MOTION_KEY: lambda: omni_motion(res, f"straight line, {p['controller']}"),
        "max_error_x_m": float(e[:, 0].max()),
        "max_error_y_m": float(e[:, 1].max()),
        "max_error_psi_rad": float(e[:, 2].max()),
        "max_abs_slip": float(np.abs(res.slip).max()),
        "solver_message": msg,
        "plots": files,
    }


CIRCLE_DEFAULTS = {
    **ROBOT_DEFAULTS,
    "speed": 0.75,
    "radius": 2.0,
    "revolutions": 1.0,
    "controller": "computed_torque",
}


def circle_path(p: Mapping[str, Any]) -> tuple[Trajectory, float]:
    """The circle of the circle cases and its duration (``revolutions`` turns)."""
    traj = case_trajectory("circle", p)
    return traj, p["revolutions"] * 2.0 * math.pi * p["radius"] / p["speed"]


@register(
    "omni-circle-model-based",
    "circle of radius 2 m under the model-based law (lecture Fig. 12, reconstruction)",
    CIRCLE_DEFAULTS,
)
def run_circle(out: Path, p: Mapping[str, Any]) -> dict[str, Any]:
    traj, t_end = circle_path(p)
    res, msg = _run(omni_scenario(p, traj, t_end=t_end))
    files = plot_tracking(res, out, f"circle R={p['radius']} m, mu_peak={p['mu_peak']}", "circle")
    return {
        MOTION_KEY: lambda: omni_motion(res, f"circle R = {p['radius']} m"),
        "max_radial_error_m": float(np.abs(radial_error(res, traj)).max()),
        "max_abs_slip": float(np.abs(res.slip).max()),
        "solver_message": msg,
        "plots": files,
    }


def _sweep_point(args: tuple[dict[str, Any], float]) -> tuple[float, float, np.ndarray, np.ndarray]:
    p, mu = args
    traj, t_end = circle_path(p)
    sc = omni_scenario(p, traj, t_end=t_end, mu_peak=mu)
    res, _ = _run(sc, start_state(sc, p["start"]))
    return (
        float(np.abs(radial_error(res, traj)).max()),
        float(np.abs(res.slip).max()),
        res.pose[:, :2].copy(),
        res.t.copy(),
    )


_MU_PEAKS = [0.8, 0.6, 0.4, 0.2, 0.1, 0.08]
#: The lecture's sweep (Fig. 12) with a start consistent with the reference, so that
#: the error measures tracking: 1 m/s (the centripetal 0.5 m/s2 needs mu_peak >= 2 a / g
#: = 0.10 on the most loaded wheel direction, so 0.1 and 0.08 cannot hold the circle)
#: and tau_max = 20 N m (the circle needs 11.7 N m with ideal rolling: spinning the
#: lecture's I_w = 2 kg m2 wheels up and down takes I_w a / r = 10 N m alone).
SWEEP_DEFAULTS = {
    **CIRCLE_DEFAULTS,
    "speed": 1.0,
    "tau_max": 20.0,
    "start": "on_reference",
    "mu_peaks": _MU_PEAKS,
    "workers": 2,
}
#: The saturation-start variant: the circle case's rest start, 0.75 m/s, 10 N m.
REST_SWEEP_DEFAULTS = {**CIRCLE_DEFAULTS, "start": "rest", "mu_peaks": _MU_PEAKS, "workers": 2}


def _sweep(out: Path, p: Mapping[str, Any]) -> dict[str, Any]:
    if p["start"] not in STARTS:
        raise ParameterError("start", p["start"], f"one of {STARTS}")
    mus = [float(m) for m in p["mu_peaks"]]
    base = {k: v for k, v in p.items() if k not in ("mu_peaks",)}
    jobs = [(base, mu) for mu in mus]
    if int(p["workers"]) > 1 and len(mus) > 1:
        with ProcessPoolExecutor(max_workers=int(p["workers"])) as pool:
            results = list(pool.map(_sweep_point, jobs))
    else:
        results = [_sweep_point(j) for j in jobs]
    _plot_sweep(out / "mu_sweep.png", p, mus, results)
    return {
        "mu_peak": mus,
        "max_radial_error_m": [r[0] for r in results],
        "max_abs_slip": [r[1] for r in results],
        "start": p["start"],
        "plots": ["mu_sweep.png"],
    }


def _plot_sweep(path: Path, p: Mapping[str, Any], mus: list[float], results) -> None:
    traj, _ = circle_path(p)
    plt = pyplot()
    fig, axs = plt.subplots(1, 2, figsize=(11, 5))
    th = np.linspace(0, 2 * math.pi, 400)
    c = traj.circle_centre
    axs[0].plot(
        c[0] + traj.radius * np.cos(th), c[1] + traj.radius * np.sin(th), "k--", label="reference"
    )
    for mu, (_, _, xy, _) in zip(mus, results, strict=True):
        axs[0].plot(xy[:, 0], xy[:, 1], label=f"mu_peak={mu:g}")
    axs[0].axis("equal")
    axs[0].set_xlabel("x [m]")
    axs[0].set_ylabel("y [m]")
    axs[0].legend(fontsize=8)
    start = "start on the reference" if p["start"] == "on_reference" else "start at rest"
    axs[0].set_title(
        f"circle R = {p['radius']:g} m at {p['speed']:g} m/s, {start}, "
        f"tau_max {p['tau_max']:g} N m\n(reconstruction)",
        fontsize=10,
    )
    axs[1].semilogy(mus, [r[0] for r in results], "o-")
    axs[1].set_xlabel("mu_peak [1]")
    axs[1].set_ylabel("max radial error [m]")
    axs[1].invert_xaxis()
    axs[1].grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


@register(
    "omni-mu-sweep",
    "circle under the model-based law, mu_peak 0.8 -> 0.08, start on the reference "
    "(lecture Fig. 12, reconstruction; process pool)",
    SWEEP_DEFAULTS,
)
def run_sweep(out: Path, p: Mapping[str, Any]) -> dict[str, Any]:
    return _sweep(out, p)


@register(
    "omni-mu-sweep-rest-start",
    "the mu sweep from rest with the reference at full speed from t = 0 (torque-saturated start)",
    REST_SWEEP_DEFAULTS,
)
def run_sweep_rest(out: Path, p: Mapping[str, Any]) -> dict[str, Any]:
    return _sweep(out, p)


CURVE_DEFAULTS = {
    **ROBOT_DEFAULTS,
    "h_com": 0.5,
    "speed": 1.0,
    "radius": 2.0,
    "controller": "computed_torque",
    "t_end": 0.0,
}


@register(
    "omni-curve-stability",
    "figure eight on flat ground with the force-angle stability margin over time",
    CURVE_DEFAULTS,
)
def run_curve(out: Path, p: Mapping[str, Any]) -> dict[str, Any]:
    traj = case_trajectory("curve", p)
    t_end = p["t_end"] if p["t_end"] > 0 else 2.0 * math.pi * p["radius"] / p["speed"]
    sc = omni_scenario(p, traj, t_end=t_end)
    res, msg = _run(sc)
    fa = force_angle_measure_series(res.contacts, res.com, res.f_r, res.n_r)
    xi = np.asarray(fa.xi)
    tip = np.nonzero(xi <= 0.0)[0]
    files = plot_tracking(res, out, "figure eight (computed torque)", "curve")
    plt = pyplot()
    fig, axs = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for i in range(3):
        axs[0].plot(res.t, np.asarray(fa.theta)[:, i], label=f"axis {i + 1}")
    axs[0].set_ylabel("theta_i [rad]")
    axs[0].legend(fontsize=8)
    axs[1].plot(res.t, xi)
    axs[1].set_ylabel("xi [N]")
    axs[1].set_xlabel("t [s]")
    axs[0].set_title(f"force-angle stability margin, h_com = {p['h_com']} m")
    for a in axs:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "stability.png", dpi=110)
    plt.close(fig)
    files.append("stability.png")
    kmin = int(np.argmin(xi))
    return {
        MOTION_KEY: lambda: omni_motion(res, "figure eight (computed torque)"),
        "min_xi": float(xi[kmin]),
        "min_xi_time_s": float(res.t[kmin]),
        "critical_axis": int(np.asarray(fa.critical_axis)[kmin]) + 1,
        "static_xi": float(xi[0]),
        # force-angle tip-over: the margin reaches zero (null when it never does)
        "tipover_time_s": float(res.t[tip[0]]) if tip.size else None,
        # end of the planar model's validity (omni_sim module docstring)
        "event": res.event,
        "event_time_s": res.event_time,
        "liftoff_time_s": res.liftoff_time,
        "min_load_N": float(res.N.min()),
        "min_loop_margin": float(np.min(res.loop_margin)),
        "max_accel_mps2": float(np.hypot(res.acc[:, 0], res.acc[:, 1]).max()),
        "solver_message": msg or res.message,
        "plots": files,
    }
