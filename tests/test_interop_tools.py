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
