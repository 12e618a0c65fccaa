"""ComputedTorqueController FMU: the lecture's model-based law tau = [R]^-T ([M*] tau' + beta).

Thin wrapper of :func:`wmr_models.controllers.computed_torque` (in its scalar form
:class:`wmr_models.controllers.ScalarComputedTorque`; see README.md).
"""

from wmr_fmi_tools.experiments import OMNI3_FLAT
from wmr_fmi_tools.faces import CONTROLLER_INPUTS, CONTROLLER_OUTPUTS, ControllerSlave
from wmr_models import controllers as ctl


class ComputedTorqueController(ControllerSlave):
    author = "wmr-fmi"
    description = "Computed-torque (model-based) controller of the omni robot (ideal rolling)"
    default_experiment = OMNI3_FLAT  # wmr_fmi_tools.experiments

    def _build(self):
        super()._build()
        self._law = ctl.ScalarComputedTorque(self._robot, self._gains)

    def _torques(self, ref_pose, ref_vel, ref_acc, pose, vel):
        return self._law(ref_pose, ref_vel, ref_acc, pose, vel)

    def _outputs(self):  # the per-step path: the inputs as plain floats, no arrays
        v = [self._val[n] for n in CONTROLLER_INPUTS]
        tau = self._law(v[0:3], v[3:6], v[6:9], v[9:12], v[12:15])
        return dict(zip(CONTROLLER_OUTPUTS, tau, strict=True))
