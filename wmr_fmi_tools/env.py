"""What a non-Python host (libcosim, Ecos, a C master) needs to run our FMUs.

``python -m wmr_fmi_tools.env`` prints it for the interpreter it runs under
(run it with the Python whose packages the FMUs should use, e.g.
``.venv/bin/python``):

- **libpython to preload**: a pythonfmu FMU's binary calls into the Python C
  API but does not link libpython; a host that is not itself Python must load
  it first (``LD_PRELOAD``), otherwise it dies with SIGSEGV at instantiation
  and prints nothing (PITFALLS, "Measured later").
- **the interpreter's home**: the embedded interpreter finds its standard
  library from the program it runs in, not from the venv: in a clean
  environment (``env -i``, a CI runner, a service) it takes the Python found on
  ``PATH`` (e.g. ``/usr/bin/python3``, another version's standard library) and
  numpy fails to import. ``PYTHONHOME`` (the base installation of this
  interpreter, ``sys.base_prefix``) names the right one.
- **the package path**: the embedded interpreter does not know a virtual
  environment, so its ``site-packages`` must be on ``PYTHONPATH``.
- **what is missing**: each package the FMUs import (:data:`PACKAGES`) is
  imported here; one that fails is named with the error and the FMUs that
  need it, and the command exits with status 1.
- **Ecos** (``ecospy``, optional: not needed by the FMUs): its library and CLI
  need ``libtbb.so.12`` (pip ``tbb``; installed into the environment's ``lib/``,
  which is not on the loader's path: ``LD_LIBRARY_PATH``), and ecospy 0.7.2
  installs the ``ecos`` binary without its execute bit. Reported, never an
  error status.

``--shell`` prints only the ``export`` lines, for ``eval "$(...)"``:
``LD_PRELOAD``, ``PYTHONHOME``, ``PYTHONPATH`` and, where ecospy and tbb are
installed, ``LD_LIBRARY_PATH`` (libtbb's folder first) and ``ECOS`` (the CLI's
path): everything a host started from an empty environment (``env -i
HOME=$HOME PATH=/usr/bin:/bin``) needs. They are meant for the host's process:
``PYTHONHOME`` also redirects any other Python started with them.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.metadata
import importlib.util
import os
import shlex
import site
import sys
import sysconfig
from pathlib import Path

#: package -> the FMUs that import it at run time (wmr_models and the wrappers; each FMU
#: checks them when an instance is created: wmr_fmi_tools.requirements, WmrSlave.REQUIRES)
PACKAGES = {
    "numpy": "all",
    "scipy": "all (wmr_models)",
    "control": "LQRController (python-control's lqr; imported when an instance is created)",
    "pythonfmu": "all (the FMU runtime)",
}


def libpython() -> Path | None:
    """The shared libpython of this interpreter, or None (a static build)."""
    libdir = sysconfig.get_config_var("LIBDIR") or ""
    for name in (sysconfig.get_config_var("INSTSONAME"), sysconfig.get_config_var("LDLIBRARY")):
        if name and (name.endswith((".so", ".dylib")) or ".so." in name):
            p = Path(libdir) / name
            if p.exists():
                return p
    return None


def package_path() -> list[str]:
    """The site-packages folders of this interpreter (venv first)."""
    out = [p for p in site.getsitepackages() if Path(p).is_dir()]
    user = site.getusersitepackages()
    if site.ENABLE_USER_SITE and Path(user).is_dir():
        out.append(user)
    return out


def python_home() -> str:
    """``PYTHONHOME`` for this interpreter: its base installation (``sys.base_prefix``,
    the same inside a venv), ``PREFIX:EXEC_PREFIX`` where the two differ."""
    if sys.base_exec_prefix != sys.base_prefix:
        return f"{sys.base_prefix}:{sys.base_exec_prefix}"
    return sys.base_prefix


def exports() -> list[str]:
    """The ``export`` lines a non-Python host needs (module docstring), quoted for sh."""
    lib = libpython()
    out = [] if lib is None else [f"export LD_PRELOAD={shlex.quote(str(lib))}"]
    out.append(f"export PYTHONHOME={shlex.quote(python_home())}")
    out.append(f"export PYTHONPATH={shlex.quote(':'.join(package_path()))}")
    return out + _ecos_exports()


def tbb_library() -> Path | None:
    """``libtbb.so.12`` of the installed pip ``tbb`` (what Ecos links), or None."""
    try:
        files = importlib.metadata.distribution("tbb").files or []
    except importlib.metadata.PackageNotFoundError:
        return None
    for f in files:
        if f.name == "libtbb.so.12":
            p = Path(f.locate()).resolve()
            return p if p.is_file() else None
    return None


def ecos_binary() -> Path | None:
    """The ``ecos`` CLI shipped by ecospy (found without importing ecospy, whose import
    needs libtbb on the loader's path), or None."""
    spec = importlib.util.find_spec("ecospy")
    if spec is None or not spec.submodule_search_locations:
        return None
    p = Path(next(iter(spec.submodule_search_locations))) / "binaries" / "ecos"
    return p if p.is_file() else None


def preload_tbb() -> Path:
    """Load :func:`tbb_library` globally, so that ``import ecospy`` finds libtbb without
    ``LD_LIBRARY_PATH``; raises ImportError naming the fix when tbb is not installed."""
    import ctypes

    lib = tbb_library()
    if lib is None:
        raise ImportError("libtbb.so.12 not found: Ecos (ecospy) needs `pip install tbb`")
    ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)
    return lib


def _ecos_exports() -> list[str]:
    tbb, ecos = tbb_library(), ecos_binary()
    if tbb is None or ecos is None:
        return []
    return [f"export LD_LIBRARY_PATH={shlex.quote(str(tbb.parent))}"
            "${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}",
            f"export ECOS={shlex.quote(str(ecos))}"]


def _ecos_lines() -> list[str]:
    tbb, ecos = tbb_library(), ecos_binary()
    if ecos is None:
        return ["ecos (Ecos CLI, optional): not installed (pip install ecospy tbb)"]
    run = "" if os.access(ecos, os.X_OK) else " (no execute bit: chmod +x it)"
    lib = f"libtbb for Ecos: {tbb}" if tbb else \
        "libtbb for Ecos: MISSING (pip install tbb; ecos and ecospy fail to load without it)"
    return [f"ecos (Ecos CLI, optional): {ecos}{run}", lib]


def missing() -> dict[str, str]:
    """{package: error} for each package of :data:`PACKAGES` that does not import."""
    out = {}
    for name in PACKAGES:
        try:
            importlib.import_module(name)
        except Exception as e:  # noqa: BLE001 - any failure to import is what we report
            out[name] = f"{type(e).__name__}: {e}"
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m wmr_fmi_tools.env", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shell", action="store_true", help="print only the export lines")
    args = ap.parse_args(argv)
    lib, path, gone = libpython(), package_path(), missing()
    lines = exports()
    if args.shell:
        print("\n".join(lines))
        return 1 if gone or lib is None else 0
    print(f"python: {sys.executable} ({sys.version.split()[0]})")
    none = "NOT FOUND (a static Python build: a C host cannot run pythonfmu FMUs with it)"
    print(f"libpython to preload: {lib if lib else none}")
    print(f"interpreter home (PYTHONHOME): {python_home()}")
    print(f"package path: {':'.join(path)}")
    for name, why in PACKAGES.items():
        state = f"MISSING ({gone[name]})" if name in gone else "ok"
        print(f"package {name}: {state}; needed by {why}")
    print("\n".join(_ecos_lines()))
    print("for a non-Python host (libcosim's cosim, Ecos' ecos, a C master):")
    print("\n".join("  " + e for e in lines))
    return 1 if gone or lib is None else 0


if __name__ == "__main__":
    sys.exit(main())
