"""System model: FMU instances, parameter values, connections, default experiment.

A :class:`System` is plain data plus a small building API::

    sys = System("demo")
    sys.add_instance("src", "Source.fmu", {"c": 2.0})
    sys.add_instance("int", "Integrator.fmu", step_multiple=2)
    sys.connect("src.y", "int.u")
    resolved = sys.validate()        # every problem at once, or SystemValidationError

Names: an endpoint is ``"instance.variable"``; the instance name ends at the
first dot, so variable names may contain dots (``"contact[1].x"``).

Choices made here (the task left them open):

- Units are checked through each FMU's own ``UnitDefinitions``: two units are
  compatible when their ``BaseUnit`` exponents agree; the connection then
  converts with ``factor = f_src / f_dst`` and ``offset = (o_src - o_dst) / f_dst``
  (SI value = factor * value + offset, FMI 2.0 section 2.2.2). Equal unit names
  need no definition. An endpoint without a unit is not checked.
- An explicit ``factor``/``offset`` on a connection (an SSP
  ``LinearTransformation``) replaces the unit-derived one.
- Integer/Enumeration connect to Integer/Enumeration; Real to Real; Boolean to
  Boolean. Nothing else.
- An output with no ``dependencies`` attribute depends on every input (FMI 2.0).
- Parameter values may target parameters and inputs (input start values).
- System connectors (SSP ``ssd:System/ssd:Connectors``): an *input* connector
  feeds one or more component inputs, an *output* connector shows one
  component output. The master runs the system closed: an input fed by a
  system input holds its value (the instance's parameter value for it, else
  the FMU's start), exactly like an unconnected input, but it is not
  reported as unconnected. An input connector's start value is therefore
  stored on the inputs it feeds (:meth:`System.connector_start`), so it
  cannot disagree with them.
- System parameters (SSP system connectors of kind ``parameter``): a value the
  system holds once (:attr:`System.parameter_values`), bound to every instance
  parameter that takes it (:meth:`System.add_parameter`, :meth:`System.expose`).
  The master sets each bound variable to it (:meth:`System.instance_values`); a
  bound variable cannot also have an instance value (:meth:`System.set_parameter`
  refuses it, :meth:`System.validate` reports it), so the two cannot disagree.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .connectors import check_connectors, split_endpoint
from .errors import CosimError, CosimWarning, Problem, SystemValidationError
from .fmuinfo import FMUInfo, UnitInfo, VariableInfo, load_fmu_info
from .values import INT_TYPES, Value, value_fits

__all__ = ["Connection", "Experiment", "FMUInfo", "Instance", "ResolvedConnection",
           "ResolvedSystem", "System", "SystemConnector", "UnitInfo", "Value", "VariableInfo",
           "load_fmu_info", "split_endpoint", "unit_conversion"]


@dataclass
class Instance:
    """One FMU instance: its FMU file, parameter values and step multiple."""

    name: str
    fmu: Path
    parameters: dict[str, Value] = field(default_factory=dict)
    #: the instance steps every ``step_multiple`` macro steps (multi-rate)
    step_multiple: int = 1


@dataclass(frozen=True)
class Connection:
    """``src_instance.src_variable`` (an output) drives ``dst_instance.dst_variable``
    (an input). ``factor``/``offset``: an explicit linear transformation,
    ``dst = factor * src + offset``; None means derived from the units."""

    src_instance: str
    src_variable: str
    dst_instance: str
    dst_variable: str
    factor: float | None = None
    offset: float | None = None

    @property
    def src(self) -> str:
        return f"{self.src_instance}.{self.src_variable}"

    @property
    def dst(self) -> str:
        return f"{self.dst_instance}.{self.dst_variable}"

    def __str__(self) -> str:
        return f"{self.src} -> {self.dst}"


@dataclass(frozen=True)
class SystemConnector:
    """A connector of the system itself: ``kind`` ``input`` (feeds component inputs),
    ``output`` (shows one component output) or ``parameter`` (a system parameter, bound to
    component parameters); ``type`` as in FMI (Real, Integer, Boolean, String)."""

    name: str
    kind: str
    type: str = "Real"


@dataclass
class Experiment:
    """Default experiment: times in s. ``step_size`` None: from the FMUs or 1e-3 s."""

    start_time: float = 0.0
    stop_time: float = 1.0
    step_size: float | None = None
    algorithm: str = "jacobi"


@dataclass(frozen=True)
class ResolvedConnection:
    """A validated connection with its variable infos and linear transformation."""

    connection: Connection
    src: VariableInfo
    dst: VariableInfo
    factor: float
    offset: float


@dataclass(frozen=True)
class ResolvedSystem:
    """A system whose every name, type and unit has been checked."""

    system: System
    infos: Mapping[str, FMUInfo]  #: instance name -> FMU info
    connections: tuple[ResolvedConnection, ...]
    unconnected_inputs: Mapping[str, Value | None]  #: "inst.var" -> start value used
    #: system input connector -> {"inst.var": value held} of the inputs it feeds
    system_inputs: Mapping[str, Mapping[str, Value | None]] = field(default_factory=dict)
    #: system output connector -> the "inst.var" output it shows
    system_outputs: Mapping[str, str] = field(default_factory=dict)
    #: system parameter -> the "inst.var" parameters it is bound to
    system_parameters: Mapping[str, tuple[str, ...]] = field(default_factory=dict)


def unit_conversion(
    src_unit: str | None, src_info: FMUInfo, dst_unit: str | None, dst_info: FMUInfo
) -> tuple[float, float] | str:
    """(factor, offset) converting a value in ``src_unit`` to ``dst_unit``, or a problem text."""
    if src_unit is None or dst_unit is None or src_unit == dst_unit:
        return 1.0, 0.0
    a = src_info.units.get(src_unit)
    b = dst_info.units.get(dst_unit)
    if a is None or b is None:
        missing = src_unit if a is None else dst_unit
        return f"units {src_unit!r} and {dst_unit!r} differ and {missing!r} has no UnitDefinition"
    if a.exponents != b.exponents:
        return f"unit {src_unit!r} is incompatible with {dst_unit!r} (different base units)"
    return a.factor / b.factor, (a.offset - b.offset) / b.factor


class System:
    """A co-simulation system (see module docstring)."""

    def __init__(self, name: str = "system", experiment: Experiment | None = None) -> None:
        self.name = name
        self.instances: dict[str, Instance] = {}
        self.connections: list[Connection] = []
        self.experiment = experiment if experiment is not None else Experiment()
        #: the system's own connectors (module docstring), by name
        self.connectors: dict[str, SystemConnector] = {}
        #: (connector name, "inst.var") links: input connector -> component input, or
        #: component output -> output connector (the direction is the connector's kind)
        self.connector_links: list[tuple[str, str]] = []
        #: extra SSD annotations / metadata readers may want to keep
        self.annotations: dict[str, Any] = {}
        #: system parameter name -> its value (None: the bound variables keep their starts)
        self.parameter_values: dict[str, Value | None] = {}

    # ------------------------------------------------------------------ building
    def add_instance(
        self,
        name: str,
        fmu: str | Path,
        parameters: Mapping[str, Value] | None = None,
        step_multiple: int = 1,
    ) -> Instance:
        """Add an instance of ``fmu`` named ``name`` (no dots)."""
        if not name or "." in name:
            raise CosimError(f"instance name {name!r} must be non-empty and contain no '.'")
        if name in self.instances:
            raise CosimError(f"instance {name!r} exists already")
        inst = Instance(name, Path(fmu), dict(parameters or {}), int(step_multiple))
        self.instances[name] = inst
        return inst

    def set_parameter(self, instance: str, variable: str, value: Value) -> None:
        """Set a parameter (or input start) value; checked by :meth:`validate`. A variable
        bound to a system parameter is refused: set the system parameter."""
        if instance not in self.instances:
            raise CosimError(f"no instance named {instance!r} (have {sorted(self.instances)})")
        bound = self.binding_of(f"{instance}.{variable}")
        if bound is not None:
            raise CosimError(f"{instance}.{variable} is bound to the system parameter {bound}: "
                             f"set {bound} instead (one value for every variable it binds)")
        self.instances[instance].parameters[variable] = value

    def add_parameter(self, name: str, value: Value | None, endpoints: tuple[str, ...] = (),
                      type: str | None = None) -> SystemConnector:
        """Declare the system parameter ``name`` = ``value`` bound to ``endpoints``
        (``"inst.var"`` parameters); ``type`` defaults to that of the first endpoint."""
        if type is None and endpoints:
            inst, var = split_endpoint(endpoints[0])
            if inst not in self.instances:
                raise CosimError(f"no instance named {inst!r} (have {sorted(self.instances)})")
            v = load_fmu_info(self.instances[inst].fmu).variables.get(var)
            type = v.type if v is not None else None
        if type is None:
            type = {bool: "Boolean", int: "Integer", str: "String"}.get(value.__class__, "Real")
        c = self.add_connector(name, "parameter", type)
        self.parameter_values[name] = value
        for e in endpoints:
            self.link_connector(name, e)
        return c

    def set_system_parameter(self, name: str, value: Value) -> None:
        """Set the value of the system parameter ``name`` (every variable it binds)."""
        c = self.connectors.get(name)
        if c is None or c.kind != "parameter":
            have = ", ".join(self.parameter_names()) or "none"
            raise CosimError(f"{self.name} has no system parameter {name!r} (have {have}); "
                             "an instance's variable is INSTANCE.VARIABLE")
        self.parameter_values[name] = value

    def parameter_names(self) -> list[str]:
        """The names of the system parameters, in declaration order."""
        return [n for n, c in self.connectors.items() if c.kind == "parameter"]

    def bound_to(self, name: str) -> list[str]:
        """The ``"inst.var"`` variables the system parameter ``name`` binds."""
        return [e for n, e in self.connector_links if n == name]

    def binding_of(self, endpoint: str) -> str | None:
        """The system parameter bound to ``endpoint`` (``"inst.var"``), or None."""
        for n, e in self.connector_links:
            c = self.connectors.get(n)
            if e == endpoint and c is not None and c.kind == "parameter":
                return n
        return None

    def instance_values(self, instance: str) -> dict[str, Value]:
        """What the master sets on ``instance``: its own values and those of the system
        parameters bound to its variables."""
        out = dict(self.instances[instance].parameters)
        for n, e in self.connector_links:
            c = self.connectors.get(n)
            inst, _, var = e.partition(".")
            if inst == instance and c is not None and c.kind == "parameter" and \
                    self.parameter_values.get(n) is not None:
                out[var] = self.parameter_values[n]
        return out

    def swap(self, instance: str, fmu: str | Path) -> None:
        """Replace the FMU of ``instance`` (same interface expected; validate checks)."""
        if instance not in self.instances:
            raise CosimError(f"no instance named {instance!r} (have {sorted(self.instances)})")
        self.instances[instance].fmu = Path(fmu)

    def connect(
        self, src: str, dst: str, factor: float | None = None, offset: float | None = None
    ) -> Connection:
        """Connect output ``"a.y"`` to input ``"b.u"``."""
        si, sv = split_endpoint(src)
        di, dv = split_endpoint(dst)
        c = Connection(si, sv, di, dv, factor, offset)
        self.connections.append(c)
        return c

    def add_connector(self, name: str, kind: str, type: str = "Real") -> SystemConnector:
        """Declare a system connector (``kind`` ``input`` or ``output``)."""
        if not name:
            raise CosimError("a system connector needs a name")
        if name in self.connectors:
            raise CosimError(f"system connector {name!r} exists already")
        if kind not in ("input", "output", "parameter"):
            raise CosimError(f"system connector {name!r}: kind {kind!r} is not supported "
                             "(input, output or parameter)")
        if kind == "parameter" and "." in name:
            raise CosimError(f"system connector {name!r}: a name without '.' (an instance's "
                             "variable is INSTANCE.VARIABLE)")
        c = SystemConnector(name, kind, type)
        self.connectors[name] = c
        return c

    def link_connector(self, connector: str, endpoint: str) -> None:
        """Link system connector ``connector`` to ``"inst.var"`` (an input it feeds, or
        the output it shows; checked by :meth:`validate`)."""
        split_endpoint(endpoint)
        self.connector_links.append((connector, endpoint))

    def expose(self, endpoint: str, name: str | None = None, kind: str | None = None) -> None:
        """Expose ``"inst.var"`` as system connector ``name`` (default: the variable's
        name); the kind and type are those of the variable. An existing input connector
        of that name gets one more input to feed, an existing system parameter one more
        variable to bind. A parameter's instance value moves to the system parameter
        (the first one exposed gives its value, else the FMU's start)."""
        inst, var = split_endpoint(endpoint)
        if inst not in self.instances:
            raise CosimError(f"no instance named {inst!r} (have {sorted(self.instances)})")
        v = load_fmu_info(self.instances[inst].fmu).variables.get(var)
        if v is None or v.causality not in ("input", "output", "parameter") or \
                v.variability == "constant":
            raise CosimError(f"{endpoint} is not an input, output or parameter, cannot be "
                             "exposed")
        name = name or var
        if v.causality == "parameter":
            self._bind(name, endpoint, v)
            return
        if name not in self.connectors or v.causality == "output":
            self.add_connector(name, kind or v.causality, v.type)
        self.link_connector(name, endpoint)

    def _bind(self, name: str, endpoint: str, v: VariableInfo) -> None:
        """Bind the parameter ``endpoint`` (``v``) to the system parameter ``name``."""
        inst, var = split_endpoint(endpoint)
        own = self.instances[inst].parameters.get(var)
        if name not in self.connectors:
            self.add_parameter(name, own if own is not None else v.start, (), v.type)
        elif self.connectors[name].kind != "parameter":
            raise CosimError(f"system connector {name!r} is an {self.connectors[name].kind}, "
                             f"not a parameter: cannot bind {endpoint}")
        elif own is not None and own != self.parameter_values.get(name):
            raise CosimError(f"{endpoint} = {own!r} differs from the system parameter {name} "
                             f"= {self.parameter_values.get(name)!r}: give them one value")
        self.instances[inst].parameters.pop(var, None)
        self.link_connector(name, endpoint)

    def expose_unconnected_inputs(self) -> list[str]:
        """Expose every input that nothing drives as a system input named after the
        variable, or ``inst.var`` where several instances share the name; the names."""
        driven = {c.dst for c in self.connections} | {e for _, e in self.connector_links}
        free = [f"{i.name}.{n}" for i in self.instances.values()
                for n in load_fmu_info(i.fmu).inputs if f"{i.name}.{n}" not in driven]
        counts: dict[str, int] = {}
        for e in free:
            counts[split_endpoint(e)[1]] = counts.get(split_endpoint(e)[1], 0) + 1
        names = []
        for e in free:
            var = split_endpoint(e)[1]
            names.append(var if counts[var] == 1 and var not in self.connectors else e)
            self.expose(e, names[-1])
        return names

    def connector_start(self, name: str) -> Value | None:
        """The start value of system input ``name``: the value of the inputs it feeds
        (their instance parameter, else the FMU start); None when they disagree or it
        feeds nothing."""
        values = set()
        for conn, endpoint in self.connector_links:
            if conn == name:
                inst, var = split_endpoint(endpoint)
                i = self.instances.get(inst)
                if i is None:
                    return None
                v = load_fmu_info(i.fmu).variables.get(var)
                values.add(i.parameters.get(var, v.start if v is not None else None))
        return values.pop() if len(values) == 1 else None

    def copy(self) -> System:
        new = System(self.name, Experiment(**vars(self.experiment)))
        for i in self.instances.values():
            new.add_instance(i.name, i.fmu, dict(i.parameters), i.step_multiple)
        new.connections = list(self.connections)
        new.connectors = dict(self.connectors)
        new.connector_links = list(self.connector_links)
        new.annotations = dict(self.annotations)
        new.parameter_values = dict(self.parameter_values)
        return new

    # ---------------------------------------------------------------- validation
    def validate(self, warn: bool = True) -> ResolvedSystem:
        """Check everything and return a :class:`ResolvedSystem`.

        Raises :class:`SystemValidationError` listing every problem found. Each
        unconnected input gives one :class:`CosimWarning` naming its start value.
        """
        problems: list[Problem] = []
        infos = self._check_instances(problems)
        resolved: list[ResolvedConnection] = []
        driven: dict[str, Connection] = {}
        for c in self.connections:
            if c.dst in driven:
                problems.append(Problem("driven-twice", c.dst,
                                        f"driven by {driven[c.dst].src} and by {c.src}"))
            else:
                driven[c.dst] = c
            rc = self._resolve(c, infos, problems)
            if rc is not None:
                resolved.append(rc)
        sys_in, sys_out, sys_par = check_connectors(self, infos, driven, problems)
        if problems:
            raise SystemValidationError(problems)
        unconnected: dict[str, Value | None] = {}
        fed = {e for ends in sys_in.values() for e in ends}
        for inst in self.instances.values():
            info = infos[inst.name]
            for name in info.inputs:
                key = f"{inst.name}.{name}"
                if key not in driven and key not in fed:
                    unconnected[key] = inst.parameters.get(name, info.variables[name].start)
        if warn and unconnected:
            for key, start in unconnected.items():
                warnings.warn(f"input {key} is not connected; it keeps the value {start!r}",
                              CosimWarning, stacklevel=2)
        held = {c: {e: self._held(e, infos) for e in ends} for c, ends in sys_in.items()}
        return ResolvedSystem(self, infos, tuple(resolved), unconnected, held, sys_out,
                              sys_par)

    def _held(self, endpoint: str, infos: Mapping[str, FMUInfo]) -> Value | None:
        inst, var = split_endpoint(endpoint)
        return self.instances[inst].parameters.get(var, infos[inst].variables[var].start)

    def _check_instances(self, problems: list[Problem]) -> dict[str, FMUInfo]:
        """Model descriptions of the instances; bad FMUs, options and parameters noted."""
        infos: dict[str, FMUInfo] = {}
        for inst in self.instances.values():
            try:
                infos[inst.name] = load_fmu_info(inst.fmu)
            except Exception as e:  # noqa: BLE001 - every FMU problem is reported
                problems.append(Problem("fmu", inst.name, str(e)))
                continue
            if inst.step_multiple < 1:
                problems.append(Problem("option", inst.name,
                                        f"step_multiple must be >= 1, got {inst.step_multiple}"))
            info = infos[inst.name]
            for pname, value in inst.parameters.items():
                v = info.variables.get(pname)
                where = f"{inst.name}.{pname}"
                if v is None:
                    problems.append(Problem("parameter", where,
                                            f"no such variable in {info.model_name}"))
                elif v.causality not in ("parameter", "input") or v.variability == "constant":
                    problems.append(Problem(
                        "parameter", where,
                        f"cannot set a value on a {v.causality} {v.variability} variable"))
                elif not value_fits(v.type, value):
                    problems.append(Problem("parameter", where,
                                            f"value {value!r} does not fit type {v.type}"))
        return infos

    def _endpoint(self, c: Connection, inst_name: str, var_name: str, role: str,
                  infos: Mapping[str, FMUInfo], problems: list[Problem]) -> VariableInfo | None:
        where = str(c)
        if inst_name not in self.instances:
            problems.append(Problem("unknown-instance", where, f"no instance named {inst_name!r}"))
            return None
        info = infos.get(inst_name)
        if info is None:
            return None
        v = info.variables.get(var_name)
        if v is None:
            problems.append(Problem("unknown-variable", where,
                                    f"{info.model_name} has no variable {var_name!r}"))
            return None
        if v.causality != role:
            problems.append(Problem("causality", where,
                                    f"{inst_name}.{var_name} is "
                                    f"{'an' if v.causality[0] in 'aeiou' else 'a'} "
                                    f"{v.causality}, connections go from an output to an input"))
        return v

    def _resolve(self, c: Connection, infos: Mapping[str, FMUInfo],
                 problems: list[Problem]) -> ResolvedConnection | None:
        """Endpoints, type and unit conversion of one connection (None: a problem noted)."""
        where = str(c)
        src = self._endpoint(c, c.src_instance, c.src_variable, "output", infos, problems)
        dst = self._endpoint(c, c.dst_instance, c.dst_variable, "input", infos, problems)
        if src is None or dst is None:
            return None
        same = src.type == dst.type or (src.type in INT_TYPES and dst.type in INT_TYPES)
        if not same:
            problems.append(Problem("type", where, f"{src.type} cannot drive {dst.type}"))
            return None
        if src.type == "String":
            problems.append(Problem("type", where, "String connections are not supported"))
            return None
        conv = unit_conversion(src.unit, infos[c.src_instance], dst.unit, infos[c.dst_instance])
        if isinstance(conv, str):
            if c.factor is None:
                problems.append(Problem("unit", where, conv))
                return None
            conv = (1.0, 0.0)
        factor = conv[0] if c.factor is None else float(c.factor)
        offset = conv[1] if c.offset is None else float(c.offset)
        if src.type != "Real" and (factor != 1.0 or offset != 0.0):
            problems.append(Problem("unit", where, "unit conversion of a non-Real connection"))
            return None
        return ResolvedConnection(c, src, dst, factor, offset)
