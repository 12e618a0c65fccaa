"""The sweep engine (wmr_sweep): designs, table, executors, retries, timeout, resume, CLI.

Most tests use :func:`wmr_sweep.testing.toy_model` (closed-form metrics, fault
injection) so they take well under a second per run; the Dask LocalCluster and
real-case tests are marked slow.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import pytest

from wmr_sweep import (
    DesignError,
    ProcessExecutor,
    SerialExecutor,
    SweepError,
    from_spec,
    grid,
    monte_carlo,
    read_table,
    run_sweep,
)
from wmr_sweep.testing import toy_model

VOLATILE = ("wall_time_s", "cpu_time_s", "pid", "attempts")  # differ between executors by nature


def _stable(rows):
    return [{k: v for k, v in r.items() if k not in VOLATILE} for r in rows]


# ----------------------------------------------------------------- designs
def test_grid_is_the_cartesian_product_last_name_fastest():
    runs = grid({"a": [1, 2], "b": [0.1, 0.2, 0.3]})
    assert [r.params for r in runs][:4] == [{"a": 1, "b": 0.1}, {"a": 1, "b": 0.2},
                                            {"a": 1, "b": 0.3}, {"a": 2, "b": 0.1}]
    assert len(runs) == 6 and len({r.run_id for r in runs}) == 6


def test_monte_carlo_is_seeded_and_within_bounds():
    d = {"mu": {"uniform": [0.1, 0.9]}, "k": {"integers": [1, 4]}}
    a, b = monte_carlo(d, 50, seed=5), monte_carlo(d, 50, seed=5)
    assert [r.params for r in a] == [r.params for r in b]
    assert [r.params for r in a] != [r.params for r in monte_carlo(d, 50, seed=6)]
    assert all(0.1 <= r.params["mu"] < 0.9 and r.params["k"] in (1, 2, 3) for r in a)


def test_spec_tie_and_seed_parameter():
    runs = from_spec({"grid": {"W1.mu": [0.8, 0.1]}, "tie": {"W1.mu": ["W2.mu", "W3.mu"]},
                      "seed_parameter": "seed", "seed": 3})
    assert runs[1].all_params["W3.mu"] == 0.1 and "W3.mu" not in runs[1].params
    assert runs[0].params["seed"] != runs[1].params["seed"]  # independent streams
    legacy = from_spec({"parameters": ["A.x", "B.x"], "values": [1, 2]})
    assert [r.all_params for r in legacy] == [{"A.x": 1, "B.x": 1}, {"A.x": 2, "B.x": 2}]
    with pytest.raises(DesignError, match="exactly one"):
        from_spec({"grid": {"a": [1]}, "values": [1]})
    with pytest.raises(DesignError, match="samples"):
        from_spec({"random": {"a": {"uniform": [0, 1]}}})


# ----------------------------------------------------------------- executors
def test_process_pool_gives_the_serial_table_and_a_failed_run_is_a_row(tmp_path):
    runs = grid({"w": [1.0, 2.0, 3.0], "zeta": [0.1, 0.5], "fail": [False]})
    runs[4].params["fail"] = True
    ser = run_sweep(toy_model, runs, tmp_path / "s", executor=SerialExecutor(), progress=False)
    par = run_sweep(toy_model, runs, tmp_path / "p", executor=ProcessExecutor(2), progress=False)
    assert _stable(read_table(ser.table)) == _stable(read_table(par.table))
    bad = read_table(par.table)[4]
    assert bad["status"] == "failed" and bad["error"].startswith("ValueError: toy model")
    assert [r["status"] for r in par.rows].count("ok") == 5
    assert all(r.get("pid") != os.getpid() for r in par.rows)  # ran in pool processes
    ok = read_table(par.table)[0]  # closed form: decay time 1 / (zeta w)
    assert ok["decay_time_s"] == pytest.approx(10.0, rel=1e-15)
    assert (par.table.parent / ok["results_path"] / "toy.txt").exists()


def test_killed_worker_is_retried_and_the_table_is_complete(tmp_path):
    marker = tmp_path / "crashed"
    runs = grid({"w": [1.0, 2.0, 3.0, 4.0], "crash_marker": [""]})
    runs[2].params["crash_marker"] = str(marker)
    res = run_sweep(toy_model, runs, tmp_path / "p", executor=ProcessExecutor(2, retries=1),
                    progress=False)
    assert marker.exists()  # the worker really was killed once
    assert [r["status"] for r in res.rows] == ["ok"] * 4
    assert res.rows[2]["attempts"] == 2
    runs[2].params["crash_always"] = True
    res = run_sweep(toy_model, runs, tmp_path / "q", executor=ProcessExecutor(2, retries=1),
                    progress=False)
    assert res.rows[2]["status"] == "failed" and "worker process died" in res.rows[2]["error"]
    assert "died 2 times" in res.rows[2]["error"]
    assert sum(r["status"] == "ok" for r in res.rows) == 3


def test_timeout_fails_the_run_not_the_sweep(tmp_path):
    runs = grid({"sleep_s": [0.0, 30.0]})
    t0 = time.perf_counter()
    res = run_sweep(toy_model, runs, tmp_path, executor=SerialExecutor(), timeout_s=0.5,
                    progress=False)
    assert time.perf_counter() - t0 < 10.0
    assert res.rows[0]["status"] == "ok"
    assert res.rows[1]["error"] == "RunTimeout: run exceeded the per-run timeout of 0.5 s"


# ----------------------------------------------------------------- resume
def test_resume_after_an_interrupt_runs_only_the_missing_rows(tmp_path):
    runs = grid({"w": [1.0, 2.0, 3.0, 4.0, 5.0], "interrupt": [False]})
    runs[3].params["interrupt"] = True
    with pytest.raises(KeyboardInterrupt):
        run_sweep(toy_model, runs, tmp_path, executor=SerialExecutor(), progress=False,
                  context={"zeta": 0.1})
    first = read_table(tmp_path / "sweep.parquet")
    assert [r["run_id"] for r in first] == ["0000", "0001", "0002", "0003", "0004"]
    assert [r["status"] for r in first] == ["ok"] * 3 + ["interrupted"] * 2  # marked
    meta = json.loads((tmp_path / "sweep.json").read_text())
    assert meta["state"] == "interrupted" and meta["interrupted"] == 2
    runs[3].params["interrupt"] = False
    called = []

    def recording(params, run_dir):
        called.append(params["w"])
        return toy_model(params, run_dir)

    res = run_sweep(recording, runs, tmp_path, executor=SerialExecutor(), resume=True,
                    progress=False, context={"zeta": 0.1})
    assert called == [4.0, 5.0] and res.n_skipped == 3 and res.n_run == 2
    final = read_table(res.table)
    assert len(final) == 5 and all(r["status"] == "ok" for r in final)
    assert final[:3] == first[:3]  # the earlier rows untouched
    with pytest.raises(SweepError, match="new folder"):  # other fixed settings: refused
        run_sweep(toy_model, runs, tmp_path, executor=SerialExecutor(), resume=True,
                  progress=False, context={"zeta": 0.3})
    changed = grid({"w": [1.5, 2.0, 3.0, 4.0, 5.0], "interrupt": [False]})
    with pytest.raises(SweepError, match="design changed"):
        run_sweep(toy_model, changed, tmp_path, executor=SerialExecutor(), resume=True,
                  progress=False)


# ----------------------------------------------------------------- table / imports
def test_csv_table_round_trips(tmp_path):
    runs = monte_carlo({"w": {"uniform": [0.5, 2.0]}}, 4, seed=1, fixed={"zeta": 0.2})
    a = run_sweep(toy_model, runs, tmp_path / "c", executor=SerialExecutor(), progress=False,
                  table_format="csv")
    b = run_sweep(toy_model, runs, tmp_path / "q", executor=SerialExecutor(), progress=False)
    assert a.table.suffix == ".csv" and b.table.suffix == ".parquet"
    assert _stable(read_table(a.table)) == _stable(read_table(b.table))  # floats exact


def test_wmr_models_and_engine_import_without_dask_or_pyarrow(tmp_path):
    code = (
        "import sys; sys.modules['dask'] = None; sys.modules['distributed'] = None; "
        "sys.modules['pyarrow'] = None\n"
        "import wmr_models, wmr_apps.cases as c; c.all_cases()\n"
        "from wmr_sweep import run_sweep, grid, SerialExecutor\n"
        "from wmr_sweep.testing import toy_model\n"
        f"r = run_sweep(toy_model, grid({{'w': [1.0, 2.0]}}), {str(tmp_path)!r}, "
        "executor=SerialExecutor(), progress=False)\n"
        "assert r.table.suffix == '.csv' and r.n_ok == 2, r\n"
        "assert 'fmpy' not in sys.modules and 'cosim' not in sys.modules\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)


# ----------------------------------------------------------------- wmr-cases sweep
def test_cases_sweep_cli_records_model_errors_and_rejects_bad_keys(tmp_path, capsys):
    from wmr_apps.cases.cli import main

    assert main(["sweep", "wmr3-tipover-point", "--out", str(tmp_path / "x"),
                 "--grid", "nope=1,2"]) == 2
    assert "nope" in capsys.readouterr().err
    # out of range for one run: refused before anything runs (exit 2, no table)
    assert main(["sweep", "wmr3-tipover-point", "--out", str(tmp_path / "z"),
                 "--grid", "wavelength_min=0.0,2.0"]) == 2
    assert "wavelength_min" in capsys.readouterr().err and not (tmp_path / "z").exists()
    # 300 N m drives the robot off its terrain within 2 s (OutOfTerrainError): a failed
    # row with the error, the other run completes, exit 1
    rc = main(["sweep", "wmr3-tipover-point", "--out", str(tmp_path / "y"), "--executor",
               "serial", "--no-progress", "--set", "t_end=2.0", "--set", "n_out=5",
               "--grid", "torque=300,1", "--grid", "roughness=0.0"])
    assert rc == 1
    rows = read_table(tmp_path / "y" / "sweep.parquet")
    assert rows[0]["status"] == "failed" and "OutOfTerrainError" in rows[0]["error"]
    assert rows[1]["status"] == "ok" and rows[1]["tipped"] is False
    assert (tmp_path / "y" / "runs" / "0001" / "summary.json").exists()
    assert "failed" in (tmp_path / "y" / "runs" / "0000" / "summary.json").read_text()


# ----------------------------------------------------------------- Dask
@pytest.mark.slow
def test_dask_local_cluster_gives_the_serial_table_on_a_real_case(tmp_path):
    """2-worker LocalCluster vs serial on the omni circle case (LSODA is deterministic:
    the metrics must be bit-identical), plus a Dask worker killed once (retried)
    and a run that times out in a Dask worker thread."""
    from wmr_apps.cases.sweep import CaseModel
    from wmr_sweep import DaskExecutor

    runs = monte_carlo({"mu_peak": {"uniform": [0.1, 0.8]},
                        "slip_peak": {"uniform": [0.05, 0.3]}}, 4, seed=11)
    model = CaseModel("omni-circle-model-based", {"revolutions": "0.03"})
    ser = run_sweep(model, runs, tmp_path / "s", executor=SerialExecutor(), progress=False)
    das = run_sweep(model, runs, tmp_path / "d", executor=DaskExecutor(local=True, workers=2),
                    progress=False)
    assert all(r["status"] == "ok" for r in ser.rows)
    assert _stable(read_table(ser.table)) == _stable(read_table(das.table))

    toy = grid({"w": [1.0, 2.0, 3.0], "crash_marker": [""], "sleep_s": [0.0]})
    toy[1].params["crash_marker"] = str(tmp_path / "crashed")
    toy[2].params["sleep_s"] = 30.0
    res = run_sweep(toy_model, toy, tmp_path / "k", executor=DaskExecutor(local=True, workers=2),
                    timeout_s=2.0, progress=False)
    assert (tmp_path / "crashed").exists()
    assert [r["status"] for r in res.rows] == ["ok", "ok", "failed"]
    assert res.rows[1]["attempts"] == 2
    assert "RunTimeout" in res.rows[2]["error"]


@pytest.mark.slow
def test_cases_sweep_cli_interrupted_then_resumed(tmp_path):
    """A real interrupt (SIGINT) of `wmr-cases sweep` on the process pool, then --resume."""
    out = tmp_path / "s"
    cmd = [sys.executable, "-m", "wmr_apps.cases.cli", "sweep", "wmr3-tipover-point",
           "--out", str(out), "--workers", "2", "--no-progress", "--set", "t_end=0.3",
           "--set", "n_out=7", "--grid", "roughness=0.0,0.1,0.2,0.3", "--grid", "torque=1,3"]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 120
    while time.time() < deadline and not (out / "sweep.parquet").exists():
        time.sleep(0.2)
    p.send_signal(2)
    p.communicate(timeout=120)
    rows = read_table(out / "sweep.parquet")
    done = {r["run_id"] for r in rows if r["status"] != "interrupted"}
    assert p.returncode == 130 and 0 < len(done) < 8  # interrupted part-way, rows kept
    assert len(rows) == 8  # the unfinished runs are marked, not absent
    r = subprocess.run([*cmd, "--resume"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"8 ok, 0 failed, {len(done)} already done" in r.stdout
    assert len(read_table(out / "sweep.parquet")) == 8

