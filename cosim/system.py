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
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from fmpy import read_model_description

from .errors import CosimError, CosimWarning, Problem, SystemValidationError
from .values import INT_TYPES, Value, parse_start, value_fits


@dataclass(frozen=True)
class VariableInfo:
    """One FMI scalar variable as the master needs it."""

    name: str
    vr: int
    type: str  #: Real, Integer, Enumeration, Boolean, String
    causality: str
    variability: str
    unit: str | None
    start: Value | None


@dataclass(frozen=True)
class UnitInfo:
    """A unit of an FMU's ``UnitDefinitions``: SI value = factor * value + offset."""

    name: str
    exponents: tuple[int, ...]  #: kg, m, s, A, K, mol, cd, rad
    factor: float
    offset: float


@dataclass(frozen=True)
class FMUInfo:
    """What the master reads from one FMU's modelDescription.xml."""

    path: Path
    model_name: str
    model_identifier: str
    guid: str
    variables: Mapping[str, VariableInfo]
    units: Mapping[str, UnitInfo]
    #: output name -> names of the inputs it depends on (all inputs when undeclared)
    dependencies: Mapping[str, tuple[str, ...]]
    can_get_set_state: bool
    can_handle_variable_step: bool
    default_step: float | None
    #: the log categories the FMU declares (``LogCategories``)
    log_categories: tuple[str, ...] = ()
    #: ``fmiVersion`` of the model description ("2.0" or "3.0"; cosim.host.make_slave)
    fmi_version: str = "2.0"

    @property
    def inputs(self) -> list[str]:
        return [n for n, v in self.variables.items() if v.causality == "input"]

    @property
    def outputs(self) -> list[str]:
        return [n for n, v in self.variables.items() if v.causality == "output"]


#: the largest modelDescription.xml read (bytes); a larger one is refused
MAX_MODEL_DESCRIPTION = 64 * 1024**2


#: FMI 3.0 type -> the FMI 2.0 type name the master uses for it (others are refused)
FMI3_TYPES = {"Float64": "Real", "Int32": "Integer", "Boolean": "Boolean", "String": "String"}


def _model_description(path: str):  # noqa: ANN202 - fmpy's ModelDescription
    """fmpy's model description of the FMU ``path``, with errors that say what is wrong."""
    import xml.etree.ElementTree as ET
    import zipfile

    from .safefiles import check_archive, open_archive

    if Path(path).is_dir():
        raise CosimError(f"FMU {path} is a folder; give the .fmu file")
    with open_archive(path, f"FMU {path}", CosimError) as zf:
        check_archive(zf, f"FMU {path}", CosimError)
        try:
            info = zf.getinfo("modelDescription.xml")
        except KeyError:
            raise CosimError(f"FMU {path}: no modelDescription.xml in the archive") from None
        if info.file_size > MAX_MODEL_DESCRIPTION:
            raise CosimError(f"FMU {path}: modelDescription.xml has {info.file_size} bytes, "
                             f"more than the limit {MAX_MODEL_DESCRIPTION}")
        try:
            root = ET.fromstring(zf.read(info))
        except (ET.ParseError, zipfile.BadZipFile) as e:
            raise CosimError(f"FMU {path}: modelDescription.xml is not readable XML ({e})") \
                from None
    version = root.get("fmiVersion")
    if version is None:
        raise CosimError(f"FMU {path}: modelDescription.xml has no fmiVersion attribute "
                         "(an FMI 2.0 FMU has fmiVersion=\"2.0\")")
    if version not in ("2.0", "3.0"):
        raise CosimError(f"FMU {path}: FMI version {version} is not supported (FMI 2.0 and "
                         "3.0 co-simulation)")
    try:
        return read_model_description(path, validate=False)
    except Exception as e:  # noqa: BLE001 - fmpy raises many types on malformed XML
        raise CosimError(f"FMU {path}: modelDescription.xml is invalid "
                         f"({type(e).__name__}: {e})") from None


@lru_cache(maxsize=256)
def _load_info(path: str, mtime: float) -> FMUInfo:
    md = _model_description(path)
    if md.coSimulation is None:
        raise CosimError(f"FMU {path}: the FMU does not support co-simulation")
    variables: dict[str, VariableInfo] = {}
    fmi3 = md.fmiVersion.startswith("3")
    for v in md.modelVariables:
        if fmi3 and v.causality == "independent":
            continue  # FMI 3.0's time variable: the master's clock
        type_ = FMI3_TYPES.get(v.type) if fmi3 else v.type
        if type_ is None:
            raise CosimError(f"FMU {path}: variable {v.name} has the FMI 3.0 type {v.type}; "
                             f"this master exchanges {', '.join(FMI3_TYPES)} only")
        unit = v.unit
        if unit is None and v.declaredType is not None:
            unit = getattr(v.declaredType, "unit", None)
        variables[v.name] = VariableInfo(
            v.name, int(v.valueReference), type_, v.causality, v.variability, unit or None,
            parse_start(type_, v.start),
        )
    units = {}
    for u in md.unitDefinitions:
        b = u.baseUnit
        if b is None:
            exps, factor, offset = (0,) * 8, 1.0, 0.0
        else:
            exps = tuple(int(getattr(b, k) or 0) for k in ("kg", "m", "s", "A", "K", "mol",
                                                              "cd", "rad"))
            factor, offset = float(b.factor), float(b.offset)
        units[u.name] = UnitInfo(u.name, exps, factor, offset)
    inputs = tuple(n for n, v in variables.items() if v.causality == "input")
    deps: dict[str, tuple[str, ...]] = {}
    declared = {o.variable.name: o for o in md.outputs}
    for name, v in variables.items():
        if v.causality != "output":
            continue
        o = declared.get(name)
        if o is None or o.dependencies is None:
            deps[name] = inputs
        else:
            deps[name] = tuple(d.name for d in o.dependencies if d.causality == "input")
    cs = md.coSimulation
    de = md.defaultExperiment
    return FMUInfo(
        path=Path(path),
        model_name=md.modelName,
        model_identifier=cs.modelIdentifier,
        guid=md.guid,
        variables=variables,
        units=units,
        dependencies=deps,
        can_get_set_state=bool(cs.canGetAndSetFMUstate),
        can_handle_variable_step=bool(cs.canHandleVariableCommunicationStepSize),
        default_step=float(de.stepSize) if de is not None and de.stepSize else None,
        log_categories=tuple(c.name for c in (md.logCategories or [])),
        fmi_version=md.fmiVersion,
    )


def load_fmu_info(path: str | Path) -> FMUInfo:
    """Read (and cache, keyed by path and mtime) an FMU's model description."""
    p = Path(path).resolve()
    if not p.exists():
        raise CosimError(f"FMU file {p} does not exist")
    return _load_info(str(p), p.stat().st_mtime)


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
    """A connector of the system itself: ``kind`` ``input`` (feeds component inputs) or
    ``output`` (shows one component output); ``type`` as in FMI (Real, Integer, Boolean,
    String)."""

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


def split_endpoint(endpoint: str) -> tuple[str, str]:
    """``"inst.var.x"`` -> ``("inst", "var.x")``."""
    inst, sep, var = endpoint.partition(".")
    if not sep or not inst or not var:
        raise CosimError(f"endpoint {endpoint!r} is not of the form INSTANCE.VARIABLE")
    return inst, var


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
        """Set a parameter (or input start) value; checked by :meth:`validate`."""
        if instance not in self.instances:
            raise CosimError(f"no instance named {instance!r} (have {sorted(self.instances)})")
        self.instances[instance].parameters[variable] = value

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
        if kind not in ("input", "output"):
            raise CosimError(f"system connector {name!r}: kind {kind!r} is not supported "
                             "(input or output)")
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
        of that name gets one more input to feed."""
        inst, var = split_endpoint(endpoint)
        if inst not in self.instances:
            raise CosimError(f"no instance named {inst!r} (have {sorted(self.instances)})")
        v = load_fmu_info(self.instances[inst].fmu).variables.get(var)
        if v is None or v.causality not in ("input", "output"):
            raise CosimError(f"{endpoint} is not an input or output, cannot be exposed")
        name = name or var
        if name not in self.connectors or v.causality == "output":
            self.add_connector(name, kind or v.causality, v.type)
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
        from .connectors import check_connectors

        sys_in, sys_out = check_connectors(self, infos, driven, problems)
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
        return ResolvedSystem(self, infos, tuple(resolved), unconnected, held, sys_out)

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
