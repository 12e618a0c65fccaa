"""One run of a reference case: :func:`run_case` (``wmr-cases run``, the sweeps, the studies).

The case's plots go into the output folder, ``summary.json`` gets its metrics,
``case``, ``params``, ``status`` and, on failure, ``error`` (and ``partial``);
``animate`` / ``rerun`` draw the robot's motion (cases that move a robot).
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Any

from wmr_apps.animation import animate as draw
from wmr_apps.cases.motion import HEIGHT_KEY, MOTION_KEY
from wmr_apps.cases.registry import coerce_params, get_case
from wmr_apps.rerun_log import write_recording


def jsonable(obj: Any) -> Any:
    """Convert numpy scalars/arrays and non-finite floats to JSON-safe values."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [jsonable(v) for v in obj]
    if hasattr(obj, "tolist"):
        return jsonable(obj.tolist())
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def check_terrain(params: dict[str, Any]) -> None:
    """Read and fit a ``terrain`` file named in ``params`` before the run: a bad file is
    invalid input (exit 2), a :class:`~wmr_models.terrain.TerrainFileError` naming it."""
    # lazy: scipy's spline fitting is needed only when a case names a terrain
    from wmr_models.terrain import TERRAIN_PARAMETERS, load_terrain

    spec = params.get("terrain")
    if isinstance(spec, str) and spec.strip() and spec.strip() not in TERRAIN_PARAMETERS:
        load_terrain(spec)


def _views(summary: dict[str, Any], motion: Any, height: Any, animate: Path | None,
           rerun: Path | None) -> None:
    """Write the animation / Rerun recording of ``motion``; note them in ``summary``."""
    if motion is None:
        if animate or rerun:
            summary["views_warning"] = "this case moves no robot: no animation or recording"
        return
    if callable(motion):
        motion = motion()
    if animate is not None:
        animate.parent.mkdir(parents=True, exist_ok=True)
        summary["animation_frames"] = draw(motion, animate, height=height)
        summary["animation"] = str(animate)
    if rerun is not None:
        rerun.parent.mkdir(parents=True, exist_ok=True)
        summary["recording"] = str(write_recording(motion, rerun, height=height))


def run_case(name: str, out: Path, overrides: dict[str, str] | None = None, *,
             animate: Path | None = None, rerun: Path | None = None) -> dict[str, Any]:
    """Run case ``name`` into ``out`` and return the summary written to ``summary.json``.

    ``animate`` / ``rerun``: files for an animation and a Rerun recording of the
    robot's motion (cases that move a robot only).
    """
    case = get_case(name)
    params = coerce_params(case, overrides or {})
    out.mkdir(parents=True, exist_ok=True)
    summary: dict[str, Any] = {"case": name, "params": params}
    t0 = time.perf_counter()
    try:
        metrics = case.run(out, params)
        motion, height = metrics.pop(MOTION_KEY, None), metrics.pop(HEIGHT_KEY, None)
        summary.update(metrics)
        _views(summary, motion, height, animate, rerun)
        summary["status"] = "ok"
    except KeyboardInterrupt:
        summary["status"] = "interrupted"
        summary["error"] = "interrupted by the user (Ctrl-C)"
        raise
    except Exception as exc:
        summary["status"] = "failed"
        summary["error"] = f"{type(exc).__name__}: {exc}"
        partial = getattr(exc, "partial", None)
        if isinstance(partial, dict):
            summary["partial"] = partial
        raise
    finally:
        summary["wall_time_s"] = time.perf_counter() - t0
        (out / "summary.json").write_text(json.dumps(jsonable(summary), indent=2) + "\n")
    return summary
