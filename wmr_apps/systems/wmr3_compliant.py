"""The compliant three-wheeled robot ``wmr3_compliant`` as an SSP system (INTERFACES.md).

Instances: ``TorqueProfile`` (tau_i = a_i + b_i t) -> ``WMR3Platform`` (bodies
without contact constraints) -> ``TorusContact1..3`` (contact point, gap,
normal force, slip velocities per wheel) <-> ``WheelTraction1..3`` (combined
slip on the peaked adhesion curve, mu_peak = 1) -> back to ``WMR3Platform``
(contact force F_c[i] at p[i]); ``StabilityMonitor`` on the three contact
points, the CoM and the net load.

Choices made here:

- Per wheel: TorusContact.omega_roll/v_long/N/v_slip_lat -> WheelTraction
  omega/v_roll/N/v_lat (WheelTraction ``r`` = r1 + r2 = 0.3 m, so ``r omega`` is
  the tread's surface speed); WheelTraction F_t/F_lat -> TorusContact F_t/F_lat;
  TorusContact F, p -> WMR3Platform F_c[i], p[i]. WMR3Platform's wheel outputs
  are states, so no algebraic loop closes through the platform; the
  contact-traction exchange is feedthrough both ways but acyclic per variable
  (F depends on F_t, F_t does not depend on F).
- The compliant contact and the slip traction are stiff (contact about
  300 rad/s per wheel, slip-force time constant about 0.1 ms at v_eps 0.1 m/s
  and 43 N per wheel): forces held over a macro step are explicit Euler on
  them and need h <= 5e-5 s. So the platform integrates them itself
  (:mod:`wmr_models.compliant_coupling`): per wheel TorusContact's n, p and
  law slopes dN_dgap, dN_dgap_rate and WheelTraction's combined-slip partials
  dF_*_d*, dF_*_dN, mu_max go to WMR3Platform's inputs of the same names
  [i]; WMR3Platform evaluates the tangent-plane contact and the linearised
  traction from its own state in :data:`N_SUB` ROS2 sub-steps per macro
  step. Default h = :data:`DEFAULT_STEP` = 0.01 s, set by accuracy (plane,
  2 s: pose within 1e-4 m and normal loads within 1 N RMS of the monolithic
  model, tests/test_cosim_compliant.py). F_c and p stay connected: with all
  dN_dgap inputs 0 the platform holds F_c over the step as before.
- System parameters, each one value bound to every instance that takes it
  (:func:`wmr_apps.systems.wmr3_parts.robot_parameters`, values from the library's
  records, :data:`MODEL` = ``wmr_models.wmr3_compliant.CompliantModel()``):
  ``terrain`` and its ``terrain_*`` shape on WMR3Platform and TorusContact1..3
  (:data:`TERRAIN_INSTANCES`; ``--set terrain=two-hills`` sets all four), ``r1``,
  ``r2`` on the same four, ``axle_length``, ``front_offset``, ``wheel_mass``,
  ``platform_mass`` on WMR3Platform, ``k_n``, ``c_n`` on TorusContact1..3 (``k_n``
  also on WMR3Platform, whose start on the springs uses it), and
  ``mu_peak``, ``slip_peak``, ``slide_ratio``, ``v_eps`` (:data:`TRACTION`) on
  WheelTraction1..3. ``WheelTraction.r`` is r1 + r2 (derived from the record when
  the system is built; a changed ``r1``/``r2`` does not reach it).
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
from wmr_models.wmr3_compliant import CompliantModel

__all__ = ["DEFAULT_STEP", "MODEL", "N_SUB", "ROBOT_MASS", "STOP_TIME", "TERRAIN_INSTANCES",
           "TORQUES", "TRACTION", "TREAD_RADIUS", "build_system", "wmr3_compliant_system"]

#: the library's compliant robot: geometry, mass model, contact law, adhesion curve, v_eps
MODEL = CompliantModel()
#: the traction parameters of the three wheels (system parameters)
TRACTION = {"mu_peak": MODEL.curve.mu_peak, "slip_peak": MODEL.curve.slip_peak,
            "slide_ratio": MODEL.curve.slide_ratio, "v_eps": MODEL.v_eps}
#: WheelTraction.r: the tread radius r1 + r2, so that ``r omega`` is the tread's speed
TREAD_RADIUS = MODEL.geom.wheel.r1 + MODEL.geom.wheel.r2
STOP_TIME = 1.0
DEFAULT_STEP = 0.01
#: WMR3Platform's ROS2 sub-steps per macro step (dt = 3.3 ms; 4 take 8 platform evaluations
#: per step instead of 6 and change the 2 s plane figures by 1e-7 m and 4e-3 N RMS,
#: tests/test_cosim_compliant.py)
N_SUB = 3
#: instances that carry the ``terrain`` parameter
TERRAIN_INSTANCES = ("WMR3Platform", "TorusContact1", "TorusContact2", "TorusContact3")
XYZ = "xyz"
#: TorusContact / WheelTraction outputs of the linearised coupling (WMR3Platform inputs [i])
CONTACT_SLOPES = ("dN_dgap", "dN_dgap_rate", "kappa_xx", "kappa_xy", "kappa_yy")
TRACTION_SLOPES = ("dF_t_domega", "dF_t_dv_roll", "dF_t_dv_lat", "dF_lat_domega",
                   "dF_lat_dv_roll", "dF_lat_dv_lat", "dF_t_dN", "dF_lat_dN", "mu_max")


def wmr3_compliant_system(fmu_dir: Path, linearised: bool = True) -> System:
    """Assemble the system from ``fmu_dir/<Name>.fmu`` (see module docstring).

    ``linearised=False``: without the coupling's connections (WMR3Platform holds F_c
    over the step; stable only for h <= 5e-5 s, the tests show why)."""
    fmu_dir = Path(fmu_dir)
    s = wmr3_system("wmr3_compliant", fmu_dir, "WMR3Platform", STOP_TIME, DEFAULT_STEP)
    if linearised:
        s.instances["WMR3Platform"].parameters["n_sub"] = N_SUB
    for i in (1, 2, 3):
        tc, wt = f"TorusContact{i}", f"WheelTraction{i}"
        s.add_instance(tc, fmu_dir / "TorusContact.fmu")
        s.add_instance(wt, fmu_dir / "WheelTraction.fmu", {"r": TREAD_RADIUS})
        s.connect(f"TorqueProfile.tau[{i}]", f"WMR3Platform.tau[{i}]")
        for c in XYZ:
            for out, inp in (("c", "c"), ("axle", "axle"), ("v_c", "v_c"), ("w", "w")):
                s.connect(f"WMR3Platform.{out}[{i}].{c}", f"{tc}.{inp}.{c}")
            s.connect(f"{tc}.F.{c}", f"WMR3Platform.F_c[{i}].{c}")
            s.connect(f"{tc}.p.{c}", f"WMR3Platform.p[{i}].{c}")
            s.connect(f"{tc}.p.{c}", f"StabilityMonitor.contact[{i}].{c}")
        for out, inp in (("omega_roll", "omega"), ("v_long", "v_roll"), ("N", "N"),
                         ("v_slip_lat", "v_lat")):  # fmt: skip
            s.connect(f"{tc}.{out}", f"{wt}.{inp}")
        s.connect(f"{wt}.F_t", f"{tc}.F_t")
        s.connect(f"{wt}.F_lat", f"{tc}.F_lat")
        if not linearised:
            continue
        # the linearised coupling: the local contact and traction model of wheel i
        for c in XYZ:
            s.connect(f"{tc}.n.{c}", f"WMR3Platform.n[{i}].{c}")
        for name in CONTACT_SLOPES:
            s.connect(f"{tc}.{name}", f"WMR3Platform.{name}[{i}]")
        for name in TRACTION_SLOPES:
            s.connect(f"{wt}.{name}", f"WMR3Platform.{name}[{i}]")
    connect_monitor(s, "WMR3Platform")
    contacts = TERRAIN_INSTANCES[1:]
    robot_parameters(s, "WMR3Platform", TERRAIN_INSTANCES, contacts)
    for key, value in (("k_n", MODEL.law.k_n), ("c_n", MODEL.law.c_n)):
        start = ("WMR3Platform.k_n",) if key == "k_n" else ()  # its start on the springs
        s.add_parameter(key, value, tuple(f"{i}.{key}" for i in contacts) + start)
    for key, value in TRACTION.items():
        s.add_parameter(key, value, tuple(f"WheelTraction{i}.{key}" for i in (1, 2, 3)))
    return s


def build_system(fmu_dir: Path, out_ssp: Path) -> Path:
    """Validate the system and write it to ``out_ssp`` (FMUs copied in; TorqueProfile.tau_rate
    unconnected on purpose)."""
    return write_validated(wmr3_compliant_system(fmu_dir), out_ssp)


if __name__ == "__main__":
    main(build_system, "wmr3_compliant")
