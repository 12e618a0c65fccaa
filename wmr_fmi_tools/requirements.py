"""Fail early and loudly: the host's Python packages an FMU imports, checked at instantiation.

A pythonfmu FMU runs in the host's Python and takes numpy, scipy,
python-control and pythonfmu from its environment (only ``wmr_models`` and
this runtime are bundled). A package that is missing must show when the
instance is created, naming the package and the fix, not later as a bare
``fmi2Fatal`` at initialization.

What a host sees (pythonfmu 0.7.0, ``PySlaveInstance.cpp`` / ``fmi2.cpp``): an
exception raised while the instance is created (importing the wrapper module,
or in ``Fmi2Slave.__init__``) makes ``fmi2Instantiate`` return NULL (FMI's
only failure for it: there is no instance to return ``fmi2Error`` from) and
log exactly one message through the host's logger callback, with status
``fmi2Fatal`` (pythonfmu's C++ layer gives every Python exception that status)
and the text "Fatal py exception encountered: ..." followed by the exception,
i.e. :class:`MissingPackageError`'s message. Messages queued by the Python
side before the exception are not delivered (pythonfmu flushes its log queue
only after a call that succeeded), so the exception carries the whole message.
And pythonfmu forwards *no* message, not even a fatal one, unless the host
instantiated with ``loggingOn = fmi2True`` (its ``PyLogger::log``). So the
message also goes to the process's stderr, as one line starting with
``wmr-fmi FMU error:``: the only thing a host that did not switch logging on
will show (FMPy: "Failed to instantiate model"; libcosim: a null slave).

Standard library only: it must import when numpy does not.
"""

from __future__ import annotations

import importlib
import sys

from .fmi_version import FMI_VERSION

#: the pythonfmu of this runtime's FMI version (pythonfmu3 for an FMI 3.0 build)
_PYTHONFMU = "pythonfmu3" if FMI_VERSION == 3 else "pythonfmu"
#: what every FMU imports from the host: import name -> pip name
BASE = {"numpy": "numpy", "scipy": "scipy", _PYTHONFMU: _PYTHONFMU}
#: pip names of the other packages an FMU may require (``WmrSlave.REQUIRES``)
PIP_NAMES = {"control": "control"}


class MissingPackageError(ImportError):
    """A Python package an FMU needs does not import in the host's Python."""


def require(packages, who: str) -> None:
    """Import each of ``packages`` (import names); the first that fails raises
    :class:`MissingPackageError` naming it, ``who`` (the FMU) and the fix."""
    for name in packages:
        try:
            importlib.import_module(name)
        except Exception as e:  # noqa: BLE001 - any failure to import is what we report
            pip = {**BASE, **PIP_NAMES}.get(name, name)
            msg = (f"{who}: the Python package '{name}' does not import in the host's Python "
                   f"(Python {sys.version.split()[0]} in {sys.prefix}; {type(e).__name__}: {e}). "
                   f"Install it there (pip install {pip}) or put the site-packages that has "
                   "it on PYTHONPATH (`python -m wmr_fmi_tools.env` prints the path).")
            if sys.stderr is not None:
                print(f"wmr-fmi FMU error: {msg}", file=sys.stderr, flush=True)
            raise MissingPackageError(msg, name=name) from e
