"""Registry of the monolithic reference cases run by ``wmr-cases``.

A case is a function ``run(out_dir, params) -> summary`` that writes its plots
into ``out_dir`` and returns a JSON-serialisable dict of metrics. Cases are
registered with :func:`register` in the topic modules, which import this module
(``from wmr_apps.cases.registry import register``); the package
(:mod:`wmr_apps.cases`) imports every topic module, so importing anything of it
registers every case. ``params`` always holds every key of the case's
``defaults`` (overridden by ``--set key=value``), converted to the type of the
default.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from wmr_apps.cases.limits import check_params

CaseFn = Callable[[Path, Mapping[str, Any]], dict[str, Any]]

_REGISTRY: dict[str, Case] = {}


@dataclass(frozen=True)
class Case:
    """One runnable reference case."""

    name: str
    description: str
    run: CaseFn
    defaults: Mapping[str, Any] = field(default_factory=dict)


def register(name: str, description: str, defaults: Mapping[str, Any] | None = None):
    """Decorator: register ``fn`` as case ``name`` with settable ``defaults``."""

    def deco(fn: CaseFn) -> CaseFn:
        if name in _REGISTRY:
            raise ValueError(f"case {name!r} registered twice")
        _REGISTRY[name] = Case(name, description, fn, dict(defaults or {}))
        return fn

    return deco


def all_cases() -> dict[str, Case]:
    """The registered cases by name (every topic module's, once :mod:`wmr_apps.cases`
    is imported: it imports them all)."""
    return dict(sorted(_REGISTRY.items()))


def get_case(name: str) -> Case:
    """Return the case called ``name`` or raise ``KeyError`` listing the known names."""
    cases = all_cases()
    if name not in cases:
        raise KeyError(f"unknown case {name!r}; known cases: {', '.join(cases)}")
    return cases[name]


def _cut(text: str, n: int = 200) -> str:
    """``text``, cut to ``n`` characters (a value echoed in an error message)."""
    return text if len(text) <= n else f"{text[:n]}... ({len(text)} characters)"


def coerce_params(case: Case, overrides: Mapping[str, str]) -> dict[str, Any]:
    """Merge string ``overrides`` into ``case.defaults``, converting to each default's type.

    Unknown keys raise ``KeyError`` naming the allowed keys; values that do not
    parse, and values outside their physical range
    (:func:`wmr_apps.cases.limits.check_params`), raise ``ValueError`` naming
    the key and what is expected.
    """
    params: dict[str, Any] = dict(case.defaults)
    for key, text in overrides.items():
        if key not in case.defaults:
            allowed = ", ".join(case.defaults) or "(none)"
            raise KeyError(f"case {case.name!r} has no parameter {key!r}; allowed: {allowed}")
        default = case.defaults[key]
        try:
            if isinstance(default, bool):
                low = text.strip().lower()
                if low not in ("true", "false", "1", "0"):
                    raise ValueError(text)
                params[key] = low in ("true", "1")
            elif isinstance(default, int):
                params[key] = int(text)
            elif isinstance(default, float):
                params[key] = float(text)
            elif isinstance(default, list | tuple):
                params[key] = [float(p) for p in text.split(",") if p.strip()]
            else:
                params[key] = text
        except ValueError as exc:
            raise ValueError(
                f"--set {key}={_cut(text)!r}: expected {type(default).__name__} like "
                f"{default!r}"
            ) from exc
    check_params(case.name, params)
    return params
