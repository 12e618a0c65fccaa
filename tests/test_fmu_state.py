"""Full internal state in get/set/serialize FMU state; independent instances.

Rollback: save the state, step, record every output; restore, step again with
the same inputs: the outputs must be bit-for-bit equal (the state is JSON with
exact float repr). The same through serialize/deserialize and into a second,
fresh instance. Without the restore the second step differs for the stateful
FMUs, so the test can fail.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from wmr_fmi_tools.host import FMU_NAMES, Instance, ensure_built
from wmr_fmi_tools.references import CONTROLLER_INPUTS, SCENARIOS
from wmr_models import controllers as ctl
from wmr_models.omni import OmniRobot
from wmr_models.traction import TractionModel, make_curve

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.fmu
STATEFUL = {"OmniPlatform", "Trajectory", "PIDController", "LQRController", "LtiPdController"}
H = 0.02


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_built()


def _inputs(name: str, t: float) -> dict:
    if name in SCENARIOS:
        return dict(SCENARIOS[name].inputs(t))
    return {}


def _all_outputs(inst: Instance) -> np.ndarray:
    out = []
    for o in inst.outputs:
        out.append(float(inst.get1(o)))
    return np.array(out)


@pytest.mark.parametrize("name", FMU_NAMES)
def test_rollback_is_bit_exact(fmu_dir, name):
    params = SCENARIOS[name].params if name in SCENARIOS else {}
    a = Instance(fmu_dir / f"{name}.fmu", "a", params)
    b = Instance(fmu_dir / f"{name}.fmu", "b", params)
    try:
        for k in range(3):
            a.set(**_inputs(name, k * H))
            assert a.step(H) == 0
        a.set(**_inputs(name, 3 * H))
        state = a.fmu.getFMUstate()
        t_saved = a.t
        blob = a.fmu.serializeFMUstate(state)
        assert a.step(H) == 0
        y1 = _all_outputs(a)
        a.set(**_inputs(name, 3 * H))
        assert a.step(H) == 0  # a second step without restore
        y_no_restore = _all_outputs(a)
        a.fmu.setFMUstate(state)
        a.t = t_saved
        a.set(**_inputs(name, 3 * H))
        assert a.step(H) == 0
        y2 = _all_outputs(a)
        assert np.array_equal(y1, y2), np.max(np.abs(y1 - y2))
        if name in STATEFUL:
            assert not np.array_equal(y1, y_no_restore)
        # serialized state into a fresh instance
        s2 = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(s2)
        b.t = t_saved
        b.set(**_inputs(name, 3 * H))
        assert b.step(H) == 0
        assert np.array_equal(y1, _all_outputs(b))
        a.fmu.freeFMUstate(state)
        b.fmu.freeFMUstate(s2)
    finally:
        a.close()
        b.close()


def test_three_traction_instances_are_independent(fmu_dir):
    cfg = [(0, {"mu_peak": 0.9}), (1, {}), (2, {"mu_peak": 0.5})]
    insts = [Instance(fmu_dir / "WheelTraction.fmu", f"w{i}", {"model": m, **p})
             for i, (m, p) in enumerate(cfg)]
    models = [TractionModel(make_curve(m, **({"mu_peak": 0.9} if m == 0 else p)), r=0.1)
              for m, p in cfg]
    try:
        rng = np.random.default_rng(3)
        for _ in range(50):
            u = rng.uniform([-20, -2, 0], [20, 2, 300], size=(3, 3))
            for inst, ui in zip(insts, u, strict=True):  # interleaved sets ...
                inst.set(omega=ui[0], v_roll=ui[1], N=ui[2])
            for inst, tm, ui in zip(insts, models, u, strict=True):  # ... then gets
                assert inst.get1("F_t") == pytest.approx(tm.evaluate(*ui)[0], rel=1e-14,
                                                         abs=1e-12)
            for inst in insts:
                assert inst.step(H) == 0
    finally:
        for inst in insts:
            inst.close()


def test_controller_instances_keep_their_own_integral(fmu_dir):
    robot, gains = OmniRobot(), ctl.Gains(Ki=5.0)
    a = Instance(fmu_dir / "PIDController.fmu", "pa", {"Ki": 5.0})
    b = Instance(fmu_dir / "PIDController.fmu", "pb", {"Ki": 5.0})
    z = {"pa": np.zeros(3), "pb": np.zeros(3)}
    try:
        for k in range(20):
            for inst, shift in ((a, 0.0), (b, 1.0)):
                u = CONTROLLER_INPUTS(k * H + shift)
                inst.set(**u)
                v = np.array(list(u.values()))
                want = ctl.pid_torques(robot, gains, v[0:3], v[3:6], v[9:12], v[12:15],
                                       z[inst.name])
                got = inst.getv(["tau[1]", "tau[2]", "tau[3]"])
                np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-12)
                z[inst.name] = z[inst.name] + H * ctl.integral_rate(v[0:3], v[9:12])
                assert inst.step(H) == 0
        assert not np.allclose(z["pa"], z["pb"])
    finally:
        a.close()
        b.close()
