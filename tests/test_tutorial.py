"""docs/tutorial.md: every ``console`` block runs, as written, from the project root.

Each block is one bash script (``$ `` prompts stripped, continuation lines
kept) run with ``set -euo pipefail`` and ``.venv/bin`` (this interpreter's
folder) first on PATH; ``results/tutorial`` is redirected to a temporary
folder. The checks after each block are what the tutorial says the user sees.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TUTORIAL = ROOT / "docs" / "tutorial.md"

pytestmark = [
    pytest.mark.slow,
    pytest.mark.fmu,
    pytest.mark.systems,
]


def console_blocks(text: str) -> list[str]:
    """The ``console`` blocks of the tutorial as bash scripts."""
    blocks = re.findall(r"```console\n(.*?)```", text, flags=re.S)
    return ["\n".join(line[2:] if line.startswith("$ ") else line
                      for line in b.splitlines()) for b in blocks]


def test_the_tutorial_has_the_five_tasks():
    text = TUTORIAL.read_text()
    assert len(re.findall(r"^## \d\. ", text, flags=re.M)) == 5
    assert len(console_blocks(text)) == 7


def test_tutorial_commands_run(tmp_path):
    out = tmp_path / "tutorial"
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}",
           "MPLBACKEND": "Agg"}
    outputs = []
    for k, block in enumerate(console_blocks(TUTORIAL.read_text())):
        script = "set -euo pipefail\n" + block.replace("results/tutorial", str(out))
        p = subprocess.run(["bash", "-c", script], cwd=ROOT, env=env, capture_output=True,
                           text=True, timeout=600)
        assert p.returncode == 0, f"block {k + 1} failed:\n{block}\n{p.stdout}\n{p.stderr}"
        outputs.append(p.stdout + p.stderr)
    circle = out / "circle"
    for name in ("results.csv", "summary.json", "animation.gif", "circle.rrd"):
        assert (circle / name).exists(), name
    assert "omni3-ct-circle" in outputs[0] and "{" not in outputs[0].split("run ")[-1][:5]
    assert (out / "eight" / "animation.gif").exists()
    assert outputs[2].strip().endswith("LQRController.fmu")
    assert (out / "ramp" / "animation.gif").exists()
    assert "exit status 1" in outputs[4] and "bad.csv" in outputs[4] and "NaN" in outputs[4]
    assert (out / "fmus" / "TutorialPD.fmu").exists() and (out / "pd_line" / "results.csv").exists()
    assert "libcosim ran omni3_flat.ssp to t = 0.01 s" in outputs[6]
