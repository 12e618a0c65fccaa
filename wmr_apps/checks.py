"""Pre-run checks of the robot systems for the master (:mod:`cosim.checks`).

:func:`check_terrain_files`: every instance with a ``terrain`` parameter that
names a file (not a built-in terrain) gets that file read and fitted before
the run, as the FMU would (:func:`wmr_models.terrain.load_terrain`), so a bad
file is invalid input (exit status 2) naming the instance and the file, and
the FMU never reads it. A relative path is checked when it is a file in the
working folder; one that is not there may be in the FMU's own ``resources/``
and is left to the FMU (which refuses it at initialization). A relative path
with ``..`` that climbs out is refused here, as the FMU refuses it.
"""

from __future__ import annotations

import os
from pathlib import Path

from cosim.checks import register_check
from cosim.errors import ScenarioError
from cosim.system import ResolvedSystem
from wmr_models.terrain import TERRAIN_PARAMETERS, TerrainFileError, load_terrain


def _check_one(instance: str, spec: str) -> None:
    p = Path(spec).expanduser()
    if not p.is_absolute():
        if ".." in Path(os.path.normpath(p)).parts:
            raise ScenarioError(f"instance {instance}: terrain file {spec[:200]!r}: a relative "
                                "terrain path may not climb out of the FMU's resources or the "
                                "working folder with '..'")
        if not p.is_file():
            return  # perhaps in the FMU's resources/: the FMU looks there first
    try:
        load_terrain(spec)
    except TerrainFileError as e:
        raise ScenarioError(f"instance {instance}: {e}") from None


def check_terrain_files(resolved: ResolvedSystem) -> None:
    """Refuse a bad ``terrain`` file of any instance before the run (module docstring)."""
    system = resolved.system
    seen: set[str] = set()
    for name in system.instances:
        spec = system.instance_values(name).get("terrain")
        if not isinstance(spec, str) or not spec.strip() or spec.strip() in TERRAIN_PARAMETERS:
            continue
        if spec not in seen:
            seen.add(spec)
            _check_one(name, spec.strip())


def register_checks() -> None:
    """Register the robots' checks with the master; idempotent."""
    register_check("terrain-files", check_terrain_files)
