"""Checks of a resolved system before it runs, registered by the application.

The master knows no robots, so it cannot tell that a String parameter names a
file the FMU will read. An application registers a check
(``check(resolved) -> None``, raising :class:`cosim.errors.ScenarioError`
naming the instance, the parameter and the problem); :func:`run_checks` runs
every registered check after validation and before any FMU is loaded, so a
value the FMU would refuse at initialization is invalid input (exit status 2)
found before the run, not a failed run. (``wmr_apps.checks`` registers the
robots' ``terrain`` files.)
"""

from __future__ import annotations

from collections.abc import Callable

from .system import ResolvedSystem

Check = Callable[[ResolvedSystem], None]

_CHECKS: dict[str, Check] = {}


def register_check(name: str, check: Check) -> None:
    """Register ``check`` under ``name`` (again under the same name: replaced)."""
    _CHECKS[name] = check


def run_checks(resolved: ResolvedSystem) -> None:
    """Run every registered check on ``resolved`` (the first problem raises)."""
    for check in _CHECKS.values():
        check(resolved)
