"""Single wheel with slip on an incline: ideal-rolling limit, steady slip, curve regions,
linear stability of steady slip (rising branch stable, falling branch unstable)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from wmr_models.errors import ParameterError
from wmr_models.single_wheel import (
    SingleWheel,
    SteadySlip,
    curve_regions,
    ideal_rolling_acceleration,
    ideal_rolling_traction,
    rhs,
    simulate,
    speed_ratio,
)
from wmr_models.traction import Burckhardt, Dugoff, Pacejka, PeakedCurve, TractionModel

G = 9.81
DISC = SingleWheel(M_w=20.0, J_w=0.1, r=0.1)  # k = J/(M r^2) = 0.5, a uniform disc
#: a wheel carrying a vehicle share: J_w << M_w r^2 (k = 0.0056)
LOADED = SingleWheel(M_w=100.0, J_w=0.05, r=0.3)


def test_validation() -> None:
    with pytest.raises(ParameterError, match="M_w"):
        SingleWheel(-1.0, 0.1, 0.1)
    with pytest.raises(ParameterError, match="J_w"):
        SingleWheel(1.0, 0.0, 0.1)
    with pytest.raises(ParameterError, match="r "):
        SingleWheel(1.0, 0.1, 0.0)
    with pytest.raises(ParameterError, match="beta"):
        ideal_rolling_acceleration(DISC, beta=math.pi / 2)
    with pytest.raises(ParameterError, match="traction.r"):
        simulate(DISC, TractionModel(PeakedCurve(), r=0.2), t_end=0.1)
    with pytest.raises(ParameterError, match="t_end"):
        simulate(DISC, TractionModel(PeakedCurve(), r=0.1), t_end=0.0)


def test_ideal_rolling_closed_form_by_hand() -> None:
    # (tau/r + F_ext - M g sin b) / (M + J/r^2) = (20 + 5 - 20*9.81*0.5)/(20 + 10)
    a = ideal_rolling_acceleration(DISC, tau=2.0, beta=math.pi / 6, g=G, F_ext=5.0)
    assert a == pytest.approx((20.0 + 5.0 - 98.1) / 30.0, rel=1e-14)
    # the friction it needs makes both of the lecture's equations hold with x_ddot = r theta_ddot
    F = ideal_rolling_traction(DISC, tau=2.0, beta=math.pi / 6, g=G, F_ext=5.0)
    assert DISC.M_w * a == pytest.approx(F + 5.0 - DISC.M_w * G * 0.5, rel=1e-12)
    assert DISC.J_w * a / DISC.r == pytest.approx(2.0 - F * DISC.r, rel=1e-12)


@pytest.mark.parametrize("beta_deg", [10.0, 25.0])
def test_stiff_traction_approaches_ideal_rolling_down_an_incline(beta_deg: float) -> None:
    """Free wheel released on a slope (x up-slope, so it rolls to -x).

    Ideal rolling: a0 = -g sin(beta) / (1 + k). With steady slip lambda the exact
    similarity solution is a = -g sin(beta) / (1 + (1 - |lambda|) k): the relative
    deviation from a0 is |lambda| k / (1 + k) to first order, which is the tolerance.
    """
    beta = math.radians(beta_deg)
    k = DISC.inertia_ratio
    a0 = -G * math.sin(beta) / (1.0 + k)
    assert ideal_rolling_acceleration(DISC, beta=beta, g=G) == pytest.approx(a0, rel=1e-14)
    stiff = TractionModel(PeakedCurve(mu_peak=1.0, slip_peak=0.002), r=DISC.r)
    res = simulate(DISC, stiff, 0.0, t_end=2.0, beta=beta, g=G)
    lam = abs(res.slip[-1])
    assert 0.0 < lam < 1e-3  # rolls, with a small slip
    a = res.x_ddot[-1]
    assert abs(a - a0) / abs(a0) <= 1.05 * lam * k / (1.0 + k)
    assert a == pytest.approx(-G * math.sin(beta) / (1.0 + (1.0 - lam) * k), rel=1e-6)
    # the integrated motion: x(t) = a0 t^2 / 2 to the same relative tolerance (+ start-up)
    t = res.t[-1]
    assert abs(res.x[-1] - 0.5 * a0 * t * t) <= 2.0 * lam * k / (1 + k) * abs(0.5 * a0 * t * t)


def _steady_slip_brief(curve, beta: float, k: float) -> float:
    """Lecture-sign slip lambda in (-1, 0) of a free wheel rolling down a slope.

    Derivation (downhill speeds V, S = r theta_dot > 0, lambda = S/V - 1 < 0, mu = |mu|):
      V_dot = g sin b - mu g cos b,  S_dot = r^2 mu M g cos b / J.
    Steady lambda means S/V constant = S_dot/V_dot = 1 + lambda:
      mu M g cos b r^2 / J = (1 + lambda)(g sin b - mu g cos b).
    """
    def f(lam: float) -> float:
        mu = float(curve.mu(-lam))  # magnitude of the adhesion at |lambda|
        return mu * G * math.cos(beta) / k - (1.0 + lam) * (G * math.sin(beta) - mu * G *
                                                              math.cos(beta))

    return brentq(f, -0.999, -1e-12, xtol=1e-15)


@pytest.mark.parametrize(
    "curve, beta_deg",
    [(PeakedCurve(mu_peak=0.3, slip_peak=0.2), 30.0), (Burckhardt(0.35, 10.0, 0.1), 35.0)],
)
def test_steady_slip_on_an_incline_with_low_adhesion(curve, beta_deg: float) -> None:
    beta = math.radians(beta_deg)
    lam_ref = _steady_slip_brief(curve, beta, DISC.inertia_ratio)
    assert -1.0 < lam_ref < -1e-3
    res = simulate(DISC, TractionModel(curve, r=DISC.r), 0.0, t_end=4.0, beta=beta, g=G)
    assert res.x_dot[-1] < -5.0  # well above v_eps: the regularisation plays no part
    # library sign: motion in -x with the wheel lagging -> force up-slope, lambda > 0
    assert res.slip[-1] > 0 and res.F_t[-1] > 0
    assert res.slip[-1] == pytest.approx(-lam_ref, abs=1e-5)
    # the library's steady-slip solver (mirrored frame: travel in +x, slope -beta)
    roots = SteadySlip(DISC, curve, beta=-beta, g=G).slips(0.0)
    assert min(abs(r - lam_ref) for r in roots) < 1e-10


def test_free_wheel_steady_slip_on_the_falling_branch_is_stable_but_slow() -> None:
    """mu_peak = 0.1 on a 20 deg slope: the root lies past the peak, yet the free
    wheel's slip converges (the sigma of the analysis is < 0 there). Convergence is a
    power law in speed (sigma ~ 1/v), so the tolerance is loose and we check the trend."""
    curve = PeakedCurve(mu_peak=0.1, slip_peak=0.1)
    beta = math.radians(20.0)
    lam_ref = _steady_slip_brief(curve, beta, DISC.inertia_ratio)
    assert -lam_ref > 0.1 and curve.dmu(-lam_ref) < 0  # falling branch
    assert SteadySlip(DISC, curve, beta=-beta, g=G).eigenvalue(lam_ref, 5.0) < 0.0
    res = simulate(DISC, TractionModel(curve, r=DISC.r), 0.0, t_end=4.0, beta=beta, g=G)
    dev = np.abs(res.slip + lam_ref)
    half = len(res.t) // 2
    assert dev[-1] < 0.5 * dev[half // 4] and dev[-1] < dev[half] and dev[-1] < 3e-3


def test_curve_regions_match_closed_form_peaks() -> None:
    pc = curve_regions(PeakedCurve(0.8, 0.1))
    assert pc.stable[0][0] == 0.0 and pc.stable[0][1] == pytest.approx(0.1, abs=1e-12)
    assert pc.unstable == ((pytest.approx(0.1, abs=1e-12), 1.0),)
    bk = Burckhardt()
    s_star = math.log(bk.c1 * bk.c2 / bk.c3) / bk.c2
    br = curve_regions(bk)
    assert br.stable == ((0.0, pytest.approx(s_star, abs=1e-12)),)
    assert br.unstable == ((pytest.approx(s_star, abs=1e-12), 1.0),)
    # Pacejka with E = 0: peak at B s = tan(pi / (2 C))
    pj = Pacejka(mu_peak=0.9, B=8.0, C=1.6, E=0.0)
    s_pj = math.tan(math.pi / (2 * pj.C)) / pj.B
    assert curve_regions(pj).stable[0][1] == pytest.approx(s_pj, abs=1e-10)
    # plain Dugoff has no unstable region; with decay it has one
    assert curve_regions(Dugoff()).unstable == ()
    assert curve_regions(Dugoff()).stable == ((0.0, 1.0),)
    assert len(curve_regions(Dugoff(decay=0.3)).unstable) == 1


def test_speed_ratio_is_the_slip_definition() -> None:
    for lam in (-0.7, -0.1, 0.0, 0.2, 0.9):
        rho, d = speed_ratio(lam)
        s, v = rho * 3.0, 3.0
        assert (s - v) / max(s, v) == pytest.approx(lam, abs=1e-14)
        h = 1e-6
        num = (speed_ratio(lam + h)[0] - speed_ratio(lam - h)[0]) / (2 * h)
        if lam != 0.0:
            assert d == pytest.approx(1.0 / num, rel=1e-6)


def _slip_rate(wheel: SingleWheel, curve, lam: float, v: float, tau: float) -> float:
    """d lambda / dt from the full right-hand side (independent of the analysis)."""
    rho, _ = speed_ratio(lam)
    tm = TractionModel(curve, r=wheel.r)
    state = np.array([0.0, v, 0.0, rho * v / wheel.r])
    d = rhs(0.0, state, wheel, tm, tau, 0.0, G)
    v_dot, s_dot = d[1], d[3] * wheel.r
    s = rho * v
    if s >= v:  # lambda = 1 - v/s
        return (v * s_dot - s * v_dot) / s**2
    return (s_dot * v - s * v_dot) / v**2  # lambda = s/v - 1


@pytest.mark.parametrize("wheel", [DISC, LOADED])
@pytest.mark.parametrize("lam", [0.02, 0.06, 0.3, 0.5, 0.8, -0.05, -0.4])
def test_eigenvalue_matches_the_full_model_and_the_torque_slope(wheel, lam) -> None:
    curve = PeakedCurve()
    v = 8.0
    steady = SteadySlip(wheel, curve, g=G)
    tau = steady.torque(lam)
    assert abs(_slip_rate(wheel, curve, lam, v, tau)) < 1e-9  # it is a steady slip
    h = 1e-6
    num = (_slip_rate(wheel, curve, lam + h, v, tau) - _slip_rate(wheel, curve, lam - h, v, tau))
    num /= 2 * h
    sig = steady.eigenvalue(lam, v)
    assert sig == pytest.approx(num, rel=1e-5, abs=1e-6)
    # sigma = -(r / (J v)) d tau*/d rho
    rho_p, rho_m = speed_ratio(lam + h)[0], speed_ratio(lam - h)[0]
    dtau = steady.torque(lam + h) - steady.torque(lam - h)
    assert sig == pytest.approx(-wheel.r / (wheel.J_w * v) * dtau / (rho_p - rho_m), rel=1e-5)


@pytest.mark.parametrize("curve", [PeakedCurve(), Burckhardt(), Pacejka(), Dugoff(decay=0.3)])
@pytest.mark.parametrize("wheel", [DISC, LOADED])
def test_rising_branch_is_stable(curve, wheel) -> None:
    (lo, hi), = curve_regions(curve).stable
    for lam in np.linspace(lo + 1e-3, hi - 1e-3, 25):
        assert SteadySlip(wheel, curve, g=G).eigenvalue(lam, 5.0) < 0.0


@pytest.mark.parametrize("curve", [PeakedCurve(), Burckhardt(), Pacejka(), Dugoff(decay=0.3)])
def test_falling_branch_is_unstable_for_a_loaded_wheel(curve) -> None:
    """J_w << M_w r^2: sigma > 0 wherever |mu'| exceeds the small threshold
    v_dot / (lambda_rho N (r^2/J + rho/M)) of the module docstring."""
    (lo, hi), = curve_regions(curve).unstable
    checked = 0
    for lam in np.linspace(lo, min(hi, 0.98), 60)[1:]:
        rho, drho = speed_ratio(lam)
        N = LOADED.M_w * G
        threshold = (float(curve.mu(lam)) * G) / (
            drho * N * (LOADED.r**2 / LOADED.J_w + rho / LOADED.M_w)
        )
        sig = SteadySlip(LOADED, curve, g=G).eigenvalue(lam, 5.0)
        assert (sig > 0.0) == (-float(curve.dmu(lam)) > threshold)
        checked += sig > 0.0
    assert checked >= 40  # most of the falling branch (Pacejka E=0.97 has a flat tail)


def test_heavy_spin_inertia_can_stabilise_a_gentle_falling_branch() -> None:
    """Documented caveat: with J_w >> M_w r^2 the sign of mu' alone does not decide."""
    heavy = SingleWheel(M_w=16.7, J_w=2.0, r=0.1)  # the lecture robot's wheel, k = 12
    assert SteadySlip(heavy, PeakedCurve(), g=G).eigenvalue(0.3, 5.0) < 0.0


def test_fixed_torque_simulation_runs_away_from_the_falling_branch() -> None:
    """Three steady slips at tau = 220 N m (LOADED wheel): the middle one, on the
    falling branch, is unstable: perturbed up it runs to the high-slip one, perturbed
    down it returns to the rising-branch one."""
    curve = PeakedCurve()
    tau = 220.0
    steady = SteadySlip(LOADED, curve, g=G)
    lo, mid, hi = steady.slips(tau)
    assert lo < 0.1 < mid < hi
    assert steady.eigenvalue(lo, 10.0) < 0
    assert steady.eigenvalue(mid, 10.0) > 0
    assert steady.eigenvalue(hi, 10.0) < 0
    tm = TractionModel(curve, r=LOADED.r)
    ends = []
    for d in (+0.01, -0.01):
        rho, _ = speed_ratio(mid + d)
        x0 = (0.0, 10.0, 0.0, rho * 10.0 / LOADED.r)
        res = simulate(LOADED, tm, tau, t_end=1.5, x0=x0, g=G)
        ends.append(res.slip[-1])
    assert ends[0] > mid + 0.3  # ran up towards the high-slip root
    assert ends[1] == pytest.approx(lo, abs=0.01)
