"""The FMU host: one instantiated FMI 2.0 co-simulation FMU over fmpy's ``FMU2Slave``.

Used by the master (:mod:`cosim.master`), the FMU tests and the reference
tools (``wmr_fmi_tools.host``). It owns the workarounds every host of
pythonfmu FMUs needs (``shared/design/PITFALLS.md``):

* **Keep-alive**: the callback structs of every instance stay referenced for
  the life of the process (:data:`KEEP_ALIVE`). pythonfmu may release its
  Python slave, and log through these callbacks, after ``fmi2FreeInstance``
  at a later garbage collection; freeing them earlier crashed the interpreter.
* **No unloading**: :meth:`Slave.free` calls ``fmi2Terminate`` and
  ``fmi2FreeInstance`` only, never fmpy's ``freeInstance`` (which also unloads
  the shared library): unloading a pythonfmu binary while Python still holds
  objects it created (a traceback of an exception raised in the FMU) corrupts
  the heap at the next garbage collection.
* **fmi2Fatal**: after a fatal status FMI 2.0 allows no further call on the
  instance (not even ``fmi2FreeInstance``; pythonfmu has torn its slave down
  already): the instance is marked dead and :meth:`Slave.free` skips it.
* **The FMU's own reason**: pythonfmu forwards log messages only when logging
  is on, and it forwards them to the logger of the *last* instance created in
  the process, whichever FMU logged (measured: the OmniPlatform's "M_p must be
  > 0" arrived at the StabilityMonitor's callback). So every instance is
  created with logging on, restricted with ``fmi2SetDebugLogging`` to the
  warning/discard/error/fatal categories it declares (unless ``logging_on``
  asks for all), and each message is filed under the instance named in the
  callback's ``instanceName`` argument (:data:`LOG_ROUTES`). An FMU that
  declares no categories keeps ``logging_on`` as given (FMI 2.0 would turn on
  everything). :class:`~cosim.errors.FMUError` then quotes the last
  error-level message.
"""

from __future__ import annotations

import ctypes
from collections import deque
from typing import Any

from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2FMUstate,
)

from .errors import FMUError
from .system import FMUInfo, VariableInfo
from .values import CALL_SUFFIX, coerce_value, status_label

#: callback structs (and logger closures) of every instance ever created (module docstring)
KEEP_ALIVE: list = []
#: instance name -> the live Slave of that name whose log receives its messages
LOG_ROUTES: dict[str, Slave] = {}
#: log categories kept when full logging is off (the problem-level ones)
PROBLEM_WORDS = ("warning", "discard", "error", "fatal")

_libc = ctypes.CDLL(None)
_libc.calloc.restype = ctypes.c_void_p
_libc.calloc.argtypes = [ctypes.c_size_t, ctypes.c_size_t]
_libc.free.argtypes = [ctypes.c_void_p]


def _calloc(n, size):  # noqa: ANN001, ANN202
    return _libc.calloc(n, size)


def _free(ptr):  # noqa: ANN001, ANN202
    _libc.free(ptr)


def log_text(b: Any) -> str:
    """A logger callback's C string as text (pythonfmu may pass NULL, e.g. for the category)."""
    if b is None:
        return ""
    return b.decode("utf-8", "replace") if isinstance(b, bytes) else str(b)


def problem_categories(info: FMUInfo) -> list[str]:
    """The FMU's log categories kept when full logging is off (see ``PROBLEM_WORDS``)."""
    return [c for c in info.log_categories if any(w in c.lower() for w in PROBLEM_WORDS)]


class Slave:
    """One instantiated FMU with its log, raw FMI functions and step multiple.

    ``log`` holds the last ``log_size`` messages (all when ``None``) as
    ``(status, category, text)``. ``fn`` maps FMI function names to the raw
    ctypes functions (``slave.fn["fmi2DoStep"](slave.comp, t, h, 1)``) for the
    master's hot path; ``fmu`` is fmpy's ``FMU2Slave`` for everything else.
    """

    #: prefix of the FMI function names and the name part of the FMU state calls
    FMI = "fmi2"
    STATE = "FMUstate"
    STATE_TYPE = fmi2FMUstate
    FMU_CLASS: Any = FMU2Slave

    def __init__(self, name: str, info: FMUInfo, unzipdir: str, step_multiple: int = 1,
                 logging_on: bool = False, log_size: int | None = 50) -> None:
        self.open_fmu(name, info, unzipdir, step_multiple, log_size)
        cb = fmi2CallbackFunctions()
        logger = fmi2CallbackLoggerTYPE(self._logger)
        cb.logger = logger
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(_calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(_free)
        try:
            from fmpy.logging import addLoggerProxy

            addLoggerProxy(ctypes.byref(cb))
        except Exception:  # noqa: BLE001 - optional helper of fmpy
            pass
        KEEP_ALIVE.append((cb, logger, self._logger))
        LOG_ROUTES[name] = self
        problem_cats = problem_categories(info)
        self.fmu.instantiate(callbacks=cb, loggingOn=logging_on or bool(problem_cats))
        self.comp = self.fmu.component
        self.fn = self.fmu._functions
        if problem_cats and not logging_on:
            cats = (ctypes.c_char_p * len(problem_cats))(*[c.encode() for c in problem_cats])
            self.fn["fmi2SetDebugLogging"](self.comp, 1, len(problem_cats), cats)
        #: the raw ``fmi2DoStep(comp, t, h, noSetFMUStatePriorToCurrentPoint)``
        self.raw_do_step = self.fn["fmi2DoStep"]
        self.alive = True
        #: True while a multi-rate step runs past the current macro time: its
        #: outputs are then held (not read) until the macro time reaches its end
        self.busy = False

    def open_fmu(self, name: str, info: FMUInfo, unzipdir: str, step_multiple: int,
                 log_size: int | None) -> None:
        """Set the attributes every FMI version shares; ``fmu``: fmpy's (not instantiated)."""
        self.name = name
        self.info = info
        self.step_multiple = step_multiple
        self.log: deque[tuple[int, str, str]] = deque(maxlen=log_size)
        self.fmu = self.FMU_CLASS(guid=info.guid, unzipDirectory=unzipdir,
                                  modelIdentifier=info.model_identifier, instanceName=name)

    def _logger(self, env, instance, status, category, message) -> None:  # noqa: ANN001
        target = LOG_ROUTES.get(log_text(instance), self)
        target.log.append((int(status), log_text(category), log_text(message)))

    @property
    def messages(self) -> list[str]:
        """The log as ``"[status] text"`` lines."""
        return [f"[{status_label(s)}] {m}" for s, _, m in self.log]

    # ------------------------------------------------------------------ errors
    def error(self, call: str, message: str, *, variable: str | None = None,
              time: float | None = None, status: int | None = None) -> FMUError:
        """An :class:`FMUError` with this instance's log; marks the instance dead on fatal."""
        if status is not None and status >= 4:
            self.alive = False
        return FMUError(self.name, call, message, variable=variable, time=time, status=status,
                        log=self.messages)

    def check(self, call: str, status: int, time: float | None = None,
              variable: str | None = None) -> None:
        """Raise :meth:`error` unless ``status`` is ok or warning."""
        if status > 1:
            raise self.error(call, f"returned status {status} ({status_label(status)})",
                             variable=variable, time=time, status=status)

    # ------------------------------------------------------------------ FMI calls
    def setup_experiment(self, start_time: float, stop_time: float | None = None,
                         tolerance: float | None = None) -> None:
        s = self.fn["fmi2SetupExperiment"](
            self.comp, 1 if tolerance is not None else 0, float(tolerance or 0.0),
            float(start_time), 1 if stop_time is not None else 0, float(stop_time or 0.0))
        self.check("fmi2SetupExperiment", s, start_time)

    def enter_initialization(self, time: float | None = None) -> None:
        self.check("fmi2EnterInitializationMode",
                   self.fn["fmi2EnterInitializationMode"](self.comp), time)

    def exit_initialization(self, time: float | None = None) -> None:
        self.check("fmi2ExitInitializationMode",
                   self.fn["fmi2ExitInitializationMode"](self.comp), time)

    def type_suffix(self, type_name: str) -> str:
        """Type part of the get/set calls (``fmi2SetReal``); fmpy's methods use the same."""
        return CALL_SUFFIX.get(type_name, "String")

    def raw_function(self, call: str) -> Any:
        """The raw ctypes function ``call`` of this FMU's FMI version."""
        return self.fn[call]

    def set_value(self, var: VariableInfo, value: Any) -> None:
        """Set one variable (value converted to its type; errors name the variable)."""
        v = coerce_value(var.type, value)
        suffix = self.type_suffix(var.type)
        try:
            getattr(self.fmu, f"set{suffix}")([var.vr], [str(v) if suffix == "String" else v])
        except Exception as e:  # noqa: BLE001 - fmpy raises FMICallException
            raise self.error(f"{self.FMI}Set{suffix}", f"setting {v!r} failed: {e}",
                             variable=var.name, status=getattr(e, "status", None)) from e

    def get_value(self, var: VariableInfo) -> Any:
        """Get one variable (errors name the variable)."""
        suffix = self.type_suffix(var.type)
        try:
            return getattr(self.fmu, f"get{suffix}")([var.vr])[0]
        except Exception as e:  # noqa: BLE001 - fmpy raises FMICallException
            raise self.error(f"{self.FMI}Get{suffix}", f"failed: {e}", variable=var.name,
                             status=getattr(e, "status", None)) from e

    def do_step(self, t: float, h: float) -> int:
        """``fmi2DoStep(t, h)``; returns the raw fmi2Status (marks the instance dead on fatal)."""
        s = self.raw_do_step(self.comp, t, h, 1)
        if s >= 4:
            self.alive = False
        return s

    def get_state(self, time: float | None = None) -> Any:
        """``fmiXGetFMUstate`` into a new state handle."""
        st = self.STATE_TYPE()
        call = f"{self.FMI}Get{self.STATE}"
        self.check(call, self.raw_function(call)(self.comp, ctypes.byref(st)), time)
        return st

    def set_state(self, state: Any, time: float | None = None) -> None:
        call = f"{self.FMI}Set{self.STATE}"
        self.check(call, self.raw_function(call)(self.comp, state), time)

    def free_state(self, state: Any) -> None:
        self.raw_function(f"{self.FMI}Free{self.STATE}")(self.comp, ctypes.byref(state))

    def free(self) -> None:
        """``fmi2Terminate`` and ``fmi2FreeInstance`` (library stays loaded; module docstring)."""
        if not self.alive:
            return
        self.alive = False
        try:
            self.fmu.terminate()
        except Exception:  # noqa: BLE001 - best effort after an error
            pass
        try:
            self.fmu.fmi2FreeInstance(self.comp)
        except Exception:  # noqa: BLE001
            pass
