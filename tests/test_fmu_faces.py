"""The FMUs' faces do not change by accident: each built model description equals its
stored normal form in ``tests/data/model_descriptions/``.

The stored files were generated from main before the toolchain refactor
(commit 0caeb88, ``wmr_fmi_tools.modeldesc.normalised``: guid, generation
date and tool dropped, attributes in canonical order, so the comparison is
exact, not a tolerance). When a face changes on purpose, regenerate the file
of that FMU and say why in the commit::

    python -m wmr_fmi_tools.modeldesc tests/data/model_descriptions build/fmus/Name.fmu

A new FMU gets its file the same way (a built FMU without a stored file fails
``test_every_project_fmu_and_fixture_has_a_stored_face``).
"""

from __future__ import annotations

import difflib
import re
from pathlib import Path

import pytest
from cosim_fixtures.build import cached_fixture_fmus

from wmr_fmi_tools.host import ensure_built
from wmr_fmi_tools.modeldesc import read_normalised

pytestmark = pytest.mark.fmu

STORED = Path(__file__).resolve().parent / "data" / "model_descriptions"
FIXTURES = ("CosimIntegrator", "CosimGain", "CosimSource")
#: FMUs assembled from the others by fmu_manipulation_toolbox (wmr_fmi_tools.container):
#: a stored face is optional (compared when present; the builder sets its author to the
#: project's, the tool would write the building user's login); its inputs and outputs are
#: its components' (compared here), as tests/test_container.py checks.
CONTAINERS = {"Omni3Flat", "WMR3NoSlipRobot"}
NAMES = sorted(p.stem for p in STORED.glob("*.xml"))


@pytest.fixture(scope="module")
def built() -> dict[str, Path]:
    out = {p.stem: p for p in ensure_built().glob("*.fmu")}
    out.update(cached_fixture_fmus())
    return out


@pytest.mark.parametrize("name", NAMES)
def test_model_description_matches_the_stored_face(built, name):
    assert name in built, f"{name}.fmu was not built"
    expected = (STORED / f"{name}.xml").read_text(encoding="utf-8")
    got = read_normalised(built[name])
    diff = "".join(difflib.unified_diff(expected.splitlines(True), got.splitlines(True),
                                        "stored", "built", n=2))
    assert got == expected, f"{name}: the model description changed:\n{diff}"


def test_every_project_fmu_and_fixture_has_a_stored_face(built):
    """Every FMU the project builds (and every test fixture FMU) is compared: a new FMU
    without a stored face fails here until its file is stored (module docstring)."""
    assert set(FIXTURES) <= set(NAMES)
    missing = sorted(set(built) - set(NAMES) - CONTAINERS)
    assert not missing, f"no stored model description for {missing}: store them (see above)"


# ---------------------------------------------------------------------- the contract
ROOT = Path(__file__).resolve().parents[1]
#: the contract in the repository: the hand-written part of docs/interfaces.md
INTERFACES_MD = ROOT / "docs" / "interfaces.md"
CONTRACT_START, CONTRACT_END = "<!-- contract -->", "<!-- /contract -->"


def _shared_interfaces_md() -> Path | None:
    """``shared/design/INTERFACES.md`` next to the checkout (where the promise was first
    written; CI lays a copy of shared/ beside the clone)."""
    for parent in Path(__file__).resolve().parents:
        cand = parent / "shared" / "design" / "INTERFACES.md"
        if cand.exists():
            return cand
    return None


def _contract_text() -> str:
    text = INTERFACES_MD.read_text(encoding="utf-8")
    return text.split(CONTRACT_START, 1)[1].split(CONTRACT_END, 1)[0]


def _expand(token: str) -> list[str]:
    """``tau[1..3]`` -> tau[1], tau[2], tau[3]; ``f_r.x/.y/.z`` -> f_r.x, f_r.y, f_r.z."""
    token = re.sub(r"\(.*?\)", "", token).strip().strip("`")
    names = [token]
    m = re.search(r"\[(\d)\.\.(\d)\]", token)
    if m:
        names = [token[:m.start()] + f"[{i}]" + token[m.end():]
                 for i in range(int(m.group(1)), int(m.group(2)) + 1)]
    out = []
    for n in names:
        head, sep, comps = n.partition(".")
        if sep and "/" in comps:
            out += [f"{head}.{c.lstrip('.')}" for c in comps.split("/")]
        else:
            out.append(n)
    return out


def contract(text: str) -> dict[str, dict[str, tuple[str, str, str | None]]]:
    """FMU -> {variable: (causality, FMI type, unit or None)} from the tables of ``text``
    (one ``### Name ...`` heading per table; two tables of one FMU are merged)."""
    out: dict[str, dict[str, tuple[str, str, str | None]]] = {}
    refs: dict[str, str | None] = {}
    for section in re.split(r"^### ", text, flags=re.M)[1:]:
        title, *lines = section.splitlines()
        rows: dict[str, tuple[str, str, str | None]] = {}
        for line in lines:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) < 3 or cells[0] in ("name", "") or set(cells[0]) <= {"-"}:
                continue
            caus, kind = (cells[1].split(" (") + ["Real)"])[:2]
            kind = kind.rstrip(")")
            if "*_ref" in cells[0]:
                for n, unit in refs.items():  # "the nine `*_ref` signals above"
                    rows[n] = (caus, "Real", unit)
                continue
            tokens = [t for t in cells[0].split(", ") if t.strip()]
            units = [u.strip() for u in cells[2].split(",")] if cells[2] else []
            for k, tok in enumerate(tokens):
                unit = units[k] if len(units) == len(tokens) else \
                    (units[0] if len(units) == 1 else None)
                for n in _expand(tok):
                    rows[n] = (caus, kind, unit)
        if title.startswith("Trajectory"):
            refs = {n: u for n, (c, _, u) in rows.items() if c == "output"}
        names = re.findall(r"`(\w+Controller)`", "\n".join(lines)) if \
            title.startswith("Controllers") else [title.split()[0]]
        for n in names:
            out.setdefault(n, {}).update(rows)
    return out


def test_declared_faces_keep_the_contract():
    """Every name the contract (docs/interfaces.md) lists is declared by its FMU's wrapper
    with the listed causality, type and (where the table gives one) unit."""
    from wmr_fmi_tools.docs import declared

    table = contract(_contract_text())
    assert {"Trajectory", "PIDController", "OmniPlatform", "StabilityMonitor", "WMR3NoSlip",
            "TorusContact", "WMR3Platform", "TorqueProfile"} <= set(table)
    problems = []
    for fmu, rows in table.items():
        specs = declared(fmu)
        for name, (caus, kind, unit) in rows.items():
            s = specs.get(name)
            if s is None:
                problems.append(f"{fmu}.{name}: not declared")
            elif s.causality != caus or s.kind != kind or (unit and s.unit != unit):
                problems.append(f"{fmu}.{name}: declared {s.causality} {s.kind} [{s.unit}], "
                                f"docs/interfaces.md says {caus} {kind} [{unit}]")
    assert not problems, "\n".join(problems)


def test_the_contract_keeps_every_name_first_promised():
    """The repository's contract holds every name of shared/design/INTERFACES.md's
    flat-system tables with the same causality, type and unit (and the uneven-terrain
    tables' names), so moving the contract into the repository dropped nothing."""
    path = _shared_interfaces_md()
    if path is None:
        pytest.skip("shared/design/INTERFACES.md is not next to this checkout")
    ours = contract(_contract_text())
    flat, uneven = path.read_text(encoding="utf-8").split("## Uneven-terrain")
    problems = [f"{fmu}.{n}" for fmu, rows in contract(flat).items() for n, row in rows.items()
                if ours.get(fmu, {}).get(n) != row]
    for fmu, rows in contract(uneven).items():
        if fmu in ours:  # the prose rows ("terrain, geometry and inertia") are not names
            names = [n for n in rows if re.fullmatch(r"[A-Za-z_]\w*(\[\d\])?(\.\w+)?", n)]
            problems += [f"{fmu}.{n}" for n in names if n not in ours[fmu]]
    assert not problems, f"missing from docs/interfaces.md's contract: {problems}"


def test_interfaces_md_is_current():
    """docs/interfaces.md's tables are what the wrappers declare (regenerated, compared)."""
    from wmr_fmi_tools import docs

    assert docs.update_interfaces(check=True), "run python -m wmr_fmi_tools.docs"


def test_a_dropped_name_breaks_the_contract():
    """The check can fail: a contract row naming a variable no wrapper declares is found."""
    from wmr_fmi_tools.docs import declared

    planted = contract("### StabilityMonitor\n| name | causality | unit | meaning |\n"
                       "|---|---|---|---|\n| xi, xi_dropped | output | N | |\n")
    specs = declared("StabilityMonitor")
    assert [n for n in planted["StabilityMonitor"] if n not in specs] == ["xi_dropped"]


def test_the_contract_parser_reads_the_table_notation():
    assert _expand("contact[1..3].x/.y/.z")[:2] == ["contact[1].x", "contact[1].y"]
    assert len(_expand("contact[1..3].x/.y/.z")) == 9
    assert _expand("`tau[1..3]`") == ["tau[1]", "tau[2]", "tau[3]"]
    assert _expand("mu_peak (+ model coefficients)") == ["mu_peak"]
