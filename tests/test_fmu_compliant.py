"""TorusContact and WMR3Platform FMUs, and the wmr3_compliant system.

Fast tier: fmpy validation with units and the contract names of INTERFACES.md;
the library references (``wmr_fmi_tools/compliant_references.py``:
TorusContact from the same library function, tolerance 1e-10 scaled: the FMU warm-starts
Newton from the last contact, the reference does not, both converge to 1e-13 m, times
k_n = 1e5 N/m is 1e-8 N on forces of about 100 N;
WMR3Platform integrated per step by DOP853 at rtol 1e-12 instead of the FMU's
RK4 at h = 5 ms, whose error is O(h^4) ~ 1e-9 here: tolerance 1e-7 scaled);
lift-off gives N = 0 exactly in the FMU.
Slow tier: the .ssp co-simulated by our Jacobi against the monolithic
compliant reference, and in libcosim against our Jacobi with libcosim's
exchange (1e-9 m).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from wmr3_fmu_helpers import checked_description

from wmr_fmi_tools.compliant_references import SCENARIOS, reference_path
from wmr_fmi_tools.host import ensure_built, read_csv, run_scenario

pytestmark = pytest.mark.fmu

NAMES = ("TorusContact", "WMR3Platform")
CONTRACT = {
    "TorusContact": ["r1", "r2", "k_n", "c_n", "terrain", "c.x", "c.z", "axle.y", "v_c.x",
                     "w.z", "p.x", "p.z", "n.z", "gap", "N", "t.x", "t.z", "v_long",
                     "v_slip_long", "v_slip_lat", "r_eff"],
    "WMR3Platform": ["terrain", "tau[1]", "tau[3]", "F_c[1].x", "F_c[3].z", "p[2].y", "c[1].x",
                     "axle[2].z", "v_c[3].y", "w[1].x", "x_c", "y_c", "z_c", "gamma", "beta",
                     "alpha", "theta[1]", "theta_dot[3]", "delta[1]", "delta[2]", "phi_3",
                     "com.x", "f_r.z", "n_r.x"],
}  # fmt: skip
RTOL = {"TorusContact": 1e-10, "WMR3Platform": 1e-7}


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_built()


@pytest.mark.parametrize("name", NAMES)
def test_validates_with_units_and_contract_names(fmu_dir, name):
    root, units, _ = checked_description(fmu_dir / f"{name}.fmu")
    names = set()
    for sv in root.iter("ScalarVariable"):
        names.add(sv.get("name"))
        if sv[0].tag == "Real":
            assert sv[0].get("unit") in units, sv.get("name")
    assert set(CONTRACT[name]) <= names, set(CONTRACT[name]) - names


@pytest.mark.parametrize("name", NAMES)
def test_matches_library_reference(fmu_dir, name):
    t_ref, names, ref = read_csv(reference_path(name))
    sc = SCENARIOS[name]
    t, got_names, got = run_scenario(fmu_dir / f"{name}.fmu", sc)
    assert got_names == names
    np.testing.assert_allclose(t, t_ref, rtol=0, atol=1e-15)
    err = np.max(np.abs(got - ref) / np.maximum(np.abs(ref), 1.0))
    assert err <= RTOL[name], f"{name}: max scaled error {err:.3g}"
    if name == "TorusContact":
        k = names.index("N")
        gap = got[:, names.index("gap")]
        assert np.all(got[gap > 0, k] == 0.0) and np.any(gap > 0)  # lift-off: N = 0
        assert np.all(got[gap < 0, k] > 0.0)


def test_wheel_traction_v_lat_zero_is_bit_for_bit(fmu_dir):
    """WheelTraction with v_lat = 0 (unconnected, as in omni3_flat) gives exactly (==) the
    longitudinal library model's F_t, slip, mu, and F_lat = 0; with v_lat != 0 exactly
    the library's combined_slip_traction."""
    from wmr_fmi_tools.host import Instance
    from wmr_models.traction import TractionModel, combined_slip_traction, make_curve

    params = {"model": 0, "mu_peak": 0.9, "slip_peak": 0.15, "r": 0.1}
    tm = TractionModel(make_curve(0, mu_peak=0.9, slip_peak=0.15, slide_ratio=0.7), r=0.1)
    inst = Instance(fmu_dir / "WheelTraction.fmu", "wt", params)
    try:
        rng = np.random.default_rng(11)
        for om, v, N in rng.normal([3.0, 0.3, 50.0], [10.0, 1.0, 20.0], (50, 3)):
            inst.set(omega=float(om), v_roll=float(v), N=float(N))
            got = inst.get("F_t", "slip", "mu", "F_lat")
            F, lam, mu = tm.evaluate(float(om), float(v), float(N))
            assert got == [F, lam, mu, 0.0]
            inst.set(v_lat=0.2)
            got = inst.get("F_t", "F_lat", "slip", "mu")
            Fc, Fl, _, _, muc = combined_slip_traction(tm.curve, float(om), float(v), 0.2,
                                                       float(N), 0.1, tm.v_eps)  # fmt: skip
            assert got == [Fc, Fl, lam, muc]  # slip stays the longitudinal ratio
            inst.set(v_lat=0.0)
    finally:
        inst.close()
