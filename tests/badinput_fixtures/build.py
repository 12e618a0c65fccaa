"""Build the fault-injection FMU once per source version (like tests/cosim_fixtures).

Built with the project's toolchain (:func:`wmr_fmi_tools.builder.build_plain_fmus`:
pythonfmu in a fresh interpreter, PITFALL 6) into
``build/badinput_fixtures/<hash>/`` (:func:`wmr_fmi_tools.builder.cached`: safe
under pytest-xdist).
"""

from __future__ import annotations

from pathlib import Path

from wmr_fmi_tools.builder import build_plain_fmus, cached

HERE = Path(__file__).resolve().parent
SCRIPT = "bi_fault_fmu.py"
NAME = "BadInputFault"


def build(dest: Path) -> Path:
    """A plain pythonfmu build (no state handling), fresh process (wmr_fmi_tools.builder)."""
    return build_plain_fmus({NAME: HERE / SCRIPT}, dest, state=False, check=False)[NAME]


def fault_fmu(cache_root: Path | None = None) -> Path:
    """Path of the built fault FMU (built on first use)."""
    root = Path(cache_root) if cache_root else HERE.parents[1] / "build" / "badinput_fixtures"
    return cached(build, [NAME], root, [HERE / SCRIPT, HERE / "build.py"])[NAME]
