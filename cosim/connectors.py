"""Checks of a system's own connectors (SSP system connectors; :mod:`cosim.system`).

An input connector feeds component inputs (each input is driven once: by a
connection or by one system input); an output connector shows exactly one
component output; a parameter connector (a system parameter) binds component
parameters, each at most once and none that also has an instance value, and its
value must fit each of them; kinds and types must agree. Problems are collected,
as in :meth:`cosim.system.System.validate`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from .errors import CosimError, Problem
from .values import INT_TYPES, value_fits

if TYPE_CHECKING:
    from .system import Connection, FMUInfo, System, SystemConnector, VariableInfo


def split_endpoint(endpoint: str) -> tuple[str, str]:
    """``"inst.var.x"`` -> ``("inst", "var.x")``."""
    inst, sep, var = endpoint.partition(".")
    if not sep or not inst or not var:
        raise CosimError(f"endpoint {endpoint!r} is not of the form INSTANCE.VARIABLE")
    return inst, var


def check_connectors(system: System, infos: Mapping[str, FMUInfo],
                     driven: Mapping[str, Connection], problems: list[Problem]
                     ) -> tuple[dict[str, list[str]], dict[str, str], dict[str, tuple[str, ...]]]:
    """The links of the system connectors, checked: ({input: [endpoints]},
    {output: endpoint}, {parameter: (endpoints,)}); problems noted."""
    sys_in: dict[str, list[str]] = {n: [] for n, c in system.connectors.items()
                                    if c.kind == "input"}
    sys_out: dict[str, str] = {}
    sys_par: dict[str, list[str]] = {n: [] for n, c in system.connectors.items()
                                     if c.kind == "parameter"}
    fed: dict[str, str] = {}
    for name, endpoint in system.connector_links:
        where = f"system connector {name} <-> {endpoint}"
        conn = system.connectors.get(name)
        if conn is None:
            problems.append(Problem("unknown-connector", where,
                                    f"the system has no connector {name!r}"))
            continue
        v = _endpoint(system, endpoint, conn, infos, where, problems)
        if v is None:
            continue
        if conn.kind == "parameter":
            _check_bound(system, name, endpoint, v, fed, problems)
            sys_par[name].append(endpoint)
        elif conn.kind == "input":
            if endpoint in driven or endpoint in fed:
                other = driven[endpoint].src if endpoint in driven else \
                    f"system input {fed[endpoint]}"
                problems.append(Problem("driven-twice", endpoint,
                                        f"driven by {other} and by system input {name}"))
            fed[endpoint] = name
            sys_in[name].append(endpoint)
        elif name in sys_out:
            problems.append(Problem("driven-twice", f"system output {name}",
                                    f"shows {sys_out[name]} and {endpoint}"))
        else:
            sys_out[name] = endpoint
    for name, c in system.connectors.items():
        if c.kind == "output" and name not in sys_out:
            problems.append(Problem("unknown-connector", f"system output {name}",
                                    "is linked to no component output"))
    return sys_in, sys_out, {n: tuple(e) for n, e in sys_par.items()}


def _check_bound(system: System, name: str, endpoint: str, v: VariableInfo,
                 bound: dict[str, str], problems: list[Problem]) -> None:
    """One variable bound to the system parameter ``name``: once, no instance value of its
    own, not a constant, and the parameter's value fits its type."""
    where = f"system parameter {name} <-> {endpoint}"
    if endpoint in bound:
        problems.append(Problem("driven-twice", endpoint, f"bound to system parameter "
                                                          f"{bound[endpoint]} and to {name}"))
    bound[endpoint] = name
    inst, var = split_endpoint(endpoint)
    if var in system.instances[inst].parameters:
        problems.append(Problem("parameter", endpoint,
                                f"has the instance value {system.instances[inst].parameters[var]!r}"
                                f" and is bound to system parameter {name}: set {name} only"))
    if v.variability == "constant":
        problems.append(Problem("parameter", where, "a constant cannot be bound"))
    value = system.parameter_values.get(name)
    if value is not None and not value_fits(v.type, value):
        problems.append(Problem("parameter", where,
                                f"value {value!r} does not fit type {v.type}"))


def _endpoint(system: System, endpoint: str, conn: SystemConnector,
              infos: Mapping[str, FMUInfo], where: str,
              problems: list[Problem]) -> VariableInfo | None:
    inst, var = split_endpoint(endpoint)
    if inst not in system.instances:
        problems.append(Problem("unknown-instance", where, f"no instance named {inst!r}"))
        return None
    if inst not in infos:
        return None
    v = infos[inst].variables.get(var)
    if v is None:
        problems.append(Problem("unknown-variable", where,
                                f"{infos[inst].model_name} has no variable {var!r}"))
        return None
    if v.causality != conn.kind:
        problems.append(Problem("causality", where,
                                f"{endpoint} is {'an' if v.causality[0] in 'aeiou' else 'a'}"
                                f" {v.causality}; a system {conn.kind} links to "
                                f"{'a' if conn.kind == 'parameter' else 'an'} {conn.kind} of a "
                                "component"))
        return None
    same = v.type == conn.type or (v.type in INT_TYPES and conn.type in INT_TYPES)
    if not same:
        problems.append(Problem("type", where, f"the connector is {conn.type}, "
                                               f"{endpoint} is {v.type}"))
        return None
    return v
