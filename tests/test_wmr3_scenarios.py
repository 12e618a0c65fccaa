"""The four uneven-terrain scenarios run with ``wmr-cosim`` against the monolithic
``wmr3-stability-*`` cases of the same inputs (slow: whole-scenario runs).

Both runs integrate the same ODE (TorqueProfile's tau_rate makes the platform's
torque within a step exactly a + b t, as in the monolithic run) with DOP853: the
monolithic case at rtol 1e-9 / atol 1e-11; the co-simulation carries one RK45 run
across the communication points at the scenarios' rtol 1e-6 / atol 1e-8.
Tolerances (the issue's) and why they hold:
- platform position within 1e-4 m: the co-simulation's integration error is
  ~1e-7..1e-6 m (measured 3.6e-7 m at most), over 2 orders below;
- xi within 0.5 N: xi is evaluated at each communication point from the state
  and the torque of that instant in both runs (consistent exchange); measured
  differences are <= 4e-3 N (two hills, near the tip-over);
- the same critical-axis sequence (run-length encoded over the recorded times),
  the same first tip-over (xi <= 0) and first validity-loss sample, within one
  macro step (the two runs sample at the same times; a state difference of 1e-6
  could move a threshold crossing by one sample only if it is that close).
The fast tier checks the two hills in-process (tests/test_wmr3_scenario_tolerance.py).
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from wmr3_fmu_helpers import ROOT, ensure_wmr3_built

pytestmark = [pytest.mark.slow, pytest.mark.fmu]

CASES = {"plane": "wmr3-stability-plane", "incline": "wmr3-stability-incline",
         "obstacle": "wmr3-stability-obstacle", "uneven": "wmr3-stability-uneven"}


def _read(path: Path) -> dict[str, np.ndarray]:
    with open(path, encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    data = np.array(rows[1:], dtype=float)
    return {h: data[:, k] for k, h in enumerate(rows[0])}


def _runs(seq: np.ndarray) -> list[int]:
    out = [int(seq[0])]
    for v in seq[1:]:
        if int(v) != out[-1]:
            out.append(int(v))
    return out


def _first(t: np.ndarray, mask: np.ndarray) -> float | None:
    k = np.flatnonzero(mask)
    return float(t[k[0]]) if k.size else None


@pytest.fixture(scope="module")
def built() -> Path:
    return ensure_wmr3_built()


@pytest.mark.parametrize("key", sorted(CASES))
def test_scenario_matches_monolithic_case(built, key, tmp_path):
    cs_out, mono_out = tmp_path / "cosim", tmp_path / "mono"
    subprocess.run([sys.executable, "-m", "wmr_apps.cosim_cli", "run",
                    str(ROOT / "scenarios" / f"wmr3_{key}.toml"), "--out", str(cs_out)],
                   check=True, cwd=ROOT,
                   capture_output=True, text=True)
    subprocess.run([sys.executable, "-m", "wmr_apps.cases.cli", "run", CASES[key], "--out",
                    str(mono_out)], check=True, cwd=ROOT, capture_output=True, text=True)
    cs = _read(cs_out / "results.csv")
    mono = _read(mono_out / "timeseries.csv")
    summary = json.loads((cs_out / "summary.json").read_text())
    assert summary["status"] == "ok", summary
    n = len(mono["t"])
    assert len(cs["time"]) == n, (len(cs["time"]), n)  # same recorded times
    np.testing.assert_allclose(cs["time"], mono["t"], atol=1e-9)
    h = float(cs["time"][1] - cs["time"][0])
    for c in ("x_c", "y_c", "z_c"):
        err = np.max(np.abs(cs[f"WMR3NoSlip.{c}"] - mono[c]))
        assert err <= 1e-4, (c, err)
    dxi = np.max(np.abs(cs["StabilityMonitor.xi"] - mono["xi"]))
    assert dxi <= 0.5, dxi
    assert _runs(cs["StabilityMonitor.critical_axis"]) == _runs(mono["critical_axis"])
    t = mono["t"]
    for got, want in ((_first(t, cs["StabilityMonitor.tipover"] > 0.5), _first(t, mono["xi"] <= 0)),
                      (_first(t, cs["WMR3NoSlip.valid"] < 0.5), _first(t, mono["valid"] < 0.5))):
        assert (got is None) == (want is None), (got, want)
        if got is not None:
            assert abs(got - want) <= h + 1e-9, (got, want)
    # the physics the scenario is about (lecture 3): tip-over only on the uneven terrain
    assert (_first(t, mono["xi"] <= 0) is not None) == (key == "uneven")
