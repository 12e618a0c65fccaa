"""build_fmus.py: fresh-process builds, bundled library, system hook.

* Building from a process that has already loaded a pythonfmu FMU still gives
  an FMU with binaries/ (the build runs in a fresh interpreter: PITFALL 6).
* The FMU runs on its bundled ``resources/_wmr_<tag>/wmr_models``: in a
  subprocess whose import of the repository's ``wmr_models`` is blocked,
  WheelTraction and OmniPlatform still instantiate and step, the library they
  loaded comes from the FMUs' extraction folders, and no top-level
  ``wmr_models`` is imported at all.
* ``build_systems`` calls ``systems/<name>.py:build_system(fmu_dir, out_ssp)``.
"""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from wmr_fmi_tools.builder import build_fmu
from wmr_fmi_tools.bundle import bundled_packages
from wmr_fmi_tools.host import Instance, ensure_built

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.fmu


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_built()


def test_build_after_loading_an_fmu_still_has_binaries(fmu_dir, tmp_path):
    inst = Instance(fmu_dir / "WheelTraction.fmu", "loaded")
    try:
        out = build_fmu("WheelTraction", ROOT / "fmus" / "WheelTraction" /
                           "wheel_traction_fmu.py", tmp_path)
    finally:
        inst.close()
    with zipfile.ZipFile(out) as zf:
        names = zf.namelist()
    assert "binaries/linux64/WheelTraction.so" in names
    (package,) = bundled_packages(names)
    assert f"resources/{package}/wmr_models/traction.py" in names
    assert not [n for n in names if n.startswith(("resources/wmr_models/",
                                                  "resources/wmr_fmi_tools/"))]
    assert f"resources/{package}/wmr_fmi_tools/__init__.py" in names  # checks host packages
    assert not any("wmr_fmu_base" in n for n in names)  # no shim
    assert "documentation/README.md" in names


BLOCKED = r"""
import importlib.abc, importlib.machinery, sys
REPO = sys.argv[1]
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name == "wmr_models" or name.startswith("wmr_models."):
            spec = importlib.machinery.PathFinder.find_spec(name, path)
            if spec is None or (spec.origin or "").startswith(REPO):
                raise ImportError(f"blocked {name} from the repository")
            return spec
        return None
sys.meta_path.insert(0, Block())
from wmr_fmi_tools.host import Instance
from pathlib import Path
for name in ("WheelTraction", "OmniPlatform"):
    inst = Instance(Path(sys.argv[2]) / f"{name}.fmu", name)
    inst.set(**({"omega": 10.0, "v_roll": 0.9, "N": 100.0} if name == "WheelTraction"
                else {"F_t[1]": 5.0}))
    assert inst.step(0.01, 5) == 0
    print(name, inst.get1(inst.outputs[0]))
    inst.close()
assert "wmr_models" not in sys.modules, sys.modules["wmr_models"].__file__
print("WMR_MODELS_FROM", *sorted(m.__file__ for n, m in sys.modules.items()
                                 if n.endswith(".wmr_models.traction")))
# leave without interpreter teardown: pythonfmu's occasionally aborts at exit
# ("corrupted double-linked list") after all output is written (tests/conftest.py)
sys.stdout.flush()
__import__("os")._exit(0)
"""


def test_fmu_runs_on_its_bundled_library(fmu_dir):
    repo_lib = str(ROOT / "wmr_models")
    proc = subprocess.run([sys.executable, "-c", BLOCKED, repo_lib,
                           str(fmu_dir)],
                          capture_output=True, text=True, timeout=300, cwd="/")
    assert proc.returncode == 0, proc.stderr[-3000:]
    line = [s for s in proc.stdout.splitlines() if s.startswith("WMR_MODELS_FROM")][0]
    origins = line.split()[1:]
    assert origins and all("/resources/_wmr_" in o for o in origins), origins
    assert not any(o.startswith(repo_lib) for o in origins)


def test_build_systems_writes_a_readable_ssp(fmu_dir, tmp_path):
    """``wmr_apps.systems.build_systems`` runs each system's ``build_system`` in a child process."""
    from cosim import read_ssp
    from wmr_apps.systems import build_systems

    outs = {p.stem: p for p in build_systems(fmu_dir, tmp_path / "systems")}
    assert outs["omni3_flat"] == tmp_path / "systems" / "omni3_flat.ssp"
    assert len(read_ssp(outs["omni3_flat"]).instances) == 8
    assert len(read_ssp(outs["wmr3_noslip"]).instances) == 3
    assert len(read_ssp(outs["wmr3_compliant"]).instances) == 9


def test_readme_variable_tables_are_current():
    from wmr_fmi_tools import docs

    stale = [n for n in docs.NAMES if not docs.update(n, check=True)]
    assert not stale, f"run python -m wmr_fmi_tools.docs: stale tables in {stale}"
