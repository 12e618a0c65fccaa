"""PIDController FMU: Cartesian PID with the power-consistent torque map tau = [R]^-T F_body.

Thin wrapper of :func:`wmr_models.controllers.pid_torques` (see README.md).
"""

from wmr_fmu_base import (
    CONTROLLER_INPUTS,
    IntegralErrorController,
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

#: the PID law does not use the reference acceleration
PID_DEPS = tuple(n for n in CONTROLLER_INPUTS if n not in ("ax_ref", "ay_ref", "psi_ddot_ref"))


class PIDController(IntegralErrorController):
    author = "wmr-fmi"
    description = "Cartesian PID controller of the omni robot, torques tau = [R]^-T F"

    def _declare(self):
        declare_gains(self)
        declare_robot_parameters(self, inertia=False)
        declare_controller_inputs(self)
        declare_face(self, torque_outputs(PID_DEPS))

    def _build(self):
        self._robot = robot_from_parameters(self)
        self._gains = gains_from_parameters(self)

    def _outputs(self):
        ref_pose, ref_vel, _, pose, vel = controller_measured(self)
        tau = ctl.pid_torques(self._robot, self._gains, ref_pose, ref_vel, pose, vel,
                              self._integral)
        return {f"tau[{i + 1}]": float(tau[i]) for i in range(3)}
