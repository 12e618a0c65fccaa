"""System parameters (SSP system connectors of kind ``parameter``), on fixture FMUs.

The system: two decay loops ``I1 <-> G1`` and ``I2 <-> G2`` (y' = k y, y0 = 1); the
system parameter ``gain`` binds ``G1.k`` and ``G2.k``. Jacobi with the consistent
exchange is explicit Euler, so y_n = (1 + k h)^n exactly (rounding: 1e-12). The FMU
default k = 1 grows, the system's k = -3 decays: a value that did not travel is
seen at once.

The other tools (libcosim 0.11.2 via libcosimpy, Ecos 0.7.2 via ecospy), measured
here: both refuse a connection from a system connector, both ignore a system-level
value (the FMU's start is used), and both run the file as :func:`write_ssp` writes
it (the bound values copied into each component's binding) with the results of our
master with libcosim's exchange (``exchange="direct"``) to 1e-12 (measured: equal to
the last digit; the decay loops need no extra initialization pass).
"""

from __future__ import annotations

import importlib.util
import warnings
import zipfile
from pathlib import Path

import numpy as np
import pytest
from cosim_fixtures.helpers import fmus
from system_param_tools import run_tool

from cosim import CosimError, SSPError, System, SystemValidationError, read_ssp, simulate
from cosim.scenario import apply_overrides
from cosim.ssp import validate_ssd, write_ssp

K, H, T = -3.0, 0.01, 0.2


def two_loops(k: float | None = K) -> System:
    f = fmus()
    s = System("loops")
    for i in (1, 2):
        s.add_instance(f"I{i}", f["CosimIntegrator"], {"y0": 1.0})
        s.add_instance(f"G{i}", f["CosimGain"])
        s.connect(f"I{i}.y", f"G{i}.u")
        s.connect(f"G{i}.y", f"I{i}.u")
    s.add_parameter("gain", k, ("G1.k",))
    s.expose("G2.k", "gain")
    s.experiment.step_size, s.experiment.stop_time = H, T
    return s


def _euler(k: float, n: int) -> np.ndarray:
    return (1.0 + k * H) ** np.arange(n)


def test_one_value_reaches_every_bound_variable():
    s = two_loops()
    r = s.validate(warn=False)
    assert r.system_parameters == {"gain": ("G1.k", "G2.k")}
    assert s.instance_values("G1") == s.instance_values("G2") == {"k": K}
    d = simulate(s, keep_in_memory=True).data
    for i in (1, 2):
        np.testing.assert_allclose(d[f"I{i}.y"], _euler(K, len(d["time"])), rtol=1e-12)
    s.set_system_parameter("gain", -1.0)
    d = simulate(s, keep_in_memory=True).data
    np.testing.assert_allclose(d["I2.y"], _euler(-1.0, len(d["time"])), rtol=1e-12)


def test_a_bound_variable_is_set_only_through_its_system_parameter():
    s = two_loops()
    with pytest.raises(CosimError, match="G1.k is bound to the system parameter gain: set gain"):
        s.set_parameter("G1", "k", 2.0)
    s.instances["G1"].parameters["k"] = 2.0  # behind the API's back: validate reports it
    with pytest.raises(SystemValidationError, match="instance value 2.0 and is bound to system "
                                                     "parameter gain: set gain only"):
        s.validate(warn=False)
    with pytest.raises(CosimError, match="no system parameter 'gian' \\(have gain\\)"):
        s.set_system_parameter("gian", 1.0)
    s2 = two_loops()
    s2.set_system_parameter("gain", "abc")
    with pytest.raises(SystemValidationError, match="'abc' does not fit type Real"):
        s2.validate(warn=False)


def test_expose_moves_an_instance_value_and_refuses_a_second_one():
    f = fmus()
    s = System("x")
    s.add_instance("A", f["CosimGain"], {"k": 2.0})
    s.add_instance("B", f["CosimGain"], {"k": 3.0})
    s.expose("A.k", "k")
    assert s.parameter_values == {"k": 2.0} and s.instances["A"].parameters == {}
    with pytest.raises(CosimError, match="B.k = 3.0 differs from the system parameter k = 2.0"):
        s.expose("B.k", "k")


def test_scenario_overrides_address_a_system_parameter_by_name():
    s = two_loops()
    apply_overrides(s, {"gain": -2.0}, {})
    assert s.instance_values("G2") == {"k": -2.0}
    from cosim.errors import ScenarioError

    with pytest.raises(ScenarioError, match="G2.k is bound to the system parameter gain"):
        apply_overrides(s, {"G2.k": 1.0}, {})


@pytest.mark.parametrize("links", ["annotation", "connections"])
def test_ssp_roundtrip(tmp_path, links):
    p = write_ssp(two_loops(), tmp_path / "loops.ssp", links=links)
    assert validate_ssd(p) == []
    ssd = zipfile.ZipFile(p).read("SystemStructure.ssd").decode()
    assert '<ssd:Connector name="gain" kind="parameter">' in ssd
    assert ssd.count('<ssv:Parameter name="gain">') == 1  # the system-level value
    assert ssd.count('<ssv:Parameter name="k">') == 2     # the copies for the tools
    from_system = '<ssd:Connection startConnector="gain" endElement="G1" endConnector="k" />'
    assert (from_system in ssd) == (links == "connections")
    assert ('<cosim:Bind parameter="gain" element="G2" connector="k" />' in ssd) == \
        (links == "annotation")
    r = read_ssp(p)
    assert r.parameter_values == {"gain": K} and r.bound_to("gain") == ["G1.k", "G2.k"]
    assert r.instances["G1"].parameters == {}  # the copy is the system's value, not another
    d = simulate(r, keep_in_memory=True).data
    np.testing.assert_allclose(d["I1.y"], _euler(K, len(d["time"])), rtol=1e-12)


def _edit(p: Path, old: str, new: str, count: int = 1) -> Path:
    with zipfile.ZipFile(p) as z:
        items = {i.filename: z.read(i) for i in z.infolist()}
    ssd = items["SystemStructure.ssd"].decode()
    assert ssd.count(old) >= count, old
    items["SystemStructure.ssd"] = ssd.replace(old, new, count).encode()
    out = p.with_name("edited.ssp")
    with zipfile.ZipFile(out, "w") as z:
        for name, data in items.items():
            z.writestr(name, data)
    return out


def test_a_component_copy_that_differs_is_refused(tmp_path):
    p = write_ssp(two_loops(), tmp_path / "loops.ssp")
    bad = _edit(p, '<ssv:Real value="-3.0" />', '<ssv:Real value="-4.0" />', 2)  # G1's copy
    ssd = zipfile.ZipFile(bad).read("SystemStructure.ssd").decode()
    assert ssd.count('value="-3.0"') == 1
    with pytest.raises(SSPError, match="system parameter gain = -4.0, but the component "
                                       "binding\\(s\\) G2.k = -3.0 differ"):
        read_ssp(bad)


# ----------------------------------------------------------------- other tools
_LC = importlib.util.find_spec("libcosimpy") is not None
_ECOS = importlib.util.find_spec("ecospy") is not None


def _tool(tool: str, ssp: Path) -> dict:
    """``tool`` on ``ssp`` in a fresh process: {"ok", "error", "y1", "y2"} (I1.y, I2.y)."""
    got = run_tool(tool, ssp, T, H, ["I1.y", "I2.y"])
    return {**got, "y1": got.get("I1.y", []), "y2": got.get("I2.y", [])}


def _ours(ssp: Path, n: int) -> dict:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = simulate(read_ssp(ssp), algorithm_options={"exchange": "direct"},
                     keep_in_memory=True).data
    return {"y1": d["I1.y"][:n], "y2": d["I2.y"][:n]}


@pytest.mark.parametrize("tool", [
    pytest.param("libcosim", marks=pytest.mark.skipif(not _LC, reason="libcosimpy missing")),
    pytest.param("ecos", marks=pytest.mark.skipif(not _ECOS, reason="ecospy missing"))])
def test_other_tools_run_the_written_file_like_our_master(tmp_path, tool):
    p = write_ssp(two_loops(), tmp_path / "loops.ssp")
    got = _tool(tool, p)
    assert got["ok"], got["error"]
    n = len(got["y1"])
    assert n >= round(T / H)
    ref = _ours(p, n)
    for y in ("y1", "y2"):
        np.testing.assert_allclose(got[y], ref[y], rtol=1e-12, atol=0, err_msg=f"{tool} {y}")
    assert got["y1"][-1] < 0.6  # decays: k = -3 arrived (the default k = 1 grows)


@pytest.mark.parametrize("tool", [
    pytest.param("libcosim", marks=pytest.mark.skipif(not _LC, reason="libcosimpy missing")),
    pytest.param("ecos", marks=pytest.mark.skipif(not _ECOS, reason="ecospy missing"))])
def test_other_tools_neither_apply_system_bindings_nor_accept_their_connections(tmp_path, tool):
    """Why the file carries the copies and the annotation form (cosim.ssp_system)."""
    p = write_ssp(two_loops(), tmp_path / "loops.ssp")
    no_copies = _edit(p, '<ssv:Parameter name="k">\n                    <ssv:Real value="-3.0" />'
                         '\n                  </ssv:Parameter>', "", 2)
    got = _tool(tool, no_copies)
    assert got["ok"], got["error"]
    assert got["y1"][-1] > 1.0  # the FMU default k = 1: the system value was not applied
    refused = _tool(tool, write_ssp(two_loops(), tmp_path / "conn.ssp", links="connections"))
    assert not refused["ok"]


def test_without_a_system_value_the_copies_must_agree(tmp_path):
    p = write_ssp(two_loops(), tmp_path / "loops.ssp")
    system_value = ('<ssv:Parameter name="gain">\n                <ssv:Real value="-3.0" />\n'
                    '              </ssv:Parameter>')
    no_value = _edit(p, system_value, "")
    assert read_ssp(no_value).parameter_values == {"gain": K}  # the copies' one value
    bad = _edit(no_value, '<ssv:Real value="-3.0" />', '<ssv:Real value="-4.0" />')
    with pytest.raises(SSPError, match="G2.k = -3.0 differ"):
        read_ssp(bad)
