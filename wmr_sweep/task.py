"""One run of a sweep as a task: call the model, time it, catch its failure.

:func:`execute_run` runs where the executor puts it (this process, a pool
process, a Dask worker) and always returns a table row: a run that raises is a
row with ``status = "failed"`` and its ``error``, never an exception that ends
the sweep. Only ``BaseException``\\ s that are not ``Exception`` (KeyboardInterrupt,
SystemExit) pass through, so that an interrupt still stops the sweep.

Per-run timeout: in a process's main thread (serial and process-pool
executors) a ``SIGALRM`` timer raises :class:`RunTimeout` in the run; in other
threads (Dask worker threads) a watchdog thread raises it asynchronously with
``PyThreadState_SetAsyncExc``. Both interrupt Python code only: a single long
call into C (one big LAPACK solve) finishes before the timeout is seen.
"""

from __future__ import annotations

import contextlib
import ctypes
import math
import signal
import threading
import time
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any

from .design import Run

#: A sweep's model: ``fn(params, run_dir) -> metrics`` (a mapping of scalar values).
RunFn = Callable[[dict[str, Any], Path], Mapping[str, Any]]


class RunTimeout(Exception):  # noqa: N818 - reads as "run timeout" in the error column
    """The run exceeded the sweep's per-run timeout."""

    def __init__(self, msg: str = "run exceeded the per-run timeout") -> None:
        super().__init__(msg)


@contextlib.contextmanager
def deadline(seconds: float | None) -> Iterator[None]:
    """Raise :class:`RunTimeout` in this thread after ``seconds`` (None or <= 0: never)."""
    if not seconds or seconds <= 0:
        yield
        return
    msg = f"run exceeded the per-run timeout of {seconds:g} s"
    if threading.current_thread() is threading.main_thread() and hasattr(signal, "setitimer"):
        def on_alarm(signum: int, frame: Any) -> None:
            raise RunTimeout(msg)

        old = signal.signal(signal.SIGALRM, on_alarm)
        signal.setitimer(signal.ITIMER_REAL, float(seconds))
        try:
            yield
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0.0)
            signal.signal(signal.SIGALRM, old)
        return
    tid = threading.get_ident()
    done = threading.Event()
    lock = threading.Lock()

    def fire() -> None:
        with lock:
            if not done.is_set():
                ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(tid),
                                                           ctypes.py_object(RunTimeout))

    timer = threading.Timer(float(seconds), fire)
    timer.daemon = True
    timer.start()
    try:
        yield
    finally:
        with lock:
            done.set()
        timer.cancel()


def scalar_metrics(metrics: Mapping[str, Any] | None) -> dict[str, Any]:
    """Keep the scalar entries (numbers, bools, strings, None); numpy scalars to Python;
    NaN to None. Lists and dicts are left out of the table (they stay in the run's folder)."""
    out: dict[str, Any] = {}
    for k, v in (metrics or {}).items():
        if hasattr(v, "item") and getattr(v, "ndim", 1) == 0:
            v = v.item()
        if isinstance(v, float) and math.isnan(v):
            v = None
        if v is None or isinstance(v, bool | int | float | str):
            out[str(k)] = v
    return out


def execute_run(fn: RunFn, run: Run, attempt: int, *, out_dir: str,
                timeout_s: float | None = None) -> dict[str, Any]:
    """Run ``fn`` on ``run`` into ``out_dir/runs/<run_id>`` and return its table row.

    An exception with a ``metrics`` mapping attribute (partial results, an error
    kind) has those values in its failed row too.
    """
    rel = Path("runs") / run.run_id
    run_dir = Path(out_dir) / rel
    run_dir.mkdir(parents=True, exist_ok=True)
    t0, c0 = time.perf_counter(), time.thread_time()
    status, error, metrics = "ok", None, {}
    try:
        with deadline(timeout_s):
            metrics = scalar_metrics(fn(dict(run.all_params), run_dir))
    except RunTimeout:
        status, error = "failed", f"RunTimeout: run exceeded the per-run timeout of {timeout_s:g} s"
    except Exception as exc:  # noqa: BLE001 - a failed run is a row, the sweep goes on
        status, error = "failed", f"{type(exc).__name__}: {exc}"
        metrics = scalar_metrics(getattr(exc, "metrics", None))  # what it had, if it says
    row: dict[str, Any] = {"run_id": run.run_id, **run.params, "status": status,
                           "error": error, "attempts": attempt,
                           "wall_time_s": time.perf_counter() - t0,
                           "cpu_time_s": time.thread_time() - c0, "results_path": str(rel)}
    for k, v in metrics.items():
        row[f"metric_{k}" if k in row else k] = v
    return row


def lost_row(run: Run, attempts: int, why: str) -> dict[str, Any]:
    """The row of a run that never returned (its worker died ``attempts`` times)."""
    return {"run_id": run.run_id, **run.params, "status": "failed",
            "error": f"{why} (after {attempts} attempt(s))", "attempts": attempts,
            "wall_time_s": None, "cpu_time_s": None,
            "results_path": str(Path("runs") / run.run_id)}
