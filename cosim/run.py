"""Run a system: initialization, the algorithm's loop, recording, summary.

:func:`simulate` is the one entry point used by the CLI, scenarios and
benchmarks. It writes ``out_dir/results.csv`` and ``out_dir/summary.json``
(``status`` ``ok``, ``failed`` or ``interrupted``, ``error``, ``error_kind``,
timing, algorithm statistics).

- An FMU failure (error status, exception in the FMU, a NaN or infinite
  output) or a non-converging loop stops the run; what was recorded so far
  stays on disk, the summary says why, and the error is re-raised unless
  ``raise_on_error=False``.
- Non-finite outputs: connected outputs are checked at every exchange (the
  master), recorded outputs at every recorded point (here). ``nonfinite="flag"``
  keeps a run going past a non-finite *recorded-only* output and lists the
  first time of each such variable in ``summary["nonfinite"]`` (a connected
  one always stops the run: the FMUs downstream would compute from it).
- Ctrl-C (SIGINT) while the loop runs stops it at the next macro-step
  boundary: the FMU call in progress finishes, the rows recorded so far are
  flushed, the summary says ``status: "interrupted"`` and
  :class:`~cosim.errors.RunInterrupted` is raised (unless
  ``raise_on_error=False``). A second Ctrl-C interrupts at once.
- Invalid times (non-finite, step <= 0, stop before start) are refused
  with :class:`~cosim.errors.ScenarioError` before any FMU is loaded.
"""

from __future__ import annotations

import math
import os
import signal
import threading
import time as _time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .algorithms import get_algorithm
from .errors import (
    AlgebraicLoopError,
    CosimError,
    FMUError,
    RunInterrupted,
    ScenarioError,
    SSPError,
    SystemValidationError,
)
from .master import Coupling, LoopOptions
from .recording import CsvRecorder, write_summary
from .system import ResolvedSystem, System

NONFINITE_MODES = ("stop", "flag")


@dataclass
class RunResult:
    """Outcome of :func:`simulate`. ``data`` holds the results when kept in memory."""

    status: str
    error: str | None
    summary: dict[str, Any]
    out_dir: Path | None
    data: dict[str, np.ndarray] | None = None
    exception: BaseException | None = field(default=None, repr=False)


def error_kind(exc: BaseException | None) -> str | None:
    """``invalid-input``, ``fmu``, ``loop``, ``interrupted`` or ``internal`` (None: no error)."""
    if exc is None:
        return None
    if isinstance(exc, RunInterrupted | KeyboardInterrupt):
        return "interrupted"
    if isinstance(exc, ScenarioError | SSPError | SystemValidationError):
        return "invalid-input"
    if isinstance(exc, FMUError):
        return "fmu"
    if isinstance(exc, AlgebraicLoopError):
        return "loop"
    return "internal" if not isinstance(exc, CosimError) else "run"


class _StopRequest:
    """SIGINT sets :attr:`requested`; the loop stops at the next step boundary."""

    def __init__(self) -> None:
        self.requested = False

    def handler(self, signum: int, frame: object) -> None:
        if self.requested:  # second Ctrl-C: stop now
            raise KeyboardInterrupt
        self.requested = True


@contextmanager
def _sigint_to_flag() -> Iterator[_StopRequest]:
    stop = _StopRequest()
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return
    old = signal.signal(signal.SIGINT, stop.handler)
    try:
        yield stop
    finally:
        signal.signal(signal.SIGINT, old)


def _times(resolved: ResolvedSystem, start_time: float | None, stop_time: float | None,
           step_size: float | None) -> tuple[float, float, float]:
    exp = resolved.system.experiment
    t0 = exp.start_time if start_time is None else start_time
    t_stop = exp.stop_time if stop_time is None else stop_time
    h = step_size if step_size is not None else exp.step_size
    if h is None:
        steps = [i.default_step for i in resolved.infos.values() if i.default_step]
        h = min(steps) if steps else 1e-3
    for name, value in (("start time", t0), ("stop time", t_stop), ("step size", h)):
        try:
            value = float(value)
        except (TypeError, ValueError):
            raise ScenarioError(f"{name} {value!r} is not a number") from None
        if not math.isfinite(value):
            raise ScenarioError(f"{name} {value!r} is not finite")
    if float(h) <= 0:
        raise ScenarioError(f"step size {h!r} must be > 0")
    if float(t_stop) <= float(t0):
        raise ScenarioError(f"stop time {t_stop!r} is not after the start time {t0!r}")
    steps, cap = (float(t_stop) - float(t0)) / float(h), max_steps()
    if steps > cap:
        raise ScenarioError(f"stop time {t_stop:g} s from {t0:g} s at step size {h:g} s is "
                            f"{steps:.3g} macro steps, more than the limit {cap:.3g} (set the "
                            "environment variable WMR_MAX_STEPS to raise it)")
    return float(t0), float(t_stop), float(h)


#: the most macro steps of one run (``WMR_MAX_STEPS`` raises it): t_end = 1e9 s at 1 ms
#: would run for years and write terabytes of rows
DEFAULT_MAX_STEPS = 1e8


def max_steps() -> float:
    """The step limit: ``WMR_MAX_STEPS`` when set, else :data:`DEFAULT_MAX_STEPS`."""
    text = os.environ.get("WMR_MAX_STEPS", "").strip()
    if not text:
        return DEFAULT_MAX_STEPS
    try:
        value = float(text)
    except ValueError:
        raise ScenarioError(f"WMR_MAX_STEPS={text[:50]!r} is not a number") from None
    if not (math.isfinite(value) and value >= 1):
        raise ScenarioError(f"WMR_MAX_STEPS={text[:50]!r} must be a number >= 1")
    return value


class _Recorder:
    """Recorded points: to CSV and/or memory, each checked for non-finite values."""

    def __init__(self, cs: Coupling, out: Path | None, keep: bool, nonfinite: str) -> None:
        self.cs = cs
        self.csv = CsvRecorder(out / "results.csv", cs.record_names) if out is not None \
            else None
        self.keep = keep
        self.mem: list[np.ndarray] = []
        self.nonfinite = nonfinite
        self.flagged: dict[str, float] = {}

    def emit(self, t: float) -> None:
        vals = self.cs.recorded_values()
        if not math.isfinite(float(np.sum(vals))):
            self._nonfinite(t, vals)
        if self.csv is not None:
            self.csv.append(t, vals)
        if self.keep:
            self.mem.append(np.concatenate(([t], vals)))

    def _nonfinite(self, t: float, vals: np.ndarray) -> None:
        for k in np.flatnonzero(~np.isfinite(vals)):
            key = self.cs.record_names[int(k)]
            if self.nonfinite == "flag":
                self.flagged.setdefault(key, t)
                continue
            inst, _, var = key.partition(".")
            raise self.cs.slaves[inst].error(
                "fmi2GetReal", f"recorded output is {float(vals[k])!r} (not finite); use "
                "--nonfinite flag (scenario: nonfinite = \"flag\") to record it and go on",
                variable=var, time=t)

    @property
    def rows(self) -> int:
        return self.csv.rows if self.csv is not None else len(self.mem)

    def close(self) -> None:
        if self.csv is not None:
            self.csv.close()


def simulate(
    system: System | ResolvedSystem,
    out_dir: Path | str | None = None,
    *,
    stop_time: float | None = None,
    step_size: float | None = None,
    start_time: float | None = None,
    algorithm: str | None = None,
    algorithm_options: dict[str, Any] | None = None,
    record: Sequence[str] | None = None,
    record_every: int = 1,
    loop: LoopOptions | None = None,
    progress: bool = False,
    profile: bool = False,
    keep_in_memory: bool = False,
    raise_on_error: bool = True,
    logging_on: bool = False,
    nonfinite: str = "stop",
    real_time: float | None = None,
) -> RunResult:
    """Simulate ``system`` (validated first if needed); see the module docstring.

    ``record``: ``instance.variable`` names (default: every output).
    ``record_every``: keep every k-th communication point (plus the last).
    ``nonfinite``: ``"stop"`` (default) or ``"flag"`` (module docstring).
    ``logging_on``: every log category of every FMU; with ``out_dir`` the last 50
    messages of each instance go to ``out_dir/fmu_log.txt`` (without it, only
    the warning/error categories are on and an error quotes the last one).
    ``real_time``: pace the loop so that simulated time runs at ``real_time`` x
    wall-clock time (1.0 = real time; None: as fast as possible); the summary's
    ``real_time`` entry reports the factor and the largest lag behind it.
    """
    if real_time is not None and not (math.isfinite(real_time) and real_time > 0):
        raise ScenarioError(f"real-time factor {real_time!r} must be a finite number > 0")
    resolved = system if isinstance(system, ResolvedSystem) else system.validate()
    t0, t_stop, h = _times(resolved, start_time, stop_time, step_size)
    alg_name = algorithm or resolved.system.experiment.algorithm
    alg = get_algorithm(alg_name, **(algorithm_options or {}))
    if isinstance(record_every, bool) or not isinstance(record_every, int) or record_every < 1:
        raise ScenarioError(f"record_every must be an integer >= 1, got {record_every!r}")
    if nonfinite not in NONFINITE_MODES:
        raise ScenarioError(f"nonfinite must be one of {NONFINITE_MODES}, got {nonfinite!r}")
    out = Path(out_dir) if out_dir is not None else None
    if out is not None and out.exists() and not out.is_dir():
        raise ScenarioError(f"output folder {out} exists and is not a folder")
    summary: dict[str, Any] = {
        "system": resolved.system.name, "algorithm": alg_name,
        "algorithm_options": alg.opts, "start_time": t0, "stop_time": t_stop,
        "step_size": h, "instances": {n: str(i.fmu) for n, i in
                                       resolved.system.instances.items()},
        "unconnected_inputs": dict(resolved.unconnected_inputs),
    }
    run = _Run(resolved, alg, summary, t0, t_stop, h)
    run.pace = _Pacer(real_time, t0) if real_time is not None else None
    with _sigint_to_flag() as stop:
        run.execute(out, record=record, record_every=record_every, loop=loop,
                    progress=progress, profile=profile, keep=keep_in_memory,
                    logging_on=logging_on, nonfinite=nonfinite, stop=stop)
    if out is not None:
        write_summary(out / "summary.json", summary)
    result = RunResult(run.status, run.err, summary, out, run.data, run.exc)
    if run.exc is not None and raise_on_error:
        raise run.exc
    return result


class _Pacer:
    """Real-time pacing: sleep until wall time catches up with ``(t - t0) / factor``.

    It sleeps only when the run is more than ``slack`` seconds ahead (so fast
    steps are not slowed by a sleep call each), and records the largest lag
    (wall time behind the paced schedule) for the summary.
    """

    slack = 2e-3  # s

    def __init__(self, factor: float, t0: float) -> None:
        self.factor, self.t0 = factor, t0
        self.wall0 = 0.0
        self.max_lag = 0.0

    def start(self) -> None:
        self.wall0 = _time.perf_counter()

    def wait(self, t: float) -> None:
        ahead = self.wall0 + (t - self.t0) / self.factor - _time.perf_counter()
        if ahead > self.slack:
            _time.sleep(ahead)
        elif -ahead > self.max_lag:
            self.max_lag = -ahead

    def report(self) -> dict[str, float]:
        return {"factor": self.factor, "max_lag_s": self.max_lag}


class _Run:
    """The state of one :func:`simulate` call (split out to keep each step short)."""

    pace: _Pacer | None = None

    def __init__(self, resolved: ResolvedSystem, alg: Any, summary: dict[str, Any],
                 t0: float, t_stop: float, h: float) -> None:
        self.resolved, self.alg, self.summary = resolved, alg, summary
        self.t0, self.t_stop, self.h = t0, t_stop, h
        self.status, self.err = "ok", None
        self.exc: BaseException | None = None
        self.data: dict[str, np.ndarray] | None = None
        self.t_now = t0
        #: where the FMU log goes (``logging_on`` with an output folder), else None
        self.log_file: Path | None = None

    def execute(self, out: Path | None, *, record: Sequence[str] | None, record_every: int,
                loop: LoopOptions | None, progress: bool, profile: bool, keep: bool,
                logging_on: bool, nonfinite: str, stop: _StopRequest) -> None:
        summary = self.summary
        cs: Coupling | None = None
        rec: _Recorder | None = None
        wall0 = _time.perf_counter()
        if logging_on and out is not None:
            self.log_file = out / "fmu_log.txt"
        try:
            cs = Coupling(self.resolved, start_time=self.t0, stop_time=self.t_stop,
                          record=record, loop=loop, profile=profile, logging_on=logging_on)
            rec = _Recorder(cs, out, keep, nonfinite)
            tick = self.alg.setup(cs, self.h, self.t_stop)
            cs.time = self.t0
            self.alg.initialize(cs)
            summary["wall_time_init_s"] = _time.perf_counter() - wall0
            rec.emit(self.t0)
            wall_loop = _time.perf_counter()
            summary["macro_steps"] = self._loop(cs, rec, tick, record_every, progress, stop)
            summary["wall_time_loop_s"] = _time.perf_counter() - wall_loop
        except KeyboardInterrupt:
            t = cs.time if cs is not None else self.t0
            self._fail(RunInterrupted(t, "a second Ctrl-C, inside an FMU call or the "
                                         "master"), "interrupted")
        except CosimError as e:
            self._fail(e, "interrupted" if isinstance(e, RunInterrupted) else "failed")
        except Exception as e:  # noqa: BLE001 - any failure is reported in the summary
            self._fail(e, "failed", f"{type(e).__name__}: {e}")
        finally:
            self._finish(cs, rec, profile, wall0)

    def _write_log(self, cs: Coupling | None) -> None:
        """The last messages of every instance, ``instance [status] text`` per line (when
        the instances could not all be loaded: the failing one's, from its error)."""
        if cs is not None:
            lines = [f"{name} {m}" for name, s in cs.slaves.items() for m in s.messages]
        elif isinstance(self.exc, FMUError):
            lines = [f"{self.exc.instance} {m}" for m in self.exc.log]
        else:
            lines = []
        self.log_file.parent.mkdir(parents=True, exist_ok=True)
        self.log_file.write_text("\n".join(lines) + ("\n" if lines else ""))
        self.summary["fmu_log"] = str(self.log_file)

    def _fail(self, exc: BaseException, status: str, text: str | None = None) -> None:
        self.status, self.err, self.exc = status, text or str(exc), exc

    def _loop(self, cs: Coupling, rec: _Recorder, tick: float, record_every: int,
              progress: bool, stop: _StopRequest) -> int:
        n_end = self.alg.n_end
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=n_end, unit="tick", desc=self.resolved.system.name, leave=False,
                       mininterval=0.5, delay=1.0, disable=None)  # None: off when not a TTY
        n = k = 0
        pace = self.pace
        if pace is not None:
            pace.start()
        try:
            while n < n_end:
                n_new = self.alg.advance(cs, n)
                if bar is not None:
                    bar.update(n_new - n)
                n = n_new
                self.t_now = self.t0 + n * tick
                if pace is not None:
                    pace.wait(self.t_now)
                k += 1
                if k % record_every == 0 or n >= n_end or stop.requested:
                    rec.emit(self.t_now)
                if stop.requested and n < n_end:
                    raise RunInterrupted(self.t_now, "Ctrl-C")
        finally:
            if bar is not None:
                bar.close()
        return k

    def _finish(self, cs: Coupling | None, rec: _Recorder | None, profile: bool,
                wall0: float) -> None:
        summary = self.summary
        if self.pace is not None:
            summary["real_time"] = self.pace.report()
        if rec is not None:
            rec.close()
            if rec.flagged:
                summary["nonfinite"] = [{"variable": k, "first_time": t}
                                        for k, t in rec.flagged.items()]
        if self.log_file is not None:
            self._write_log(cs)
        if cs is not None:
            summary["final_time"] = cs.time if self.status == "failed" else self.t_now
            summary["loops"] = [{"torn_inputs": lp.names, "members": lp.members,
                                 "solves": lp.solves,
                                 "iterations": lp.iterations, "fallbacks": lp.fallbacks,
                                 "jacobians": lp.jacobians}
                                for lp in cs.loops]
            if profile:
                summary["timing"] = {"fmu_do_step_s": cs.timing.do_step,
                                     "fmu_get_set_s": cs.timing.get_set,
                                     "fmu_calls": cs.timing.calls}
            cs.close()
        summary["wall_time_s"] = _time.perf_counter() - wall0
        summary["algorithm_stats"] = self.alg.stats
        summary["status"] = self.status
        summary["error"] = self.err
        summary["error_kind"] = error_kind(self.exc)
        summary["rows"] = rec.rows if rec is not None else 0
        if rec is not None and rec.keep:
            names = ["time", *cs.record_names] if cs is not None else ["time"]
            arr = np.array(rec.mem) if rec.mem else np.empty((0, len(names)))
            self.data = {name: arr[:, i] for i, name in enumerate(names)}
