"""A whole system as one FMU: an FMI 2.0 co-simulation container of its FMUs.

:func:`build_container` turns a :class:`cosim.System` (instances, their FMU
files and parameters, connections, step) into one FMU with
fmu-manipulation-toolbox's container (``fmucontainer``, its Python API
:class:`fmu_manipulation_toolbox.assembly.AssemblyNode`): every instance is an
embedded FMU (one FMU file used by several instances is embedded once per
instance), every connection a link, every parameter of the system a start
value of its instance, and the chosen signals are the container's inputs and
outputs. We build from the system rather than from its ``.ssp`` because the
tool's SSP import (alpha) ignores the parameter bindings.

What the container does, read from its runtime (``container.c``, 2.0) and
measured on ``omni3_flat`` (``tests/test_container.py``):

- **Exchange scheme**: fixed step ``h`` (the system's step, also the
  container's ``DefaultExperiment``); each step sets every embedded FMU's
  inputs from the values read after the previous step, steps all of them
  from ``t_n`` (Jacobi, one thread) and then reads all their outputs. That is
  our master's ``jacobi`` with ``exchange="direct"``: a feedthrough output
  read after the step lags its new inputs by one step.
- **Initialization**: the embedded FMUs are initialized in the topological
  order of the links (loops broken where the tool says); on ``omni3_flat``
  this equals our ``init_passes=2`` to the last bit.
- **Exposed outputs** are the values read right after each step. For an
  output that feeds through from its inputs and is connected to nothing
  inside (``StabilityMonitor.xi``), our master records the value after the
  new inputs were set, the container the one before: the container's value
  at ``t_{n+1}`` is ours at ``t_n``.

A pythonfmu FMU inside a container runs in the host's Python: a Python host
(FMPy, libcosimpy) needs nothing more; a non-Python host needs libpython
preloaded and the package path (``python -m wmr_fmi_tools.env``).
"""

from __future__ import annotations

import logging
import shutil
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path

from cosim import CosimWarning, System

from .builder import BuildError
from .modeldesc import patch_fmu

__all__ = ["build_container", "start_value_text"]


def start_value_text(value: object) -> str:
    """A parameter value as the container's text start value (floats exactly: ``repr``)."""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _assembly(system: System, name: str, stage: Path, outputs: Mapping[str, str],
              inputs: Mapping[str, Sequence[str]]):  # noqa: ANN202 - the tool's AssemblyNode
    from fmu_manipulation_toolbox.assembly import AssemblyNode

    step = system.experiment.step_size
    if not step or step <= 0:
        raise BuildError(f"system {system.name}: a container needs a fixed step "
                         f"(experiment.step_size is {step!r})")
    node = AssemblyNode(f"{name}.fmu", step_size=step, auto_link=False, auto_input=False,
                        auto_output=False, auto_parameter=False)
    for inst in system.instances.values():
        if inst.step_multiple != 1:
            raise BuildError(f"instance {inst.name}: step_multiple {inst.step_multiple} "
                             "(the container steps every FMU at one rate)")
        if not Path(inst.fmu).exists():
            raise BuildError(f"instance {inst.name}: FMU {inst.fmu} not found "
                             "(run `make fmus` first)")
        copy = stage / Path(inst.fmu).name
        if not copy.exists():
            shutil.copy2(inst.fmu, copy)
        node.add_fmu(inst.name, copy.name)
        for var, value in system.instance_values(inst.name).items():
            node.add_start_value(inst.name, var, start_value_text(value))
    for c in system.connections:
        if c.factor not in (None, 1.0) or c.offset not in (None, 0.0):
            raise BuildError(f"connection {c}: the container has no linear transformation")
        node.add_link(c.src_instance, c.src_variable, c.dst_instance, c.dst_variable)
    for exposed, endpoint in outputs.items():
        inst, var = endpoint.split(".", 1)
        node.add_output(inst, var, exposed)
    for exposed, endpoints in inputs.items():
        for endpoint in endpoints:
            inst, var = endpoint.split(".", 1)
            node.add_input(exposed, inst, var)
    return node


def build_container(system: System, dest: Path, outputs: Mapping[str, str],
                    inputs: Mapping[str, Sequence[str]] | None = None, *,
                    name: str | None = None, check: bool = True) -> Path:
    """Write ``dest`` (``<name>.fmu``): ``system`` as one FMI 2.0 co-simulation FMU.

    ``outputs``: container output name -> ``"Instance.variable"`` (an output of
    an instance); ``inputs``: container input name -> the instance inputs it
    drives. The system is validated first (the tool checks little: a wrong
    name would only be logged). ``name`` (default: ``dest``'s stem) is the
    model name. ``check``: ``fmpy.validation.validate_fmu`` must find nothing.
    """
    import warnings

    dest = Path(dest)
    name = name or dest.stem
    inputs = inputs or {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CosimWarning)  # exposed inputs are unconnected on purpose
        resolved = system.validate()
    for exposed, endpoint in outputs.items():
        inst, var = endpoint.split(".", 1)
        if var not in resolved.infos[inst].outputs:
            raise BuildError(f"container output {exposed}: {endpoint} is not an output")
    for exposed, endpoints in inputs.items():
        for endpoint in endpoints:
            inst, var = endpoint.split(".", 1)
            if var not in resolved.infos[inst].inputs:
                raise BuildError(f"container input {exposed}: {endpoint} is not an input")
    tool_log = logging.getLogger("fmu_manipulation_toolbox")
    level = tool_log.level
    # the tool logs every unconnected port (warning; an input: error) and the loops it breaks;
    # the unconnected inputs keep their start values, as in our master (System.validate)
    tool_log.setLevel(logging.CRITICAL)
    try:
        with tempfile.TemporaryDirectory(prefix=f"container_{name}_") as tmp:
            stage = Path(tmp)
            _assembly(system, name, stage, outputs, inputs).make_fmu(stage)
            built = stage / f"{name}.fmu"
            if not built.exists():
                raise BuildError(f"fmu-manipulation-toolbox wrote no {built.name}")
            # the tool writes the login of whoever built it as the author; ours is the
            # project's, as in every component FMU (a stable face: tests/test_fmu_faces.py)
            patch_fmu(built, lambda root: root.set("author", "wmr-fmi"))
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.move(built, dest)
    finally:
        tool_log.setLevel(level)
    if check:
        from fmpy.validation import validate_fmu

        problems = validate_fmu(str(dest))
        if problems:
            raise BuildError(f"{dest.name}: fmpy.validation found problems: {problems}")
    return dest
