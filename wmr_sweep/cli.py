"""Command-line pieces shared by ``wmr-cosim`` and ``wmr-cases``: executor and design options.

Executor options (:func:`add_executor_arguments`, :func:`executor_from_args`)::

    --executor {serial,process,dask}   default process (a local process pool)
    --workers N                        pool processes / LocalCluster workers (default: CPUs)
    --scheduler ADDRESS                Dask: run on an existing cluster (implies dask)
    --dask local                       Dask: start a LocalCluster of --workers processes
    --retries N                        resubmissions of a run whose worker died (default 2)
    --timeout SECONDS                  per-run timeout (default none)
    --resume                           skip the runs already in the sweep table
    --rerun-failed                     with --resume: run the failed rows again
    --overwrite                        replace the table of an earlier sweep in --out
                                       (without --resume or --overwrite it is refused)
    --table {auto,parquet,csv}         table format (auto: Parquet when pyarrow is there)

Design options (:func:`add_design_arguments`, :func:`design_from_args`)::

    --grid NAME=V1,V2,...              repeatable: Cartesian product
    --random NAME=DIST:A:B             repeatable: uniform, loguniform, normal, integers
    --samples N --seed S               Monte Carlo size and seed
    --tie NAME=OTHER1,OTHER2           copy a designed value into other parameters
    --seed-parameter NAME              add an independent integer seed per run
    --design FILE.toml                 a [sweep] table (see wmr_sweep.design.from_spec)
"""

from __future__ import annotations

import argparse
import math
import tomllib
from pathlib import Path
from typing import Any

from .design import DesignError, Run, from_spec, parse_value
from .executors import DaskExecutor, ProcessExecutor, SerialExecutor
from .probe import probe_scheduler


def add_executor_arguments(p: argparse.ArgumentParser, *, workers: bool = True) -> None:
    g = p.add_argument_group("sweep execution")
    g.add_argument("--executor", choices=("serial", "process", "dask"),
                   help="where runs execute (default: process pool; dask with --scheduler/--dask)")
    if workers:
        g.add_argument("--workers", type=int, metavar="N",
                       help="processes in the pool or LocalCluster workers (default: CPUs)")
    g.add_argument("--scheduler", metavar="ADDRESS",
                   help="Dask scheduler of an existing cluster, e.g. tcp://host:8786")
    g.add_argument("--dask", choices=("local",), help="'local': start a Dask LocalCluster")
    g.add_argument("--retries", type=int, metavar="N",
                   help="resubmit a run whose worker died up to N times (default 2)")
    g.add_argument("--timeout", type=float, metavar="SECONDS", help="per-run timeout")
    g.add_argument("--resume", action="store_true",
                   help="skip the runs already in the sweep table of --out")
    g.add_argument("--rerun-failed", action="store_true",
                   help="with --resume, run the failed rows again")
    g.add_argument("--overwrite", action="store_true",
                   help="replace the table of an earlier sweep in --out (refused otherwise)")
    g.add_argument("--table", choices=("auto", "parquet", "csv"),
                   help="sweep table format (default auto: Parquet when pyarrow is installed)")


def make_executor(kind: str | None = None, *, workers: int | None = None,
                  scheduler: str | None = None, dask_local: bool = False,
                  retries: int | None = None) -> Any:
    """An executor from option values (see module docstring); raises ValueError on a clash."""
    retries = 2 if retries is None else int(retries)
    if workers is not None and int(workers) < 1:
        raise ValueError(f"--workers {workers}: give a number of processes >= 1")
    workers = int(workers) if workers else None
    if scheduler and dask_local:
        raise ValueError("give either --scheduler ADDRESS or --dask local, not both")
    if scheduler or dask_local or kind == "dask":
        if kind not in (None, "dask"):
            raise ValueError(f"--executor {kind} clashes with --scheduler/--dask (Dask)")
        if not (scheduler or dask_local):
            raise ValueError("--executor dask needs --scheduler ADDRESS or --dask local")
        if scheduler:
            probe_scheduler(scheduler)  # nothing listening, not Dask: refused at once
        return DaskExecutor(scheduler or None, local=dask_local, workers=workers,
                            retries=retries)
    if kind == "serial":
        return SerialExecutor()
    return ProcessExecutor(workers, retries=retries)


def executor_from_args(args: argparse.Namespace) -> Any:
    return make_executor(args.executor, workers=getattr(args, "workers", None),
                         scheduler=args.scheduler, dask_local=args.dask == "local",
                         retries=args.retries)


def sweep_options(args: argparse.Namespace) -> dict[str, Any]:
    """Keyword arguments of :func:`wmr_sweep.run_sweep` from the parsed options.

    Raises ValueError naming the option (``--timeout`` not a number > 0,
    ``--rerun-failed`` without ``--resume``, a bad executor option)."""
    t = args.timeout
    if t is not None and not (math.isfinite(t) and t > 0):
        raise ValueError(f"--timeout {t}: give the per-run timeout in seconds, a number > 0 "
                         "(leave it out for none)")
    if args.rerun_failed and not args.resume:
        raise ValueError("--rerun-failed needs --resume (it reruns the failed rows of the "
                         "table in --out)")
    return {"executor": executor_from_args(args), "timeout_s": t,
            "resume": args.resume, "rerun_failed": args.rerun_failed,
            "table_format": args.table or "auto", "overwrite": args.overwrite}


def add_design_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("sweep design")
    g.add_argument("--grid", action="append", default=[], metavar="NAME=V1,V2,...")
    g.add_argument("--random", action="append", default=[], metavar="NAME=DIST:A:B",
                   help="DIST: uniform, loguniform, normal (A mean, B sd), integers (B excluded)")
    g.add_argument("--samples", type=int, help="Monte Carlo: number of runs")
    g.add_argument("--seed", type=int, help="Monte Carlo / seed-parameter: design seed")
    g.add_argument("--tie", action="append", default=[], metavar="NAME=OTHER1,OTHER2")
    g.add_argument("--seed-parameter", metavar="NAME",
                   help="add an independent integer seed per run as parameter NAME")
    g.add_argument("--design", type=Path, metavar="FILE.toml",
                   help="a TOML file with a [sweep] table (grid, list or random)")


def _split(item: str, what: str) -> tuple[str, str]:
    key, sep, val = item.partition("=")
    if not sep or not key.strip() or not val.strip():
        raise DesignError(f"{what} {item!r} is not of the form NAME=VALUES")
    return key.strip(), val.strip()


def _distribution(item: str) -> tuple[str, dict[str, list[float]]]:
    name, text = _split(item, "--random")
    parts = text.split(":")
    if len(parts) != 3:
        raise DesignError(f"--random {item!r}: write NAME=DIST:A:B, e.g. mu=uniform:0.1:0.9")
    try:
        return name, {parts[0]: [float(parts[1]), float(parts[2])]}
    except ValueError as exc:
        raise DesignError(f"--random {item!r}: A and B must be numbers") from exc


def design_from_args(args: argparse.Namespace) -> list[Run]:
    """Runs from ``--design`` or ``--grid`` / ``--random`` options (see module docstring)."""
    if args.design is not None:
        if args.grid or args.random:
            raise DesignError("give either --design FILE or --grid/--random options, not both")
        try:
            size = args.design.stat().st_size
            if size > 16 * 1024**2:
                raise DesignError(f"--design {args.design}: {size} bytes, more than the limit "
                                  "of 16 MiB for a design file")
            doc = tomllib.loads(args.design.read_text(encoding="utf-8-sig"))
        except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
            raise DesignError(f"--design {args.design}: {str(exc)[:300]}") from exc
        return from_spec(doc.get("sweep", doc))
    spec: dict[str, Any] = {}
    if args.grid:
        spec["grid"] = {k: [parse_value(v) for v in vals.split(",")]
                        for k, vals in (_split(g, "--grid") for g in args.grid)}
    if args.random:
        spec["random"] = dict(_distribution(r) for r in args.random)
        spec["samples"] = args.samples
    if args.seed is not None:
        spec["seed"] = args.seed
    if args.tie:
        spec["tie"] = {k: v.split(",") for k, v in (_split(t, "--tie") for t in args.tie)}
    if args.seed_parameter:
        spec["seed_parameter"] = args.seed_parameter
    if args.random and args.samples is None:
        raise DesignError("--random needs --samples N (and --seed S)")
    return from_spec(spec)
