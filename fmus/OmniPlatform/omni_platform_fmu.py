"""OmniPlatform FMU: the three-omni-wheel platform with wheel slip (lecture's six ODEs).

Thin wrapper of :func:`wmr_models.omni.slip_dynamics` (in its scalar form
:class:`wmr_models.omni_scalar.ScalarSlipDynamics`), integrated over each
communication step with :func:`wmr_models.omni_scalar.rk4_scalar` (inputs held
constant: zero-order hold). See README.md.
"""

from wmr_fmi_tools.experiments import OMNI3_FLAT
from wmr_fmi_tools.faces import declare_robot_parameters, robot_from_parameters
from wmr_fmi_tools.slave import WmrSlave
from wmr_models.constants import G_EARTH
from wmr_models.omni import LECTURE_ROBOT, world_to_body_velocity
from wmr_models.omni_scalar import ScalarSlipDynamics, rk4_scalar

FT = tuple(f"F_t[{i}]" for i in range(1, 4))
OMEGA = tuple(f"omega[{i}]" for i in range(1, 4))
V_ROLL = tuple(f"v_roll[{i}]" for i in range(1, 4))
V_SLIDE = tuple(f"v_slide[{i}]" for i in range(1, 4))
F_R = ("f_r.x", "f_r.y", "f_r.z")
N_R = ("n_r.x", "n_r.y", "n_r.z")


class OmniPlatform(WmrSlave):
    author = "wmr-fmi"
    description = "Three-omni-wheel platform with wheel slip (Balakrishna & Ghosal 1995)"
    default_experiment = OMNI3_FLAT  # wmr_fmi_tools.experiments
    #: state: x, y, psi, body velocity (u, w, psi_dot), wheel spin rates (3)
    STATE = ("_X",)

    def _declare(self):
        declare_robot_parameters(self, inertia=True)
        par = self.parameter
        par("h_com", LECTURE_ROBOT.h_com, "m", 0.0, 100.0,
            "CoM height (informational here: the planar platform does not use it; "
            "TerrainContact's h_com sets the load transfer)")
        for name, unit in (("x0", "m"), ("y0", "m"), ("psi0", "rad"), ("vx0", "m/s"),
                           ("vy0", "m/s"), ("psi_dot0", "rad/s")):
            par(name, 0.0, unit, -1.0e6, 1.0e6, f"initial {name[:-1]} in {{0}}")
        for i in range(1, 4):
            par(f"omega0[{i}]", 0.0, "rad/s", -1.0e6, 1.0e6, f"initial spin rate of wheel {i}")
        par("n_sub", 1, None, 1, 100000, "RK4 sub-steps per communication step (with the "
            "traction Jacobian inputs: the minimum, more where stability needs them)",
            kind="Integer")
        for i in range(1, 4):
            self.input(f"tau[{i}]", 0.0, "N.m", f"torque on wheel {i}")
        for i in range(1, 4):
            self.input(f"F_t[{i}]", 0.0, "N", f"tractive force of wheel {i} along its rolling "
                       "direction")
        for i in range(1, 4):
            self.input(f"dF_t_domega[{i}]", 0.0, "N.s/rad", f"dF_t[{i}]/domega[{i}] at the "
                       "step start (0: F_t held over the step; else linearised, see README)")
        for i in range(1, 4):
            self.input(f"dF_t_dv_roll[{i}]", 0.0, "N.s/m", f"dF_t[{i}]/dv_roll[{i}] at the step "
                       "start")
        self.input("g_plane.x", 0.0, "m/s2", "in-plane gravity x in {0}")
        self.input("g_plane.y", 0.0, "m/s2", "in-plane gravity y in {0}")
        self.input("g_normal", G_EARTH, "m/s2", "gravity into the plane (only enters f_r.z)")
        self.input("F_dist.x", 0.0, "N", "disturbance force x in {0} at the CoM")
        self.input("F_dist.y", 0.0, "N", "disturbance force y in {0} at the CoM")
        self.input("M_dist.z", 0.0, "N.m", "disturbance moment about z")
        for name, unit in (("x", "m"), ("y", "m"), ("psi", "rad"), ("vx", "m/s"),
                           ("vy", "m/s"), ("psi_dot", "rad/s")):
            self.output(name, unit, (), f"{name} in {{0}} (state)")
        # in {0}, M_p a = Rot(psi) r [R]^T F_t + M_p g_plane + F_dist: the Coriolis terms of
        # the body-frame equations cancel, so ax sees only the x components (and ay the y)
        self.output("ax", "m/s2", (*FT, "g_plane.x", "F_dist.x"), "CoM acceleration x in {0}")
        self.output("ay", "m/s2", (*FT, "g_plane.y", "F_dist.y"), "CoM acceleration y in {0}")
        self.output("psi_ddot", "rad/s2", (*FT, "M_dist.z"), "yaw acceleration")
        for i in range(1, 4):
            self.output(f"omega[{i}]", "rad/s", (), f"spin rate of wheel {i} (state)")
        for i in range(1, 4):
            self.output(f"v_roll[{i}]", "m/s", (), f"wheel {i} centre speed along its rolling "
                        "direction")
        for i in range(1, 4):
            self.output(f"v_slide[{i}]", "m/s", (), f"sliding (barrel) speed of wheel {i}")
        # gravity and disturbance cancel in f_r = m g + F_dist - m a (= minus the contact
        # forces), and M_dist in n_r.z = M_dist - I_p psi_ddot: only F_t feeds through
        self.output("f_r.x", "N", FT, "net force at the CoM, x (support reactions excluded)")
        self.output("f_r.y", "N", FT, "net force at the CoM, y (support reactions excluded)")
        self.output("f_r.z", "N", ("g_normal",), "net force at the CoM, z")
        self.output("n_r.x", "N.m", (), "net moment about the CoM, x (0: planar motion)")
        self.output("n_r.y", "N.m", (), "net moment about the CoM, y (0: planar motion)")
        self.output("n_r.z", "N.m", FT, "net moment about the CoM, z")

    def _build(self):
        self._robot = robot_from_parameters(self, h_com=self.p("h_com"))
        self._dyn = ScalarSlipDynamics(self._robot)

    def _initial_state(self):
        psi0 = self.p("psi0")
        nu0 = world_to_body_velocity(psi0, (self.p("vx0"), self.p("vy0"), self.p("psi_dot0")))
        self._X = [self.p("x0"), self.p("y0"), psi0, *(float(v) for v in nu0),
                   *(float(v) for v in self.vec("omega0[{}]"))]

    def _inputs(self):
        p = self._val
        return ((p["tau[1]"], p["tau[2]"], p["tau[3]"]), (p["F_t[1]"], p["F_t[2]"], p["F_t[3]"]),
                (p["g_plane.x"], p["g_plane.y"]), (p["F_dist.x"], p["F_dist.y"]), p["M_dist.z"])

    def _advance(self, t, h):
        tau, F_t, g_plane, F_dist, M_dist = self._inputs()
        p = self._val
        jw = (p["dF_t_domega[1]"], p["dF_t_domega[2]"], p["dF_t_domega[3]"])
        jv = (p["dF_t_dv_roll[1]"], p["dF_t_dv_roll[2]"], p["dF_t_dv_roll[3]"])
        dyn, n = self._dyn, int(self.p("n_sub"))
        if any(jw) or any(jv):  # F_t linearised about the step start (interface Jacobian)
            n = dyn.stable_substeps(h, jw, jv, n)  # n_sub is then the minimum
            self._X = dyn.rk4_linearised(self._X, h, n, tau, F_t, jw, jv, g_plane, F_dist, M_dist)
        else:  # zero-order hold of F_t
            rate = lambda X: dyn.state_rate(X, tau, F_t, g_plane, F_dist, M_dist)  # noqa: E731
            self._X = rk4_scalar(rate, self._X, h, n)

    def _outputs(self):
        X, dyn = self._X, self._dyn
        psi, nu = X[2], (X[3], X[4], X[5])
        tau, F_t, g_plane, F_dist, M_dist = self._inputs()
        nu_dot, _ = dyn.rhs(psi, nu, tau, F_t, g_plane, F_dist, M_dist)
        vel = dyn.world_velocity(psi, nu)
        acc = dyn.world_acceleration(psi, nu, nu_dot)
        f_r, n_r = dyn.net_force_moment(acc, g_plane, self.p("g_normal"), F_dist, M_dist)
        out = {"x": X[0], "y": X[1], "psi": psi, "vx": vel[0], "vy": vel[1], "psi_dot": vel[2],
               "ax": acc[0], "ay": acc[1], "psi_ddot": acc[2]}
        for k in range(3):
            out[F_R[k]] = f_r[k]
            out[N_R[k]] = n_r[k]
        v_roll, v_slide = dyn.rolling_speeds(nu), dyn.sliding_speeds(nu)
        for i in range(3):
            out[OMEGA[i]] = X[6 + i]
            out[V_ROLL[i]] = v_roll[i]
            out[V_SLIDE[i]] = v_slide[i]
        return out
