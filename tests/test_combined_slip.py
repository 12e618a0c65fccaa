"""Combined slip on a friction circle (wmr_models.traction.combined_slip_traction).

Closed forms from the adhesion curves' own formulas; v_lat = 0 must equal the
longitudinal model bit for bit (==, no tolerance).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmr_models.traction import (
    Burckhardt,
    Dugoff,
    Pacejka,
    PeakedCurve,
    TractionModel,
    combined_slip_traction,
)

CURVES = [PeakedCurve(1.0), Burckhardt(), Pacejka(0.9), Dugoff(0.8, 12.0, 0.2)]


@pytest.mark.parametrize("curve", CURVES, ids=lambda c: type(c).__name__)
def test_zero_lateral_slip_is_bit_for_bit_longitudinal(curve):
    tm = TractionModel(curve, r=0.3, v_eps=0.1)
    rng = np.random.default_rng(7)
    samples = rng.normal([0, 0, 40], [5, 1.5, 30], (200, 3))
    for om, v, N in samples:
        F, lam, mu = tm.evaluate(float(om), float(v), float(N))
        Fc, Fl, lc, ll, muc = combined_slip_traction(curve, om, v, 0.0, N, 0.3, 0.1)
        assert (Fc, lc, muc) == (F, lam, mu)
        assert Fl == 0.0 and ll == 0.0


def test_friction_circle_closed_form():
    """slip 0.03, slip_lat 0.04 -> resultant 0.05 = slip_peak/2 on the peaked curve:
    mu = mu_peak x (2 - x), x = 0.5 -> 0.75 mu_peak, split 3:4 along the slip vector."""
    curve = PeakedCurve(mu_peak=1.0, slip_peak=0.1)
    v = 1.0
    om = (v + 0.03 * v / 0.97) / 0.3  # s - v = 0.03 * max(s, v) with s > v: s = v / 0.97
    s_surf = om * 0.3
    v_lat = -0.04 * s_surf
    F, Fl, lam, lam_y, mu = combined_slip_traction(curve, om, v, v_lat, 100.0, 0.3)
    assert lam == pytest.approx(0.03, abs=1e-12) and lam_y == pytest.approx(0.04, abs=1e-12)
    assert mu == pytest.approx(0.75, abs=1e-12)
    assert F == pytest.approx(75.0 * 0.6, abs=1e-9) and Fl == pytest.approx(75.0 * 0.8, abs=1e-9)


def test_pure_lateral_sliding_and_bounds():
    curve = PeakedCurve(mu_peak=0.9)
    # rolling exactly (s = v) while sliding sideways: purely lateral force against v_lat
    F, Fl, lam, lam_y, mu = combined_slip_traction(curve, 2.0 / 0.3, 2.0, 0.1, 50.0, 0.3)
    assert F == 0.0 and Fl < 0 and Fl == pytest.approx(-curve.mu(0.05) * 50.0, rel=1e-12)
    rng = np.random.default_rng(3)
    for om, v, vl in rng.normal(0, [8, 2, 1], (300, 3)):
        F, Fl, *_ = combined_slip_traction(curve, om, v, vl, 50.0, 0.3)
        assert math.hypot(F, Fl) <= 0.9 * 50.0 * (1 + 1e-12)
        assert Fl * vl <= 0.0  # the lateral force never pushes along the lateral sliding
    # lifted wheel: no force
    assert combined_slip_traction(curve, 3.0, 0.0, 0.5, -10.0, 0.3)[:2] == (0.0, 0.0)


def test_continuous_as_lateral_slip_vanishes():
    curve = Burckhardt()
    for om, v in [(4.0, 1.0), (-2.0, 0.5), (3.0, -1.0), (0.0, 0.03)]:
        F0 = combined_slip_traction(curve, om, v, 0.0, 60.0, 0.3)[0]
        F1 = combined_slip_traction(curve, om, v, 1e-10, 60.0, 0.3)[0]
        assert F1 == pytest.approx(F0, abs=1e-6)
