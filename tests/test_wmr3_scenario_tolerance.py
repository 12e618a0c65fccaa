"""The no-slip two-hills scenario at its own solver settings against the monolithic run
(fast tier: one scenario in this process, about 2 s of CPU).

The ``wmr3_*`` scenarios integrate WMR3NoSlip with one carried RK45 run at the
``rtol`` / ``atol`` they set (the FMU's default is DOP853 at 1e-9 / 1e-11: the cost of
a communication step is mostly right-hand sides); the reference is the monolithic
``wmr3-stability-uneven`` computation (:func:`wmr_models.wmr3.simulate_dynamics`,
DOP853 at rtol 1e-9), sampled at the same times. The bounds are the issue's: platform
position within 1e-4 m, xi within 0.5 N, the same critical-axis sequence and the same
tip-over and "no-slip invalid from" instants (the scenario's reason to exist: the robot
tips over about the left side at 2.28 s, the model is invalid from 2.12 s). Measured at
the scenario's settings: 1.2e-7 m and 2.9e-3 N, so a solver 300 times
less accurate would still pass the position bound; what this test catches is a
setting or a solver change that moves an instant or the axes. The two hills are the
hardest of the four (a tip-over at the end; the carried run's last internal step goes
past it); the slow tier runs all four through the command-line tools
(tests/test_wmr3_scenarios.py).
"""

from __future__ import annotations

import math
import tempfile
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest
from wmr3_fmu_helpers import ROOT, ensure_wmr3_built

from wmr_models.terrain import load_terrain
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia, consistent_state, simulate_dynamics

pytestmark = [pytest.mark.fmu]

SCENARIO = ROOT / "scenarios" / "wmr3_uneven.toml"


def _runs(seq) -> list[int]:
    out = [int(seq[0])]
    for v in seq[1:]:
        if int(v) != out[-1]:
            out.append(int(v))
    return out


def _first(t, mask) -> float | None:
    k = np.flatnonzero(mask)
    return float(t[k[0]]) if k.size else None


def test_scenarios_set_a_looser_carried_solver_than_the_fmu_default():
    for key in ("plane", "incline", "obstacle", "uneven"):
        p = tomllib.loads((ROOT / "scenarios" / f"wmr3_{key}.toml").read_text())["parameters"]
        assert p["WMR3NoSlip.carry_solver"] == 1, key
        assert p["WMR3NoSlip.step_method"] == 1, key  # RK45
        assert (p["WMR3NoSlip.rtol"], p["WMR3NoSlip.atol"]) == (1e-6, 1e-8), key


def test_two_hills_scenario_matches_the_monolithic_run():
    ensure_wmr3_built()
    from cosim import simulate
    from cosim.recording import read_results
    from cosim.scenario import apply_overrides, load_scenario
    from cosim.ssp import read_ssp

    sc = load_scenario(SCENARIO)
    system = read_ssp(sc.ssp)
    apply_overrides(system, sc.parameters, sc.swap)
    with tempfile.TemporaryDirectory() as d, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = simulate(system, d, stop_time=sc.stop_time, step_size=sc.step_size,
                       algorithm=sc.algorithm, record_every=sc.record_every)
        assert res.summary["status"] == "ok", res.summary
        cs = read_results(Path(d) / "results.csv")
    g, inertia = WMR3Geometry(), WMR3Inertia()
    ground = load_terrain("two-hills", {"terrain_hill1": 0.2, "terrain_hill2": 0.6})
    x0 = consistent_state(g, ground, 1.0 / 3.0, 0.0, math.pi / 2)
    tau = np.array([-4.0, -4.0, 0.0])
    n = int(round(sc.stop_time / sc.step_size)) + 1
    mono = simulate_dynamics(g, ground, inertia, x0, lambda t, X: tau, sc.stop_time, n_out=n)
    t = mono.t
    assert len(cs["time"]) == len(t)
    np.testing.assert_allclose(cs["time"], t, atol=1e-9)
    for k, c in enumerate(("x_c", "y_c", "z_c")):
        err = float(np.max(np.abs(cs[f"WMR3NoSlip.{c}"] - mono.X[:, k])))
        assert err <= 1e-4, (c, err)
    dxi = float(np.max(np.abs(cs["StabilityMonitor.xi"] - mono.xi)))
    assert dxi <= 0.5, dxi
    assert _runs(cs["StabilityMonitor.critical_axis"]) == _runs(mono.critical_axis + 1)
    tip, invalid = mono.tipover_time, mono.invalid_from(1.0)
    assert tip is not None and invalid is not None  # the scenario's physics: it tips over
    assert _first(t, cs["StabilityMonitor.tipover"] > 0.5) == tip
    assert _first(t, cs["WMR3NoSlip.valid"] < 0.5) == invalid
