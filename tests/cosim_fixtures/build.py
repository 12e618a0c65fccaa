"""Build the cosim test-fixture FMUs (plain pythonfmu slaves) with the project's toolchain.

pythonfmu writes no ``unit`` attributes, no ``UnitDefinitions`` and no output
``dependencies`` (PITFALLS 1-3), so after building, :func:`patch_fixture`
rewrites ``modelDescription.xml`` inside each zip from the tables below, with
the same patch the project's FMUs get (:mod:`wmr_fmi_tools.modeldesc`).
Building runs in a fresh interpreter (:func:`wmr_fmi_tools.builder.build_fmu`,
PITFALL 6).
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from wmr_fmi_tools.builder import build_plain_fmus, cached
from wmr_fmi_tools.modeldesc import (
    add_unit_definitions,
    patch_fmu,
    replace_model_structure,
    set_units,
)

HERE = Path(__file__).resolve().parent

#: FMU name -> script file (unique file names: PITFALL 5)
SCRIPTS = {
    "CosimIntegrator": "cosim_fx_integrator.py",
    "CosimGain": "cosim_fx_gain.py",
    "CosimSource": "cosim_fx_source.py",
}
#: FMU name -> {variable: unit}
UNITS = {
    "CosimIntegrator": {"u": "m/s", "y": "m"},
    "CosimSource": {"y": "km/h"},
}
#: FMU name -> {output: [inputs it depends on]} (None: attribute left out = all inputs)
DEPENDENCIES = {
    "CosimIntegrator": {"y": [], "steps": []},
    "CosimGain": {"y": ["u"]},
    "CosimSource": {"y": []},
}
#: unit name -> BaseUnit attributes
UNIT_DEFS = {"m": {"m": 1}, "m/s": {"m": 1, "s": -1}, "km/h": {"m": 1, "s": -1, "factor": 1 / 3.6},
             "s": {"s": 1}}


def patch_fixture(root: ET.Element, units: dict[str, str],
                  dependencies: dict[str, list[str] | None]) -> None:
    """Add units, ``UnitDefinitions``, output dependencies and ``InitialUnknowns``."""
    add_unit_definitions(root, set_units(root, units), UNIT_DEFS)
    variables = root.find("ModelVariables")
    assert variables is not None
    outs = [sv for sv in variables if sv.get("causality") == "output"]
    rows = [(sv.get("name", ""), dependencies.get(sv.get("name", ""))) for sv in outs]
    initial = [row for row, sv in zip(rows, outs, strict=True) if sv.get("initial") != "exact"]
    replace_model_structure(root, rows, initial)


def build_fixture_fmus(dest: Path) -> dict[str, Path]:
    """Build every fixture FMU into ``dest``; return ``{name: path}``."""
    def patch(name: str, fmu: Path) -> None:
        patch_fmu(fmu, lambda root: patch_fixture(root, UNITS.get(name, {}),
                                                  DEPENDENCIES.get(name, {})))

    return build_plain_fmus({n: HERE / s for n, s in SCRIPTS.items()}, Path(dest), patch=patch)


def cached_fixture_fmus(cache_root: Path | None = None) -> dict[str, Path]:
    """Build the fixtures once per source version into ``build/cosim_fixtures/<hash>``."""
    root = Path(cache_root) if cache_root else HERE.parents[1] / "build" / "cosim_fixtures"
    return cached(build_fixture_fmus, SCRIPTS, root,
                  [HERE / s for s in sorted(SCRIPTS.values())] + [HERE / "build.py"])


if __name__ == "__main__":
    print(build_fixture_fmus(Path(sys.argv[1] if len(sys.argv) > 1 else "build/cosim_fixtures")))
