"""Reference results of the uneven-terrain FMUs, computed from the library, not the FMU.

    python -m wmr_fmi_tools.make_wmr3_references   # rewrite their reference.csv

* ``TorqueProfile``: the closed form a_i + b_i t.
* ``WMR3NoSlip``: :func:`wmr_models.wmr3.simulate_dynamics` over the whole
  interval in one ``solve_ivp`` call (the monolithic path), sampled at t_k = k h,
  with the torques a + b t that TorqueProfile feeds the FMU (value and rate);
  the FMU integrates step by step, so the two agree to the solvers' tolerance.
* ``WMR3Kinematics``: :func:`wmr_models.wmr3.simulate_direct_kinematics` with
  constant rates.

Tests: ``tests/test_fmu_wmr3.py``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from wmr_models.terrain import load_terrain
from wmr_models.wmr3 import (
    WMR3Geometry,
    WMR3Inertia,
    consistent_state,
    simulate_direct_kinematics,
    simulate_dynamics,
)

ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Wmr3Reference:
    """Parameters, torque (a, b) or rate inputs, step h and n steps of one reference."""

    params: dict
    a: tuple[float, float, float] = (0.0, 0.0, 0.0)
    b: tuple[float, float, float] = (0.0, 0.0, 0.0)
    h: float = 0.05
    n: int = 10
    outputs: tuple[str, ...] = field(default=())


POSE = ("x_c", "y_c", "z_c", "gamma", "beta", "alpha")
NOSLIP = Wmr3Reference(
    {"terrain": "bump", "x_c0": 1.0 / 3.0, "y_c0": 0.0, "gamma0": math.pi / 2},
    (-4.0, -4.0, 0.05), (0.0, 0.5, -0.4), 0.05, 10,
    (*POSE, "theta[1]", "theta[2]", "delta[1]", "delta[2]", "phi_3", "theta_dot[1]",
     "f_r.z", "N[1]", "N[2]", "N[3]"),
)
KINEMATICS = Wmr3Reference(
    {"terrain": "lecture", "x_c0": 3.6, "y_c0": 0.73, "gamma0": math.pi / 2},
    (-1.0, -0.9, 0.02), h=0.1, n=10, outputs=(*POSE, "theta[3]", "phi_3"),
)
TORQUE = Wmr3Reference({"a[1]": -2.4, "a[2]": -4.0, "a[3]": 0.0, "b[1]": 0.1, "b[2]": 0.0,
                        "b[3]": -0.08}, h=0.05, n=20, outputs=("tau[1]", "tau[2]", "tau[3]"))
REFERENCES = {"WMR3NoSlip": NOSLIP, "WMR3Kinematics": KINEMATICS, "TorqueProfile": TORQUE}


def ref_noslip(r: Wmr3Reference) -> np.ndarray:
    g, inertia = WMR3Geometry(), WMR3Inertia()
    ter = load_terrain(r.params["terrain"])
    x0 = consistent_state(g, ter, r.params["x_c0"], r.params["y_c0"], r.params["gamma0"])
    a, b = np.array(r.a), np.array(r.b)
    run = simulate_dynamics(g, ter, inertia, x0, lambda t, X: a + b * t, r.n * r.h,
                            n_out=r.n + 1, stop_load=None)
    X = run.X
    cols = [*X[:, 0:8].T, X[:, 9], X[:, 10], X[:, 11], X[:, 27], run.f_r[:, 2],
            *run.normal_load.T]
    return np.column_stack(cols)


def ref_kinematics(r: Wmr3Reference) -> np.ndarray:
    g = WMR3Geometry()
    ter = load_terrain(r.params["terrain"])
    x0 = consistent_state(g, ter, r.params["x_c0"], r.params["y_c0"], r.params["gamma0"])
    run = simulate_direct_kinematics(g, ter, x0, r.a, r.n * r.h, n_out=r.n + 1)
    return np.column_stack([*run.x[:, 0:6].T, run.x[:, 8], run.x[:, 11]])


def ref_torque(r: Wmr3Reference) -> np.ndarray:
    t = np.arange(r.n + 1) * r.h
    p = r.params
    return np.column_stack([p[f"a[{i}]"] + p[f"b[{i}]"] * t for i in (1, 2, 3)])


FUNCTIONS = {"WMR3NoSlip": ref_noslip, "WMR3Kinematics": ref_kinematics,
             "TorqueProfile": ref_torque}


def main() -> None:
    for name, r in REFERENCES.items():
        vals = FUNCTIONS[name](r)
        t = np.arange(r.n + 1) * r.h
        path = ROOT / "fmus" / name / "reference.csv"
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(",".join(("time", *r.outputs)) + "\n")
            for k in range(len(t)):
                fh.write(",".join(repr(float(v)) for v in (t[k], *vals[k])) + "\n")
        print(f"wrote {path.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
