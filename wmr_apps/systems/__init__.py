"""SSP system descriptions built from the FMUs (``python build_fmus.py`` writes build/systems/).

Each module in :data:`SYSTEMS` has ``build_system(fmu_dir, out_ssp)``.
"""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Mapping
from pathlib import Path

#: system name -> module with ``build_system(fmu_dir, out_ssp)``
SYSTEMS = {"omni3_flat": "wmr_apps.systems.omni3_flat",
           "wmr3_noslip": "wmr_apps.systems.wmr3_noslip",
           "wmr3_compliant": "wmr_apps.systems.wmr3_compliant"}


def build_systems(fmu_dir: Path, out_dir: Path,
                  systems: Mapping[str, str] = SYSTEMS) -> list[Path]:
    """``out_dir/<name>.ssp`` for each system, each written by a fresh interpreter.

    A fresh process, so that the caller never loads an FMU (a process that has
    loaded a pythonfmu FMU builds FMUs without binaries: PITFALL 6).
    """
    built = []
    for name, module in systems.items():
        out_dir.mkdir(parents=True, exist_ok=True)
        out = out_dir / f"{name}.ssp"
        code = (f"import {module} as m; from pathlib import Path; "
                f"m.build_system(Path({str(fmu_dir)!r}), Path({str(out)!r}))")
        proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        if proc.returncode != 0:
            raise RuntimeError(f"building system {name} from {module} failed:\n{proc.stderr}")
        built.append(out)
    return built
