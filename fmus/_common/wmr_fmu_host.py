"""Host-side helpers for the WMR FMUs: build-if-stale, name-based fmpy instances, references.

Used by the tests (``tests/test_fmu_*.py``) and by ``make_references.py``;
not bundled into the FMUs.
"""

from __future__ import annotations

import csv
import fcntl
import math
import subprocess
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "build" / "fmus"
#: every FMU build_fmus.py makes
FMU_NAMES = (
    "WheelTraction", "TerrainContact", "OmniPlatform", "Trajectory", "PIDController",
    "ComputedTorqueController", "LQRController", "StabilityMonitor", "LtiPdController",
)


def _sources() -> list[Path]:
    out = [ROOT / "build_fmus.py"]
    for base in (ROOT / "fmus", ROOT / "wmr_models"):
        out += [p for p in base.rglob("*") if p.suffix in (".py", ".md", ".json")
                and "__pycache__" not in p.parts]
    return out


def ensure_built(fmu_dir: Path = FMU_DIR) -> Path:
    """Run ``build_fmus.py`` (once, under a file lock) if an FMU is missing or stale."""
    fmu_dir.mkdir(parents=True, exist_ok=True)
    with open(fmu_dir.parent / ".fmu-build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        newest = max(p.stat().st_mtime for p in _sources())
        fmus = [fmu_dir / f"{n}.fmu" for n in FMU_NAMES]
        if not all(f.exists() and f.stat().st_mtime >= newest for f in fmus):
            proc = subprocess.run(
                [sys.executable, str(ROOT / "build_fmus.py"), "--no-systems", "--dest",
                 str(fmu_dir)], capture_output=True, text=True, cwd=ROOT)
            if proc.returncode != 0:
                raise RuntimeError(f"build_fmus.py failed:\n{proc.stdout}\n{proc.stderr}")
    return fmu_dir


@dataclass
class Instance:
    """One FMU instance driven through fmpy by variable name; log messages are collected."""

    path: Path
    name: str = "inst"
    start: Mapping[str, Any] = field(default_factory=dict)
    t0: float = 0.0
    initialize: bool = True

    def __post_init__(self) -> None:
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import (
            FMU2Slave,
            calloc,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
            free,
        )

        self.md = read_model_description(str(self.path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.messages: list[tuple[int, str, str]] = []

        def logger(env, instance, status, category, message):
            # pythonfmu may pass NULL for the category (e.g. when logging a fatal error)
            self.messages.append((int(status), (category or b"").decode(errors="replace"),
                                  (message or b"").decode(errors="replace")))

        self._logger = fmi2CallbackLoggerTYPE(logger)  # keep a reference
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = self._logger
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._callbacks = callbacks
        self.unzip = extract(str(self.path))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=self.name)
        self.fmu.instantiate(loggingOn=True, callbacks=callbacks)
        self.dead = False
        self.t = self.t0
        if self.initialize:
            from fmpy.fmi1 import FMICallException

            self.fmu.setupExperiment(startTime=self.t0)
            self.fmu.enterInitializationMode()
            self.set(**dict(self.start))
            try:
                self.fmu.exitInitializationMode()
            except FMICallException as e:
                self._note_status(int(e.status))
                raise

    # -------------------------------------------------------------- values by name
    def _note_status(self, status: int) -> None:
        # after fmi2Fatal FMI 2.0 allows no further call on the instance (not even
        # fmi2FreeInstance; pythonfmu has torn the slave down already)
        if status >= 4:
            self.dead = True

    def set(self, **values: Any) -> None:
        from fmpy.fmi1 import FMICallException

        try:
            self._set(**values)
        except FMICallException as e:
            self._note_status(int(e.status))
            raise

    def _set(self, **values: Any) -> None:
        for k, v in values.items():
            var = self.vars[k]
            vr = [var.valueReference]
            if var.type == "Real":
                self.fmu.setReal(vr, [float(v)])
            elif var.type == "Integer":
                self.fmu.setInteger(vr, [int(v)])
            elif var.type == "Boolean":
                self.fmu.setBoolean(vr, [bool(v)])
            elif var.type == "String":
                self.fmu.setString(vr, [str(v)])
            else:
                raise TypeError(f"{k}: unsupported type {var.type}")

    def get(self, *names: str) -> list[Any]:
        out = []
        for k in names:
            var = self.vars[k]
            vr = [var.valueReference]
            if var.type == "Real":
                out.append(self.fmu.getReal(vr)[0])
            elif var.type == "Integer":
                out.append(self.fmu.getInteger(vr)[0])
            elif var.type == "String":
                out.append(self.fmu.getString(vr)[0])
            else:
                out.append(self.fmu.getBoolean(vr)[0])
        return out

    def get1(self, name: str) -> Any:
        return self.get(name)[0]

    def getv(self, names: list[str]) -> np.ndarray:
        """Real values of ``names`` in one fmi2GetReal call."""
        return np.array(self.fmu.getReal([self.vars[n].valueReference for n in names]))

    def step(self, h: float, n: int = 1) -> int:
        """``n`` steps of ``h`` with integer step counting; returns the fmi2Status of the last."""
        from fmpy.fmi1 import FMICallException

        k0 = round((self.t - self.t0) / h)
        status = 0
        for k in range(n):
            t = self.t0 + (k0 + k) * h
            try:
                self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            except FMICallException as e:
                self._note_status(int(e.status))
                return int(e.status)
            self.t = self.t0 + (k0 + k + 1) * h
        return status

    @property
    def outputs(self) -> list[str]:
        return [v.name for v in self.md.modelVariables if v.causality == "output"]

    @property
    def inputs(self) -> list[str]:
        return [v.name for v in self.md.modelVariables if v.causality == "input"]

    def close(self) -> None:
        # fmi2FreeInstance only, not fmpy's freeInstance(): that also unloads the
        # shared library, and unloading a pythonfmu binary while Python still
        # holds objects it created corrupts the heap (seen as segfaults in later,
        # unrelated tests of the same pytest-xdist worker). The library and the
        # callbacks stay alive for the life of the process.
        _KEEP_ALIVE.append((self._callbacks, self._logger))
        if self.dead:
            return
        try:
            self.fmu.terminate()
        finally:
            self.fmu.fmi2FreeInstance(self.fmu.component)


#: logger/callback structs of every closed instance (see Instance.close).
_KEEP_ALIVE: list = []


# ---------------------------------------------------------------------- references
@dataclass(frozen=True)
class Scenario:
    """A reference run: parameter values, inputs as functions of t, step h and n steps.

    Inputs are set at each communication point ``t_k = k h`` before the outputs
    are read and the step is taken (zero-order hold over the step).
    """

    params: Mapping[str, Any]
    inputs: Callable[[float], Mapping[str, float]]
    h: float
    n: int
    outputs: tuple[str, ...] | None = None


def run_scenario(fmu: Path, sc: Scenario) -> tuple[np.ndarray, list[str], np.ndarray]:
    """Drive ``fmu`` through ``sc``; returns ``(t, output names, values (n+1, m))``."""
    inst = Instance(fmu, "ref", sc.params)
    try:
        names = list(sc.outputs or [o for o in inst.outputs
                                     if inst.vars[o].type == "Real"])
        rows = []
        for k in range(sc.n + 1):
            t = k * sc.h
            inst.set(**dict(sc.inputs(t)))
            rows.append(inst.getv(names))
            if k < sc.n:
                status = inst.step(sc.h)
                if status:
                    raise RuntimeError(f"{fmu.name}: doStep at t = {t} returned status {status}")
        return np.arange(sc.n + 1) * sc.h, names, np.array(rows)
    finally:
        inst.close()


def write_csv(path: Path, t: np.ndarray, names: list[str], values: np.ndarray) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", *names])
        for tk, row in zip(t, values, strict=True):
            w.writerow([repr(float(tk)), *(repr(float(v)) for v in row)])


def read_csv(path: Path) -> tuple[np.ndarray, list[str], np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0][1:]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return data[:, 0], names, data[:, 1:]


def sin_inputs(spec: Mapping[str, tuple[float, float, float]]) -> Callable[[float], dict]:
    """Inputs ``u(t) = a + b sin(w t)`` from ``{name: (a, b, w)}`` (smooth, generic)."""
    def f(t: float) -> dict[str, float]:
        return {k: a + b * math.sin(w * t) for k, (a, b, w) in spec.items()}
    return f
