"""The robot views of a co-simulation: animations and Rerun recordings from its recorded columns.

The master knows no robots (:mod:`cosim.views` is a registry): this module
registers :data:`ANIMATION`, the ``[animation]`` table and its two files
(``--animate FILE.gif|.mp4``, ``--rerun FILE.rrd``); ``wmr-cosim``
(:mod:`wmr_apps.cosim_cli`) calls :func:`register_views` before the master's CLI
runs. A scenario says which recorded variables are the
contact points, the CoM and (optionally) the force-angle margin, in an
``[animation]`` table::

    [animation]
    contacts = ["TerrainContact.contact[1]", "TerrainContact.contact[2]",
                "TerrainContact.contact[3]"]       # each with .x .y .z columns
    com = "TerrainContact.com"                      # .x .y .z
    xi = "StabilityMonitor.xi"                      # optional
    critical_axis = "StabilityMonitor.critical_axis"   # optional, 1-based
    normal_load = ["TerrainContact.N[1]", ...]       # optional, one per contact
    slip = ["WheelTraction1.slip", ...]              # optional, one per contact
    forces = ["Platform.F_c[1]", ...]                # optional, .x .y .z each
    centres = ["WMR3NoSlip.centre[1]", ...]          # optional wheel centres, .x .y .z
    title = "omni robot on a circle"

:func:`animation_columns` lists the columns this needs (the scenario records
them), :func:`motion_from_results` builds the
:class:`wmr_apps.animation.RobotMotion` that :func:`wmr_apps.animation.animate`
and :func:`wmr_apps.rerun_log.write_recording` draw.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from cosim.errors import ScenarioError
from cosim.views import ViewFile, ViewTable, register
from wmr_apps.animation import AnimationError, RobotMotion, animate
from wmr_apps.rerun_log import write_recording

_VECTOR_LISTS = ("contacts", "forces", "centres")
_SCALAR_LISTS = ("normal_load", "slip")
_KEYS = {"contacts", "com", "xi", "critical_axis", "normal_load", "slip", "forces", "centres",
         "title"}


def check_spec(spec: Mapping[str, Any], where: str = "[animation]") -> dict[str, Any]:
    """Validate an ``[animation]`` table; returns a plain copy. Raises :class:`ScenarioError`."""
    unknown = sorted(set(spec) - _KEYS)
    if unknown:
        raise ScenarioError(f"{where}: unknown key(s) {unknown}; allowed: {sorted(_KEYS)}")
    for key in ("contacts", "com"):
        if key not in spec:
            raise ScenarioError(f"{where}: {key!r} is required")
    contacts = spec["contacts"]
    if not isinstance(contacts, list) or len(contacts) < 3 or not all(
            isinstance(c, str) for c in contacts):
        raise ScenarioError(f"{where}: 'contacts' must be a list of at least 3 variable "
                            f"prefixes (each recorded as .x .y .z), got {contacts!r}")
    for key in ("com", "xi", "critical_axis", "title"):
        if key in spec and not isinstance(spec[key], str):
            raise ScenarioError(f"{where}: {key!r} must be a string, got {spec[key]!r}")
    for key in (*_SCALAR_LISTS, "forces", "centres"):
        if key in spec and (not isinstance(spec[key], list) or len(spec[key]) != len(contacts)
                            or not all(isinstance(c, str) for c in spec[key])):
            raise ScenarioError(f"{where}: {key!r} must list one variable per contact "
                                f"({len(contacts)}), got {spec[key]!r}")
    return dict(spec)


def animation_columns(spec: Mapping[str, Any]) -> list[str]:
    """The recorded columns (``instance.variable``) that ``spec`` needs."""
    cols: list[str] = []
    for key in _VECTOR_LISTS:
        for prefix in spec.get(key, []):
            cols += [f"{prefix}.{c}" for c in "xyz"]
    cols += [f"{spec['com']}.{c}" for c in "xyz"]
    for key in ("xi", "critical_axis"):
        if key in spec:
            cols.append(spec[key])
    for key in _SCALAR_LISTS:
        cols += list(spec.get(key, []))
    return cols


def motion_from_results(data: Mapping[str, np.ndarray], spec: Mapping[str, Any]):
    """A :class:`~wmr_apps.animation.RobotMotion` from recorded columns ``data``."""
    missing = [c for c in ["time", *animation_columns(spec)] if c not in data]
    if missing:
        raise ScenarioError(f"[animation] needs recorded columns that the run lacks: {missing}")

    def vectors(prefixes: list[str]) -> np.ndarray:
        return np.stack([np.stack([np.asarray(data[f"{p}.{c}"], float) for c in "xyz"], axis=1)
                         for p in prefixes], axis=1)

    def scalars(names: list[str]) -> np.ndarray:
        return np.stack([np.asarray(data[n], float) for n in names], axis=1)

    kw: dict[str, Any] = {
        "t": np.asarray(data["time"], float),
        "contacts": vectors(spec["contacts"]),
        "com": vectors([spec["com"]])[:, 0],
        "name": spec.get("title", "co-simulation"),
    }
    for key in ("forces", "centres"):
        if key in spec:
            kw[key] = vectors(spec[key])
    if "xi" in spec:
        kw["xi"] = np.asarray(data[spec["xi"]], float)
    if "critical_axis" in spec:
        kw["critical_axis"] = np.asarray(data[spec["critical_axis"]]).astype(np.int64) - 1
    for key in _SCALAR_LISTS:
        if key in spec:
            kw[key] = scalars(spec[key])
    return RobotMotion(**kw)


def write_animation(data: Mapping[str, np.ndarray], spec: Mapping[str, Any],
                    path: Path) -> dict[str, Any]:
    """``--animate``: the robot's animation (.gif / .mp4) into ``path``."""
    frames = animate(motion_from_results(data, spec), path)
    return {"animation_frames": frames, "animation": str(path)}


def write_rerun(data: Mapping[str, np.ndarray], spec: Mapping[str, Any],
                path: Path) -> dict[str, Any]:
    """``--rerun``: a 3-D recording for the Rerun viewer into ``path``."""
    return {"recording": str(write_recording(motion_from_results(data, spec), path))}


def rerun_ready() -> None:
    """``--rerun`` needs rerun-sdk: refused before the run (as ``wmr-cases`` does)."""
    try:
        import rerun  # noqa: F401
    except ImportError:
        raise ScenarioError("--rerun needs rerun-sdk: pip install 'wmr-fmi[viz]'") from None


#: the ``[animation]`` table and the files drawn from it
ANIMATION = ViewTable(
    name="animation", check=check_spec, columns=animation_columns,
    about="naming the robot's recorded contacts and CoM (see wmr_apps.views)",
    errors=(AnimationError,),
    files=(ViewFile("animate", (".gif", ".mp4"), write_animation, default="animation.gif",
                    summary_key="animation",
                    help="write an animation of the robot named by the scenario's "
                         "[animation] table (.gif or .mp4; default OUT/animation.gif)"),
           ViewFile("rerun", (".rrd",), write_rerun, summary_key="recording", ready=rerun_ready,
                    help="write a 3-D recording for the Rerun viewer (relative: inside OUT)")))


def register_views() -> None:
    """Register the robot views with the master (:mod:`cosim.views`); idempotent."""
    register(ANIMATION)
