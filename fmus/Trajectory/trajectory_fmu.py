"""Trajectory FMU: desired pose, velocity and acceleration in {0} as functions of time.

Thin wrapper of :class:`wmr_models.trajectory.Trajectory` (see README.md).
"""

from wmr_fmi_tools.experiments import OMNI3_FLAT
from wmr_fmi_tools.faces import CONTROLLER_REFS, declare_face, reference_outputs
from wmr_fmi_tools.slave import WmrSlave
from wmr_models.trajectory import Trajectory as TrajectoryModel

#: the defaults: the library's record
_D = TrajectoryModel()


class Trajectory(WmrSlave):
    author = "wmr-fmi"
    description = "Reference trajectory: hold, straight line, circle, figure eight"
    default_experiment = OMNI3_FLAT  # wmr_fmi_tools.experiments

    def _declare(self):
        par = self.parameter
        par("shape", int(_D.shape), None, 0, 3, "0 hold, 1 straight line, 2 circle, 3 figure eight",
            kind="Integer")
        par("speed", _D.speed, "m/s", 0.0, 1.0e3, "path speed (figure eight: parameter rate)")
        par("radius", _D.radius, "m", 0.0, 1.0e6, "circle radius / figure-eight half-width (> 0)")
        par("x0", _D.x0, "m", -1.0e6, 1.0e6, "start point x in {0}")
        par("y0", _D.y0, "m", -1.0e6, 1.0e6, "start point y in {0}")
        par("psi0", _D.psi0, "rad", -100.0, 100.0, "heading reference (constant)")
        par("heading", _D.heading, "rad", -100.0, 100.0, "direction of the path at the start")
        par("ramp_time", _D.ramp_time, "s", 0.0, 1.0e6, "smooth speed ramp duration (0: step)")
        declare_face(self, reference_outputs())

    def _build(self):
        self._traj = TrajectoryModel(
            shape=int(self.p("shape")), speed=self.p("speed"), radius=self.p("radius"),
            x0=self.p("x0"), y0=self.p("y0"), psi0=self.p("psi0"), heading=self.p("heading"),
            ramp_time=self.p("ramp_time"))

    def _outputs(self):
        s = self._traj.evaluate(self._time)
        vals = [*s.pose, *s.vel, *s.acc]
        return {name: float(v) for (name, _), v in zip(CONTROLLER_REFS, vals, strict=True)}
