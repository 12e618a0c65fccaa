"""WMR3Platform FMU: the three-wheeled robot's bodies without contact constraints.

Thin wrapper of :mod:`wmr_models.wmr3_platform` (platform 6 DOF, rear tilts
with springs and dampers, steering, three wheel spins), driven by the torques
and the contact forces F_c[i] at the points p[i] (see README.md).
"""

import math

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
from wmr_models.compliant_coupling import (
    WheelInterface,
    interface_start,
    interface_step,
    net_load,
)
from wmr_models.wmr3_compliant import CompliantModel, compliant_equilibrium
from wmr_models.wmr3_platform import evaluate_platform, initial_platform_state, step
from wmr_models.wmr3_platform_fast import PlatformState

XYZ = "xyz"
TAU = ("tau[1]", "tau[2]", "tau[3]")
#: the local contact and traction model of wheel i (compliant_coupling.WheelInterface)
JAC = ("dF_t_domega", "dF_t_dv_roll", "dF_t_dv_lat", "dF_lat_domega", "dF_lat_dv_roll",
       "dF_lat_dv_lat")
LINEAR = (("dN_dgap", "N/m", "TorusContact's dN/dgap on the contact branch (0 on all three "
           "wheels: F_c held over the step; else the linearised coupling, see README)"),
          ("dN_dgap_rate", "N.s/m", "TorusContact's dN/dgap_rate on the contact branch"),
          ("dF_t_domega", "N.s/rad", "WheelTraction dF_t/domega at the step start"),
          ("dF_t_dv_roll", "N.s/m", "WheelTraction dF_t/dv_roll at the step start"),
          ("dF_t_dv_lat", "N.s/m", "WheelTraction dF_t/dv_lat at the step start"),
          ("dF_lat_domega", "N.s/rad", "WheelTraction dF_lat/domega at the step start"),
          ("dF_lat_dv_roll", "N.s/m", "WheelTraction dF_lat/dv_roll at the step start"),
          ("dF_lat_dv_lat", "N.s/m", "WheelTraction dF_lat/dv_lat at the step start"),
          ("dF_t_dN", "1", "WheelTraction dF_t/dN (traction coefficient) at the step start"),
          ("dF_lat_dN", "1", "WheelTraction dF_lat/dN at the step start"),
          ("mu_max", "1", "WheelTraction's largest adhesion coefficient (clip)"),
          ("kappa_xx", "1/m", "TorusContact's ground second fundamental form, xx"),
          ("kappa_xy", "1/m", "TorusContact's ground second fundamental form, xy"),
          ("kappa_yy", "1/m", "TorusContact's ground second fundamental form, yy"))
NORMALS = tuple(f"n[{i}].{c}" for i in (1, 2, 3) for c in XYZ)
LOADS = (TAU + tuple(f"{v}[{i}].{c}" for v in ("F_c", "p") for i in (1, 2, 3) for c in XYZ)
         + NORMALS + tuple(f"{n}[{i}]" for n, _, _ in LINEAR for i in (1, 2, 3)))

#: state outputs: (theta[i], theta_dot[i]), delta[1], delta[2], phi_3, phi_3_dot and their
#: indices in X; the wheels' c, axle, v_c, w names (per output, per wheel)
JOINT_OUT = (tuple(f"theta[{i}]" for i in (1, 2, 3)) + tuple(f"theta_dot[{i}]" for i in (1, 2, 3))
             + ("delta[1]", "delta[2]", "phi_3", "phi_3_dot"))
JOINT_IDX = (6, 7, 8, 18, 19, 20, 9, 10, 11, 23)
WHEEL_OUT = tuple(tuple(tuple(f"{v}[{i}].{c}" for c in XYZ) for i in (1, 2, 3))
                  for v in ("c", "axle", "v_c", "w"))

#: per wheel, the coupling's inputs in the order _interfaces reads them: n, dN_dgap,
#: dN_dgap_rate, mu_max, p, the traction partials (JAC), dF_t_dN, dF_lat_dN, kappa_*
WHEEL_IN = tuple(tuple(f"n[{i}].{c}" for c in XYZ)
                 + (f"dN_dgap[{i}]", f"dN_dgap_rate[{i}]", f"mu_max[{i}]")
                 + tuple(f"p[{i}].{c}" for c in XYZ) + tuple(f"{j}[{i}]" for j in JAC)
                 + (f"dF_t_dN[{i}]", f"dF_lat_dN[{i}]", f"kappa_xx[{i}]", f"kappa_xy[{i}]",
                    f"kappa_yy[{i}]") for i in (1, 2, 3))

NET_LOAD = tuple(f"{v}.{c}" for v in ("f_r", "n_r") for c in XYZ)


class _Lazy(dict):
    """Outputs with a costly part (the net load) computed on the first read of one of it."""

    def __init__(self, values: dict, fill) -> None:
        super().__init__(values)
        self._fill = fill

    def __missing__(self, key: str) -> float:
        if key not in NET_LOAD:
            raise KeyError(key)
        try:
            self.update(self._fill())
        except ValueError:  # a library error: undefined, as WmrSlave's other outputs
            self.update(dict.fromkeys(NET_LOAD, math.nan))
        return self[key]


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
        # appended (the earlier variables keep their value references): the linearised
        # coupling's local model of each wheel, and the bodies' energy
        for i in range(1, 4):
            for c, v in zip(XYZ, (0.0, 0.0, 1.0), strict=True):
                self.input(f"n[{i}].{c}", v, "1", f"ground normal at p[{i}], {c} in {{0}} "
                           "(TorusContact n; the linearised coupling's tangent plane)")
        for name, unit, what in LINEAR:
            for i in range(1, 4):
                self.input(f"{name}[{i}]", 0.0, unit, f"wheel {i}: {what}")
        self.output("energy", "J", (), "kinetic + gravitational + tilt-spring energy of the bodies "
            "(contact springs excluded; state)")

    def _build(self):
        self._geom, self._ground, self._inertia = wmr3_robot_from_parameters(self)

    def _initial_state(self):
        pose = (self.p("x_c0"), self.p("y_c0"), self.p("gamma0"))
        if self.p("start_on_springs"):
            model = CompliantModel(self._geom, self._inertia, ContactLaw(k_n=self.p("k_n")))
            self._X = compliant_equilibrium(model, self._ground, *pose)
        else:
            self._X = initial_platform_state(self._geom, self._ground, *pose)

    def _interfaces(self):
        """The three wheels' local models, None when the coupling is off (all dN_dgap 0)."""
        v = self._val
        if all(v[n] == 0.0 for n in WHEEL_IN[0][3:4] + WHEEL_IN[1][3:4] + WHEEL_IN[2][3:4]):
            return None
        out = []
        for names in WHEEL_IN:
            x = [v[n] for n in names]
            s = math.sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2])
            out.append(WheelInterface(
                (x[6], x[7], x[8]), (x[0] / s, x[1] / s, x[2] / s), x[3], x[4],
                np.array([x[9:12], x[12:15]]), (x[15], x[16]), x[5],
                ((x[17], x[18]), (x[18], x[19]))))
        return tuple(out)

    def _loads(self):
        """(tau, F_c, p): the inputs (the coupling off)."""
        F = np.array([[self.p(f"F_c[{i}].{c}") for c in XYZ] for i in (1, 2, 3)])
        P = np.array([[self.p(f"p[{i}].{c}") for c in XYZ] for i in (1, 2, 3)])
        return self.vec("tau[{}]"), F, P

    def _state(self):
        """The library's PlatformState at the current state (computed once per state)."""
        memo = getattr(self, "_state_memo", None)
        if memo is None or memo[0] is not self._X:
            memo = self._state_memo = (self._X, PlatformState(self._geom, self._inertia, self._X))
        return memo[1]

    def _start(self):
        """The coupling's step start (compliant_coupling.interface_start) at the current
        state and inputs, computed once for the net load and the next step; None when the
        coupling is off."""
        # the outputs' cache is rebuilt after every change of an input or parameter: while
        # it is the same object, so are the inputs
        key = self._cache
        memo = getattr(self, "_start_memo", None)
        if key is None or memo is None or memo[0] is not self._X or memo[1] is not key:
            wheels = self._interfaces()
            start = None if wheels is None else interface_start(
                self._geom, self._inertia, self._X, self.vec("tau[{}]"), wheels, self._state())
            memo = self._start_memo = (self._X, key, wheels, start)
        return memo[2], memo[3]

    def _outputs(self):
        """State outputs now; f_r, n_r (they need the loads) on their first read
        (the exchange reads the state outputs before it sets this step's inputs)."""
        X = self._X
        memo = getattr(self, "_out_memo", None)
        if memo is None or memo[0] is not X:
            memo = self._out_memo = (X, self._state_outputs())
        st = self._state()

        def fill():
            wheels, start = self._start()
            if wheels is not None:
                f_r, n_r = net_load(start)
            else:
                ev = evaluate_platform(self._geom, self._inertia, X, *self._loads(),
                                       st.kinematics(self._geom, self._inertia))
                f_r, n_r = ev.f_r, ev.n_r
            res = {}
            for k, c in enumerate(XYZ):
                res[f"f_r.{c}"] = float(f_r[k])
                res[f"n_r.{c}"] = float(n_r[k])
            return res

        return _Lazy(memo[1], fill)

    def _state_outputs(self):
        """The outputs that depend on the state only."""
        X = self._X
        st = self._state()
        out = wmr3_pose_outputs(X)
        Xl = X.tolist()
        out.update(zip(JOINT_OUT, [Xl[k] for k in JOINT_IDX], strict=True))
        for names, rows in zip(WHEEL_OUT, (st.C, st.a, st.v, st.w), strict=True):
            for i in range(3):
                out.update(zip(names[i], rows[i], strict=True))
        out["energy"] = float(sum(st.energy()))
        com = st.com()
        for k, c in enumerate(XYZ):
            out[f"com.{c}"] = float(com[k])
        return out

    def _advance(self, t, h):
        wheels, start = self._start()
        if wheels is not None:
            self._X = interface_step(self._geom, self._inertia, self._X, h, self.vec("tau[{}]"),
                                     wheels, self.p("n_sub"), start)
            return
        self._X = step(self._geom, self._inertia, t, self._X, h, *self._loads(),
                       n_sub=self.p("n_sub"))
