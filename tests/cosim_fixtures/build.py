"""Build the cosim test-fixture FMUs (plain pythonfmu slaves) with the project's toolchain.

pythonfmu writes no ``unit`` attributes, no ``UnitDefinitions`` and no output
``dependencies`` (PITFALLS 1-3), so after building, :func:`patch_fixture`
rewrites ``modelDescription.xml`` inside each zip from the tables below, with
the same patch the project's FMUs get (:mod:`wmr_fmi_tools.modeldesc`).
Building runs in a fresh interpreter (:func:`wmr_fmi_tools.builder.build_fmu`,
PITFALL 6).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from wmr_fmi_tools import builder, modeldesc
from wmr_fmi_tools.builder import build_fmu, check_fmu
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
    dest = Path(dest)
    out = {}
    with tempfile.TemporaryDirectory() as work:
        for name, script in SCRIPTS.items():
            src = Path(work) / script
            shutil.copy(HERE / script, src)
            fmu = build_fmu(name, src, dest, bundle=False, serialize=False, check=False,
                            cwd=Path(work))
            patch_fmu(fmu, lambda root, n=name: patch_fixture(root, UNITS.get(n, {}),
                                                              DEPENDENCIES.get(n, {})))
            check_fmu(fmu, name, bundled=False)
            out[name] = fmu
    return out


def cached_fixture_fmus(cache_root: Path | None = None) -> dict[str, Path]:
    """Build the fixtures once per source version into ``build/cosim_fixtures/<hash>``.

    Safe under pytest-xdist: each builder works in its own folder and renames it
    into place; a loser of the race uses the winner's folder.
    """
    digest = hashlib.sha256()
    for script in sorted(SCRIPTS.values()) + ["build.py"]:
        digest.update((HERE / script).read_bytes())
    for module in (builder, modeldesc):  # the toolchain the fixtures are built with
        digest.update(Path(module.__file__).read_bytes())
    root = Path(cache_root) if cache_root else HERE.parents[1] / "build" / "cosim_fixtures"
    final = root / digest.hexdigest()[:16]
    if not all((final / f"{n}.fmu").exists() for n in SCRIPTS):
        root.mkdir(parents=True, exist_ok=True)
        work = Path(tempfile.mkdtemp(dir=root, prefix=".tmp-"))
        build_fixture_fmus(work)
        try:
            os.rename(work, final)
        except OSError:
            shutil.rmtree(work, ignore_errors=True)
    return {n: final / f"{n}.fmu" for n in SCRIPTS}


if __name__ == "__main__":
    print(build_fixture_fmus(Path(sys.argv[1] if len(sys.argv) > 1 else "build/cosim_fixtures")))
