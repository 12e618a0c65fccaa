"""Build the WMR FMUs (and system descriptions) into ``build/``.

Usage::

    python build_fmus.py                 # every FMU in fmus/<Name>/ -> build/fmus/<Name>.fmu,
                                         # the example LTI controller, build/systems/*.ssp
    python build_fmus.py WheelTraction   # only the named FMU(s)
    python build_fmus.py --fmi 3         # FMI 3.0 builds (pythonfmu3) -> build/fmus3/<Name>.fmu
    python build_fmus.py lti --model my.py:sys --name MyController [--dest build/fmus]
    python build_fmus.py container [--controller PIDController] [--out build/fmus/Omni3Flat.fmu]

The work is done by the toolchain package :mod:`wmr_fmi_tools`: each FMU is
built by pythonfmu in a fresh interpreter (:mod:`wmr_fmi_tools.builder`,
PITFALL 6) with ``wmr_models`` and the FMU runtime bundled under
``resources/``, then checked with ``fmpy.validation.validate_fmu``; a problem
fails the build. The full build ends with the systems (``build/systems/*.ssp``)
and the whole robots as one FMU each, ``build/fmus/Omni3Flat.fmu`` and
``build/fmus/WMR3NoSlipRobot.fmu``
(fmu-manipulation-toolbox's container of the FMUs with the system's
connections and parameters; ``container`` builds it alone, with another
controller: :func:`wmr_apps.systems.omni3_flat.build_container`).
"""

from __future__ import annotations

import argparse
import os
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from cosim import CosimError
from wmr_apps.systems import build_systems, omni3_flat, wmr3_noslip
from wmr_apps.systems.omni3_flat import CONTAINER_NAME, build_container
from wmr_fmi_tools.builder import BuildError, build_fmu, discover
from wmr_fmi_tools.host import LTI_EXAMPLE_NAME
from wmr_fmi_tools.lti import build_lti_controller, load_system

ROOT = Path(__file__).resolve().parent
FMUS = ROOT / "fmus"
BUILD_FMUS = ROOT / "build" / "fmus"
BUILD_SYSTEMS = ROOT / "build" / "systems"
#: FMI 3.0 builds of the same wrappers (``--fmi 3``)
BUILD_FMUS3 = ROOT / "build" / "fmus3"
#: the example controller generated from a python-control model (fmus/lti_controller/)
LTI_EXAMPLE = (LTI_EXAMPLE_NAME, FMUS / "lti_controller" / "example_pd.py", "sys")

__all__ = ["BuildError", "build_all", "build_fmu", "build_lti_from_spec", "discover_fmus"]


def discover_fmus() -> dict[str, Path]:
    """FMU name -> wrapper script, for every ``fmus/<Name>/`` with one ``*_fmu.py``."""
    return discover(FMUS)


def build_all(names: list[str] | None = None, dest: Path = BUILD_FMUS, jobs: int | None = None,
              with_lti_example: bool = True, fmi: int = 2) -> list[Path]:
    """Build the named FMUs (all by default) in parallel fresh processes.

    ``fmi=3``: FMI 3.0 builds (pythonfmu3) of the same wrappers, without the LTI example.
    """
    scripts = discover_fmus()
    unknown = sorted(set(names or []) - set(scripts) - {LTI_EXAMPLE[0]})
    if unknown:
        raise BuildError(f"unknown FMU name(s) {unknown}; known: {sorted(scripts)}")
    todo = {n: s for n, s in scripts.items() if not names or n in names}
    jobs = jobs or max(1, min(len(todo), os.cpu_count() or 1))
    with ThreadPoolExecutor(jobs) as pool:
        futures = {n: pool.submit(build_fmu, n, s, dest, fmi=fmi) for n, s in todo.items()}
        lti = None
        if with_lti_example and fmi == 2 and (not names or LTI_EXAMPLE[0] in names):
            lti = pool.submit(build_lti_from_spec, f"{LTI_EXAMPLE[1]}:{LTI_EXAMPLE[2]}",
                              LTI_EXAMPLE[0], dest)
        out = [f.result() for f in futures.values()]
        if lti is not None:
            out.append(lti.result())
    return out


def build_lti_from_spec(spec: str, name: str, dest: Path = BUILD_FMUS, **kw) -> Path:
    """Build a controller FMU from ``FILE.py:ATTR`` naming a python-control LTI system."""
    return build_lti_controller(load_system(spec), name, dest, **kw)


def _container_main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="build_fmus.py container",
                                 description="the omni robot (omni3_flat) as one FMU")
    ap.add_argument("--controller", default="ComputedTorqueController",
                    help="controller FMU: a name in --fmu-dir or the path of any FMU with the "
                         "controller face (default: %(default)s)")
    ap.add_argument("--fmu-dir", default=str(BUILD_FMUS), help="the component FMUs")
    ap.add_argument("--out", default=None,
                    help=f"output FMU (default: FMU_DIR/{CONTAINER_NAME}.fmu)")
    a = ap.parse_args(argv)

    try:
        print(build_container(Path(a.fmu_dir), Path(a.out) if a.out else None, a.controller))
    except CosimError as e:  # e.g. no such controller FMU: the system does not validate
        print(f"build_fmus.py container: {e}", file=sys.stderr)
        return 2
    return 0


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "container":
        return _container_main(argv[1:])
    if argv and argv[0] == "lti":
        ap = argparse.ArgumentParser(prog="build_fmus.py lti",
                                     description="controller FMU from a python-control model")
        ap.add_argument("--model", required=True,
                        help="FILE.py:ATTR, ATTR a StateSpace/TransferFunction (or a function "
                             "returning one)")
        ap.add_argument("--name", required=True, help="FMU / model name (a Python identifier)")
        ap.add_argument("--dest", default=str(BUILD_FMUS), help="output folder")
        ap.add_argument("--tau-max", type=float, default=1.0e6,
                        help="default of the tau_max saturation parameter [N.m]")
        a = ap.parse_args(argv[1:])
        fmu = build_lti_from_spec(a.model, a.name, Path(a.dest), tau_max=a.tau_max)
        print(fmu)
        return 0
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("names", nargs="*", help="FMU names (default: all)")
    ap.add_argument("--dest", default=None, help=f"output folder (default: {BUILD_FMUS.name}/)")
    ap.add_argument("-j", "--jobs", type=int, default=None)
    ap.add_argument("--no-systems", action="store_true", help="do not build build/systems/*.ssp")
    ap.add_argument("--fmi", type=int, choices=(2, 3), default=2,
                    help="FMI version: 3 builds the same wrappers with pythonfmu3 into "
                         f"{BUILD_FMUS3.relative_to(ROOT)}/ (no systems, no LTI example)")
    a = ap.parse_args(argv)
    dest = Path(a.dest) if a.dest else BUILD_FMUS3 if a.fmi == 3 else BUILD_FMUS
    for fmu in build_all(a.names or None, dest, a.jobs, fmi=a.fmi):
        print(f"built {fmu.relative_to(ROOT) if fmu.is_relative_to(ROOT) else fmu}")
    if not a.no_systems and not a.names and a.fmi == 2:
        for ssp in build_systems(dest, BUILD_SYSTEMS):
            print(f"built {ssp.relative_to(ROOT) if ssp.is_relative_to(ROOT) else ssp}")

        for fmu in (omni3_flat.build_container(dest), wmr3_noslip.build_container(dest)):
            print(f"built {fmu.relative_to(ROOT) if fmu.is_relative_to(ROOT) else fmu}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BuildError as e:
        print(f"build_fmus.py: {e}", file=sys.stderr)
        sys.exit(1)
