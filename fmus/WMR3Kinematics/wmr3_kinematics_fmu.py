"""WMR3Kinematics FMU: direct kinematics of the three-wheeled torus robot on uneven terrain.

Thin wrapper of :func:`wmr_models.wmr3.stepping.advance_kinematics` and
:func:`wmr_models.wmr3.contact_points` (see README.md).
"""

from wmr_fmi_tools.faces import (
    declare_wmr3_pose,
    declare_wmr3_robot,
    declare_wmr3_wheel_points,
    wmr3_pose_outputs,
    wmr3_robot_from_parameters,
)
from wmr_fmi_tools.slave import WmrSlave
from wmr_models.wmr3 import IX, consistent_state
from wmr_models.wmr3.outputs import kinematic_outputs
from wmr_models.wmr3.stepping import advance_kinematics, check_on_terrain

XYZ = "xyz"
RATES = ("theta_dot[1]", "theta_dot[2]", "phi_3_dot")


class WMR3Kinematics(WmrSlave):
    author = "wmr-fmi"
    description = "Three-wheeled torus robot on uneven terrain, direct kinematics (lecture 3)"
    STATE = ("_x",)

    def _declare(self):
        declare_wmr3_robot(self, inertia=False)
        self.parameter("edge_margin", 0.05, "m", 0.0, 100.0,
                       "fail a step this close to a terrain edge")
        self.parameter("rtol", 1.0e-10, "1", 1.0e-14, 1.0e-2, "relative tolerance (step solver)")
        self.parameter("atol", 1.0e-12, "1", 1.0e-16, 1.0, "absolute tolerance (step solver)")
        self.input("theta_dot[1]", 0.0, "rad/s", "rear wheel 1 rotation rate")
        self.input("theta_dot[2]", 0.0, "rad/s", "rear wheel 2 rotation rate")
        self.input("phi_3_dot", 0.0, "rad/s", "front steering rate")
        declare_wmr3_pose(self)
        out = self.output
        for i in range(1, 4):
            out(f"theta[{i}]", "rad", (), f"wheel {i} rotation (state)")
        out("theta_dot[3]", "rad/s", RATES, "front wheel rotation rate (from the constraints)")
        out("delta[1]", "rad", (), "lateral tilt of rear wheel 1 (state)")
        out("delta[2]", "rad", (), "lateral tilt of rear wheel 2 (state)")
        out("phi_3", "rad", (), "front steering angle (state)")
        declare_wmr3_wheel_points(self)
        out("holonomic_residual", "m", (), "largest holonomic-constraint residual")

    def _build(self):
        self._geom, self._ground = wmr3_robot_from_parameters(self, inertia=False)

    def _initial_state(self):
        self._x = consistent_state(self._geom, self._ground, self.p("x_c0"), self.p("y_c0"),
                                   self.p("gamma0"))

    def _outputs(self):
        k = kinematic_outputs(self._geom, self._ground, self._x,
                              [self.p(n) for n in RATES])
        x = self._x
        out = wmr3_pose_outputs(x)
        for i in range(3):
            out[f"theta[{i + 1}]"] = float(x[IX.theta][i])
            for j, c in enumerate(XYZ):
                out[f"contact[{i + 1}].{c}"] = float(k.contacts[i, j])
                out[f"centre[{i + 1}].{c}"] = float(k.centres[i, j])
        out["theta_dot[3]"] = float(k.xdot[IX.theta][2])
        out["delta[1]"], out["delta[2]"] = (float(v) for v in x[IX.delta])
        out["phi_3"] = float(x[IX.phi3])
        out["holonomic_residual"] = k.holonomic_residual
        return out

    def _advance(self, t, h):
        check_on_terrain(self._ground, self._x, self.p("edge_margin"))
        self._x = advance_kinematics(self._geom, self._ground, t, self._x, h,
                                     [self.p(n) for n in RATES], self.p("rtol"),
                                     self.p("atol"))
