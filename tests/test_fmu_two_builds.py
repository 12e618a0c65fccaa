"""FMUs of two builds in one process: each runs the library it was built with.

A WheelTraction.fmu is built from a temporary copy of the source tree whose
``wmr_models/traction.py`` multiplies the traction force by :data:`FACTOR`
(one build into ``tmp_path``). It is loaded into one process beside
``build/fmus/WheelTraction.fmu`` and ``build/fmus/OmniPlatform.fmu`` of the
current build, in both orders (changed FMU last, after the current ones; and
first), in our master (``cosim.host`` through ``wmr_fmi_tools.host.Instance``),
FMPy (``FMU2Slave``) and libcosim (libcosimpy), each in a fresh process
(``tests/two_builds_runs.py``).

Reference: the current library's ``TractionModel`` with the FMU's default
parameters (read from its model description) at omega = 10 rad/s, v_roll =
0.9 m/s, N = 100 N; the changed FMU must give FACTOR times it. Tolerance
rtol 1e-12: the same float operations (the FMU's scalar path); the two
expected values differ by 50 %, so a process in which one build runs the
other's library fails. That is what happened when the project packages were
bundled under their own names (``resources/wmr_models``): the FMU loaded
second ran the first one's ``wmr_models``.

The staging itself (``wmr_fmi_tools.bundle``): the rewritten imports bind the
same names, keep every line number, and the tag changes with the library.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description

from wmr_fmi_tools.bundle import PREFIX, bundled_packages, closure, project_names, rewrite
from wmr_fmi_tools.host import ensure_built
from wmr_models.traction import TractionModel, make_curve

ROOT = Path(__file__).resolve().parents[1]
HERE = Path(__file__).resolve().parent
WRAPPER = ROOT / "fmus" / "WheelTraction" / "wheel_traction_fmu.py"
#: the changed library's traction force / the current one's
FACTOR = 1.5
CHANGES = [("return mu_f * max(N, 0.0), lam_f, mu_f",
            f"return {FACTOR} * mu_f * max(N, 0.0), lam_f, mu_f"),
           ("force = mu * np.maximum(", f"force = {FACTOR} * mu * np.maximum(")]
INPUTS = {"omega": 10.0, "v_roll": 0.9, "N": 100.0}
BUILD = ("import sys; from pathlib import Path; import wmr_fmi_tools.builder as b; "
         "assert b.__file__.startswith(sys.argv[3]), b.__file__; "
         "b.build_fmu('WheelTraction', Path(sys.argv[1]), Path(sys.argv[2]))")


@pytest.fixture(scope="module")
def fmu_dir() -> Path:
    return ensure_built()


@pytest.fixture(scope="module")
def changed_fmu(tmp_path_factory) -> Path:
    """WheelTraction.fmu built by the builder of a copy of the tree with FACTOR in
    ``wmr_models/traction.py``."""
    tree = tmp_path_factory.mktemp("changed_tree")
    ignore = shutil.ignore_patterns("__pycache__")
    for top in {m.split(".")[0] for m in closure(WRAPPER)} | {"wmr_fmi_tools"}:
        src = ROOT / top
        if src.is_dir():
            shutil.copytree(src, tree / top, ignore=ignore)
        else:
            shutil.copy2(src.with_suffix(".py"), tree / f"{top}.py")
    shutil.copytree(WRAPPER.parent, tree / "fmus" / WRAPPER.parent.name, ignore=ignore)
    lib = tree / "wmr_models" / "traction.py"
    text = lib.read_text(encoding="utf-8")
    for old, new in CHANGES:
        assert text.count(old) == 1, f"wmr_models/traction.py changed: update CHANGES ({old})"
        text = text.replace(old, new)
    lib.write_text(text, encoding="utf-8")
    env = {**os.environ, "PYTHONPATH": str(tree)}
    proc = subprocess.run([sys.executable, "-c", BUILD, str(tree / WRAPPER.relative_to(ROOT)),
                           str(tree / "out"), str(tree)], cwd=tree, env=env,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return tree / "out" / "WheelTraction.fmu"


def expected_force(fmu: Path) -> float:
    """F_t of the current library for :data:`INPUTS`, with the FMU's default parameters."""
    start = {v.name: v.start for v in read_model_description(str(fmu)).modelVariables}
    assert int(start["model"]) == 0 and float(start["sigma"]) == 0.0
    curve = make_curve(0, **{k: float(start[k]) for k in ("mu_peak", "slip_peak",
                                                          "slide_ratio")})
    model = TractionModel(curve, r=float(start["r"]), v_eps=float(start["v_eps"]))
    return model.evaluate(*(float(INPUTS[k]) for k in ("omega", "v_roll", "N")))[0]


def _packages(fmu: Path) -> list[str]:
    with zipfile.ZipFile(fmu) as zf:
        return bundled_packages(zf.namelist())


def test_builds_bundle_the_library_under_names_of_their_own(fmu_dir, changed_fmu):
    current, changed = _packages(fmu_dir / "WheelTraction.fmu"), _packages(changed_fmu)
    assert len(current) == len(changed) == 1 and current != changed
    assert current[0].startswith(PREFIX)
    with zipfile.ZipFile(changed_fmu) as zf:
        lib = zf.read(f"resources/{changed[0]}/wmr_models/traction.py").decode()
    assert CHANGES[0][1] in lib


@pytest.mark.parametrize("order", ["changed-last", "changed-first"])
@pytest.mark.parametrize("tool", ["cosim", "fmpy", "libcosim"])
def test_each_fmu_runs_its_own_library(fmu_dir, changed_fmu, tool, order):
    fmus = [("omni", fmu_dir / "OmniPlatform.fmu"), ("current", fmu_dir / "WheelTraction.fmu"),
            ("changed", changed_fmu)]
    if order == "changed-first":
        fmus.reverse()
    proc = subprocess.run([sys.executable, str(HERE / "two_builds_runs.py"), tool,
                           json.dumps([(label, str(p)) for label, p in fmus])],
                          capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr[-3000:]
    got = json.loads(proc.stdout.strip().splitlines()[-1])
    assert all(r["ok"] for r in got.values()), got
    want = expected_force(fmu_dir / "WheelTraction.fmu")
    assert got["current"]["F_t"] == pytest.approx(want, rel=1e-12)
    assert got["changed"]["F_t"] == pytest.approx(FACTOR * want, rel=1e-12)
    assert abs(got["omni"]["x"]) < 1.0  # 50 ms from rest


CHECK_BINDINGS = """
import json, sys
sys.path.insert(0, sys.argv[1])
exec(compile(open(sys.argv[2]).read(), sys.argv[2], "exec"), ns := {})
print(json.dumps({k: getattr(v, "__name__", None) if k != "make_curve" else v.__module__
                  for k, v in ns.items() if k != "__builtins__"}))
"""


def test_rewrite_binds_the_same_names_on_the_same_lines(tmp_path):
    """Each import form, rewritten, binds the same names to the staged modules (run
    against a package ``_wmr_test`` that links the source packages), on the same lines."""
    src = ("import wmr_models\nimport wmr_models.traction\n"
           "import wmr_models.traction as T, json\n"
           "from wmr_models.traction import (make_curve,  # c\n    slip_ratio)\n"
           "x = 1; import wmr_fmi_tools.bundle\nfrom   wmr_fmi_tools import bundle\n"
           "import numpy\n")
    out = rewrite(src, "_wmr_test", project_names())
    assert len(out.splitlines()) == len(src.splitlines())
    assert out.splitlines()[3:5] == ["from _wmr_test.wmr_models.traction import (make_curve,"
                                     "  # c", "    slip_ratio)"]
    assert out.splitlines()[-1] == "import numpy"
    pkg = tmp_path / "_wmr_test"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    for top in ("wmr_models", "wmr_fmi_tools"):
        (pkg / top).symlink_to(ROOT / top, target_is_directory=True)
    (tmp_path / "staged.py").write_text(out)
    proc = subprocess.run([sys.executable, "-c", CHECK_BINDINGS, str(tmp_path),
                           str(tmp_path / "staged.py")], capture_output=True, text=True,
                          timeout=300, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-2000:]
    bound = json.loads(proc.stdout)
    assert bound == {"wmr_models": "_wmr_test.wmr_models", "T": "_wmr_test.wmr_models.traction",
                     "json": "json", "make_curve": "_wmr_test.wmr_models.traction",
                     "slip_ratio": "slip_ratio", "x": None,
                     "wmr_fmi_tools": "_wmr_test.wmr_fmi_tools",
                     "bundle": "_wmr_test.wmr_fmi_tools.bundle", "numpy": "numpy",
                     "_wmr_test": "_wmr_test"}  # bound by 'import _wmr_test.X.y' as well
