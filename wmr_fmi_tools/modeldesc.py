"""The modelDescription.xml patch every pythonfmu FMU needs, and its normal form.

pythonfmu 0.7 (and pythonfmu3 for FMI 3.0) writes no ``unit`` attributes, no ``UnitDefinitions``, no
``min``/``max`` and no output ``dependencies`` (``shared/design/PITFALLS.md``
1-3). :func:`annotate_variables`, :func:`add_unit_definitions` and
:func:`replace_model_structure` add them to the element tree pythonfmu builds
(:meth:`wmr_fmi_tools.slave.WmrSlave.to_xml` calls them while building);
:func:`patch_fmu` applies a patch to a built FMU file (the cosim test
fixtures, plain pythonfmu slaves, use it). :func:`normalised` is the form the
face test compares (``tests/test_fmu_faces.py``).

Standard library only: bundled into every FMU.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
import zipfile
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol

#: unit name -> BaseUnit attributes (SI exponents; optional ``factor``/``offset``)
UNIT_DEFINITIONS: dict[str, dict[str, float]] = {
    "1": {},
    "s": {"s": 1},
    "m": {"m": 1},
    "m/s": {"m": 1, "s": -1},
    "m/s2": {"m": 1, "s": -2},
    "rad": {"rad": 1},
    "rad/s": {"rad": 1, "s": -1},
    "rad/s2": {"rad": 1, "s": -2},
    "kg": {"kg": 1},
    "kg.m2": {"kg": 1, "m": 2},
    "N": {"kg": 1, "m": 1, "s": -2},
    "N.m": {"kg": 1, "m": 2, "s": -2},
    "J": {"kg": 1, "m": 2, "s": -2},
    "1/m": {"m": -1},
    "N.m/s": {"kg": 1, "m": 2, "s": -3},
    "N.m/rad": {"kg": 1, "m": 2, "s": -2, "rad": -1},
    "N.m.s/rad": {"kg": 1, "m": 2, "s": -1, "rad": -1},
    "N/m": {"kg": 1, "s": -2},
    "N.s/m": {"kg": 1, "s": -1},
    "N.s/rad": {"kg": 1, "m": 1, "s": -1, "rad": -1},
    "N/(m.s)": {"kg": 1, "s": -3},
}

#: attributes of fmiModelDescription that change from build to build
VOLATILE = ("guid", "generationDateAndTime", "generationTool")


class VariableLike(Protocol):
    name: str
    causality: str
    kind: str
    variability: str
    unit: str | None
    min: float | None
    max: float | None


def _number(value: float, kind: str) -> str:
    return repr(float(value)) if kind == "Real" else str(int(value))


def annotate_variables(root: ET.Element, specs: Mapping[str, VariableLike]) -> set[str]:
    """Write variability, unit, min/max (and FMI Boolean starts); return the units used."""
    variables = root.find("ModelVariables")
    assert variables is not None
    used: set[str] = set()
    for sv in variables:
        spec = specs.get(sv.get("name", ""))
        if spec is None:  # FMI 3.0's independent variable "time"
            continue
        sv.set("variability", spec.variability)
        typ = _type_element(sv)
        if spec.unit is not None:
            typ.set("unit", spec.unit)
            used.add(spec.unit)
        if spec.min is not None and math.isfinite(spec.min):
            typ.set("min", _number(spec.min, spec.kind))
        if spec.max is not None and math.isfinite(spec.max):
            typ.set("max", _number(spec.max, spec.kind))
        if spec.kind == "Boolean" and "start" in typ.attrib:
            typ.set("start", "true" if typ.get("start") in ("True", "true", "1") else "false")
    return used


def _type_element(sv: ET.Element) -> ET.Element:
    """Where a variable's type attributes go: FMI 2.0 ``ScalarVariable/<Real>``, FMI 3.0
    the variable element itself (``<Float64 name=...>``)."""
    return sv[0] if sv.tag == "ScalarVariable" else sv


def exact_float_starts(root: ET.Element, values: Mapping[str, float]) -> None:
    """FMI 3.0: write the ``start`` of the named Float64 variables as ``repr`` (exact)."""
    variables = root.find("ModelVariables")
    assert variables is not None
    for el in variables:
        name = el.get("name", "")
        if el.tag == "Float64" and "start" in el.attrib and name in values:
            el.set("start", repr(float(values[name])))


def set_units(root: ET.Element, units: Mapping[str, str]) -> set[str]:
    """Set ``unit`` on the named variables' type elements; return the units used."""
    variables = root.find("ModelVariables")
    assert variables is not None
    used = set()
    for sv in variables:
        unit = units.get(sv.get("name", ""))
        if unit:
            sv[0].set("unit", unit)
            used.add(unit)
    return used


def add_unit_definitions(root: ET.Element, used: Iterable[str],
                         definitions: Mapping[str, Mapping[str, float]] = UNIT_DEFINITIONS
                         ) -> None:
    """``UnitDefinitions`` (one ``BaseUnit`` each) right after ``CoSimulation`` (FMI order)."""
    used = sorted(used)
    if not used:
        return
    units = ET.Element("UnitDefinitions")
    for name in used:
        ue = ET.SubElement(units, "Unit", name=name)
        attrs = {k: (repr(v) if isinstance(v, float) else str(v))
                 for k, v in definitions[name].items()
                 if not (k == "factor" and v == 1.0) and not (k == "offset" and v == 0.0)}
        ET.SubElement(ue, "BaseUnit", attrs)
    pos = [c.tag for c in root].index("CoSimulation")
    root.insert(pos + 1, units)


def replace_model_structure(root: ET.Element, outputs: Sequence[tuple[str, Sequence[str] | None]],
                            initial: Sequence[tuple[str, Sequence[str] | None]]) -> None:
    """A new ``ModelStructure``: ``Outputs`` and ``InitialUnknowns`` by variable name.

    Each entry is ``(name, dependencies)``, the dependencies in the order given
    (pass them in variable order); ``None`` leaves the attribute out (FMI 2.0:
    depends on everything). An empty ``initial`` writes no ``InitialUnknowns``.
    """
    variables = root.find("ModelVariables")
    assert variables is not None
    if root.get("fmiVersion", "").startswith("3"):
        _model_structure_fmi3(root, variables, outputs, initial)
        return
    index = {sv.get("name"): i + 1 for i, sv in enumerate(variables)}
    old = root.find("ModelStructure")
    if old is not None:
        root.remove(old)
    ms = ET.SubElement(root, "ModelStructure")

    def unknowns(tag: str, rows: Sequence[tuple[str, Sequence[str] | None]]) -> None:
        if not rows:
            return
        el = ET.SubElement(ms, tag)
        for name, deps in rows:
            attrs = {"index": str(index[name])}
            if deps is not None:
                attrs["dependencies"] = " ".join(str(index[d]) for d in dict.fromkeys(deps))
            ET.SubElement(el, "Unknown", attrs)

    unknowns("Outputs", outputs)
    unknowns("InitialUnknowns", initial)


def _model_structure_fmi3(root: ET.Element, variables: ET.Element,
                          outputs: Sequence[tuple[str, Sequence[str] | None]],
                          initial: Sequence[tuple[str, Sequence[str] | None]]) -> None:
    """FMI 3.0 ``ModelStructure``: ``Output`` and ``InitialUnknown`` elements by value reference."""
    vr = {el.get("name"): el.get("valueReference") for el in variables}
    old = root.find("ModelStructure")
    if old is not None:
        root.remove(old)
    ms = ET.SubElement(root, "ModelStructure")
    for tag, rows in (("Output", outputs), ("InitialUnknown", initial)):
        for name, deps in rows:
            attrs = {"valueReference": str(vr[name])}
            if deps is not None:
                attrs["dependencies"] = " ".join(str(vr[d]) for d in dict.fromkeys(deps))
            ET.SubElement(ms, tag, attrs)


def patch_fmu(fmu: Path, patch: Callable[[ET.Element], Any]) -> None:
    """Rewrite ``modelDescription.xml`` inside ``fmu`` with ``patch(root)``."""
    with zipfile.ZipFile(fmu) as zf:
        members = {n: zf.read(n) for n in zf.namelist()}
    root = ET.fromstring(members["modelDescription.xml"])
    patch(root)
    members["modelDescription.xml"] = ET.tostring(root, encoding="utf-8", xml_declaration=True)
    tmp = fmu.with_suffix(".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, data in members.items():
            zf.writestr(name, data)
    tmp.replace(fmu)


def normalised(xml: bytes | str) -> str:
    """Canonical text of a model description without the attributes in :data:`VOLATILE`."""
    root = ET.fromstring(xml)
    for a in VOLATILE:
        root.attrib.pop(a, None)
    root = ET.fromstring(ET.canonicalize(ET.tostring(root, encoding="unicode"), strip_text=True))
    ET.indent(root)
    return ET.tostring(root, encoding="unicode") + "\n"


def read_normalised(fmu: Path) -> str:
    """:func:`normalised` model description of a built FMU."""
    with zipfile.ZipFile(fmu) as zf:
        return normalised(zf.read("modelDescription.xml"))


def store(out_dir: Path, fmus: Iterable[Path]) -> list[Path]:
    """Write ``out_dir/<stem>.xml``, the normal form of each FMU's model description."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for fmu in map(Path, fmus):
        path = out_dir / f"{fmu.stem}.xml"
        path.write_text(read_normalised(fmu), encoding="utf-8")
        written.append(path)
    return written


if __name__ == "__main__":
    # python -m wmr_fmi_tools.modeldesc tests/data/model_descriptions build/fmus/X.fmu ...
    import sys

    for p in store(Path(sys.argv[1]), sys.argv[2:]):
        print(f"wrote {p}")
