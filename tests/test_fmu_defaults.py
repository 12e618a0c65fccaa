"""Defaults in one place: every FMU parameter default and every system value that has a
counterpart in the library is the library record's value.

The reference is the record itself (``wmr_models``: ``OmniRobot`` via ``LECTURE_ROBOT``,
``PlaneGravity``, the adhesion curves, ``TractionModel``, ``TorusWheel``,
``ContactLaw``, ``WMR3Geometry``, ``WMR3Inertia``, ``TERRAIN_PARAMETERS``,
``Trajectory``, ``Gains``, ``LQRDesign``, ``CompliantModel``), read from the built
FMUs' model descriptions and the built ``.ssp`` files. A start value is written as
text, so the comparison allows 1e-15 relative (the text's rounding); a record with one
field changed is reported by the same check (planted below), so it can fail.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest

from wmr_models import controllers as ctl
from wmr_models.compliant_contact import ContactLaw
from wmr_models.constants import G_EARTH
from wmr_models.omni import LECTURE_ROBOT, PlaneGravity
from wmr_models.terrain import TERRAIN_PARAMETERS
from wmr_models.torus_wheel import TorusWheel
from wmr_models.traction import Burckhardt, Dugoff, Pacejka, PeakedCurve, TractionModel
from wmr_models.trajectory import Trajectory
from wmr_models.wmr3 import WMR3Geometry, WMR3Inertia
from wmr_models.wmr3.outputs import SLIP_LIMIT, VALID_MU
from wmr_models.wmr3_compliant import CompliantModel

pytestmark = [pytest.mark.fmu]
ROOT = Path(__file__).resolve().parents[1]
FMUS = ROOT / "build" / "fmus"
SYSTEMS = ROOT / "build" / "systems"


def omni_robot(robot=LECTURE_ROBOT) -> dict:
    g, m = robot.geometry, robot.inertia
    return {"M_p": m.M_p, "I_p": m.I_p, "I_w": m.I_w[0], "r": g.r, "h_com": robot.h_com,
            **{f"L[{i}]": g.L[i - 1] for i in (1, 2, 3)},
            **{f"a[{i}]": g.a[i - 1] for i in (1, 2, 3)}}


def wmr3_robot(geo: WMR3Geometry | None = None, ine: WMR3Inertia | None = None) -> dict:
    geo, ine = geo or WMR3Geometry(), ine or WMR3Inertia()
    return {"axle_length": geo.axle_length, "front_offset": geo.front_offset,
            "r1": geo.wheel.r1, "r2": geo.wheel.r2, "wheel_mass": geo.wheel.mass,
            "platform_mass": ine.platform_mass, "k_s": ine.tilt_stiffness,
            "c_s": ine.tilt_damping, "steering_inertia": ine.steering_inertia,
            "steering_damping": ine.steering_damping, "g": ine.gravity,
            **{f"rotor_inertia[{i}]": ine.rotor_inertias[i - 1] for i in (1, 2, 3)}}


TERRAIN = {"terrain": "plane", **{k: v for s in TERRAIN_PARAMETERS.values() for k, v in s.items()}}


def _fields(record, *names) -> dict:
    return {n: getattr(record, n) for n in names}


def expected() -> dict[str, dict]:
    """FMU -> {parameter: the library's value}."""
    omni = omni_robot()
    robot_only = {k: v for k, v in omni.items() if k != "h_com"}  # the controllers' face
    plane = PlaneGravity()
    wheel, law = TorusWheel(), ContactLaw()
    traj = Trajectory()
    gains = ctl.Gains()
    lqr = {f.name: f.default for f in dataclasses.fields(ctl.LQRDesign)
           if f.name in ("q_int", "q_pos", "q_vel", "r_tau")}
    controller = {"Kp": gains.Kp, "Kv": gains.Kv, "Ki": gains.Ki, "tau_max": gains.tau_max}
    return {
        "OmniPlatform": omni,
        "TerrainContact": {"M_total": omni["M_p"], "h_com": omni["h_com"], "g": plane.g,
                           "slope": plane.slope, "slope_dir": plane.slope_dir,
                           **{k: v for k, v in omni.items() if k[0] in "La"}},
        "StabilityMonitor": {"mass": omni["M_p"]},
        "WheelTraction": {"r": omni["r"], "v_eps": TractionModel(PeakedCurve()).v_eps,
                          **_fields(PeakedCurve(), "mu_peak", "slip_peak", "slide_ratio"),
                          **_fields(Burckhardt(), "c1", "c2", "c3"),
                          **_fields(Pacejka(), "B", "C", "E"),
                          **_fields(Dugoff(), "c_stiff", "decay")},
        "TorusContact": {"r1": wheel.r1, "r2": wheel.r2, "k_n": law.k_n, "c_n": law.c_n,
                         **TERRAIN},
        "WMR3Platform": {**wmr3_robot(), **TERRAIN},
        "WMR3NoSlip": {**wmr3_robot(), **TERRAIN, "mu": VALID_MU, "slip_limit": SLIP_LIMIT},
        "Trajectory": {"shape": int(traj.shape), **_fields(traj, "speed", "radius", "x0", "y0",
                                                            "psi0", "heading", "ramp_time")},
        "ComputedTorqueController": {**robot_only, **controller},
        "PIDController": {"tau_max": gains.tau_max, "Kp": gains.Kp, "Kv": gains.Kv,
                          "Ki": gains.Ki},
        "LQRController": {**robot_only, **lqr, "tau_max": gains.tau_max},
    }


def _same(a, b) -> bool:
    if isinstance(b, str) or isinstance(a, str):
        return a == b
    return math.isclose(float(a), float(b), rel_tol=1e-15, abs_tol=1e-300)


def mismatches(values: dict, want: dict) -> list[str]:
    """The names in ``want`` whose value in ``values`` differs (or is missing)."""
    return [f"{k}: {values.get(k)!r} != library {v!r}" for k, v in want.items()
            if k not in values or not _same(values[k], v)]


def _starts(fmu: str) -> dict:
    from cosim.system import load_fmu_info

    info = load_fmu_info(FMUS / f"{fmu}.fmu")
    return {n: v.start for n, v in info.variables.items() if v.causality == "parameter"}


@pytest.mark.parametrize("fmu", sorted(expected()))
def test_fmu_default_is_the_library_record(fmu):
    assert mismatches(_starts(fmu), expected()[fmu]) == []


def test_a_changed_record_is_reported():
    """The check can fail: a record with one field changed differs from the FMU."""
    changed = dataclasses.replace(LECTURE_ROBOT, h_com=0.3)
    assert mismatches(_starts("OmniPlatform"), omni_robot(changed)) == \
        ["h_com: 0.2 != library 0.3"]
    heavier = dataclasses.replace(WMR3Inertia(), platform_mass=11.0)
    assert len(mismatches(_starts("WMR3Platform"), wmr3_robot(ine=heavier))) == 1


def _system_values(name: str):
    from cosim.ssp import read_ssp

    return read_ssp(SYSTEMS / f"{name}.ssp")


def test_system_values_are_the_library_records():
    """The built systems' own values (system parameters and the derived instance values)."""
    omni = _system_values("omni3_flat")
    assert mismatches(omni.parameter_values, {
        **omni_robot(), **_fields(PeakedCurve(), "mu_peak", "slip_peak", "slide_ratio"),
        "v_eps": TractionModel(PeakedCurve()).v_eps}) == []
    model = CompliantModel()
    ine, geo = model.inertia, model.geom
    comp = _system_values("wmr3_compliant")
    robot = {k: v for k, v in wmr3_robot(geo, ine).items()
             if k in ("axle_length", "front_offset", "r1", "r2", "wheel_mass", "platform_mass")}
    assert mismatches(comp.parameter_values, {
        **robot, **TERRAIN, "k_n": model.law.k_n, "c_n": model.law.c_n,
        "mu_peak": model.curve.mu_peak, "slip_peak": model.curve.slip_peak,
        "slide_ratio": model.curve.slide_ratio, "v_eps": model.v_eps}) == []
    total = ine.platform_mass + 3 * geo.wheel.mass  # the monitor's (informational) mass
    for s in (comp, _system_values("wmr3_noslip")):
        assert s.instance_values("StabilityMonitor")["mass"] == total
    assert all(comp.instance_values(f"WheelTraction{i}")["r"] == geo.wheel.r1 + geo.wheel.r2
               for i in (1, 2, 3))
    noslip = _system_values("wmr3_noslip")
    assert mismatches(noslip.parameter_values, {**robot, **TERRAIN}) == []


def test_one_gravity_in_the_library():
    """One name for standard gravity: every record's default is G_EARTH."""
    assert PlaneGravity().g == WMR3Inertia().gravity == G_EARTH


def test_monitor_start_contacts_are_the_lecture_wheel_positions():
    """StabilityMonitor's contact start values: the record's wheel positions (as rounded
    to 16 digits in its stored face) to 1e-15 m, and the start load its weight."""
    from cosim.system import load_fmu_info

    v = load_fmu_info(FMUS / "StabilityMonitor.fmu").variables
    for i, (x, y) in enumerate(LECTURE_ROBOT.geometry.wheel_positions, start=1):
        assert abs(v[f"contact[{i}].x"].start - x) < 1e-15
        assert abs(v[f"contact[{i}].y"].start - y) < 1e-15
    assert v["f_r.z"].start == -LECTURE_ROBOT.inertia.M_p * G_EARTH
    assert v["com.z"].start == LECTURE_ROBOT.h_com
