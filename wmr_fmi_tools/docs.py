"""Write the variable table of each ``fmus/<Name>/README.md`` from the wrapper's declarations.

    python -m wmr_fmi_tools.docs

The table sits between ``<!-- variables -->`` and ``<!-- /variables -->``; the
rest of each README (equations, choices) is written by hand. A test checks the
tables are current.
"""

from __future__ import annotations

import math
import runpy
from pathlib import Path

from .slave import VarSpec

FMUS = Path(__file__).resolve().parents[1] / "fmus"

START, END = "<!-- variables -->", "<!-- /variables -->"


def _fmt(v) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def declared(name: str) -> dict[str, VarSpec]:
    """The variables ``fmus/<name>/*_fmu.py`` declares (its face), in declaration order."""
    script = next((FMUS / name).glob("*_fmu.py"))
    # the wrapper source as pythonfmu loads it (not an importable module)
    namespace = runpy.run_path(str(script), run_name=f"_doc_{script.stem}")
    return namespace[name](instance_name="doc", resources=str(script.parent)).specs


def table(name: str) -> str:
    """The README variable table of FMU ``name``, from its declarations."""
    rows = ["| name | causality | type | unit | start | range | depends on | meaning |",
            "|---|---|---|---|---|---|---|---|"]
    for s in declared(name).values():
        rng = f"[{_fmt(s.min)}, {_fmt(s.max)}]" if s.min is not None else ""
        deps = ", ".join(s.depends) if s.causality == "output" else ""
        if s.causality == "output" and not s.depends:
            deps = "(state / none)"
        start = _fmt(s.start) if s.causality != "output" else ""
        rows.append(f"| `{s.name}` | {s.causality} ({s.variability}) | {s.kind} | "
                    f"{s.unit or ''} | {start} | {rng} | {deps} | {s.description} |")
    return "\n".join(rows)


def update(name: str, check: bool = False) -> bool:
    readme = FMUS / name / "README.md"
    text = readme.read_text(encoding="utf-8")
    head, rest = text.split(START, 1)
    _, tail = rest.split(END, 1)
    new = f"{head}{START}\n{table(name)}\n{END}{tail}"
    if check:
        return new == text
    readme.write_text(new, encoding="utf-8")
    return True


NAMES = ("WheelTraction", "TerrainContact", "OmniPlatform", "Trajectory", "PIDController",
         "ComputedTorqueController", "LQRController", "StabilityMonitor", "TorqueProfile",
         "WMR3NoSlip", "WMR3Kinematics", "TorusContact", "WMR3Platform")

if __name__ == "__main__":
    for n in NAMES:
        update(n)
        print(f"updated fmus/{n}/README.md")
