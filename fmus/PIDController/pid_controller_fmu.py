"""PIDController FMU: Cartesian PID with the power-consistent torque map tau = [R]^-T F_body.

Thin wrapper of :func:`wmr_models.controllers.pid_torques` (see README.md).
"""

from wmr_fmi_tools.experiments import OMNI3_FLAT
from wmr_fmi_tools.faces import CONTROLLER_INPUTS, IntegralErrorController
from wmr_models import controllers as ctl

#: the PID law does not use the reference acceleration
PID_DEPS = tuple(n for n in CONTROLLER_INPUTS if n not in ("ax_ref", "ay_ref", "psi_ddot_ref"))


class PIDController(IntegralErrorController):
    author = "wmr-fmi"
    description = "Cartesian PID controller of the omni robot, torques tau = [R]^-T F"
    default_experiment = OMNI3_FLAT  # wmr_fmi_tools.experiments
    INERTIA = False
    TORQUE_DEPENDS = PID_DEPS

    def _torques(self, ref_pose, ref_vel, ref_acc, pose, vel):
        return ctl.pid_torques(self._robot, self._gains, ref_pose, ref_vel, pose, vel,
                               self._integral)
