"""System tests: the lecture-1 reproduction cases (monolithic), run through the CLI.

The bounds assert the physics the lecture reports (Balakrishna and Ghosal 1995):
PID is poor and worse than the model-based law; tracking degrades as the peak
adhesion falls; slip saturates at low adhesion. The absolute numbers depend on
our reconstruction of the unstated speeds (see wmr_apps/cases/omni_cases.py);
they are checked against the lecture's values within a factor of two.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from wmr_apps.cases import coerce_params, get_case
from wmr_apps.cases.cli import main, run_case

pytestmark = pytest.mark.slow


def test_line_pid_is_poor_and_worse_than_model_based(tmp_path):
    pid = run_case("omni-line-pid", tmp_path / "pid")
    ct = run_case("omni-line-pid", tmp_path / "ct", {"controller": "computed_torque"})
    # lecture: max x error about 0.5 m, y about 0.2 m ("quite poor")
    assert 0.25 <= pid["max_error_x_m"] <= 1.0
    assert 0.1 <= pid["max_error_y_m"] <= 0.4
    assert ct["max_error_x_m"] < 0.2 * pid["max_error_x_m"]
    assert (tmp_path / "pid" / "line_path.png").stat().st_size > 1000
    saved = json.loads((tmp_path / "pid" / "summary.json").read_text())
    assert saved["status"] == "ok" and saved["max_error_x_m"] == pid["max_error_x_m"]


def test_mu_sweep_degrades_and_slip_saturates(tmp_path):
    """Issue 16, the lecture's Fig. 12 with a start on the reference (default): the
    error at mu_peak 0.8 measures tracking (below 5 cm; measured 1.9e-4 m, the
    transient while the wheels build up the slip the traction needs) and grows
    monotonically as adhesion falls, to at least 10x at 0.08 (measured 5.3 m: the
    circle's 0.5 m/s2 needs mu_peak >= 0.10, so at 0.1 and 0.08 the slip saturates
    and the robot leaves the circle). Below the limit the error scales like
    1 / mu_peak (slip needed ~ demand / mu_peak): 0.8 -> 0.2 at least doubles it."""
    s = run_case("omni-mu-sweep", tmp_path)
    mus, err, slip = s["mu_peak"], np.array(s["max_radial_error_m"]), np.array(s["max_abs_slip"])
    assert s["start"] == "on_reference"
    assert mus[0] == 0.8 and mus[-1] == 0.08
    assert err[0] < 0.05
    # strictly growing as adhesion falls (the smallest step, 0.8 -> 0.6, is 6.7e-5 m;
    # the solver, rtol 1e-8, moves each value by < 1e-7 m)
    assert np.all(np.diff(err) > 0)
    assert err[-1] >= 10 * err[0]
    assert err[3] > 2 * err[0]
    # stable branch (slip below the peak 0.1) where adhesion suffices, full slip below
    assert np.all(slip[:4] < 0.1)
    assert slip[-1] == pytest.approx(1.0) and slip[-2] == pytest.approx(1.0)
    # README digits (rounded to 2 figures; the solver moves them by < 1e-7 m)
    np.testing.assert_allclose(err[:4], [1.9e-4, 2.6e-4, 4.0e-4, 8.7e-4], atol=0.05e-4)
    np.testing.assert_allclose(err[4:], [5.0, 5.3], atol=0.05)
    assert slip[0] == pytest.approx(0.007, abs=0.0005)
    assert slip[3] == pytest.approx(0.033, abs=0.0005)


def test_mu_sweep_rest_start_is_torque_saturated(tmp_path):
    """The saturation-start variant (robot at rest, reference at full speed from t = 0,
    tau_max 10 N m): the high-adhesion error is the start's lag, nearly independent of
    mu_peak (README: 0.46, 0.46, 0.48, 0.54, 1.60, 2.26 m; lecture about 1.7 m at 0.08,
    checked within a factor 2)."""
    s = run_case("omni-mu-sweep-rest-start", tmp_path)
    mus, err, slip = s["mu_peak"], np.array(s["max_radial_error_m"]), np.array(s["max_abs_slip"])
    assert s["start"] == "rest" and mus[0] == 0.8 and mus[-1] == 0.08
    # error never improves as adhesion falls (1 mm slack for solver noise)
    assert np.all(np.diff(err) >= -1e-3)
    assert 0.85 <= err[-1] <= 3.4
    assert err[-1] > 3 * err[0]
    # the start dominates at high adhesion: 0.8 and 0.4 within 10 %
    assert err[2] < 1.1 * err[0]
    assert slip[0] < 0.1
    assert slip[-1] == pytest.approx(1.0)
    # README digits (rounded to 0.01 m; the solver moves them by < 1e-6 m)
    np.testing.assert_allclose(err, [0.46, 0.46, 0.48, 0.54, 1.60, 2.26], atol=0.005)
    assert slip[0] == pytest.approx(0.007, abs=0.0005)


def test_curve_stability_margin(tmp_path):
    s = run_case("omni-curve-stability", tmp_path)
    # static margin of the lecture robot at rest: min angle atan(d/h) times m g,
    # d = 0.25 m (in-radius of the wheel triangle), h = 0.5 m
    assert s["static_xi"] == pytest.approx(np.arctan(0.25 / 0.5) * 50 * 9.81, rel=1e-6)
    assert 0.0 < s["min_xi"] < s["static_xi"]
    assert s["tipover_time_s"] is None and s["event"] is None
    # h = 0.5 m is below sqrt(3) L / mu_peak = 1.08 m: the traction/load loop cannot lose
    # stability (tests/test_omni_validity.py); its margin stays near 1
    assert s["min_loop_margin"] > 0.9


def test_tall_curve_ends_in_traction_load_instability_not_tipover(tmp_path):
    """CoM at 3 m. The summary must say what happens: the traction/load-transfer loop's
    margin reaches the stop threshold (event), the force-angle margin stays positive (no
    tip-over from the acceleration alone) and no wheel's load reaches zero. None of these
    keys is derived from another, so a run that really tipped over or lifted a wheel
    fails here. The closed-form checks of the event are in tests/test_readme_claims.py."""
    tall = run_case("omni-curve-stability", tmp_path / "tall", {"h_com": "3.0"})
    assert tall["event"] == "traction_load_instability"
    assert 4.4 < tall["event_time_s"] < 4.5
    assert tall["tipover_time_s"] is None and tall["liftoff_time_s"] is None
    assert tall["min_xi"] > 0.0 and tall["min_load_N"] > 20.0
    assert tall["min_loop_margin"] == pytest.approx(0.01, abs=1e-6)
    assert "traction/load-transfer loop unstable" in tall["solver_message"]


def test_cli_rejects_unknown_parameter(tmp_path, capsys):
    assert main(["run", "omni-line-pid", "--out", str(tmp_path), "--set", "nope=1"]) == 2
    assert "nope" in capsys.readouterr().err


def test_coerce_params_types():
    case = get_case("omni-mu-sweep")
    p = coerce_params(case, {"mu_peaks": "0.5,0.2", "workers": "1", "start": "rest"})
    assert p["mu_peaks"] == [0.5, 0.2] and p["workers"] == 1 and p["start"] == "rest"
    with pytest.raises(ValueError, match="workers"):
        coerce_params(case, {"workers": "two"})
