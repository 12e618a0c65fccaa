"""Shared by the tests that run the docs/fmus.md blocks in other tools (libcosim, Ecos, FMPy).

- :func:`readme_block` finds the one ``console`` block of the README section
  "The systems in other tools" that contains a given text;
- :func:`run_block` runs it as one bash script from the project root, as the
  README says, with ``.venv/bin/`` standing for the folder of the interpreter
  running the tests (the same environment) and optional text replacements (a
  shorter stop time, a temporary output folder), each stated by the caller;
- :func:`master_run` is the reference: our master on the same file with the
  tools' exchange scheme (``exchange="direct"``, ``init_passes=2``).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
#: the page whose section SECTION holds the blocks (the systems in other tools)
README = ROOT / "docs" / "fmus.md"
SSP = ROOT / "build" / "systems" / "omni3_flat.ssp"
SECTION = "## The systems in other tools"
#: the compared signals: the pose (states) and the three traction forces (feedthrough)
POSE = ("OmniPlatform.x", "OmniPlatform.y", "OmniPlatform.psi")
FORCES = ("WheelTraction1.F_t", "WheelTraction2.F_t", "WheelTraction3.F_t")
STEP = 2.5e-4


def readme_block(contains: str) -> str:
    """The README ``console`` block of :data:`SECTION` holding ``contains``, as bash."""
    text = README.read_text()
    start = text.index(SECTION)
    end = text.find("\n## ", start + len(SECTION))
    blocks = re.findall(r"```console\n(.*?)```", text[start:end if end > 0 else None], re.S)
    found = [b for b in blocks if contains in b]
    assert len(found) == 1, f"{len(found)} README blocks in {SECTION!r} contain {contains!r}"
    return "\n".join(line[2:] if line.startswith("$ ") else line
                     for line in found[0].splitlines())


def run_block(block: str, replace: dict[str, str] | None = None,
              timeout: float = 600) -> subprocess.CompletedProcess:
    """Run ``block`` (after ``replace``) with bash from the project root; assert it succeeds."""
    script = block.replace(".venv/bin/", f"{Path(sys.executable).parent}/")
    for old, new in (replace or {}).items():
        assert old in script, f"{old!r} is not in the README block any more"
        script = script.replace(old, new)
    p = subprocess.run(["bash", "-c", "set -euo pipefail\n" + script], cwd=ROOT,
                       capture_output=True, text=True, timeout=timeout,
                       env={k: v for k, v in os.environ.items() if k != "LD_PRELOAD"})
    assert p.returncode == 0, f"README block failed:\n{script}\n{p.stdout}\n{p.stderr[-4000:]}"
    return p


def master_run(stop: float, ssp: Path = SSP) -> dict[str, np.ndarray]:
    """Our master on ``ssp`` with libcosim's / Ecos' exchange: {"time", signal: values}."""
    from cosim import simulate
    from cosim.ssp import read_ssp

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return simulate(read_ssp(ssp), stop_time=stop,
                        algorithm_options={"exchange": "direct", "init_passes": 2},
                        keep_in_memory=True, record=[*POSE, *FORCES]).data
