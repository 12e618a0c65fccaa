"""Master behaviour the other cosim tests leave out, against closed forms on fixture FMUs.

Adaptive stepping with a Gauss-Seidel base, its minimum-step policy (``on_min_step``),
``levels`` and ``max_factor``; Gauss-Seidel and adaptive with step multiples; unit
conversion with offsets and the message for a unit without a UnitDefinition.
Exact comparisons use 1e-12: the fixture integrator is exact under zero-order hold,
so each scheme's result is a finite sum that the test evaluates itself.
"""

from __future__ import annotations

import shutil
import warnings

import numpy as np
import pytest
from cosim_fixtures.helpers import chain_system, decay_system, fmus

from cosim import CosimError, System, simulate
from cosim.errors import CosimWarning, ScenarioError, StepSizeError
from wmr_fmi_tools.modeldesc import add_unit_definitions, patch_fmu, set_units

W = 5.0


def _chain() -> System:
    """src -> g -> i -> sink: i.y' = 3 sin(W t) (units overridden). The sink connects
    i.y, so the adaptive error estimate (connected continuous outputs) sees it."""
    s = chain_system(W)
    s.add_instance("sink", fmus()["CosimGain"])
    s.connect("i.y", "sink.u", factor=1.0)
    return s


def _adaptive(system, **opts):
    return simulate(system, stop_time=1.0, step_size=0.25, algorithm="adaptive",
                    algorithm_options=opts, keep_in_memory=True)


@pytest.mark.parametrize("base", ["gauss-seidel", "jacobi"])
def test_adaptive_base_scheme_is_used(base):
    """A tolerance no step meets drives every step down to one tick (h / 2**levels, here
    h/4; each forced step is accepted, the next doubled try is rejected and rolled back).
    Each tick adds 3 tick sin(W t) to i.y, with t the tick's end under a Gauss-Seidel base
    (the source has stepped first) and its start under Jacobi: exact sums, which also
    show that the rejected tries leave no trace (plant: base ignored -> the other sum,
    off by > 1e-2)."""
    with pytest.warns(CosimWarning, match="minimum"):
        r = _adaptive(_chain(), base=base, levels=2, rtol=1e-15, atol=1e-15)
    t, y = r.data["time"], r.data["i.y"]
    st = r.summary["algorithm_stats"]
    assert t[-1] == 1.0 and st["h_max"] == st["h_min"] == 0.0625 and st["rejected"] > 0
    k = np.arange(16)  # the 16 ticks of 1/16 s
    ends = np.sin(W * (k + 1) / 16) if base == "gauss-seidel" else np.sin(W * k / 16)
    other = np.sin(W * k / 16) if base == "gauss-seidel" else np.sin(W * (k + 1) / 16)
    sums = np.concatenate([[0.0], np.cumsum(3 / 16 * ends)])  # a row per accepted step
    wrong = np.concatenate([[0.0], np.cumsum(3 / 16 * other)])
    np.testing.assert_allclose(y, sums, rtol=1e-12, atol=1e-14)
    assert np.max(np.abs(wrong - y)) > 1e-2


def test_adaptive_levels_and_max_factor():
    """Step sizes are multiples of tick = h / 2**levels, and with a tolerance loose enough
    that every step is accepted and doubled, the step grows to exactly h * max_factor."""
    r = _adaptive(decay_system(), levels=3, rtol=1e-4, atol=1e-8)
    dt = np.diff(r.data["time"])
    ticks = dt / (0.25 / 2**3)
    np.testing.assert_allclose(ticks, np.round(ticks), rtol=0, atol=1e-9)
    assert r.summary["algorithm_stats"]["h_min"] < 0.25
    loose = simulate(decay_system(), stop_time=8.0, step_size=0.25, algorithm="adaptive",
                     algorithm_options={"rtol": 1e3, "atol": 1e3, "max_factor": 4},
                     keep_in_memory=True).summary["algorithm_stats"]
    assert loose["h_max"] == pytest.approx(4 * 0.25) and loose["rejected"] == 0
    with pytest.raises(ScenarioError, match="levels must be >= 1"):
        _adaptive(decay_system(), levels=0)


def test_adaptive_min_step_warns_or_fails(tmp_path):
    """A tolerance no step can meet: with levels=1 the step bottoms out at h/2. Default
    "warn": one CosimWarning, the run completes counting the forced steps; "error": a
    StepSizeError naming the minimum and the time, and the summary says the run failed."""
    with pytest.warns(CosimWarning, match="adaptive step at its minimum"):
        r = _adaptive(decay_system(), levels=1, rtol=1e-14, atol=1e-14)
    st = r.summary["algorithm_stats"]
    assert r.data["time"][-1] == 1.0 and st["min_step_forced"] == 8 and st["h_max"] == 0.125
    with pytest.raises(StepSizeError, match=r"minimum 0\.125 s at t = 0 s"):
        simulate(decay_system(), tmp_path, stop_time=1.0, step_size=0.25, algorithm="adaptive",
                 algorithm_options={"levels": 1, "rtol": 1e-14, "atol": 1e-14,
                                    "on_min_step": "error"})
    assert '"failed"' in (tmp_path / "summary.json").read_text()
    with pytest.raises(ScenarioError, match="on_min_step must be 'warn' or 'error'"):
        _adaptive(decay_system(), on_min_step="ignore")


def test_gauss_seidel_with_step_multiple():
    """The integrator (step_multiple 4) steps at ticks 0, 4, 8 over 4 h with its input
    held. Under Gauss-Seidel it steps after the source and the gain, so the held input is
    3 sin(W t) at the end of the *first* tick of its step, t = (n + 1) h; its output is
    held (causal) until the macro time reaches the step's end."""
    h, n = 0.05, 12
    s = _chain()
    s.instances["i"].step_multiple = 4
    d = simulate(s, stop_time=n * h, step_size=h, algorithm="gauss-seidel",
                 keep_in_memory=True).data
    y = [0.0]
    acc = 0.0
    for k in range(1, n + 1):
        if k % 4 == 0:
            acc += 4 * h * 3 * np.sin(W * (k - 4 + 1) * h)
        y.append(acc)
    np.testing.assert_allclose(d["i.y"], y, rtol=1e-12, atol=1e-14)


def test_adaptive_steps_every_instance_every_step():
    """Documented: the adaptive scheme ignores step multiples (it steps every instance at
    every step), so a step_multiple changes nothing."""
    plain = _adaptive(_chain(), base="gauss-seidel").data
    s = _chain()
    s.instances["i"].step_multiple = 4
    multi = _adaptive(s, base="gauss-seidel").data
    np.testing.assert_array_equal(multi["time"], plain["time"])
    np.testing.assert_allclose(multi["i.y"], plain["i.y"], rtol=1e-15, atol=0)


def _with_units(src, dest, units, unit_defs):
    """Copy of ``src`` whose variables carry ``units``, defined by ``unit_defs`` only."""
    shutil.copy(src, dest)

    def patch(root):
        for old in root.findall("UnitDefinitions"):
            root.remove(old)
        used = set_units(root, units)
        add_unit_definitions(root, used & set(unit_defs), unit_defs)

    patch_fmu(dest, patch)
    return dest


def test_unit_conversion_with_offset(tmp_path):
    """degC -> K: SI value = value + 273.15 for degC (factor 1, offset 273.15) and = value
    for K, so the connection converts with factor 1 and offset 273.15 (FMI 2.0, 2.2.2)."""
    f = fmus()
    defs = {"degC": {"K": 1, "offset": 273.15}, "K": {"K": 1}}
    src = _with_units(f["CosimSource"], tmp_path / "TempSource.fmu", {"y": "degC"}, defs)
    gain = _with_units(f["CosimGain"], tmp_path / "KelvinGain.fmu", {"u": "K", "y": "K"}, defs)
    s = System("offset")
    s.add_instance("src", src, {"c": 20.0})
    s.add_instance("g", gain, {"k": 1.0})
    s.connect("src.y", "g.u")
    r = s.validate()
    (c,) = r.connections
    assert (c.factor, c.offset) == (pytest.approx(1.0), pytest.approx(273.15))
    d = simulate(r, stop_time=0.2, step_size=0.1, keep_in_memory=True).data
    np.testing.assert_allclose(d["g.y"], 293.15, rtol=1e-15)


def test_unit_without_definition_is_named(tmp_path):
    """A unit the FMU uses but does not define cannot be converted: the validation error
    names both units and the one lacking a UnitDefinition."""
    f = fmus()
    defs = {"degF": {"K": 1, "factor": 5 / 9, "offset": 255.372}}
    src = _with_units(f["CosimSource"], tmp_path / "F.fmu", {"y": "degF"}, defs)
    gain = _with_units(f["CosimGain"], tmp_path / "G.fmu", {"u": "K"}, defs)  # K undefined
    s = System("nodef")
    s.add_instance("src", src)
    s.add_instance("g", gain)
    s.connect("src.y", "g.u")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with pytest.raises(CosimError, match="units 'degF' and 'K' differ and 'K' has no "
                                             "UnitDefinition"):
            s.validate()
