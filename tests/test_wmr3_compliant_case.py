"""``wmr-cases run wmr3-stability-* --set model=compliant``: the monolithic compliant robot.

* The case's file and summary contract: ``timeseries.csv`` has the no-slip case's
  columns (same names, same order; ``valid`` and ``holonomic_residual`` NaN, not
  defined for the compliant model), the summary has ``liftoff_time_s`` beside
  ``tipover_time_s``; an unknown model is refused naming the allowed values.
* The case's integrator (BDF, rtol 1e-5) against the tests' reference (LSODA,
  rtol 1e-9), another solver at a 1e4x tighter tolerance. Measured on the plane
  case over 2 s: pose 3e-7 m, N 3e-4 N, xi 1.1e-3 N; over the two hills (2.5 s):
  2.5e-6 m, 0.017 N, 0.035 N. Asserted here (plane, 0.5 s): 1e-6 m, 0.01 N, 0.01 N:
  above the measured, 1e3-1e4x below a wrong force or a wrong start (the drop
  start differs by 0.4 mm and 40 N).
* Its cost, slow tier: the compliant case's integration loop within 3x the
  no-slip case's on the same inputs, measured in one process.
"""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

from wmr_apps.cases import coerce_params, get_case
from wmr_apps.cases.runner import run_case
from wmr_models.surfaces import Plane
from wmr_models.wmr3_compliant import CompliantModel, compliant_equilibrium, simulate_compliant


def _head(path) -> list[str]:
    with open(path, newline="") as f:
        return next(csv.reader(f))


def _noslip_header(path) -> list[str]:
    """The no-slip case's timeseries.csv header, written by its own writer (0.05 s run)."""
    from wmr_apps.cases.wmr3_cases import write_timeseries
    from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia, consistent_state, simulate_dynamics

    x0 = consistent_state(WMR3Geometry(), Plane(), 0.0, 0.0, math.pi / 2)
    run = simulate_dynamics(WMR3Geometry(), Plane(), WMR3Inertia(), x0, (-0.5, -0.75, 0.0),
                            0.05, n_out=3)  # fmt: skip
    write_timeseries(path, run)
    return _head(path)


def test_compliant_case_has_the_noslip_columns_and_liftoff(tmp_path):
    co = run_case("wmr3-stability-plane", tmp_path / "co",
                  {"t_end": "0.2", "n_out": "11", "model": "compliant"})  # fmt: skip
    assert _head(tmp_path / "co" / "timeseries.csv") == _noslip_header(tmp_path / "ns.csv")
    data = np.genfromtxt(tmp_path / "co" / "timeseries.csv", delimiter=",", names=True)
    assert np.all(np.isnan(data["valid"])) and np.all(np.isnan(data["holonomic_residual"]))
    np.testing.assert_allclose(data["N1"][0], 13 * 9.81 / 3, atol=1e-6)  # on the springs
    assert co["model"] == "compliant"
    assert "liftoff_time_s" in co and co["liftoff_time_s"] is None  # the plane: no lift-off
    assert co["tipover_time_s"] is None
    saved = json.loads((tmp_path / "co" / "summary.json").read_text())
    assert saved["liftoff_time_s"] is None and saved["nfev"] > 0


def test_unknown_model_is_refused_naming_the_allowed_values():
    with pytest.raises(ValueError, match="model = 'rigid'; use one of noslip, compliant"):
        coerce_params(get_case("wmr3-stability-uneven"), {"model": "rigid"})


def test_case_tolerance_against_the_rtol_1e9_reference():
    def tq(t, X):
        return (-0.5, -0.75, -0.004 * t)

    model = CompliantModel()
    X0 = compliant_equilibrium(model, Plane(), 0.0, 0.0, math.pi / 2)
    case = simulate_compliant(model, Plane(), X0, tq, 0.5, n_out=26, method="BDF", rtol=1e-5,
                              atol=1e-7)  # fmt: skip
    ref = simulate_compliant(model, Plane(), X0, tq, 0.5, n_out=26, method="LSODA", rtol=1e-9,
                             atol=1e-11)  # fmt: skip
    assert np.max(np.linalg.norm(case.X[:, :3] - ref.X[:, :3], axis=1)) < 1e-6
    assert np.max(np.abs(case.N - ref.N)) < 0.01
    assert np.max(np.abs(case.xi - ref.xi)) < 0.01


@pytest.mark.slow
def test_compliant_case_within_3x_the_noslip_loop(tmp_path):
    """Plane case, 2 s: the integration loops (summary wall_s) in one process; measured
    1.78 (plane, 2 s) and 1.19 (two hills) under load 8 (2 cores shared)."""
    common = {"t_end": "2.0"}
    ns = run_case("wmr3-stability-plane", tmp_path / "ns", common)
    co = run_case("wmr3-stability-plane", tmp_path / "co", {**common, "model": "compliant"})
    assert co["wall_s"] < 3.0 * ns["wall_s"], (co["wall_s"], ns["wall_s"])


def test_wheel_tilt_limit_stops_the_run_and_keeps_the_samples():
    """The plane case's turn tilts the rear wheels by about 1e-3 rad within 0.5 s: a
    limit of 2e-4 rad stops the run there (status says which limit), the samples up
    to the stop are kept and the last one is at the limit."""
    def tq(t, X):
        return (-0.5, -0.75, -0.004 * t)

    model = CompliantModel()
    X0 = compliant_equilibrium(model, Plane(), 0.0, 0.0, math.pi / 2)
    run = simulate_compliant(model, Plane(), X0, tq, 0.5, n_out=26, method="BDF", rtol=1e-6,
                             max_wheel_tilt=2e-4)  # fmt: skip
    assert "tilt limit" in run.status and run.t[-1] < 0.5
    assert np.max(np.abs(run.X[:-1, 9:11])) < 2e-4
    assert np.max(np.abs(run.X[-1, 9:11])) == pytest.approx(2e-4, rel=1e-3)
