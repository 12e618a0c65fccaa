"""Shared helpers of the uneven-terrain FMU tests: build-if-stale, driving WMR3NoSlip."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
from wmr_fmi_tools.host import FMU_DIR, ensure_built, exclusive_build_lock  # noqa: E402


def _newest_source() -> float:
    files = [ROOT / "build_fmus.py"]
    for base in (ROOT / "fmus", ROOT / "wmr_models"):
        files += [p for p in base.rglob("*") if p.suffix in (".py", ".md", ".json")
                  and "__pycache__" not in p.parts]
    return max(p.stat().st_mtime for p in files)

WMR3_FMUS = ("TorqueProfile", "WMR3NoSlip", "WMR3Kinematics")
SSP = ROOT / "build" / "systems" / "wmr3_noslip.ssp"


def _wmr3_fresh() -> bool:
    newest = _newest_source()
    fmus = [FMU_DIR / f"{n}.fmu" for n in WMR3_FMUS]
    if not all(f.exists() and f.stat().st_mtime >= newest for f in fmus):
        return False
    src = ROOT / "systems" / "wmr3_noslip.py"
    return SSP.exists() and SSP.stat().st_mtime >= max(src.stat().st_mtime,
                                                       *(f.stat().st_mtime for f in fmus))


def ensure_wmr3_built() -> Path:
    """All FMUs current (one build: FMUs loaded into one process share one bundled
    ``wmr_models``), plus ``build/systems/wmr3_noslip.ssp``."""
    ensure_built()  # holds the build lock shared for this process from here on
    if _wmr3_fresh():
        return FMU_DIR
    with exclusive_build_lock():  # gives up this process's shared lock meanwhile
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


def checked_description(path: Path) -> tuple[ET.Element, set[str], list[str]]:
    """fmpy's validation of the FMU at ``path`` passes; (its modelDescription root, the
    unit names it defines, the archive's file names)."""
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(path)) == []
    with zipfile.ZipFile(path) as zf:
        root = ET.fromstring(zf.read("modelDescription.xml"))
        files = zf.namelist()
    return root, {u.get("name") for u in root.iter("Unit")}, files
