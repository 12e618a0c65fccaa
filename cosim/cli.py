"""``wmr-cosim``: run, validate and describe co-simulation systems.

Examples::

    wmr-cosim run scenarios/omni3_pid_line.toml --out runs/pid
    wmr-cosim run build/systems/omni3_flat.ssp --out runs/x --stop-time 5 \\
        --swap Controller=build/fmus/LQRController.fmu --set Trajectory.shape=2
    wmr-cosim validate build/systems/omni3_flat.ssp
    wmr-cosim info build/systems/omni3_flat.ssp

Exit status: 0 success, 1 the run failed (summary.json says why), 2 the
system, scenario or options are invalid.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import warnings
from pathlib import Path

from wmr_sweep.cli import add_executor_arguments, sweep_options

from .algorithms import METHODS
from .errors import CosimError, CosimWarning, ScenarioError, SystemValidationError
from .plan import make_plan
from .scenario import (
    Scenario,
    apply_overrides,
    load_scenario,
    parse_assignment,
    parse_value,
    run_scenario,
)


def _target(path: str) -> Scenario:
    p = Path(path)
    if p.suffix == ".toml":
        return load_scenario(p)
    return Scenario(name=p.stem, ssp=p.resolve())


def _overrides(args: argparse.Namespace) -> tuple[dict, dict]:
    params = {}
    for s in args.set or []:
        k, v = parse_assignment(s, "--set")
        params[k] = parse_value(v)
    swap = {}
    for s in args.swap or []:
        k, v = parse_assignment(s, "--swap")
        swap[k] = Path(v).resolve()
    return params, swap


def _system(args: argparse.Namespace):  # noqa: ANN202
    from .ssp import read_ssp

    sc = _target(args.target)
    system = read_ssp(sc.ssp)
    params, swap = _overrides(args)
    apply_overrides(system, {**sc.parameters, **params}, {**sc.swap, **swap})
    return sc, system


def cmd_run(args: argparse.Namespace) -> int:
    sc = _target(args.target)
    params, swap = _overrides(args)
    opts = None
    if args.option:
        opts = {}
        for s in args.option:
            k, v = parse_assignment(s, "--option")
            opts[k] = parse_value(v)
    out = Path(args.out) if args.out else Path("runs") / sc.name
    if sc.sweep:
        from .scenario import run_sweep
        from .sweep import print_sweep

        try:
            ex = sweep_options(args)
        except ValueError as e:
            raise ScenarioError(str(e)) from e
        sw = run_sweep(sc, out, parameters=params, swap=swap, algorithm=args.algorithm,
                       step_size=args.step, stop_time=args.stop_time, algorithm_options=opts,
                       progress=not args.no_progress, **ex)
        print_sweep(sw, out)
        return 0 if sw["passed"] else 1
    res = run_scenario(sc, out, parameters=params, swap=swap, algorithm=args.algorithm,
                       step_size=args.step, stop_time=args.stop_time, algorithm_options=opts,
                       progress=not args.no_progress, profile=args.profile)
    s = res.summary
    line = f"{s['status']}: {sc.name} -> {out}  ({s.get('rows', 0)} rows, " \
           f"{s.get('wall_time_s', 0):.2f} s wall)"
    print(line)
    for m in s.get("metrics", {}).values():
        flag = "" if "passed" not in m else ("  PASS" if m["passed"] else "  FAIL")
        print(f"  {m['name']} = {m['value']:.6g}{flag}")
    if res.status != "ok":
        print(f"error: {res.error}", file=sys.stderr)
        return 1
    return 0 if s.get("passed", True) else 1


def cmd_validate(args: argparse.Namespace) -> int:
    _, system = _system(args)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", CosimWarning)
        system.validate()
    for w in caught:
        print(f"warning: {w.message}")
    print(f"ok: {system.name}: {len(system.instances)} instances, "
          f"{len(system.connections)} connections")
    return 0


def cmd_info(args: argparse.Namespace) -> int:
    _, system = _system(args)
    resolved = system.validate(warn=False)
    exp = system.experiment
    info = {"system": system.name,
            "experiment": vars(exp),
            "instances": {n: {"fmu": str(i.fmu), "model": resolved.infos[n].model_name,
                              "step_multiple": i.step_multiple, "parameters": i.parameters,
                              "inputs": resolved.infos[n].inputs,
                              "outputs": resolved.infos[n].outputs,
                              "can_get_set_state": resolved.infos[n].can_get_set_state}
                          for n, i in system.instances.items()},
            "connections": [f"{c.connection} (x{c.factor:g} {c.offset:+g})"
                            for c in resolved.connections],
            "unconnected_inputs": dict(resolved.unconnected_inputs)}
    plan = make_plan(resolved)  # reads model descriptions only: no FMU is instantiated
    info["algebraic_loops"] = plan.describe_loops()
    info["gauss_seidel_order"] = plan.gauss_seidel
    info["feedthrough_outputs"] = [plan.names[k] for k in plan.feedthrough_outputs]
    print(json.dumps(info, indent=2, default=str))
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="wmr-cosim", description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="command", required=True)

    def common(sp: argparse.ArgumentParser) -> None:
        sp.add_argument("target", help="scenario .toml, .ssp archive, .ssd file or directory")
        sp.add_argument("--set", action="append", metavar="INSTANCE.VAR=VALUE")
        sp.add_argument("--swap", action="append", metavar="INSTANCE=path/Other.fmu")

    r = sub.add_parser("run", help="run a scenario or an SSP with its default experiment")
    common(r)
    r.add_argument("--out", help="output directory (default runs/<name>)")
    r.add_argument("--algorithm", choices=sorted(METHODS))
    r.add_argument("--option", action="append", metavar="KEY=VALUE",
                   help="algorithm option, e.g. exchange=direct, rtol=1e-4")
    r.add_argument("--step", type=float, help="macro step size (s)")
    r.add_argument("--stop-time", type=float, help="stop time (s)")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.add_argument("--profile", action="store_true", help="time the FMU calls")
    r.add_argument("--workers", type=int, metavar="N",
                   help="sweep: processes in the pool (default: CPUs, at most one per run; "
                        "1 = serial)")
    add_executor_arguments(r, workers=False)
    r.set_defaults(fn=cmd_run)
    v = sub.add_parser("validate", help="check connections, types, units")
    common(v)
    v.set_defaults(fn=cmd_validate)
    i = sub.add_parser("info", help="instances, variables, loops, Gauss-Seidel order (JSON)")
    common(i)
    i.set_defaults(fn=cmd_info)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.fn(args)
    except SystemValidationError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except CosimError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


def console_main() -> None:
    """Entry point of the ``wmr-cosim`` console script.

    Results and summaries are written and flushed by :func:`main`; the process
    then leaves with ``os._exit``, skipping interpreter finalization. pythonfmu
    binaries stay loaded for the life of the process (unloading them corrupts
    the heap), and tearing the interpreter down under them occasionally
    aborted with "corrupted double-linked list" *after* a successful run,
    turning its exit status into a crash.
    """
    try:
        rc = main()
    except SystemExit as e:  # argparse errors and --help
        rc = e.code if isinstance(e.code, int) else (0 if e.code is None else 2)
    except BaseException:
        import traceback

        traceback.print_exc()
        rc = 1
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(int(rc))


if __name__ == "__main__":
    console_main()
