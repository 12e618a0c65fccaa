"""What the master reads from an FMU's modelDescription.xml (:class:`FMUInfo`, cached).

FMI 2.0 and 3.0 co-simulation FMUs; FMI 3.0 types are mapped onto the FMI 2.0
names the master uses (:data:`FMI3_TYPES`), others are refused.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from fmpy import read_model_description

from .errors import CosimError
from .safefiles import check_archive, open_archive
from .values import Value, parse_start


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
    if version == "3.0" and not root.get("instantiationToken"):
        raise CosimError(f"FMU {path}: modelDescription.xml (FMI 3.0) has no "
                         "instantiationToken attribute; an FMI 3.0 FMU must declare the token "
                         "its fmi3Instantiate* checks (rebuild or fix the FMU)")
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
