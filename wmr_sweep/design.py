"""Sweep designs: which parameter values each run gets.

A design is a list of :class:`Run` (a stable ``run_id`` and a parameter dict),
built once in the client before anything runs, so that every executor (serial,
process pool, Dask) runs exactly the same parameters.

- :func:`grid`: the Cartesian product of value lists (last name varies fastest).
- :func:`listed`: explicit rows.
- :func:`monte_carlo`: ``samples`` draws from per-parameter distributions with
  ``numpy.random.default_rng(seed)``; the draws are made in a fixed order
  (sample by sample, parameters in the order given), so a seed gives the same
  design on every machine and numpy version that keeps the PCG64 stream.
- ``tie``: copy a designed parameter into others (e.g. one mu_peak for the three
  wheels); tied copies are passed to the run but not stored as table columns.
- ``seed_parameter``: add an independent integer seed per run (from
  ``numpy.random.SeedSequence(seed).spawn``), for runs that draw random inputs
  themselves (random terrains).

:func:`from_spec` reads the same designs from a dict (a TOML ``[sweep]`` table).
"""

from __future__ import annotations

import itertools
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

Scalar = bool | int | float | str


class DesignError(ValueError):
    """A sweep design that cannot be built; the message names the key and the fix."""


#: the most runs a design may have (``WMR_MAX_RUNS`` raises it): the design is built in
#: memory before anything runs, and 10**9 rows would take gigabytes
DEFAULT_MAX_RUNS = 100_000
#: names the table uses for its own columns (a parameter may not take one)
RESERVED = ("run_id", "status", "error", "attempts", "wall_time_s", "cpu_time_s",
            "results_path")


def max_runs() -> int:
    """The largest design allowed: ``WMR_MAX_RUNS`` when set, else :data:`DEFAULT_MAX_RUNS`."""
    text = os.environ.get("WMR_MAX_RUNS", "").strip()
    if not text:
        return DEFAULT_MAX_RUNS
    try:
        value = int(float(text))
    except ValueError:
        raise DesignError(f"WMR_MAX_RUNS={text[:50]!r} is not a whole number") from None
    if value < 1:
        raise DesignError(f"WMR_MAX_RUNS={text[:50]!r} must be >= 1")
    return value


def _check_size(what: str, n: int) -> None:
    cap = max_runs()
    if n > cap:
        raise DesignError(f"{what}: {n} runs, more than the limit {cap} (set the environment "
                          "variable WMR_MAX_RUNS to raise it)")


def _check_names(names: Sequence[Any]) -> None:
    for n in names:
        if not isinstance(n, str) or not n.strip():
            raise DesignError(f"parameter name {n!r} must be a non-empty string")
        if n in RESERVED:
            raise DesignError(f"parameter {n!r} has the name of a table column; rename it "
                              f"(reserved: {', '.join(RESERVED)})")


def parse_value(text: str, exact: bool = False) -> bool | int | float | str:
    """A value written as text: int, float, ``true`` / ``false`` (any case), else the
    string itself without surrounding blanks (a command-line value). ``exact``: a table
    cell read back as written (only lowercase ``true`` / ``false``, blanks kept)."""
    if not exact:
        text = text.strip()
    low = text if exact else text.lower()
    if low in ("true", "false"):
        return low == "true"
    for conv in (int, float):
        try:
            return conv(text)
        except ValueError:
            pass
    return text


@dataclass(frozen=True)
class Run:
    """One run of a sweep: ``run_id`` (stable across executors and resumes) and parameters.

    ``extra`` holds tied copies that are passed to the run but not tabulated.
    """

    run_id: str
    params: dict[str, Scalar]
    extra: dict[str, Scalar] = field(default_factory=dict)

    @property
    def all_params(self) -> dict[str, Scalar]:
        return {**self.params, **self.extra}


def _ids(rows: Sequence[Mapping[str, Scalar]]) -> list[str]:
    width = max(4, len(str(max(len(rows) - 1, 0))))
    return [f"{k:0{width}d}" for k in range(len(rows))]


def _finish(rows: list[dict[str, Scalar]], tie: Mapping[str, Sequence[str]] | None,
            seed_parameter: str | None, seed: int | None) -> list[Run]:
    if not rows:
        raise DesignError("the design has no runs; give at least one value per parameter")
    if seed_parameter:
        if seed is None:
            raise DesignError(f"seed_parameter {seed_parameter!r} needs a design 'seed'")
        kids = np.random.SeedSequence(int(seed)).spawn(len(rows))
        for row, kid in zip(rows, kids, strict=True):
            row[seed_parameter] = int(kid.generate_state(1)[0])
    tie = dict(tie or {})
    for leader, followers in tie.items():
        if leader not in rows[0]:
            raise DesignError(f"tie: {leader!r} is not a designed parameter; "
                              f"designed: {sorted(rows[0])}")
        if isinstance(followers, str):
            raise DesignError(f"tie: {leader!r} needs a list of parameter names")
    return [Run(rid, row, {f: row[lead] for lead, fs in tie.items() for f in fs})
            for rid, row in zip(_ids(rows), rows, strict=True)]


def _scalar(name: str, v: Any) -> Scalar:
    if isinstance(v, np.generic):
        v = v.item()
    if not isinstance(v, bool | int | float | str):
        raise DesignError(f"parameter {name!r}: value {v!r} must be a number, bool or string")
    return v


def grid(axes: Mapping[str, Sequence[Any]], *, tie: Mapping[str, Sequence[str]] | None = None,
         seed_parameter: str | None = None, seed: int | None = None) -> list[Run]:
    """Cartesian product of ``axes`` (name -> values); the last name varies fastest."""
    if not axes:
        raise DesignError("grid: give at least one parameter with a list of values")
    for name, vals in axes.items():
        if isinstance(vals, str | bytes) or not isinstance(vals, Sequence) or not vals:
            raise DesignError(f"grid: {name!r} needs a non-empty list of values, got {vals!r}")
    names = list(axes)
    _check_names(names)
    _check_size("grid " + " x ".join(f"{n} ({len(axes[n])})" for n in names),
                math.prod(len(axes[n]) for n in names))
    rows = [{n: _scalar(n, v) for n, v in zip(names, combo, strict=True)}
            for combo in itertools.product(*(axes[n] for n in names))]
    return _finish(rows, tie, seed_parameter, seed)


def listed(rows: Sequence[Mapping[str, Any]], *, tie: Mapping[str, Sequence[str]] | None = None,
           seed_parameter: str | None = None, seed: int | None = None) -> list[Run]:
    """Explicit rows (each a name -> value mapping, all with the same names)."""
    _check_size("list", len(rows))
    if any(not isinstance(r, Mapping) for r in rows):
        raise DesignError("list: every row must be a table of name = value")
    rows = [dict(r) for r in rows]
    if rows:
        _check_names(list(rows[0]))
    if rows and any(set(r) != set(rows[0]) for r in rows):
        raise DesignError("list: every row needs the same parameter names")
    return _finish([{n: _scalar(n, v) for n, v in r.items()} for r in rows], tie,
                   seed_parameter, seed)


_DISTRIBUTIONS = ("uniform", "loguniform", "normal", "choice", "integers")


def _check_distribution(name: str, dist: Any) -> None:
    """Refuse a distribution numpy would choke on, naming the parameter (before drawing)."""
    if not isinstance(dist, Mapping) or len(dist) != 1 or next(iter(dist)) not in _DISTRIBUTIONS:
        raise DesignError(f"random: {name!r} needs one of {{uniform = [lo, hi]}}, "
                          f"{{loguniform = [lo, hi]}}, {{normal = [mean, sd]}}, "
                          f"{{integers = [lo, hi]}} (hi excluded) or {{choice = [...]}}; "
                          f"got {str(dist)[:200]}")
    kind, arg = next(iter(dist.items()))
    if kind == "choice":
        if isinstance(arg, str | bytes) or not isinstance(arg, Sequence) or not arg:
            raise DesignError(f"random: {name!r} choice needs a non-empty list of values")
        for v in arg:
            _scalar(name, v)
        return
    if isinstance(arg, str | bytes) or not isinstance(arg, Sequence) or len(arg) != 2 or \
            not all(isinstance(x, int | float) and not isinstance(x, bool) for x in arg):
        raise DesignError(f"random: {name!r} {kind} needs two numbers [A, B], got "
                          f"{str(arg)[:200]}")
    a, b = (float(x) for x in arg)
    if not (math.isfinite(a) and math.isfinite(b)):
        raise DesignError(f"random: {name!r} {kind} bounds must be finite, got [{a}, {b}]")
    if kind == "normal" and b < 0:
        raise DesignError(f"random: {name!r} normal = [mean, sd] needs sd >= 0, got sd = {b}")
    if kind in ("uniform", "loguniform") and not a <= b:
        raise DesignError(f"random: {name!r} {kind} = [lo, hi] needs lo <= hi, got [{a}, {b}]")
    if kind == "loguniform" and a <= 0:
        raise DesignError(f"random: {name!r} loguniform bounds must be > 0, got [{a}, {b}]")
    if kind == "integers" and not (a == int(a) and b == int(b) and a < b):
        raise DesignError(f"random: {name!r} integers = [lo, hi] needs whole numbers with "
                          f"lo < hi (hi excluded), got [{a}, {b}]")


def _draw(rng: np.random.Generator, name: str, dist: Mapping[str, Any]) -> Scalar:
    kind, arg = next(iter(dist.items()))
    if kind == "choice":
        return _scalar(name, arg[int(rng.integers(len(arg)))])
    a, b = (float(x) for x in arg)
    if kind == "uniform":
        return float(rng.uniform(a, b))
    if kind == "loguniform":
        return float(math.exp(rng.uniform(math.log(a), math.log(b))))
    if kind == "integers":
        return int(rng.integers(int(a), int(b)))
    return float(rng.normal(a, b))


def monte_carlo(distributions: Mapping[str, Mapping[str, Any]], samples: int, seed: int, *,
                fixed: Mapping[str, Any] | None = None,
                tie: Mapping[str, Sequence[str]] | None = None,
                seed_parameter: str | None = None) -> list[Run]:
    """``samples`` seeded draws; ``fixed`` values are added to every row."""
    if isinstance(samples, bool) or not isinstance(samples, int | np.integer):
        raise DesignError(f"random: samples = {str(samples)[:50]} must be a whole number >= 1")
    if int(samples) < 1:
        raise DesignError(f"random: samples must be >= 1, got {samples!r}")
    _check_size(f"random: samples = {int(samples)}", int(samples))
    if not isinstance(distributions, Mapping) or not distributions:
        raise DesignError("random: give at least one parameter with a distribution")
    _check_names([*distributions, *(fixed or {})])
    for n, d in distributions.items():
        _check_distribution(n, d)
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise DesignError(f"random: seed = {str(seed)[:50]} must be a whole number >= 0")
    rng = np.random.default_rng(int(seed))
    rows = []
    for _ in range(int(samples)):
        row = {n: _draw(rng, n, d) for n, d in distributions.items()}
        row.update({n: _scalar(n, v) for n, v in (fixed or {}).items()})
        rows.append(row)
    return _finish(rows, tie, seed_parameter, seed)


def tied_list(names: Sequence[str], values: Sequence[Any]) -> list[Run]:
    """Every value set on all ``names`` (the scenario format ``parameters`` + ``values``)."""
    names = list(names)
    if not names or not values:
        raise DesignError("sweep needs 'parameters' (non-empty list) and 'values' (non-empty list)")
    return listed([{names[0]: v} for v in values], tie={names[0]: names[1:]})


_SPEC_KEYS = {"grid", "list", "random", "samples", "seed", "fixed", "tie", "seed_parameter",
              "parameters", "values"}


def from_spec(spec: Mapping[str, Any]) -> list[Run]:
    """A design from a dict (TOML ``[sweep]``): exactly one of

    - ``parameters = [names]`` + ``values = [...]`` (each value on all names),
    - ``grid = {name = [values], ...}``,
    - ``list = [{name = value, ...}, ...]``,
    - ``random = {name = {uniform = [lo, hi]}, ...}`` + ``samples`` + ``seed`` (+ ``fixed``),

    with optional ``tie = {name = [other names]}``, ``seed_parameter`` and ``seed``.
    """
    unknown = set(spec) - _SPEC_KEYS
    if unknown:
        raise DesignError(f"unknown sweep key(s) {sorted(unknown)}; known {sorted(_SPEC_KEYS)}")
    kinds = [k for k in ("grid", "list", "random", "values") if k in spec]
    if len(kinds) != 1:
        raise DesignError("a sweep needs exactly one of 'grid', 'list', 'random' or "
                          f"'parameters' + 'values'; got {kinds or 'none'}")
    tie, sp, seed = spec.get("tie"), spec.get("seed_parameter"), spec.get("seed")
    if kinds[0] == "values":
        if tie or sp:
            raise DesignError("'parameters' + 'values' already ties the names; use 'grid' "
                              "or 'list' for 'tie' / 'seed_parameter'")
        return tied_list(spec.get("parameters") or [], spec["values"])
    if kinds[0] == "grid":
        return grid(spec["grid"], tie=tie, seed_parameter=sp, seed=seed)
    if kinds[0] == "list":
        return listed(spec["list"], tie=tie, seed_parameter=sp, seed=seed)
    if "samples" not in spec or seed is None:
        raise DesignError("random: needs 'samples' (number of runs) and 'seed' (integer)")
    return monte_carlo(spec["random"], spec["samples"], seed, fixed=spec.get("fixed"), tie=tie,
                       seed_parameter=sp)
