"""The code stays readable: the structural rules of the project, checked on every file.

Rules (``STYLE.md``, issue 14): no module over 600 lines, no function over 80
lines, no ``sys.path`` manipulation and no ``importlib.util.spec_from_file_location``
(the packages are importable as they are), no private name (``_x``) imported
from another module. The checks read the sources with :mod:`ast` only (nothing is
imported or run); :func:`test_the_checks_catch_planted_violations` shows that each
check fails on a file that breaks its rule, so a green run means something.
"""

from __future__ import annotations

import ast
from pathlib import Path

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
