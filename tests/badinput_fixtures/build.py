"""Build the fault-injection FMU once per source version (like tests/cosim_fixtures).

The FMU is built with ``python -m pythonfmu build`` in a fresh interpreter (a
process that has loaded a pythonfmu FMU builds FMUs without binaries, PITFALL
6) into ``build/badinput_fixtures/<hash>/``; concurrent builders (pytest-xdist)
each build into their own folder and rename it into place.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCRIPT = "bi_fault_fmu.py"
NAME = "BadInputFault"


def build(dest: Path) -> Path:
    dest.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        src = Path(work) / SCRIPT
        shutil.copy(HERE / SCRIPT, src)
        res = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(src),
                              "-d", str(dest)], capture_output=True, text=True, cwd=work)
        if res.returncode != 0 or not (dest / f"{NAME}.fmu").exists():
            raise RuntimeError(f"building {NAME} failed:\n{res.stdout}\n{res.stderr}")
    return dest / f"{NAME}.fmu"


def fault_fmu(cache_root: Path | None = None) -> Path:
    """Path of the built fault FMU (built on first use)."""
    digest = hashlib.sha256((HERE / SCRIPT).read_bytes() + (HERE / "build.py").read_bytes())
    root = Path(cache_root) if cache_root else HERE.parents[1] / "build" / "badinput_fixtures"
    final = root / digest.hexdigest()[:16]
    if not (final / f"{NAME}.fmu").exists():
        root.mkdir(parents=True, exist_ok=True)
        work = Path(tempfile.mkdtemp(dir=root, prefix=".tmp-"))
        build(work)
        try:
            os.rename(work, final)
        except OSError:
            shutil.rmtree(work, ignore_errors=True)
    return final / f"{NAME}.fmu"
