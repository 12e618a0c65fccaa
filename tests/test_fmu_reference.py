"""Each FMU driven through fmpy matches the library function it wraps.

* Against ``fmus/<Name>/reference.csv`` (made by ``python -m wmr_fmi_tools.references``
  from the library, not from the FMU): the stateless FMUs and the controllers
  call the same library code on the same doubles, so they must agree to
  rounding (rtol 1e-12); OmniPlatform integrates with one RK4 step per 10 ms
  while the reference uses DOP853 at rtol 1e-12, so the tolerance is RK4's
  global error over 1 s, bounded here by 1e-9 (measured 9.3e-11).
* Closed forms: a constant x-force on the platform gives x = F t^2 / (2 M)
  (RK4 is exact for this quadratic), a torque on a wheel with no traction
  spins it at tau t / I_w, the load transfer sums to M g_n, and a level
  symmetric support gives theta_i = atan(d_i / h).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from wmr_fmi_tools.host import Instance, ensure_built, read_csv, run_scenario
from wmr_fmi_tools.references import SCENARIOS, reference_path
from wmr_models.omni import OmniGeometry
from wmr_models.traction import TractionModel, make_curve

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.fmu

RTOL = {"OmniPlatform": 1e-9}


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_built()


@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_matches_reference_csv(fmu_dir, name):
    t_ref, names, ref = read_csv(reference_path(name))
    sc = SCENARIOS[name]
    sc = type(sc)(sc.params, sc.inputs, sc.h, sc.n, tuple(names))
    t, got_names, got = run_scenario(fmu_dir / f"{name}.fmu", sc)
    assert got_names == names
    np.testing.assert_allclose(t, t_ref, rtol=0, atol=1e-15)
    rtol = RTOL.get(name, 1e-12)
    scale = np.maximum(np.abs(ref), 1.0)
    err = np.max(np.abs(got - ref) / scale)
    assert err <= rtol, f"{name}: max scaled error {err:.3g} > {rtol}"


@pytest.mark.parametrize("model,params", [
    (0, {"mu_peak": 0.9, "slip_peak": 0.12, "slide_ratio": 0.6}),
    (1, {"c1": 1.1, "c2": 20.0, "c3": 0.4}),
    (2, {"mu_peak": 0.7, "B": 8.0, "C": 1.7, "E": 0.9}),
    (3, {"mu_peak": 0.8, "c_stiff": 12.0, "decay": 0.2}),
])
def test_wheel_traction_models_match_library(fmu_dir, model, params):
    inst = Instance(fmu_dir / "WheelTraction.fmu", f"m{model}", {"model": model, **params})
    tm = TractionModel(make_curve(model, **params), r=0.1)
    rng = np.random.default_rng(model)
    try:
        for omega, v, N in rng.uniform([-30, -3, -50], [30, 3, 500], size=(200, 3)):
            inst.set(omega=omega, v_roll=v, N=N)  # read back at once: no step delay
            got = inst.get("F_t", "slip", "mu")
            assert got == pytest.approx(list(tm.evaluate(omega, v, N)), rel=1e-14, abs=1e-14)
    finally:
        inst.close()


def test_platform_closed_forms(fmu_dir):
    geo = OmniGeometry()
    Fx, M, Iw, tau = 20.0, 50.0, 2.0, 3.0
    # F_t with r [R]^T F_t = (Fx, 0, 0): a pure x-force, no moment
    F_t = np.linalg.solve(geo.r * geo.R.T, [Fx, 0.0, 0.0])
    inst = Instance(fmu_dir / "OmniPlatform.fmu", "cf")
    try:
        inst.set(**{f"F_t[{i + 1}]": F_t[i] for i in range(3)})
        h, n = 0.01, 100
        assert inst.step(h, n) == 0
        T = n * h
        x, y, psi, ax = inst.get("x", "y", "psi", "ax")
        assert x == pytest.approx(Fx * T * T / (2 * M), rel=1e-12)
        assert abs(y) < 1e-14 and abs(psi) < 1e-14
        assert ax == pytest.approx(Fx / M, rel=1e-12)
        # the traction brakes the wheels: theta_ddot = -r F_t / I_w
        omega = inst.getv(["omega[1]", "omega[2]", "omega[3]"])
        np.testing.assert_allclose(omega, -geo.r * F_t * T / Iw, rtol=1e-12, atol=1e-14)
    finally:
        inst.close()
    inst = Instance(fmu_dir / "OmniPlatform.fmu", "spin")
    try:
        inst.set(**{"tau[2]": tau})
        assert inst.step(0.05, 20) == 0
        assert inst.get1("omega[2]") == pytest.approx(tau * 1.0 / Iw, rel=1e-12)
        assert inst.get("x", "y", "psi") == [0.0, 0.0, 0.0]
    finally:
        inst.close()


def test_terrain_and_stability_closed_forms(fmu_dir):
    tc = Instance(fmu_dir / "TerrainContact.fmu", "tc", {"slope": 0.2, "h_com": 0.3})
    sm = Instance(fmu_dir / "StabilityMonitor.fmu", "sm")
    try:
        tc.set(x=1.0, y=2.0, psi=0.7, ax=0.4, ay=-0.3)
        N = tc.getv(["N[1]", "N[2]", "N[3]"])
        assert N.sum() == pytest.approx(50.0 * 9.81 * math.cos(0.2), rel=1e-13)
        assert tc.get1("g_normal") == pytest.approx(9.81 * math.cos(0.2), rel=1e-15)
        # level ground, at rest, CoM over the centre: theta_i = atan(d / h), d = L cos 60 deg
        theta = sm.getv(["theta[1]", "theta[2]", "theta[3]"])
        np.testing.assert_allclose(theta, math.atan(0.25 / 0.2), rtol=1e-12)
        assert sm.get1("xi") == pytest.approx(math.atan(0.25 / 0.2) * 50 * 9.81, rel=1e-12)
        assert sm.get1("tipover") is False or sm.get1("tipover") == 0
        # a lateral acceleration beyond d/h * g tips it over about the axis it pushes across
        sm.set(**{"f_r.x": -50 * 9.81 * 0.25 / 0.2 * 1.2})
        assert bool(sm.get1("tipover")) and sm.get1("xi") < 0
        assert sm.get1("critical_axis") == 2  # axis 2 joins contacts 2 and 3 (x = -0.25)
    finally:
        tc.close()
        sm.close()
