"""FMI 2.0 value conversion, in one place: types, C types, start values, parameter text.

Used by the model-description reader (:mod:`cosim.system`), the FMU host
(:mod:`cosim.host`) and the SSP/scenario readers through them.
"""

from __future__ import annotations

import ctypes
from typing import Any

Value = float | int | bool | str

#: FMI types stored as C ``int`` and read with ``fmi2GetInteger``
INT_TYPES = ("Integer", "Enumeration")
#: FMI type -> ctypes type of its buffer (Boolean is ``fmi2Boolean`` = int)
CTYPES = {"Real": ctypes.c_double, "Integer": ctypes.c_int, "Enumeration": ctypes.c_int,
          "Boolean": ctypes.c_int}
#: FMI type -> suffix of its get/set functions (``fmi2GetReal`` ...)
CALL_SUFFIX = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer",
               "Boolean": "Boolean", "String": "String"}
#: fmi2Status values by number
STATUS = ("ok", "warning", "discard", "error", "fatal", "pending")


def status_label(status: int) -> str:
    """``"ok"`` ... ``"pending"`` for an fmi2Status, ``"illegal"`` otherwise."""
    return STATUS[status] if 0 <= status < len(STATUS) else "illegal"


def call_name(kind: str, type_: str) -> str:
    """``call_name("get", "Real") == "fmi2GetReal"``."""
    return f"fmi2{kind.capitalize()}{CALL_SUFFIX[type_]}"


def parse_start(type_: str, start: Any) -> Value | None:
    """A ``start`` attribute as read by fmpy (text or number) as a Python value."""
    if start is None:
        return None
    try:
        if type_ == "Real":
            return float(start)
        if type_ in INT_TYPES:
            return int(start)
        if type_ == "Boolean":
            return start in (True, "true", "1", 1)
    except (TypeError, ValueError):
        return None
    return start


def is_number_text(value: object) -> bool:
    """Whether ``value`` is a string that ``float`` accepts."""
    if not isinstance(value, str):
        return False
    try:
        float(value)
    except ValueError:
        return False
    return True


def value_fits(type_: str, value: Value) -> bool:
    """Whether a parameter value (possibly text from a file or CLI) can be a ``type_``."""
    if type_ == "Real":
        return isinstance(value, int | float) and not isinstance(value, bool) or \
            is_number_text(value)
    if type_ in INT_TYPES:
        return (isinstance(value, int) and not isinstance(value, bool)) or \
            (isinstance(value, float) and value.is_integer()) or \
            (isinstance(value, str) and value.strip().lstrip("+-").isdigit())
    if type_ == "Boolean":
        return isinstance(value, bool) or value in (0, 1, "true", "false", "0", "1")
    return isinstance(value, str)


def coerce_value(type_: str, value: Value) -> Value:
    """Convert a parameter value (possibly text from a file or CLI) to ``type_``."""
    if type_ == "Real":
        return float(value)
    if type_ in INT_TYPES:
        return int(float(value))
    if type_ == "Boolean":
        if isinstance(value, str):
            return value.strip().lower() in ("true", "1")
        return bool(value)
    return str(value)
