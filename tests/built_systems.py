"""The built systems (``build/systems/*.ssp``) for the tests that run them: built when
missing or stale, never skipped.

:func:`ensure_systems` first makes the FMUs current
(:func:`wmr_fmi_tools.host.ensure_built`), then builds every system of
:func:`wmr_apps.systems.build_systems` into ``build/systems/`` (under the FMU build
lock, in a child process) when one is missing or older than an FMU built from ``fmus/`` or a
system source in ``wmr_apps/systems/``; a failure raises RuntimeError with the command to run.
``tests/conftest.py`` calls it once per pytest process when a test marked
``systems`` is collected.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from wmr_fmi_tools.builder import discover
from wmr_fmi_tools.host import FMU_DIR, LTI_EXAMPLE_NAME, ensure_built, exclusive_build_lock

ROOT = Path(__file__).resolve().parents[1]
SYSTEMS = ROOT / "build" / "systems"
SOURCES = ROOT / "wmr_apps" / "systems"
#: the systems build_fmus.py writes (each build/systems/<name>.ssp)
NAMES = ("omni3_flat", "omni3_flat_io", "omni3_flat_linearised", "wmr3_noslip",
         "wmr3_compliant")
BUILD = ("import sys; from pathlib import Path; from wmr_apps.systems import build_systems; "
         "build_systems(Path(sys.argv[1]), Path(sys.argv[2]))")


def _fresh() -> bool:
    ssps = [SYSTEMS / f"{n}.ssp" for n in NAMES]
    if not all(p.exists() for p in ssps):
        return False
    names = [*discover(ROOT / "fmus"), LTI_EXAMPLE_NAME]  # not the containers built after
    fmus = [FMU_DIR / f"{n}.fmu" for n in names]
    newest = max(p.stat().st_mtime for p in [*fmus, *SOURCES.glob("*.py")])
    return min(p.stat().st_mtime for p in ssps) >= newest


def ensure_systems() -> Path:
    """``build/systems`` with every system current (module docstring)."""
    ensure_built()
    if _fresh():
        return SYSTEMS
    with exclusive_build_lock():
        if not _fresh():
            proc = subprocess.run([sys.executable, "-c", BUILD, str(FMU_DIR), str(SYSTEMS)],
                                  capture_output=True, text=True, cwd=ROOT, timeout=1200)
            if proc.returncode != 0 or not _fresh():
                raise RuntimeError("building build/systems/*.ssp failed (run `make fmus` "
                                   f"to see why):\n{proc.stdout[-2000:]}\n{proc.stderr[-3000:]}")
    return SYSTEMS
