"""WMR3NoSlip FMU: the three-wheeled torus robot's no-slip dynamics (27 coordinates).

Thin wrapper of :mod:`wmr_models.wmr3.stepping` (integration over a step,
outputs at a communication point) on the terrain of
:func:`wmr_models.terrain.load_terrain` (see README.md).
"""

import numpy as np

from wmr_fmi_tools.experiments import WMR3_NOSLIP
from wmr_fmi_tools.faces import (
    declare_wmr3_joints,
    declare_wmr3_net_load,
    declare_wmr3_pose,
    declare_wmr3_robot,
    declare_wmr3_torques,
    declare_wmr3_wheel_points,
    wmr3_pose_outputs,
    wmr3_robot_from_parameters,
)
from wmr_fmi_tools.slave import WmrSlave
from wmr_models.wmr3 import IX
from wmr_models.wmr3.dynamics import motion
from wmr_models.wmr3.outputs import SLIP_LIMIT, VALID_MU, combine, load_outputs, state_outputs
from wmr_models.wmr3.stepping import CarriedAdvance, advance, check_on_terrain, initial_state

XYZ = "xyz"
WRENCH = tuple(f"F_dist.{c}" for c in XYZ) + tuple(f"M_dist.{c}" for c in XYZ)
LOADED = ("tau[1]", "tau[2]", "tau[3]", *WRENCH)
METHODS = ("DOP853", "RK45")  # step_method 0, 1 (wmr_models.integrate.STEP_METHODS)


class WMR3NoSlip(WmrSlave):
    author = "wmr-fmi"
    description = "Three-wheeled torus robot on uneven terrain, no-slip dynamics (lecture 3)"
    default_experiment = WMR3_NOSLIP  # wmr_fmi_tools.experiments
    STATE = ("_X", "_valid", "_h_next")

    def _declare(self):
        declare_wmr3_robot(self)
        par = self.parameter
        par("mu", VALID_MU, "1", 0.0, 100.0, "friction coefficient for the validity test")
        par("slip_limit", SLIP_LIMIT, "m/s", 0.0, 1.0e3, "largest contact slip speed deemed valid")
        par("edge_margin", 0.05, "m", 0.0, 100.0, "fail a step this close to a terrain edge")
        par("rtol", 1.0e-9, "1", 1.0e-14, 1.0e-2, "relative tolerance of the step solver")
        par("atol", 1.0e-11, "1", 1.0e-16, 1.0, "absolute tolerance of the step solver")
        declare_wmr3_torques(self)
        for i in range(1, 4):
            self.input(f"tau_rate[{i}]", 0.0, "N.m/s",
                       f"d tau_{i}/dt over the step (first-order hold; 0: zero-order hold)")
        for n in WRENCH:
            self.input(n, 0.0, "N" if n[0] == "F" else "N.m",
                       f"disturbance {'force' if n[0] == 'F' else 'moment'} at the CoM, {{0}}")
        declare_wmr3_pose(self)
        declare_wmr3_joints(self)
        declare_wmr3_wheel_points(self)
        out = self.output
        declare_wmr3_net_load(self, LOADED)
        for i in range(1, 4):
            out(f"N[{i}]", "N", LOADED, f"normal load on wheel {i} (negative: pulls)")
        for i in range(1, 4):
            out(f"traction_ratio[{i}]", "1", LOADED, f"|F_t| / |N| at contact {i}")
        out("valid", None, LOADED, "false from the first communication point with a load "
            "<= 0, a traction ratio > mu or slip > slip_limit", kind="Boolean")
        out("holonomic_residual", "m", (), "largest holonomic-constraint residual")
        out("max_slip_speed", "m/s", (), "largest contact slip speed (independent check)")
        # declared last: the value references of the variables above stay as they were
        self.parameter("carry_solver", 0, None, 0, 1, "1: carry the DOP853 run across "
                       "communication steps while the inputs continue the torque profile (no "
                       "restart per step; wmr_models.wmr3.stepping.CarriedAdvance); 0: restart "
                       "it at every step", kind="Integer")
        self.parameter("step_method", 0, None, 0, 1, "step solver: 0 DOP853 (order 8, the "
                       "monolithic cases'), 1 RK45 (Dormand-Prince 5(4): fewer right-hand sides "
                       "at loose rtol)", kind="Integer")

    def _build(self):
        self._geom, self._ground, self._inertia = wmr3_robot_from_parameters(self)
        self._carried = CarriedAdvance(self._geom, self._ground, self._inertia)

    def _initial_state(self):
        self._X = initial_state(self._geom, self._ground, self.p("x_c0"), self.p("y_c0"),
                                self.p("gamma0"))
        self._valid = True
        self._h_next = 0.0  # no proposal yet: the solver chooses its first step

    def _get_fmu_state(self):
        # a saved state restarts the carried run at the next step, so that a rollback to
        # it reproduces the step bit for bit (the run itself is not part of the state)
        carried = getattr(self, "_carried", None)
        if carried is not None:
            carried.reset()
        return super()._get_fmu_state()

    def _wrench(self):
        w = np.array([self.p(n) for n in WRENCH])
        return w[:3], w[3:]

    def _state_part(self):
        """State-only outputs, computed once per state (a master reads them before it
        sets this step's inputs; the load outputs wait for the inputs)."""
        key = self._X.tobytes()
        if getattr(self, "_memo_key", None) != key:
            self._motion = None
            self._motion = motion(self._geom, self._ground, self._inertia, self._X)
            st = state_outputs(self._geom, self._ground, self._inertia, self._X, self._motion)
            self._memo = (st, self._state_dict(st))
            self._memo_key = key
        return self._memo

    def _state_dict(self, st):
        X, xd = self._X, st.xdot
        out = wmr3_pose_outputs(X)
        for i in range(3):
            out[f"theta[{i + 1}]"] = float(X[IX.theta][i])
            out[f"theta_dot[{i + 1}]"] = float(xd[IX.theta][i])
            for k, c in enumerate(XYZ):
                out[f"contact[{i + 1}].{c}"] = float(st.contacts[i, k])
                out[f"centre[{i + 1}].{c}"] = float(st.centres[i, k])
        out["delta[1]"], out["delta[2]"] = (float(v) for v in X[IX.delta])
        out["phi_3"], out["phi_3_dot"] = float(X[IX.phi3]), float(xd[IX.phi3])
        for k, c in enumerate(XYZ):
            out[f"com.{c}"] = float(st.com[k])
        out["holonomic_residual"] = st.holonomic_residual
        out["max_slip_speed"] = float(np.max(np.linalg.norm(st.slip, axis=1)))
        return out

    def _get_output(self, name):
        if self._cache is None and self._initialized and not self._specs[name].depends:
            try:
                return self._state_part()[1][name]
            except ValueError:
                pass  # the full evaluation below reports it (NaN outputs, discard)
        return super()._get_output(name)

    def _outputs(self):
        st, out = self._state_part()
        tau = self.vec("tau[{}]")
        F, M = self._wrench()
        ld = load_outputs(self._geom, self._ground, self._inertia, self._time, self._X,
                          lambda t, X: tau, lambda t, X: (F, M), self._motion)
        s = combine(st, ld)
        out = dict(out)
        for i in range(3):
            out[f"N[{i + 1}]"] = float(s.normal_load[i])
            out[f"traction_ratio[{i + 1}]"] = float(s.traction_ratio[i])
        for k, c in enumerate(XYZ):
            out[f"f_r.{c}"] = float(s.f_r[k])
            out[f"n_r.{c}"] = float(s.n_r[k])
        out["valid"] = bool(self._valid and s.valid(self.p("mu"), self.p("slip_limit")))
        return out

    def _advance(self, t, h):
        check_on_terrain(self._ground, self._X, self.p("edge_margin"))
        # latch validity at the communication point the step starts from
        self._valid = bool(self._get_output("valid"))
        method = METHODS[int(self.p("step_method"))]
        if self.p("carry_solver"):
            self._X = self._carried(t, self._X, h, self.vec("tau[{}]"), self.vec("tau_rate[{}]"),
                                    self._wrench(), self.p("rtol"), self.p("atol"), method)
            return
        self._X, self._h_next = advance(
            self._geom, self._ground, self._inertia, t, self._X, h, self.vec("tau[{}]"),
            self.vec("tau_rate[{}]"), self._wrench(), self.p("rtol"), self.p("atol"),
            self._h_next or None, method)
