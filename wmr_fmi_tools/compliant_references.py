"""Reference results of TorusContact and WMR3Platform, computed from the library, not the FMU.

    python -m wmr_fmi_tools.compliant_references   # rewrite their reference.csv

* ``TorusContact``: :func:`wmr_models.compliant_contact.evaluate_contact` at
  each communication point, with a wheel moving over the ``bump`` terrain
  (penetrating by up to 2 mm, and lifted off between 0.6 s and 0.8 s);
  F from N n + F_t t + F_lat l.
* ``WMR3Platform``: each step integrated with ``solve_ivp`` (DOP853, rtol
  1e-12) with the inputs held (zero-order hold), independently of the FMU's RK4.

Tests: ``tests/test_fmu_compliant.py``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from wmr_models.compliant_contact import ContactLaw, evaluate_contact
from wmr_models.terrain import load_terrain
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia
from wmr_models.wmr3_platform import (
    evaluate_platform,
    initial_platform_state,
    platform_accelerations,
)

from .host import ROOT, Scenario, write_csv

XYZ = "xyz"
H = 0.01
N = 100


def contact_inputs(t: float) -> dict[str, float]:
    """A wheel rolling along +y over the bump (x = 0.6 m), tilting and spinning; its
    height dips 2 mm into the ground and rises 1 cm above it around t = 0.7 s."""
    lift = 0.01 * math.exp(-((t - 0.7) / 0.08) ** 2)
    z_ground = 0.1 * math.exp(-((0.6 - 0.6) ** 2 + (1.0 + 0.5 * t - 1.5) ** 2) / (2 * 0.35**2))
    tilt = 0.1 * math.sin(3 * t)
    return {"c.x": 0.6 + 0.02 * math.sin(2 * t), "c.y": 1.0 + 0.5 * t,
            "c.z": z_ground + 0.3 - 0.002 + lift,
            "axle.x": math.cos(tilt), "axle.y": 0.05 * math.sin(t), "axle.z": math.sin(tilt),
            "v_c.x": 0.04 * math.cos(2 * t), "v_c.y": 0.5, "v_c.z": -0.01 * math.cos(4 * t),
            "w.x": -1.6, "w.y": 0.1 * math.sin(t), "w.z": 0.2,
            "F_t": 5.0 * math.sin(2 * t), "F_lat": -2.0 + math.cos(t)}  # fmt: skip


CONTACT_OUT = ("p.x", "p.y", "p.z", "n.x", "n.y", "n.z", "gap", "N", "t.x", "t.y", "t.z",
               "v_long", "v_surf", "omega_roll", "v_slip_long", "v_slip_lat", "r_eff",
               "F.x", "F.y", "F.z")  # fmt: skip


def platform_inputs(t: float) -> dict[str, float]:
    """Torques and three upward-and-sideways contact forces near the wheels' lowest points."""
    u = {"tau[1]": -0.5 + 0.2 * math.sin(t), "tau[2]": -0.75, "tau[3]": -0.004 * t}
    loads = ((40.0, 1.0, -2.0), (45.0, -1.5, 0.5), (42.0, 0.3, 1.0))
    corners = ((-1 / 3, -0.5), (-1 / 3, 0.5), (2 / 3, 0.0))
    for i, ((fz, fx, fy), (cy, cx)) in enumerate(zip(loads, corners, strict=True), start=1):
        u.update({f"F_c[{i}].x": fx * math.cos(2 * t), f"F_c[{i}].y": fy,
                  f"F_c[{i}].z": fz + 3.0 * math.sin(5 * t), f"p[{i}].x": -cx,
                  f"p[{i}].y": cy, f"p[{i}].z": 0.0})  # fmt: skip
    return u


PLATFORM_OUT = ("x_c", "y_c", "z_c", "gamma", "beta", "alpha", "theta[1]", "theta_dot[3]",
                "delta[1]", "delta[2]", "phi_3", "c[1].z", "w[2].x", "v_c[3].y", "f_r.z",
                "n_r.x")  # fmt: skip
SCENARIOS = {
    "TorusContact": Scenario({"terrain": "bump"}, contact_inputs, H, N, CONTACT_OUT),
    "WMR3Platform": Scenario({"terrain": "plane", "x_c0": 0.0, "y_c0": 0.0,
                              "gamma0": math.pi / 2, "start_on_springs": 0}, platform_inputs,
                             0.005, 40,
                             PLATFORM_OUT),  # fmt: skip
}


def ref_torus_contact(sc: Scenario) -> np.ndarray:
    ter = load_terrain(sc.params["terrain"])
    law = ContactLaw()
    rows = []
    for k in range(sc.n + 1):
        u = sc.inputs(k * sc.h)
        vec = {n: [u[f"{n}.{c}"] for c in XYZ] for n in ("c", "axle", "v_c", "w")}
        r = evaluate_contact(0.05, 0.25, ter, law, vec["c"], vec["axle"], vec["v_c"], vec["w"])
        cp, v = r.point, r.vel
        F = r.N * cp.n + u["F_t"] * cp.t + u["F_lat"] * cp.l
        rows.append([*cp.p, *cp.n, cp.gap, r.N, *cp.t, v.v_long, v.v_surf, v.v_surf / 0.3,
                     v.v_slip_long, v.v_slip_lat, cp.r_eff, *F])  # fmt: skip
    return np.array(rows)


def _platform_loads(u):
    tau = [u[f"tau[{i}]"] for i in (1, 2, 3)]
    F = [[u[f"F_c[{i}].{c}"] for c in XYZ] for i in (1, 2, 3)]
    P = [[u[f"p[{i}].{c}"] for c in XYZ] for i in (1, 2, 3)]
    return tau, F, P


def ref_wmr3_platform(sc: Scenario) -> np.ndarray:
    from scipy.integrate import solve_ivp

    geom, ine = WMR3Geometry(), WMR3Inertia()
    p = sc.params
    X = initial_platform_state(geom, load_terrain(p["terrain"]), p["x_c0"], p["y_c0"],
                               p["gamma0"])  # fmt: skip
    rows = []
    for k in range(sc.n + 1):
        loads = _platform_loads(sc.inputs(k * sc.h))
        ev = evaluate_platform(geom, ine, X, *loads)
        wk = ev.wheels
        rows.append([*X[0:6], X[6], X[20], X[9], X[10], X[11], wk.centre[0, 2], wk.w[1, 0],
                     wk.v_c[2, 1], ev.f_r[2], ev.n_r[0]])  # fmt: skip
        if k < sc.n:
            sol = solve_ivp(lambda t, x, ld: platform_accelerations(geom, ine, x, *ld),
                            (k * sc.h, (k + 1) * sc.h), X, method="DOP853", rtol=1e-12,
                            atol=1e-14, args=(loads,))  # fmt: skip
            X = sol.y[:, -1]
    return np.array(rows)


FUNCTIONS = {"TorusContact": ref_torus_contact, "WMR3Platform": ref_wmr3_platform}


def reference_path(name: str) -> Path:
    return ROOT / "fmus" / name / "reference.csv"


def main() -> None:
    for name, sc in SCENARIOS.items():
        vals = FUNCTIONS[name](sc)
        t = np.arange(sc.n + 1) * sc.h
        write_csv(reference_path(name), t, list(sc.outputs), vals)
        print(f"wrote {reference_path(name).relative_to(ROOT)}")


if __name__ == "__main__":
    main()
