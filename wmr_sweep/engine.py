"""Run a sweep: design -> executor -> one results table, written as runs finish.

:func:`run_sweep` knows nothing of FMI or robots: it calls a model function
``fn(params, run_dir) -> metrics`` once per run of the design (see
:mod:`wmr_sweep.design`) on an executor (:mod:`wmr_sweep.executors`), and keeps
``out_dir/sweep.parquet`` (or ``.csv``, :mod:`wmr_sweep.table`) up to date
after every finished run. Each run writes its own files into
``out_dir/runs/<run_id>/``.

``resume=True`` reads the existing table and runs only the runs missing from
it or marked ``interrupted`` (a failed row counts as done: rerun those with
``rerun_failed=True``). The existing rows must have the same parameters as
the design's runs of the same ``run_id``, else :class:`SweepError` (the
design changed: use a new folder). A folder that already holds a table is
refused without ``resume`` (it would replace a finished table) unless
``overwrite=True``.

An interrupt (Ctrl-C, ``KeyboardInterrupt``) stops the sweep: the rows
finished so far stay, every run not finished gets a row with status
``interrupted``, ``sweep.json`` says ``"state": "interrupted"``, and the
``KeyboardInterrupt`` goes on to the caller (the CLIs exit with 130).
"""

from __future__ import annotations

import functools
import json
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .design import Run
from .executors import ProcessExecutor, SerialExecutor
from .table import find_table, index_rows, read_table, table_path, write_table
from .task import RunFn, execute_run


class SweepError(ValueError):
    """A sweep that cannot start (bad folder, changed design); the message names the fix."""


@dataclass
class SweepResult:
    """The finished sweep: every row (design order), the table's path, counts."""

    rows: list[dict[str, Any]]
    table: Path
    n_run: int
    n_skipped: int
    wall_time_s: float

    @property
    def n_ok(self) -> int:
        return sum(r["status"] == "ok" for r in self.rows)

    @property
    def n_failed(self) -> int:
        return sum(r["status"] != "ok" for r in self.rows)


def _same(a: Any, b: Any) -> bool:
    if a is None and b == "":  # an empty string is an empty cell in CSV
        return True
    if isinstance(a, float | int) and isinstance(b, float | int) and not isinstance(a, bool):
        return a == b or (isinstance(a, float) and isinstance(b, float) and
                          math.isclose(a, b, rel_tol=1e-15, abs_tol=0.0))
    return a == b


def _resume_rows(path: Path | None, runs: Sequence[Run], rerun_failed: bool) -> dict[str, dict]:
    if path is None:
        return {}
    by_id = {r.run_id: r for r in runs}
    try:
        table = read_table(path)
    except Exception as exc:  # noqa: BLE001 - pyarrow / csv errors of a damaged table
        raise SweepError(f"--resume: {path} cannot be read as a sweep table "
                         f"({type(exc).__name__}); run into a new folder") from None
    if any("run_id" not in r or "status" not in r for r in table):
        raise SweepError(f"--resume: {path} is not a sweep table (it has no run_id / status "
                         "column); run into a new folder")
    done = {k: v for k, v in index_rows(table).items()
            if v.get("status") in ("ok", "failed")}  # interrupted rows are run again
    for rid, row in done.items():
        run = by_id.get(rid)
        bad = run is None or any(not _same(row.get(k), v) for k, v in run.params.items())
        if bad:
            raise SweepError(f"--resume: row {rid} of {path} does not match this design "
                             f"(table {({k: row.get(k) for k in (run.params if run else {})})}, "
                             f"design {run.params if run else 'no such run'}); the design "
                             "changed: run it into a new folder")
    if rerun_failed:
        done = {k: v for k, v in done.items() if v.get("status") == "ok"}
    return done


def _check_context(out: Path, context: Any) -> None:
    meta = out / "sweep.json"
    if context is None or not meta.exists():
        return
    try:
        old = json.loads(meta.read_text()).get("context")
    except (OSError, ValueError):
        return
    new = json.loads(json.dumps(context, default=str))
    if old is not None and old != new:
        raise SweepError(f"--resume: the sweep in {out} was run with {old}, this one with "
                         f"{new}; run it into a new folder")


def _interrupted_row(run: Run) -> dict[str, Any]:
    return {"run_id": run.run_id, **run.params, "status": "interrupted",
            "error": "interrupted (Ctrl-C) before it finished; --resume runs it",
            "attempts": None, "wall_time_s": None, "cpu_time_s": None,
            "results_path": str(Path("runs") / run.run_id)}


def _check_start(out: Path, runs: Sequence[Run], timeout_s: float | None, resume: bool,
                 overwrite: bool) -> Path | None:
    """The existing table (or None) after the checks that refuse a sweep before it starts."""
    if out.exists() and not out.is_dir():
        raise SweepError(f"sweep folder {out} exists and is not a folder; name a folder "
                         "(it is created if missing)")
    if len({r.run_id for r in runs}) != len(runs):
        raise SweepError("the design has duplicate run ids")
    if timeout_s is not None and not (isinstance(timeout_s, int | float) and
                                      math.isfinite(timeout_s) and timeout_s > 0):
        raise SweepError(f"timeout {timeout_s!r}: the per-run timeout must be a number of "
                         "seconds > 0 (leave it out for none)")
    if resume and overwrite:
        raise SweepError("give either --resume (continue the sweep in the folder) or "
                         "--overwrite (replace it), not both")
    existing = find_table(out) if out.is_dir() else None
    if existing is not None and not resume and not overwrite:
        raise SweepError(f"{out} already holds the table {existing.name} of a sweep; give "
                         "--resume to continue it, --overwrite to replace it, or another "
                         "folder")
    return existing


def run_sweep(fn: RunFn, runs: Sequence[Run], out_dir: str | Path, *, executor: Any = None,
              timeout_s: float | None = None, resume: bool = False, rerun_failed: bool = False,
              progress: bool = True, table_format: str = "auto",
              description: str = "sweep", context: Any = None,
              overwrite: bool = False) -> SweepResult:
    """Run ``fn`` over ``runs`` into ``out_dir`` (see the module docstring).

    ``executor``: a :mod:`wmr_sweep.executors` instance (default: a process pool
    over the usable CPUs; a single run goes serial). ``fn`` must be picklable
    (a module-level function or an instance of a module-level class) for the
    process pool and Dask. ``progress``: a tqdm bar on stderr (off when stderr
    is not a terminal). ``context``: JSON-able settings common to all runs (the
    case and its fixed values), kept in ``sweep.json``; ``resume`` refuses a
    different one. ``overwrite``: replace the table of an earlier sweep.
    """
    out = Path(out_dir)
    existing = _check_start(out, runs, timeout_s, resume, overwrite)
    out.mkdir(parents=True, exist_ok=True)
    if resume:
        _check_context(out, context)
    done = _resume_rows(existing, runs, rerun_failed) if resume else {}
    path = existing if (resume and existing is not None) else table_path(out, table_format)
    if not resume:
        for old in ("parquet", "csv"):
            (out / f"sweep.{old}").unlink(missing_ok=True)
    todo = [r for r in runs if r.run_id not in done]
    if executor is None:
        executor = ProcessExecutor() if len(todo) > 1 else SerialExecutor()
    param_names = list(dict.fromkeys(k for r in runs for k in r.params))
    rows = dict(done)
    ctx = json.loads(json.dumps(context, default=str))
    (out / "sweep.json").write_text(json.dumps({"runs": len(runs), "state": "running",
                                                "context": ctx}, indent=2) + "\n")
    call = functools.partial(execute_run, fn, out_dir=str(out.resolve()), timeout_s=timeout_s)
    from tqdm import tqdm

    t0 = time.perf_counter()
    bar = tqdm(total=len(todo), desc=description, unit="run", disable=None if progress else True,
               mininterval=0.5)
    state = "stopped"  # by an error of the executor (a lost Dask scheduler)
    try:
        for row in executor.imap(call, todo):
            rows[row["run_id"]] = row
            write_table(path, list(rows.values()), param_names)
            bar.update(1)
            if row["status"] != "ok":
                bar.write(f"run {row['run_id']} failed: {row['error']}")
        state = "finished"
    except KeyboardInterrupt:
        state = "interrupted"
        raise
    finally:
        bar.close()
        if state != "finished":
            rows.update({r.run_id: _interrupted_row(r) for r in todo if r.run_id not in rows})
        _write_meta(out, path, runs, rows, todo, done, executor, param_names, ctx,
                    time.perf_counter() - t0, state)
    wall = time.perf_counter() - t0
    return SweepResult([rows[r.run_id] for r in runs], path, len(todo), len(done), wall)


def _write_meta(out: Path, path: Path, runs: Sequence[Run], rows: dict[str, dict],
                todo: list[Run], done: dict, executor: Any, param_names: list[str], ctx: Any,
                wall: float, state: str) -> None:
    """The table (every row so far) and ``sweep.json`` (``state``: finished / interrupted)."""
    if rows:
        write_table(path, list(rows.values()), param_names)
    ordered = [rows[r.run_id] for r in runs if r.run_id in rows]
    meta = {"runs": len(runs), "state": state, "run_now": len(todo), "skipped": len(done),
            "ok": sum(r["status"] == "ok" for r in ordered),
            "failed": sum(r["status"] == "failed" for r in ordered),
            "executor": getattr(executor, "name", type(executor).__name__),
            "workers": getattr(executor, "workers", None), "wall_time_s": wall,
            "table": path.name, "parameters": param_names,
            "context": ctx}
    if state != "finished":
        meta["interrupted"] = sum(r["status"] == "interrupted" for r in ordered)
    (out / "sweep.json").write_text(json.dumps(meta, indent=2) + "\n")
