"""Where the runs of a sweep execute: serial, a local process pool, or Dask distributed.

Each executor's :meth:`imap` takes ``call(run, attempt) -> row`` (picklable)
and the runs, and yields one row per run as runs finish (any order). A run
whose *worker* dies (killed, out of memory, a crash in an FMU's C code) is
submitted again, up to ``retries`` more times; after that it is a failed row
saying so. A run that raises is not retried: :func:`~wmr_sweep.task.execute_run`
already made it a failed row.

- :class:`SerialExecutor`: in this process, one after another.
- :class:`ProcessExecutor` (default): ``concurrent.futures.ProcessPoolExecutor``
  with the ``spawn`` start method (no FMU library or open file is inherited
  from this process). At most ``workers`` runs are in flight. When a worker
  dies the pool is broken and cannot say which run it was running, so the
  runs in flight are resubmitted to a fresh pool as suspects, each running
  alone; a run whose worker dies while it runs alone is charged the death
  and after ``retries`` + 1 such deaths it is a failed row. ``attempts`` in
  the row counts every submission.
- :class:`DaskExecutor`: ``distributed.Client`` on an existing scheduler
  (``scheduler="tcp://host:8786"``) or on a ``LocalCluster`` it starts
  (``local=True``, ``workers`` single-threaded worker processes). ``dask`` is
  imported only here. A ``KilledWorker`` from the scheduler is resubmitted
  like a dead pool process. The LocalCluster's scheduler is started with
  ``distributed.scheduler.allowed-failures = 0`` so that ``retries`` counts
  every death, and ``worker-saturation = 1.0`` so that a worker holds only
  the run it executes (with Dask's default 1.1 a queued run on a dying
  worker was charged too); an existing cluster applies its own settings.
  The LocalCluster's workers run with Dask's statistical profiler off
  (``distributed.worker.profile.enabled = False``): sampling the deep
  pure-Python stacks of our models every 10 ms cost 57 % more run time
  (4 omni circle runs: 81.5 s vs 52.0 s of run wall time, same machine and
  load); for an existing cluster start the workers with
  ``DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False``.
  The workers must see the sweep folder (a shared file system) and import the
  model's module (the project installed in their environment).
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import shutil
import signal
import tempfile
import threading
import time
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from .design import Run
from .probe import probe_scheduler
from .task import lost_row

Call = Callable[[Run, int], dict[str, Any]]


class SerialExecutor:
    """Runs in this process, in design order. ``retries`` is moot (nothing can die alone)."""

    name = "serial"
    workers = 1

    def imap(self, call: Call, runs: Iterable[Run]) -> Iterator[dict[str, Any]]:
        for run in runs:
            yield call(run, 1)


def _cpu_count() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def ignore_sigint() -> None:
    """Pool workers ignore Ctrl-C (the terminal sends it to the whole process group): the
    sweep's own process handles it and ends the workers, so none prints a traceback."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@contextlib.contextmanager
def _children_ignore_sigint() -> Iterator[None]:
    """SIGINT ignored while the LocalCluster starts its worker processes.

    The workers inherit the ignored SIGINT (a spawned Python keeps an ignored SIGINT),
    so a Ctrl-C to the process group reaches only this process, which closes the
    cluster: no worker dies half-started or mid-run with a traceback. A Ctrl-C during
    the start itself (seconds) is not seen: press it again once the runs have begun."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def _terminate(pool: ProcessPoolExecutor, grace_s: float = 5.0) -> None:
    """Cancel the queued runs; workers whose run stops within ``grace_s`` (a run that saw
    the same Ctrl-C and cleans up) exit on their own, the others are terminated."""
    procs = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    deadline = time.monotonic() + grace_s
    for p in procs:
        p.join(max(0.0, deadline - time.monotonic()))
    for p in procs:
        if p.is_alive():
            p.terminate()
            p.join(5)


class ProcessExecutor:
    """Local process pool (see module docstring); ``workers`` default: the usable CPUs."""

    name = "process"

    def __init__(self, workers: int | None = None, retries: int = 2) -> None:
        if workers is not None and int(workers) < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        if int(retries) < 0:
            raise ValueError(f"retries must be >= 0, got {retries}")
        self.workers = int(workers) if workers else _cpu_count()
        self.retries = int(retries)

    def imap(self, call: Call, runs: Iterable[Run]) -> Iterator[dict[str, Any]]:
        pending: deque[Run] = deque(runs)
        suspects: deque[Run] = deque()  # in flight when a worker died: each reruns alone
        sus: set[str] = set()
        deaths: dict[str, int] = {}  # deaths charged to a run (it ran alone)
        tries: dict[str, int] = {}  # submissions of a run (the row's attempts)
        n = max(1, min(self.workers, len(pending)))
        while pending or suspects:
            lost: list[Run] = []
            pool = ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context("spawn"),
                                       initializer=ignore_sigint)
            try:
                inflight: dict[Any, Run] = {}
                while (pending or suspects or inflight) and not lost:
                    while (run := self._next(inflight, pending, suspects, sus, n)) is not None:
                        tries[run.run_id] = tries.get(run.run_id, 0) + 1
                        inflight[pool.submit(call, run, tries[run.run_id])] = run
                    done, _ = wait(inflight, return_when=FIRST_COMPLETED)
                    for fut in done:
                        run = inflight.pop(fut)
                        try:
                            row = fut.result()
                        except BrokenProcessPool:
                            lost.append(run)
                            continue
                        sus.discard(run.run_id)
                        yield row
                lost.extend(inflight.values())  # the pool is broken: all in flight are lost
            except BaseException:  # Ctrl-C, or the consumer stopped: no worker outlives it
                _terminate(pool)
                lost.append(None)  # type: ignore[arg-type] - the finally must not wait
                raise
            finally:
                pool.shutdown(wait=not lost, cancel_futures=True)
            if len(lost) == 1:  # it ran alone: it is the one whose worker died
                run = lost[0]
                deaths[run.run_id] = deaths.get(run.run_id, 0) + 1
                if deaths[run.run_id] > self.retries:
                    sus.discard(run.run_id)
                    yield lost_row(run, tries[run.run_id],
                                   f"worker process died {deaths[run.run_id]} times running it")
                else:
                    suspects.appendleft(run)
                    sus.add(run.run_id)
            else:
                suspects.extend(lost)
                sus.update(r.run_id for r in lost)

    @staticmethod
    def _next(inflight: dict[Any, Run], pending: deque[Run], suspects: deque[Run],
              sus: set[str], n: int) -> Run | None:
        """The next run to submit, or None: a suspect runs alone, others up to ``n``."""
        if any(r.run_id in sus for r in inflight.values()):
            return None
        if suspects:
            return None if inflight else suspects.popleft()
        return pending.popleft() if pending and len(inflight) < n else None


class DaskExecutor:
    """Dask distributed (see module docstring)."""

    name = "dask"

    def __init__(self, scheduler: str | None = None, *, local: bool = False,
                 workers: int | None = None, retries: int = 2) -> None:
        if bool(scheduler) == bool(local):
            raise ValueError("Dask needs either a scheduler address or local=True (not both)")
        if int(retries) < 0:
            raise ValueError(f"retries must be >= 0, got {retries}")
        if workers is not None and int(workers) < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self.scheduler = scheduler
        self.local = local
        self.workers = int(workers) if workers else _cpu_count()
        self.retries = int(retries)

    def _client(self) -> tuple[Any, Any]:
        try:
            import dask
            from distributed import Client, LocalCluster
        except ImportError as exc:
            raise RuntimeError("the Dask executor needs dask[distributed]: "
                               "pip install 'dask[distributed]'") from exc
        if not self.local:
            probe_scheduler(self.scheduler)
            try:
                return Client(self.scheduler, timeout=30), None
            except (OSError, TimeoutError) as exc:
                raise RuntimeError(f"Dask scheduler {self.scheduler}: cannot connect "
                                   f"({type(exc).__name__}: {exc})") from None
        scratch = self._scratch = tempfile.mkdtemp(prefix="wmr-dask-")
        cluster = None
        try:
            with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                                  "distributed.scheduler.worker-saturation": 1.0,
                                  "distributed.worker.profile.enabled": False,
                                  "temporary-directory": scratch}), _children_ignore_sigint():
                cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1,
                                       processes=True, dashboard_address=":0", silence_logs=40,
                                       local_directory=scratch)
            return Client(cluster), cluster
        except BaseException:  # a Ctrl-C held back during the start arrives here
            if cluster is not None:
                cluster.close()
            shutil.rmtree(scratch, ignore_errors=True)
            raise

    def imap(self, call: Call, runs: Iterable[Run]) -> Iterator[dict[str, Any]]:
        from distributed import as_completed

        runs = list(runs)
        if not runs:
            return
        client, cluster = self._client()
        try:
            attempts = {r.run_id: 1 for r in runs}
            futs = {client.submit(call, r, 1, key=f"wmr-run-{r.run_id}-1-{os.urandom(4).hex()}",
                                  pure=False): r for r in runs}
            ac = as_completed(list(futs))
            for fut in ac:
                run = futs.pop(fut)
                try:
                    row = fut.result()
                except Exception as exc:  # noqa: BLE001 - KilledWorker, lost connection
                    k = attempts[run.run_id]
                    if k > self.retries:
                        yield lost_row(run, k, f"Dask worker lost ({type(exc).__name__})")
                        continue
                    attempts[run.run_id] = k + 1
                    new = client.submit(call, run, k + 1, pure=False,
                                        key=f"wmr-run-{run.run_id}-{k + 1}-{os.urandom(4).hex()}")
                    futs[new] = run
                    ac.add(new)
                    continue
                yield row
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
                shutil.rmtree(self._scratch, ignore_errors=True)  # dask-scratch-space
