"""The three-wheeled robot on uneven terrain ``wmr3_noslip`` as an SSP system (INTERFACES.md).

Instances: ``TorqueProfile`` (tau_i = a_i + b_i t) -> ``WMR3NoSlip`` (the
lecture's 27-coordinate no-slip dynamics) -> ``StabilityMonitor`` (force-angle
measure on the three 3-D ground contact points, the robot's CoM and the net
load f_r, n_r at it).

Choices made here:

- ``TorqueProfile.tau_rate[i]`` feeds ``WMR3NoSlip.tau_rate[i]``: the platform
  FMU integrates each step with the torque ``tau + tau_rate (t - t_k)`` (a
  first-order hold; pythonfmu FMUs cannot receive FMI input derivatives,
  PITFALLS 10). For the lecture's linear profiles that is exact, so the
  co-simulation integrates the same ODE as the monolithic ``wmr3-stability-*``
  cases and differs from them only by the solvers' tolerances. Leave it
  unconnected for a zero-order hold (error O(b h) in the torque).
- The default experiment is the lecture's curved path on a plane (tau =
  -0.5, -0.75, -0.004 t N m, 10 s) at h = 0.05 s, the output interval of
  ``wmr-cases run wmr3-stability-plane``; Jacobi with the consistent exchange
  (no algebraic loop: the monitor's inputs are WMR3NoSlip outputs, fed
  through from the torques set at the same communication point).
- ``F_dist`` / ``M_dist`` stay unconnected (0 by default).
- ``StabilityMonitor.mass`` = the robot's mass (platform + 3 wheels, from the
  library's records; informational, f_r carries it).
- System parameters (:func:`wmr_apps.systems.wmr3_parts.robot_parameters`):
  ``terrain`` and its ``terrain_*`` shape, ``r1``, ``r2``, ``axle_length``,
  ``front_offset``, ``wheel_mass``, ``platform_mass``, each bound to
  ``WMR3NoSlip``'s variable of that name (the same names as in ``wmr3_compliant``,
  so ``--set terrain=FILE`` works on both).
"""

from __future__ import annotations

from pathlib import Path

from cosim import System
from wmr_apps.systems.wmr3_parts import (
    ROBOT_MASS,
    TORQUES,
    connect_monitor,
    main,
    robot_parameters,
    wmr3_system,
    write_validated,
)
from wmr_fmi_tools.container import build_container as build

__all__ = ["DEFAULT_STEP", "ROBOT_MASS", "STOP_TIME", "TORQUES", "build_system",
           "wmr3_noslip_system"]

#: the experiment of the lecture's plane inputs (:data:`TORQUES`)
STOP_TIME = 10.0
DEFAULT_STEP = 0.05


def wmr3_noslip_system(fmu_dir: Path) -> System:
    """Assemble the system from ``fmu_dir/<Name>.fmu`` (see module docstring)."""
    s = wmr3_system("wmr3_noslip", fmu_dir, "WMR3NoSlip", STOP_TIME, DEFAULT_STEP)
    for i in range(1, 4):
        s.connect(f"TorqueProfile.tau[{i}]", f"WMR3NoSlip.tau[{i}]")
        s.connect(f"TorqueProfile.tau_rate[{i}]", f"WMR3NoSlip.tau_rate[{i}]")
        for c in "xyz":
            s.connect(f"WMR3NoSlip.contact[{i}].{c}", f"StabilityMonitor.contact[{i}].{c}")
    connect_monitor(s, "WMR3NoSlip")
    robot_parameters(s, "WMR3NoSlip", ("WMR3NoSlip",), ())
    return s


#: the robot as one FMU (:func:`build_container`): container output -> instance output
CONTAINER_OUTPUTS: dict[str, str] = {
    **{name: f"WMR3NoSlip.{name}" for name in ("x_c", "y_c", "z_c", "gamma", "beta", "alpha")},
    **{f"tau[{i}]": f"TorqueProfile.tau[{i}]" for i in (1, 2, 3)},
    "xi": "StabilityMonitor.xi",
}
# (not N[i]: a WMR3NoSlip output that feeds through from tau and goes nowhere inside; the
# container reads it after the step with the torques of t_n, so it is neither our value
# at t_n+1 nor at t_n: measured 3e-5 N off on the plane path)
#: container input -> the instance inputs it drives (the platform's disturbance)
CONTAINER_INPUTS: dict[str, tuple[str, ...]] = {
    f"{q}.{c}": (f"WMR3NoSlip.{q}.{c}",) for q in ("F_dist", "M_dist") for c in "xyz"}
#: model name of the container FMU
CONTAINER_NAME = "WMR3NoSlipRobot"


def build_container(fmu_dir: Path, out_fmu: Path | None = None) -> Path:
    """``out_fmu`` (default ``fmu_dir/WMR3NoSlipRobot.fmu``): the robot as one FMU
    (fmu-manipulation-toolbox's container, :mod:`wmr_fmi_tools.container`: Jacobi with
    the direct exchange at h = :data:`DEFAULT_STEP`)."""
    fmu_dir = Path(fmu_dir)
    out = Path(out_fmu) if out_fmu is not None else fmu_dir / f"{CONTAINER_NAME}.fmu"
    return build(wmr3_noslip_system(fmu_dir), out, CONTAINER_OUTPUTS, CONTAINER_INPUTS,
                 name=CONTAINER_NAME)


def build_system(fmu_dir: Path, out_ssp: Path) -> Path:
    """Validate the system and write it to ``out_ssp`` (FMUs copied in; F_dist/M_dist
    unconnected on purpose)."""
    return write_validated(wmr3_noslip_system(fmu_dir), out_ssp)


if __name__ == "__main__":
    main(build_system, "wmr3_noslip")
