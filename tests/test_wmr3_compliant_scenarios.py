"""The four ``scenarios/wmr3_compliant_*.toml`` run on the compliant system (slow).

Each scenario is the no-slip one (``scenarios/wmr3_*.toml``) with the same
inputs, terrain and start pose on the compliant system: checked here are that
the parameters carry over (the same values in both files, the terrain on all
four terrain-carrying instances) and a short run of each (0.15 s = 15 macro
steps of 0.01 s) through ``wmr-cosim``: status ok, and the vertical force balance
of Newton's law: the system starts at rest in static equilibrium on its contact
springs, and the mean of sum F_i.z over 0.1-0.15 s (the last 6 of 16 samples)
equals the weight m g = 13 kg x 9.81 m/s2 within 2 % (the vertical acceleration
of the driving is below 0.1 m/s2 on these slopes). Measured: plane 0.0 %,
incline +0.5 %, obstacle +0.2 %, two hills 0.0 % (on the incline the start is
frictionless, so its contacts carry m g cos^2(slope) = 0.99 m g vertically at
t = 0, until the slip builds the traction).
"""

from __future__ import annotations

import csv
import json
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from wmr_fmi_tools.host import ensure_built

pytestmark = [pytest.mark.fmu]

ROOT = Path(__file__).resolve().parents[1]
KEYS = ("plane", "incline", "obstacle", "uneven")
WEIGHT = 13.0 * 9.81


def _params(name: str) -> dict:
    return tomllib.loads((ROOT / "scenarios" / name).read_text())["parameters"]


#: WMR3NoSlip's own solver settings (no WMR3Platform counterpart)
NOSLIP_SOLVER_OPTIONS = ("rtol", "atol", "carry_solver", "step_method")


@pytest.mark.parametrize("key", KEYS)
def test_compliant_scenario_has_the_noslip_scenarios_inputs(key):
    noslip, comp = _params(f"wmr3_{key}.toml"), _params(f"wmr3_compliant_{key}.toml")
    for name, value in noslip.items():
        if "." not in name:  # a system parameter (terrain, terrain_*): the same name in both
            assert comp[name] == value, name
            continue
        inst, var = name.split(".", 1)
        if inst == "WMR3NoSlip" and var in NOSLIP_SOLVER_OPTIONS:
            continue  # how the no-slip FMU integrates, not an input of the robot
        target = "WMR3Platform" if inst == "WMR3NoSlip" else inst
        assert comp[f"{target}.{var}"] == value, (target, var)
    assert set(comp) - set(noslip) <= {f"WMR3Platform.{v}" for v in ("x_c0", "y_c0", "gamma0")}


@pytest.mark.slow
@pytest.mark.parametrize("key", KEYS)
def test_compliant_scenario_runs_and_carries_the_weight(key, tmp_path):
    ensure_built()
    out = tmp_path / key
    proc = subprocess.run([sys.executable, "-m", "wmr_apps.cosim_cli", "run",
                           str(ROOT / "scenarios" / f"wmr3_compliant_{key}.toml"),
                           "--stop-time", "0.15", "--out", str(out), "--no-progress", "-q"],
                          cwd=ROOT, capture_output=True, text=True, timeout=900)  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "ok", summary
    with open(out / "results.csv", encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    data = np.array(rows[1:], dtype=float)
    col = {h: k for k, h in enumerate(rows[0])}
    t = data[:, col["time"]]
    Fz = sum(data[:, col[f"TorusContact{i}.F.z"]] for i in (1, 2, 3))
    late = t >= 0.1
    assert abs(float(np.mean(Fz[late])) / WEIGHT - 1.0) < 0.02, float(np.mean(Fz[late]))
    assert (out / "normal_loads.png").exists() and (out / "slip_speeds.png").exists()
