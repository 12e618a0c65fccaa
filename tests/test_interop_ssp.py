"""The built ``omni3_flat.ssp`` runs as specified in libcosim with nothing but the file.

libcosim (libcosimpy 0.0.6; its SSP loader, ``src/cosim/ssp/ssp_loader.cpp``)
applies the FIRST parameter set of each component as its default set (the
``""`` set that ``CosimExecution.from_ssp_file`` uses) and takes the step from
``DefaultExperiment/ssd:Annotations/osp:Algorithm/osp:FixedStepAlgorithm
baseStepSize``. Our writer puts each component's values in exactly one inline
set, so the scenario (reference circle, tau_max 10 N m, the adhesion curve) and
h = 0.25 ms travel. The reference is our master reading the same file, with
libcosim's exchange (``exchange="direct"``: all outputs read once after the
step, then all inputs written) and libcosim's initialization (two passes,
``init_passes=2``, tests/test_cosim_libcosim.py). Same FMUs, same arithmetic
order per FMU, so the runs agree to rounding: the tolerances 1e-9 m and 1e-6 N
are the issue's (#13), several orders above the double-precision noise seen
(about 1e-12) and far below any modelling effect (a one-step lag differs by
about 1e-4 m in the pose and by tens of N in F_t at the start).
"""

from __future__ import annotations

import tempfile
import warnings
import zipfile
from pathlib import Path

import numpy as np
import pytest

from cosim import simulate
from cosim.ssp import read_ssp

libcosimpy = pytest.importorskip("libcosimpy")

ROOT = Path(__file__).resolve().parents[1]
SSP = ROOT / "build" / "systems" / "omni3_flat.ssp"
SIGNALS = [("OmniPlatform", "x"), ("OmniPlatform", "y"), ("OmniPlatform", "psi"),
           ("WheelTraction1", "F_t"), ("WheelTraction2", "F_t"), ("WheelTraction3", "F_t")]
#: the scenario's values, which differ from the FMUs' defaults (so they must travel)
SCENARIO = [("Trajectory", "speed", 0.75), ("Trajectory", "radius", 2.0),
            ("Controller", "tau_max", 10.0), ("WheelTraction1", "mu_peak", 0.8)]

needs_ssp = pytest.mark.systems  # built before the tests (tests/built_systems.py)


def run_libcosim_file(ssp: Path, stop: float):
    """libcosim on ``ssp`` with no option at all: (time, {signal: samples}, {param: value})."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    d = tempfile.mkdtemp()
    with zipfile.ZipFile(ssp) as zf:
        zf.extractall(d)
    ex = CosimExecution.from_ssp_file(d)
    series = CosimObserver.create_time_series()
    last = CosimObserver.create_last_value()
    ex.add_observer(series)
    ex.add_observer(last)

    def ref(inst, var):
        i = ex.slave_index_from_instance_name(inst)
        return i, next(v.reference for v in ex.slave_variables(i) if v.name.decode() == var)

    for inst, var in SIGNALS:
        series.start_time_series(*ref(inst, var), CosimVariableType.REAL)
    ex.simulate_until(int(round(stop * 1e9)))
    out, t = {}, None
    for inst, var in SIGNALS:
        t, _, vals = series.time_series_real_samples(*ref(inst, var), 0, 100_000)
        out[f"{inst}.{var}"] = np.array(vals)
    params = {}
    for inst, var, _ in SCENARIO:
        i, r = ref(inst, var)
        params[f"{inst}.{var}"] = last.last_real_values(i, [r])[0]
    return np.array(t) * 1e-9, out, params


def _compare(stop: float):
    t_lc, lc, params = run_libcosim_file(SSP, stop)
    for inst, var, value in SCENARIO:
        assert params[f"{inst}.{var}"] == value, f"libcosim did not apply {inst}.{var}"
    h = np.diff(t_lc)
    np.testing.assert_allclose(h, 2.5e-4, rtol=1e-9)  # the step travelled
    system = read_ssp(SSP)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = simulate(system, stop_time=stop,
                     algorithm_options={"exchange": "direct", "init_passes": 2},
                     keep_in_memory=True, record=[f"{i}.{v}" for i, v in SIGNALS]).data
    m = len(t_lc)
    assert m >= round(stop / 2.5e-4)
    np.testing.assert_allclose(d["time"][:m], t_lc, rtol=0, atol=1e-12)
    for name, vals in lc.items():
        tol = 1e-6 if name.endswith("F_t") else 1e-9
        np.testing.assert_allclose(d[name][:m], vals, rtol=0, atol=tol, err_msg=name)


@needs_ssp
def test_omni3_flat_ssp_runs_as_written_in_libcosim():
    """0.05 s (200 steps) of the file in libcosim vs our master, to 1e-9 m / 1e-6 N."""
    _compare(0.05)


@needs_ssp
@pytest.mark.slow
def test_omni3_flat_ssp_runs_as_written_in_libcosim_2s():
    """The issue's 2 s (8000 steps), same tolerances."""
    _compare(2.0)
