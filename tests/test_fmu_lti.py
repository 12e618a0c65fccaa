"""Controller swap: python-control LTI systems -> wmr_models.lti -> controller FMU.

Library: exact ZOH (closed form for an integrator and a first-order lag),
discrete stepping with whole multiples of dt, MIMO transfer functions realised
without slycot (compared with python-control's frequency response), face
mapping by name. FMU: a discrete TransferFunction built with the documented
function and with the CLI, stepped through fmpy against ``control.forced_response``;
a step that is not a multiple of dt is discarded with a message.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import control
import numpy as np
import pytest

from wmr_fmi_tools.host import Instance
from wmr_fmi_tools.lti import build_lti_controller
from wmr_models.errors import ParameterError
from wmr_models.lti import LtiModel, from_control, on_face

ROOT = Path(__file__).resolve().parents[1]

FACE_IN = ("x_ref", "y_ref", "psi_ref", "vx_ref", "vy_ref", "psi_dot_ref", "ax_ref", "ay_ref",
           "psi_ddot_ref", "x", "y", "psi", "vx", "vy", "psi_dot")
FACE_OUT = ("tau[1]", "tau[2]", "tau[3]")


def test_zoh_is_exact_for_lag_and_integrator():
    a, h = 2.0, 0.3
    m = LtiModel([[-a]], [[1.0]], [[1.0]], [[0.0]], ("u",), ("y",))
    x = m.step([0.5], [2.0], h)
    xe = 0.5 * math.exp(-a * h) + 2.0 * (1 - math.exp(-a * h)) / a
    assert x[0] == pytest.approx(xe, rel=1e-14)
    m0 = LtiModel([[0.0]], [[3.0]], [[1.0]], [[0.0]], ("u",), ("y",))
    assert m0.step([1.0], [2.0], h)[0] == pytest.approx(1.0 + 3.0 * 2.0 * h, rel=1e-15)


def test_discrete_steps_and_bad_step():
    m = LtiModel([[0.5]], [[1.0]], [[2.0]], [[1.0]], ("u",), ("y",), dt=0.1)
    assert m.step([1.0], [1.0], 0.3)[0] == pytest.approx(((0.5 + 1) * 0.5 + 1) * 0.5 + 1)
    with pytest.raises(ParameterError, match="whole multiple"):
        m.step([1.0], [1.0], 0.15)
    assert m.feedthrough() == {"y": ("u",)}


def test_mimo_tf_realisation_matches_frequency_response():
    tf = control.tf([[[1, 2], [3]], [[1], [2, 0]]], [[[1, 3], [1, 1]], [[1, 2, 5], [1, 4]]])
    m = from_control(tf)
    ss = control.ss(m.A, m.B, m.C, m.D)
    for w in (0.1, 1.0, 7.0):
        np.testing.assert_allclose(ss(1j * w), tf(1j * w), rtol=1e-12, atol=1e-14)


def test_face_mapping_by_name_and_errors():
    sys_ = control.ss([[-1.0]], [[1.0, -1.0]], [[1.0], [0.0], [0.0]], np.zeros((3, 2)),
                      inputs=["x_ref", "x"], outputs=list(FACE_OUT))
    m = on_face(from_control(sys_), FACE_IN, FACE_OUT)
    assert m.B.shape == (1, 15)
    assert m.B[0, FACE_IN.index("x_ref")] == 1.0 and m.B[0, FACE_IN.index("x")] == -1.0
    bad = control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], inputs=["q"], outputs=["z"])
    with pytest.raises(ParameterError, match="system inputs"):
        on_face(from_control(bad), FACE_IN, FACE_OUT)


@pytest.fixture(scope="module")
def discrete_fmu(tmp_path_factory) -> tuple[Path, control.TransferFunction]:
    # a discrete PI-like law on the x error only, one output per wheel
    dt = 0.01
    tf = control.tf([[[2.0, -1.5]], [[1.0]], [[0.5, 0.0]]], [[[1.0, -1.0]], [[1.0]],
                    [[1.0, -0.5]]], dt, inputs=["x_ref"], outputs=list(FACE_OUT))
    dest = tmp_path_factory.mktemp("lti")
    return build_lti_controller(tf, "TestDiscreteController", dest, tau_max=50.0), tf


def test_discrete_tf_fmu_matches_forced_response(discrete_fmu):
    path, tf = discrete_fmu
    n, dt = 60, 0.01
    u = np.sin(0.2 * np.arange(n))
    resp = control.forced_response(control.ss(from_control(tf).A, from_control(tf).B,
                                              from_control(tf).C, from_control(tf).D, dt),
                                   T=np.arange(n) * dt, U=u[None, :])
    want = np.clip(resp.outputs, -50.0, 50.0)
    inst = Instance(path, "d")
    try:
        got = []
        for k in range(n):
            inst.set(x_ref=u[k])
            got.append(inst.getv(list(FACE_OUT)))
            assert inst.step(dt) == 0
        np.testing.assert_allclose(np.array(got).T, want, rtol=1e-12, atol=1e-12)
        md_deps = {o.variable.name: [d.name for d in o.dependencies] for o in inst.md.outputs}
        assert md_deps["tau[1]"] == ["x_ref"] and md_deps["tau[2]"] == ["x_ref"]
        assert inst.step(0.015) == 2  # not a multiple of dt: discarded
        assert any("whole multiple" in m for _, _, m in inst.messages)
    finally:
        inst.close()


def test_cli_builds_controller(tmp_path):
    model = tmp_path / "my_ctrl.py"
    model.write_text(
        "import control\n"
        "sys = control.ss([[-1.0]], [[1.0, -1.0]], [[1.0], [2.0], [3.0]], 0,\n"
        "                 inputs=['x_ref', 'x'], outputs=['tau[1]', 'tau[2]', 'tau[3]'])\n")
    proc = subprocess.run([sys.executable, str(ROOT / "build_fmus.py"), "lti", "--model",
                           f"{model}:sys", "--name", "MyController", "--dest", str(tmp_path)],
                          capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr
    inst = Instance(tmp_path / "MyController.fmu", "cli")
    try:
        inst.set(x_ref=1.0)
        assert inst.step(0.5) == 0
        # x' = -x + (x_ref - x_meas): x(0.5) = 1 - exp(-0.5); tau[2] = 2 x
        assert inst.get1("tau[2]") == pytest.approx(2 * (1 - math.exp(-0.5)), rel=1e-13)
    finally:
        inst.close()
