"""``wmr-cases sweep``: any case over a grid, list or Monte Carlo design (the sweep engine).

    wmr-cases sweep NAME --out DIR [--set KEY=VALUE ...] --grid KEY=V1,V2 ... \\
        [--random KEY=uniform:A:B --samples N --seed S] [--executor/--scheduler/--dask ...]

Each run is ``wmr-cases run NAME`` into ``DIR/runs/<run_id>/`` (its plots and
``summary.json``) with the designed values on top of ``--set``; the scalar
entries of its summary are the row's metrics in ``DIR/sweep.parquet`` (or
``.csv``). See :mod:`wmr_sweep` for the executors, retries, timeouts and resume.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from wmr_apps.cases.registry import coerce_params, get_case
from wmr_apps.cases.runner import check_terrain, run_case
from wmr_sweep import DesignError, SweepError, run_sweep
from wmr_sweep.cli import (
    add_design_arguments,
    add_executor_arguments,
    design_from_args,
    sweep_options,
)

_NOT_METRICS = ("case", "params", "status", "error", "wall_time_s", "plots", "partial")


def _text(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, list | tuple):
        return ",".join(repr(float(x)) for x in v)
    return repr(v) if isinstance(v, float) else str(v)


@dataclass(frozen=True)
class CaseModel:
    """A sweep model that runs case ``name`` with ``base`` overrides (strings, as ``--set``).

    Picklable, so it runs in pool processes and on Dask workers. A case that
    fails raises (the engine records the row as failed with the error).
    """

    name: str
    base: Mapping[str, str] = field(default_factory=dict)

    def overrides(self, params: Mapping[str, Any]) -> dict[str, str]:
        return {**self.base, **{k: _text(v) for k, v in params.items()}}

    def check(self, params: Mapping[str, Any]) -> dict[str, Any]:
        """The run's parameters; KeyError/ValueError (naming the key) before anything runs."""
        return coerce_params(get_case(self.name), self.overrides(params))

    def __call__(self, params: dict[str, Any], run_dir: Path) -> dict[str, Any]:
        summary = run_case(self.name, run_dir, self.overrides(params))
        return {k: v for k, v in summary.items() if k not in _NOT_METRICS}


def run_case_sweep(name: str, runs: list, out: Path, base: Mapping[str, str] | None = None,
                   **sweep_kw: Any):
    """Check every run's parameters, then run the sweep; returns the SweepResult."""
    model = CaseModel(name, dict(base or {}))
    terrains = set()
    for run in runs:
        params = model.check(run.all_params)
        terrains.add(params.get("terrain"))
    for spec in terrains:  # a bad terrain file is invalid input, before anything runs
        check_terrain({"terrain": spec})
    return run_sweep(model, runs, out, description=name,
                     context={"case": name, "set": dict(model.base)}, **sweep_kw)


def add_parser(sub: Any) -> None:
    p = sub.add_parser("sweep", help="run one case over a grid / list / Monte Carlo design")
    p.add_argument("name")
    p.add_argument("--out", type=Path, required=True, help="sweep folder (table + runs/)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="fixed value for every run")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_design_arguments(p)
    add_executor_arguments(p)


def cmd_sweep(args: argparse.Namespace, base: Mapping[str, str]) -> int:
    """Exit 0 when every run is ok, 1 when some failed (rows say why), 2 on bad input."""
    try:
        runs = design_from_args(args)
        opts = sweep_options(args)
        res = run_case_sweep(args.name, runs, args.out, base, progress=not args.no_progress,
                             **opts)
    except (KeyError, ValueError, DesignError, SweepError) as exc:
        print(f"error: {exc.args[0] if exc.args else exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"error: sweep interrupted (Ctrl-C); the unfinished runs are marked "
              f"'interrupted' in {args.out}; --resume runs them", file=sys.stderr)
        return 130
    except RuntimeError as exc:  # the executor failed (a lost Dask scheduler)
        print(f"error: sweep stopped: {exc}", file=sys.stderr)
        return 1
    print(f"{res.n_ok} ok, {res.n_failed} failed, {res.n_skipped} already done -> {res.table}")
    for r in res.rows:
        if r["status"] != "ok":
            print(f"  run {r['run_id']} failed: {r['error']}", file=sys.stderr)
    return 0 if res.n_failed == 0 else 1
