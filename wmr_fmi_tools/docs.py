"""Write the variable tables of the FMUs from the wrappers' declarations.

    python -m wmr_fmi_tools.docs

writes the table of each ``fmus/<Name>/README.md`` (between ``<!-- variables -->`` and
``<!-- /variables -->``; the rest of each README, equations and choices, is written by
hand) and the part "Every variable" of ``docs/interfaces.md`` (after its
``<!-- /contract -->`` line: one section per FMU with its summary and table; the
contract above it is written by hand). Tests check that both are current.
"""

from __future__ import annotations

import math
import runpy
from pathlib import Path

from .slave import VarSpec

FMUS = Path(__file__).resolve().parents[1] / "fmus"
INTERFACES = FMUS.parent / "docs" / "interfaces.md"
#: the last line of the hand-written part of docs/interfaces.md
CONTRACT_END = "<!-- /contract -->"
#: the heading above the generated part
EVERY = "## Every variable"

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

#: one line per FMU (docs/interfaces.md and the README's table of FMUs)
SUMMARY = {
    "WheelTraction": "slip -> adhesion curve -> tractive force of one wheel (combined slip "
                     "with v_lat), with its interface Jacobian",
    "TerrainContact": "plane terrain: gravity split, contact points, CoM, normal loads with "
                      "load transfer",
    "OmniPlatform": "the three-omni-wheel platform with wheel slip (RK4 sub-steps)",
    "Trajectory": "reference pose, velocity and acceleration: hold, line, circle, figure eight",
    "PIDController": "Cartesian PID on the controller face",
    "ComputedTorqueController": "the lecture's model-based (computed-torque) law",
    "LQRController": "LQR on the ideal-rolling model with computed-torque feed-forward",
    "StabilityMonitor": "force-angle tip-over measure xi of the three-point support",
    "TorqueProfile": "the lecture's open-loop torques tau_i = a_i + b_i t",
    "WMR3NoSlip": "the three-wheeled robot on uneven terrain, no slip (27 coordinates)",
    "WMR3Kinematics": "its direct kinematics on uneven terrain",
    "TorusContact": "compliant contact of one torus wheel: contact point, gap, normal force",
    "WMR3Platform": "the three-wheeled robot's bodies without contact constraints",
}


def interfaces(text: str) -> str:
    """``docs/interfaces.md`` with its generated part rewritten (``text``: the file now)."""
    head = text.split(CONTRACT_END, 1)[0] + CONTRACT_END
    parts = [head, "", EVERY, "",
             "Columns: causality (variability), FMI type, unit, start value (parameters and",
             "inputs), allowed range, the inputs an output feeds through from (\"state /",
             "none\": a state), meaning. Each FMU's equations and modelling choices are in",
             "its own README, linked under its name.", ""]
    for name in NAMES:
        parts += [f"### {name}", "", f"[fmus/{name}/README.md](../fmus/{name}/README.md): "
                  f"{SUMMARY[name]}.", "", table(name), ""]
    return "\n".join(parts)


def update_interfaces(check: bool = False) -> bool:
    """Rewrite the generated part of ``docs/interfaces.md``; with ``check``, only say
    whether it is current."""
    text = INTERFACES.read_text(encoding="utf-8")
    new = interfaces(text)
    if check:
        return new == text
    INTERFACES.write_text(new, encoding="utf-8")
    return True


if __name__ == "__main__":
    for n in NAMES:
        update(n)
        print(f"updated fmus/{n}/README.md")
    update_interfaces()
    print(f"updated {INTERFACES.relative_to(FMUS.parent)}")
