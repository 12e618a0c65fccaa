"""ComputedTorqueController FMU: the lecture's model-based law tau = [R]^-T ([M*] tau' + beta).

Thin wrapper of :func:`wmr_models.controllers.computed_torque` (see README.md).
"""

from wmr_fmu_base import ControllerSlave

from wmr_models import controllers as ctl


class ComputedTorqueController(ControllerSlave):
    author = "wmr-fmi"
    description = "Computed-torque (model-based) controller of the omni robot (ideal rolling)"

    def _torques(self, ref_pose, ref_vel, ref_acc, pose, vel):
        return ctl.computed_torque(self._robot, self._gains, ref_pose, ref_vel, ref_acc, pose,
                                   vel)
