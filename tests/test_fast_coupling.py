"""Issue 11: the fast co-simulation of the reference circle vs its monolithic reference.

The fast coupling (``omni3_flat_linearised.ssp``, ``scenarios/omni3_ct_circle_fast.toml``):
traction linearised over the step through the WheelTraction interface
Jacobians, h = 10 ms, platform RK4 sub-steps chosen by its stability bound
(at least 2), so controller and trajectory are sampled at 100 Hz. Its monolithic reference is the
same model: :func:`wmr_models.omni_sim.simulate_sampled` with the controller
sampled every 10 ms (LSODA, rtol 1e-8, between samples).

Bounds (issue 11): F_t within 10 N and the platform position within 1 mm at
every recorded time (every 10 ms step), with the scenario's loop tolerance
(1e-6 m/s^2 on the torn accelerations). Measured over 9 s: 0.012 mm and
0.41 N (the same to 4 digits with the default 1e-9), so the bounds hold with
a wide margin; they are what the issue asks for, not fitted to the
measurement. The test can fail: the same step
with F_t held over the step (no Jacobian connections) chatters (> 100 N).

The relaxation-length option (WheelTraction ``sigma``) is checked against its
own monolithic run (``relaxation_length``) at its accurate step, 0.25 ms
(measured over 1.5 s: 0.09 mm, 4.8 N; at 0.5 ms already 11.6 N: it does not
allow a larger step, see the README). The algebraic model with the plain
coupling at 0.25 ms stays tested in tests/test_scenarios.py.
"""

from __future__ import annotations

import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest

from wmr_apps.systems import omni3_flat

ROOT = Path(__file__).resolve().parents[1]
FMUS = ROOT / "build" / "fmus"
NEEDED = ["Trajectory", "ComputedTorqueController", "OmniPlatform", "WheelTraction",
          "TerrainContact", "StabilityMonitor"]
pytestmark = [
    pytest.mark.fmu,
]
NAMES = ["OmniPlatform.x", "OmniPlatform.y"] + [f"WheelTraction{i}.F_t" for i in (1, 2, 3)]
FAST = tomllib.loads((ROOT / "scenarios" / "omni3_ct_circle_fast.toml").read_text())
#: the scenario's load-transfer loop tolerance (its comment says why it is enough)
FAST_LOOP = FAST["scenario"].get("loop", {})


@pytest.fixture(scope="module")
def ssps(tmp_path_factory):
    from wmr_fmi_tools.host import ensure_built

    ensure_built(FMUS)  # under the build lock: never read an FMU another worker is writing
    plain = omni3_flat.build_system(FMUS, tmp_path_factory.mktemp("sys") / "omni3_flat.ssp")
    return plain, plain.with_name("omni3_flat_linearised.ssp")


def _cosim(ssp: Path, T: float, h: float, params=None, multiples=None, loop=None):
    """Co-simulate; ``loop``: the loop-solver options (a dict; None: the defaults)."""
    from cosim import read_ssp, simulate
    from cosim.loops import LoopOptions
    from cosim.scenario import apply_overrides

    s = read_ssp(ssp)
    apply_overrides(s, {**FAST["parameters"], **(params or {})}, {})
    for name, k in (multiples or {}).items():
        s.instances[name].step_multiple = k
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return simulate(s, stop_time=T, step_size=h, algorithm="jacobi", keep_in_memory=True,
                        record=NAMES, loop=LoopOptions(**(loop or {}))).data


def _reference(T: float, dt_out: float, period: float | None = None, sigma: float = 0.0):
    from wmr_apps.cases.omni_cases import CIRCLE_DEFAULTS as P
    from wmr_apps.cases.omni_cases import case_trajectory, omni_scenario
    from wmr_models.omni_sim import simulate, simulate_sampled

    sc = omni_scenario(P, case_trajectory("circle", P), controller="computed_torque", t_end=T,
                       dt_out=dt_out, relaxation_length=sigma)
    return simulate_sampled(sc, period) if period else simulate(sc)


def _errors(d, ref) -> tuple[float, float]:
    """Max position [m] and F_t [N] differences at the co-simulation's recorded times
    (which are reference output times: no interpolation error)."""
    t = d["time"]
    k = np.searchsorted(ref.t, t - 1e-9)
    assert np.allclose(ref.t[k], t, atol=1e-9)
    e_pos = np.max(np.hypot(d["OmniPlatform.x"] - ref.pose[k, 0],
                            d["OmniPlatform.y"] - ref.pose[k, 1]))
    e_f = max(np.max(np.abs(d[f"WheelTraction{i}.F_t"] - ref.F_t[k, i - 1])) for i in (1, 2, 3))
    return float(e_pos), float(e_f)


def _fast_setup():
    m = omni3_flat
    h = FAST["scenario"]["step_size"]
    assert h == m.FAST_STEP
    return h, m.FAST_STEP * m.FAST_CONTROL_MULTIPLE


def test_fast_coupling_start_from_rest(ssps):
    """The stiffest phase (all wheels below v_eps at the start), 1 s."""
    plain, fast = ssps
    h, period = _fast_setup()
    ref = _reference(1.0, h, period)
    e_pos, e_f = _errors(_cosim(fast, 1.0, h, loop=FAST_LOOP), ref)
    assert e_pos < 1e-3 and e_f < 10.0
    m = omni3_flat
    _, e_f_held = _errors(_cosim(plain, 1.0, h, {"OmniPlatform.n_sub": m.FAST_N_SUB}), ref)
    assert e_f_held > 100.0  # F_t held over the step chatters: the bound can fail


@pytest.mark.slow
def test_fast_coupling_one_revolution(ssps):
    """The whole scenario: every recorded time of one revolution."""
    _, fast = ssps
    h, period = _fast_setup()
    T = FAST["scenario"]["stop_time"]
    e_pos, e_f = _errors(_cosim(fast, T, h, loop=FAST_LOOP), _reference(T, h, period))
    assert e_pos < 1e-3 and e_f < 10.0


@pytest.mark.slow
def test_relaxation_option_matches_its_monolithic_run(ssps):
    plain, _ = ssps
    T, h, sigma = 1.5, 2.5e-4, 0.05
    params = {f"WheelTraction{i}.sigma": sigma for i in (1, 2, 3)}
    d = _cosim(plain, T, h, params)
    ref = _reference(T, 2.5e-4, sigma=sigma)
    e_pos, e_f = _errors(d, ref)
    assert e_pos < 1e-3 and e_f < 10.0
