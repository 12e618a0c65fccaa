"""A short human-readable table of the runs in a results folder.

    python -m cosim.report results/demo

reads every ``summary.json`` below the folder (written by ``wmr-cases run`` or
``wmr-cosim run``) and prints one row per run: where it is, its status, its
key figures and the files it wrote (plots, animations, recordings). The JSON
stays the record; this is the view a person reads first.

Key figures: a co-simulation's ``metrics`` (value, unit, pass/fail); a
case's numeric top-level entries (lists, as in a sweep, shown first ... last).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

#: summary keys that are bookkeeping, not results
_SKIP = {"params", "status", "error", "case", "wall_time_s", "plots", "scenario", "description",
         "solver_message", "solver_status", "partial", "timing", "loops", "algorithm_stats",
         "rows", "macro_steps", "final_time", "wall_time_loop_s", "wall_time_init_s", "passed",
         "metrics", "metrics_error", "system", "animation", "recording", "start_time",
         "animation_frames"}
_MAX_FIGURES = 4


def _fmt(v: Any) -> str:
    if isinstance(v, bool) or v is None:
        return str(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return f"{v:.4g}" if math.isfinite(v) else str(v)
    if isinstance(v, list) and v and all(isinstance(x, int | float) for x in v):
        return _fmt(v[0]) if len(v) == 1 else f"{_fmt(v[0])} ... {_fmt(v[-1])} ({len(v)})"
    return str(v)


def key_figures(summary: dict[str, Any]) -> list[str]:
    """The few figures that say what a run gave, as ``name = value [unit]`` strings."""
    out: list[str] = []
    metrics = summary.get("metrics")
    if isinstance(metrics, dict):
        for name, m in metrics.items():
            if isinstance(m, dict):
                unit = f" {m['unit']}" if m.get("unit") else ""
                verdict = {True: " (pass)", False: " (FAIL)"}.get(m.get("passed"), "")
                out.append(f"{name} = {_fmt(m.get('value'))}{unit}{verdict}")
    for key, v in summary.items():
        if key in _SKIP or key.startswith("_"):
            continue
        if isinstance(v, int | float) and not isinstance(v, bool) or (
                isinstance(v, list) and v and all(isinstance(x, int | float) for x in v)):
            out.append(f"{key} = {_fmt(v)}")
    return out[:_MAX_FIGURES]


def _files(folder: Path) -> list[str]:
    kinds = ("*.png", "*.gif", "*.mp4", "*.rrd", "results.csv")
    return sorted({p.name for k in kinds for p in folder.glob(k)})


def report(root: Path) -> str:
    """The table for every ``summary.json`` under ``root`` (sorted by folder)."""
    rows = []
    for path in sorted(Path(root).rglob("summary.json")):
        try:
            s = json.loads(path.read_text())
        except (OSError, ValueError) as exc:
            rows.append((str(path.parent.relative_to(root)) or ".", "unreadable", [str(exc)], []))
            continue
        name = str(path.parent.relative_to(root)) or "."
        what = s.get("case") or s.get("scenario") or ""
        status = str(s.get("status", "?"))
        if s.get("error"):
            status += f": {str(s['error']).splitlines()[0][:80]}"
        wall = s.get("wall_time_s")
        figs = key_figures(s) + ([f"wall time = {wall:.3g} s"] if isinstance(wall, float) else [])
        rows.append((f"{name} ({what})" if what else name, status, figs, _files(path.parent)))
    if not rows:
        return f"no summary.json under {root}"
    w = max(len(r[0]) for r in rows)
    lines = [f"{'run':{w}}  status  key figures", f"{'-' * w}  ------  -----------"]
    for name, status, figs, files in rows:
        lines.append(f"{name:{w}}  {status:6}  {figs[0] if figs else ''}")
        lines += [f"{'':{w}}          {f}" for f in figs[1:]]
        if files:
            lines.append(f"{'':{w}}          files: {', '.join(files)}")
    lines.append(f"(folders relative to {root}; full results in each summary.json)")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cosim.report", description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path)
    args = ap.parse_args(argv)
    if not args.folder.is_dir():
        print(f"cosim.report: {args.folder} is not a folder", file=sys.stderr)
        return 2
    print(report(args.folder))
    return 0


if __name__ == "__main__":
    sys.exit(main())
