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
from pathlib import Path

import numpy as np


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
    assert shell == [f"export LD_PRELOAD={lib}", f"export PYTHONPATH={lines['package path']}"]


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
    assert "controllers" in line
    assert "package numpy: ok" in out.stdout
