"""``wmr-cases``: list and run the monolithic reference cases.

    wmr-cases list
    wmr-cases run NAME --out DIR [--set key=value ...] [--animate [FILE]] [--rerun FILE.rrd]
    wmr-cases sweep NAME --out DIR --grid key=v1,v2 ... [--random key=uniform:a:b ...]

``run`` writes plots into DIR and ``DIR/summary.json``: the case's metrics plus
``case``, ``params``, ``status`` ("ok", "failed" or "interrupted") and, on
failure, ``error`` (and ``partial`` results where the solver got part-way).
``--animate`` writes an animation of the robot (GIF, or MP4 for a ``.mp4``
name; default ``DIR/animation.gif``), ``--rerun`` a 3-D recording for the
Rerun viewer (``rerun FILE.rrd``); both only for cases that move a robot
(:mod:`wmr_apps.cases.motion`).

Exit status: 0 ok; 1 the case failed (summary.json says why); 2 invalid input
(unknown case or parameter, a value that does not parse or is outside its
physical range, ``--out`` naming a file), found before anything runs; 130
interrupted (Ctrl-C). Errors are one line on stderr (``error: ...``);
``--debug`` adds the Python traceback.
"""

from __future__ import annotations

import argparse
import json
import sys
import traceback
from pathlib import Path

from wmr_apps.cases import all_cases, coerce_params, get_case, studies, sweep
from wmr_apps.cases.runner import check_terrain, jsonable, run_case
from wmr_apps.cases.studies import run_argument_sets
from wmr_apps.cases.sweep import cmd_sweep
from wmr_models.errors import WMRError

__all__ = ["main", "run_case"]  # run_case: wmr_apps.cases.runner, the one run of a case


def _parse_sets(items: list[str]) -> dict[str, str]:
    out: dict[str, str] = {}
    for item in items:
        if "=" not in item or not item.split("=", 1)[0].strip():
            raise ValueError(f"--set expects key=value, got {item[:200]!r}")
        k, v = item.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="wmr-cases", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="cmd", required=True)
    sub.add_parser("list", help="list the cases and their settable parameters")
    p_run = sub.add_parser("run", help="run one case")
    p_run.add_argument("name")
    p_run.add_argument("--out", type=Path, required=True, help="output folder")
    p_run.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p_run.add_argument("--animate", type=Path, nargs="?", const=Path("animation.gif"),
                       metavar="FILE", help="write an animation of the robot (.gif or .mp4; "
                       "default OUT/animation.gif; a relative FILE is inside OUT)")
    p_run.add_argument("--rerun", type=Path, metavar="FILE.rrd",
                       help="write a 3-D recording for the Rerun viewer (relative: inside OUT)")
    p_run.add_argument("--debug", action="store_true", help="print Python tracebacks")
    studies.add_run_arguments(p_run)  # executor options of the studies
    sweep.add_parser(sub)  # wmr-cases sweep (wmr_apps/cases/sweep.py)
    return parser


def _list() -> int:
    for case in all_cases().values():
        keys = ", ".join(f"{k}={v!r}" for k, v in case.defaults.items())
        print(f"{case.name:28s} {case.description}")
        if keys:
            print(f"{'':28s}   parameters: {keys}")
    return 0


def _error(text: str) -> None:
    line = " ".join(str(text).split())
    if len(line) > 2000:  # a value echoed back (a 2 MB --set string)
        line = f"{line[:2000]}...(cut at 2000 characters)"
    print(f"error: {line}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    if args.cmd == "list":
        return _list()
    if args.cmd == "sweep":
        try:
            base = _parse_sets(args.set)
        except ValueError as exc:
            _error(exc)
            return 2
        return cmd_sweep(args, base)

    args.set = [*args.set, *run_argument_sets(args)]
    try:
        case = get_case(args.name)
        sets = _parse_sets(args.set)
        check_terrain(coerce_params(case, sets))
        if args.out.exists() and not args.out.is_dir():
            raise ValueError(f"--out {args.out} exists and is not a folder")
        views = _view_paths(args)
    except (KeyError, ValueError) as exc:
        _error(exc.args[0] if exc.args else exc)
        return 2
    try:
        summary = run_case(args.name, args.out, sets, **views)
    except KeyboardInterrupt:
        _error(f"case {args.name!r} interrupted; see {args.out / 'summary.json'}")
        return 130
    except Exception as exc:
        if args.debug:
            traceback.print_exc()
        named = "" if isinstance(exc, WMRError) else " (run with --debug for the traceback)"
        _error(f"case {args.name!r} failed: {type(exc).__name__}: {exc}{named}; "
               f"see {args.out / 'summary.json'}")
        return 1
    metrics = {k: v for k, v in summary.items() if k not in ("params",)}
    print(json.dumps(jsonable(metrics), indent=2))
    if "views_warning" in summary:
        print(f"warning: case {args.name!r}: {summary['views_warning']}", file=sys.stderr)
    return 0


def view_file(out: Path, path: Path, what: str) -> Path:
    """``path`` (relative: to ``out``) if it lies inside ``out`` (``..`` and links resolved);
    its folder is created. Else ValueError: the views are written inside the output folder."""
    root = out.resolve()
    target = (root / path).resolve()
    if root not in target.parents:
        raise ValueError(f"{what} {path}: the file must be inside the output folder {out} "
                         "(give a name relative to --out, without '..')")
    target.parent.mkdir(parents=True, exist_ok=True)
    return target


def _view_paths(args: argparse.Namespace) -> dict[str, Path | None]:
    """``--animate`` / ``--rerun`` files (relative ones inside ``--out``), checked up front."""
    views: dict[str, Path | None] = {"animate": None, "rerun": None}
    for key, suffixes in (("animate", (".gif", ".mp4")), ("rerun", (".rrd",))):
        path = getattr(args, key)
        if path is None:
            continue
        if path.suffix.lower() not in suffixes:
            raise ValueError(f"--{key} {path}: the file must end in {' or '.join(suffixes)}")
        views[key] = view_file(args.out, path, f"--{key}")
    if views["rerun"] is not None:
        try:
            import rerun  # noqa: F401
        except ImportError as exc:
            raise ValueError("--rerun needs rerun-sdk: pip install 'wmr-fmi[viz]'") from exc
    return views


if __name__ == "__main__":
    sys.exit(main())
