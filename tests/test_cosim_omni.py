"""omni3_flat system tests on build/fmus (conftest rebuilds them when missing or stale).

Tolerances: at h = 1 ms the co-simulation of the circle follows the monolithic
LSODA reference to a few mm (first order in h, bench/ measures the order);
5 mm over 1 s leaves room for the explicit coupling's O(h) error.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from cosim_fixtures.helpers import NEEDS_ROBOT_FMUS

ROOT = Path(__file__).resolve().parents[1]
FMUS = ROOT / "build" / "fmus"
pytestmark = NEEDS_ROBOT_FMUS


@pytest.fixture(scope="module")
def ssp(tmp_path_factory):
    from wmr_apps.systems import omni3_flat as m

    return m.build_system(FMUS, tmp_path_factory.mktemp("sys") / "omni3_flat.ssp")


def test_ssp_is_schema_valid_and_has_the_loop(ssp):
    from cosim.master import Coupling
    from cosim.ssp import read_ssp, validate_ssd

    assert validate_ssd(ssp) == []
    s = read_ssp(ssp)
    assert len(s.instances) == 8
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = s.validate()
    # the traction Jacobian inputs stay 0 in the plain (zero-order-hold) system; the
    # linearised variant connects them (wmr_apps/systems/omni3_flat.py)
    jac = {f"OmniPlatform.dF_t_{d}[{i}]" for d in ("domega", "dv_roll") for i in (1, 2, 3)}
    # WheelTraction's lateral slip input (combined slip, issue 10) stays 0 on the omni robot
    v_lat = {f"WheelTraction{i}.v_lat" for i in (1, 2, 3)}
    assert set(r.unconnected_inputs) == {"OmniPlatform.F_dist.x", "OmniPlatform.F_dist.y",
                                         "OmniPlatform.M_dist.z"} | jac | v_lat
    cs = Coupling(r, start_time=0.0, stop_time=1.0)
    try:
        (loop,) = cs.loops
        assert {"TerrainContact.N[1]", "WheelTraction1.F_t", "OmniPlatform.ax"} <= \
            set(loop.members)
    finally:
        cs.close()


@pytest.mark.slow
def test_circle_close_to_monolithic(ssp):
    """1 s of the reference circle through the plain ``simulate`` API.

    Same parameters on both sides (the SSP carries the reference choices of
    wmr_apps.cases.omni_cases) and the SSP's default step (0.25 ms); the
    zero-order-hold coupling error is O(h): 4 h x 1 m/s = 1 mm is the bound.
    """
    from cosim import read_ssp, simulate
    from wmr_apps.cases import omni_cases as oc
    from wmr_models.omni_sim import simulate as mono

    T = 1.0
    s = read_ssp(ssp)
    h = s.experiment.step_size
    assert h == pytest.approx(2.5e-4)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = simulate(s, stop_time=T, step_size=h, keep_in_memory=True,
                     record=["OmniPlatform.x", "OmniPlatform.y"]).data
    p = oc.CIRCLE_DEFAULTS
    ref = mono(oc.omni_scenario(p, oc.case_trajectory("circle", p), "computed_torque", T))
    x = np.interp(d["time"], ref.t, ref.pose[:, 0])
    y = np.interp(d["time"], ref.t, ref.pose[:, 1])
    assert np.max(np.hypot(d["OmniPlatform.x"] - x, d["OmniPlatform.y"] - y)) < 4 * h * 1.0


def test_lqr_swap_into_the_robot_system(ssp, tmp_path):
    """--swap Controller=LQRController.fmu into omni3_flat: the swapped run is the LQR
    closed loop, not the computed-torque one. Against the monolithic reference with the
    LQR law (same design defaults; outputs every 1 ms) over 0.1 s:

    * torques at t0 equal to 1e-9 N m (same Riccati gain, same start state; saturated);
    * torques within 0.1 N m: the zero-order-hold coupling lags one step h = 0.25 ms,
      at the torques' rate (< 50 N m/s here) 0.0125 N m; measured 0.014 N m. The
      computed-torque law's torques differ by 0.88 N m, so a swap that kept the old
      controller fails;
    * positions within 5 um (measured 0.15 um; the computed-torque run is 50 um off).
    """
    from cosim import read_ssp, simulate
    from cosim.scenario import apply_overrides
    from wmr_apps.cases import omni_cases as oc
    from wmr_models.omni_sim import simulate as mono
    from wmr_models.trajectory import Shape, Trajectory

    T = 0.1
    s = read_ssp(ssp)
    h = s.experiment.step_size
    apply_overrides(s, {}, {"Controller": FMUS / "LQRController.fmu"})
    rec = ["OmniPlatform.x", "OmniPlatform.y"] + [f"Controller.tau[{i}]" for i in (1, 2, 3)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = simulate(s, stop_time=T, step_size=h, keep_in_memory=True, record=rec).data
    p = oc.CIRCLE_DEFAULTS
    traj = Trajectory(shape=Shape.CIRCLE, speed=p["speed"], radius=p["radius"])
    ref = mono(oc.omni_scenario(p, traj, "lqr", T, dt_out=1e-3))
    ct = mono(oc.omni_scenario(p, traj, "computed_torque", T, dt_out=1e-3))
    tau0 = np.array([d[f"Controller.tau[{i}]"][0] for i in (1, 2, 3)])
    np.testing.assert_allclose(tau0, ref.tau[0], rtol=0, atol=1e-9)
    def pos_err(r):
        x = np.interp(d["time"], r.t, r.pose[:, 0])
        y = np.interp(d["time"], r.t, r.pose[:, 1])
        return np.max(np.hypot(d["OmniPlatform.x"] - x, d["OmniPlatform.y"] - y))

    def tau_err(r):
        return max(np.max(np.abs(d[f"Controller.tau[{i + 1}]"] - np.interp(d["time"], r.t,
                                                                           r.tau[:, i])))
                   for i in range(3))

    assert tau_err(ref) < 0.1 and tau_err(ct) > 0.5
    assert pos_err(ref) < 5e-6 < pos_err(ct)
