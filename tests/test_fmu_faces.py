"""The FMUs' faces do not change by accident: each built model description equals its
stored normal form in ``tests/data/model_descriptions/``.

The stored files were generated from main before the toolchain refactor
(commit 0caeb88, ``wmr_fmi_tools.modeldesc.normalised``: guid, generation
date and tool dropped, attributes in canonical order, so the comparison is
exact, not a tolerance). When a face changes on purpose, regenerate the file
of that FMU and say why in the commit::

    python -m wmr_fmi_tools.modeldesc tests/data/model_descriptions build/fmus/Name.fmu

A new FMU gets its file the same way (FMUs without a stored file are not compared).
"""

from __future__ import annotations

import difflib
from pathlib import Path

import pytest
from cosim_fixtures.build import cached_fixture_fmus

from wmr_fmi_tools.host import ensure_built
from wmr_fmi_tools.modeldesc import read_normalised

pytestmark = pytest.mark.fmu

STORED = Path(__file__).resolve().parent / "data" / "model_descriptions"
FIXTURES = ("CosimIntegrator", "CosimGain", "CosimSource")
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


def test_every_project_fmu_and_fixture_has_a_stored_face():
    assert set(FIXTURES) <= set(NAMES)
    assert {"WheelTraction", "OmniPlatform", "LtiPdController"} <= set(NAMES)
