"""Monolithic compliant three-wheeled robot (wmr_models.wmr3_compliant).

* Passive roll-down on an incline: the platform's energy (an independent
  formula: body kinetic energies and heights) plus the contact's elastic energy
  plus the declared dissipation (joint dampers, contact damper D_n, friction
  D_f, integrated as quadratures from the contact law and traction) stays equal
  to its initial value. Tolerance 1e-5 J against a potential-energy drop of
  about 1 J: the integration (LSODA, rtol 1e-8) errs by about 1e-7 J here, a
  force applied at the wrong point or a wrong sign of a dissipation term errs
  by 1e-2 J or more.
* On a plane at high adhesion (mu_peak = 1) the robot follows the no-slip
  model closely (fast: 1 s; the 10 s comparison with three stiffness levels is
  the slow test and bench/compliant_bench.py).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmr_models.compliant_contact import ContactLaw
from wmr_models.surfaces import Plane
from wmr_models.terrain import SinusoidTerrain
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia, consistent_state, simulate_dynamics
from wmr_models.wmr3_compliant import CompliantModel, simulate_compliant

GEOM = WMR3Geometry()


def _start(ground, gamma=math.pi / 2):
    x = consistent_state(GEOM, ground, 0.0, 0.0, gamma)
    return x, np.concatenate((x[:12], np.zeros(12)))


def test_passive_rolldown_energy_balance():
    ground = SinusoidTerrain(amplitude=0.0, slope_y=-math.tan(0.1))  # downhill along +y
    _, X0 = _start(ground)
    run = simulate_compliant(CompliantModel(), ground, X0, (0.0, 0.0, 0.0), 0.6, n_out=31,
                             rtol=1e-8, atol=1e-10)  # fmt: skip
    assert run.status.startswith("The solver successfully")
    drop = run.energy[0, 1] - run.energy[-1, 1]
    assert drop > 0.5  # it rolls down: about 1 J of potential energy released
    D = run.work[-1]
    assert D[0] == 0.0  # no actuator work
    assert D[2] > 0 and D[3] > 0  # contact and friction dissipate
    assert float(np.max(np.abs(run.energy_residual()))) < 1e-5
    assert np.all(run.N[5:] > 0)  # stays on the ground


def test_plane_close_to_noslip_short():
    """1 s of the plane case: path within 1 mm and xi within 3 % of the no-slip model
    (the no-slip model moves 0.13 m; the compliant one starts with the contact unloaded
    and settles by 0.43 mm within 0.1 s, so xi is compared from 0.2 s)."""
    ground = Plane()
    x, X0 = _start(ground)

    def tq(t, X):
        return (-0.5, -0.75, -0.004 * t)

    ref = simulate_dynamics(GEOM, ground, WMR3Inertia(), x, tq, 1.0, n_out=11)
    run = simulate_compliant(CompliantModel(), ground, X0, tq, 1.0, n_out=11)
    assert np.max(np.linalg.norm(run.X[:, :2] - ref.X[:, :2], axis=1)) < 1e-3
    assert np.allclose(run.xi[2:], ref.xi[2:], rtol=0.03)
    assert np.allclose(run.N[2:].sum(axis=1), 13 * 9.81, rtol=0.01)


def test_liftoff_when_dropped():
    """Dropped from 5 cm onto a plane with a soft damper (c_n = 50 N s/m) the robot
    bounces: contact (N > 0), then lift-off with N exactly 0 while the gap is positive,
    rebounding less high than it fell (the damper dissipates)."""
    ground = Plane()
    _, X0 = _start(ground)
    X0[2] += 0.05
    run = simulate_compliant(CompliantModel(law=ContactLaw(1e5, 50.0)), ground, X0,
                             (0.0, 0.0, 0.0), 0.2, n_out=81)  # fmt: skip
    assert np.all(run.N[run.gap > 0] == 0.0)
    hit = np.flatnonzero(np.any(run.N > 0, axis=1))
    assert hit.size and hit[0] > 0
    after = slice(hit[0], None)
    assert np.any(np.all(run.N[after] == 0.0, axis=1) & np.all(run.gap[after] > 0, axis=1))
    assert 0.0 < float(run.gap[hit[-1] + 1 :].max()) < 0.05
    assert run.work[-1, 2] > 0


@pytest.mark.parametrize("bad", [np.zeros(5)])
def test_bad_state_is_named(bad):
    from wmr_models.errors import ParameterError

    with pytest.raises(ParameterError, match="X0"):
        simulate_compliant(CompliantModel(), Plane(), bad, (0, 0, 0), 1.0)


@pytest.mark.slow
def test_plane_converges_to_noslip_as_stiffness_grows():
    """Plane case, 3 s, mu_peak = 1, at three stiffness levels (k_n = 2.5e4, 1e5, 4e5 N/m
    with c_n ~ sqrt(k_n), v_eps = 0.4, 0.1, 0.025 m/s): the path stays within 2 cm and xi
    within 5 % of the no-slip model (the issue's bounds) and the path difference shrinks
    monotonically as the contact and slip stiffness grow (the no-slip model is the limit).
    The 10 s run is bench/compliant_wmr3.py."""
    ground = Plane()
    x, X0 = _start(ground)

    def tq(t, X):
        return (-0.5, -0.75, -0.004 * t)

    ref = simulate_dynamics(GEOM, ground, WMR3Inertia(), x, tq, 3.0, n_out=31)
    diffs = []
    for k_n, v_eps in [(2.5e4, 0.4), (1e5, 0.1), (4e5, 0.025)]:
        model = CompliantModel(law=ContactLaw(k_n, 300.0 * math.sqrt(k_n / 1e5)), v_eps=v_eps)
        run = simulate_compliant(model, ground, X0, tq, 3.0, n_out=31)
        d = float(np.max(np.linalg.norm(run.X[:, :2] - ref.X[:, :2], axis=1)))
        dxi = float(np.max(np.abs(run.xi[2:] - ref.xi[2:]) / np.abs(ref.xi[2:])))
        assert d < 0.02 and dxi < 0.05, (k_n, v_eps, d, dxi)
        diffs.append(d)
    assert diffs[0] > diffs[1] > diffs[2], diffs
