"""What the three-wheeled robot's SSP systems share (``wmr3_noslip``, ``wmr3_compliant``).

The lecture's plane inputs (:data:`TORQUES`), the instances every such system
starts with (``TorqueProfile`` -> the robot body -> ``StabilityMonitor``,
:func:`wmr3_system`), the monitor's CoM and net-load connections
(:func:`connect_monitor`), the system parameters (:func:`robot_parameters`: the
terrain, its shape, the robot's geometry and mass, each one value bound to every
instance that takes it, from the library's records) and the validate-and-write step.
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Callable
from pathlib import Path

from cosim import CosimWarning, System
from cosim.ssp import write_ssp
from wmr_models.terrain import TERRAIN_PARAMETERS
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia

#: the lecture's plane inputs (tau = -0.5, -0.75, -0.004 t N m)
TORQUES = {"a[1]": -0.5, "a[2]": -0.75, "a[3]": 0.0, "b[1]": 0.0, "b[2]": 0.0, "b[3]": -0.004}
#: the library's robot (lecture values): geometry with its wheels, and mass model
GEOMETRY, INERTIA = WMR3Geometry(), WMR3Inertia()
#: StabilityMonitor.mass: platform + three wheels (informational, f_r carries it)
ROBOT_MASS = INERTIA.platform_mass + 3 * GEOMETRY.wheel.mass
#: the terrain the systems start on, and every built-in's shape parameter with its default
TERRAIN = "plane"
TERRAIN_SHAPE = {k: v for shape in TERRAIN_PARAMETERS.values() for k, v in shape.items()}


def robot_parameters(s: System, body: str, terrain: tuple[str, ...],
                     wheels: tuple[str, ...]) -> None:
    """The system parameters of a three-wheeled robot: ``terrain`` and ``terrain_*`` bound
    to the ``terrain`` instances, ``r1``/``r2`` to ``body`` and the ``wheels`` instances,
    the rest of the geometry and the masses to ``body`` (values: :data:`GEOMETRY`,
    :data:`INERTIA`, :data:`TERRAIN_SHAPE`)."""
    s.add_parameter("terrain", TERRAIN, tuple(f"{i}.terrain" for i in terrain))
    for key, value in TERRAIN_SHAPE.items():
        s.add_parameter(key, value, tuple(f"{i}.{key}" for i in terrain))
    w = GEOMETRY.wheel
    for key, value in (("r1", w.r1), ("r2", w.r2)):
        s.add_parameter(key, value, tuple(f"{i}.{key}" for i in (body, *wheels)))
    for key, value in (("axle_length", GEOMETRY.axle_length),
                       ("front_offset", GEOMETRY.front_offset), ("wheel_mass", w.mass),
                       ("platform_mass", INERTIA.platform_mass)):
        s.add_parameter(key, value, (f"{body}.{key}",))


def wmr3_system(name: str, fmu_dir: Path, body: str, stop_time: float,
                step_size: float) -> System:
    """A Jacobi system ``name`` with ``TorqueProfile`` (:data:`TORQUES`), ``body`` (the
    robot FMU ``fmu_dir/<body>.fmu``) and ``StabilityMonitor``."""
    fmu_dir = Path(fmu_dir)
    s = System(name)
    s.experiment.stop_time = stop_time
    s.experiment.step_size = step_size
    s.experiment.algorithm = "jacobi"
    s.add_instance("TorqueProfile", fmu_dir / "TorqueProfile.fmu", dict(TORQUES))
    s.add_instance(body, fmu_dir / f"{body}.fmu")
    s.add_instance("StabilityMonitor", fmu_dir / "StabilityMonitor.fmu", {"mass": ROBOT_MASS})
    return s


def connect_monitor(s: System, body: str) -> None:
    """``body``'s CoM and net load (com, f_r, n_r) -> ``StabilityMonitor``."""
    for c in "xyz":
        s.connect(f"{body}.com.{c}", f"StabilityMonitor.com.{c}")
        s.connect(f"{body}.f_r.{c}", f"StabilityMonitor.f_r.{c}")
        s.connect(f"{body}.n_r.{c}", f"StabilityMonitor.n_r.{c}")


def write_validated(s: System, out_ssp: Path) -> Path:
    """Validate ``s`` (its unconnected inputs keep their defaults on purpose: no warning)
    and write it to ``out_ssp`` (FMUs copied in)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CosimWarning)
        s.validate()
    return write_ssp(s, out_ssp)


def main(build_system: Callable[[Path, Path], Path], name: str) -> None:
    """``python -m systems.<name> [OUT.ssp]``: build from build/fmus/ (default
    build/systems/<name>.ssp)."""
    root = Path(__file__).resolve().parents[2]
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else root / "build" / "systems" / f"{name}.ssp"
    print(build_system(root / "build" / "fmus", out))
