"""Values and FMUs given on top of a system's own: a scenario's ``[parameters]`` and
``[swap]``, ``--set`` and ``--swap`` (:mod:`cosim.scenario`, :mod:`cosim.cli`).

A name with a dot is ``INSTANCE.VARIABLE``; one without names a system parameter
(:meth:`cosim.system.System.set_system_parameter`: every variable it binds gets the
value). A variable bound to a system parameter cannot be set on its own.
"""

from __future__ import annotations

import math
from pathlib import Path

from .errors import CosimError, ScenarioError
from .system import System, Value


def parse_assignment(text: str, what: str) -> tuple[str, str]:
    key, sep, value = text.partition("=")
    if not sep or not key.strip():
        raise ScenarioError(f"{what} {text!r} is not of the form NAME=VALUE")
    return key.strip(), value.strip()


def apply_overrides(system: System, parameters: dict[str, Value], swap: dict[str, Path]) -> None:
    """Swap FMUs and set ``instance.variable`` and system parameter (``NAME``) values on
    ``system``."""
    for inst, fmu in swap.items():
        if not Path(fmu).is_file():
            raise ScenarioError(f"swap {inst}: FMU {fmu} does not exist or is not a file")
        if inst not in system.instances:
            raise ScenarioError(f"swap {inst}: no instance named {inst!r} in {system.name} "
                                f"(have {', '.join(sorted(system.instances))})")
        system.swap(inst, fmu)
    for key, value in parameters.items():
        inst, dot, var = key.partition(".")
        if isinstance(value, float) and math.isnan(value):
            raise ScenarioError(f"parameter {key} = nan is not a value")
        if not dot:
            try:
                system.set_system_parameter(key, value)
            except CosimError as e:
                raise ScenarioError(f"parameter {key!r}: {e}") from None
            continue
        if not var or not inst:
            raise ScenarioError(f"parameter {key!r} is not of the form INSTANCE.VARIABLE")
        if inst not in system.instances:
            raise ScenarioError(f"parameter {key}: no instance named {inst!r} in "
                                f"{system.name} (have {', '.join(sorted(system.instances))})")
        try:
            system.set_parameter(inst, var, value)
        except CosimError as e:
            raise ScenarioError(f"parameter {key}: {e}") from None
