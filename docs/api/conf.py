"""Sphinx configuration of the API reference (``make docs`` -> ``build/docs/index.html``).

The reference is generated from the docstrings (autodoc + napoleon; math through
MathJax). One page per module is written into ``generated/`` at every build by
:func:`write_module_pages`, from the packages found in the source tree, so a module that
moves or appears needs no edit here.
"""

from __future__ import annotations

import pkgutil
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

#: the project's packages, in the order of the layers (lowest first); absent ones skipped
PACKAGES = ("wmr_models", "wmr_sweep", "wmr_fmi_tools", "cosim", "wmr_apps")
#: modules that run a program when imported (entry points), not a library
SKIP = ("__main__",)

project = "wmr-fmi"
author = "the wmr-fmi developers"
extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon", "sphinx.ext.mathjax"]
exclude_patterns = ["_build"]
html_theme = "alabaster"
html_static_path: list[str] = []
# each object documented where it is defined (a package's re-exports are not repeated)
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": True,
                           "ignore-module-all": True}
autodoc_member_order = "bysource"
autodoc_typehints = "description"
# the project's own cross-references are resolved; those to numpy, scipy, ... are not
# (no network for intersphinx), so missing-reference warnings stay off (nitpicky = False)
nitpicky = False
# an unqualified name in a docstring or type hint (``type``, ``name``, ``unit``, ``r``) that
# several classes define as an attribute is linked to the first; not worth a warning
suppress_warnings = ["ref.python"]
napoleon_google_docstring = True
napoleon_numpy_docstring = True
# "Attributes" sections as fields of their class (autodoc documents the attributes too)
napoleon_use_ivar = True

#: ``|x|`` in the docstrings is a norm or an absolute value, not a substitution
_NORM = re.compile(r"(?<![\\|])\|(?=[^\s|])([^|\n]*?[^\s\\|])\|(?!\|)")


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip())


def escape_norms(app, what, name, obj, options, lines):
    """Escape ``|x|`` in docstring lines outside literal blocks and inline literals."""
    block = None  # indentation of the line that opened a literal block (``::``)
    for k, line in enumerate(lines):
        if block is not None:
            if not line.strip() or _indent(line) > block:
                continue
            block = None
        if line.rstrip().endswith("::"):
            block = _indent(line)
        parts = line.split("``")
        parts[::2] = [_NORM.sub(lambda m: "\\|" + m.group(1) + "\\|", p) for p in parts[::2]]
        lines[k] = "``".join(parts)


def setup(app):
    app.connect("autodoc-process-docstring", escape_norms)


def modules(package: str) -> list[str]:
    """Every module of ``package`` (itself first), entry points left out."""
    base = ROOT / package
    out = [package]
    for info in pkgutil.walk_packages([str(base)], prefix=f"{package}."):
        if info.name.rsplit(".", 1)[-1] not in SKIP:
            out.append(info.name)
    return sorted(out)


def write_module_pages(dest: Path) -> list[str]:
    """One ``automodule`` page per module under ``dest``; returns the packages written."""
    dest.mkdir(exist_ok=True)
    for old in dest.glob("*.rst"):
        old.unlink()
    written = []
    for package in PACKAGES:
        if not (ROOT / package / "__init__.py").exists():
            continue
        written.append(package)
        names = modules(package)
        for name in names:
            title = f"``{name}``"
            (dest / f"{name}.rst").write_text(
                f"{title}\n{'=' * len(title)}\n\n.. automodule:: {name}\n", encoding="utf-8")
        toc = "\n".join(f"   {n}" for n in names)
        title = f"``{package}``"
        (dest / f"{package}-index.rst").write_text(
            f"{title}\n{'=' * len(title)}\n\n.. toctree::\n   :maxdepth: 1\n\n{toc}\n",
            encoding="utf-8")
    toc = "\n".join(f"   {p}-index" for p in written)
    (dest / "packages.rst").write_text(
        f"Packages\n========\n\n.. toctree::\n   :maxdepth: 2\n\n{toc}\n", encoding="utf-8")
    return written


write_module_pages(Path(__file__).resolve().parent / "generated")
