"""The code stays readable and layered: the structural rules of the project, checked on
every file.

Rules (the team's style note, kept outside this repository): no module over 600
lines, no function over 80 lines, no ``sys.path`` manipulation and no
``importlib.util.spec_from_file_location`` (the packages are importable as they
are), no private name (``_x``) imported from another module. The layers
(``docs/architecture.md``, section "Layers"): every import follows the
allowed-imports table there, no import cycle, at most
:data:`MAX_FUNCTION_IMPORTS` function-level imports of project modules outside
``tests/``, each with its reason in a comment, and the picture there is the one
:mod:`import_graph` draws. The checks read the sources with :mod:`ast` only
(nothing is imported or run); the ``planted`` tests show that each check fails
on sources that break its rule, so a green run means something.
"""

from __future__ import annotations

import ast
import re
import sys
import tomllib
from pathlib import Path

import import_graph as ig
import pytest

ROOT = Path(__file__).resolve().parents[1]
#: The project's Python: packages, tools, tests, benchmarks and the top-level scripts.
FOLDERS = ("wmr_models", "cosim", "fmus", "wmr_fmi_tools", "wmr_apps", "bench", "wmr_sweep",
           "tests")
#: Top-level names of the project's modules (for ``m._x``: other libraries' private
#: attributes such as ``os._exit`` are their business).
PROJECT_ROOTS = set(FOLDERS) | {p.stem for p in ROOT.glob("*.py")} | {
    p.parent.name for p in (ROOT / "tests").glob("*/__init__.py")}
MAX_MODULE_LINES = 600
MAX_FUNCTION_LINES = 80


def project_files(root: Path = ROOT) -> list[Path]:
    files = sorted(root.glob("*.py"))
    for folder in FOLDERS:
        files += sorted(p for p in (root / folder).rglob("*.py")
                        if "__pycache__" not in p.parts and "out" not in p.parts)
    return files


def module_too_long(path: Path, tree: ast.Module, text: str) -> list[str]:
    n = len(text.splitlines())
    return [f"{n} lines (> {MAX_MODULE_LINES}): split the module"] if n > MAX_MODULE_LINES else []


def functions_too_long(path: Path, tree: ast.Module, text: str) -> list[str]:
    out = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            n = node.end_lineno - node.lineno + 1
            if n > MAX_FUNCTION_LINES:
                out.append(f"line {node.lineno}: {node.name}() has {n} lines "
                           f"(> {MAX_FUNCTION_LINES}): split it")
    return out


def path_tricks(path: Path, tree: ast.Module, text: str) -> list[str]:
    out = []
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and node.attr == "path"
                and isinstance(node.value, ast.Name) and node.value.id == "sys"):
            out.append(f"line {node.lineno}: sys.path: import the package instead")
        name = (node.attr if isinstance(node, ast.Attribute)
                else node.id if isinstance(node, ast.Name) else None)
        if name == "spec_from_file_location":
            out.append(f"line {node.lineno}: spec_from_file_location: import the module instead")
        if isinstance(node, ast.ImportFrom) and any(
                a.name == "spec_from_file_location" for a in node.names):
            out.append(f"line {node.lineno}: spec_from_file_location imported")
    return out


def private_imports(path: Path, tree: ast.Module, text: str) -> list[str]:
    """``from m import _x``, and ``m._x`` for a project module ``m`` bound by an import."""
    out, modules = [], set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            for a in node.names:
                if a.name.startswith("_") and not a.name.startswith("__"):
                    out.append(f"line {node.lineno}: private name {a.name} imported from "
                               f"{node.module}: make it public there")
                if (node.module or "").split(".")[0] in PROJECT_ROOTS:
                    modules.add(a.asname or a.name)  # may be a module: checked below
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] in PROJECT_ROOTS:
                    modules.add(a.asname or a.name.split(".")[0])
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                and node.value.id in modules and node.attr.startswith("_")
                and not node.attr.startswith("__")):
            out.append(f"line {node.lineno}: private name {node.value.id}.{node.attr} used "
                       "from another module: make it public there")
    return out


CHECKS = (module_too_long, functions_too_long, path_tricks, private_imports)


def violations(files: list[Path], root: Path = ROOT) -> dict[str, list[str]]:
    """{check name: ["file: what", ...]} over the files."""
    found: dict[str, list[str]] = {c.__name__: [] for c in CHECKS}
    for path in files:
        text = path.read_text(encoding="utf-8")
        tree = ast.parse(text, filename=str(path))
        for check in CHECKS:
            found[check.__name__] += [f"{path.relative_to(root)}: {m}"
                                      for m in check(path, tree, text)]
    return found


@pytest.fixture(scope="module")
def found() -> dict[str, list[str]]:
    files = project_files()
    assert len(files) > 100, "the project's sources were not found"
    return violations(files)


@pytest.mark.parametrize("check", [c.__name__ for c in CHECKS])
def test_structural_rule_holds(found, check):
    assert not found[check], "\n".join(found[check])


PLANTED = {
    "module_too_long": "x = 1\n" * (MAX_MODULE_LINES + 1),
    "functions_too_long": "def f():\n" + "    y = 1\n" * MAX_FUNCTION_LINES,
    "path_tricks": ("import sys\nimport importlib.util\nsys.path.insert(0, 'x')\n"
                    "s = importlib.util.spec_from_file_location('m', 'm.py')\n"),
    "private_imports": ("from wmr_models.wmr3.inverse import _inverse_pieces\n"
                        "import wmr_models.omni as omni\nomni._private()\n"),
}


def test_the_checks_catch_planted_violations(tmp_path):
    """Each rule is broken once in its own file; each check must report exactly that
    file (and the clean file must pass every check)."""
    (tmp_path / "clean.py").write_text("def g():\n    return 1\n", encoding="utf-8")
    for name, text in PLANTED.items():
        (tmp_path / f"{name}.py").write_text(text, encoding="utf-8")
    found = violations(sorted(tmp_path.glob("*.py")), tmp_path)
    for name in PLANTED:
        files = {m.split(":")[0] for m in found[name]}
        assert files == {f"{name}.py"}, (name, found[name])
    assert len(found["path_tricks"]) >= 2 and len(found["private_imports"]) == 2


# ---- the layers: allowed imports, cycles, function-level imports, the picture ----

ARCHITECTURE = ROOT / "docs" / "architecture.md"
TABLE_BEGIN, TABLE_END = "<!-- allowed imports: begin -->", "<!-- allowed imports: end -->"
MAX_FUNCTION_IMPORTS = 10
ANY = "any"


def allowed_imports(doc: str) -> dict[str, tuple[set[str], set[str]]]:
    """{package: (project packages, other libraries)} from the table between the marks
    (``any``: no limit, kept as ``{"any"}``)."""
    table = doc.split(TABLE_BEGIN)[1].split(TABLE_END)[0]
    out = {}
    for row in table.strip().splitlines()[2:]:
        cells = [c.strip() for c in row.strip().strip("|").split("|")]
        pkg, project, libs = cells[0].strip("`"), cells[1], cells[2]
        out[pkg] = tuple({n.strip() for n in c.split(",")} - {"none"} for c in (project, libs))
    return out


def forbidden_imports(g: ig.Graph, table: dict[str, tuple[set[str], set[str]]]) -> list[str]:
    """Every arrow the table does not allow, as ``module:line imports name``."""
    out = []
    for a in g.arrows:
        pkg = ig.package_of(a.src)
        if pkg not in table:
            out.append(f"{a.src}: package {pkg} is not in the allowed-imports table")
            continue
        project, libs = table[pkg]
        if a.project:
            dst = ig.package_of(a.dst)
            ok = dst == pkg or ANY in project or dst in project
        else:
            ok = a.dst in sys.stdlib_module_names or ANY in libs or a.dst in libs
        if not ok:
            out.append(f"{a.src}:{a.line} imports {a.dst}")
    return sorted(set(out))


def function_imports(g: ig.Graph) -> list[ig.Arrow]:
    """The function-level imports of project modules outside ``tests/`` (one per line)."""
    seen, out = set(), []
    for a in g.project_arrows():
        if a.function and ig.package_of(a.src) != "tests" and (a.src, a.line) not in seen:
            seen.add((a.src, a.line))
            out.append(a)
    return out


def uncommented(arrows: list[ig.Arrow]) -> list[str]:
    return [f"{a.src}:{a.line} imports {a.dst} in a function without a comment giving "
            "the reason" for a in arrows if not a.comment]


@pytest.fixture(scope="module")
def graph() -> ig.Graph:
    g = ig.read_graph(ig.project_files())
    assert len(g.modules) > 100 and len(g.project_arrows()) > 300, "sources not found"
    return g


def test_imports_follow_the_allowed_imports_table(graph):
    table = allowed_imports(ARCHITECTURE.read_text(encoding="utf-8"))
    assert {"wmr_models", "cosim", "wmr_apps"} <= set(table)
    assert table["wmr_models"] == (set(), {"numpy", "scipy", "control"})
    assert not (table["cosim"][0] & {"wmr_models", "wmr_apps", "wmr_fmi_tools", ANY})
    bad = forbidden_imports(graph, table)
    assert not bad, "\n".join(bad)


def test_no_import_cycle(graph):
    assert ig.cycles(graph) == []


def test_function_level_imports_are_few_and_explained(graph):
    found = function_imports(graph)
    assert len(found) <= MAX_FUNCTION_IMPORTS, "\n".join(f"{a.src}:{a.line}" for a in found)
    assert not uncommented(found), "\n".join(uncommented(found))


def test_the_architecture_picture_is_drawn_from_the_code(graph):
    doc = ARCHITECTURE.read_text(encoding="utf-8")
    assert doc == ig.with_picture(doc, ig.picture(graph)), (
        "docs/architecture.md's import picture differs from the code: run "
        "`python tests/import_graph.py --write`")


def test_installed_top_level_names_are_the_project_packages():
    """pyproject installs the library packages of the table (no ``systems``, no shim)."""
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    find = cfg["tool"]["setuptools"]["packages"]["find"]["include"]
    assert "py-modules" not in cfg["tool"]["setuptools"]
    assert sorted(re.sub(r"\*$", "", n) for n in find) == sorted(
        ["wmr_models", "wmr_sweep", "cosim", "wmr_fmi_tools", "wmr_apps"])
    assert not (ROOT / "wmr_fmu_base.py").exists() and not (ROOT / "systems").exists()


#: sources planted next to the real ones: each breaks one rule of the layers
PLANTED_LAYERS = {
    "wmr_models.planted_plot": "import matplotlib\n",
    "wmr_models.planted_up": "def f():\n    from cosim.system import System\n    return System\n",
    "cosim.planted_robot": "from wmr_models.omni import OmniRobot\n",
    "cosim.planted_a": "from cosim import planted_b\n",
    "cosim.planted_b": "import importlib\nimportlib.import_module('cosim.planted_a')\n",
    "wmr_apps.planted_lazy": ("def f():\n    import wmr_models.omni\n\n\ndef g():\n"
                              "    # optional heavy dependency: the reason\n"
                              "    import wmr_models.terrain\n"),
}


def test_the_layer_checks_catch_planted_violations():
    """Each planted source breaks its rule and each check reports exactly that; the
    real table and the real sources are used, so this is the checks as they run."""
    table = allowed_imports(ARCHITECTURE.read_text(encoding="utf-8"))
    g = ig.read_graph(ig.project_files(), extra=PLANTED_LAYERS)
    bad = forbidden_imports(g, table)
    assert bad == ["cosim.planted_robot:1 imports wmr_models.omni",
                   "wmr_models.planted_plot:1 imports matplotlib",
                   "wmr_models.planted_up:2 imports cosim.system"], bad
    assert ig.cycles(g) == [["cosim.planted_a", "cosim.planted_b"]]
    lazy = sorted((a for a in function_imports(g) if ".planted_" in a.src),
                  key=lambda a: (a.src, a.line))
    assert [(a.src, a.line) for a in lazy] == [("wmr_apps.planted_lazy", 2),
                                               ("wmr_apps.planted_lazy", 7),
                                               ("wmr_models.planted_up", 2)]
    assert uncommented(lazy) == [
        "wmr_apps.planted_lazy:2 imports wmr_models.omni in a function without a comment "
        "giving the reason",
        "wmr_models.planted_up:2 imports cosim.system in a function without a comment "
        "giving the reason"]
    with pytest.raises(ValueError, match="import each other"):
        ig.layers({"a": {"b"}, "b": {"a"}})


def test_a_stale_picture_is_refused():
    doc = f"x\n{ig.BEGIN}\nold picture\n{ig.END}\ny\n"
    new = ig.with_picture(doc, "new picture")
    assert new != doc and new == f"x\n{ig.BEGIN}\nnew picture\n{ig.END}\ny\n"
    with pytest.raises(ValueError, match="needs the lines"):
        ig.with_picture("no marks", "p")
