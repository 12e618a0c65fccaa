"""The ``wmr3_compliant`` system (8 FMUs) co-simulated, against two independent references.

1. Our Jacobi vs the monolithic :func:`wmr_models.wmr3_compliant.simulate_compliant`
   of the same model (same library functions, one ODE, LSODA at rtol 1e-9).
   The system couples the stiff contact and slip forces through WMR3Platform's
   linearised coupling (:mod:`wmr_models.compliant_coupling`: tangent-plane
   contact, law slopes and traction partials exchanged once per macro step,
   integrated by the platform in ROS2 sub-steps), at h = 0.01 s. Its
   differences to the monolithic run: the linearisation of the traction
   coefficients over the step (the tangent on the curve's rising branch, the
   secant on the falling one), the tangent plane (exact on the plane), the
   held torques, and ROS2's O(dt^2) error (dt = 3.3 ms). Both forms start at
   rest on the contact springs (wmr3_compliant.compliant_equilibrium).
   Without the coupling (forces held over the step, ``linearised=False``) the
   stiffest mode, the lateral slip of a wheel (slip stiffness mu'(0) N / v_eps
   = 20 x 43 N / 0.1 m/s = 8.6e3 N s/m on an effective mass below 1 kg, a time
   constant below 0.12 ms), is explicit Euler: at h = 1e-4 s the lateral force
   flips sign every step at the friction limit (a period-2 limit cycle, +-65 N),
   the reason for the coupling.
2. libcosim running the written .ssp vs our Jacobi with libcosim's exchange
   (``exchange="direct"``) and initialization (``init_passes=3``: the coupling's
   chain WMR3Platform -> TorusContact -> WheelTraction -> WMR3Platform is three
   feedthrough levels deep; see tests/test_interop_ssp.py): same FMUs, same
   arithmetic, 1e-9 m (the issue's).
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest
from system_param_tools import run_tool

from wmr_apps.systems.wmr3_compliant import DEFAULT_STEP, TORQUES, TRACTION, wmr3_compliant_system
from wmr_fmi_tools.host import ensure_built

# The host's wmr_models first (module level, before any FMU is loaded): an FMU loaded
# in this process imports the wmr_models bundled in its extraction folder if none is
# loaded yet, and that folder is gone after the run, so later imports of other
# wmr_models modules in this process (other tests) would fail.
from wmr_models.surfaces import Plane
from wmr_models.traction import PeakedCurve
from wmr_models.wmr3_compliant import CompliantModel, compliant_equilibrium, simulate_compliant

pytestmark = pytest.mark.fmu

WHEELS = (1, 2, 3)
REC = (["WMR3Platform.x_c", "WMR3Platform.y_c", "WMR3Platform.z_c", "WMR3Platform.gamma",
        "StabilityMonitor.xi"] + [f"TorusContact{i}.N" for i in WHEELS]
       + [f"WheelTraction{i}.F_lat" for i in WHEELS])  # fmt: skip


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_built()


def _system(fmu_dir: Path, T: float, h: float, linearised: bool = True):
    s = wmr3_compliant_system(fmu_dir, linearised)
    s.experiment.stop_time, s.experiment.step_size = T, h
    return s


def _jacobi(fmu_dir: Path, T: float, h: float, linearised: bool = True,
            **options) -> dict[str, np.ndarray]:
    from cosim import simulate

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = simulate(_system(fmu_dir, T, h, linearised), keep_in_memory=True, record=REC,
                     algorithm_options=options or None).data  # fmt: skip
    return {k: np.asarray(v) for k, v in d.items()}


_REFERENCES: dict[float, object] = {}


def _reference(T: float, dt: float = 1e-3):
    """The monolithic run with the system's parameters (TorusContact's defaults k_n, c_n
    are ContactLaw's; the traction parameters are the system's TRACTION); one per T."""
    if T in _REFERENCES:
        return _REFERENCES[T]
    model = CompliantModel(curve=PeakedCurve(TRACTION["mu_peak"], TRACTION["slip_peak"],
                                             TRACTION["slide_ratio"]),
                           v_eps=TRACTION["v_eps"])  # fmt: skip
    a = [TORQUES[f"a[{i}]"] for i in WHEELS]
    b = [TORQUES[f"b[{i}]"] for i in WHEELS]

    def tq(t, X):
        return [a[i] + b[i] * t for i in range(3)]

    X0 = compliant_equilibrium(model, Plane(), 0.0, 0.0, math.pi / 2)  # WMR3Platform's start
    _REFERENCES[T] = simulate_compliant(model, Plane(), X0, tq, T,
                                        n_out=int(round(T / dt)) + 1, rtol=1e-9,
                                        atol=1e-11)  # fmt: skip
    return _REFERENCES[T]


def _differences(d: dict[str, np.ndarray], ref, t_from: float = 0.0) -> dict[str, float]:
    """Largest pose / yaw / load / xi differences and the loads' RMS difference at the
    co-simulation's communication points (the reference is sampled every 1 ms)."""
    k = np.searchsorted(ref.t, d["time"] - 1e-12)
    keep = (k < len(ref.t)) & (d["time"] >= t_from - 1e-12)
    k = k[keep]
    assert np.allclose(d["time"][keep], ref.t[k], atol=1e-12)
    pose = np.column_stack([d[f"WMR3Platform.{v}"][keep] for v in ("x_c", "y_c", "z_c")])
    N = np.column_stack([d[f"TorusContact{i}.N"][keep] for i in WHEELS]) - ref.N[k]
    return {"pose": float(np.max(np.linalg.norm(pose - ref.X[k, :3], axis=1))),
            "gamma": float(np.max(np.abs(d["WMR3Platform.gamma"][keep] - ref.X[k, 3]))),
            "N": float(np.max(np.abs(N))), "N_rms": float(np.sqrt(np.mean(N ** 2))),
            "xi": float(np.max(np.abs(d["StabilityMonitor.xi"][keep] - ref.xi[k])))}  # fmt: skip


def _flip(d: dict[str, np.ndarray]) -> float:
    """Largest step-to-step change of a lateral force (N): the period-2 limit cycle."""
    return max(float(np.max(np.abs(np.diff(d[f"WheelTraction{i}.F_lat"])))) for i in WHEELS)


def test_linearised_coupling_matches_the_monolithic_reference(fmu_dir):
    """0.2 s on the plane at the system's default step 0.01 s (20 steps: the start of
    the drive from rest on the springs).

    Measured: pose 1.4e-7 m, loads 0.28 N at most, xi 0.18 N. Tolerances: 1e-5 m (40x below
    the static contact deflection of 0.4 mm), 1 N on loads of 43 N (the issue's RMS
    figure as a maximum), 1 N on xi of about 150 N; the slow test asserts the issue's
    2 s figures."""
    T = 0.2
    d = _jacobi(fmu_dir, T, DEFAULT_STEP)
    diff = _differences(d, _reference(T))
    assert diff["pose"] < 1e-5 and diff["gamma"] < 1e-5, diff
    assert diff["N"] < 1.0 and diff["xi"] < 1.0, diff


@pytest.mark.slow
def test_plane_2s_within_5mm_and_1N_rms_of_the_monolithic_model(fmu_dir):
    """The issue's accuracy on the plane: 2 s at h = 0.01 s, pose within 5 mm and the
    normal loads within 1 N RMS of the monolithic model (rtol 1e-9).

    Measured: pose 6.6e-6 m, loads 0.015 N RMS (0.28 N at most), xi 0.18 N; over the
    scenario's 10 s (13.4 m of path): pose 0.49 mm at 5 s, 32.7 mm at 10 s (growing about
    2x per second after 4 s), loads 0.07 N RMS."""
    T = 2.0
    d = _jacobi(fmu_dir, T, DEFAULT_STEP)
    diff = _differences(d, _reference(T))
    assert diff["pose"] < 5e-3, diff
    assert diff["N_rms"] < 1.0, diff


@pytest.mark.slow
def test_held_forces_are_unstable_at_1e4_and_the_coupling_is_not(fmu_dir):
    """Why the coupling: without it (F_c held over the step) the lateral slip loop is at
    its stability limit at h = 1e-4 s, F_lat flips by more than 50 N per step (50 ms);
    with it the same forces are smooth at h = 0.01 s (F_lat changes by less than 5 N per
    step)."""
    assert _flip(_jacobi(fmu_dir, 0.05, 1e-4, linearised=False)) > 50.0
    assert _flip(_jacobi(fmu_dir, 0.5, DEFAULT_STEP)) < 5.0


def _first_crossing(t: np.ndarray, y: np.ndarray) -> float | None:
    """First time ``y`` reaches 0 from above, linearly interpolated between samples."""
    k = np.flatnonzero(y <= 0.0)
    if not k.size:
        return None
    k = int(k[0])
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (t[k] - t[k - 1]) * y[k - 1] / (y[k - 1] - y[k]))


#: xi at or below this counts as xi <= 0 (N; rounding of a zero measure is ~1e-13 N)
XI_ZERO = 1e-9


def _uneven_system(fmu_dir: Path, T: float):
    s = _system(fmu_dir, T, DEFAULT_STEP)
    s.set_system_parameter("terrain", "two-hills")
    s.set_parameter("WMR3Platform", "x_c0", 1.0 / 3.0)
    for k, v in (("a[1]", -4.0), ("a[2]", -4.0), ("a[3]", 0.0), ("b[3]", 0.0)):
        s.set_parameter("TorqueProfile", k, v)
    return s


@pytest.mark.slow
def test_two_hills_liftoff_and_tipover_instants_within_10ms(fmu_dir):
    """scenarios/wmr3_compliant_uneven.toml's inputs (two hills, tau = -4, -4, 0) to 2.8 s:
    the first lift-off (some N_i reaching 0) and the first xi <= 0 of the co-simulation
    within 10 ms (the issue's) of the monolithic model's (rtol 1e-9, sampled every 2 ms),
    both instants linearly interpolated between samples.

    Measured: lift-off 2.580 s vs 2.578 s, xi <= 0 at 2.580 s vs 2.578 s (with the
    tangent plane alone, no curvature: 1.97 s)."""
    from cosim import simulate
    from wmr_models.terrain import builtin_terrain

    T = 2.8
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = simulate(_uneven_system(fmu_dir, T), keep_in_memory=True, record=REC).data
    g = builtin_terrain("two-hills")
    model = CompliantModel()
    X0 = compliant_equilibrium(model, g, 1.0 / 3.0, 0.0, math.pi / 2)
    # the reference without its rear-wheel tilt stop (max_wheel_tilt 1 rad by default): a
    # rear wheel tilts to 1.38 rad before the lift-off here, the co-simulation has no stop
    ref = simulate_compliant(model, g, X0, (-4.0, -4.0, 0.0), T, n_out=1401, rtol=1e-9,
                             atol=1e-11, max_wheel_tilt=1.5)  # fmt: skip
    assert ref.t[-1] == pytest.approx(T), ref.t[-1]
    t = np.asarray(d["time"])
    N = np.column_stack([d[f"TorusContact{i}.N"] for i in WHEELS])
    xi = np.asarray(d["StabilityMonitor.xi"])
    # xi <= 0 as xi <= 1e-9 N: after the lift-off the robot pivots on a tip-over axis and
    # xi is 0 up to rounding (+-2e-13 N, either sign from one step to the next)
    co = (_first_crossing(t, N.min(axis=1)), _first_crossing(t, xi - XI_ZERO))
    mono = (_first_crossing(ref.t, ref.N.min(axis=1)), _first_crossing(ref.t, ref.xi - XI_ZERO))
    assert None not in co and None not in mono, (co, mono)
    assert abs(co[0] - mono[0]) <= 0.01 and abs(co[1] - mono[1]) <= 0.01, (co, mono)


@pytest.mark.slow
def test_passive_roll_down_never_gains_energy(fmu_dir):
    """scenarios/wmr3_compliant_incline.toml's incline (slope 0.1, facing uphill) with zero
    torques, 1 s at the system's step 0.01 s: the energy (WMR3Platform.energy + the contact
    springs' 1/2 k_n d^2) never rises by more than 1e-6 of the energy turned over (the
    gravitational energy released, m g (z_com(0) - z_com(t))). Everything that dissipates
    (joint and contact dampers, friction, the integrator's damping of the stiff modes) only
    takes energy out.

    Measured: largest rise 0 J of 5.21 J turned over; the energy lost in 1 s is 7.2568e-4 J,
    the monolithic model's dissipation 7.2573e-4 J: the coupling dissipates 5e-8 J less
    than the physics (1e-8 of the energy turned over), it adds none."""
    from cosim import simulate

    T = 1.0
    s = _system(fmu_dir, T, DEFAULT_STEP)
    s.set_system_parameter("terrain", "incline")
    s.set_system_parameter("terrain_slope", 0.1)
    for k in ("a[1]", "a[2]", "a[3]", "b[1]", "b[2]", "b[3]"):
        s.set_parameter("TorqueProfile", k, 0.0)
    rec = ["WMR3Platform.energy", "WMR3Platform.com.z"] + [f"TorusContact{i}.gap" for i in WHEELS]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = simulate(s, keep_in_memory=True, record=rec).data
    k_n = CompliantModel().law.k_n
    gaps = np.column_stack([d[f"TorusContact{i}.gap"] for i in WHEELS])
    E = np.asarray(d["WMR3Platform.energy"]) + 0.5 * k_n * np.sum(np.minimum(gaps, 0.0) ** 2,
                                                                  axis=1)
    rise = float(np.max(E - np.minimum.accumulate(E)))
    z = np.asarray(d["WMR3Platform.com.z"])
    turned = 13.0 * 9.81 * float(z[0] - z.min())
    assert turned > 1.0, turned  # it rolled down
    assert rise <= 1e-6 * turned, (rise, turned)


def test_ssp_in_libcosim_equals_our_jacobi_with_its_exchange(fmu_dir, tmp_path):
    """The written .ssp (0.2 s, 20 steps of 0.01 s) in libcosim with nothing but the
    file, and in our Jacobi with libcosim's exchange: pose to 1e-9 m, loads to 1e-6 N."""
    from cosim.ssp import write_ssp

    T, h = 0.2, DEFAULT_STEP
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ssp = write_ssp(_system(fmu_dir, T, h), tmp_path / "wmr3_compliant.ssp")
    signals = REC[:3] + [f"TorusContact{i}.N" for i in WHEELS]
    lc = run_tool("libcosim", ssp, T, h, signals)  # in a fresh interpreter
    if "No module named 'libcosimpy'" in lc["error"]:
        pytest.skip("libcosimpy not installed")
    assert lc["ok"], lc["error"]
    ours = _jacobi(fmu_dir, T, h, exchange="direct", init_passes=3)
    m = len(lc["time"])
    assert m >= round(T / h)
    np.testing.assert_allclose(ours["time"][:m], lc["time"], rtol=0, atol=1e-12)
    for s in signals:
        tol = 1e-6 if s.endswith(".N") else 1e-9
        np.testing.assert_allclose(ours[s][:m], lc[s], rtol=0, atol=tol, err_msg=s)
    assert max(lc["TorusContact1.N"]) > 10.0  # the wheels are loaded
