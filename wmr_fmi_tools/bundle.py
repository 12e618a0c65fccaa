"""The project code an FMU carries, under a package name of its build's own.

All pythonfmu FMUs in a process share one interpreter and one ``sys.modules``.
Were the project packages bundled under their own names (``resources/wmr_models``),
the first FMU loaded would decide the library of every later one: a
WheelTraction.fmu built from a changed library, loaded after an OmniPlatform.fmu
of another build, would silently run the other build's physics. So the builder
(:mod:`wmr_fmi_tools.builder`) stages:

- every module of this project the wrapper imports, directly or through other
  project modules (found by reading the ``import`` statements with :mod:`ast`,
  those inside functions included), under ``resources/_wmr_<tag>/`` with their
  package structure (``_wmr_<tag>/wmr_models/traction.py``, ...);
- the wrapper itself as ``resources/<stem>_<wtag>.py`` (pythonfmu imports the
  wrapper by its module name, so that name must differ between builds too).

``<tag>`` is a hash of the staged files (their paths and contents, the FMI
version of the runtime included); ``<wtag>`` also covers the wrapper. Every
absolute import of a project package in the staged files is rewritten to the
staged name (``from wmr_models.traction import X`` -> ``from
_wmr_<tag>.wmr_models.traction import X``), token by token, so that line and
column numbers (tracebacks) stay those of the sources. Two FMUs share a module
only when their staged code is the same byte for byte.

"Project packages" are the top-level packages and modules of the source tree
that holds this package (:func:`project_names`). Imports given as strings
(``importlib.import_module("wmr_models.x")``) are not followed nor rewritten:
the FMU code has none (a test checks that the staged wrappers import).
"""

from __future__ import annotations

import ast
import hashlib
import io
import tokenize
from dataclasses import dataclass
from pathlib import Path

#: the source tree whose packages are bundled (the folder above this package)
ROOT = Path(__file__).resolve().parent.parent
#: the package prefix of a staged build (``_wmr_<tag>``)
PREFIX = "_wmr_"
#: what the staged package's ``__init__`` says
PACKAGE_DOC = '"""wmr-fmi project code bundled into an FMU (build {tag}; {n} modules)."""\n'


class BundleError(RuntimeError):
    """A project import that cannot be staged; the message names the file and the import."""


@dataclass(frozen=True)
class Staged:
    """What :func:`stage` wrote: the wrapper script, the package folder, the tags."""

    script: Path
    package: Path
    tag: str
    modules: tuple[str, ...]


def project_names(root: Path = ROOT) -> set[str]:
    """Top-level names of the project: folders with ``__init__.py``, ``*.py`` files."""
    names = {p.parent.name for p in root.glob("*/__init__.py")}
    names |= {p.stem for p in root.glob("*.py")}
    return {n for n in names if n.isidentifier() and not n.startswith(("_", "test"))}


def module_file(dotted: str, root: Path = ROOT) -> Path | None:
    """The source file of project module ``dotted`` (``a/b.py`` or ``a/b/__init__.py``)."""
    base = root.joinpath(*dotted.split("."))
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def _absolute(node: ast.ImportFrom, module: str, is_package: bool) -> str:
    """The absolute module of a ``from ... import`` in ``module``."""
    if node.level == 0:
        return node.module or ""
    parts = module.split(".")
    keep = len(parts) - node.level + (1 if is_package else 0)
    if keep <= 0:
        raise BundleError(f"{module}: relative import beyond the top-level package")
    base = ".".join(parts[:keep])
    return f"{base}.{node.module}" if node.module else base


def imported(tree: ast.AST, module: str, is_package: bool, names: set[str]) -> set[str]:
    """Project modules named by the imports in ``tree`` (of ``module``), with every
    ``from X import y`` that names a submodule ``X.y``."""
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] in names}
        elif isinstance(node, ast.ImportFrom):
            base = _absolute(node, module, is_package)
            if base.split(".")[0] not in names:
                continue
            out.add(base)
            out |= {f"{base}.{a.name}" for a in node.names
                    if a.name != "*" and module_file(f"{base}.{a.name}") is not None}
    return out


def closure(script: Path, root: Path = ROOT) -> dict[str, Path]:
    """Every project module ``script`` imports, directly or not, with its parent
    packages: {dotted name: source file}."""
    names = project_names(root)
    todo = sorted(imported(ast.parse(script.read_bytes(), str(script)), "__main__", False,
                           names))
    found: dict[str, Path] = {}
    while todo:
        dotted = todo.pop()
        parts = dotted.split(".")
        for i in range(1, len(parts) + 1):
            name = ".".join(parts[:i])
            if name in found:
                continue
            path = module_file(name, root)
            if path is None:
                raise BundleError(f"{script.name}: imports {dotted!r}, but {name!r} is no "
                                  f"module of {root}")
            found[name] = path
            tree = ast.parse(path.read_bytes(), str(path))
            todo += sorted(imported(tree, name, path.name == "__init__.py", names) - set(found))
    return dict(sorted(found.items()))


def _char_col(line: str, byte_col: int) -> int:
    """ast's UTF-8 byte offset on ``line`` as a character offset (tokenize's)."""
    return len(line.encode("utf-8")[:byte_col].decode("utf-8"))


def rewrite(source: str, package: str, names: set[str], what: str = "<source>") -> str:
    """``source`` with every absolute import of a top-level name in ``names`` moved under
    ``package``; line and column numbers of everything else are kept (module doc)."""
    tree = ast.parse(source, what)
    lines = source.splitlines(keepends=True)
    edits: list[tuple[int, int, int, str]] = []  # (line, col start, col end, text)
    tokens = list(tokenize.generate_tokens(io.StringIO(source).readline))
    starts = {(t.start[0], t.start[1]): i for i, t in enumerate(tokens)}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module \
                and node.module.split(".")[0] in names:
            col = _char_col(lines[node.lineno - 1], node.col_offset)
            i = starts[(node.lineno, col)] + 1  # the token after 'from'
            tok = tokens[i]
            while tok.type in (tokenize.NL, tokenize.COMMENT) or tok.string == "\\":
                i += 1
                tok = tokens[i]
            edits.append((tok.start[0], tok.start[1], tok.end[1], f"{package}.{tok.string}"))
        elif isinstance(node, ast.Import):
            tail = []
            for alias in node.names:
                top = alias.name.split(".")[0]
                if top not in names:
                    continue
                if alias.asname is None and "." not in alias.name:  # import X
                    new = f"{package}.{alias.name} as {alias.name}"
                else:  # import X.y as z / import X.y (binds X: bound again after it)
                    new = f"{package}.{alias.name}"
                    if alias.asname is None:
                        tail.append(f"from {package} import {top}")
                first = lines[alias.lineno - 1]
                start = _char_col(first, alias.col_offset)
                end = start + len(alias.name)
                if first[start:end] != alias.name:
                    raise BundleError(f"{what}:{alias.lineno}: cannot rewrite 'import "
                                      f"{alias.name}' (split over lines)")
                edits.append((alias.lineno, start, end, new))
            if tail:
                col = _char_col(lines[node.end_lineno - 1], node.end_col_offset)
                edits.append((node.end_lineno, col, col, "; " + "; ".join(dict.fromkeys(tail))))
    for line, start, end, text in sorted(edits, reverse=True):
        row = lines[line - 1]
        lines[line - 1] = row[:start] + text + row[end:]
    return "".join(lines)


def bundled_packages(names: list[str]) -> list[str]:
    """The staged packages (``_wmr_<tag>``) among an FMU's archive names."""
    return sorted({n.split("/")[1] for n in names if n.startswith(f"resources/{PREFIX}")
                   and n.endswith("/__init__.py") and n.count("/") == 2})


def _digest(items: list[tuple[str, bytes]]) -> str:
    h = hashlib.sha256()
    for name, data in items:
        h.update(name.encode() + b"\0" + len(data).to_bytes(8, "little") + data)
    return h.hexdigest()[:12]


def stage(script: Path, dest: Path, *, fmi: int = 2, root: Path = ROOT,
          patch=None) -> Staged:
    """Write the staged copy of ``script`` and its project modules into ``dest``.

    ``patch(dotted, text) -> text`` may change a module's source first (the builder
    binds the runtime's FMI version with it); it is part of the tag.
    """
    names = project_names(root)
    mods = closure(script, root)
    texts = {}
    for dotted, path in mods.items():
        text = path.read_text(encoding="utf-8")
        texts[dotted] = patch(dotted, text) if patch else text
    rel = {d: mods[d].relative_to(root).as_posix() for d in mods}
    tag = _digest([(f"fmi{fmi}", b"")] + [(rel[d], texts[d].encode()) for d in sorted(texts)])
    package = f"{PREFIX}{tag}"
    pkg_dir = dest / package
    pkg_dir.mkdir(parents=True)
    (pkg_dir / "__init__.py").write_text(PACKAGE_DOC.format(tag=tag, n=len(mods)),
                                         encoding="utf-8")
    for dotted, text in texts.items():
        out = pkg_dir / rel[dotted]
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(rewrite(text, package, names, rel[dotted]), encoding="utf-8")
    wrapper = script.read_text(encoding="utf-8")
    wtag = _digest([(package, b""), (script.name, wrapper.encode())])
    staged = dest / f"{script.stem}_{wtag}.py"
    staged.write_text(rewrite(wrapper, package, names, script.name), encoding="utf-8")
    return Staged(staged, pkg_dir, tag, tuple(mods))
