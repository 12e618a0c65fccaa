"""Shared helpers of the uneven-terrain FMU tests: build-if-stale, driving WMR3NoSlip."""

from __future__ import annotations

import fcntl
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
from wmr_fmi_tools.host import FMU_DIR, ensure_built  # noqa: E402


def _newest_source() -> float:
    files = [ROOT / "build_fmus.py"]
    for base in (ROOT / "fmus", ROOT / "wmr_models"):
        files += [p for p in base.rglob("*") if p.suffix in (".py", ".md", ".json")
                  and "__pycache__" not in p.parts]
    return max(p.stat().st_mtime for p in files)

WMR3_FMUS = ("TorqueProfile", "WMR3NoSlip", "WMR3Kinematics")


def ensure_wmr3_built() -> Path:
    """All FMUs current (one build: FMUs loaded into one process share one bundled
    ``wmr_models``), plus ``build/systems/wmr3_noslip.ssp``."""
    ensure_built()
    with open(FMU_DIR.parent / ".fmu-build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        newest = _newest_source()
        fmus = [FMU_DIR / f"{n}.fmu" for n in WMR3_FMUS]
        if not all(f.exists() and f.stat().st_mtime >= newest for f in fmus):
            proc = subprocess.run([sys.executable, str(ROOT / "build_fmus.py"), "--no-systems",
                                   *WMR3_FMUS], capture_output=True, text=True, cwd=ROOT)
            if proc.returncode != 0:
                raise RuntimeError(f"build_fmus.py failed:\n{proc.stdout}\n{proc.stderr}")
        ssp = ROOT / "build" / "systems" / "wmr3_noslip.ssp"
        src = ROOT / "systems" / "wmr3_noslip.py"
        if not ssp.exists() or ssp.stat().st_mtime < max(src.stat().st_mtime,
                                                         *(f.stat().st_mtime for f in fmus)):
            code = ("from pathlib import Path; from systems.wmr3_noslip import build_system; "
                    f"build_system(Path({str(FMU_DIR)!r}), Path({str(ssp)!r}))")
            proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                  cwd=ROOT)
            if proc.returncode != 0:
                raise RuntimeError(f"building wmr3_noslip.ssp failed:\n{proc.stderr}")
    return FMU_DIR


def torque_inputs(a, b, t: float) -> dict[str, float]:
    """What TorqueProfile feeds WMR3NoSlip at time t: tau = a + b t and tau_rate = b."""
    out = {f"tau[{i + 1}]": a[i] + b[i] * t for i in range(3)}
    out.update({f"tau_rate[{i + 1}]": b[i] for i in range(3)})
    return out
