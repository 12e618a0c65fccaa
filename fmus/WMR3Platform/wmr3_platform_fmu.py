"""WMR3Platform FMU: the three-wheeled robot's bodies without contact constraints.

Thin wrapper of :mod:`wmr_models.wmr3_platform` (platform 6 DOF, rear tilts
with springs and dampers, steering, three wheel spins), driven by the torques
and the contact forces F_c[i] at the points p[i] (see README.md).
"""

import numpy as np

from wmr_fmi_tools.experiments import WMR3_COMPLIANT
from wmr_fmi_tools.faces import (
    declare_wmr3_joints,
    declare_wmr3_net_load,
    declare_wmr3_pose,
    declare_wmr3_robot,
    declare_wmr3_torques,
    wmr3_pose_outputs,
    wmr3_robot_from_parameters,
)
from wmr_fmi_tools.slave import WmrSlave
from wmr_models.compliant_contact import ContactLaw
from wmr_models.wmr3_compliant import CompliantModel, compliant_equilibrium
from wmr_models.wmr3_platform import evaluate_platform, initial_platform_state, step

XYZ = "xyz"
TAU = ("tau[1]", "tau[2]", "tau[3]")
LOADS = TAU + tuple(f"{v}[{i}].{c}" for v in ("F_c", "p") for i in (1, 2, 3) for c in XYZ)


class WMR3Platform(WmrSlave):
    author = "wmr-fmi"
    default_experiment = WMR3_COMPLIANT  # wmr_fmi_tools.experiments
    description = "Three-wheeled torus robot bodies (no contact constraints), contact forces in"
    STATE = ("_X",)

    def _declare(self):
        declare_wmr3_robot(self)
        par = self.parameter
        par("n_sub", 1, None, 1, 10000, "RK4 sub-steps per communication step", kind="Integer")
        declare_wmr3_torques(self)
        for i in range(1, 4):
            for c in XYZ:
                self.input(f"F_c[{i}].{c}", 0.0, "N", f"contact force on wheel {i}, {c} in {{0}}")
        for i in range(1, 4):
            for c in XYZ:
                self.input(f"p[{i}].{c}", 0.0, "m", f"point where F_c[{i}] acts, {c} in {{0}}")
        declare_wmr3_pose(self)
        declare_wmr3_joints(self)
        out = self.output
        for name, unit, what in (("c", "m", "centre"), ("axle", "1", "axle direction"),
                                 ("v_c", "m/s", "centre velocity"),
                                 ("w", "rad/s", "angular velocity")):
            for i in range(1, 4):
                for c in XYZ:
                    out(f"{name}[{i}].{c}", unit, (), f"wheel {i} {what}, {c} in {{0}} (state)")
        declare_wmr3_net_load(self, LOADS)
        par("start_on_springs", 1, None, 0, 1, "1: start at rest in static equilibrium on the "
            "contact springs (wmr3_compliant.compliant_equilibrium with k_n); 0: wheels touching "
            "(gap 0)", kind="Integer")
        par("k_n", 1.0e5, "N/m", 1e-6, 1e12, "contact stiffness of the start on the springs "
            "(set it to TorusContact's k_n)")

    def _build(self):
        self._geom, self._ground, self._inertia = wmr3_robot_from_parameters(self)

    def _initial_state(self):
        pose = (self.p("x_c0"), self.p("y_c0"), self.p("gamma0"))
        if self.p("start_on_springs"):
            model = CompliantModel(self._geom, self._inertia, ContactLaw(k_n=self.p("k_n")))
            self._X = compliant_equilibrium(model, self._ground, *pose)
        else:
            self._X = initial_platform_state(self._geom, self._ground, *pose)

    def _loads(self):
        F = np.array([[self.p(f"F_c[{i}].{c}") for c in XYZ] for i in (1, 2, 3)])
        P = np.array([[self.p(f"p[{i}].{c}") for c in XYZ] for i in (1, 2, 3)])
        return self.vec("tau[{}]"), F, P

    def _outputs(self):
        X = self._X
        ev = evaluate_platform(self._geom, self._inertia, X, *self._loads())
        out = wmr3_pose_outputs(X)
        wk = ev.wheels
        for i in range(3):
            out[f"theta[{i + 1}]"] = float(X[6 + i])
            out[f"theta_dot[{i + 1}]"] = float(X[18 + i])
            for k, c in enumerate(XYZ):
                out[f"c[{i + 1}].{c}"] = float(wk.centre[i, k])
                out[f"axle[{i + 1}].{c}"] = float(wk.axle[i, k])
                out[f"v_c[{i + 1}].{c}"] = float(wk.v_c[i, k])
                out[f"w[{i + 1}].{c}"] = float(wk.w[i, k])
        out["delta[1]"], out["delta[2]"] = float(X[9]), float(X[10])
        out["phi_3"], out["phi_3_dot"] = float(X[11]), float(X[23])
        for k, c in enumerate(XYZ):
            out[f"com.{c}"] = float(ev.com[k])
            out[f"f_r.{c}"] = float(ev.f_r[k])
            out[f"n_r.{c}"] = float(ev.n_r[k])
        return out

    def _advance(self, t, h):
        self._X = step(self._geom, self._inertia, t, self._X, h, *self._loads(),
                       n_sub=self.p("n_sub"))
