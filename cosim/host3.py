"""The FMU host for FMI 3.0 co-simulation FMUs, over fmpy's ``FMU3Slave``.

:class:`Slave3` has the interface of the FMI 2.0 host :class:`cosim.host.Slave`
(``fn``, ``raw_do_step``, ``set_value``/``get_value``, state, ``free``), so
the master runs FMI 3.0 instances unchanged; :func:`cosim.host.make_slave`
picks the host from the model description's ``fmiVersion``. What differs:

* ``fn`` maps the FMI 2.0 call names the master uses (``fmi2GetReal`` ...) to
  the FMI 3.0 functions of the same meaning: Float64 for Real, Int32 for
  Integer (both take the element count twice in FMI 3.0), Boolean through a
  ``bool`` buffer (an FMI 3.0 Boolean is a C ``bool``, FMI 2.0's an ``int``);
  errors name the FMI 3.0 function.
* ``raw_do_step(comp, t, h, no_set_prior)`` calls ``fmi3DoStep`` with its
  four result pointers and returns the status; the instances are created
  without early return and event mode, and a requested
  ``terminateSimulation`` is kept in :attr:`Slave3.terminate_requested`.
* The start and stop time go to ``fmi3EnterInitializationMode``
  (FMI 3.0 has no setupExperiment).
* Log messages come through the instance's own callback (FMI 3.0 passes no
  instance name) with the same problem-level filter as FMI 2.0.

Only the types our master exchanges are supported: Float64, Int32, Boolean,
String (:func:`cosim.system` refuses an FMU with others).
"""

from __future__ import annotations

import ctypes
from typing import Any

from fmpy.fmi3 import FMU3Slave, fmi3Boolean, fmi3Float64, fmi3FMUState

from .host import KEEP_ALIVE, Slave, log_text, problem_categories
from .system import FMUInfo
from .values import INT_TYPES


def make_slave(name: str, info: FMUInfo, unzipdir: str, step_multiple: int = 1,
               logging_on: bool = False, log_size: int | None = 50) -> Slave:
    """The host of ``info``'s FMI version: :class:`cosim.host.Slave` (FMI 2.0) or
    :class:`Slave3` (FMI 3.0, same interface)."""
    if info.fmi_version.startswith("3"):
        return Slave3(name, info, unzipdir, step_multiple, logging_on, log_size)
    return Slave(name, info, unzipdir, step_multiple, logging_on, log_size)

#: FMI 2.0 call name (what the master asks for) -> the FMI 3.0 function used
FMI3_CALLS = {
    "fmi2GetReal": "fmi3GetFloat64", "fmi2SetReal": "fmi3SetFloat64",
    "fmi2GetInteger": "fmi3GetInt32", "fmi2SetInteger": "fmi3SetInt32",
    "fmi2GetBoolean": "fmi3GetBoolean", "fmi2SetBoolean": "fmi3SetBoolean",
    "fmi2DoStep": "fmi3DoStep", "fmi2EnterInitializationMode": "fmi3EnterInitializationMode",
    "fmi2ExitInitializationMode": "fmi3ExitInitializationMode",
    "fmi2GetFMUstate": "fmi3GetFMUState", "fmi2SetFMUstate": "fmi3SetFMUState",
    "fmi2Instantiate": "fmi3InstantiateCoSimulation",
}


def _counted(f):  # noqa: ANN001, ANN202 - fmi3Get/SetX(instance, vr, nvr, values, nValues)
    return lambda comp, vr, n, buf: f(comp, vr, n, buf, n)


def _boolean(f, get: bool):  # noqa: ANN001, ANN202 - through a C bool buffer
    def call(comp, vr, n, buf):  # noqa: ANN001, ANN202
        tmp = (fmi3Boolean * n)()
        if not get:
            for k in range(n):
                tmp[k] = bool(buf[k])
        s = f(comp, vr, n, tmp, n)
        if get:
            for k in range(n):
                buf[k] = int(tmp[k])
        return s
    return call


class Slave3(Slave):
    """One instantiated FMI 3.0 co-simulation FMU (see the module docstring)."""

    FMI = "fmi3"
    STATE = "FMUState"
    STATE_TYPE = fmi3FMUState
    FMU_CLASS = FMU3Slave

    def __init__(self, name: str, info: FMUInfo, unzipdir: str, step_multiple: int = 1,
                 logging_on: bool = False, log_size: int | None = 50) -> None:
        self.open_fmu(name, info, unzipdir, step_multiple, log_size)
        self._start: tuple[float, float | None, float | None] = (0.0, None, None)
        problem_cats = problem_categories(info)
        self.fmu.instantiate(loggingOn=logging_on or bool(problem_cats),
                             logMessage=self._logger3)
        KEEP_ALIVE.append((self.fmu.logMessage, self._logger3))
        self.comp = self.fmu.component
        raw = self.fmu._functions
        if problem_cats and not logging_on:
            cats = (ctypes.c_char_p * len(problem_cats))(*[c.encode() for c in problem_cats])
            raw["fmi3SetDebugLogging"](self.comp, True, len(problem_cats), cats)
        self.fn = {
            "fmi2GetReal": _counted(raw["fmi3GetFloat64"]),
            "fmi2SetReal": _counted(raw["fmi3SetFloat64"]),
            "fmi2GetInteger": _counted(raw["fmi3GetInt32"]),
            "fmi2SetInteger": _counted(raw["fmi3SetInt32"]),
            "fmi2GetBoolean": _boolean(raw["fmi3GetBoolean"], get=True),
            "fmi2SetBoolean": _boolean(raw["fmi3SetBoolean"], get=False),
        }
        self._raw = raw
        self._flags = [fmi3Boolean(), fmi3Boolean(), fmi3Boolean(), fmi3Float64()]
        self._flag_refs = [ctypes.byref(f) for f in self._flags]
        #: the FMU asked to terminate the simulation in its last fmi3DoStep
        self.terminate_requested = False
        self.raw_do_step = self._do_step3
        self.alive = True
        self.busy = False

    def _logger3(self, env, status, category, message) -> None:  # noqa: ANN001
        self.log.append((int(status), log_text(category), log_text(message)))

    def _do_step3(self, comp, t: float, h: float, no_set_prior: int) -> int:  # noqa: ANN001
        s = self._raw["fmi3DoStep"](comp, t, h, bool(no_set_prior), *self._flag_refs)
        self.terminate_requested = bool(self._flags[1].value)
        return s

    # ------------------------------------------------------------------ errors
    def error(self, call: str, message: str, **kw: Any):  # noqa: ANN201 - FMUError
        return super().error(FMI3_CALLS.get(call, call), message, **kw)

    # ------------------------------------------------------------------ FMI calls
    def setup_experiment(self, start_time: float, stop_time: float | None = None,
                         tolerance: float | None = None) -> None:
        self._start = (float(start_time), stop_time, tolerance)

    def enter_initialization(self, time: float | None = None) -> None:
        start, stop, tol = self._start
        s = self._raw["fmi3EnterInitializationMode"](
            self.comp, tol is not None, float(tol or 0.0), start, stop is not None,
            float(stop or 0.0))
        self.check("fmi3EnterInitializationMode", s, time)

    def exit_initialization(self, time: float | None = None) -> None:
        self.check("fmi3ExitInitializationMode",
                   self._raw["fmi3ExitInitializationMode"](self.comp), time)

    def type_suffix(self, type_name: str) -> str:
        return {"Real": "Float64", "Boolean": "Boolean"}.get(
            type_name, "Int32" if type_name in INT_TYPES else "String")

    def raw_function(self, call: str) -> Any:
        return self._raw[call]

    def free(self) -> None:
        """``fmi3Terminate`` and ``fmi3FreeInstance`` (library stays loaded, as for FMI 2.0)."""
        if not self.alive:
            return
        self.alive = False
        for call in (lambda: self._raw["fmi3Terminate"](self.comp),
                     lambda: self._raw["fmi3FreeInstance"](self.comp)):
            try:
                call()
            except Exception:  # noqa: BLE001 - best effort after an error
                pass


__all__ = ["FMI3_CALLS", "Slave3"]
