"""The project's import graph, read from the sources with :mod:`ast` (nothing is imported).

Every ``import`` / ``from ... import`` of every project source is an arrow from
its module to the project module it names, at module level or inside a
function (a function-level import runs later but is an arrow all the same: a
cycle held apart by one is still a cycle). ``from pkg import name`` points at
``pkg.name`` when that is a module, else at ``pkg`` (its ``__init__``).
Imports of other libraries are kept by their top-level name (``matplotlib``).
Imports under ``if TYPE_CHECKING:`` are not arrows: they never run;
``importlib.import_module("a.b")`` with a literal name is one.

``python tests/import_graph.py`` prints the package picture of
``docs/architecture.md``; ``--write`` puts it between the marked lines there
(``tests/test_structure.py`` fails when the file differs from it).
"""

from __future__ import annotations

import ast
import sys
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: the project's top-level packages and scripts (a module's package: its first name)
SOURCES = ("wmr_models", "wmr_sweep", "wmr_fmi_tools", "cosim", "wmr_apps", "fmus", "bench",
           "docs", "tests")
SCRIPTS = ("build_fmus.py",)
#: the marked lines of docs/architecture.md between which the picture stands
BEGIN, END = "<!-- import graph: begin -->", "<!-- import graph: end -->"


@dataclass(frozen=True)
class Arrow:
    """One import: ``src`` imports ``dst`` (a project module, or a library's top name)."""

    src: str
    dst: str
    line: int
    function: bool  # inside a function (runs when the function is called)
    project: bool
    comment: str = ""  # the comment on the import's line or the line above it


@dataclass
class Graph:
    modules: dict[str, Path] = field(default_factory=dict)
    arrows: list[Arrow] = field(default_factory=list)

    def project_arrows(self) -> list[Arrow]:
        return [a for a in self.arrows if a.project and a.src != a.dst]


def module_name(path: Path, root: Path) -> str:
    parts = list(path.relative_to(root).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def package_of(module: str) -> str:
    return module.split(".")[0]


class _Imports(ast.NodeVisitor):
    def __init__(self, module: str, is_package: bool, modules: set[str], lines: list[str]):
        self.module, self.is_package, self.modules, self.lines = (module, is_package,
                                                                  modules, lines)
        self.depth = 0
        self.found: list[Arrow] = []

    def visit_FunctionDef(self, node: ast.AST) -> None:
        self.depth += 1
        self.generic_visit(node)
        self.depth -= 1

    visit_AsyncFunctionDef = visit_Lambda = visit_FunctionDef

    def visit_If(self, node: ast.If) -> None:
        """``if TYPE_CHECKING:`` imports never run (annotations only): not arrows."""
        t = node.test
        if (isinstance(t, ast.Name) and t.id == "TYPE_CHECKING") or (
                isinstance(t, ast.Attribute) and t.attr == "TYPE_CHECKING"):
            for n in node.orelse:
                self.visit(n)
        else:
            self.generic_visit(node)

    def _comment(self, line: int) -> str:
        for text in (self.lines[line - 1], self.lines[line - 2] if line > 1 else ""):
            if "#" in text:
                return text.split("#", 1)[1].strip()
        return ""

    def _add(self, dst: str, node: ast.stmt | ast.expr) -> None:
        project = dst in self.modules
        top = dst if project else dst.split(".")[0]
        self.found.append(Arrow(self.module, top, node.lineno, self.depth > 0, project,
                                self._comment(node.lineno)))

    def _project(self, name: str) -> str:
        """The longest project module that ``name`` (dotted) is or lies in."""
        parts = name.split(".")
        for n in range(len(parts), 0, -1):
            if ".".join(parts[:n]) in self.modules:
                return ".".join(parts[:n])
        return name

    def visit_Import(self, node: ast.Import) -> None:
        for a in node.names:
            self._add(self._project(a.name), node)

    def visit_Call(self, node: ast.Call) -> None:
        """``importlib.import_module("a.b")`` with a literal name is an import too."""
        f = node.func
        name = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else ""
        if (name == "import_module" and node.args and isinstance(node.args[0], ast.Constant)
                and isinstance(node.args[0].value, str)):
            self._add(self._project(node.args[0].value), node)
        self.generic_visit(node)

    def visit_ImportFrom(self, node: ast.ImportFrom) -> None:
        base = node.module or ""
        if node.level:
            pkg = self.module.split(".") if self.is_package else self.module.split(".")[:-1]
            pkg = pkg[:len(pkg) - node.level + 1]
            base = ".".join([*pkg, *([node.module] if node.module else [])])
        if base == "__future__":
            return
        for a in node.names:
            sub = f"{base}.{a.name}"
            self._add(sub if sub in self.modules else self._project(base), node)


def project_files(root: Path = ROOT) -> list[Path]:
    files = [root / s for s in SCRIPTS if (root / s).exists()]
    for folder in SOURCES:
        files += sorted(p for p in (root / folder).rglob("*.py")
                        if "__pycache__" not in p.parts and "out" not in p.parts)
    return files


def read_graph(files: list[Path], root: Path = ROOT,
               extra: dict[str, str] | None = None) -> Graph:
    """The graph of ``files`` (paths under ``root``) and of ``extra`` ({module: source})."""
    sources = {module_name(p, root): (p, p.read_text(encoding="utf-8")) for p in files}
    sources.update({m: (root / (m.replace(".", "/") + ".py"), text)
                    for m, text in (extra or {}).items()})
    g = Graph(modules={m: p for m, (p, _) in sources.items()})
    names = set(g.modules)
    for m, (p, text) in sources.items():
        v = _Imports(m, p.name == "__init__.py", names, text.splitlines())
        v.visit(ast.parse(text, filename=str(p)))
        g.arrows += v.found
    return g


def cycles(g: Graph) -> list[list[str]]:
    """The import cycles: every strongly connected set of two or more modules (Tarjan)."""
    succ: dict[str, set[str]] = {m: set() for m in g.modules}
    for a in g.project_arrows():
        succ[a.src].add(a.dst)
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    out: list[list[str]] = []

    def visit(v: str) -> None:  # recursion depth: the longest import chain (tens)
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in sorted(succ[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(succ):
        if v not in index:
            visit(v)
    return sorted(out)


def package_arrows(g: Graph, skip: tuple[str, ...] = ("tests",)) -> dict[str, set[str]]:
    """{package: the other project packages it imports} (module and function level)."""
    out: dict[str, set[str]] = {package_of(m): set() for m in g.modules
                                if package_of(m) not in skip}
    for a in g.project_arrows():
        src, dst = package_of(a.src), package_of(a.dst)
        if src in out and src != dst:
            out[src].add(dst)
    return out


def layers(arrows: dict[str, set[str]]) -> list[list[str]]:
    """Packages by height: a package stands above everything it imports (top first)."""
    height: dict[str, int] = {}

    def h(p: str, seen: tuple[str, ...] = ()) -> int:
        if p not in height:
            if p in seen:
                raise ValueError(f"packages import each other: {' -> '.join([*seen, p])}")
            height[p] = 1 + max((h(q, (*seen, p)) for q in arrows.get(p, ())), default=-1)
        return height[p]

    for p in arrows:
        h(p)
    top = max(height.values(), default=0)
    return [sorted(p for p in height if height[p] == k) for k in range(top, -1, -1)]


def picture(g: Graph) -> str:
    """The package picture: one row per package, top layer first, with its arrows."""
    arrows = package_arrows(g)
    rows = ["```"]
    for k, layer in enumerate(layers(arrows)):
        if k:
            rows.append("  " + "-" * 70)
        for p in layer:
            rows.append(f"  {p:<16}-> {', '.join(sorted(arrows[p])) or '(no project package)'}")
    rows.append("```")
    return "\n".join(rows)


def with_picture(doc: str, pic: str) -> str:
    """``doc`` with ``pic`` between its marked lines."""
    if doc.count(BEGIN) != 1 or doc.count(END) != 1:
        raise ValueError(f"the document needs the lines {BEGIN!r} and {END!r} once each")
    head, rest = doc.split(BEGIN)
    _, tail = rest.split(END)
    return f"{head}{BEGIN}\n{pic}\n{END}{tail}"


if __name__ == "__main__":
    graph = read_graph(project_files())
    if "--write" in sys.argv:
        doc = ROOT / "docs" / "architecture.md"
        doc.write_text(with_picture(doc.read_text(encoding="utf-8"), picture(graph)),
                       encoding="utf-8")
    else:
        print(picture(graph))
