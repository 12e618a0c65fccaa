"""The import every FMU wrapper uses: ``from wmr_fmu_base import WmrSlave``.

A top-level module of the project and of each FMU's ``resources/`` (the
builder bundles it with :mod:`wmr_fmi_tools`); it only re-exports the base
class (:mod:`wmr_fmi_tools.slave`) and the shared faces
(:mod:`wmr_fmi_tools.faces`). It first checks the host's packages every FMU
imports (:mod:`wmr_fmi_tools.requirements`), so that a missing numpy, scipy or
pythonfmu fails the instantiation with a message naming it and the fix.
"""

from wmr_fmi_tools.requirements import BASE, require

require(BASE, "wmr-fmi FMU")

from wmr_fmi_tools.faces import (  # noqa: E402 - after the check of the host's packages
    CONTROLLER_INPUTS,
    CONTROLLER_MEASURED,
    CONTROLLER_OUTPUTS,
    CONTROLLER_REFS,
    LECTURE_ROBOT,
    MEASURED_SIGNALS,
    REFERENCE_SIGNALS,
    ControllerSlave,
    IntegralErrorController,
    Var,
    controller_inputs_face,
    controller_measured,
    declare_controller_inputs,
    declare_face,
    declare_gains,
    declare_robot_parameters,
    declare_terrain,
    declare_wmr3_geometry,
    declare_wmr3_inertia,
    declare_wmr3_joints,
    declare_wmr3_net_load,
    declare_wmr3_pose,
    declare_wmr3_robot,
    declare_wmr3_torques,
    declare_wmr3_wheel_points,
    gains_face,
    gains_from_parameters,
    reference_outputs,
    robot_face,
    robot_from_parameters,
    terrain_from_parameters,
    torque_outputs,
    wheel_layout_face,
    wmr3_geometry_from_parameters,
    wmr3_inertia_from_parameters,
    wmr3_pose_outputs,
    wmr3_robot_from_parameters,
)
from wmr_fmi_tools.modeldesc import UNIT_DEFINITIONS  # noqa: E402
from wmr_fmi_tools.slave import VarSpec, WmrSlave  # noqa: E402

__all__ = [
    "CONTROLLER_INPUTS", "CONTROLLER_MEASURED", "CONTROLLER_OUTPUTS", "CONTROLLER_REFS",
    "LECTURE_ROBOT", "MEASURED_SIGNALS", "REFERENCE_SIGNALS", "UNIT_DEFINITIONS",
    "ControllerSlave", "IntegralErrorController", "Var", "VarSpec", "WmrSlave",
    "controller_inputs_face", "controller_measured", "declare_controller_inputs",
    "declare_face", "declare_gains", "declare_robot_parameters", "gains_face",
    "gains_from_parameters", "reference_outputs", "robot_face", "robot_from_parameters",
    "torque_outputs", "wheel_layout_face", "declare_terrain", "declare_wmr3_geometry",
    "terrain_from_parameters", "wmr3_geometry_from_parameters", "declare_wmr3_inertia",
    "declare_wmr3_torques", "wmr3_inertia_from_parameters", "declare_wmr3_joints",
    "declare_wmr3_net_load", "declare_wmr3_pose", "declare_wmr3_robot",
    "declare_wmr3_wheel_points", "wmr3_pose_outputs", "wmr3_robot_from_parameters",
]
