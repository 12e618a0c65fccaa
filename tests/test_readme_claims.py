"""The figures the documentation quotes, each reproduced here within a stated band.

The figures live in ``docs/results.md`` (the lecture's results beside ours), the README's
results table and ``docs/cosim.md``; each test first checks that the page still quotes
the figure it reproduces (:func:`quoted`), so a page and its test cannot drift apart.

Two tiers:

* fast (``make test-fast``, a few seconds on an idle core): figures that a closed
  form or a *short run* reproduces. A short run ends where the quoted figure is
  already reached (the PID line's error peaks at 7.3 s of 20 s) or checks a bound
  that the full run also meets (residuals and slips only grow with time, so the
  short run's bound is the README's bound); each test says which.
* slow (``@pytest.mark.slow``): the whole case, for figures only a full run gives.

A band is the page's rounding plus what the solver tolerances move (stated per
test); a change in the physics moves the figure out of it. Speeds are measured by
``make bench`` (docs/performance.md) and not asserted. The mu-sweep rows (both
sweeps' errors and slips) are asserted in ``tests/test_omni_cases.py`` next to the
sweeps' shape (one run of each sweep); the figures of "Why the two sweeps differ" are
here.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from wmr_apps.cases.cli import run_case
from wmr_apps.cases.omni_cases import CURVE_DEFAULTS, LINE_DEFAULTS, omni_scenario
from wmr_models.omni_sim import simulate
from wmr_models.stability import force_angle_measure_series
from wmr_models.trajectory import Shape, Trajectory

G = 9.81
M = 50.0
L = 0.5
ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "docs" / "results.md"


def quoted(*texts: str, page: Path = RESULTS) -> None:
    """``page`` still quotes each of ``texts`` (whitespace-insensitive)."""
    have = " ".join(page.read_text(encoding="utf-8").split())
    missing = [t for t in texts if " ".join(t.split()) not in have]
    assert not missing, f"{page.relative_to(ROOT)} no longer quotes {missing}"


def _line(controller: str, t_end: float):
    p = dict(LINE_DEFAULTS)
    traj = Trajectory(shape=Shape.LINE, speed=p["speed"], heading=math.radians(p["heading_deg"]))
    return simulate(omni_scenario(p, traj, controller, t_end))


def _figure_eight(h_com: float, t_end: float):
    p = dict(CURVE_DEFAULTS, h_com=h_com)
    traj = Trajectory(shape=Shape.FIGURE_EIGHT, speed=p["speed"], radius=p["radius"])
    res = simulate(omni_scenario(p, traj, p["controller"], t_end))
    xi = np.asarray(force_angle_measure_series(res.contacts, res.com, res.f_r, res.n_r).xi)
    return res, xi


# ----------------------------------------------------------------- fast tier: lecture 1


def test_line_pid_errors_0_49_and_0_20_m() -> None:
    """PID max x / y error 0.49 m / 0.20 m. Short run: 8 s of 20 s, the error
    peaks at 7.27 s (the robot then catches up). Band +-0.01 m: the figure is rounded
    to 0.01 m; the solver (rtol 1e-8) moves it by < 1e-6 m."""
    quoted("0.49 m / 0.20 m")
    quoted("0.49 m / 0.20 m", page=ROOT / "README.md")
    e = np.abs(_line("pid", 8.0).error)
    assert e[:, 0].max() == pytest.approx(0.49, abs=0.01)
    assert e[:, 1].max() == pytest.approx(0.20, abs=0.01)


def test_line_computed_torque_below_a_tenth_of_pid() -> None:
    """Computed torque max x error < 0.1 of the PID's (0.49 m). Short run: 2 s;
    the computed-torque error peaks at 0.28 s and then decays."""
    quoted("< 0.1 of the PID error")
    e = np.abs(_line("computed_torque", 2.0).error)
    assert e[:, 0].max() < 0.1 * 0.49


def test_figure_eight_static_margin_227_N() -> None:
    """xi = 227 N at rest with the CoM at 0.5 m. Closed form: the smallest angle
    between the weight and a tip-over axis normal is atan(d/h), d = L/2 = 0.25 m (the
    in-radius of the wheel triangle), so xi = atan(0.25/0.5) M g = 227.4 N."""
    quoted("227 N at rest")
    res, xi = _figure_eight(0.5, 0.02)
    assert xi[0] == pytest.approx(math.atan(0.25 / 0.5) * M * G, rel=1e-9)
    assert round(xi[0]) == 227


def test_tall_figure_eight_ends_in_traction_load_instability() -> None:
    """With the CoM at 3 m the figure eight ends at 4.46 s because the
    traction/load-transfer loop loses stability; the force-angle margin stays > 0
    (min 8 N: the acceleration alone would not tip the robot), no wheel's load reaches 0.

    Independent checks of the event: (1) the closed-form loop margin
    1 + (h/L)^2/3 (mu1 mu2 + mu1 mu3 + mu2 mu3) from the final slips' adhesion equals the
    stop threshold 0.01 (to the event's root tolerance); (2) the static tip-over
    condition for the run's own accelerations, h (-a . n_i) < g d (d = L/2, n_i the
    outward normal of edge i), is never met, and xi equals its closed form for a pure
    inertial load at every sample. Band on the time:
    +-0.01 s (LSODA at rtol 1e-8 moves it by < 1e-4 s; the README rounds to 0.01 s).
    """
    quoted("loses stability at 4.46 s", "min 8 N of 41 N at rest")
    h = 3.0
    res, xi = _figure_eight(h, 5.0)
    assert res.event == "traction_load_instability"
    assert res.event_time == pytest.approx(4.46, abs=0.01)
    assert res.liftoff_time is None and res.N.min() > 20.0
    assert 4.0 < xi.min() < 12.0
    mu = np.asarray(omni_scenario(dict(CURVE_DEFAULTS), Trajectory(), "pid", 1.0)
                    .traction.curve.mu(res.slip[-1]))
    m1, m2, m3 = mu
    assert 1 + (h / L) ** 2 / 3 * (m1 * m2 + m1 * m3 + m2 * m3) == pytest.approx(0.01, abs=1e-6)
    # closed-form force-angle margin of a pure inertial load on flat ground: the angle
    # between f_r = M (0, 0, -g) - M a and edge i's normal (d n_i, -h) in the plane
    # normal to the edge is atan(d/h) - atan2(-a . n_i, g); tipping needs h (-a . n_i) >= g d
    xi_cf, ratio = np.empty(len(res.t)), np.empty(len(res.t))
    for k in range(len(res.t)):
        c, a = res.contacts[k, :, :2], res.acc[k, :2]
        th, r = [], []
        for i in range(3):
            edge = c[(i + 1) % 3] - c[i]
            n = np.array([edge[1], -edge[0]]) / np.linalg.norm(edge)
            d = n @ (c[i] - res.pose[k, :2])
            n, d = (n, d) if d > 0 else (-n, -d)  # outward normal, distance to the edge
            th.append(math.atan2(d, h) - math.atan2(-a @ n, G))
            r.append(h * (-a @ n) / (G * d))
        xi_cf[k] = min(th) * M * math.hypot(G, *a)
        ratio[k] = max(r)
    np.testing.assert_allclose(xi, xi_cf, rtol=1e-9, atol=1e-9)
    assert ratio.max() < 1.0  # the acceleration never meets the static tip-over condition


# ----------------------------------------------------------------- fast tier: lectures 2-3


def test_torus_kinematics_slip_below_1e_11(tmp_path: Path) -> None:
    """Max slip speed 2.7e-12 m/s (full 3 s run). Short run 0.5 s: the slip is a
    rounding residual of the rolling constraint, bounded by 1e-11 over any interval."""
    quoted("max slip speed 2.7e-12 m/s")
    s = run_case("torus-single-kinematics", tmp_path, {"t_end": "0.5", "n_out": "51"})
    assert s["max_slip_speed_mps"] < 1e-11


def test_wmr3_direct_kinematics_residual_and_slip(tmp_path: Path) -> None:
    """Holonomic residual 6.7e-10 m, slip 1.3e-12 m/s (12 s). Short run 3 s:
    the residual drifts with time, so the short run is below the full figure's band
    (1e-9 m); slip is a rounding residual (< 1e-11 m/s)."""
    quoted("holonomic residual 6.7e-10 m (lecture: 1e-7), slip 1.3e-12 m/s")
    s = run_case("wmr3-direct-kinematics", tmp_path, {"t_end": "3.0", "n_out": "61"})
    assert s["max_holonomic_residual_m"] < 1e-9
    assert s["max_slip_speed_mps"] < 1e-11


# ----------------------------------------------------------------- slow tier: whole cases


@pytest.mark.slow
def test_figure_eight_min_margin_158_N() -> None:
    """Min xi 158 N, no tip-over (CoM 0.5 m, whole figure eight). Band +-1 N:
    rounding to 1 N; the solver moves it by < 1e-3 N."""
    quoted("min 158 N")
    res, xi = _figure_eight(0.5, 4 * math.pi)
    assert res.event is None
    assert xi.min() == pytest.approx(158.0, abs=1.0)


@pytest.mark.slow
@pytest.mark.parametrize(
    "case, key, lo, hi",
    [
        # docs/results.md lectures 2-3 table; bands are the quoted digit's rounding, or a factor
        # 3 for rounding residuals (1e-12..1e-9) that the solver tolerance sets
        ("torus-single-dynamics", "max_slip_speed_mps", 0.0, 4e-11),
        ("torus-single-dynamics", "energy_drift_rel", 0.0, 5e-10),
        ("wmr3-direct-kinematics", "max_holonomic_residual_m", 0.0, 2e-9),
        ("wmr3-inverse-kinematics", "max_roundtrip_rate_error", 4.35e-7, 4.45e-7),
        ("wmr3-dynamics", "max_holonomic_residual_m", 0.0, 5e-9),
        ("wmr3-dynamics", "max_slip_speed_mps", 0.0, 2e-11),
        ("wmr3-stability-plane", "xi_start_N", 100.5, 101.5),
        ("wmr3-stability-plane", "min_xi", 78.5, 79.5),
        ("wmr3-stability-incline", "min_xi", 48.5, 49.5),
        ("wmr3-stability-incline", "xi_start_N", 86.5, 87.5),
        ("wmr3-stability-incline", "weight_only_xi_start_N", 93.5, 94.5),
        ("wmr3-stability-incline", "weight_only_xi_end_N", 99.5, 100.5),
        ("wmr3-stability-incline", "speed_end_mps", 2.45, 2.55),
        ("wmr3-stability-incline", "no_slip_invalid_from_s", 3.845, 3.855),
        ("wmr3-stability-obstacle", "min_xi", 69.5, 70.5),
        ("wmr3-stability-uneven", "no_slip_invalid_from_s", 2.115, 2.125),
        ("wmr3-stability-uneven", "tipover_time_s", 2.275, 2.285),
    ],
)
def test_lectures_2_3_figures(tmp_path: Path, case: str, key: str, lo: float, hi: float) -> None:
    quoted(f"`{case}`")
    s = _case_summary(case, tmp_path)
    assert lo <= s[key] <= hi, f"{case} {key} = {s[key]!r}, docs band [{lo}, {hi}]"


_SUMMARIES: dict[str, dict] = {}


def _case_summary(case: str, tmp_path: Path) -> dict:
    """Each whole case runs once per session (several figures come from one run)."""
    if case not in _SUMMARIES:
        _SUMMARIES[case] = run_case(case, tmp_path)
    return _SUMMARIES[case]


@pytest.mark.slow
def test_why_the_sweeps_differ_at_high_adhesion() -> None:
    """docs/results.md "Why the two sweeps differ" (mu_peak 0.8, 0.75 m/s): from rest the torques
    sit at the 10 N m limit for the first 7.8 s and the radial error peaks at 0.46 m at
    5.1 s; unlimited torque from rest 9.3 mm; a start on the reference with 10 N m
    8.4e-5 m. Bands: the quoted rounding (0.1 s, 0.01 m, 0.1 mm, 0.1e-5 m); the solver
    (rtol 1e-8, output every 10 ms) moves them by less than the output step."""
    from wmr_apps.cases.omni_cases import (
        REST_SWEEP_DEFAULTS,
        circle_path,
        radial_error,
        start_state,
    )

    def run(tau_max: float, start: str):
        p = dict(REST_SWEEP_DEFAULTS, tau_max=tau_max)
        traj, t_end = circle_path(p)
        sc = omni_scenario(p, traj, t_end=t_end, mu_peak=0.8)
        res = simulate(sc, start_state(sc, start))
        return res, np.abs(radial_error(res, traj))

    quoted("first 7.8 s", "peaks at 0.46 m at 5.1 s", "gives 9.3 mm", "limit 8.4e-5 m")
    res, e = run(10.0, "rest")
    saturated = np.any(np.abs(res.tau) >= 10.0 - 1e-9, axis=1)
    assert res.t[saturated].max() == pytest.approx(7.8, abs=0.05)
    assert e.max() == pytest.approx(0.46, abs=0.005)
    assert res.t[np.argmax(e)] == pytest.approx(5.1, abs=0.05)
    _, e = run(1000.0, "rest")
    assert e.max() == pytest.approx(9.3e-3, abs=0.05e-3)
    res, e = run(10.0, "on_reference")
    assert e.max() == pytest.approx(8.4e-5, abs=0.05e-5)
    assert not np.any(np.abs(res.tau) >= 10.0 - 1e-9)


@pytest.mark.slow
def test_two_hills_no_slip_validity_is_lost_by_traction_not_load(tmp_path: Path) -> None:
    """docs/results.md: on the two hills the no-slip model is invalid from 2.12 s because
    wheel 1's traction ratio |F_t|/N reaches 1.034 > mu = 1 while its load is still
    +16.6 N; load 1 first turns negative at 2.30 s. Read from the case's own time series
    (20 ms samples, so the instants are exact to the sampling); bands: the quoted rounding
    (0.001, 0.1 N)."""
    import csv

    quoted("traction ratio 1.034", "+16.6 N", "2.30 s")
    s = run_case("wmr3-stability-uneven", tmp_path)
    rows = list(csv.DictReader(open(tmp_path / "timeseries.csv", encoding="utf-8")))
    at = next(r for r in rows if abs(float(r["t"]) - 2.12) < 1e-9)
    assert s["no_slip_invalid_from_s"] == pytest.approx(2.12, abs=1e-9)
    assert float(at["traction_ratio1"]) == pytest.approx(1.034, abs=0.0005)
    assert float(at["N1"]) == pytest.approx(16.6, abs=0.05)
    before = [r for r in rows if float(r["t"]) < 2.12 - 1e-9]
    assert all(float(r["traction_ratio1"]) <= 1.0 and float(r["N1"]) > 0 for r in before)
    first_negative = next(float(r["t"]) for r in rows if float(r["N1"]) < 0)
    assert first_negative == pytest.approx(2.30, abs=1e-9)


@pytest.mark.slow
@pytest.mark.fmu
def test_fast_circle_differs_from_the_continuous_controller_scenario(tmp_path: Path) -> None:
    """docs/cosim.md: the fast circle (100 Hz sampled controller, h = 10 ms) is 14.4 mm
    and 8.6 N from the continuous-controller scenario (omni3_ct_circle.toml, h = 0.25 ms),
    the effect of the sampling. Both differences peak at 7.8-7.9 s of the revolution
    (measured on whole runs), so runs to 8.2 s give the whole run's maxima. Compared at
    their common recorded times (every 10 ms); bands: the quoted rounding (0.1 mm,
    0.1 N)."""
    import csv
    import subprocess
    import sys

    from wmr_fmi_tools.host import ensure_built

    quoted("14.4 mm and 8.6 N from that one", page=ROOT / "docs" / "cosim.md")
    ensure_built()
    data = {}
    for name in ("omni3_ct_circle_fast", "omni3_ct_circle"):
        out = tmp_path / name
        subprocess.run([str(Path(sys.executable).parent / "wmr-cosim"), "run",
                        str(ROOT / "scenarios" / f"{name}.toml"), "--stop-time", "8.2",
                        "--out", str(out), "-q", "--no-progress"], check=True, cwd=ROOT)
        rows = list(csv.reader(open(out / "results.csv", encoding="utf-8")))
        a = np.array(rows[1:], float)
        data[name] = {k: a[:, i] for i, k in enumerate(rows[0])}
    f, c = data["omni3_ct_circle_fast"], data["omni3_ct_circle"]
    tf, tc = np.round(f["time"], 6), np.round(c["time"], 6)
    common = np.intersect1d(tf, tc)
    fi, ci = np.isin(tf, common), np.isin(tc, common)
    assert len(common) > 800
    d = np.hypot(f["OmniPlatform.x"][fi] - c["OmniPlatform.x"][ci],
                 f["OmniPlatform.y"][fi] - c["OmniPlatform.y"][ci])
    ft = max(np.abs(f[f"WheelTraction{i}.F_t"][fi] - c[f"WheelTraction{i}.F_t"][ci]).max()
             for i in (1, 2, 3))
    assert d.max() * 1e3 == pytest.approx(14.4, abs=0.05)
    assert ft == pytest.approx(8.6, abs=0.05)


@pytest.mark.slow
def test_two_hills_compliant_lifts_wheel_1_at_2_577_s(tmp_path: Path) -> None:
    """docs/results.md and the README: the compliant robot (``--set model=compliant``,
    started on its springs, ``--set t_end=2.7``) crosses the first hill without lifting
    a wheel, min xi 43.7 N (at 2.12 s), and lifts wheel 1 at the second at 2.577 s (xi
    reaches 0 there: on two wheels) and sets it down again by 2.7 s, with a rear wheel
    tilted by up to 1.38 rad; it runs to the end without reaching the tilt limit
    (1.5 rad), while the former limit of 1 rad stops it at 2.53 s, before the lift-off.
    Bands: the quoted rounding (0.05 N; the case's min xi there is 0.004 N from LSODA's
    at rtol 1e-9, its largest xi difference over the run 0.06 N; 0.5 ms on the lift-off,
    located on the dense output: 3e-6 s from the reference; 0.01 rad on the sampled tilt
    peak; 5 ms on the stop, an event located by the solver)."""
    import csv

    quoted("min xi 43.7 N", "lifts wheel 1 at 2.577 s")
    quoted("lifts wheel 1 at 2.577 s", page=ROOT / "README.md")
    s = run_case("wmr3-stability-uneven", tmp_path, {"model": "compliant", "t_end": "2.7"})
    assert s["t_end_s"] == pytest.approx(2.7) and "tilt limit" not in s["solver_status"]
    assert s["liftoff_time_s"] == pytest.approx(2.577, abs=0.0005)
    assert s["tipover_time_s"] == pytest.approx(s["liftoff_time_s"], abs=1e-6)
    rows = list(csv.DictReader(open(tmp_path / "timeseries.csv", encoding="utf-8")))
    first = [r for r in rows if float(r["t"]) < s["liftoff_time_s"] - 0.05]
    assert min(float(r["xi"]) for r in first) == pytest.approx(43.7, abs=0.05)
    assert all(min(float(r[f"N{i}"]) for i in (1, 2, 3)) > 0 for r in first)
    lifted = [r for r in rows if float(r["t"]) > s["liftoff_time_s"]]
    assert float(lifted[0]["N1"]) == 0.0 and float(rows[-1]["N1"]) > 0.0  # lands again
    # the peak 1.377 rad (2 ms samples of the reference); the case's 21.6 ms samples: 1.371
    assert max(-s["delta_range_rad"][0], s["delta_range_rad"][1]) == pytest.approx(1.377,
                                                                                 abs=0.01)
    # the library's former limit, 1 rad, passed before the lift-off
    quoted("with `--set max_wheel_tilt=1` it stops at 2.53 s, before the lift-off")
    s1 = run_case("wmr3-stability-uneven", tmp_path / "tilt1",
                  {"model": "compliant", "t_end": "2.7", "max_wheel_tilt": "1"})  # fmt: skip
    assert "tilt limit" in s1["solver_status"] and s1["liftoff_time_s"] is None
    assert s1["t_end_s"] == pytest.approx(2.53, abs=0.005)
