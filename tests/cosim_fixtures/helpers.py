"""Shared pieces of the cosim tests: fixture FMUs and small systems."""

from __future__ import annotations

import zipfile
from pathlib import Path

import pytest

from cosim import System

from .build import cached_fixture_fmus

#: the robot FMUs (build_fmus.py) and the marks of tests that need them built
ROBOT_FMU_DIR = Path(__file__).resolve().parents[2] / "build" / "fmus"
ROBOT_FMUS = ("Trajectory", "ComputedTorqueController", "PIDController", "OmniPlatform",
              "WheelTraction", "TerrainContact", "StabilityMonitor")
#: marks of a module that needs the robot FMUs: tests/conftest.py builds missing or
#: stale ones before the first test (or stops the session saying what to run); no skip
NEEDS_ROBOT_FMUS = [pytest.mark.fmu]


def fmus() -> dict[str, Path]:
    return cached_fixture_fmus()


def decay_system(a: float = 2.0, y0: float = 1.0) -> System:
    """y' = -a y split as Integrator <-> Gain(-a): Jacobi = explicit Euler."""
    f = fmus()
    s = System("decay")
    s.add_instance("I", f["CosimIntegrator"], {"y0": y0})
    s.add_instance("G", f["CosimGain"], {"k": -a})
    s.connect("I.y", "G.u")
    s.connect("G.y", "I.u")
    return s


def decay_ssp(path, step_size: float = 0.01, stop_time: float = 1.0):
    """:func:`decay_system` written as an ``.ssp`` at ``path`` with the given experiment."""
    from cosim.ssp import write_ssp

    s = decay_system()
    s.experiment.step_size = step_size
    s.experiment.stop_time = stop_time
    return write_ssp(s, path)


def chain_system(w: float = 5.0) -> System:
    """src -> g -> i declared in reverse order: i.y' = 3 sin(w t) (units overridden)."""
    f = fmus()
    s = System("chain")
    s.add_instance("i", f["CosimIntegrator"])
    s.add_instance("g", f["CosimGain"], {"k": 3.0})
    s.add_instance("src", f["CosimSource"], {"c": 0.0, "A": 1.0, "w": w})
    s.connect("src.y", "g.u", factor=1.0)
    s.connect("g.y", "i.u", factor=1.0)
    return s


def oscillator_system() -> System:
    """x1' = x2, x2' = -x1 from two integrators and a gain of -1."""
    f = fmus()
    s = System("oscillator")
    s.add_instance("I1", f["CosimIntegrator"], {"y0": 1.0})
    s.add_instance("G", f["CosimGain"], {"k": -1.0})
    s.add_instance("I2", f["CosimIntegrator"], {"y0": 0.0})
    s.connect("I2.y", "I1.u", factor=1.0)  # m -> m/s: explicit, units deliberately overridden
    s.connect("I1.y", "G.u")
    s.connect("G.y", "I2.u")
    return s


def loop_system(k1: float, k2: float, b1: float, b2: float) -> System:
    """Algebraic loop y1 = k1 y2 + b1, y2 = k2 y1 + b2 (two feedthrough gains)."""
    f = fmus()
    s = System("loop")
    s.add_instance("G1", f["CosimGain"], {"k": k1, "b": b1})
    s.add_instance("G2", f["CosimGain"], {"k": k2, "b": b2})
    s.add_instance("I", f["CosimIntegrator"], {"y0": 0.0})
    s.connect("G2.y", "G1.u")
    s.connect("G1.y", "G2.u")
    s.connect("G1.y", "I.u")
    return s


def without_state_support(src: Path, dest: Path) -> Path:
    """Copy of an FMU that declares canGetAndSetFMUstate="false"."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dest, "w") as zout:
        for name in zin.namelist():
            data = zin.read(name)
            if name == "modelDescription.xml":
                data = data.replace(b'canGetAndSetFMUstate="true"',
                                    b'canGetAndSetFMUstate="false"')
            zout.writestr(name, data)
    return dest
