"""The XML vocabulary of :mod:`cosim.ssp`: namespaces, annotation types, value formats."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from typing import Any

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
    "cosim": "https://github.com/wmr-fmi/cosim",
}
OSP_TYPE = "com.opensimulationplatform"
OUR_TYPE = "org.wmr-fmi.cosim"
#: the name of every component's (one) inline parameter set: libcosim applies a
#: component's first set by default; Ecos merges the sets of one name over all
#: components and applies the one named by ``--parameterSet`` (so one name, one flag)
PARAMETER_SET = "default"
#: FMI type -> the ``ssc`` / ``ssv`` type element written for it
TYPE_EL = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer",
           "Boolean": "Boolean", "String": "String"}
for _p, _u in NS.items():
    ET.register_namespace(_p, _u)


def q(prefix: str, tag: str) -> str:
    """The qualified tag ``prefix:tag``."""
    return f"{{{NS[prefix]}}}{tag}"


def fmt(value: Any, typ: str) -> str:
    """``value`` as the text of an ``ssv`` value attribute of FMI type ``typ``."""
    if typ == "Real":
        return repr(float(value))
    if typ in ("Integer", "Enumeration"):
        return str(int(value))
    if typ == "Boolean":
        return "true" if (value in (True, 1, "true", "1")) else "false"
    return str(value)


def parameter_set(parent: ET.Element, values: dict[str, tuple[Any, str]]) -> None:
    """``ssd:ParameterBindings`` with one inline set :data:`PARAMETER_SET` of ``values``
    ({name: (value, FMI type)}) under ``parent``."""
    pbs = ET.SubElement(parent, q("ssd", "ParameterBindings"))
    pv = ET.SubElement(ET.SubElement(pbs, q("ssd", "ParameterBinding")),
                       q("ssd", "ParameterValues"))
    ps = ET.SubElement(pv, q("ssv", "ParameterSet"), {"version": "1.0", "name": PARAMETER_SET})
    params = ET.SubElement(ps, q("ssv", "Parameters"))
    for name, (value, typ) in values.items():
        p = ET.SubElement(params, q("ssv", "Parameter"), {"name": name})
        ET.SubElement(p, q("ssv", TYPE_EL[typ]), {"value": fmt(value, typ)})
