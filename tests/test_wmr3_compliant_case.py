"""``wmr-cases run wmr3-stability-* --set model=compliant``: the monolithic compliant robot.

* The case's file and summary contract: ``timeseries.csv`` has the no-slip case's
  columns (same names, same order; ``valid`` and ``holonomic_residual`` NaN, not
  defined for the compliant model), the summary has ``liftoff_time_s`` beside
  ``tipover_time_s``; an unknown model is refused naming the allowed values.
* The case's integrator (BDF, rtol 1e-5, its atol: case_atol) against the tests'
  reference (LSODA, rtol 1e-9), another solver at a 1e4x tighter tolerance.
  Measured on the plane case over 2 s: pose 6.8e-7 m, N 5.4e-3 N, xi 4.7e-3 N; over
  the two hills (2.7 s): 2.0e-5 m, 0.11 N, 0.058 N. Asserted here (plane, 0.5 s):
  1e-6 m, 0.01 N, 0.01 N: above the measured, 1e3-1e4x below a wrong force or a
  wrong start (the drop start differs by 0.4 mm and 40 N).
* Its cost is a benchmark, not a test: ``python -m bench.compliant_case``
  (docs/performance.md).
* Its lift-off on the two hills (slow tier): located on the dense output, within
  1 ms of the reference's located the same way (measured 3e-6 s), and the tilt
  limit as a case parameter (``--set max_wheel_tilt``).
"""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

from wmr_apps.cases import coerce_params, get_case
from wmr_apps.cases.runner import run_case
from wmr_apps.cases.wmr3_compliant_case import case_atol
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
                              atol=case_atol(1e-5))  # fmt: skip
    ref = simulate_compliant(model, Plane(), X0, tq, 0.5, n_out=26, method="LSODA", rtol=1e-9,
                             atol=1e-11)  # fmt: skip
    assert np.max(np.linalg.norm(case.X[:, :3] - ref.X[:, :3], axis=1)) < 1e-6
    assert np.max(np.abs(case.N - ref.N)) < 0.01
    assert np.max(np.abs(case.xi - ref.xi)) < 0.01


@pytest.mark.slow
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


def test_case_tilt_limit_is_a_parameter(tmp_path):
    """``--set max_wheel_tilt``: 2e-4 rad stops the plane case's turn (rear tilts of
    about 1e-3 rad within 0.5 s) at the limit, the summary says so; 0 and pi/2 (the
    wheel lying flat, where the torus contact degenerates) are refused."""
    s = run_case("wmr3-stability-plane", tmp_path,
                 {"t_end": "0.5", "n_out": "26", "model": "compliant",
                  "max_wheel_tilt": "2e-4"})  # fmt: skip
    assert "tilt limit" in s["solver_status"] and s["t_end_s"] < 0.5
    assert s["max_wheel_tilt"] == 2e-4
    assert max(-s["delta_range_rad"][0], s["delta_range_rad"][1]) == pytest.approx(2e-4,
                                                                                 rel=1e-3)
    for bad in ("0", str(math.pi / 2)):
        with pytest.raises(ValueError, match="max_wheel_tilt"):
            coerce_params(get_case("wmr3-stability-plane"), {"max_wheel_tilt": bad})


@pytest.mark.slow
def test_two_hills_liftoff_within_1ms_of_the_reference(tmp_path):
    """The two-hills case past its lift-off (``--set t_end=2.7``; the case's BDF at rtol
    1e-5, its default tilt limit 1.5 rad) against LSODA at rtol 1e-9 on the same inputs
    to 2.6 s, both lift-offs located on the solvers' dense outputs: within 1 ms (the
    issue asks 10 ms; measured 2.577255 s vs 2.577252 s), the tip-over (xi reaching 0)
    at the same instant (on two wheels xi is 0), and the reference runs through to
    2.6 s without a stop, so the case's 1.5 rad limit does not cut the physics short."""
    import math as m

    from wmr_models.terrain import builtin_terrain
    from wmr_models.traction import PeakedCurve

    s = run_case("wmr3-stability-uneven", tmp_path, {"model": "compliant", "t_end": "2.7"})
    g = builtin_terrain("two-hills")
    model = CompliantModel(curve=PeakedCurve(mu_peak=1.0))
    X0 = compliant_equilibrium(model, g, 1.0 / 3.0, 0.0, m.pi / 2)
    ref = simulate_compliant(model, g, X0, (-4.0, -4.0, 0.0), 2.6, n_out=131, method="LSODA",
                             rtol=1e-9, atol=1e-11, max_wheel_tilt=1.5)  # fmt: skip
    assert ref.t[-1] == pytest.approx(2.6), ref.status
    assert ref.liftoff_at is not None and s["liftoff_time_s"] is not None
    assert abs(s["liftoff_time_s"] - ref.liftoff_at) < 1e-3, (s["liftoff_time_s"], ref.liftoff_at)
    assert abs(s["tipover_time_s"] - ref.tipover_at) < 1e-3, (s["tipover_time_s"], ref.tipover_at)
