"""Typed errors of the co-simulation master.

Every error carries its context as attributes (instance, FMI call, variable,
simulation time) and repeats it in the message, so that a failed run says
where it failed without a debugger. Validation collects every problem of a
system before raising one :class:`SystemValidationError`.
"""

from __future__ import annotations

from dataclasses import dataclass


def shorten(text: str, word: int = 200, total: int = 2000) -> str:
    """``text`` with every run of more than ``word`` non-blank characters cut (a value
    echoed back from a file: a 2 MB string) and the whole cut to ``total`` characters."""
    parts = []
    for tok in str(text).split(" "):
        parts.append(tok if len(tok) <= word else f"{tok[:word]}...({len(tok)} characters)")
    out = " ".join(parts)
    return out if len(out) <= total else f"{out[:total]}...(cut at {total} characters)"


class CosimError(Exception):
    """Base class of all errors raised by :mod:`cosim`."""


class CosimWarning(UserWarning):
    """Warnings of the master (e.g. an unconnected input that keeps its start value)."""


@dataclass(frozen=True)
class Problem:
    """One problem found while validating a system.

    ``kind`` is one of ``unknown-instance``, ``unknown-variable``, ``causality``,
    ``type``, ``unit``, ``driven-twice``, ``parameter``, ``fmu``, ``option``,
    ``unknown-connector`` (a system connector).
    ``where`` names the offending connection, instance or variable.
    """

    kind: str
    where: str
    message: str

    def __str__(self) -> str:
        return f"[{self.kind}] {self.where}: {self.message}"


class SystemValidationError(CosimError, ValueError):
    """A system has one or more problems; ``problems`` lists all of them."""

    def __init__(self, problems: list[Problem]) -> None:
        self.problems = list(problems)
        lines = "; ".join(str(p) for p in self.problems)
        super().__init__(f"system is invalid ({len(self.problems)} problem(s)): {lines}")


class SSPError(CosimError, ValueError):
    """An SSP archive or SSD file cannot be read or written."""


class ScenarioError(CosimError, ValueError):
    """A scenario file or command-line option is malformed or names unknown things."""


class FMUError(CosimError, RuntimeError):
    """An FMU call failed, raised, or produced a non-finite output.

    Attributes: ``instance``, ``call`` (FMI function name), ``variable`` (or
    None), ``time`` (communication point in s, or None), ``status`` (FMI status
    code or None), ``log`` (the instance's last log messages).
    """

    def __init__(
        self,
        instance: str,
        call: str,
        message: str,
        *,
        variable: str | None = None,
        time: float | None = None,
        status: int | None = None,
        log: list[str] | None = None,
    ) -> None:
        self.instance = instance
        self.call = call
        self.variable = variable
        self.time = time
        self.status = status
        self.log = list(log or [])
        where = f"instance {instance!r}, {call}"
        if variable is not None:
            where += f", variable {variable!r}"
        if time is not None:
            where += f", t = {time:.9g} s"
        msg = f"{where}: {message}"
        reason = fmu_reason(self.log)
        if reason:
            msg += f"; the FMU logged: {reason}"
        super().__init__(msg)


def fmu_reason(log: list[str]) -> str | None:
    """The FMU's own explanation: its last error-level log message (one line).

    Log entries are ``"[status] text"``; pythonfmu adds a generic
    ``"Fatal py exception encountered: ..."`` after the FMU's own message,
    which says nothing about the cause and is skipped when a better one exists."""
    best = None
    for entry in log:
        if not entry.startswith(("[error]", "[fatal]")):
            continue
        text = entry.split("] ", 1)[-1]
        generic = text.startswith("Fatal py exception encountered")
        if best is None or not generic:
            best = text
    if best is None:
        return None
    return " ".join(best.split())


class RunInterrupted(CosimError):
    """The user interrupted a run (Ctrl-C); it stopped at a step boundary at ``time``."""

    def __init__(self, time: float, how: str) -> None:
        self.time = time
        super().__init__(f"interrupted ({how}) at t = {time:.9g} s; the rows recorded up to "
                         "then are kept")


class AlgebraicLoopError(CosimError, RuntimeError):
    """An algebraic loop did not converge.

    ``variables`` names the torn inputs, ``time`` the communication point (s),
    ``residual`` the largest scaled residual reached.
    """

    def __init__(self, variables: list[str], time: float, residual: float, detail: str) -> None:
        self.variables = list(variables)
        self.time = time
        self.residual = residual
        super().__init__(
            f"algebraic loop over {', '.join(self.variables)} did not converge at "
            f"t = {time:.9g} s (scaled residual {residual:.3g}): {detail}"
        )


class StepSizeError(CosimError, RuntimeError):
    """The adaptive step size fell below its minimum."""
