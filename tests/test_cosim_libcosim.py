"""Our Jacobi vs libcosim (libcosimpy) on the same .ssp of fixture FMUs.

With ``exchange="direct"`` our master does what libcosim 0.11 does (read all
outputs once after the step, then write all inputs; feedthrough outputs lag a
step), so the trajectories agree to rounding (1e-12). The default consistent
exchange re-reads feedthrough outputs after their inputs were set and is one
step ahead through the Gain: it differs by O(h).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from cosim_fixtures.helpers import decay_system
from system_param_tools import run

from cosim import simulate
from cosim.ssp import write_ssp

libcosimpy = pytest.importorskip("libcosimpy")


def run_libcosim(ssp, T, h, instance, var):
    """libcosim on ``ssp`` in this process (system_param_tools' runner): times (s), values."""
    got = run("libcosim", str(ssp), T, h, [f"{instance}.{var}"])
    assert got["ok"], got["error"]
    return np.array(got["time"]), np.array(got[f"{instance}.{var}"])


def test_jacobi_direct_matches_libcosim(tmp_path):
    s = decay_system()
    s.experiment.step_size = 0.01
    s.experiment.stop_time = 1.0
    ssp = write_ssp(s, tmp_path / "decay.ssp")
    t_lc, y_lc = run_libcosim(ssp, 1.0, 0.01, "I", "y")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        d = simulate(s, algorithm_options={"exchange": "direct"}, keep_in_memory=True).data
    m = len(t_lc)  # libcosim's observer returns 100 or 101 samples
    assert m >= 100 and len(d["time"]) == 101
    np.testing.assert_allclose(d["time"][:m], t_lc, atol=1e-12)
    np.testing.assert_allclose(d["I.y"][:m], y_lc, rtol=1e-12, atol=1e-15)
    d2 = simulate(s, keep_in_memory=True).data
    # consistent exchange: explicit Euler without the extra lag; differs by O(h)
    assert 1e-3 < np.max(np.abs(d2["I.y"][:m] - y_lc)) < 0.05


@pytest.mark.fmu  # conftest builds stale or missing FMUs first
def test_omni_direct_with_two_init_passes_equals_libcosim(tmp_path):
    """The explanation of the F_t difference (bench/): libcosim iterates at
    initialization. With init_passes=2 our direct Jacobi equals libcosim on
    omni3_flat to rounding even at h = 1 ms, where both chatter; with one pass
    the run lags one step and F_t differs by about twice the chatter amplitude."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    from wmr_apps.systems import omni3_flat as m

    s = m.omni3_flat_system(root / "build" / "fmus")
    T, h = 0.1, 1e-3
    s.experiment.step_size, s.experiment.stop_time = h, T
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ssp = write_ssp(s, tmp_path / "omni.ssp")
        t_lc, f_lc = run_libcosim(ssp, T, h, "WheelTraction1", "F_t")
        m_ = len(t_lc)
        d2 = simulate(s, algorithm_options={"exchange": "direct", "init_passes": 2},
                      keep_in_memory=True, record=["WheelTraction1.F_t"]).data
        d1 = simulate(s, algorithm_options={"exchange": "direct"}, keep_in_memory=True,
                      record=["WheelTraction1.F_t"]).data
    np.testing.assert_allclose(d2["WheelTraction1.F_t"][:m_], f_lc, rtol=0, atol=1e-8)
    assert np.max(np.abs(d1["WheelTraction1.F_t"][:m_] - f_lc)) > 50.0
    # one step behind: shifted by one step the runs agree to 1.31 N (measured; median
    # 0.014 N) while F_t chatters by +-130 N: the shift is not exact because the
    # one-pass run starts from other t0 values and the chatter amplifies the difference
    np.testing.assert_allclose(d1["WheelTraction1.F_t"][1:m_], f_lc[:m_ - 1], rtol=0,
                               atol=2.0)
