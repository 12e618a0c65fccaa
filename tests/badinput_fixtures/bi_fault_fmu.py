"""Fault-injection FMU ``BadInputFault`` (test aid, not a model).

``y = k*u + b`` (feedthrough, so two instances make an algebraic loop),
``x`` integrates ``u`` (a state), ``z = x`` is meant to be recorded only,
``event`` is 1.0 from ``event_time`` on. From ``fail_time`` on (t + h >
fail_time), ``mode`` injects a fault:

| mode | fault |
|---|---|
| 0 | none |
| 1 | ``do_step`` logs an error message and raises |
| 2 | ``do_step`` returns False (refuses the step) |
| 3 | ``z`` becomes NaN (an output that is only recorded) |
| 4 | ``y`` becomes NaN (a connected output) |
| 5 | ``exit_initialization_mode`` logs "k must be nonzero" and raises (when k == 0) |
| 6 | ``y`` is NaN while ``u`` > ``u_limit`` (NaN inside an algebraic loop) |

``step_delay`` (s) sleeps in every ``do_step`` (for the interrupt test).
"""

import math
import time

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real
from pythonfmu.enums import Fmi2Status


class BadInputFault(Fmi2Slave):
    author = "wmr-fmi tests"
    description = "fault injection for the bad-input tests"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.k = 1.0
        self.b = 0.0
        self.mode = 0
        self.fail_time = -1.0
        self.event_time = -1.0
        self.step_delay = 0.0
        self.u_limit = 1e300
        self.u = 0.0
        self.x = 0.0
        self.t = 0.0
        self.failing = False
        par = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable)
        for name in ("k", "b", "fail_time", "event_time", "step_delay", "u_limit"):
            self.register_variable(Real(name, **par))
        self.register_variable(Integer("mode", **par))
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output, getter=self._y))
        self.register_variable(Real("x", causality=Fmi2Causality.output))
        self.register_variable(Real("z", causality=Fmi2Causality.output, getter=self._z))
        self.register_variable(Real("event", causality=Fmi2Causality.output, getter=self._event))

    def _y(self):
        if self.mode == 4 and self.failing:
            return float("nan")
        if self.mode == 6 and self.u > self.u_limit:
            return float("nan")
        return self.k * self.u + self.b

    def _z(self):
        return float("nan") if self.mode == 3 and self.failing else self.x

    def _event(self):
        return 1.0 if 0.0 <= self.event_time <= self.t + 1e-12 else 0.0

    def exit_initialization_mode(self):
        if self.mode == 5 and self.k == 0.0:
            self.log("BadInputFault: k must be nonzero (got 0)", Fmi2Status.error)
            raise ValueError("k must be nonzero")

    def do_step(self, current_time, step_size):
        if self.step_delay > 0.0:
            time.sleep(self.step_delay)
        if self.fail_time >= 0.0 and current_time + step_size > self.fail_time + 1e-12:
            if self.mode == 1:
                self.log(f"BadInputFault: injected exception at t = {current_time!r}",
                         Fmi2Status.error)
                raise RuntimeError("injected exception")
            if self.mode == 2:
                self.log("BadInputFault: step refused", Fmi2Status.error)
                return False
            self.failing = True
        self.x += self.u * step_size
        self.t = current_time + step_size
        return math.isfinite(self.x)
