"""ComputedTorqueController FMU: the lecture's model-based law tau = [R]^-T ([M*] tau' + beta).

Thin wrapper of :func:`wmr_models.controllers.computed_torque` (see README.md).
"""

from wmr_fmu_base import (
    WmrSlave,
    controller_measured,
    declare_controller_inputs,
    declare_face,
    declare_gains,
    declare_robot_parameters,
    gains_from_parameters,
    robot_from_parameters,
    torque_outputs,
)

from wmr_models import controllers as ctl


class ComputedTorqueController(WmrSlave):
    author = "wmr-fmi"
    description = "Computed-torque (model-based) controller of the omni robot (ideal rolling)"

    def _declare(self):
        declare_gains(self)
        declare_robot_parameters(self, inertia=True)
        declare_controller_inputs(self)
        declare_face(self, torque_outputs())

    def _build(self):
        self._robot = robot_from_parameters(self)
        self._gains = gains_from_parameters(self)

    def _outputs(self):
        ref_pose, ref_vel, ref_acc, pose, vel = controller_measured(self)
        tau = ctl.computed_torque(self._robot, self._gains, ref_pose, ref_vel, ref_acc, pose, vel)
        return {f"tau[{i + 1}]": float(tau[i]) for i in range(3)}
