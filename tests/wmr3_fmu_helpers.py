"""Shared helpers of the uneven-terrain FMU tests: build-if-stale, driving WMR3NoSlip."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
from wmr_fmi_tools.host import FMU_DIR, ensure_built, exclusive_build_lock  # noqa: E402

WMR3_FMUS = ("TorqueProfile", "WMR3NoSlip", "WMR3Kinematics")
SSP = ROOT / "build" / "systems" / "wmr3_noslip.ssp"
SSP_SOURCE = ROOT / "wmr_apps" / "systems" / "wmr3_noslip.py"


def _ssp_fresh() -> bool:
    fmus = [FMU_DIR / f"{n}.fmu" for n in WMR3_FMUS]
    return SSP.exists() and SSP.stat().st_mtime >= max(SSP_SOURCE.stat().st_mtime,
                                                       *(f.stat().st_mtime for f in fmus))


def ensure_wmr3_built() -> Path:
    """All FMUs current, plus ``build/systems/wmr3_noslip.ssp``.

    The FMUs come from :func:`ensure_built`, which rebuilds *all* of them when any is
    stale (the systems combine them: a partial
    rebuild leaves the others stale); only the ``.ssp`` is built here.
    """
    ensure_built()  # holds the build lock shared for this process from here on
    if _ssp_fresh():
        return FMU_DIR
    with exclusive_build_lock():  # gives up this process's shared lock meanwhile
        if not _ssp_fresh():
            code = ("from pathlib import Path; "
                    "from wmr_apps.systems.wmr3_noslip import build_system; "
                    f"build_system(Path({str(FMU_DIR)!r}), Path({str(SSP)!r}))")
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
