"""Reference results ``fmus/<Name>/reference.csv``, computed from the library, not the FMU.

    python -m wmr_fmi_tools.references        # rewrite every reference.csv

Each FMU has a :data:`SCENARIOS` entry (parameters, inputs as smooth functions
of time, step, steps) and a library reference that produces the same outputs
at the communication points ``t_k = k h`` with the inputs held over each step
(zero-order hold). The OmniPlatform reference integrates each step with
``solve_ivp`` (DOP853, rtol 1e-12), independently of the FMU's RK4; all others
evaluate the wrapped library function directly. The tests drive the built
FMUs through the same scenarios (``wmr_fmi_tools.host.run_scenario``) and compare.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from wmr_models import controllers as ctl
from wmr_models import omni
from wmr_models.lti import from_control
from wmr_models.stability import force_angle_measure
from wmr_models.traction import TractionModel, make_curve
from wmr_models.trajectory import Trajectory

from . import faces
from .host import ROOT, Scenario, sin_inputs, write_csv
from .lti import load_system

H = 0.01
N = 100
#: the controller face's fifteen inputs, in order
FACE = faces.CONTROLLER_INPUTS
#: controller inputs: a reference ahead of a moving measurement, heading errors small
CONTROLLER_INPUTS = sin_inputs({
    "x_ref": (1.0, 0.5, 1.0), "y_ref": (0.5, 0.3, 2.0), "psi_ref": (0.2, 0.1, 1.5),
    "vx_ref": (0.5, 0.2, 1.0), "vy_ref": (0.1, 0.2, 3.0), "psi_dot_ref": (0.05, 0.02, 1.0),
    "ax_ref": (0.1, 0.3, 2.0), "ay_ref": (-0.2, 0.1, 1.0), "psi_ddot_ref": (0.0, 0.05, 2.0),
    "x": (0.8, 0.4, 1.1), "y": (0.4, 0.2, 2.1), "psi": (0.15, 0.1, 1.2),
    "vx": (0.4, 0.2, 1.3), "vy": (0.2, 0.1, 2.5), "psi_dot": (0.02, 0.03, 1.7),
})
#: the same at heading psi = 0 (where the linearised PID of LtiPdController is exact)
LTI_INPUTS = sin_inputs({
    "x_ref": (1.0, 0.5, 1.0), "y_ref": (0.5, 0.3, 2.0), "psi_ref": (0.0, 0.1, 1.5),
    "vx_ref": (0.5, 0.2, 1.0), "vy_ref": (0.1, 0.2, 3.0), "psi_dot_ref": (0.05, 0.02, 1.0),
    "ax_ref": (0.1, 0.3, 2.0), "ay_ref": (-0.2, 0.1, 1.0), "psi_ddot_ref": (0.0, 0.05, 2.0),
    "x": (0.8, 0.4, 1.1), "y": (0.4, 0.2, 2.1), "psi": (0.0, 0.0, 0.0),
    "vx": (0.4, 0.2, 1.3), "vy": (0.2, 0.1, 2.5), "psi_dot": (0.02, 0.03, 1.7),
})

SCENARIOS: dict[str, Scenario] = {
    "WheelTraction": Scenario(
        {"model": 0, "mu_peak": 0.9, "slip_peak": 0.15, "r": 0.1},
        lambda t: {"omega": 20.0 * t - 5.0 + 3.0 * math.sin(7 * t), "v_roll": 0.5 + 0.2 * t,
                   "N": 150.0 + 20.0 * math.sin(3 * t)}, H, N),
    "TerrainContact": Scenario(
        {"slope": 0.1, "slope_dir": 0.4, "M_total": 50.0, "h_com": 0.3},
        sin_inputs({"x": (0.0, 1.0, 1.0), "y": (0.5, 0.5, 2.0), "psi": (0.3, 0.5, 1.0),
                    "ax": (0.2, 1.0, 3.0), "ay": (-0.1, 0.8, 2.0)}), H, N),
    "OmniPlatform": Scenario(
        {"x0": 0.1, "y0": -0.2, "psi0": 0.3, "vx0": 0.2, "vy0": 0.1, "psi_dot0": 0.1,
         "omega0[1]": 1.0, "omega0[2]": -0.5, "omega0[3]": 0.2, "n_sub": 1},
        sin_inputs({"tau[1]": (1.0, 0.5, 2.0), "tau[2]": (-0.5, 0.3, 1.0),
                    "tau[3]": (0.2, 0.2, 3.0), "F_t[1]": (5.0, 3.0, 1.0),
                    "F_t[2]": (-3.0, 2.0, 2.0), "F_t[3]": (1.0, 4.0, 1.5),
                    "g_plane.x": (0.3, 0.0, 0.0), "g_plane.y": (-0.2, 0.0, 0.0),
                    "g_normal": (9.8, 0.0, 0.0), "F_dist.x": (1.0, 1.0, 2.0),
                    "F_dist.y": (0.0, 2.0, 1.0), "M_dist.z": (0.5, 0.5, 1.0)}), H, N),
    "Trajectory": Scenario(
        {"shape": 3, "speed": 0.8, "radius": 1.5, "x0": 0.2, "y0": -0.1, "psi0": 0.1,
         "heading": 0.5, "ramp_time": 0.4}, lambda t: {}, H, N),
    "PIDController": Scenario({"Ki": 2.0}, CONTROLLER_INPUTS, H, N),
    "ComputedTorqueController": Scenario({}, CONTROLLER_INPUTS, H, N),
    "LQRController": Scenario({}, CONTROLLER_INPUTS, H, N),
    "StabilityMonitor": Scenario(
        {"mass": 50.0},
        sin_inputs({"com.x": (0.0, 0.1, 2.0), "com.y": (0.05, 0.1, 1.0), "com.z": (0.3, 0.0, 0.0),
                    "f_r.x": (0.0, 300.0, 1.0), "f_r.y": (50.0, 100.0, 2.0),
                    "f_r.z": (-490.5, 0.0, 0.0), "n_r.z": (0.0, 20.0, 1.0),
                    "contact[1].x": (0.5, 0.0, 0.0), "contact[2].x": (-0.25, 0.0, 0.0),
                    "contact[2].y": (0.4330127018922193, 0.0, 0.0),
                    "contact[3].x": (-0.25, 0.0, 0.0),
                    "contact[3].y": (-0.4330127018922193, 0.0, 0.0)}),
        H, N, ("theta[1]", "theta[2]", "theta[3]", "xi")),
    "LtiPdController": Scenario({}, LTI_INPUTS, H, N),
}


def _grid() -> np.ndarray:
    return np.arange(N + 1) * H


def ref_wheel_traction(sc: Scenario):
    p = sc.params
    tm = TractionModel(make_curve(0, mu_peak=p["mu_peak"], slip_peak=p["slip_peak"],
                                  slide_ratio=0.7), r=p["r"])
    rows = []
    for t in _grid():
        u = sc.inputs(t)
        rows.append(tm.evaluate(u["omega"], u["v_roll"], u["N"]))
    return ["F_t", "slip", "mu"], np.array(rows, dtype=float)


def ref_terrain_contact(sc: Scenario):
    p = sc.params
    grav = omni.PlaneGravity(p["slope"], p["slope_dir"])
    geo = omni.OmniGeometry()
    names = [f"N[{i}]" for i in (1, 2, 3)] + ["g_plane.x", "g_plane.y", "g_normal"]
    rows = []
    for t in _grid():
        u = sc.inputs(t)
        c = geo.contact_points_world(u["x"], u["y"], u["psi"])
        N_ = omni.normal_loads(c - np.array([u["x"], u["y"]]), p["M_total"], p["h_com"],
                               (u["ax"], u["ay"]), grav)
        rows.append([*N_, *grav.in_plane, grav.normal])
    return names, np.array(rows)


def ref_omni_platform(sc: Scenario):
    from scipy.integrate import solve_ivp

    p = sc.params
    robot = omni.LECTURE_ROBOT
    nu0 = omni.world_to_body_velocity(p["psi0"], (p["vx0"], p["vy0"], p["psi_dot0"]))
    X = np.array([p["x0"], p["y0"], p["psi0"], *nu0, p["omega0[1]"], p["omega0[2]"],
                  p["omega0[3]"]])

    def inputs(t):
        u = sc.inputs(t)
        return (np.array([u[f"tau[{i}]"] for i in (1, 2, 3)]),
                np.array([u[f"F_t[{i}]"] for i in (1, 2, 3)]),
                np.array([u["g_plane.x"], u["g_plane.y"]]),
                np.array([u["F_dist.x"], u["F_dist.y"]]), u["M_dist.z"])

    def rhs(_t, X, tau, F_t, g, Fd, Md):
        nu_dot, th = omni.slip_dynamics(robot, X[2], X[3:6], tau, F_t, g, Fd, Md)
        return np.concatenate([omni.body_to_world_velocity(X[2], X[3:6]), nu_dot, th])

    names = ["x", "y", "psi", "vx", "vy", "psi_dot", "ax", "ay", "psi_ddot",
             "omega[1]", "omega[2]", "omega[3]"]
    rows = []
    for k, t in enumerate(_grid()):
        u = inputs(t)
        nu_dot, _ = omni.slip_dynamics(robot, X[2], X[3:6], *u)
        vel = omni.body_to_world_velocity(X[2], X[3:6])
        acc = omni.body_to_world_acceleration(X[2], X[3:6], nu_dot)
        rows.append([*X[:3], *vel, *acc, *X[6:9]])
        if k < N:
            sol = solve_ivp(rhs, (t, t + H), X, method="DOP853", rtol=1e-12, atol=1e-14,
                            args=u)
            X = sol.y[:, -1]
    return names, np.array(rows)


def ref_trajectory(sc: Scenario):
    tr = Trajectory(**{k: v for k, v in sc.params.items()})
    names = [n for n, _ in faces.CONTROLLER_REFS]
    rows = []
    for t in _grid():
        s = tr.evaluate(t)
        rows.append([*s.pose, *s.vel, *s.acc])
    return names, np.array(rows)


def _face(sc: Scenario, t: float):
    u = sc.inputs(t)
    v = np.array([u[n] for n in FACE])
    return v[0:3], v[3:6], v[6:9], v[9:12], v[12:15]


def _tau_names():
    return list(faces.CONTROLLER_OUTPUTS)


def _with_integral(sc: Scenario, law):
    """Torques of ``law(rp, rv, ra, pose, vel, z)`` with z the integral of the pose error
    (exact under zero-order hold: the error is constant over each step)."""
    z = np.zeros(3)
    rows = []
    for t in _grid():
        rp, rv, ra, pose, vel = _face(sc, t)
        rows.append(law(rp, rv, ra, pose, vel, z))
        z = z + H * ctl.integral_rate(rp, pose)
    return _tau_names(), np.array(rows)


def ref_pid(sc: Scenario):
    robot = omni.LECTURE_ROBOT
    gains = ctl.Gains(Ki=sc.params.get("Ki", ctl.KI_LECTURE))
    return _with_integral(sc, lambda rp, rv, _ra, pose, vel, z:
                          ctl.pid_torques(robot, gains, rp, rv, pose, vel, z))


def ref_computed_torque(sc: Scenario):
    robot = omni.LECTURE_ROBOT
    rows = [ctl.computed_torque(robot, ctl.Gains(), *_face(sc, t)) for t in _grid()]
    return _tau_names(), np.array(rows)


def ref_lqr(sc: Scenario):
    design = ctl.LQRDesign(omni.LECTURE_ROBOT)
    return _with_integral(sc, lambda rp, rv, ra, pose, vel, z:
                          ctl.lqr_torques(design, rp, rv, ra, pose, vel, z))


def ref_stability(sc: Scenario):
    rows = []
    for t in _grid():
        u = sc.inputs(t)
        def g(k: str, u=u) -> float:
            return u.get(k, 0.0)

        contacts = [[g(f"contact[{i}].{c}") for c in "xyz"] for i in (1, 2, 3)]
        res = force_angle_measure(contacts, [g(f"com.{c}") for c in "xyz"],
                                  [g(f"f_r.{c}") for c in "xyz"], [g(f"n_r.{c}") for c in "xyz"])
        rows.append([*res.theta, res.xi])
    return list(sc.outputs or ()), np.array(rows)


def ref_lti_pd(sc: Scenario):
    model = from_control(load_system(f"{ROOT / 'fmus' / 'lti_controller' / 'example_pd.py'}:sys"))
    x = np.zeros(model.nstates)
    rows = []
    for t in _grid():
        u = np.array([sc.inputs(t)[n] for n in FACE])
        rows.append(model.output(x, u))
        x = model.step(x, u, H)
    return _tau_names(), np.array(rows)


REFERENCES = {
    "WheelTraction": ref_wheel_traction, "TerrainContact": ref_terrain_contact,
    "OmniPlatform": ref_omni_platform, "Trajectory": ref_trajectory, "PIDController": ref_pid,
    "ComputedTorqueController": ref_computed_torque, "LQRController": ref_lqr,
    "StabilityMonitor": ref_stability, "LtiPdController": ref_lti_pd,
}


def reference_path(name: str) -> Path:
    if name == "LtiPdController":
        return ROOT / "fmus" / "lti_controller" / "reference.csv"
    return ROOT / "fmus" / name / "reference.csv"


def main() -> None:
    for name, fn in REFERENCES.items():
        names, values = fn(SCENARIOS[name])
        write_csv(reference_path(name), _grid(), names, values)
        print(f"wrote {reference_path(name).relative_to(ROOT)}")


if __name__ == "__main__":
    main()
