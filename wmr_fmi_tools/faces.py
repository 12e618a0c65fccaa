"""Faces declared once: tables of variables, and the faces several FMUs share.

A face is a tuple of :class:`Var` rows (name, causality, type, unit, range,
default, dependencies, description); :func:`declare_face` registers the rows
on a :class:`~wmr_fmi_tools.slave.WmrSlave` in their order (their order is
the value-reference order). The FMU's variables, its README table
(:mod:`wmr_fmi_tools.docs`) and the check against ``INTERFACES.md``
(``tests/test_fmu_faces.py``) all come from the declarations.

Shared faces (``INTERFACES.md``, "Controllers"):

* :data:`REFERENCE_SIGNALS`: the nine desired-trajectory signals, outputs of
  ``Trajectory`` (:func:`reference_outputs`) and inputs of every controller;
* :data:`MEASURED_SIGNALS`: the six measured pose and velocity signals;
* :func:`controller_inputs_face`: the fifteen controller inputs;
* :func:`robot_face`, :func:`wheel_layout_face`: the omni robot's parameters,
  defaults from the library's record of the lecture's robot
  (``wmr_models.omni.LECTURE_ROBOT``), never written here;
* :func:`gains_face`: Kp, Kv, Ki (the lecture's, ``wmr_models.controllers``)
  and tau_max.

Bundled into every FMU (imports numpy and ``wmr_models``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from wmr_models import controllers as ctl
from wmr_models.omni import LECTURE_ROBOT, OmniGeometry, OmniRobot, PlatformInertia
from wmr_models.terrain import BUILTIN_TERRAINS, TERRAIN_PARAMETERS, load_terrain
from wmr_models.torus_wheel import TorusWheel
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia

from .slave import WmrSlave


@dataclass(frozen=True)
class Var:
    """One row of a face table.

    ``kind`` is the FMI type; ``unit`` ``"1"`` for dimensionless Reals (no
    unit for Integer/Boolean); ``lo``/``hi`` the allowed range of a
    parameter; ``start`` its default (a parameter's or an input's);
    ``depends`` the inputs an output feeds through from (``()``: a state).
    """

    name: str
    causality: str
    unit: str | None = "1"
    start: Any = 0.0
    lo: float | None = None
    hi: float | None = None
    description: str = ""
    kind: str = "Real"
    depends: tuple[str, ...] = ()
    variability: str = "fixed"


def declare_face(slave: WmrSlave, face: tuple[Var, ...]) -> None:
    """Register every row of ``face`` on ``slave``, in order."""
    for v in face:
        if v.causality == "parameter":
            slave.parameter(v.name, v.start, v.unit, v.lo, v.hi, v.description, kind=v.kind,
                            variability=v.variability)
        elif v.causality == "input":
            slave.input(v.name, v.start, v.unit, v.description)
        elif v.causality == "output":
            slave.output(v.name, v.unit, v.depends, v.description, kind=v.kind)
        else:
            raise ValueError(f"face row {v.name}: unknown causality {v.causality!r}")


# ---------------------------------------------------------------------- signals
#: (name, unit, meaning) of the desired-trajectory signals, in the face's order
REFERENCE_SIGNALS: tuple[tuple[str, str, str], ...] = tuple(
    (f"{q}_ref", unit, q) for q, unit in (
        ("x", "m"), ("y", "m"), ("psi", "rad"), ("vx", "m/s"), ("vy", "m/s"),
        ("psi_dot", "rad/s"), ("ax", "m/s2"), ("ay", "m/s2"), ("psi_ddot", "rad/s2")))
#: (name, unit, meaning) of the measured pose and velocity in {0}
MEASURED_SIGNALS: tuple[tuple[str, str, str], ...] = tuple(
    (q, unit, q) for q, unit in (("x", "m"), ("y", "m"), ("psi", "rad"), ("vx", "m/s"),
                                 ("vy", "m/s"), ("psi_dot", "rad/s")))
#: the nine reference inputs of every controller, (name, unit)
CONTROLLER_REFS: tuple[tuple[str, str], ...] = tuple((n, u) for n, u, _ in REFERENCE_SIGNALS)
#: the six measured inputs of every controller, (name, unit)
CONTROLLER_MEASURED: tuple[tuple[str, str], ...] = tuple((n, u) for n, u, _ in MEASURED_SIGNALS)
#: all fifteen controller inputs, in the face's order
CONTROLLER_INPUTS: tuple[str, ...] = tuple(n for n, _ in CONTROLLER_REFS + CONTROLLER_MEASURED)
#: the controller outputs
CONTROLLER_OUTPUTS: tuple[str, ...] = ("tau[1]", "tau[2]", "tau[3]")


def reference_outputs() -> tuple[Var, ...]:
    """``Trajectory``'s outputs: the reference signals as states of time."""
    return tuple(Var(n, "output", u, description=f"desired {m} at the current time")
                 for n, u, m in REFERENCE_SIGNALS)


def controller_inputs_face() -> tuple[Var, ...]:
    """The fifteen controller inputs (trajectory reference and measurement)."""
    return (*(Var(n, "input", u, description=f"desired trajectory: {m}")
              for n, u, m in REFERENCE_SIGNALS),
            *(Var(n, "input", u, description=f"measured {m} in {{0}}")
              for n, u, m in MEASURED_SIGNALS))


def torque_outputs(depends: tuple[str, ...] = CONTROLLER_INPUTS) -> tuple[Var, ...]:
    """The controller outputs ``tau[1..3]``, feeding through from ``depends``."""
    return tuple(Var(f"tau[{i}]", "output", "N.m", depends=tuple(depends),
                     description=f"torque on wheel {i}") for i in (1, 2, 3))


# ---------------------------------------------------------------------- parameters
def wheel_layout_face() -> tuple[Var, ...]:
    """``L[1..3]``, ``a[1..3]``: where the wheels sit (lecture defaults)."""
    geo = LECTURE_ROBOT.geometry
    return (*(Var(f"L[{i}]", "parameter", "m", geo.L[i - 1], 0.0, 100.0,
                  f"distance of wheel {i} from the centre") for i in (1, 2, 3)),
            *(Var(f"a[{i}]", "parameter", "rad", geo.a[i - 1], -10.0, 10.0,
                  f"angular position of wheel {i}") for i in (1, 2, 3)))


def robot_face(inertia: bool = True) -> tuple[Var, ...]:
    """The omni robot's mass (optional), wheel radius and layout (lecture defaults)."""
    m = LECTURE_ROBOT.inertia
    mass = (Var("M_p", "parameter", "kg", m.M_p, 0.0, 1.0e6, "robot mass (> 0), wheels included"),
            Var("I_p", "parameter", "kg.m2", m.I_p, 0.0, 1.0e6,
                "yaw inertia about the CoM (> 0)"),
            Var("I_w", "parameter", "kg.m2", m.I_w[0], 0.0, 1.0e6,
                "spin inertia of each wheel (> 0)")) if inertia else ()
    r = Var("r", "parameter", "m", LECTURE_ROBOT.geometry.r, 0.0, 10.0, "wheel radius (> 0)")
    return (*mass, r, *wheel_layout_face())


def gains_face() -> tuple[Var, ...]:
    """The controller face's gains Kp, Kv, Ki and saturation tau_max."""
    return (
        Var("Kp", "parameter", "N/m", ctl.KP_LECTURE, 0.0, 1.0e9,
            "proportional gain (N/m on x, y; the same number in N.m/rad on psi)"),
        Var("Kv", "parameter", "N.s/m", ctl.KV_LECTURE, 0.0, 1.0e9,
            "derivative gain (N.s/m on x, y; N.m.s/rad on psi)"),
        Var("Ki", "parameter", "N/(m.s)", ctl.KI_LECTURE, 0.0, 1.0e9,
            "integral gain (N/(m.s) on x, y; N.m/(rad.s) on psi)"),
        Var("tau_max", "parameter", "N.m", ctl.TAU_MAX_NONE, 0.0, 1.0e12,
            "torque saturation (> 0)"),
    )


# ---------------------------------------------------------------------- helpers
def declare_controller_inputs(slave: WmrSlave) -> None:
    """Register the fifteen controller inputs (trajectory reference and measurement)."""
    declare_face(slave, controller_inputs_face())


def declare_robot_parameters(slave: WmrSlave, inertia: bool = True) -> None:
    """Register the omni robot's geometry (and mass) parameters, lecture defaults."""
    declare_face(slave, robot_face(inertia))


def declare_gains(slave: WmrSlave) -> None:
    """Register the controller face's gains Kp, Kv, Ki and saturation tau_max."""
    declare_face(slave, gains_face())


def controller_measured(slave: WmrSlave) -> tuple[np.ndarray, ...]:
    """``(ref_pose, ref_vel, ref_acc, pose, vel)`` arrays from the current inputs."""
    v = [slave.p(n) for n in CONTROLLER_INPUTS]
    return tuple(np.array(v[k:k + 3], dtype=float) for k in range(0, 15, 3))


def robot_from_parameters(slave: WmrSlave, h_com: float = 0.0):
    """:class:`wmr_models.omni.OmniRobot` from the parameters of :func:`robot_face`.

    Without inertia parameters the lecture's mass properties are used (they do
    not enter the kinematic maps).
    """
    geo = OmniGeometry(r=slave.p("r"), L=tuple(slave.vec("L[{}]")), a=tuple(slave.vec("a[{}]")))
    if "M_p" in slave.specs:
        inertia = PlatformInertia(M_p=slave.p("M_p"), I_p=slave.p("I_p"),
                                  I_w=(slave.p("I_w"),) * 3)
    else:
        inertia = PlatformInertia()
    return OmniRobot(geometry=geo, inertia=inertia, h_com=h_com)


def gains_from_parameters(slave: WmrSlave) -> ctl.Gains:
    """:class:`wmr_models.controllers.Gains` from the parameters of :func:`gains_face`."""
    return ctl.Gains(Kp=slave.p("Kp"), Kv=slave.p("Kv"), Ki=slave.p("Ki"),
                     tau_max=slave.p("tau_max"))


class ControllerSlave(WmrSlave):
    """A controller with the controller face: gains, robot parameters, 15 inputs, 3 torques.

    Declares, in this order: :func:`gains_face`, :func:`robot_face` (with the
    mass properties when ``INERTIA``), the subclass's own parameters
    (:meth:`_declare_parameters`), :func:`controller_inputs_face` and
    :func:`torque_outputs` feeding through from ``TORQUE_DEPENDS``. ``_build``
    makes ``self._robot`` and ``self._gains``; a subclass implements
    ``_torques(ref_pose, ref_vel, ref_acc, pose, vel)``.
    """

    INERTIA: bool = True
    TORQUE_DEPENDS: tuple[str, ...] = CONTROLLER_INPUTS

    def _declare(self):
        declare_gains(self)
        declare_robot_parameters(self, inertia=self.INERTIA)
        self._declare_parameters()
        declare_controller_inputs(self)
        declare_face(self, torque_outputs(self.TORQUE_DEPENDS))

    def _declare_parameters(self) -> None:
        """Parameters of the law itself (none by default)."""

    def _build(self):
        self._robot = robot_from_parameters(self)
        self._gains = gains_from_parameters(self)

    def _torques(self, ref_pose, ref_vel, ref_acc, pose, vel) -> np.ndarray:
        raise NotImplementedError

    def _outputs(self):
        tau = self._torques(*controller_measured(self))
        return {name: float(tau[i]) for i, name in enumerate(CONTROLLER_OUTPUTS)}


class IntegralErrorController(ControllerSlave):
    """A controller whose state is the integral of the pose error ``X_d - X``.

    Exact under zero-order hold: the error is constant over the step.
    """

    #: integral of the pose error X_d - X (heading wrapped) [m.s, m.s, rad.s]
    STATE = ("_integral",)

    def _initial_state(self):
        self._integral = np.zeros(3)

    def _advance(self, t, h):
        ref_pose, _, _, pose, _ = controller_measured(self)
        self._integral = self._integral + h * ctl.integral_rate(ref_pose, pose)


# ---------------------------------------------------------------------- uneven terrain (wmr3)
def declare_terrain(slave: WmrSlave, default: str = "plane") -> None:
    """Register the ``terrain`` String parameter and every built-in's ``terrain_*`` shape
    parameter (INTERFACES.md, "Terrain"; :func:`wmr_models.terrain.load_terrain`)."""
    slave.parameter("terrain", default, None, description=(
        f"built-in terrain ({', '.join(BUILTIN_TERRAINS)}) or an elevation file (grid or "
        "point CSV, .npy, .npz; relative paths: resources/ first)"), kind="String")
    units = {"terrain_slope": "rad", "terrain_seed": "1"}
    seen: dict[str, float] = {}
    for name, shape in TERRAIN_PARAMETERS.items():
        for key, value in shape.items():
            if key not in seen:
                seen[key] = value
                lo, hi = (0.0, 1.0e9) if key == "terrain_seed" else (-1.0e3, 1.0e3)
                slave.parameter(key, value, units.get(key, "m"), lo, hi,
                                f"shape parameter of the built-in terrain(s) using it ({name})")


def terrain_from_parameters(slave: WmrSlave):
    """The terrain surface named by the parameters of :func:`declare_terrain`."""
    shape = {k: slave.p(k) for k in slave.specs if k.startswith("terrain_")}
    search = [slave.resources] if slave.resources else []
    return load_terrain(slave.p("terrain"), shape, search=search)


def declare_wmr3_geometry(slave: WmrSlave) -> None:
    """Register the three-wheeled robot's geometry and initial pose (defaults: the
    library's record, :class:`wmr_models.wmr3.WMR3Geometry`; heading along +y)."""
    geo = WMR3Geometry()
    par = slave.parameter
    par("axle_length", geo.axle_length, "m", 0.0, 100.0,
        "rear axle length |C1 C2| (> 2 (r1 + r2))")
    par("front_offset", geo.front_offset, "m", 0.0, 100.0,
        "front wheel centre ahead of the rear axle")
    par("r1", geo.wheel.r1, "m", 0.0, 10.0, "torus tube radius (< r2)")
    par("r2", geo.wheel.r2, "m", 0.0, 10.0, "torus centre-circle radius")
    par("wheel_mass", geo.wheel.mass, "kg", 0.0, 1.0e6, "mass of each wheel (> 0)")
    par("x_c0", 0.0, "m", -1.0e6, 1.0e6, "initial platform centroid x in {0}")
    par("y_c0", 0.0, "m", -1.0e6, 1.0e6, "initial platform centroid y in {0}")
    par("gamma0", math.pi / 2, "rad", -10.0, 10.0, "initial heading (yaw)")


def wmr3_geometry_from_parameters(slave: WmrSlave):
    """:class:`wmr_models.wmr3.WMR3Geometry` from :func:`declare_wmr3_geometry`'s parameters."""
    wheel = TorusWheel(r1=slave.p("r1"), r2=slave.p("r2"), mass=slave.p("wheel_mass"))
    return WMR3Geometry(slave.p("axle_length"), slave.p("front_offset"), wheel)


def declare_wmr3_inertia(slave: WmrSlave) -> None:
    """Register the three-wheeled robot's mass, joint and actuator parameters (lecture
    defaults: the library's record, :class:`wmr_models.wmr3.WMR3Inertia`; the steering
    link, damper and rotor inertias are ours, wmr_models.wmr3.dynamics)."""
    ine = WMR3Inertia()
    par = slave.parameter
    par("platform_mass", ine.platform_mass, "kg", 0.0, 1.0e6, "platform mass (> 0)")
    par("k_s", ine.tilt_stiffness, "N.m/rad", 0.0, 1.0e9, "tilt spring stiffness")
    par("c_s", ine.tilt_damping, "N.m.s/rad", 0.0, 1.0e9, "tilt damper")
    par("steering_inertia", ine.steering_inertia, "kg.m2", 0.0, 1.0e6,
        "steering link about its axis")
    par("steering_damping", ine.steering_damping, "N.m.s/rad", 0.0, 1.0e9,
        "steering joint viscous friction")
    for i, j in enumerate(ine.rotor_inertias, start=1):
        par(f"rotor_inertia[{i}]", j, "kg.m2", 0.0, 1.0e6,
            f"reflected rotor inertia of actuator {i} (theta_1, theta_2, phi_3)")
    par("g", ine.gravity, "m/s2", 0.0, 1000.0, "gravity along -z of {0}")


def declare_wmr3_torques(slave: WmrSlave) -> None:
    """Register the three actuator torque inputs ``tau[1..3]``."""
    for i, w in enumerate(("rear wheel 1", "rear wheel 2", "front steering"), start=1):
        slave.input(f"tau[{i}]", 0.0, "N.m", f"actuator torque on {w}")


def wmr3_inertia_from_parameters(slave: WmrSlave):
    """:class:`wmr_models.wmr3.WMR3Inertia` from :func:`declare_wmr3_inertia`'s
    parameters."""
    return WMR3Inertia(
        platform_mass=slave.p("platform_mass"), tilt_stiffness=slave.p("k_s"),
        tilt_damping=slave.p("c_s"), gravity=slave.p("g"),
        steering_inertia=slave.p("steering_inertia"),
        steering_damping=slave.p("steering_damping"),
        rotor_inertias=tuple(slave.vec("rotor_inertia[{}]")))


#: The three-wheeled robot's platform pose outputs: (name, unit, what), the state x[0:6].
WMR3_POSE = (("x_c", "m", "platform centroid x"), ("y_c", "m", "platform centroid y"),
             ("z_c", "m", "platform centroid z"), ("gamma", "rad", "yaw (Z)"),
             ("beta", "rad", "pitch (Y)"), ("alpha", "rad", "roll (X)"))


def declare_wmr3_robot(slave: WmrSlave, inertia: bool = True) -> None:
    """Register the terrain, the three-wheeled robot's geometry and (``inertia``) its mass
    model: :func:`declare_terrain`, :func:`declare_wmr3_geometry`, :func:`declare_wmr3_inertia`."""
    declare_terrain(slave)
    declare_wmr3_geometry(slave)
    if inertia:
        declare_wmr3_inertia(slave)


def wmr3_robot_from_parameters(slave: WmrSlave, inertia: bool = True) -> tuple:
    """(geometry, ground[, inertia]) from :func:`declare_wmr3_robot`'s parameters."""
    out = (wmr3_geometry_from_parameters(slave), terrain_from_parameters(slave))
    return (*out, wmr3_inertia_from_parameters(slave)) if inertia else out


def declare_wmr3_pose(slave: WmrSlave) -> None:
    """Register the platform pose outputs :data:`WMR3_POSE` (states)."""
    for n, u, d in WMR3_POSE:
        slave.output(n, u, (), f"{d} in {{0}} (state)")


def wmr3_pose_outputs(x) -> dict[str, float]:
    """The values of :func:`declare_wmr3_pose`'s outputs from the state x."""
    return {n: float(x[k]) for k, (n, _, _) in enumerate(WMR3_POSE)}


def declare_wmr3_joints(slave: WmrSlave) -> None:
    """Register the joint outputs of the dynamic models: theta[1..3], theta_dot[1..3],
    delta[1..2], phi_3, phi_3_dot (states)."""
    out = slave.output
    for i in range(1, 4):
        out(f"theta[{i}]", "rad", (), f"wheel {i} rotation (state)")
    for i in range(1, 4):
        out(f"theta_dot[{i}]", "rad/s", (), f"wheel {i} rotation rate (state)")
    out("delta[1]", "rad", (), "lateral tilt of rear wheel 1 (state)")
    out("delta[2]", "rad", (), "lateral tilt of rear wheel 2 (state)")
    out("phi_3", "rad", (), "front steering angle (state)")
    out("phi_3_dot", "rad/s", (), "front steering rate (state)")


def declare_wmr3_wheel_points(slave: WmrSlave) -> None:
    """Register contact[i].x/y/z (ground contact points) and centre[i].x/y/z (wheel centres)."""
    for name, what in (("contact", "ground contact point of wheel"), ("centre", "centre of wheel")):
        for i in range(1, 4):
            for c in "xyz":
                slave.output(f"{name}[{i}].{c}", "m", (), f"{what} {i}, {c}")


def declare_wmr3_net_load(slave: WmrSlave, depends: tuple[str, ...]) -> None:
    """Register com.x/y/z (a state output) and the net load at the CoM, f_r.x/y/z and
    n_r.x/y/z (support reactions excluded), which depend on the inputs ``depends``."""
    for c in "xyz":
        slave.output(f"com.{c}", "m", (), f"centre of mass of the robot, {c}")
    for c in "xyz":
        slave.output(f"f_r.{c}", "N", depends, f"net force at the CoM (no support reactions), {c}")
    for c in "xyz":
        slave.output(f"n_r.{c}", "N.m", depends, f"net moment about the CoM (no reactions), {c}")
