"""The flat-terrain omni robot ``omni3_flat`` as an SSP system (INTERFACES.md).

Instances: ``Trajectory``, ``Controller`` (any FMU with the controller face;
swap it with ``wmr-cosim run ... --swap Controller=path.fmu``), ``OmniPlatform``,
``WheelTraction1..3``, ``TerrainContact``, ``StabilityMonitor``.

Choices made here:

- The geometry and mass (:data:`GEOMETRY`) and the adhesion (:data:`TRACTION`)
  are system parameters, each one value bound to every instance variable that
  takes it (:func:`robot_parameters`): ``M_p`` -> OmniPlatform.M_p,
  TerrainContact.M_total, StabilityMonitor.mass; ``r`` -> OmniPlatform.r and
  WheelTraction1..3.r; ``h_com``, ``L[i]``, ``a[i]`` -> OmniPlatform and
  TerrainContact; ``I_p``, ``I_w`` -> OmniPlatform; ``mu_peak``, ``slip_peak``,
  ``slide_ratio``, ``v_eps`` -> WheelTraction1..3. A scenario or ``--set`` sets
  one by its name (``h_com = 0.5``).
- The reference choices of the monolithic cases (``wmr_apps.cases.omni_cases``)
  are written too, so co-simulation and monolithic runs are comparable:
  adhesion (:data:`TRACTION`: peaked curve, mu_peak 0.8, slip_peak 0.1,
  slide_ratio 0.7, v_eps 0.1 m/s) on every wheel, and the actuator limit
  ``Controller.tau_max`` = 10 N m. ``tau_max`` is the only controller
  parameter set: it is on the controller face (INTERFACES.md; the LTI builder
  adds it too), so a swapped controller needs nothing it may not have; its
  gains are the FMU defaults (the lecture's, same as the reference).
- The default trajectory is the reference circle (R = 2 m at 0.75 m/s,
  centre (0, 2)), the default experiment one revolution of it
  (:data:`CIRCLE_STOP_TIME`) under computed torque.
- ``F_dist`` / ``M_dist`` of the platform stay unconnected (0 by default).
- ``omni3_flat_io.ssp`` (also written by :func:`build_system`, from
  :func:`open_system`) is the same system opened up: every input nothing
  drives (the disturbances ``F_dist.x``, ``F_dist.y``, ``M_dist.z``, the wheels'
  lateral speeds ``WheelTraction{i}.v_lat``, the platform's interface Jacobian
  inputs ``dF_t_domega[i]``, ``dF_t_dv_roll[i]``) is a system input connector,
  and :data:`CONTAINER_OUTPUTS` (pose and velocity, motor torques, traction
  forces, tip-over margin) are system output connectors: what a container of
  the whole robot exposes (fmu-manipulation-toolbox reads them from the connections to system
  connectors). libcosim 0.11.2 and Ecos 0.7.2 refuse such connections, so
  ``omni3_flat.ssp``, the file for those tools, has none: it binds the system
  parameters in this master's annotation (:mod:`cosim.ssp_system`), the ``_io``
  file by SSP 1.0 connections from the system's parameter connectors.
- The default coupling: Jacobi with the consistent exchange (algebraic loop
  solved at every communication point) at h = 0.25 ms (:data:`DEFAULT_STEP`).
  The slip-traction force is stiff while a wheel's rolling speed is below
  v_eps (at the start from rest, and where a wheel's rolling speed crosses
  zero): dF_t/dv_roll ~ mu'(0) N / v_eps. Any explicit (zero-order-hold)
  coupling of F_t into the platform is then forward Euler on that fast mode.
  Measured on the reference circle: h = 1 ms and 0.8 ms chatter (F_t jumps
  between about +-130 N for the first 0.6 s, 145 N off the monolithic
  reference), 0.625 ms still does (87 N), 0.5 ms is at the edge (decaying
  alternation, 2.5 N), 0.25 ms does not (0.8 N, about 2x margin; the
  libcosim-style direct exchange, one step more lag in the loop, chatters at
  0.5 ms and is stable at 0.25 ms). ``tests/test_scenarios.py`` fails if the
  chatter returns. Libcosim annotation with ``numWorkerThreads="0"``.

The fast variant ``omni3_flat_linearised.ssp`` (written next to the plain one
by :func:`build_system`; ``linearised=True``) is the same model with three
changes, measured in ``bench/`` (docs/performance.md, docs/cosim.md):

- **Linearised traction coupling** (interface Jacobian): each
  ``WheelTraction{i}.dF_t_domega`` / ``dF_t_dv_roll`` is connected to
  ``OmniPlatform.dF_t_domega[i]`` / ``dF_t_dv_roll[i]``; the platform then
  integrates ``F_t`` to first order in its own state over the step, so the
  stiff slip-traction mode is resolved by its RK4 sub-steps instead of being
  held over the step: at least ``n_sub`` = :data:`FAST_N_SUB`, more where the
  platform's stability bound on the Jacobians asks
  (:meth:`wmr_models.omni_scalar.ScalarSlipDynamics.stable_substeps`: about 30 at
  standstill, where the fastest rate is 4055 1/s, a few while rolling).
  Step :data:`FAST_STEP` = 10 ms.
- **Sampled controller**: ``Controller`` and ``Trajectory`` step every
  :data:`FAST_CONTROL_MULTIPLE` macro steps (1: every 10 ms, a 100 Hz digital
  controller, torques held in between); the monolithic reference of this
  model is :func:`wmr_models.omni_sim.simulate_sampled` with the same period.
  (Measured on 9 s of the circle against that reference: h = 5 ms with the
  controller at multiple 2 gives 0.001 mm / 0.36 N, h = 10 ms 0.012 mm /
  0.41 N, h = 20 ms with a 50 Hz controller 0.037 mm / 1.1 N; 10 ms keeps the
  100 Hz controller with the fewest exchanges.)
"""

from __future__ import annotations

import warnings
from pathlib import Path

from cosim import CosimWarning, System
from cosim.ssp import write_ssp
from wmr_apps.cases import omni_cases as oc
from wmr_fmi_tools.container import build_container as build
from wmr_fmi_tools.faces import MEASURED_SIGNALS, REFERENCE_SIGNALS
from wmr_models.trajectory import Shape

#: the lecture's robot (the library's record, wmr_models.omni.OmniRobot())
GEOMETRY = {
    "M_p": oc.LECTURE_ROBOT.inertia.M_p, "I_p": oc.LECTURE_ROBOT.inertia.I_p,
    "I_w": oc.LECTURE_ROBOT.inertia.I_w[0], "r": oc.LECTURE_ROBOT.geometry.r,
    "h_com": oc.LECTURE_ROBOT.h_com, "L": oc.LECTURE_ROBOT.geometry.L,
    "a": oc.LECTURE_ROBOT.geometry.a,
}
#: adhesion and regularisation of the reference cases (wmr_apps.cases.omni_cases)
TRACTION = {k: oc.ROBOT_DEFAULTS[k] for k in ("mu_peak", "slip_peak", "slide_ratio", "v_eps")}
#: motor torque limit of the reference cases [N m]
TAU_MAX = oc.ROBOT_DEFAULTS["tau_max"]
#: reference circle: radius [m], speed [m/s]
CIRCLE = {"shape": int(Shape.CIRCLE), "radius": oc.CIRCLE_DEFAULTS["radius"],
          "speed": oc.CIRCLE_DEFAULTS["speed"]}
#: one revolution of the reference circle, rounded down to whole steps [s]
CIRCLE_STOP_TIME = 16.755
#: default communication step [s] (module docstring: no traction chatter)
DEFAULT_STEP = 2.5e-4
#: the linearised variant: macro step [s], platform RK4 sub-steps, controller multiple
FAST_STEP = 1.0e-2
FAST_N_SUB = 2
FAST_CONTROL_MULTIPLE = 1
#: the controller face (wmr_fmi_tools.faces): reference and measured signals
REF = tuple(name for name, _, _ in REFERENCE_SIGNALS)
POSE_VEL = tuple(name for name, _, _ in MEASURED_SIGNALS)


def omni3_flat_system(fmu_dir: Path, controller: str = "ComputedTorqueController",
                      linearised: bool = False) -> System:
    """Assemble the system from ``fmu_dir/<Name>.fmu`` (see module docstring)."""
    fmu_dir = Path(fmu_dir)
    s = System("omni3_flat_linearised" if linearised else "omni3_flat")
    s.experiment.stop_time = CIRCLE_STOP_TIME
    s.experiment.step_size = FAST_STEP if linearised else DEFAULT_STEP
    s.experiment.algorithm = "jacobi"
    s.add_instance("Trajectory", fmu_dir / "Trajectory.fmu", dict(CIRCLE))
    s.add_instance("Controller", fmu_dir / f"{controller}.fmu", {"tau_max": TAU_MAX})
    s.add_instance("OmniPlatform", fmu_dir / "OmniPlatform.fmu")
    for i in range(1, 4):
        s.add_instance(f"WheelTraction{i}", fmu_dir / "WheelTraction.fmu")
    s.add_instance("TerrainContact", fmu_dir / "TerrainContact.fmu")
    s.add_instance("StabilityMonitor", fmu_dir / "StabilityMonitor.fmu")
    robot_parameters(s)
    for name in REF:
        s.connect(f"Trajectory.{name}", f"Controller.{name}")
    for name in POSE_VEL:
        s.connect(f"OmniPlatform.{name}", f"Controller.{name}")
    for i in range(1, 4):
        w = f"WheelTraction{i}"
        s.connect(f"Controller.tau[{i}]", f"OmniPlatform.tau[{i}]")
        s.connect(f"OmniPlatform.omega[{i}]", f"{w}.omega")
        s.connect(f"OmniPlatform.v_roll[{i}]", f"{w}.v_roll")
        s.connect(f"TerrainContact.N[{i}]", f"{w}.N")
        s.connect(f"{w}.F_t", f"OmniPlatform.F_t[{i}]")
        if linearised:
            s.connect(f"{w}.dF_t_domega", f"OmniPlatform.dF_t_domega[{i}]")
            s.connect(f"{w}.dF_t_dv_roll", f"OmniPlatform.dF_t_dv_roll[{i}]")
    for name in ("x", "y", "psi", "ax", "ay"):
        s.connect(f"OmniPlatform.{name}", f"TerrainContact.{name}")
    for name in ("g_plane.x", "g_plane.y", "g_normal"):
        s.connect(f"TerrainContact.{name}", f"OmniPlatform.{name}")
    for i in range(1, 4):
        for c in "xyz":
            s.connect(f"TerrainContact.contact[{i}].{c}", f"StabilityMonitor.contact[{i}].{c}")
    for c in "xyz":
        s.connect(f"TerrainContact.com.{c}", f"StabilityMonitor.com.{c}")
        s.connect(f"OmniPlatform.f_r.{c}", f"StabilityMonitor.f_r.{c}")
        s.connect(f"OmniPlatform.n_r.{c}", f"StabilityMonitor.n_r.{c}")
    if linearised:
        s.instances["OmniPlatform"].parameters["n_sub"] = FAST_N_SUB
        if FAST_CONTROL_MULTIPLE > 1:
            for name in ("Trajectory", "Controller", "StabilityMonitor"):
                s.instances[name].step_multiple = FAST_CONTROL_MULTIPLE
    return s


WHEELS = tuple(f"WheelTraction{i}" for i in (1, 2, 3))


def robot_parameters(s: System) -> None:
    """The system parameters of the robot (module docstring): :data:`GEOMETRY` and
    :data:`TRACTION`, each bound to every instance variable that takes it."""
    g = GEOMETRY
    s.add_parameter("M_p", g["M_p"], ("OmniPlatform.M_p", "TerrainContact.M_total",
                                      "StabilityMonitor.mass"))
    s.add_parameter("I_p", g["I_p"], ("OmniPlatform.I_p",))
    s.add_parameter("I_w", g["I_w"], ("OmniPlatform.I_w",))
    s.add_parameter("r", g["r"], ("OmniPlatform.r", *(f"{w}.r" for w in WHEELS)))
    s.add_parameter("h_com", g["h_com"], ("OmniPlatform.h_com", "TerrainContact.h_com"))
    for key in ("L", "a"):
        for i in (1, 2, 3):
            name = f"{key}[{i}]"
            s.add_parameter(name, g[key][i - 1], (f"OmniPlatform.{name}",
                                                  f"TerrainContact.{name}"))
    for key, value in TRACTION.items():
        s.add_parameter(key, value, tuple(f"{w}.{key}" for w in WHEELS))


#: the robot as one FMU (:func:`build_container`): container output -> instance output
CONTAINER_OUTPUTS: dict[str, str] = {
    **{name: f"OmniPlatform.{name}" for name in POSE_VEL},
    **{f"tau[{i}]": f"Controller.tau[{i}]" for i in (1, 2, 3)},
    **{f"F_t[{i}]": f"WheelTraction{i}.F_t" for i in (1, 2, 3)},
    "xi": "StabilityMonitor.xi",
}
#: container input -> the instance inputs it drives (the platform's disturbance)
CONTAINER_INPUTS: dict[str, tuple[str, ...]] = {
    name: (f"OmniPlatform.{name}",) for name in ("F_dist.x", "F_dist.y", "M_dist.z")}
#: model name of the container FMU
CONTAINER_NAME = "Omni3Flat"


def build_container(fmu_dir: Path, out_fmu: Path | None = None,
                    controller: str | Path = "ComputedTorqueController") -> Path:
    """``out_fmu`` (default ``fmu_dir/Omni3Flat.fmu``): the whole robot as one FMU.

    The plain system (:func:`omni3_flat_system`, its parameters and step) in
    fmu-manipulation-toolbox's container (:mod:`wmr_fmi_tools.container`:
    Jacobi with the direct exchange at h = :data:`DEFAULT_STEP`), with
    :data:`CONTAINER_OUTPUTS` and :data:`CONTAINER_INPUTS`. ``controller``: an
    FMU name in ``fmu_dir`` or the path of any FMU with the controller face.
    """
    fmu_dir = Path(fmu_dir)
    s = omni3_flat_system(fmu_dir)
    ctl = Path(controller)
    if ctl.suffix != ".fmu":
        ctl = fmu_dir / f"{controller}.fmu"
    s.swap("Controller", ctl)
    out = Path(out_fmu) if out_fmu is not None else fmu_dir / f"{CONTAINER_NAME}.fmu"
    return build(s, out, CONTAINER_OUTPUTS, CONTAINER_INPUTS, name=CONTAINER_NAME)


def open_system(s: System) -> System:
    """``s`` with its free inputs as system inputs and the container's outputs
    (:data:`CONTAINER_OUTPUTS`) as system outputs (module docstring); returns ``s``."""
    s.expose_unconnected_inputs()
    for name, endpoint in CONTAINER_OUTPUTS.items():
        s.expose(endpoint, name)
    return s


def build_system(fmu_dir: Path, out_ssp: Path, controller: str = "ComputedTorqueController"
                 ) -> Path:
    """Validate the system and write it to ``out_ssp`` (FMUs copied in), the
    linearised variant to ``omni3_flat_linearised.ssp`` and the opened one to
    ``omni3_flat_io.ssp`` next to it (module docstring)."""
    out_ssp = Path(out_ssp)
    variants = ((True, False, out_ssp.with_name(f"{out_ssp.stem}_linearised.ssp")),
                (False, True, out_ssp.with_name(f"{out_ssp.stem}_io.ssp")),
                (False, False, out_ssp))
    for linearised, opened, path in variants:
        s = omni3_flat_system(fmu_dir, controller, linearised=linearised)
        if opened:
            open_system(s)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", CosimWarning)  # F_dist/M_dist unconnected on purpose
            s.validate()
        # the opened file has connections to system connectors anyway (not for libcosim /
        # Ecos): its system parameters are bound by SSP 1.0 connections too
        written = write_ssp(s, path, links="connections" if opened else "annotation")
    return written


if __name__ == "__main__":
    import sys

    root = Path(__file__).resolve().parents[2]
    print(build_system(root / "build" / "fmus", Path(sys.argv[1]) if len(sys.argv) > 1 else
                       root / "build" / "systems" / "omni3_flat.ssp"))
