"""Host-side helpers for the WMR FMUs: build-if-stale, name-based instances, references.

Used by the tests (``tests/test_fmu_*.py``) and by :mod:`wmr_fmi_tools.references`;
not bundled into the FMUs. Instances run on the master's FMU host
(:class:`cosim.host.Slave`), so the keep-alive and no-unload workarounds exist once.
"""

from __future__ import annotations

import csv
import fcntl
import math
import subprocess
import sys
from collections.abc import Callable, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cosim.host3 import make_slave
from cosim.system import load_fmu_info
from wmr_fmi_tools.builder import discover

ROOT = Path(__file__).resolve().parents[1]
FMU_DIR = ROOT / "build" / "fmus"
#: the flat-terrain (omni robot) FMUs, which the interface, state and libcosim tests
#: run over; freshness covers every FMU build_fmus.py makes (:func:`_built_names`)
FMU_NAMES = (
    "WheelTraction", "TerrainContact", "OmniPlatform", "Trajectory", "PIDController",
    "ComputedTorqueController", "LQRController", "StabilityMonitor", "LtiPdController",
)
#: the controller build_fmus.py generates from fmus/lti_controller/example_pd.py
LTI_EXAMPLE_NAME = "LtiPdController"


def _sources() -> list[Path]:
    out = [ROOT / "build_fmus.py"]
    for base in (ROOT / "fmus", ROOT / "wmr_models", ROOT / "wmr_fmi_tools"):
        out += [p for p in base.rglob("*") if p.suffix in (".py", ".md", ".json")
                and "__pycache__" not in p.parts]
    return out


#: lock files this process holds shared (it reads those FMU folders until it exits)
_READ_LOCKS: dict[Path, Any] = {}


def _built_names() -> list[str]:
    """Every FMU ``build_fmus.py`` builds from ``fmus/`` (each ``fmus/<Name>/*_fmu.py``),
    plus the LTI example: all are checked (the systems and tests combine them, and a
    stale one would run an older library beside the current ones)."""
    return [*discover(ROOT / "fmus"), LTI_EXAMPLE_NAME]


def _fresh(fmu_dir: Path) -> bool:
    newest = max(p.stat().st_mtime for p in _sources())
    fmus = [fmu_dir / f"{n}.fmu" for n in _built_names()]
    return all(f.exists() and f.stat().st_mtime >= newest for f in fmus)


def ensure_built(fmu_dir: Path = FMU_DIR, wait_s: float = 600.0) -> Path:
    """Build the FMUs with ``build_fmus.py`` if one is missing or older than a source.

    Readers are covered: once the FMUs are fresh this process keeps a *shared* lock on
    ``build/.fmu-build.lock`` until it exits, and a rebuild needs the lock *exclusive*,
    so no process rewrites ``fmu_dir`` while another (an xdist worker) has loaded it. A
    process that finds them stale while others use them waits up to ``wait_s`` and then
    raises a RuntimeError telling to run ``make fmus`` before the tests.
    """
    import time

    fmu_dir = Path(fmu_dir)
    fmu_dir.mkdir(parents=True, exist_ok=True)
    lock_path = (fmu_dir.parent / ".fmu-build.lock").resolve()
    if lock_path in _READ_LOCKS and _fresh(fmu_dir):
        return fmu_dir
    lock = _READ_LOCKS.pop(lock_path, None) or open(lock_path, "a")  # noqa: SIM115
    deadline = time.monotonic() + wait_s
    while True:
        fcntl.flock(lock, fcntl.LOCK_SH)  # waits while a rebuild runs
        if _fresh(fmu_dir):
            _READ_LOCKS[lock_path] = lock
            return fmu_dir
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)  # no other reader or builder
        except BlockingIOError:
            fcntl.flock(lock, fcntl.LOCK_UN)
            if time.monotonic() > deadline:
                lock.close()
                raise RuntimeError(
                    f"the FMUs in {fmu_dir} are missing or older than their sources, and "
                    "another process is using them: run `make fmus` before the tests"
                ) from None
            time.sleep(0.5)
            continue
        if not _fresh(fmu_dir):
            proc = subprocess.run(
                [sys.executable, str(ROOT / "build_fmus.py"), "--no-systems", "--dest",
                 str(fmu_dir)], capture_output=True, text=True, cwd=ROOT)
            if proc.returncode != 0:
                lock.close()
                raise RuntimeError(f"build_fmus.py failed:\n{proc.stdout}\n{proc.stderr}")
        fcntl.flock(lock, fcntl.LOCK_SH)  # downgrade: keep reading what was built


@contextmanager
def exclusive_build_lock(fmu_dir: Path = FMU_DIR, wait_s: float = 600.0):
    """Hold ``build/.fmu-build.lock`` exclusive for a build into ``fmu_dir`` (no reader
    elsewhere), giving up this process's shared reader lock meanwhile (a blocking
    exclusive request beside it would deadlock the process). Raises RuntimeError after
    ``wait_s`` if other processes keep reading (run ``make fmus`` before the tests)."""
    import time

    lock_path = (Path(fmu_dir).parent / ".fmu-build.lock").resolve()
    lock = _READ_LOCKS.pop(lock_path, None) or open(lock_path, "a")  # noqa: SIM115
    fcntl.flock(lock, fcntl.LOCK_UN)
    deadline = time.monotonic() + wait_s
    while True:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
            break
        except BlockingIOError:
            if time.monotonic() > deadline:
                lock.close()
                raise RuntimeError(f"the FMUs in {fmu_dir} need a rebuild while another "
                                   "process uses them: run `make fmus` before the tests") from None
            time.sleep(0.5)
    try:
        yield
    finally:
        fcntl.flock(lock, fcntl.LOCK_SH)
        _READ_LOCKS[lock_path] = lock


@dataclass
class Instance:
    """One FMU instance driven by variable name (on the master's FMU host :class:`Slave`).

    Every log message is kept in :attr:`messages` as ``(status, category, text)``;
    ``fmu`` is fmpy's ``FMU2Slave`` for calls the name-based API does not cover.
    """

    path: Path
    name: str = "inst"
    start: Mapping[str, Any] = field(default_factory=dict)
    t0: float = 0.0
    initialize: bool = True

    def __post_init__(self) -> None:
        from fmpy import extract, read_model_description

        self.md = read_model_description(str(self.path))
        self.info = load_fmu_info(self.path)
        self.vars = self.info.variables
        self.unzip = extract(str(self.path))
        self.slave = make_slave(self.name, self.info, self.unzip, logging_on=True, log_size=None)
        self.fmu = self.slave.fmu
        self.t = self.t0
        if self.initialize:
            self.slave.setup_experiment(self.t0)
            self.slave.enter_initialization(self.t0)
            self.set(**dict(self.start))
            self.slave.exit_initialization(self.t0)

    @property
    def messages(self) -> list[tuple[int, str, str]]:
        return list(self.slave.log)

    @property
    def dead(self) -> bool:
        return not self.slave.alive

    # -------------------------------------------------------------- values by name
    def set(self, **values: Any) -> None:
        """Set variables by name (raises :class:`cosim.FMUError` naming the variable)."""
        for k, v in values.items():
            self.slave.set_value(self.vars[k], v)

    def get(self, *names: str) -> list[Any]:
        return [self.slave.get_value(self.vars[k]) for k in names]

    def get1(self, name: str) -> Any:
        return self.get(name)[0]

    def getv(self, names: list[str]) -> np.ndarray:
        """Real values of ``names`` in one fmi2GetReal (FMI 3.0: fmi3GetFloat64) call."""
        get = self.fmu.getFloat64 if self.info.fmi_version.startswith("3") else self.fmu.getReal
        return np.array(get([self.vars[n].vr for n in names]))

    def step(self, h: float, n: int = 1) -> int:
        """``n`` steps of ``h`` with integer step counting; returns the fmi2Status of the last."""
        k0 = round((self.t - self.t0) / h)
        status = 0
        for k in range(n):
            status = self.slave.do_step(self.t0 + (k0 + k) * h, h)
            if status > 1:
                return status
            self.t = self.t0 + (k0 + k + 1) * h
        return status

    @property
    def outputs(self) -> list[str]:
        return self.info.outputs

    @property
    def inputs(self) -> list[str]:
        return self.info.inputs

    def close(self) -> None:
        """fmi2Terminate + fmi2FreeInstance, library kept loaded (:mod:`cosim.host`)."""
        self.slave.free()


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
