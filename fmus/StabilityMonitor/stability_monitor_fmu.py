"""StabilityMonitor FMU: force-angle tip-over measure (Papadopoulos & Rey 1996).

Thin wrapper of :func:`wmr_models.stability.force_angle_measure` (in its
three-contact scalar form :func:`wmr_models.stability.force_angle_3`; see README.md).
"""

from wmr_fmi_tools.experiments import OMNI3_FLAT
from wmr_fmi_tools.faces import LECTURE_ROBOT
from wmr_fmi_tools.slave import WmrSlave
from wmr_models.constants import G_EARTH
from wmr_models.stability import force_angle_3

XYZ = "xyz"
CONTACTS = tuple(tuple(f"contact[{i}].{c}" for c in XYZ) for i in range(1, 4))
COM, F_R, N_R = (tuple(f"{v}.{c}" for c in XYZ) for v in ("com", "f_r", "n_r"))
THETA = tuple(f"theta[{i}]" for i in range(1, 4))


class StabilityMonitor(WmrSlave):
    author = "wmr-fmi"
    description = "Force-angle tip-over stability measure of a three-point support"
    default_experiment = OMNI3_FLAT  # wmr_fmi_tools.experiments

    def _declare(self):
        self.parameter("mass", LECTURE_ROBOT.inertia.M_p, "kg", 0.0, 1.0e6,
                       "robot mass (> 0; informational: f_r already carries it)")
        self.parameter("weighted", 0, None, 0, 1,
                       "1: CoM-height weighted measure min(theta_i |d_i|) |f_r| [N.m]",
                       kind="Integer")
        ins = []
        # start values: the lecture's robot at rest on level ground (its wheel positions,
        # LECTURE_ROBOT.geometry.wheel_positions, written to 16 digits: the stored face)
        for i, (px, py) in enumerate(((0.5, 0.0), (-0.25, 0.4330127018922193),
                                      (-0.25, -0.4330127018922193)), start=1):
            for c, v in zip(XYZ, (px, py, 0.0), strict=True):
                self.input(f"contact[{i}].{c}", v, "m", f"support point {i}, {c} in {{0}}")
                ins.append(f"contact[{i}].{c}")
        for c, v in zip(XYZ, (0.0, 0.0, LECTURE_ROBOT.h_com), strict=True):
            self.input(f"com.{c}", v, "m", f"centre of mass, {c} in {{0}}")
            ins.append(f"com.{c}")
        for c, v in zip(XYZ, (0.0, 0.0, -LECTURE_ROBOT.inertia.M_p * G_EARTH), strict=True):
            self.input(f"f_r.{c}", v, "N", f"net force at the CoM, {c}")
            ins.append(f"f_r.{c}")
        for c in XYZ:
            self.input(f"n_r.{c}", 0.0, "N.m", f"net moment about the CoM, {c}")
            ins.append(f"n_r.{c}")
        ins = tuple(ins)
        for i in range(1, 4):
            self.output(f"theta[{i}]", "rad", ins,
                        f"force angle about tip-over axis {i} (contact {i} to {i % 3 + 1})")
        self.output("xi", "N", ins, "overall measure min(theta_i) |f_r| (weighted: N.m)")
        self.output("critical_axis", None, ins, "1-based axis with the least margin",
                    kind="Integer")
        self.output("tipover", None, ins, "true when xi <= 0", kind="Boolean")

    def _build(self):
        if not self.p("mass") > 0.0:
            raise ValueError(f"parameter mass [kg] = {self.p('mass')!r} is not allowed; "
                             "it must be > 0")

    def _outputs(self):
        v = self._val
        vals = [tuple(v[n] for n in names) for names in (*CONTACTS, COM, F_R, N_R)]
        theta, xi, critical, tipover = force_angle_3(
            vals[:3], vals[3], vals[4], vals[5], weighted=bool(v["weighted"]))
        out = dict(zip(THETA, theta, strict=True))
        out["xi"] = xi
        out["critical_axis"] = critical + 1
        out["tipover"] = tipover
        return out
