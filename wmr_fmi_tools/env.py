"""What a non-Python host (libcosim, Ecos, a C master) needs to run our FMUs.

``python -m wmr_fmi_tools.env`` prints it for the interpreter it runs under
(run it with the Python whose packages the FMUs should use, e.g.
``.venv/bin/python``):

- **libpython to preload**: a pythonfmu FMU's binary calls into the Python C
  API but does not link libpython; a host that is not itself Python must load
  it first (``LD_PRELOAD``), otherwise it dies with SIGSEGV at instantiation
  and prints nothing (PITFALLS, "Measured later").
- **the package path**: the embedded interpreter does not know a virtual
  environment, so its ``site-packages`` must be on ``PYTHONPATH``.
- **what is missing**: each package the FMUs import (:data:`PACKAGES`) is
  imported here; one that fails is named with the error and the FMUs that
  need it, and the command exits with status 1.

``--shell`` prints only the ``export`` lines, for ``eval "$(...)"``.
"""

from __future__ import annotations

import argparse
import importlib
import site
import sys
import sysconfig
from pathlib import Path

#: package -> the FMUs that import it (wmr_models and the wrappers)
PACKAGES = {
    "numpy": "all",
    "scipy": "all (wmr_models)",
    "control": "the controllers (ComputedTorque, PID, LQR, LTI controllers)",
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
    exports = []
    if lib is not None:
        exports.append(f"export LD_PRELOAD={lib}")
    exports.append(f"export PYTHONPATH={':'.join(path)}")
    if args.shell:
        print("\n".join(exports))
        return 1 if gone or lib is None else 0
    print(f"python: {sys.executable} ({sys.version.split()[0]})")
    none = "NOT FOUND (a static Python build: a C host cannot run pythonfmu FMUs with it)"
    print(f"libpython to preload: {lib if lib else none}")
    print(f"package path: {':'.join(path)}")
    for name, why in PACKAGES.items():
        state = f"MISSING ({gone[name]})" if name in gone else "ok"
        print(f"package {name}: {state}; needed by {why}")
    print("for a non-Python host (libcosim's cosim, Ecos' ecos, a C master):")
    print("\n".join("  " + e for e in exports))
    return 1 if gone or lib is None else 0


if __name__ == "__main__":
    sys.exit(main())
