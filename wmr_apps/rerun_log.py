"""A 3-D recording of a robot's motion for the Rerun viewer (``rerun-sdk``, optional).

:func:`write_recording` logs a :class:`wmr_apps.animation.RobotMotion` into an
``.rrd`` file that ``rerun FILE.rrd`` opens. Entities (all in {0}, z up,
timeline ``time`` in seconds of simulated time):

===============================  ==============================================
``world/terrain``                static mesh of z = f(x, y) (when a height is given)
``world/robot``                  transform: translation = CoM (+ platform rotation
                                 when sampled)
``world/robot/wheel_i``          wheel-centre transforms (when sampled)
``world/contacts``               the contact points
``world/support_polygon``        the closed polygon through the contacts
``world/critical_axis``          the critical tip-over axis, coloured by xi
``world/forces``                 contact forces as arrows (scaled, when sampled)
``series/xi``                    the force-angle margin [N]
``series/normal_load/wheel_i``   normal loads [N]
``series/slip/wheel_i``          slip of wheel i
===============================  ==============================================

Force arrows are drawn at ``force_scale`` metres per newton (default: the
largest force drawn 0.5 m long). ``rerun-sdk`` is imported only here, so the
rest of :mod:`wmr_models` does not need it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from wmr_apps.animation import AnimationError, HeightFn, RobotMotion, view_extent


def _rerun():
    try:
        import rerun as rr
    except ImportError as exc:
        raise AnimationError(
            "a Rerun recording needs rerun-sdk: pip install 'wmr-fmi[viz]' (or rerun-sdk)"
        ) from exc
    return rr


def _terrain_mesh(m: RobotMotion, height: HeightFn, n: int = 40):
    x0, x1, y0, y1 = view_extent(m)
    X, Y = np.meshgrid(np.linspace(x0, x1, n), np.linspace(y0, y1, n), indexing="ij")
    Z = height(X, Y)
    verts = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    k = np.arange(n * n).reshape(n, n)
    a, b, c, d = k[:-1, :-1].ravel(), k[1:, :-1].ravel(), k[1:, 1:].ravel(), k[:-1, 1:].ravel()
    tris = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return verts, tris


def _xi_colour(xi: float, xi_max: float) -> list[int]:
    s = float(np.clip(xi / xi_max, 0.0, 1.0)) if xi_max > 0 else 1.0
    return [int(255 * (1 - s)), int(200 * s), 40]


def write_recording(
    motion: RobotMotion,
    path: str | Path,
    *,
    height: HeightFn | None = None,
    rotation: np.ndarray | None = None,
    force_scale: float | None = None,
    app_id: str = "wmr-fmi",
) -> Path:
    """Write ``motion`` to the Rerun file ``path``; returns the path.

    ``rotation`` (N, 3, 3): the platform's orientation in {0} per sample (optional).
    """
    rr = _rerun()
    path = Path(path)
    if path.suffix != ".rrd":
        raise AnimationError(f"{path}: a Rerun recording file must end in .rrd")
    n = len(motion.t)
    if rotation is not None and np.shape(rotation) != (n, 3, 3):
        raise AnimationError(f"rotation must have shape ({n}, 3, 3), got {np.shape(rotation)}")
    rec = rr.RecordingStream(app_id)
    rec.save(str(path))
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    if height is not None:
        verts, tris = _terrain_mesh(motion, height)
        rec.log("world/terrain", rr.Mesh3D(vertex_positions=verts, triangle_indices=tris,
                                           vertex_colors=[[150, 170, 120]] * len(verts)),
                static=True)
    if motion.forces is not None and force_scale is None:
        fmax = float(np.nanmax(np.linalg.norm(motion.forces, axis=2)))
        force_scale = 0.5 / fmax if fmax > 0 else 0.0
    xi_max = float(np.nanmax(motion.xi)) if motion.xi is not None else 1.0
    nc = motion.n_contacts
    for k in range(n):
        rec.set_time("time", duration=float(motion.t[k]))
        c = motion.contacts[k]
        tr = {"translation": motion.com[k]}
        if rotation is not None:
            tr["mat3x3"] = rotation[k]
        rec.log("world/robot", rr.Transform3D(**tr))
        if motion.centres is not None:
            for i in range(nc):
                rec.log(f"world/robot_wheels/wheel_{i + 1}",
                        rr.Transform3D(translation=motion.centres[k, i]))
            rec.log("world/wheel_centres", rr.Points3D(motion.centres[k], radii=0.02))
        rec.log("world/contacts", rr.Points3D(c, radii=0.025, colors=[[40, 90, 200]]))
        rec.log("world/support_polygon", rr.LineStrips3D([np.vstack([c, c[:1]])]))
        if motion.critical_axis is not None:
            i = int(motion.critical_axis[k])
            xi = float(motion.xi[k]) if motion.xi is not None else xi_max
            rec.log("world/critical_axis", rr.LineStrips3D(
                [np.vstack([c[i], c[(i + 1) % nc]])], radii=0.015,
                colors=[_xi_colour(xi, xi_max)]))
        if motion.forces is not None:
            rec.log("world/forces", rr.Arrows3D(origins=c, vectors=motion.forces[k] * force_scale))
        if motion.xi is not None:
            rec.log("series/xi", rr.Scalars(float(motion.xi[k])))
        for name, series in (("normal_load", motion.normal_load), ("slip", motion.slip)):
            if series is not None:
                for i in range(nc):
                    rec.log(f"series/{name}/wheel_{i + 1}", rr.Scalars(float(series[k, i])))
    rec.flush()
    rec.disconnect()
    return path


def read_entities(path: str | Path) -> dict[str, tuple[int, float | None, float | None]]:
    """Entity path -> (rows, first time, last time) of a recording (for checks)."""
    _rerun()
    from rerun.chunk import RrdReader

    out: dict[str, list] = {}
    for chunk in RrdReader(str(path)).store().stream():
        rb = chunk.to_record_batch()
        entry = out.setdefault(str(chunk.entity_path()) if callable(chunk.entity_path)
                               else str(chunk.entity_path), [0, None, None])
        entry[0] += chunk.num_rows() if callable(chunk.num_rows) else chunk.num_rows
        if "time" in rb.schema.names:
            ns = rb.column("time").cast("int64").to_pylist()  # durations in ns
            secs = [v / 1e9 for v in ns if v is not None]
            if secs:
                lo, hi = min(secs), max(secs)
                entry[1] = lo if entry[1] is None else min(entry[1], lo)
                entry[2] = hi if entry[2] is None else max(entry[2], hi)
    return {k: (v[0], v[1], v[2]) for k, v in out.items()}
