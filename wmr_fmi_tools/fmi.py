"""The FMI binding of the FMU runtime: FMI 2.0 (pythonfmu) or FMI 3.0 (pythonfmu3).

:class:`wmr_fmi_tools.slave.WmrSlave` and the face tables are written once;
this module gives them the pythonfmu classes of one FMI version:
``SlaveBase``, ``TYPES`` (our kinds Real/Integer/Boolean/String -> variable
classes: FMI 3.0 Float64/Int32/Boolean/String), ``CAUSALITY``,
``VARIABILITY``, ``Status`` and ``DefaultExperiment``.

:data:`FMI_VERSION` (:mod:`wmr_fmi_tools.fmi_version`) is 2 in the source
tree; the builder writes 3 into the copy that it bundles into an FMI 3.0 FMU
(``wmr_fmi_tools.builder``, ``fmi=3``). Each FMU carries its copy under a
package name of its build's own (``_wmr_<tag>``, :mod:`wmr_fmi_tools.bundle`;
the FMI version is part of the tag), so FMI 2.0 and FMI 3.0 builds run side by
side in one process; :func:`require` guards a copy imported under another
version's name (a wrapper run from the source tree by an FMI 3.0 entry).
The packages themselves coexist (``pythonfmu`` and ``pythonfmu3`` are
separate top-level packages).

Bundled into every FMU.
"""

from __future__ import annotations

from .fmi_version import FMI_VERSION

if FMI_VERSION == 3:
    from pythonfmu3 import Boolean, DefaultExperiment, Float64, Int32, String
    from pythonfmu3 import Fmi3Causality as Causality
    from pythonfmu3 import Fmi3Slave as SlaveBase
    from pythonfmu3 import Fmi3Status as Status
    from pythonfmu3 import Fmi3Variability as Variability

    TYPES = {"Real": Float64, "Integer": Int32, "Boolean": Boolean, "String": String}
else:
    from pythonfmu import Boolean, DefaultExperiment, Integer, Real, String
    from pythonfmu import Fmi2Causality as Causality
    from pythonfmu import Fmi2Slave as SlaveBase
    from pythonfmu import Fmi2Variability as Variability
    from pythonfmu.enums import Fmi2Status as Status

    TYPES = {"Real": Real, "Integer": Integer, "Boolean": Boolean, "String": String}

CAUSALITY = {name: getattr(Causality, name) for name in ("parameter", "input", "output")}
VARIABILITY = {name: getattr(Variability, name)
               for name in ("fixed", "tunable", "continuous", "discrete")}

__all__ = ["CAUSALITY", "FMI_VERSION", "TYPES", "VARIABILITY", "Causality", "DefaultExperiment",
           "SlaveBase", "Status", "require"]


def require(version: int, fmu: str) -> None:
    """Raise ImportError unless this process runs the FMI ``version`` runtime (module doc)."""
    if FMI_VERSION != version:
        raise ImportError(
            f"{fmu}: this is an FMI {version}.0 build, but this Python process already runs "
            f"the FMI {FMI_VERSION}.0 runtime of wmr_fmi_tools ({__file__}); FMI 2.0 and "
            "FMI 3.0 builds of the WMR FMUs cannot be loaded into one process (one "
            "interpreter, one copy of the runtime): run them in separate processes")
