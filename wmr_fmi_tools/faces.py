"""Faces shared by several FMUs, declared once: the controller face, the omni robot's parameters.

Bundled into every FMU (imports only numpy and, lazily, ``wmr_models``).
"""

from __future__ import annotations

import math

import numpy as np

from .slave import WmrSlave

#: the nine reference inputs of every controller (INTERFACES.md), units
CONTROLLER_REFS: tuple[tuple[str, str], ...] = (
    ("x_ref", "m"), ("y_ref", "m"), ("psi_ref", "rad"),
    ("vx_ref", "m/s"), ("vy_ref", "m/s"), ("psi_dot_ref", "rad/s"),
    ("ax_ref", "m/s2"), ("ay_ref", "m/s2"), ("psi_ddot_ref", "rad/s2"),
)
#: the six measured inputs of every controller
CONTROLLER_MEASURED: tuple[tuple[str, str], ...] = (
    ("x", "m"), ("y", "m"), ("psi", "rad"), ("vx", "m/s"), ("vy", "m/s"), ("psi_dot", "rad/s"),
)
#: all fifteen controller inputs, in the face's order
CONTROLLER_INPUTS: tuple[str, ...] = tuple(n for n, _ in CONTROLLER_REFS + CONTROLLER_MEASURED)


def declare_controller_inputs(slave: WmrSlave) -> None:
    """Register the fifteen controller inputs (trajectory reference and measurement)."""
    for name, unit in CONTROLLER_REFS:
        slave.input(name, 0.0, unit, f"desired trajectory: {name[:-4]}")
    for name, unit in CONTROLLER_MEASURED:
        slave.input(name, 0.0, unit, f"measured {name} in {{0}}")


def declare_robot_parameters(slave: WmrSlave, inertia: bool = True) -> None:
    """Register the omni robot's geometry (and mass) parameters, lecture defaults."""
    if inertia:
        slave.parameter("M_p", 50.0, "kg", 0.0, 1.0e6, "robot mass (> 0), wheels included")
        slave.parameter("I_p", 5.0, "kg.m2", 0.0, 1.0e6, "yaw inertia about the CoM (> 0)")
        slave.parameter("I_w", 2.0, "kg.m2", 0.0, 1.0e6, "spin inertia of each wheel (> 0)")
    slave.parameter("r", 0.1, "m", 0.0, 10.0, "wheel radius (> 0)")
    for i in range(1, 4):
        slave.parameter(f"L[{i}]", 0.5, "m", 0.0, 100.0, f"distance of wheel {i} from the centre")
    for i, a in enumerate((0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0), start=1):
        slave.parameter(f"a[{i}]", a, "rad", -10.0, 10.0, f"angular position of wheel {i}")


def controller_measured(slave: WmrSlave) -> tuple[np.ndarray, ...]:
    """``(ref_pose, ref_vel, ref_acc, pose, vel)`` arrays from the current inputs."""
    v = [slave.p(n) for n in CONTROLLER_INPUTS]
    return tuple(np.array(v[k:k + 3], dtype=float) for k in range(0, 15, 3))


def robot_from_parameters(slave: WmrSlave, h_com: float = 0.0):
    """:class:`wmr_models.omni.OmniRobot` from the parameters of :func:`declare_robot_parameters`.

    Without inertia parameters the lecture's mass properties are used (they do
    not enter the kinematic maps).
    """
    from wmr_models.omni import OmniGeometry, OmniRobot, PlatformInertia

    geo = OmniGeometry(r=slave.p("r"), L=tuple(slave.vec("L[{}]")), a=tuple(slave.vec("a[{}]")))
    if "M_p" in slave.specs:
        inertia = PlatformInertia(M_p=slave.p("M_p"), I_p=slave.p("I_p"),
                                  I_w=(slave.p("I_w"),) * 3)
    else:
        inertia = PlatformInertia()
    return OmniRobot(geometry=geo, inertia=inertia, h_com=h_com)


def gains_from_parameters(slave: WmrSlave):
    """:class:`wmr_models.controllers.Gains` from the parameters of :func:`declare_gains`."""
    from wmr_models import controllers as ctl

    return ctl.Gains(Kp=slave.p("Kp"), Kv=slave.p("Kv"), Ki=slave.p("Ki"),
                     tau_max=slave.p("tau_max"))


class IntegralErrorController(WmrSlave):
    """A controller whose state is the integral of the pose error ``X_d - X``.

    Exact under zero-order hold: the error is constant over the step.
    """

    #: integral of the pose error X_d - X (heading wrapped) [m.s, m.s, rad.s]
    STATE = ("_integral",)

    def _initial_state(self):
        self._integral = np.zeros(3)

    def _advance(self, t, h):
        from wmr_models import controllers as ctl

        ref_pose, _, _, pose, _ = controller_measured(self)
        self._integral = self._integral + h * ctl.integral_rate(ref_pose, pose)


def declare_gains(slave: WmrSlave) -> None:
    """Register the controller face's gains Kp, Kv, Ki and saturation tau_max."""
    from wmr_models import controllers as ctl

    slave.parameter("Kp", ctl.KP_LECTURE, "N/m", 0.0, 1.0e9,
                    "proportional gain (N/m on x, y; the same number in N.m/rad on psi)")
    slave.parameter("Kv", ctl.KV_LECTURE, "N.s/m", 0.0, 1.0e9,
                    "derivative gain (N.s/m on x, y; N.m.s/rad on psi)")
    slave.parameter("Ki", ctl.KI_LECTURE, "N/(m.s)", 0.0, 1.0e9,
                    "integral gain (N/(m.s) on x, y; N.m/(rad.s) on psi)")
    slave.parameter("tau_max", 1.0e6, "N.m", 0.0, 1.0e12, "torque saturation (> 0)")
