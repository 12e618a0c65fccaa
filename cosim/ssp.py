"""Read and write SSP 1.0 systems (``.ssp`` archives, ``.ssd`` files, directories).

Library choice: ``fmpy.ssp.ssd`` reads SSP archives (zip only), but drops the
``DefaultExperiment``, connector types, component annotations and reads the
``LinearTransformation`` of a connection from the ``ssd`` namespace where SSP
1.0 puts it in ``ssc``; ``pyssp-standard`` is not a dependency of this
project. So reading and writing use ElementTree here, and the tests validate
what we write against the SSP 1.0 schemas shipped with fmpy
(:func:`validate_ssd`).

What is read: one flat ``ssd:System`` (nested systems raise :class:`SSPError`),
components (``source`` relative to the archive root or the ``.ssd`` folder),
connectors, the system's own input and output connectors (a connection
without ``startElement`` feeds a component input from a system input, one
without ``endElement`` shows a component output as a system output),
``ParameterBindings`` with an ``.ssv`` ``source`` or inline
``ParameterValues`` (on components, names without prefix or with the binding's
``prefix``; on the system, a system input's name, whose value goes to the
inputs it feeds, or ``instance.variable``), connections with
``ssc:LinearTransformation``, ``DefaultExperiment`` start/stop time, and the
Open Simulation Platform annotations libcosim understands
(``osp:FixedStepAlgorithm baseStepSize``, ``numWorkerThreads``, component
``osp:StepSizeHint``, which becomes the instance's step multiple).

What is written: the same subset; each FMU goes to ``resources/<name>.fmu``;
system connectors with their connections, and a system input's start value
(when an instance parameter sets it on the inputs it feeds) in a system-level
parameter set too. libcosim 0.11.2 and Ecos 0.7.2 refuse connections to system
connectors (libcosim: "Unable to create execution"; Ecos: "No element named:"),
fmu-manipulation-toolbox's SSP import needs them for a container's inputs
and outputs: write systems without connectors for the former;
connectors list every connected or parameterised variable with its type;
each component's values go into one inline parameter set named
:data:`PARAMETER_SET` (libcosim applies it without options, Ecos with
``--parameterSet default``); the default experiment carries ``osp:FixedStepAlgorithm`` with
``numWorkerThreads="0"`` by default (libcosim then calls the FMUs on its own
thread, about 11x faster for small FMUs, PITFALLS) and an annotation of this
master (``org.wmr-fmi.cosim``) naming the algorithm.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from . import ssp_system
from .errors import CosimError, SSPError
from .safefiles import DEFAULT_LIMITS, ArchiveLimits, inside, make_temp_dir, safe_extract
from .ssp_xml import NS, OSP_TYPE, OUR_TYPE, PARAMETER_SET, TYPE_EL, parameter_set
from .ssp_xml import q as _q
from .system import Experiment, System, Value, load_fmu_info

__all__ = ["NS", "PARAMETER_SET", "fmpy_parameter_set", "read_ssp", "system_to_ssd",
           "validate_ssd", "write_ssp"]


def _number(raw: str | None, what: str, where: str, conv: type = float) -> float | int:
    """``raw`` as a finite number, or an :class:`SSPError` naming ``what`` in ``where``."""
    try:
        value = conv(str(raw).strip())
    except (TypeError, ValueError):
        kind = "an integer" if conv is int else "a number"
        raise SSPError(f"{where}: {what} = {raw!r} is not {kind}") from None
    if isinstance(value, float) and not math.isfinite(value):
        raise SSPError(f"{where}: {what} = {raw!r} is not finite")
    return value


def _parse_param_set(ps: ET.Element, where: str) -> dict[str, Value]:
    out: dict[str, Value] = {}
    for p in ps.findall("ssv:Parameters/ssv:Parameter", NS):
        name = p.get("name")
        if name is None:
            raise SSPError(f"{where}: ssv:Parameter without a name")
        for typ in ("Real", "Integer", "Boolean", "String", "Enumeration"):
            e = p.find(f"ssv:{typ}", NS)
            if e is None:
                continue
            raw = e.get("value")
            if raw is None:
                raise SSPError(f"{where}: parameter {name!r} has no value")
            what = f"parameter {name!r} value"
            if typ == "Real":
                out[name] = _number(raw, what, where)
            elif typ == "Integer":
                out[name] = _number(raw, what, where, int)
            elif typ == "Boolean":
                if raw.strip().lower() not in ("true", "false", "1", "0"):
                    raise SSPError(f"{where}: {what} = {raw!r} is not a Boolean (true/false)")
                out[name] = raw.strip().lower() in ("true", "1")
            else:
                out[name] = raw
            break
        else:
            raise SSPError(f"{where}: parameter {name!r} has no supported type element")
    return out


def _parse_xml(path: Path, where: str) -> ET.Element:
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as e:
        raise SSPError(f"{where}: not well-formed XML ({e})") from e
    except OSError as e:
        raise SSPError(f"{where}: cannot be read ({e.strerror or e})") from e


def _bindings(elem: ET.Element, base: Path, label: str, where: str
              ) -> list[tuple[str, dict[str, Value]]]:
    """(prefix, {name: value}) for each ParameterBinding of ``elem``."""
    out = []
    for b in elem.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS):
        prefix = b.get("prefix", "")
        src = b.get("source")
        if src is not None:
            path = inside(base, src, f"{where}: parameter binding source", SSPError)
            ssv_where = f"{label} ({src})"
            if not path.is_file():
                raise SSPError(f"{where}: parameter set {src!r} not found")
            root = _parse_xml(path, ssv_where)
            ps = root if root.tag == _q("ssv", "ParameterSet") else root.find("ssv:ParameterSet",
                                                                               NS)
            if ps is None:
                raise SSPError(f"{ssv_where}: no ssv:ParameterSet")
            out.append((prefix, _parse_param_set(ps, ssv_where)))
        for ps in b.findall("ssd:ParameterValues/ssv:ParameterSet", NS):
            out.append((prefix, _parse_param_set(ps, where)))
    return out


def _osp(elem: ET.Element, tag: str) -> ET.Element | None:
    for a in elem.findall("ssd:Annotations/ssc:Annotation", NS):
        if a.get("type") == OSP_TYPE:
            found = a.find(f".//osp:{tag}", NS)
            if found is not None:
                return found
    return None


def _ours(elem: ET.Element) -> ET.Element | None:
    for a in elem.findall("ssd:Annotations/ssc:Annotation", NS):
        if a.get("type") == OUR_TYPE:
            return a.find("cosim:Settings", NS)
    return None


def _locate(p: Path, extract_dir: str | Path | None, limits: ArchiveLimits
            ) -> tuple[Path, Path, str]:
    """(SSD file, base folder, label naming the user's file) of an archive, file or folder."""
    if p.is_dir():
        return p / "SystemStructure.ssd", p, str(p / "SystemStructure.ssd")
    if zipfile.is_zipfile(p):
        base = Path(extract_dir) if extract_dir is not None else Path(make_temp_dir("ssp-"))
        safe_extract(p, base, str(p), SSPError, limits)
        return base / "SystemStructure.ssd", base, f"{p} (SystemStructure.ssd)"
    if p.suffix.lower() == ".ssp":
        raise SSPError(f"{p}: not a zip archive (an .ssp file is a zip holding "
                       "SystemStructure.ssd and resources/)")
    return p, p.parent, str(p)


def _experiment(root: ET.Element, where: str) -> tuple[Experiment, float | None]:
    exp = Experiment()
    de = root.find("ssd:DefaultExperiment", NS)
    base_step = None
    if de is None:
        return exp, None
    w = f"{where}: DefaultExperiment"
    exp.start_time = _number(de.get("startTime", 0.0), "startTime", w)
    if de.get("stopTime") is not None:
        exp.stop_time = _number(de.get("stopTime"), "stopTime", w)
    if exp.stop_time <= exp.start_time:
        raise SSPError(f"{w}: stopTime {exp.stop_time} is not after startTime {exp.start_time}")
    fs = _osp(de, "FixedStepAlgorithm")
    if fs is not None and fs.get("baseStepSize"):
        base_step = _number(fs.get("baseStepSize"), "osp:FixedStepAlgorithm baseStepSize", w)
        exp.step_size = base_step
    ours = _ours(de)
    if ours is not None:
        exp.algorithm = ours.get("algorithm", exp.algorithm)
        if ours.get("stepSize"):
            exp.step_size = _number(ours.get("stepSize"), "stepSize", w)
    if exp.step_size is not None and exp.step_size <= 0:
        raise SSPError(f"{w}: step size {exp.step_size} must be > 0")
    return exp, base_step


def read_ssp(path: str | Path, extract_dir: str | Path | None = None,
             limits: ArchiveLimits = DEFAULT_LIMITS) -> System:
    """Read an ``.ssp`` archive, an ``.ssd`` file or a directory holding
    ``SystemStructure.ssd`` into a :class:`System`. An archive is extracted
    (with ``limits``, see :mod:`cosim.safefiles`) to ``extract_dir`` (default: a
    temporary folder removed by :func:`cosim.safefiles.cleanup_temp`, at the end
    of the enclosing :func:`~cosim.safefiles.temp_scope`, or at exit). Errors
    name the user's file, never the extraction folder."""
    p = Path(path)
    if not p.exists():
        raise SSPError(f"{p} does not exist")
    ssd, base, where = _locate(p, extract_dir, limits)
    if not ssd.is_file():
        raise SSPError(f"{p}: no SystemStructure.ssd")
    root = _parse_xml(ssd, where)
    if root.tag != _q("ssd", "SystemStructureDescription"):
        raise SSPError(f"{where}: root element is {root.tag}, not "
                       "ssd:SystemStructureDescription")
    sys_el = root.find("ssd:System", NS)
    if sys_el is None:
        raise SSPError(f"{where}: no ssd:System")
    if sys_el.find("ssd:Elements/ssd:System", NS) is not None:
        raise SSPError(f"{where}: nested systems are not supported")
    exp, base_step = _experiment(root, where)
    system = System(sys_el.get("name", root.get("name", "system")), exp)
    system.annotations["source"] = str(p)
    _read_components(system, sys_el, base, str(p), where, base_step)
    ssp_system.read_connectors(system, sys_el, where)
    _read_connections(system, sys_el, where)
    ssp_system.read_annotation_links(system, sys_el, where)
    ssp_system.apply_bindings(system, _bindings(sys_el, base, str(p), f"{where}: system"),
                              f"{where}: system")
    return system


def _read_components(system: System, sys_el: ET.Element, base: Path, label: str, where: str,
                     base_step: float | None) -> None:
    for comp in sys_el.findall("ssd:Elements/ssd:Component", NS):
        name = comp.get("name")
        src = comp.get("source")
        if not name or not src:
            raise SSPError(f"{where}: ssd:Component {name or '(no name)'} needs a name and a "
                           "source")
        cw = f"{where}: component {name!r}"
        if comp.get("type", "application/x-fmu-sharedlibrary") != \
                "application/x-fmu-sharedlibrary":
            raise SSPError(f"{cw}: type {comp.get('type')} is not an FMU")
        fmu = inside(base, src, f"{cw} source", SSPError)
        if not fmu.is_file():
            raise SSPError(f"{cw}: source {src!r} is not in the archive / folder")
        try:
            load_fmu_info(fmu)
        except CosimError as e:  # name the user's file, not the extraction folder
            raise SSPError(f"{cw}: source {src!r}: " +
                           str(e).replace(f"FMU {fmu}: ", "").replace(str(fmu), src)) from None
        params: dict[str, Value] = {}
        for prefix, values in _bindings(comp, base, label, cw):
            for k, v in values.items():
                if prefix and k.startswith(prefix):
                    k = k[len(prefix):]
                params[k] = v
        mult = 1
        hint = _osp(comp, "StepSizeHint")
        if hint is not None and base_step:
            mult = max(1, round(_number(hint.get("value"), "osp:StepSizeHint value", cw)
                                / base_step))
        if name in system.instances:
            raise SSPError(f"{where}: two components are named {name!r}")
        system.add_instance(name, fmu, params, mult)


def _read_connections(system: System, sys_el: ET.Element, where: str) -> None:
    for c in sys_el.findall("ssd:Connections/ssd:Connection", NS):
        ends = {k: c.get(k) for k in ("startElement", "startConnector", "endElement",
                                       "endConnector")}
        shown = {k: v or "?" for k, v in ends.items()}
        text = f"{shown['startElement']}.{shown['startConnector']} -> " \
               f"{shown['endElement']}.{shown['endConnector']}"
        if not ends["startElement"] or not ends["endElement"]:
            ssp_system.read_connector_link(system, ends, text, where)
            continue
        missing = [k for k, v in ends.items() if not v]
        if missing:
            raise SSPError(f"{where}: connection {text} lacks the attribute(s) "
                           f"{', '.join(missing)}")
        lt = c.find("ssc:LinearTransformation", NS)
        if lt is None:
            lt = c.find("ssd:LinearTransformation", NS)
        factor = offset = None
        if lt is not None:
            w = f"{where}: connection {text}: LinearTransformation"
            factor = _number(lt.get("factor", 1.0), "factor", w)
            offset = _number(lt.get("offset", 0.0), "offset", w)
        system.connect(f"{ends['startElement']}.{ends['startConnector']}",
                       f"{ends['endElement']}.{ends['endConnector']}", factor, offset)


def system_to_ssd(system: System, fmu_sources: dict[str, str], num_worker_threads: int | None
                  = 0, links: str = "annotation") -> ET.Element:
    """The ``SystemStructureDescription`` element of ``system`` (``links``: the form of
    the system parameters' bindings, :data:`cosim.ssp_system.LINK_FORMS`)."""
    root = ET.Element(_q("ssd", "SystemStructureDescription"),
                      {"name": system.name, "version": "1.0"})
    sys_el = ET.SubElement(root, _q("ssd", "System"), {"name": system.name})
    ssp_system.write_connectors(system, sys_el, _input_starts(system))
    elements = ET.SubElement(sys_el, _q("ssd", "Elements"))
    used: dict[str, set[str]] = {n: set() for n in system.instances}
    for c in system.connections:
        used.setdefault(c.src_instance, set()).add(c.src_variable)
        used.setdefault(c.dst_instance, set()).add(c.dst_variable)
    for _, endpoint in system.connector_links:
        inst, _, var = endpoint.partition(".")
        used.setdefault(inst, set()).add(var)
    exp = system.experiment
    for inst in system.instances.values():
        info = load_fmu_info(inst.fmu)
        comp = ET.SubElement(elements, _q("ssd", "Component"), {
            "name": inst.name, "type": "application/x-fmu-sharedlibrary",
            "source": fmu_sources[inst.name]})
        values = system.instance_values(inst.name)  # with the system parameters' (module doc)
        names = sorted(used[inst.name] | set(values),
                       key=lambda n: info.variables[n].vr if n in info.variables else -1)
        if names:
            conns = ET.SubElement(comp, _q("ssd", "Connectors"))
            for n in names:
                v = info.variables.get(n)
                if v is None:
                    raise SSPError(f"{inst.name}: {info.model_name} has no variable {n!r}")
                kind = v.causality if v.causality in ("input", "output", "parameter",
                                                       "calculatedParameter") else "parameter"
                el = ET.SubElement(conns, _q("ssd", "Connector"), {"name": n, "kind": kind})
                ET.SubElement(el, _q("ssc", TYPE_EL[v.type]))
        if values:
            parameter_set(comp, {n: (value, info.variables[n].type)
                                 for n, value in values.items()})
        if inst.step_multiple > 1 and exp.step_size:
            ann = ET.SubElement(comp, _q("ssd", "Annotations"))
            a = ET.SubElement(ann, _q("ssc", "Annotation"), {"type": OSP_TYPE})
            ET.SubElement(a, _q("osp", "StepSizeHint"),
                          {"value": repr(inst.step_multiple * exp.step_size)})
    _write_connections(system, sys_el, links)
    de = ET.SubElement(root, _q("ssd", "DefaultExperiment"), {
        "startTime": repr(float(exp.start_time)), "stopTime": repr(float(exp.stop_time))})
    ann = ET.SubElement(de, _q("ssd", "Annotations"))
    if exp.step_size:
        a = ET.SubElement(ann, _q("ssc", "Annotation"), {"type": OSP_TYPE})
        alg = ET.SubElement(a, _q("osp", "Algorithm"))
        attrs = {"baseStepSize": repr(float(exp.step_size))}
        if num_worker_threads is not None:
            attrs["numWorkerThreads"] = str(int(num_worker_threads))
        ET.SubElement(alg, _q("osp", "FixedStepAlgorithm"), attrs)
    a = ET.SubElement(ann, _q("ssc", "Annotation"), {"type": OUR_TYPE})
    attrs = {"algorithm": exp.algorithm}
    if exp.step_size:
        attrs["stepSize"] = repr(float(exp.step_size))
    ET.SubElement(a, _q("cosim", "Settings"), attrs)
    return root


def _write_connections(system: System, sys_el: ET.Element, links: str) -> None:
    """``ssd:Connections``: component to component, then those of the system connectors
    (:func:`cosim.ssp_system.write_links`)."""
    conn_links = [n for n, _ in system.connector_links if links == "connections" or
                  system.connectors[n].kind != "parameter"]
    cons = ET.SubElement(sys_el, _q("ssd", "Connections")) \
        if system.connections or conn_links else None
    for c in system.connections:
        el = ET.SubElement(cons, _q("ssd", "Connection"), {
            "startElement": c.src_instance, "startConnector": c.src_variable,
            "endElement": c.dst_instance, "endConnector": c.dst_variable})
        if c.factor is not None or c.offset is not None:
            ET.SubElement(el, _q("ssc", "LinearTransformation"), {
                "factor": repr(1.0 if c.factor is None else float(c.factor)),
                "offset": repr(0.0 if c.offset is None else float(c.offset))})
    ssp_system.write_links(system, sys_el, cons, links)


def _input_starts(system: System) -> dict[str, Value]:
    """The start value of each system input whose inputs have an instance value."""
    starts: dict[str, Value] = {}
    for c in system.connectors.values():
        ends = [e.partition(".") for n, e in system.connector_links if n == c.name]
        if c.kind == "input" and any(var in system.instances[inst].parameters
                                     for inst, _, var in ends if inst in system.instances):
            start = system.connector_start(c.name)
            if start is None:
                fed = ", ".join(f"{inst}.{var}" for inst, _, var in ends)
                raise SSPError(f"system input {c.name}: the inputs it feeds ({fed}) have "
                               "different values; give them one value")
            starts[c.name] = start
    return starts


def write_ssp(system: System, out: str | Path, num_worker_threads: int | None = 0,
              links: str = "annotation") -> Path:
    """Write ``system`` as an ``.ssp`` archive (FMUs copied into ``resources/``).

    ``num_worker_threads``: written into the libcosim annotation (None: left out);
    ``links``: the form of the system parameters' bindings (:mod:`cosim.ssp_system`:
    ``"annotation"`` runs in libcosim and Ecos, ``"connections"`` is SSP 1.0's)."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    sources: dict[str, str] = {}
    files: dict[str, Path] = {}
    for inst in system.instances.values():
        fmu = Path(inst.fmu).resolve()
        name = fmu.name
        k = 1
        while name in files and files[name] != fmu:
            name = f"{fmu.stem}_{k}{fmu.suffix}"
            k += 1
        files[name] = fmu
        sources[inst.name] = f"resources/{name}"
    root = system_to_ssd(system, sources, num_worker_threads, links)
    ET.indent(root)
    xml = ET.tostring(root, encoding="utf-8", xml_declaration=True)
    tmp = out.with_suffix(out.suffix + ".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("SystemStructure.ssd", xml)
        for name, fmu in files.items():
            zf.write(fmu, f"resources/{name}")
    tmp.replace(out)
    return out


def fmpy_parameter_set(path: str | Path, name: str = PARAMETER_SET):
    """The parameter values of the SSP ``path`` (every component's bindings, as
    :func:`read_ssp` reads them) as one ``fmpy.ssp.ssd.ParameterSet`` with names
    ``instance.variable``: what ``fmpy.ssp.simulation.simulate_ssp(...,
    parameter_set=...)`` applies, since it ignores the file's own bindings."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    system = read_ssp(path)
    return ParameterSet(name=name, parameters=[
        Parameter(name=f"{inst.name}.{var}", value=value)
        for inst in system.instances.values() for var, value in inst.parameters.items()])


def validate_ssd(path: str | Path) -> list[str]:
    """Problems found by the SSP 1.0 schema (shipped with fmpy) in an archive's SSD."""
    from fmpy.ssp import ssd as fssd
    from lxml import etree

    p = Path(path)
    if zipfile.is_zipfile(p):
        with zipfile.ZipFile(p) as zf:
            tree = etree.parse(zf.open("SystemStructure.ssd"))
    else:
        tree = etree.parse(str(p))
    schema = etree.XMLSchema(file=str(Path(fssd.__file__).parent / "schema" /
                                      "SystemStructureDescription.xsd"))
    if schema.validate(tree):
        return []
    return [f"line {e.line}: {e.message}" for e in schema.error_log]
