"""``wmr-cosim``: run, validate and describe co-simulation systems.

Examples::

    wmr-cosim run scenarios/omni3_pid_line.toml --out runs/pid
    wmr-cosim run build/systems/omni3_flat.ssp --out runs/x --stop-time 5 \\
        --swap Controller=build/fmus/LQRController.fmu --set Trajectory.shape=2
    wmr-cosim validate build/systems/omni3_flat.ssp
    wmr-cosim info build/systems/omni3_flat.ssp

Exit status: 0 success; 1 the run failed (an FMU call, a loop, a failed
check; summary.json says why, results.csv keeps the rows up to the failure);
2 the system, scenario or options are invalid (found before the run);
130 interrupted by Ctrl-C (the run stops at the next step boundary, keeps its
rows and writes ``status: "interrupted"``). Every error is one line on stderr
(``error: ...``) naming the file, instance, variable, FMI call and time where
they apply; ``--debug`` adds the Python traceback.

The ``run`` options of the registered views (:mod:`cosim.views`, e.g.
``--animate``, ``--rerun``) are added by the application that registers them:
``wmr-cosim`` is :mod:`wmr_apps.cosim_cli`, which registers the robot views and
runs :func:`main`.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import traceback
import warnings
from pathlib import Path

from wmr_sweep.cli import add_executor_arguments, sweep_options
from wmr_sweep.design import parse_value

from .algorithms import METHODS
from .errors import CosimError, CosimWarning, ScenarioError, shorten
from .plan import make_plan
from .run import NONFINITE_MODES
from .safefiles import temp_scope
from .scenario import (
    Scenario,
    apply_overrides,
    load_scenario,
    parse_assignment,
    run_scenario,
)
from .ssp import read_ssp
from .sweep import run_scenario_sweep
from .views import view_files

EXIT_OK, EXIT_FAILED, EXIT_INVALID, EXIT_INTERRUPTED = 0, 1, 2, 130


def _target(path: str) -> Scenario:
    p = Path(path)
    if not p.exists():
        raise CosimError(f"{p} does not exist (give a scenario .toml, an .ssp, an .ssd or a "
                         "folder)")
    if p.suffix == ".toml":
        return load_scenario(p)
    return Scenario(name=p.stem or "system", ssp=p.resolve())


def _float_arg(positive: bool):  # noqa: ANN202 - an argparse type
    def conv(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{shorten(repr(text))} is not a number") \
                from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"{text!r} is not finite")
        if positive and value <= 0:
            raise argparse.ArgumentTypeError(f"{text!r} must be > 0")
        return value

    return conv


def _out_dir(args: argparse.Namespace, sc: Scenario) -> Path:
    out = Path(args.out) if args.out else Path("runs") / sc.name
    if out.exists() and not out.is_dir():
        raise CosimError(f"--out {out} exists and is not a folder; name a folder (it is "
                         "created if missing)")
    return out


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

    sc = _target(args.target)
    system = read_ssp(sc.ssp)
    params, swap = _overrides(args)
    apply_overrides(system, {**sc.parameters, **params}, {**sc.swap, **swap})
    return sc, system


def _exit_code(status: str, kind: str | None) -> int:
    if status == "interrupted":
        return EXIT_INTERRUPTED
    if status != "ok":
        return EXIT_INVALID if kind == "invalid-input" else EXIT_FAILED
    return EXIT_OK


def _print_sweep(sw: dict) -> int:
    rc = EXIT_OK
    for r in sw["runs"]:
        ms = ", ".join(f"{k} = {v:.4g}" if isinstance(v, float) else f"{k} = {v}"
                       for k, v in r["metrics"].items())
        print(f"{r['status']}: {sw['parameters'][0]} = {r['value']}: {ms}")
        if r["error"]:
            print(f"error: {sw['parameters'][0]} = {r['value']}: {r['error']}", file=sys.stderr)
        rc = max(rc, _exit_code(r["status"], r.get("error_kind")))
    if rc == EXIT_OK and not sw["passed"]:
        print("error: sweep checks failed (sweep_summary.json lists them)", file=sys.stderr)
        rc = EXIT_FAILED
    return rc


def cmd_run(args: argparse.Namespace) -> int:
    sc = _target(args.target)
    params, swap = _overrides(args)
    opts = None
    if args.option:
        opts = {}
        for s in args.option:
            k, v = parse_assignment(s, "--option")
            opts[k] = parse_value(v)
    out = _out_dir(args, sc)
    if sc.sweep:
        try:
            ex = sweep_options(args)
        except ValueError as e:
            raise ScenarioError(str(e)) from e
        sw = run_scenario_sweep(sc, out, parameters=params, swap=swap, algorithm=args.algorithm,
                       step_size=args.step, stop_time=args.stop_time, algorithm_options=opts,
                       progress=not args.no_progress, nonfinite=args.nonfinite,
                       fmu_log=args.fmu_log, **ex)
        rc = _print_sweep(sw)
        print(f"table: {out / sw['table']} ({len(sw['runs'])} runs, {sw['skipped']} "
              "already done)")
        return rc
    res = run_scenario(sc, out, parameters=params, swap=swap, algorithm=args.algorithm,
                       step_size=args.step, stop_time=args.stop_time, algorithm_options=opts,
                       progress=not args.no_progress, profile=args.profile,
                       nonfinite=args.nonfinite, fmu_log=args.fmu_log,
                       views={o: getattr(args, o) for o in view_files()},
                       real_time=args.real_time)
    s = res.summary
    print(f"{s['status']}: {sc.name} -> {out}  ({s.get('rows', 0)} rows, "
          f"{s.get('wall_time_s', 0):.2f} s wall)")
    for m in s.get("metrics", {}).values():
        flag = "" if "passed" not in m else ("  PASS" if m["passed"] else "  FAIL")
        print(f"  {m['name']} = {m['value']:.6g}{flag}")
    if "real_time" in s:
        print(f"  real time x{s['real_time']['factor']:g}: largest lag "
              f"{s['real_time']['max_lag_s'] * 1e3:.1f} ms")
    for key in [f.summary_key for _, f in view_files().values()]:
        if key in s:
            print(f"  {key}: {s[key]}")
    for w in [] if args.quiet else s.get("warnings", []):
        print(f"warning: {w}", file=sys.stderr)
    for nf in [] if args.quiet else s.get("nonfinite", []):
        print(f"warning: {nf['variable']} is not finite from t = {nf['first_time']:.9g} s "
              "(flagged, not stopped)", file=sys.stderr)
    if res.status != "ok":
        print(f"error: {shorten(res.error or '')}", file=sys.stderr)
        return _exit_code(res.status, s.get("error_kind"))
    if "metrics_error" in s:
        print(f"error: {s['metrics_error']}", file=sys.stderr)
        return EXIT_FAILED
    failed = [m for m in s.get("metrics", {}).values() if m.get("passed") is False]
    if failed:
        print("error: check(s) failed: " + "; ".join(
            f"{m['name']} = {m['value']:.6g} (allowed" + (f" min {m['min']:g}" if "min" in m
                                                          else "") +
            (f" max {m['max']:g}" if "max" in m else "") + ")" for m in failed),
            file=sys.stderr)
        return EXIT_FAILED
    return EXIT_OK


def cmd_validate(args: argparse.Namespace) -> int:
    _, system = _system(args)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", CosimWarning)
        system.validate()
    for w in [] if args.quiet else caught:
        print(f"warning: {w.message}", file=sys.stderr)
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
                              "step_multiple": i.step_multiple,
                              "parameters": system.instance_values(n),
                              "inputs": resolved.infos[n].inputs,
                              "outputs": resolved.infos[n].outputs,
                              "can_get_set_state": resolved.infos[n].can_get_set_state}
                          for n, i in system.instances.items()},
            "connections": [f"{c.connection} (x{c.factor:g} {c.offset:+g})"
                            for c in resolved.connections],
            "unconnected_inputs": dict(resolved.unconnected_inputs),
            "system_inputs": {k: dict(v) for k, v in resolved.system_inputs.items()},
            "system_outputs": dict(resolved.system_outputs),
            "system_parameters": {k: {"value": system.parameter_values.get(k), "binds": list(v)}
                                  for k, v in resolved.system_parameters.items()}}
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
        sp.add_argument("--set", action="append", metavar="NAME=VALUE",
                        help="a system parameter (e.g. terrain=two-hills) or "
                             "INSTANCE.VAR=VALUE; repeatable")
        sp.add_argument("--swap", action="append", metavar="INSTANCE=path/Other.fmu")
        sp.add_argument("--debug", action="store_true",
                        help="print the Python traceback of an error")
        sp.add_argument("-q", "--quiet", action="store_true", help="no warning lines")

    r = sub.add_parser("run", help="run a scenario or an SSP with its default experiment")
    common(r)
    r.add_argument("--out", help="output directory (default runs/<name>)")
    r.add_argument("--algorithm", choices=sorted(METHODS))
    r.add_argument("--option", action="append", metavar="KEY=VALUE",
                   help="algorithm option, e.g. exchange=direct, rtol=1e-4")
    r.add_argument("--step", type=_float_arg(True), help="macro step size (s)")
    r.add_argument("--stop-time", type=_float_arg(False), help="stop time (s)")
    r.add_argument("--fmu-log", action="store_true",
                   help="turn on every FMU log category; the last 50 messages of each "
                        "instance go to OUT/fmu_log.txt")
    r.add_argument("--nonfinite", choices=NONFINITE_MODES,
                   help="a NaN/inf recorded output stops the run (default) or is flagged")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    for _, vf in view_files().values():  # registered by the application (cosim.views)
        if vf.default is None:
            r.add_argument(f"--{vf.option}", type=Path, metavar="FILE", help=vf.help)
        else:
            r.add_argument(f"--{vf.option}", type=Path, nargs="?", const=Path(vf.default),
                           metavar="FILE", help=vf.help)
    r.add_argument("--real-time", type=_float_arg(True), nargs="?", const=1.0,
                   metavar="FACTOR", help="pace the run at FACTOR x real time (default 1)")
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


def _warning_line(message, category, filename, lineno, line=None) -> str:  # noqa: ANN001
    return f"warning: {message}\n"


def main(argv: list[str] | None = None) -> int:
    """Parse ``argv``, run the command; every temporary folder is removed on return.

    Errors become one ``error: ...`` line on stderr and an exit status (module
    docstring); Python warnings become one ``warning: ...`` line each."""
    args = build_parser().parse_args(argv)
    debug = getattr(args, "debug", False)
    old_format = warnings.formatwarning
    warnings.formatwarning = _warning_line
    try:
        with temp_scope(), warnings.catch_warnings():
            if getattr(args, "quiet", False):
                warnings.simplefilter("ignore", CosimWarning)
            return args.fn(args)
    except KeyboardInterrupt:
        print("error: interrupted (Ctrl-C)",
              file=sys.stderr)
        return EXIT_INTERRUPTED
    except CosimError as e:
        if debug:
            traceback.print_exc()
        print(f"error: {shorten(str(e))}", file=sys.stderr)
        return EXIT_INVALID
    except Exception as e:  # noqa: BLE001 - a bug or an unforeseen input: one line
        if debug:
            traceback.print_exc()
        print(f"error: internal error {type(e).__name__}: {shorten(str(e))} (run with "
              "--debug for the traceback)", file=sys.stderr)
        return EXIT_FAILED
    finally:
        warnings.formatwarning = old_format


def console_main() -> None:
    """Entry point of the ``wmr-cosim`` console script: :func:`main`'s status through the
    normal interpreter exit (``atexit`` handlers run; the temporary folders are removed by
    :func:`~cosim.safefiles.temp_scope` in :func:`main` and by the ``atexit`` hook of
    :mod:`cosim.safefiles`)."""
    try:
        rc = main()
    except KeyboardInterrupt:
        rc = EXIT_INTERRUPTED
    sys.exit(int(rc))


if __name__ == "__main__":
    console_main()
