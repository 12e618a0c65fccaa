"""The import every FMU wrapper uses: ``from wmr_fmu_base import WmrSlave``.

A top-level module of the project and of each FMU's ``resources/`` (the
builder bundles it with :mod:`wmr_fmi_tools`); it only re-exports the base
class (:mod:`wmr_fmi_tools.slave`) and the shared faces
(:mod:`wmr_fmi_tools.faces`).
"""

from wmr_fmi_tools.faces import (
    CONTROLLER_INPUTS,
    CONTROLLER_MEASURED,
    CONTROLLER_REFS,
    IntegralErrorController,
    controller_measured,
    declare_controller_inputs,
    declare_gains,
    declare_robot_parameters,
    gains_from_parameters,
    robot_from_parameters,
)
from wmr_fmi_tools.modeldesc import UNIT_DEFINITIONS
from wmr_fmi_tools.slave import VarSpec, WmrSlave

__all__ = [
    "CONTROLLER_INPUTS", "CONTROLLER_MEASURED", "CONTROLLER_REFS", "IntegralErrorController",
    "UNIT_DEFINITIONS", "VarSpec", "WmrSlave", "controller_measured",
    "declare_controller_inputs", "declare_gains", "declare_robot_parameters",
    "gains_from_parameters", "robot_from_parameters",
]
