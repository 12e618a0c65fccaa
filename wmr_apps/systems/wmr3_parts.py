"""What the three-wheeled robot's SSP systems share (``wmr3_noslip``, ``wmr3_compliant``).

The lecture's plane inputs (:data:`TORQUES`), the instances every such system
starts with (``TorqueProfile`` -> the robot body -> ``StabilityMonitor``,
:func:`wmr3_system`), the monitor's CoM and net-load connections
(:func:`connect_monitor`), and the validate-and-write step.
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Callable
from pathlib import Path

from cosim import CosimWarning, System
from cosim.ssp import write_ssp

#: the lecture's plane inputs (tau = -0.5, -0.75, -0.004 t N m)
TORQUES = {"a[1]": -0.5, "a[2]": -0.75, "a[3]": 0.0, "b[1]": 0.0, "b[2]": 0.0, "b[3]": -0.004}
#: StabilityMonitor.mass: 10 kg platform + 3 x 1 kg wheels (informational, f_r carries it)
ROBOT_MASS = 13.0


def wmr3_system(name: str, fmu_dir: Path, body: str, stop_time: float,
                step_size: float) -> System:
    """A Jacobi system ``name`` with ``TorqueProfile`` (:data:`TORQUES`), ``body`` (the
    robot FMU ``fmu_dir/<body>.fmu`` on the plane) and ``StabilityMonitor``."""
    fmu_dir = Path(fmu_dir)
    s = System(name)
    s.experiment.stop_time = stop_time
    s.experiment.step_size = step_size
    s.experiment.algorithm = "jacobi"
    s.add_instance("TorqueProfile", fmu_dir / "TorqueProfile.fmu", dict(TORQUES))
    s.add_instance(body, fmu_dir / f"{body}.fmu", {"terrain": "plane"})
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
