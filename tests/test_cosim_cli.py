"""wmr-cosim CLI, TOML scenarios, metrics and plots on fixture FMUs."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from cosim_fixtures.helpers import decay_ssp as decay_ssp_file
from cosim_fixtures.helpers import fmus, loop_system

from cosim import ScenarioError, load_scenario
from cosim.cli import main
from cosim.metrics import compute_metric, evaluate
from cosim.recording import read_results
from cosim.ssp import write_ssp


@pytest.fixture()
def decay_ssp(tmp_path):
    return decay_ssp_file(tmp_path / "decay.ssp", stop_time=1.0)


def test_run_ssp_with_set_and_options(decay_ssp, tmp_path, capsys):
    out = tmp_path / "run"
    rc = main(["run", str(decay_ssp), "--out", str(out), "--set", "G.k=-1", "--step", "0.02",
               "--stop-time", "0.5", "--algorithm", "gauss-seidel", "--no-progress"])
    assert rc == 0
    d = read_results(out / "results.csv")
    assert d["time"][-1] == 0.5 and len(d["time"]) == 26
    assert d["I.y"][-1] == pytest.approx(0.98**25, rel=1e-12)
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "ok" and s["algorithm"] == "gauss-seidel"


def test_swap_replaces_fmu(decay_ssp, tmp_path):
    import shutil

    other = tmp_path / "OtherIntegrator.fmu"
    shutil.copy(fmus()["CosimIntegrator"], other)
    out = tmp_path / "swap"
    assert main(["run", str(decay_ssp), "--out", str(out), "--swap", f"I={other}",
                 "--no-progress"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["instances"]["I"] == str(other)


def test_validate_and_info(decay_ssp, tmp_path, capsys):
    assert main(["validate", str(decay_ssp)]) == 0
    assert "ok: decay" in capsys.readouterr().out
    assert main(["validate", str(decay_ssp), "--set", "I.nope=1"]) == 2
    assert "no such variable" in capsys.readouterr().err
    ls = loop_system(0.5, 0.5, 1.0, 1.0)
    ls.experiment.step_size = 0.1
    p = write_ssp(ls, tmp_path / "loop.ssp")
    assert main(["info", str(p)]) == 0
    info = json.loads(capsys.readouterr().out)
    (loop,) = info["algebraic_loops"]
    assert sorted(loop["members"]) == ["G1.u", "G1.y", "G2.u", "G2.y"]
    assert len(loop["torn_inputs"]) == 1
    assert set(info["feedthrough_outputs"]) == {"G1.y", "G2.y"}


def test_scenario_metrics_plots_and_checks(decay_ssp, tmp_path):
    sc = tmp_path / "decay.toml"
    sc.write_text(f"""
[scenario]
name = "decay"
ssp = "{decay_ssp.name}"
stop_time = 1.0
step_size = 0.001
record = ["I.y", "G.y"]
record_every = 10

[parameters]
"G.k" = -2.0

[[metrics]]
name = "error_vs_exact"
kind = "max_abs"
expr = "I.y - exp(-2 * time)"
max = 1e-3

[[metrics]]
name = "final"
kind = "final"
expr = "I.y"

[[metrics]]
name = "impossible"
kind = "max"
expr = "I.y"
max = 0.5

[[plots]]
file = "y.png"
y = ["I.y", "exp(-2 * time)"]
""")
    out = tmp_path / "sc"
    rc = main(["run", str(sc), "--out", str(out), "--no-progress"])
    assert rc == 1  # the "impossible" check fails, the run itself is ok
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "ok" and s["passed"] is False
    m = s["metrics"]
    # explicit Euler, h = 1 ms: error ~ h a^2 t exp(-a t) / 2, largest at t = 1/a:
    # h a exp(-1) / 2 = 3.68e-4 (leading order; next term is O(h^2))
    assert m["error_vs_exact"]["passed"]
    assert m["error_vs_exact"]["value"] == pytest.approx(1e-3 * math.exp(-1.0), rel=0.01)
    assert m["final"]["value"] == pytest.approx(0.998**1000, rel=1e-10)
    assert m["impossible"]["passed"] is False
    assert (out / "y.png").stat().st_size > 1000
    assert len(read_results(out / "results.csv")["time"]) == 101


def test_scenario_rejects_unknown_keys(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text('[scenario]\nssp = "x.ssp"\nstep = 0.1\n')
    with pytest.raises(ScenarioError, match="unknown"):
        load_scenario(p)


def test_metric_expressions():
    data = {"time": np.array([0.0, 1.0, 2.0]), "a.contact[1].x": np.array([3.0, 0.0, -4.0]),
            "b.y": np.array([4.0, 1.0, 3.0])}
    np.testing.assert_allclose(evaluate("hypot(a.contact[1].x, b.y)", data), [5, 1, 5])
    r = compute_metric({"name": "m", "kind": "rms", "expr": "b.y", "t_from": 1.0}, data)
    assert r["value"] == pytest.approx(math.sqrt(5.0))
    for bad in ("__import__('os')", "b.y.__class__", "nosuch + 1"):
        with pytest.raises(ScenarioError):
            evaluate(bad, data)
