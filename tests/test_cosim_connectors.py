"""System connectors (SSP ``ssd:System/ssd:Connectors``): building, validation, SSP
round trip and runs, on fixture FMUs with closed-form results.

The system: a system input ``u_ext`` feeds ``G.u`` (gain k = -2), ``G.y`` feeds the
integrator ``I`` (y' = u, y0 = 0), and ``I.y`` is shown as system output ``y_out``.
Closed with the start value 2.5 on ``u_ext``: I.y(t) = -5 t exactly (explicit
Euler integrates a constant exactly, up to rounding: 1e-12).
"""

from __future__ import annotations

import warnings
import zipfile

import numpy as np
import pytest
from cosim_fixtures.helpers import fmus

from cosim import SSPError, System, SystemValidationError, read_ssp, simulate
from cosim.ssp import validate_ssd, write_ssp


def open_system(start: float | None = 2.5) -> System:
    f = fmus()
    s = System("open")
    s.add_instance("G", f["CosimGain"], {"k": -2.0})
    s.add_instance("I", f["CosimIntegrator"])
    s.connect("G.y", "I.u")
    s.expose("G.u", "u_ext")
    s.expose("I.y", "y_out")
    if start is not None:
        s.set_parameter("G", "u", start)
    s.experiment.step_size = 0.1
    s.experiment.stop_time = 1.0
    return s


def _run(s: System) -> dict:
    return simulate(s, keep_in_memory=True).data


def test_system_input_feeds_its_input_and_is_not_unconnected():
    s = open_system()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no "is not connected" warning for G.u
        r = s.validate()
    assert r.unconnected_inputs == {}
    assert r.system_inputs == {"u_ext": {"G.u": 2.5}}
    assert r.system_outputs == {"y_out": "I.y"}
    assert s.connector_start("u_ext") == 2.5
    d = _run(s)
    np.testing.assert_allclose(d["I.y"], -5.0 * d["time"], rtol=0, atol=1e-12)


def test_ssp_roundtrip_with_system_connectors(tmp_path):
    s = open_system()
    p = write_ssp(s, tmp_path / "open.ssp")
    assert validate_ssd(p) == []
    with zipfile.ZipFile(p) as zf:
        ssd = zf.read("SystemStructure.ssd").decode()
    assert '<ssd:Connection startConnector="u_ext" endElement="G" endConnector="u" />' in ssd
    assert '<ssd:Connection startElement="I" startConnector="y" endConnector="y_out" />' in ssd
    assert '<ssv:Parameter name="u_ext">' in ssd  # the start value, system level
    s2 = read_ssp(p)
    assert s2.connectors == s.connectors and s2.connector_links == s.connector_links
    assert s2.instances["G"].parameters == {"k": -2.0, "u": 2.5}
    np.testing.assert_array_equal(_run(s2)["I.y"], _run(s)["I.y"])


def test_system_level_start_value_reaches_the_inputs(tmp_path):
    """A system-level binding naming the system input sets every input it feeds
    (and wins over the component's own value, SSP's order of bindings)."""
    p = write_ssp(open_system(), tmp_path / "open.ssp")
    with zipfile.ZipFile(p) as zf:
        entries = {n: zf.read(n) for n in zf.namelist()}
    ssd = entries["SystemStructure.ssd"].decode()
    i = ssd.index('<ssv:Parameter name="u_ext">')
    j = ssd.index('value="2.5"', i)
    entries["SystemStructure.ssd"] = (ssd[:j] + 'value="4.0"' + ssd[j + 11:]).encode()
    q = tmp_path / "edited.ssp"
    with zipfile.ZipFile(q, "w") as zf:
        for n, b in entries.items():
            zf.writestr(n, b)
    d = _run(read_ssp(q))
    np.testing.assert_allclose(d["I.y"], -8.0 * d["time"], rtol=0, atol=1e-12)


def test_connector_problems_reported_at_once():
    f = fmus()
    s = System("bad")
    s.add_instance("G", f["CosimGain"])
    s.add_instance("I", f["CosimIntegrator"])
    s.connect("G.y", "I.u")
    s.add_connector("a", "input")
    s.link_connector("a", "I.u")           # I.u is driven by G.y already
    s.link_connector("a", "G.y")           # an output fed by a system input
    s.add_connector("n", "input", "Integer")
    s.link_connector("n", "G.u")           # Integer connector to a Real input
    s.add_connector("out", "output")       # linked to nothing
    s.link_connector("nope", "G.u")        # no such connector
    with pytest.raises(SystemValidationError) as ei:
        s.validate(warn=False)
    kinds = sorted(p.kind for p in ei.value.problems)
    assert kinds == ["causality", "driven-twice", "type", "unknown-connector",
                     "unknown-connector"]
    msg = str(ei.value)
    assert "I.u: driven by G.y and by system input a" in msg
    assert "system output out" in msg and "no connector 'nope'" in msg


def test_build_errors_name_the_fix():
    s = open_system()
    with pytest.raises(Exception, match="kind 'state' is not supported"):
        s.add_connector("p", "state")
    with pytest.raises(Exception, match="exists already"):
        s.add_connector("u_ext", "input")
    with pytest.raises(Exception, match="a name without '.'"):
        s.add_connector("G.k", "parameter")
    with pytest.raises(Exception, match="is an input, not a parameter: cannot bind G.k"):
        s.expose("G.k", "u_ext")


def test_fan_out_with_different_values_is_refused_when_written(tmp_path):
    f = fmus()
    s = System("fan")
    s.add_instance("G1", f["CosimGain"], {"u": 1.0})
    s.add_instance("G2", f["CosimGain"], {"u": 2.0})
    s.expose("G1.u", "u")
    s.expose("G2.u", "u")  # one system input feeding two inputs
    assert s.validate(warn=False).system_inputs == {"u": {"G1.u": 1.0, "G2.u": 2.0}}
    assert s.connector_start("u") is None
    with pytest.raises(SSPError, match=r"system input u: the inputs it feeds \(G1.u, G2.u\)"):
        write_ssp(s, tmp_path / "fan.ssp")


def test_expose_unconnected_inputs():
    f = fmus()
    s = System("free")
    s.add_instance("G1", f["CosimGain"])
    s.add_instance("G2", f["CosimGain"])
    s.add_instance("I", f["CosimIntegrator"])
    s.connect("G1.y", "I.u")
    assert s.expose_unconnected_inputs() == ["G1.u", "G2.u"]  # "u" is ambiguous
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert s.validate().unconnected_inputs == {}


@pytest.mark.parametrize("edit, culprit", [
    (('startConnector="u_ext"', 'startConnector="nothing"'),
     "no input or parameter connector 'nothing'"),
    (('endElement="G" endConnector="u"', 'endElement="X" endConnector="u"'),
     "no component named 'X'"),
    (('startElement="I" startConnector="y" ', ""), "between two system connectors"),
    (('name="u_ext" kind="input"', 'name="u_ext" kind="state"'),
     "kind 'state' is not supported"),
])
def test_bad_system_connectors_in_a_file(tmp_path, edit, culprit):
    p = write_ssp(open_system(), tmp_path / "open.ssp")
    with zipfile.ZipFile(p) as zf:
        entries = {n: zf.read(n) for n in zf.namelist()}
    ssd = entries["SystemStructure.ssd"].decode()
    assert edit[0] in ssd
    entries["SystemStructure.ssd"] = ssd.replace(edit[0], edit[1], 1).encode()
    q = tmp_path / "bad.ssp"
    with zipfile.ZipFile(q, "w") as zf:
        for n, b in entries.items():
            zf.writestr(n, b)
    with pytest.raises(SSPError) as ei:
        read_ssp(q)
    assert "bad.ssp" in str(ei.value) and culprit in str(ei.value)


def test_info_lists_the_system_connectors(tmp_path, capsys):
    import json

    from cosim.cli import main

    p = write_ssp(open_system(), tmp_path / "open.ssp")
    assert main(["info", str(p)]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["system_inputs"] == {"u_ext": {"G.u": 2.5}}
    assert info["system_outputs"] == {"y_out": "I.y"}
    assert info["unconnected_inputs"] == {}
