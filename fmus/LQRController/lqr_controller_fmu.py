"""LQRController FMU: LQR on the ideal-rolling model plus computed-torque feed-forward.

Thin wrapper of :func:`wmr_models.controllers.lqr_torques` (see README.md).
"""

from dataclasses import fields

from wmr_fmi_tools.experiments import OMNI3_FLAT
from wmr_fmi_tools.faces import IntegralErrorController, robot_from_parameters
from wmr_models import controllers as ctl

#: the LQR weights' defaults: the library's record (ctl.LQRDesign)
_WEIGHTS = {f.name: f.default for f in fields(ctl.LQRDesign) if f.name.startswith(("q_", "r_"))}


class LQRController(IntegralErrorController):
    author = "wmr-fmi"
    description = "LQR controller of the omni robot (ideal-rolling design, feed-forward)"
    default_experiment = OMNI3_FLAT  # wmr_fmi_tools.experiments
    REQUIRES = ("control",)  # python-control's lqr designs the gain (LQRDesign)

    def _declare_parameters(self):
        par = self.parameter
        par("q_int", _WEIGHTS["q_int"], "1", 0.0, 1.0e12, "LQR weight on the integral of the error")
        par("q_pos", _WEIGHTS["q_pos"], "1", 0.0, 1.0e12, "LQR weight on the pose error")
        par("q_vel", _WEIGHTS["q_vel"], "1", 0.0, 1.0e12, "LQR weight on the velocity error")
        par("r_tau", _WEIGHTS["r_tau"], "1", 0.0, 1.0e12, "LQR weight on the torques (> 0)")

    def _build(self):
        self._design = ctl.LQRDesign(robot_from_parameters(self), q_int=self.p("q_int"),
                                     q_pos=self.p("q_pos"), q_vel=self.p("q_vel"),
                                     r_tau=self.p("r_tau"), tau_max=self.p("tau_max"))

    def _torques(self, ref_pose, ref_vel, ref_acc, pose, vel):
        return ctl.lqr_torques(self._design, ref_pose, ref_vel, ref_acc, pose, vel,
                               self._integral)
