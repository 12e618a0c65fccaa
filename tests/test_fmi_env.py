"""``python -m wmr_fmi_tools.env``: what a non-Python host needs (libpython, path, packages).

Checked against the interpreter itself, not the command's own code: the printed
libpython exists and is this Python's version, the package path holds the
numpy this interpreter imports, and a ``control`` shadowed by a package that
fails to import (put first on PYTHONPATH) is reported missing, naming the FMUs
that need it, with exit status 1.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest


def _run(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "wmr_fmi_tools.env", *args],
                          capture_output=True, text=True, timeout=120,
                          env=env if env is not None else os.environ.copy())


def test_env_names_libpython_and_the_package_path():
    out = _run()
    assert out.returncode == 0, out.stdout + out.stderr
    lines = dict(line.split(": ", 1) for line in out.stdout.splitlines() if ": " in line)
    lib = Path(lines["libpython to preload"])
    assert lib.is_file() and lib.name.startswith(f"libpython{sys.version_info[0]}."
                                                 f"{sys.version_info[1]}")
    numpy_home = str(Path(np.__file__).resolve().parents[1])
    assert numpy_home in [str(Path(p).resolve()) for p in lines["package path"].split(":")]
    shell = _run("--shell").stdout.splitlines()
    assert shell[:3] == [f"export LD_PRELOAD={lib}", f"export PYTHONHOME={sys.base_prefix}",
                         f"export PYTHONPATH={lines['package path']}"]
    assert lines["interpreter home (PYTHONHOME)"] == sys.base_prefix
    # the home holds this interpreter's standard library (what the embedded one must load)
    assert (Path(sys.base_prefix) / "lib" / f"python{sys.version_info[0]}."
            f"{sys.version_info[1]}" / "os.py").is_file()


def test_env_reports_what_ecos_needs():
    """With ecospy and tbb installed (the dev extra): libtbb.so.12 is a file of the tbb
    distribution, the ecos CLI is ecospy's binary, and --shell exports both; sourcing the
    exports lets the CLI load (``ecos --version``; checked on a copy with the execute bit)."""
    import importlib.util

    from wmr_fmi_tools.env import tbb_library

    if importlib.util.find_spec("ecospy") is None or tbb_library() is None:
        pytest.skip("ecospy/tbb not installed (pip install -e .[dev])")
    out = _run()
    lines = dict(line.split(": ", 1) for line in out.stdout.splitlines() if ": " in line)
    tbb = Path(lines["libtbb for Ecos"])
    assert tbb.name == "libtbb.so.12" and tbb.is_file()
    ecos = Path(lines["ecos (Ecos CLI, optional)"].split(" (")[0])
    assert ecos.is_file() and ecos.parent.parent.name == "ecospy"
    shell = _run("--shell").stdout
    assert f"export ECOS={ecos}" in shell.splitlines()
    assert f"export LD_LIBRARY_PATH={tbb.parent}" in shell
    script = shell + '\ncp "$ECOS" ./ecos && chmod +x ./ecos && ./ecos --version\n'
    p = subprocess.run(["bash", "-c", script], capture_output=True, text=True, timeout=120,
                       cwd=tempfile.mkdtemp())
    assert p.returncode == 0 and p.stdout.strip().startswith("v"), p.stdout + p.stderr


def test_env_reports_a_missing_package(tmp_path):
    shadow = tmp_path / "control"
    shadow.mkdir()
    (shadow / "__init__.py").write_text("raise ImportError('no control here (test shadow)')\n")
    env = os.environ.copy()
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), env.get("PYTHONPATH", "")])
    out = _run(env=env)
    assert out.returncode == 1
    line = next(ln for ln in out.stdout.splitlines() if ln.startswith("package control:"))
    assert "MISSING (ImportError: no control here (test shadow))" in line
    assert "LQRController" in line
    assert "package numpy: ok" in out.stdout


def test_env_packages_are_what_the_fmus_require():
    """PACKAGES lists exactly the host packages the FMUs check at instantiation: the base
    set of wmr_fmi_tools.requirements plus every wrapper's REQUIRES."""
    import re

    from wmr_fmi_tools.env import PACKAGES
    from wmr_fmi_tools.requirements import BASE

    root = Path(__file__).resolve().parents[1]
    required = set(BASE)
    for src in (root / "fmus").glob("*/*.py"):
        for group in re.findall(r"^\s+REQUIRES = \(([^)]*)\)", src.read_text(), re.M):
            required |= set(re.findall(r"\"([^\"]+)\"", group))
    assert "control" in required
    assert set(PACKAGES) == required
