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
    pytest.mark.skipif(not SSP.exists(), reason="build/systems/omni3_flat.ssp missing: "
                       "run `make fmus`"),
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
