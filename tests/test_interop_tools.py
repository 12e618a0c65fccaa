"""The README's blocks for libcosim (and the other tools, section "The systems in other
tools") run as written and give our master's result.

libcosim: the block prints the pose after ``simulate_until``; run over 0.05 s
(the only change: ``2.0 * 1e9`` -> ``0.05 * 1e9``) it must equal our master's
pose at 0.05 s with libcosim's exchange (``exchange="direct"``,
``init_passes=2``) to the issue's 1e-9 m (the measured difference is at the
rounding level, 1e-15 m; the series over 2 s is tests/test_interop_ssp.py).
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from interop_helpers import POSE, SSP, master_run, readme_block, run_block

pytestmark = [
    pytest.mark.fmu,
    pytest.mark.systems,
]


def test_libcosim_block_gives_our_pose():
    pytest.importorskip("libcosimpy")
    out = run_block(readme_block("libcosimpy"), {"2.0 * 1e9": "0.05 * 1e9"}).stdout
    m = re.search(r"libcosim: x = (\S+) m, y = (\S+) m, psi = (\S+) rad", out)
    assert m, out
    ref = master_run(0.05)
    assert abs(ref["time"][-1] - 0.05) < 1e-12
    got = np.array([float(v) for v in m.groups()])
    np.testing.assert_allclose(got, [ref[name][-1] for name in POSE], rtol=0, atol=1e-9)


IO_SSP = SSP.with_name("omni3_flat_io.ssp")


def test_io_ssp_runs_as_the_closed_one():
    """``omni3_flat_io.ssp`` (free inputs as system inputs holding their start values,
    outputs shown as system outputs) gives our master the run of ``omni3_flat.ssp``
    bit for bit (0.05 s): opening the system changes nothing inside it."""
    from cosim.ssp import read_ssp

    system = read_ssp(IO_SSP)
    resolved = system.validate(warn=False)
    assert resolved.unconnected_inputs == {}
    assert {"F_dist.x", "F_dist.y", "M_dist.z"} <= set(resolved.system_inputs)
    assert resolved.system_outputs["xi"] == "StabilityMonitor.xi"
    a, b = master_run(0.05), master_run(0.05, IO_SSP)
    for name in (*POSE, "WheelTraction1.F_t"):
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)


def test_container_tool_reads_the_io_ssp_inputs(tmp_path):
    """The README's fmu-manipulation-toolbox block: ``fmucontainer`` reads the system
    connectors of ``omni3_flat_io.ssp`` as the container's inputs and outputs and
    reports no unconnected input; on ``omni3_flat.ssp`` (no system connectors) the same
    command reports each of the 12 free inputs as an error."""
    pytest.importorskip("fmu_manipulation_toolbox")
    block = readme_block("fmucontainer")
    out = run_block(block, {"results/container": str(tmp_path / "io")})
    log = out.stdout + out.stderr
    assert "is not connected" in log  # unused outputs are warned about
    assert not re.findall(r"ERROR.*Input .* is not connected", log), log
    assert "omni3_flat_io.fmu' is available" in log
    closed = run_block(block.replace("omni3_flat_io", "omni3_flat"),
                       {"results/container": str(tmp_path / "closed")})
    errors = re.findall(r"ERROR.*Input .* is not connected", closed.stdout + closed.stderr)
    assert len(errors) == 12 and any("F_dist.x" in e for e in errors)


def test_fmpy_block_runs_the_scenario(tmp_path):
    """The README's FMPy block over 0.05 s (``stop_time=0.05``, output in tmp): the
    parameter set and step we pass travel. FMPy's loop starts with every input at 0 (no
    initial exchange) and so is not our scheme: a measured band, not rounding. Pose
    within 2e-5 m of our master (measured 6.0e-6 m), while the same call without the
    parameter set is more than 1e-3 m off (measured 3.6e-3 m)."""
    block = readme_block("simulate_ssp")
    out = tmp_path / "fmpy.npy"
    short = {"stop_time=2.0": "stop_time=0.05", "mkdir -p results && ": ""}
    res = run_block(block, {**short, "results/fmpy_omni3_flat.npy": str(out)})
    assert "FMPy: 200 rows" in res.stdout  # the last row is the state at 0.05 s
    r = np.load(out)
    np.testing.assert_allclose(np.diff(r["time"]), 2.5e-4, rtol=1e-9)
    ref = master_run(0.05)
    for name in POSE:
        np.testing.assert_allclose(r[name], ref[name][:200], rtol=0, atol=2e-5, err_msg=name)
    bare = tmp_path / "bare.npy"
    run_block(block, {**short, "results/fmpy_omni3_flat.npy": str(bare),
                      ", parameter_set=fmpy_parameter_set(ssp)": ""})
    assert np.max(np.abs(np.load(bare)["OmniPlatform.x"] - ref["OmniPlatform.x"][:200])) > 1e-3
