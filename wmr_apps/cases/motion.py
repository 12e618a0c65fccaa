"""The motion of a case's robot as a :class:`wmr_apps.animation.RobotMotion`.

A case that moves a robot puts its motion into its summary under the key
``MOTION_KEY`` (a :class:`RobotMotion`, or a function without arguments that
makes one, so that runs without ``--animate`` pay nothing), with the terrain's
height function under ``HEIGHT_KEY``;
``wmr-cases run --animate FILE --rerun FILE.rrd`` draws it and leaves both keys
out of ``summary.json``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from wmr_apps.animation import HeightFn, RobotMotion
from wmr_models.stability import force_angle_measure_series
from wmr_models.surfaces import GraphSurface

MOTION_KEY = "_motion"
HEIGHT_KEY = "_height"


def omni_motion(res: Any, name: str) -> RobotMotion:
    """Motion of an :class:`wmr_models.omni_sim.OmniResult` (force-angle margin included)."""
    fa = force_angle_measure_series(res.contacts, res.com, res.f_r, res.n_r)
    return RobotMotion(
        t=res.t, contacts=res.contacts, com=res.com, xi=np.asarray(fa.xi),
        critical_axis=np.asarray(fa.critical_axis, dtype=np.int64),
        normal_load=res.N, slip=res.slip, name=name,
    )


def wmr3_motion(run: Any, name: str) -> RobotMotion:
    """Motion of a :class:`wmr_models.wmr3.DynamicsRun` (slip speed as ``slip``)."""
    return RobotMotion(
        t=run.t, contacts=run.contacts, com=run.com, centres=run.centres,
        forces=run.contact_force, xi=run.xi,
        critical_axis=np.asarray(run.critical_axis, dtype=np.int64),
        normal_load=run.normal_load, slip=np.linalg.norm(run.slip, axis=2), name=name,
    )


def wmr3_kinematics_motion(run: Any, name: str) -> RobotMotion:
    """Motion of a :class:`wmr_models.wmr3.KinematicsRun` (no forces: no xi; the platform
    centroid stands in for the CoM)."""
    return RobotMotion(t=run.t, contacts=run.contacts, com=run.x[:, 0:3], centres=run.centres,
                       slip=np.linalg.norm(run.slip, axis=2), name=name)


def surface_height(ground: Any) -> HeightFn | None:
    """z = f(x, y) on arrays for a graph terrain (NaN outside its domain); None otherwise.

    Only graph surfaces (:class:`wmr_models.surfaces.GraphSurface`) have u, v =
    x, y; a general parametric surface (the level ``Plane``) gets no background.
    """
    if not isinstance(ground, GraphSurface):
        return None

    def h(a: float, b: float) -> float:
        return float(ground.height(a, b)) if ground.contains(a, b) else np.nan

    def f(X: np.ndarray, Y: np.ndarray) -> np.ndarray:
        return np.vectorize(h, otypes=[float])(X, Y)

    return f
