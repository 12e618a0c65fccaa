"""The scenarios/*.toml co-simulations vs the monolithic reference (wmr_models.omni_sim).

Needs build/fmus (``python build_fmus.py``); the SSP is rebuilt here from
wmr_apps/systems/omni3_flat.py so the tests never run a stale build/systems copy.

Tolerances (default coupling: Jacobi, consistent exchange, h = 0.25 ms):

* The coupling error of a zero-order-hold (first-order) co-simulation is
  ``e ~ C h``. bench/ measures the order (about 1) and ``C`` on the reference
  circle: C is about 1 m/s for the position over a revolution (0.26 mm at
  h = 0.25 ms). Position tolerances below are ``K h`` with K stated per test,
  about twice what was measured. An extra step of lag is caught where the
  coupling error is far below it: from rest over 0.8 s the position error is
  0.87 um and F_t's 0.78 N, while a one-step lag (results shifted by h, or the
  libcosim-style direct exchange) gives 100 um and 2.4-3.2 N (measured), so
  test_default_coupling_does_not_chatter bounds them at 10 um and 1.5 N. Over
  a whole revolution the O(h) error (0.32 mm) exceeds a one-step lag (0.19 mm
  at 0.75 m/s), so the whole-scenario bounds guard the accuracy, not the lag.
* Chatter: with an explicit coupling the slip-traction force is forward
  Euler on a fast mode while a wheel's rolling speed is below v_eps. At
  h = 1 ms F_t alternates between about +-130 N for the first 0.6 s (145 N off
  the reference); at 0.25 ms it stays within 0.8 N. The bound 10 N sits
  between (and is checked to fail at h = 1 ms, so the test can fail).
"""

from __future__ import annotations

import math
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest
from cosim_fixtures.helpers import NEEDS_ROBOT_FMUS

ROOT = Path(__file__).resolve().parents[1]
FMUS = ROOT / "build" / "fmus"
SCEN = ROOT / "scenarios"
pytestmark = NEEDS_ROBOT_FMUS


def _omni3_module():
    from wmr_apps.systems import omni3_flat as m

    return m


@pytest.fixture(scope="module")
def ssp(tmp_path_factory):
    return _omni3_module().build_system(FMUS, tmp_path_factory.mktemp("sys") / "omni3_flat.ssp")


def _scenario(name: str, ssp_path: Path):
    from cosim.scenario import load_scenario

    sc = load_scenario(SCEN / f"{name}.toml")
    sc.ssp = ssp_path
    return sc


def _cosim(sc, names, *, stop_time=None, step_size=None, parameters=None, record_every=None):
    from cosim import read_ssp, simulate
    from cosim.scenario import apply_overrides

    s = read_ssp(sc.ssp)
    apply_overrides(s, {**sc.parameters, **(parameters or {})}, sc.swap)
    h = step_size or sc.step_size
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return simulate(s, stop_time=stop_time or sc.stop_time, step_size=h,
                        algorithm=sc.algorithm, keep_in_memory=True, record=names,
                        record_every=record_every or max(1, round(1e-3 / h))).data


def _mono(case: str, t_end: float, **over):
    """The monolithic reference with the parameters of the lecture case ``case``."""
    from wmr_apps.cases import omni_cases as oc
    from wmr_models.omni_sim import simulate

    p = {"line": oc.LINE_DEFAULTS, "circle": oc.CIRCLE_DEFAULTS, "curve": oc.CURVE_DEFAULTS}[case]
    p = {**p, **over}
    return simulate(oc.omni_scenario(p, oc.case_trajectory(case, p), t_end=t_end, dt_out=1e-3))


def _pos_err(d, ref) -> float:
    t = d["time"]
    return float(np.max(np.hypot(d["OmniPlatform.x"] - np.interp(t, ref.t, ref.pose[:, 0]),
                                 d["OmniPlatform.y"] - np.interp(t, ref.t, ref.pose[:, 1]))))


def _force_err(d, ref) -> float:
    t = d["time"]
    return max(float(np.max(np.abs(d[f"WheelTraction{i}.F_t"]
                                   - np.interp(t, ref.t, ref.F_t[:, i - 1]))))
               for i in (1, 2, 3))


POS_F = ["OmniPlatform.x", "OmniPlatform.y"] + [f"WheelTraction{i}.F_t" for i in (1, 2, 3)]


# ----------------------------------------------------------------- parameters
def test_scenarios_use_the_reference_parameters():
    """Every scenario and the SSP defaults match wmr_apps.cases.omni_cases."""
    from wmr_apps.cases import omni_cases as oc

    m = _omni3_module()
    rd = oc.ROBOT_DEFAULTS
    assert m.TRACTION == {k: rd[k] for k in ("mu_peak", "slip_peak", "slide_ratio", "v_eps")}
    assert m.TAU_MAX == rd["tau_max"]
    assert {k: m.GEOMETRY[k] for k in ("M_p", "I_p", "I_w", "h_com")} == \
        {k: rd[k] for k in ("M_p", "I_p", "I_w", "h_com")}
    assert m.CIRCLE["speed"] == oc.CIRCLE_DEFAULTS["speed"]
    assert m.CIRCLE["radius"] == oc.CIRCLE_DEFAULTS["radius"]
    rev = 2 * math.pi * oc.CIRCLE_DEFAULTS["radius"] / oc.CIRCLE_DEFAULTS["speed"]
    assert 0 <= rev - m.CIRCLE_STOP_TIME < 1e-3

    def load(name):
        return tomllib.loads((SCEN / f"{name}.toml").read_text())

    line = load("omni3_pid_line")
    p = line["parameters"]
    assert p["Trajectory.shape"] == 1 and p["Trajectory.speed"] == oc.LINE_DEFAULTS["speed"]
    assert p["Trajectory.heading"] == pytest.approx(math.radians(oc.LINE_DEFAULTS["heading_deg"]),
                                                    abs=1e-15)
    assert line["scenario"]["stop_time"] == oc.LINE_DEFAULTS["t_end"]
    assert line["swap"]["Controller"].endswith("PIDController.fmu")
    for name in ("omni3_ct_circle", "omni3_mu_sweep"):
        c = load(name)
        assert c["parameters"]["Trajectory.speed"] == oc.CIRCLE_DEFAULTS["speed"]
        assert c["parameters"]["Trajectory.radius"] == oc.CIRCLE_DEFAULTS["radius"]
        assert c["scenario"]["stop_time"] == m.CIRCLE_STOP_TIME
        assert c["swap"]["Controller"].endswith("ComputedTorqueController.fmu")
    assert load("omni3_mu_sweep")["sweep"]["values"] == oc.SWEEP_DEFAULTS["mu_peaks"]
    cur = load("omni3_curve_stability")
    assert cur["parameters"]["Trajectory.speed"] == oc.CURVE_DEFAULTS["speed"]
    assert cur["parameters"]["h_com"] == oc.CURVE_DEFAULTS["h_com"]  # the system parameter
    assert 0 <= 2 * math.pi * oc.CURVE_DEFAULTS["radius"] / oc.CURVE_DEFAULTS["speed"] \
        - cur["scenario"]["stop_time"] < 1e-3
    for name in ("omni3_pid_line", "omni3_ct_circle", "omni3_mu_sweep", "omni3_curve_stability"):
        assert load(name)["scenario"]["step_size"] == m.DEFAULT_STEP


def test_ssp_carries_the_reference_parameters(ssp):
    from cosim import read_ssp

    m = _omni3_module()
    s = read_ssp(ssp)
    for i in (1, 2, 3):
        for k, v in m.TRACTION.items():
            assert s.instance_values(f"WheelTraction{i}")[k] == v
    assert s.instances["Controller"].parameters == {"tau_max": m.TAU_MAX}
    assert s.experiment.step_size == m.DEFAULT_STEP
    assert s.experiment.algorithm == "jacobi"


# ----------------------------------------------------------------- chatter
def test_default_coupling_does_not_chatter(ssp):
    """Reference circle from rest (the stiffest phase), default step: positions within
    10 um and F_t within 1.5 N of the monolithic reference (measured 0.87 um, 0.78 N; a
    one-step lag gives 100 um and 2.4-3.2 N, see the module docstring). At 1 ms the
    chatter puts F_t more than 50 N off."""
    from cosim import read_ssp

    T = 0.8
    ref = _mono("circle", T)
    sc = _scenario("omni3_ct_circle", ssp)
    h_default = read_ssp(ssp).experiment.step_size
    d = _cosim(sc, POS_F, stop_time=T, step_size=h_default)
    assert _force_err(d, ref) < 1.5
    assert _pos_err(d, ref) < 0.04 * h_default  # K = 0.04 m/s: 10 um
    d1 = _cosim(sc, POS_F, stop_time=T, step_size=1e-3)
    assert _force_err(d1, ref) > 50.0  # the chatter the bound guards against


def test_sweep_runs_in_a_process_pool(ssp, tmp_path):
    from cosim.sweep import run_scenario_sweep as run_sweep

    sc = _scenario("omni3_mu_sweep", ssp)
    sc.sweep = {**sc.sweep, "values": [0.8, 0.1]}
    # two workers asked for explicitly: the pool path runs on any number of CPUs
    sw = run_sweep(sc, tmp_path, stop_time=0.02, workers=2)
    assert sw["executor"] == "process" and sw["workers"] == 2 and sw["passed"]
    assert [r["status"] for r in sw["runs"]] == ["ok", "ok"]
    assert (tmp_path / "runs" / "0001" / "results.csv").exists()
    slips = [r["metrics"]["max_abs_slip"] for r in sw["runs"]]
    assert slips[1] > slips[0]  # less adhesion, more slip
    from wmr_sweep import read_table

    rows = read_table(tmp_path / sw["table"])  # the one table: same values as the summary
    assert [r["mu_peak"] for r in rows] == [0.8, 0.1]  # the system parameter
    assert [r["max_abs_slip"] for r in rows] == slips


def test_sweep_failed_cosim_run_is_a_row(ssp, tmp_path):
    """A run whose FMU refuses a parameter (mu_peak < 0) is a failed row with the master's
    message; the other run completes (serial executor: in this process)."""
    from cosim.sweep import run_scenario_sweep as run_sweep

    sc = _scenario("omni3_mu_sweep", ssp)
    sc.sweep = {**sc.sweep, "values": [-1.0, 0.8]}
    sw = run_sweep(sc, tmp_path, stop_time=0.01, workers=1)
    assert not sw["passed"]
    assert [r["status"] for r in sw["runs"]] == ["failed", "ok"]
    assert "mu_peak" in sw["runs"][0]["error"]


# ----------------------------------------------------------------- vs monolithic
@pytest.mark.slow
def test_pid_line_matches_monolithic(ssp):
    from wmr_apps.cases import omni_cases as oc

    sc = _scenario("omni3_pid_line", ssp)
    names = POS_F + ["Trajectory.x_ref", "Trajectory.y_ref"]
    d = _cosim(sc, names, record_every=40)
    ref = _mono("line", oc.LINE_DEFAULTS["t_end"])
    # measured 23 um; K = 0.2 m/s: 50 um (a one-step lag adds 0.12 m/s x h = 30 um)
    assert _pos_err(d, ref) < 0.2 * sc.step_size
    ex = np.max(np.abs(d["Trajectory.x_ref"] - d["OmniPlatform.x"]))
    assert ex == pytest.approx(np.max(np.abs(ref.error[:, 0])), abs=2e-3)
    assert _force_err(d, ref) < 10.0


@pytest.mark.slow
@pytest.mark.parametrize(("mu_peak", "K"), [(0.8, 2.0), (0.1, 40.0)])
def test_ct_circle_matches_monolithic(ssp, mu_peak, K):
    """Measured at h = 0.25 ms over one revolution: 0.32 mm (mu_peak 0.8; K = 2 m/s:
    0.5 mm) and 6.5 mm (0.1: the wheels work past the adhesion peak, where the slip
    dynamics lose the damping of the curve's slope and small differences
    grow; K = 40 m/s there, not checked for order 1)."""
    sc = _scenario("omni3_ct_circle", ssp)
    over = {"mu_peak": mu_peak}  # the system parameter: WheelTraction1..3.mu_peak
    d = _cosim(sc, POS_F, parameters=over, record_every=40)
    ref = _mono("circle", sc.stop_time, mu_peak=mu_peak)
    assert _pos_err(d, ref) < K * sc.step_size  # 0.5 mm, 1 cm
    rad = np.hypot(d["OmniPlatform.x"], d["OmniPlatform.y"] - 2.0) - 2.0
    rad_ref = np.hypot(ref.pose[:, 0], ref.pose[:, 1] - 2.0) - 2.0
    assert np.max(np.abs(rad)) == pytest.approx(np.max(np.abs(rad_ref)), abs=K * sc.step_size)
    assert _force_err(d, ref) < 10.0
