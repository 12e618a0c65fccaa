"""The compliant robot starts on its springs (wmr_models.wmr3_compliant.compliant_equilibrium).

References, independent of the code under test:

* the no-slip model (:mod:`wmr_models.wmr3`, bilateral contact constraints, its own
  equations) at rest with zero torques at t = 0: its normal loads (the static split)
  and force-angle measure xi; on the plane also the closed form m g / 3 per wheel
  (the CoM above the centroid of the three contacts);
* the start touching the ground (gap 0, the former start): it drops by the static
  deflection m g / (3 k_n) = 0.43 mm plus an overshoot (measured 0.63 mm) and the
  loads ring between 0 and 65 N, so the no-drop bound can fail.

Tolerances: 1 N on loads of 42.5 N and on xi of about 100 N (the issue's; measured
0.15 N and 0.5 N: the compliant contacts sit 0.43 mm lower than the no-slip ones);
no drop: z_c within 1e-6 m over 0.1 s (measured 4e-8 m with the plane case's
torques, whose load transfer moves z_c; the touching start drops 6e-4 m).
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from wmr_models.surfaces import Plane
from wmr_models.terrain import load_terrain
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia, consistent_state, simulate_dynamics
from wmr_models.wmr3_compliant import (
    CompliantModel,
    compliant_equilibrium,
    simulate_compliant,
    wheel_loads,
)
from wmr_models.wmr3_platform import evaluate_platform, initial_platform_state

MODEL = CompliantModel()
GEOM, INERTIA = WMR3Geometry(), WMR3Inertia()
WEIGHT = (INERTIA.platform_mass + 3 * GEOM.wheel.mass) * INERTIA.gravity
# the wmr3-stability-* cases' terrains and start poses
STARTS = {"plane": (0.0, 0.0, math.pi / 2), "incline": (0.0, 0.0, math.pi / 2),
          "bump": (1 / 3, 0.0, math.pi / 2), "two-hills": (1 / 3, 0.0, math.pi / 2)}


def _xi(X, ground) -> float:
    from wmr_models.stability import force_angle_measure_series

    wl = wheel_loads(MODEL, ground, X)
    ev = evaluate_platform(GEOM, INERTIA, X, (0.0, 0.0, 0.0), wl.F, wl.p)
    return float(force_angle_measure_series(wl.p[None], ev.com[None], ev.f_r[None],
                                            ev.n_r[None]).xi[0])  # fmt: skip


@pytest.mark.parametrize("terrain", list(STARTS))
def test_equilibrium_loads_and_xi_are_the_static_ones(terrain):
    ground = load_terrain(terrain, {})
    X = compliant_equilibrium(MODEL, ground, *STARTS[terrain])
    assert np.all(X[12:] == 0.0)
    N = wheel_loads(MODEL, ground, X).N
    ref = simulate_dynamics(GEOM, ground, INERTIA, consistent_state(GEOM, ground, *STARTS[terrain]),
                            (0.0, 0.0, 0.0), 0.01, n_out=2)  # fmt: skip
    assert np.max(np.abs(N - ref.normal_load[0])) < 1.0, (N, ref.normal_load[0])
    assert abs(_xi(X, ground) - ref.xi[0]) < 1.0
    if terrain == "plane":
        np.testing.assert_allclose(N, WEIGHT / 3, atol=1e-6)
        # the springs carry it: the deflection is the static one, m g / (3 k_n)
        assert X[2] == pytest.approx(GEOM.wheel.r1 + GEOM.wheel.r2 - WEIGHT / (3 * 1e5),
                                     abs=1e-9)  # fmt: skip


def test_no_drop_from_the_equilibrium_and_a_drop_from_touching():
    ground = Plane()

    def tq(t, X):
        return (-0.5, -0.75, -0.004 * t)

    X0 = compliant_equilibrium(MODEL, ground, 0.0, 0.0, math.pi / 2)
    run = simulate_compliant(MODEL, ground, X0, tq, 0.1, n_out=101, method="BDF", rtol=1e-6)
    assert np.max(np.abs(run.X[:, 2] - X0[2])) < 1e-6
    assert np.max(np.abs(run.N[0] - WEIGHT / 3)) < 1.0
    touching = initial_platform_state(GEOM, ground, 0.0, 0.0, math.pi / 2)
    old = simulate_compliant(MODEL, ground, touching, tq, 0.1, n_out=101, method="BDF",
                             rtol=1e-6)  # fmt: skip
    assert np.max(np.abs(old.X[:, 2] - touching[2])) > 4e-4 and old.N[0].max() < 1e-6


# ----------------------------------------------------------------------------- FMU form


@pytest.fixture(scope="module")
def fmu_dir():
    from wmr_fmi_tools.host import ensure_built

    return ensure_built()


@pytest.mark.fmu
def test_wmr3_platform_fmu_starts_on_the_springs(fmu_dir):
    """WMR3Platform (fmpy) at t = 0: the library's equilibrium to 1e-12 (its default),
    the touching pose with start_on_springs = 0."""
    from wmr_fmi_tools.host import Instance

    names = ["z_c", "beta", "alpha", "delta[1]", "delta[2]"]
    X = compliant_equilibrium(MODEL, load_terrain("bump", {}), *STARTS["bump"])
    for flag, ref in ((1, X), (0, consistent_state(GEOM, load_terrain("bump", {}),
                                                   *STARTS["bump"]))):  # fmt: skip
        params = {"terrain": "bump", "x_c0": 1 / 3, "y_c0": 0.0, "gamma0": math.pi / 2,
                  "start_on_springs": flag}  # fmt: skip
        inst = Instance(fmu_dir / "WMR3Platform.fmu", "start", params)
        try:
            got = np.array(inst.getv(names))
        finally:
            inst.close()
        np.testing.assert_allclose(got, ref[[2, 4, 5, 9, 10]], rtol=0, atol=1e-12)


@pytest.mark.fmu
@pytest.mark.parametrize("stop", [0.02, pytest.param(0.1, marks=pytest.mark.slow)])
def test_cosimulation_starts_on_the_springs(fmu_dir, stop):
    """The wmr3_compliant system (our master, Jacobi, h = 5e-5 s, the plane case's
    torques): loads at t = 0 within 1 N of m g / 3, z_c within 1e-6 m over 20 ms
    (fast, 8 s) and 0.1 s (slow)."""
    from cosim import simulate
    from wmr_apps.systems.wmr3_compliant import wmr3_compliant_system

    s = wmr3_compliant_system(fmu_dir)
    s.experiment.stop_time, s.experiment.step_size = stop, 5e-5
    rec = ["WMR3Platform.z_c"] + [f"TorusContact{i}.N" for i in (1, 2, 3)]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = simulate(s, keep_in_memory=True, record=rec).data
    z = np.asarray(d["WMR3Platform.z_c"])
    N0 = np.array([d[f"TorusContact{i}.N"][0] for i in (1, 2, 3)])
    assert np.max(np.abs(N0 - WEIGHT / 3)) < 1.0, N0
    assert np.max(np.abs(z - z[0])) < 1e-6
