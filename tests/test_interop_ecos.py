"""Ecos (ecospy 0.7.2) runs ``build/systems/omni3_flat.ssp`` exactly as the README says.

The README blocks (section "The systems in other tools") are run as written
(:mod:`interop_helpers`); the fast test shortens the Python block to 0.05 s
and writes into a temporary folder, the slow ones run the blocks unchanged
(2 s, ``results/ecos/``).

Reference: our master on the same file with Ecos' exchange, which is
libcosim's (``exchange="direct"``); read from Ecos' sources
(``src/ecos/simulation.cpp``, ``src/ecos/algorithm/fixed_step_algorithm.cpp``):
every instance steps with the inputs of the last transfer, its outputs are read
after the step, then every connection is transferred. Ecos' initialization
(n passes of read/transfer/write in initialization mode, one after it) gives
the run of our ``init_passes=2``: identical over 0.05 s, 2.7e-14 m over 2 s
(Ecos accumulates its time, t += h, a few ulps off our t0 + n h).

What Ecos *reports* differs for feedthrough outputs: after the transfer it
writes the new inputs and reads the outputs again, so ``F_t`` at t_k is the
traction force for the inputs of t_k, which our master reads at the exchange
after the next step: Ecos' F_t[k] is compared with our F_t[k + 1]
(WheelTraction with the default ``sigma = 0`` is a function of its inputs).

Tolerances: the issue's (#13) 1e-9 m and 1e-6 N over 2 s, orders above the
rounding noise (measured over 2 s: 2.7e-14 m, 2.6e-11 N) and far below any modelling
effect (a one-step lag in the pose or in F_t is about 1e-6 m / several N
here, and the FMU defaults instead of the scenario move the pose by more
than 1e-6 m within 0.05 s: asserted, so that the comparison can fail). The
CLI's CSV prints six decimals, so its values are compared to 6e-7 (the
rounding is at most 5e-7).
"""

from __future__ import annotations

import csv
import importlib.util
from pathlib import Path

import numpy as np
import pytest
from interop_helpers import FORCES, POSE, ROOT, STEP, master_run, readme_block, run_block

from wmr_fmi_tools.env import ecos_binary, tbb_library

pytestmark = [
    pytest.mark.fmu,
    pytest.mark.systems,
    pytest.mark.skipif(importlib.util.find_spec("ecospy") is None or tbb_library() is None,
                       reason="ecospy/tbb not installed (pip install -e .[dev])"),
]


def read_ecos_csv(path: Path) -> dict[str, np.ndarray]:
    """An Ecos CSV (CLI: ``Inst::var[REAL]`` headers, or the README's Python block)
    as {"time" or "Inst.var": values}."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f, skipinitialspace=True))
    names = [h.split("[")[0].replace("::", ".") if "::" in h else h for h in rows[0]]
    data = np.array([[float(v) for v in r] for r in rows[1:] if r], dtype=float)
    return {n: data[:, j] for j, n in enumerate(names)}


def compare(ecos: dict[str, np.ndarray], stop: float, tol_m: float, tol_n: float) -> dict:
    """Assert Ecos' samples against our master (module docstring); the largest differences."""
    n = round(stop / STEP)
    assert len(ecos["time"]) == n + 1, "Ecos did not run every 0.25 ms step"
    ref = master_run(stop + 2 * STEP)
    np.testing.assert_allclose(ecos["time"], ref["time"][:n + 1], rtol=0, atol=1e-9)
    worst = {}
    for name in POSE:
        np.testing.assert_allclose(ecos[name], ref[name][:n + 1], rtol=0, atol=tol_m,
                                   err_msg=name)
        worst[name] = float(np.max(np.abs(ecos[name] - ref[name][:n + 1])))
    for name in FORCES:  # Ecos reports a feedthrough output after writing the new inputs
        np.testing.assert_allclose(ecos[name][:n], ref[name][1:n + 1], rtol=0, atol=tol_n,
                                   err_msg=name)
        worst[name] = float(np.max(np.abs(ecos[name][:n] - ref[name][1:n + 1])))
    return worst


def _python_block(tmp_path: Path, steps: int, parameter_set: bool = True) -> dict:
    replace = {"results/ecos": str(tmp_path), "range(8001)": f"range({steps + 1})"}
    if not parameter_set:
        replace['sim.init(parameter_set="default")'] = "sim.init()"
    run_block(readme_block("EcosSimulation"), replace)
    return read_ecos_csv(tmp_path / "omni3_flat_python.csv")


def test_ecos_python_block_matches_our_master(tmp_path):
    """The README's Python block over 0.05 s (200 steps): pose 1e-9 m, F_t 1e-6 N."""
    compare(_python_block(tmp_path, 200), 0.05, 1e-9, 1e-6)


def test_ecos_without_the_parameter_set_runs_another_scenario(tmp_path):
    """Without ``parameter_set="default"`` Ecos runs the FMU defaults (a line at 0.5 m/s,
    tau_max 1e6): the comparison above then fails, so it tests that the values travel."""
    with pytest.raises(AssertionError):
        compare(_python_block(tmp_path, 200, parameter_set=False), 0.05, 1e-6, 1e-3)


@pytest.mark.slow
def test_ecos_python_block_2s():
    """The README's Python block unchanged (2 s, 8000 steps), same tolerances."""
    out = ROOT / "results" / "ecos" / "omni3_flat_python.csv"
    out.unlink(missing_ok=True)
    run_block(readme_block("EcosSimulation"))
    compare(read_ecos_csv(out), 2.0, 1e-9, 1e-6)


@pytest.mark.slow
def test_ecos_cli_block_2s():
    """The README's command-line block unchanged (2 s): the CSV (six decimals) to 6e-7,
    and the scenario's parameter values in it."""
    assert ecos_binary() is not None
    out = ROOT / "results" / "ecos" / "omni3_flat.csv"
    out.unlink(missing_ok=True)
    run_block(readme_block('"$ECOS" simulate'))
    ecos = read_ecos_csv(out)
    assert np.all(ecos["Trajectory.speed"] == 0.75) and np.all(ecos["Controller.tau_max"] == 10)
    compare(ecos, 2.0, 6e-7, 6e-7)
