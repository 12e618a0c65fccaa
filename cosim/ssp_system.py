"""The system's own connectors and parameters in an SSP file (:mod:`cosim.ssp`).

Written on ``ssd:System``:

- ``ssd:Connectors``: the system inputs and outputs, and each system parameter
  as a connector of ``kind="parameter"`` with its type;
- ``ssd:ParameterBindings``: one inline set :data:`~cosim.ssp_xml.PARAMETER_SET`
  with each system parameter's value (and each system input's start value);
- the bindings of a system parameter to the component parameters it sets, in one
  of two forms (``links``): ``"connections"``, the SSP 1.0 form, an
  ``ssd:Connection`` from the system connector (no ``startElement``) to each
  component parameter; or ``"annotation"``, the same pairs in this master's
  system annotation (``org.wmr-fmi.cosim``: ``cosim:ParameterBindings`` holding
  one ``cosim:Bind parameter element connector`` per pair).

Measured with libcosim 0.11.2 (libcosimpy) and Ecos 0.7.2 (ecospy): both refuse
a connection that starts at a system connector (libcosim: "Unable to create
execution", Ecos: "No element named:"), both accept system connectors of kind
``parameter`` and a system-level binding, and neither applies a system-level
value (the component keeps the FMU's start;
``tests/test_system_parameters_tools.py``). So :func:`cosim.ssp.write_ssp`
writes the annotation form by default and, in both forms, each bound value also
in the component's own binding (derived from the system value); the reader takes
the system value and refuses a component value that differs from it.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

from .errors import SSPError
from .ssp_xml import NS, OUR_TYPE, TYPE_EL, parameter_set, q
from .system import System, Value, split_endpoint

#: the forms of the parameter bindings :func:`write_links` writes (module docstring)
LINK_FORMS = ("annotation", "connections")
_KINDS = ("input", "output", "parameter")


def read_connectors(system: System, sys_el: ET.Element, where: str) -> None:
    """The system connectors of ``sys_el`` into ``system``."""
    for c in sys_el.findall("ssd:Connectors/ssd:Connector", NS):
        name, kind = c.get("name"), c.get("kind")
        w = f"{where}: system connector {name or '(no name)'}"
        if not name:
            raise SSPError(f"{w}: needs a name")
        if kind not in _KINDS:
            raise SSPError(f"{w}: kind {kind!r} is not supported (input, output or parameter)")
        typ = next((t for t in TYPE_EL if c.find(f"ssc:{t}", NS) is not None), "Real")
        if name in system.connectors:
            raise SSPError(f"{where}: two system connectors are named {name!r}")
        try:
            system.add_connector(name, kind, "Integer" if typ == "Enumeration" else typ)
        except Exception as e:  # noqa: BLE001 - a bad name: the file's problem
            raise SSPError(f"{w}: {e}") from None
        if kind == "parameter":
            system.parameter_values[name] = None


def read_connector_link(system: System, ends: dict[str, str | None], text: str,
                        where: str) -> None:
    """A connection with a system connector at one end (no ``start/endElement``)."""
    if not ends["startElement"] and not ends["endElement"]:
        raise SSPError(f"{where}: connection {text}: a connection between two system "
                       "connectors is not supported")
    side, comp = ("start", "end") if not ends["startElement"] else ("end", "start")
    name, elem, var = ends[f"{side}Connector"], ends[f"{comp}Element"], \
        ends[f"{comp}Connector"]
    if not name or not var:
        raise SSPError(f"{where}: connection {text} lacks a connector name")
    conn = system.connectors.get(name)
    want = ("input", "parameter") if side == "start" else ("output",)
    if conn is None or conn.kind not in want:
        raise SSPError(f"{where}: connection {text}: the system has no "
                       f"{' or '.join(want)} connector {name!r} (ssd:System/ssd:Connectors)")
    if elem not in system.instances:
        raise SSPError(f"{where}: connection {text}: no component named {elem!r}")
    system.link_connector(name, f"{elem}.{var}")


def read_annotation_links(system: System, sys_el: ET.Element, where: str) -> None:
    """The ``cosim:Bind`` pairs of the system annotation (module docstring)."""
    for a in sys_el.findall("ssd:Annotations/ssc:Annotation", NS):
        if a.get("type") != OUR_TYPE:
            continue
        for b in a.findall("cosim:ParameterBindings/cosim:Bind", NS):
            name, elem, var = b.get("parameter"), b.get("element"), b.get("connector")
            text = f"{name or '?'} -> {elem or '?'}.{var or '?'}"
            if not (name and elem and var):
                raise SSPError(f"{where}: cosim:Bind {text} needs parameter, element and "
                               "connector")
            read_connector_link(system, {"startElement": None, "startConnector": name,
                                         "endElement": elem, "endConnector": var},
                                text, where)


def apply_bindings(system: System, bindings: list[tuple[str, dict[str, Value]]],
                   where: str) -> None:
    """The system's ``ParameterBindings`` (``[(prefix, {name: value})]``): a system
    parameter's value, a system input's start (on the inputs it feeds) or an
    ``instance.variable`` value; then :func:`reconcile`."""
    for prefix, values in bindings:
        for k, v in values.items():
            if prefix and k.startswith(prefix):
                k = k[len(prefix):]
            conn = system.connectors.get(k)
            if conn is not None and conn.kind == "parameter":
                system.parameter_values[k] = v
                continue
            if conn is not None and conn.kind == "input":
                for name, endpoint in system.connector_links:
                    if name == k:
                        inst, var = split_endpoint(endpoint)
                        system.instances[inst].parameters[var] = v
                continue
            inst, _, var = k.partition(".")
            if inst not in system.instances or not var:
                raise SSPError(f"{where}: system parameter {k!r} names neither a system "
                               "connector nor instance.variable")
            system.instances[inst].parameters[var] = v
    reconcile(system, where)


def reconcile(system: System, where: str) -> None:
    """Drop the component copies of the system parameters' values (written for tools
    that do not apply system bindings); a copy that differs is an error. A parameter
    without a system value takes its copies' value (they must agree)."""
    for name in system.parameter_names():
        copies = {}
        for endpoint in system.bound_to(name):
            inst, var = split_endpoint(endpoint)
            if var in system.instances[inst].parameters:
                copies[endpoint] = system.instances[inst].parameters.pop(var)
        value = system.parameter_values.get(name)
        if value is None and copies:  # no system value: the copies' one value
            value = system.parameter_values[name] = next(iter(copies.values()))
        bad = {e: v for e, v in copies.items() if v != value}
        if bad:
            shown = ", ".join(f"{e} = {v!r}" for e, v in bad.items())
            raise SSPError(f"{where}: system parameter {name} = {value!r}, but the "
                           f"component binding(s) {shown} differ: give them one value")


def write_connectors(system: System, sys_el: ET.Element, starts: dict[str, Value]) -> None:
    """``ssd:Connectors`` of the system and its ``ParameterBindings``: the system
    parameters' values and the system inputs' ``starts``."""
    if not system.connectors:
        return
    conns = ET.SubElement(sys_el, q("ssd", "Connectors"))
    for c in system.connectors.values():
        el = ET.SubElement(conns, q("ssd", "Connector"), {"name": c.name, "kind": c.kind})
        ET.SubElement(el, q("ssc", TYPE_EL[c.type]))
    values = {n: (v, system.connectors[n].type) for n, v in starts.items()}
    values |= {n: (system.parameter_values[n], system.connectors[n].type)
               for n in system.parameter_names() if system.parameter_values.get(n) is not None}
    if values:
        parameter_set(sys_el, values)


def link_ends(system: System, name: str, endpoint: str) -> dict[str, str]:
    """The ``ssd:Connection`` attributes of one system connector link."""
    inst, var = split_endpoint(endpoint)
    if system.connectors[name].kind in ("input", "parameter"):
        return {"startConnector": name, "endElement": inst, "endConnector": var}
    return {"startElement": inst, "startConnector": var, "endConnector": name}


def write_links(system: System, sys_el: ET.Element, cons: ET.Element | None,
                links: str) -> None:
    """The system connector links: as connections under ``cons``; in the ``annotation``
    form (:data:`LINK_FORMS`) the parameter bindings go to the system annotation."""
    if links not in LINK_FORMS:
        raise SSPError(f"parameter links {links!r}: use one of {LINK_FORMS}")
    binds = []
    for name, endpoint in system.connector_links:
        if links == "annotation" and system.connectors[name].kind == "parameter":
            binds.append(link_ends(system, name, endpoint))
        elif cons is not None:
            ET.SubElement(cons, q("ssd", "Connection"), link_ends(system, name, endpoint))
    if binds:
        ann = ET.SubElement(ET.SubElement(sys_el, q("ssd", "Annotations")),
                            q("ssc", "Annotation"), {"type": OUR_TYPE})
        holder = ET.SubElement(ann, q("cosim", "ParameterBindings"))
        for b in binds:
            ET.SubElement(holder, q("cosim", "Bind"), {
                "parameter": b["startConnector"], "element": b["endElement"],
                "connector": b["endConnector"]})
