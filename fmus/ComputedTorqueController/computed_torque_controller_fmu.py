"""ComputedTorqueController FMU: the lecture's model-based law tau = [R]^-T ([M*] tau' + beta).

Thin wrapper of :func:`wmr_models.controllers.computed_torque` (in its scalar form
:class:`wmr_models.controllers.ScalarComputedTorque`; see README.md).
"""

from wmr_fmu_base import (
    CONTROLLER_INPUTS,
    WmrSlave,
    declare_controller_inputs,
    declare_gains,
    declare_robot_parameters,
    gains_from_parameters,
    robot_from_parameters,
)

from wmr_models import controllers as ctl

TAU = ("tau[1]", "tau[2]", "tau[3]")


class ComputedTorqueController(WmrSlave):
    author = "wmr-fmi"
    description = "Computed-torque (model-based) controller of the omni robot (ideal rolling)"

    def _declare(self):
        declare_gains(self)
        declare_robot_parameters(self, inertia=True)
        declare_controller_inputs(self)
        for i in range(1, 4):
            self.output(f"tau[{i}]", "N.m", CONTROLLER_INPUTS, f"torque on wheel {i}")

    def _build(self):
        self._robot = robot_from_parameters(self)
        self._gains = gains_from_parameters(self)
        self._law = ctl.ScalarComputedTorque(self._robot, self._gains)

    def _outputs(self):
        v = [self._val[n] for n in CONTROLLER_INPUTS]
        tau = self._law(v[0:3], v[3:6], v[6:9], v[9:12], v[12:15])
        return dict(zip(TAU, tau, strict=True))
