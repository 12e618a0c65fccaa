"""TerrainContact FMU: normal loads with load transfer on an inclined plane.

Thin wrapper of :func:`wmr_models.omni.normal_loads` (in its scalar form
:class:`wmr_models.omni_scalar.ScalarLoadTransfer`) and :class:`wmr_models.omni.PlaneGravity`
(see README.md).
"""

import math

from wmr_fmi_tools.experiments import OMNI3_FLAT
from wmr_fmi_tools.faces import LECTURE_ROBOT, declare_face, wheel_layout_face
from wmr_fmi_tools.slave import WmrSlave
from wmr_models.omni import OmniGeometry, PlaneGravity
from wmr_models.omni_scalar import ScalarLoadTransfer

#: the plane's defaults: level, standard gravity (the library's record)
_PLANE = PlaneGravity()
#: wheel radius used only to build the contact geometry (contact points do not depend on it)
_R_GEOMETRY = LECTURE_ROBOT.geometry.r
N_NAMES = tuple(f"N[{i}]" for i in range(1, 4))
CX = tuple(f"contact[{i}].x" for i in range(1, 4))
CY = tuple(f"contact[{i}].y" for i in range(1, 4))
CZ = tuple(f"contact[{i}].z" for i in range(1, 4))


class TerrainContact(WmrSlave):
    author = "wmr-fmi"
    description = "Plane terrain: wheel normal loads with load transfer, contact points, gravity"
    default_experiment = OMNI3_FLAT  # wmr_fmi_tools.experiments

    def _declare(self):
        par = self.parameter
        par("slope", _PLANE.slope, "rad", 0.0, math.pi / 2, "plane inclination (in [0, pi/2))")
        par("slope_dir", _PLANE.slope_dir, "rad", -10.0, 10.0,
            "direction in {0} of steepest descent of the plane")
        par("M_total", LECTURE_ROBOT.inertia.M_p, "kg", 0.0, 1.0e6,
            "total mass carried by the wheels (> 0)")
        par("h_com", LECTURE_ROBOT.h_com, "m", 0.0, 100.0, "CoM height above the plane")
        declare_face(self, wheel_layout_face())
        par("g", _PLANE.g, "m/s2", 0.0, 1000.0, "gravitational acceleration (> 0)")
        self.input("x", 0.0, "m", "platform centre (CoM) x in {0}")
        self.input("y", 0.0, "m", "platform centre (CoM) y in {0}")
        self.input("psi", 0.0, "rad", "platform heading")
        self.input("ax", 0.0, "m/s2", "CoM acceleration x in {0}")
        self.input("ay", 0.0, "m/s2", "CoM acceleration y in {0}")
        for i in range(1, 4):
            self.output(f"N[{i}]", "N", ("psi", "ax", "ay"),
                        f"normal load on wheel {i} (negative: the wheel would lift off)")
        for i in range(1, 4):
            self.output(f"contact[{i}].x", "m", ("x", "psi"), f"contact point {i}, x in {{0}}")
            self.output(f"contact[{i}].y", "m", ("y", "psi"), f"contact point {i}, y in {{0}}")
            self.output(f"contact[{i}].z", "m", (), f"contact point {i}, z in {{0}} (on the plane)")
        self.output("com.x", "m", ("x",), "CoM x in {0}")
        self.output("com.y", "m", ("y",), "CoM y in {0}")
        self.output("com.z", "m", (), "CoM height above the plane")
        self.output("g_plane.x", "m/s2", (), "in-plane gravity x in {0}")
        self.output("g_plane.y", "m/s2", (), "in-plane gravity y in {0}")
        self.output("g_normal", "m/s2", (), "gravity component into the plane")

    def _build(self):
        self._gravity = PlaneGravity(self.p("slope"), self.p("slope_dir"), self.p("g"))
        self._geometry = OmniGeometry(r=_R_GEOMETRY, L=tuple(self.vec("L[{}]")),
                                      a=tuple(self.vec("a[{}]")))
        if not self.p("M_total") > 0.0:
            raise ValueError(f"parameter M_total [kg] = {self.p('M_total')!r} is not allowed; "
                             "it must be > 0")
        gx, gy = self._gravity.in_plane
        self._g_out = {"g_plane.x": float(gx), "g_plane.y": float(gy),
                       "g_normal": float(self._gravity.normal)}
        self._loads = ScalarLoadTransfer(self._geometry, self.p("M_total"), self.p("h_com"),
                                         self._gravity)

    def _outputs(self):
        x, y, psi = self.p("x"), self.p("y"), self.p("psi")
        contacts = self._loads.contacts(x, y, psi)
        N = self._loads.loads(psi, self.p("ax"), self.p("ay"))
        out = {}
        for i in range(3):
            out[N_NAMES[i]] = N[i]
            out[CX[i]], out[CY[i]] = contacts[i]
            out[CZ[i]] = 0.0
        out.update(self._g_out)
        out.update({"com.x": x, "com.y": y, "com.z": self.p("h_com")})
        return out
