"""Python FMU runtimes in one process: pythonfmu (FMI 2.0) and pythonfmu3 (FMI 3.0) do not mix.

FMUs made with pythonfmu or pythonfmu3 run their Python code in the host's
interpreter. An FMI 3.0 pythonfmu3 FMU loaded into a process that runs FMI
2.0 pythonfmu FMUs (or the other way round) fails to import its code and
then crashes the process (SIGSEGV in pythonfmu3 0.3.4), leaving its
extraction folders behind. :func:`check_runtimes` refuses such a system
before any FMU is extracted or loaded, naming the instances of each kind;
:func:`note_loaded` remembers what this process has loaded, so that a later
system of the other kind is refused too. The runtime is read from the model
description's ``generationTool`` (``PythonFMU 0.7.0`` / ``PythonFMU3 0.3.4``).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile
from collections.abc import Mapping
from pathlib import Path

from .errors import Problem, SystemValidationError
from .fmuinfo import FMUInfo

#: runtime -> an FMU of that runtime loaded in this process
_LOADED: dict[str, str] = {}


def python_runtime(path: str | Path) -> str | None:
    """``"pythonfmu"``, ``"pythonfmu3"`` or None (not a Python FMU), from ``generationTool``."""
    try:
        with zipfile.ZipFile(path) as zf, zf.open("modelDescription.xml") as f:
            for _, elem in ET.iterparse(f, events=("start",)):
                tool = (elem.get("generationTool") or "").strip().lower()
                break
            else:
                return None
    except (OSError, KeyError, zipfile.BadZipFile, ET.ParseError):
        return None
    if tool.startswith("pythonfmu3"):
        return "pythonfmu3"
    if tool.startswith("pythonfmu"):
        return "pythonfmu"
    return None


def _label(runtime: str) -> str:
    return f"FMI {'3.0' if runtime == 'pythonfmu3' else '2.0'}, {runtime}"


def check_runtimes(infos: Mapping[str, FMUInfo]) -> None:
    """Raise SystemValidationError (invalid input) if the instances, with what this process
    has loaded, mix the two Python runtimes."""
    kinds: dict[str, list[str]] = {}
    for name, info in infos.items():
        rt = python_runtime(info.path)
        if rt is not None:
            kinds.setdefault(rt, []).append(name)
    for rt, fmu in _LOADED.items():
        if rt not in kinds and len(kinds) == 1:
            other = next(iter(kinds))
            raise SystemValidationError([Problem(
                "python-runtimes", ", ".join(kinds[other]),
                f"instance(s) {', '.join(kinds[other])} ({_label(other)}) cannot be loaded into "
                f"this process: it has loaded {Path(fmu).name} ({_label(rt)}), and the two "
                "Python runtimes crash one interpreter; run them in separate processes")])
    if len(kinds) > 1:
        few, many = sorted(kinds, key=lambda k: (len(kinds[k]), k != "pythonfmu3"))
        raise SystemValidationError([Problem(
            "python-runtimes", ", ".join(kinds[few]),
            f"instances {', '.join(kinds[few])} ({_label(few)}) and {', '.join(kinds[many])} "
            f"({_label(many)}) cannot run in one process: the two Python runtimes crash one "
            f"interpreter; use FMUs of one FMI version (e.g. the FMI "
            f"{'3.0' if many == 'pythonfmu3' else '2.0'} build of {', '.join(kinds[few])})")])


def note_loaded(infos: Mapping[str, FMUInfo]) -> None:
    """Remember the Python runtimes of ``infos`` as loaded into this process."""
    for info in infos.values():
        rt = python_runtime(info.path)
        if rt is not None:
            _LOADED.setdefault(rt, str(info.path))
