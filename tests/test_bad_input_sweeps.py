"""Bad sweeps: designs, options, folders, Dask addresses and Ctrl-C on a pool.

Each refusal is checked for what the user sees (exit status 2, one ``error:``
line naming the parameter or option, no traceback; the sandbox of
``badinput_fixtures.harness``: nothing written outside the output folder, no
temporary folder left) and, where a guard could be removed silently, for the
behaviour it protects (the finished table kept byte for byte, the failed row
run again, the limit named with its environment variable). Design sizes are
tested against a small ``WMR_MAX_RUNS`` so that a missing guard fails the test
instead of filling the machine's memory.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from badinput_fixtures.harness import (
    Box,
    box_env,
    check_cli,
    scenario_text,
    write_fault_ssp,
)

from cosim.cli import main as cosim_main
from wmr_sweep import DesignError, SerialExecutor, SweepError, from_spec, read_table, run_sweep
from wmr_sweep.cli import make_executor
from wmr_sweep.design import DEFAULT_MAX_RUNS
from wmr_sweep.probe import probe_scheduler
from wmr_sweep.table import find_table
from wmr_sweep.testing import toy_model


# ----------------------------------------------------------------- designs
@pytest.mark.parametrize("spec, culprits", [
    ({"random": {"mu": {"normal": [0.5, -1.0]}}, "samples": 3, "seed": 1}, ["'mu'", "sd >= 0"]),
    ({"random": {"mu": {"uniform": [1.0]}}, "samples": 3, "seed": 1}, ["'mu'", "two numbers"]),
    ({"random": {"mu": {"uniform": [2.0, 1.0]}}, "samples": 3, "seed": 1}, ["'mu'", "lo <= hi"]),
    ({"random": {"n": {"integers": [3, 1]}}, "samples": 3, "seed": 1}, ["'n'", "lo < hi"]),
    ({"random": {"c": {"choice": []}}, "samples": 3, "seed": 1}, ["'c'", "non-empty"]),
    ({"random": {"mu": {"uniform": [0, 1]}}, "samples": 2.5, "seed": 1}, ["samples"]),
    ({"random": {"mu": {"uniform": [0, 1]}}, "samples": 3, "seed": -1}, ["seed"]),
    ({"grid": {"run_id": [1, 2]}}, ["'run_id'", "table column"]),
    ({"list": [{"status": 1}]}, ["'status'", "table column"]),
], ids=["normal-negative-sd", "uniform-one-bound", "uniform-reversed", "integers-empty",
        "choice-empty", "samples-float", "seed-negative", "grid-run-id", "list-status"])
def test_design_error_names_the_parameter(spec, culprits):
    with pytest.raises(DesignError) as ei:
        from_spec(spec)
    for c in culprits:
        assert c in str(ei.value), str(ei.value)


@pytest.mark.parametrize("spec, size", [
    ({"random": {"mu": {"uniform": [0, 1]}}, "samples": 1001, "seed": 1}, "1001 runs"),
    ({"grid": {"a": list(range(11)), "b": list(range(11)), "c": list(range(11))}}, "1331 runs"),
    ({"list": [{"a": k} for k in range(1001)]}, "1001 runs"),
], ids=["samples", "grid-product", "list"])
def test_design_size_is_refused_before_it_is_built(spec, size, monkeypatch):
    """The limit (here WMR_MAX_RUNS = 1000) is checked before a row is made: 10**9
    samples or three 1000-value axes are refused the same way under the default."""
    monkeypatch.setenv("WMR_MAX_RUNS", "1000")
    with pytest.raises(DesignError) as ei:
        from_spec(spec)
    assert size in str(ei.value) and "limit 1000" in str(ei.value)
    assert "WMR_MAX_RUNS" in str(ei.value)
    monkeypatch.setenv("WMR_MAX_RUNS", "2000")  # the documented way to raise it
    assert len(from_spec(spec)) == int(size.split()[0])


def test_default_design_limit_refuses_a_billion_samples_at_once():
    assert DEFAULT_MAX_RUNS <= 10**6
    t0 = time.perf_counter()
    with pytest.raises(DesignError, match="WMR_MAX_RUNS"):
        from_spec({"random": {"mu": {"uniform": [0, 1]}}, "samples": 10**9, "seed": 1})
    with pytest.raises(DesignError, match="1000000000 runs"):
        from_spec({"grid": {k: list(range(1000)) for k in "abc"}})
    assert time.perf_counter() - t0 < 1.0


# ----------------------------------------------------------------- folder, resume
def _failing_model(marker: Path):
    calls: list[float] = []

    def model(params, run_dir):
        calls.append(params["w"])
        if params["w"] == 2.0 and marker.exists():
            raise ValueError("w = 2 fails while the marker exists")
        return toy_model(params, run_dir)

    return model, calls


def test_rerun_failed_runs_only_the_failed_rows(tmp_path):
    marker = tmp_path / "fail-now"
    marker.touch()
    runs = from_spec({"grid": {"w": [1.0, 2.0, 3.0]}})
    model, calls = _failing_model(marker)
    out = tmp_path / "s"
    first = run_sweep(model, runs, out, executor=SerialExecutor(), progress=False)
    assert [r["status"] for r in first.rows] == ["ok", "failed", "ok"]
    marker.unlink()
    calls.clear()
    again = run_sweep(model, runs, out, executor=SerialExecutor(), progress=False, resume=True)
    assert calls == [] and again.n_skipped == 3  # a failed row counts as done
    fixed = run_sweep(model, runs, out, executor=SerialExecutor(), progress=False, resume=True,
                      rerun_failed=True)
    assert calls == [2.0] and fixed.n_run == 1 and fixed.n_skipped == 2
    assert [r["status"] for r in read_table(fixed.table)] == ["ok", "ok", "ok"]


def test_second_sweep_into_a_finished_folder_is_refused(tmp_path):
    runs = from_spec({"grid": {"w": [1.0, 2.0]}})
    out = tmp_path / "s"
    res = run_sweep(toy_model, runs, out, executor=SerialExecutor(), progress=False)
    before = res.table.read_bytes()
    with pytest.raises(SweepError, match="--resume to continue it, --overwrite"):
        run_sweep(toy_model, from_spec({"grid": {"w": [5.0]}}), out,
                  executor=SerialExecutor(), progress=False)
    assert res.table.read_bytes() == before  # the finished table untouched
    new = run_sweep(toy_model, from_spec({"grid": {"w": [5.0]}}), out,
                    executor=SerialExecutor(), progress=False, overwrite=True)
    assert [r["w"] for r in read_table(new.table)] == [5.0]


@pytest.mark.parametrize("content, culprit", [
    ("a,b\n1,2\n", "no run_id / status column"),
    (b"\x00\xff garbage", "cannot be read as a sweep table"),
], ids=["foreign-csv", "garbage"])
def test_resume_of_a_table_that_is_not_ours_names_it(tmp_path, content, culprit):
    out = tmp_path / "s"
    out.mkdir()
    table = out / "sweep.csv"
    (table.write_bytes if isinstance(content, bytes) else table.write_text)(content)
    with pytest.raises(SweepError, match=culprit):
        run_sweep(toy_model, from_spec({"grid": {"w": [1.0]}}), out,
                  executor=SerialExecutor(), progress=False, resume=True)


@pytest.fixture()
def sweep_toml(box: Box) -> Path:
    ssp = write_fault_ssp(box.inp / "faulty.ssp")
    p = box.inp / "sweep.toml"
    p.write_text(scenario_text(ssp, "", '[sweep]\nparameters = ["A.b"]\nvalues = [1.0, 2.0]'))
    return p


def _cosim(box: Box, capsys, toml: Path, *opts: str, rc: int = 2, culprits=()):  # noqa: ANN001, ANN202
    return check_cli(box, capsys, cosim_main, ["run", toml, "--out", box.out, "--no-progress",
                                               *opts], rc, *culprits)


def test_cosim_second_sweep_needs_resume_or_overwrite(box: Box, capsys, sweep_toml):
    _cosim(box, capsys, sweep_toml, "--workers", "1", rc=0)
    table = box.out / "sweep_summary.json"
    before = {p.name: p.read_bytes() for p in box.out.glob("sweep.*")}
    assert find_table(box.out).name in before
    _cosim(box, capsys, sweep_toml, "--workers", "1", culprits=["already holds", "--resume",
                                                                "--overwrite"])
    assert {p.name: p.read_bytes() for p in box.out.glob("sweep.*")} == before
    _cosim(box, capsys, sweep_toml, "--workers", "1", "--overwrite", rc=0)
    assert table.is_file()


@pytest.mark.parametrize("opts, culprits", [
    (["--workers", "-1", "--dask", "local"], ["--workers -1", ">= 1"]),
    (["--workers", "0"], ["workers", ">= 1"]),
    (["--timeout", "-5"], ["--timeout -5", "> 0"]),
    (["--timeout", "nan"], ["--timeout nan", "> 0"]),
    (["--rerun-failed"], ["--rerun-failed needs --resume"]),
    (["--resume", "--overwrite"], ["not both"]),
], ids=["workers-negative-dask", "workers-zero", "timeout-negative", "timeout-nan",
        "rerun-failed-alone", "resume-and-overwrite"])
def test_bad_sweep_option(box: Box, capsys, sweep_toml, opts, culprits):
    _cosim(box, capsys, sweep_toml, *opts, culprits=culprits)
    assert find_table(box.out) is None


def test_cases_sweep_out_names_a_file(box: Box, capsys):
    from wmr_apps.cases.cli import main

    box.out.write_text("keep me\n")
    res = check_cli(box, capsys, main, ["sweep", "wmr3-tipover-point", "--out", box.out,
                                        "--grid", "torque=1,2", "--executor", "serial"], 2,
                    "is not a folder")
    assert box.out.read_text() == "keep me\n" and res.rc == 2


# ----------------------------------------------------------------- Dask addresses
def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class _Server:
    """A TCP server on 127.0.0.1 that sends ``banner`` to each client (None: nothing)."""

    def __init__(self, banner: bytes | None) -> None:
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(4)
        self.port = self.sock.getsockname()[1]
        self.banner = banner
        threading.Thread(target=self._serve, daemon=True).start()

    def _serve(self) -> None:
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:
                return
            if self.banner:
                conn.sendall(self.banner)
            time.sleep(2.0)
            conn.close()


def test_scheduler_with_nothing_listening_is_one_line_at_once(box: Box, capsys, sweep_toml):
    addr = f"tcp://127.0.0.1:{_free_port()}"
    t0 = time.perf_counter()
    _cosim(box, capsys, sweep_toml, "--scheduler", addr,
           culprits=[addr, "nothing listens there"])
    assert time.perf_counter() - t0 < 10.0  # distributed alone retried for 30 s


@pytest.mark.parametrize("banner, timeout, culprits", [
    (b"SSH-2.0-OpenSSH_9.6\r\n", 5.0, ["not a Dask scheduler", "another protocol"]),
    (None, 0.5, ["not a Dask scheduler", "no Dask handshake within 0.5 s"]),
], ids=["ssh-banner", "silent-server"])
def test_non_dask_server_is_refused(banner, timeout, culprits):
    srv = _Server(banner)
    with pytest.raises(ValueError) as ei:
        probe_scheduler(f"tcp://127.0.0.1:{srv.port}", timeout=timeout)
    srv.sock.close()
    for c in culprits:
        assert c in str(ei.value)


def test_non_dask_server_through_the_cli(box: Box, capsys, sweep_toml):
    srv = _Server(b"SSH-2.0-OpenSSH_9.6\r\n")
    _cosim(box, capsys, sweep_toml, "--scheduler", f"127.0.0.1:{srv.port}",
           culprits=["not a Dask scheduler"])
    srv.sock.close()


def test_probe_accepts_a_real_dask_scheduler():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=0, processes=False, dashboard_address=":0",
                                  scheduler_kwargs={"protocol": "tcp"}) as cluster:
        probe_scheduler(cluster.scheduler_address)


def test_bad_address_form_is_named():
    with pytest.raises(ValueError, match="tcp://HOST:PORT"):
        make_executor(scheduler="tcp://host:notaport")


@pytest.mark.slow
def test_dask_local_leaves_no_scratch_space(box: Box):
    """A LocalCluster sweep in a subprocess with TMPDIR in the sandbox: no
    ``dask-scratch-space`` (or anything else) left there."""
    code = ("import sys; from wmr_sweep import run_sweep, grid, DaskExecutor\n"
            "from wmr_sweep.testing import toy_model\n"
            "r = run_sweep(toy_model, grid({'w': [1.0, 2.0]}), sys.argv[1], "
            "executor=DaskExecutor(local=True, workers=1), progress=False)\n"
            "assert r.n_ok == 2\n")
    subprocess.run([sys.executable, "-c", code, str(box.out)], env=box_env(box), check=True,
                   timeout=300, capture_output=True)
    assert not list(box.tmp.iterdir())


# ----------------------------------------------------------------- Ctrl-C on a pool
def test_ctrl_c_on_a_pool_marks_the_unfinished_runs(box: Box):
    """SIGINT to the process group (what a terminal's Ctrl-C does) while two pool workers
    run: exit 130, one error line, no traceback from the main process or a worker,
    the finished rows kept, the others ``interrupted``, sweep.json ``interrupted``, no
    temporary folder left."""
    ssp = write_fault_ssp(box.inp / "slow.ssp", b={"step_delay": 0.02})
    toml = box.inp / "slow.toml"
    toml.write_text(scenario_text(ssp, "stop_time = 100.0", '[sweep]\nparameters = ["A.b"]\n'
                                  'values = [1.0, 2.0, 3.0, 4.0]'))
    proc = subprocess.Popen([sys.executable, "-m", "cosim.cli", "run", str(toml), "--out",
                             str(box.out), "--no-progress", "--workers", "2"], cwd=box.cwd,
                            env=box_env(box), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while len(list(box.out.glob("runs/*/results.csv"))) < 2:
            assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
            time.sleep(0.1)
        time.sleep(0.5)
        os.killpg(proc.pid, signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130, err
    assert "Traceback" not in out + err, err
    errors = [line for line in err.splitlines() if "error:" in line]
    assert len(errors) == 1 and "interrupted" in errors[0], err
    meta = json.loads((box.out / "sweep.json").read_text())
    assert meta["state"] == "interrupted" and meta["interrupted"] == 4
    rows = read_table(find_table(box.out))
    assert [r["status"] for r in rows] == ["interrupted"] * 4
    assert not list(box.tmp.iterdir()), "temporary folders left behind"


@pytest.mark.slow
def test_ctrl_c_on_a_dask_local_cluster_ends_cleanly(box: Box):
    """The same on ``--dask local``: the workers ignore SIGINT (they inherit it ignored
    from the cluster's start), the sweep's process closes the cluster; exit 130, one
    error line, no traceback, every row ``interrupted``, no scratch space left."""
    cmd = [sys.executable, "-m", "wmr_apps.cases.cli", "sweep", "omni-line-pid", "--out",
           str(box.out), "--dask", "local", "--workers", "2", "--no-progress",
           "--grid", "t_end=100,101,102"]
    proc = subprocess.Popen(cmd, cwd=box.cwd, env=box_env(box), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        deadline = time.monotonic() + 180
        while len(list(box.out.glob("runs/*"))) < 2:
            assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
            time.sleep(0.2)
        time.sleep(2.0)
        os.killpg(proc.pid, signal.SIGINT)
        out, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130, err
    assert "Traceback" not in out + err, err
    assert len([ln for ln in err.splitlines() if "error:" in ln]) == 1, err
    assert json.loads((box.out / "sweep.json").read_text())["state"] == "interrupted"
    assert [r["status"] for r in read_table(find_table(box.out))] == ["interrupted"] * 3
    assert not list(box.tmp.iterdir()), "scratch space left behind"
