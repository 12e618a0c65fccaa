"""Build the WMR FMUs (and system descriptions) into ``build/``.

Usage::

    python build_fmus.py                 # every FMU in fmus/<Name>/ -> build/fmus/<Name>.fmu,
                                         # the example LTI controller, build/systems/*.ssp
    python build_fmus.py WheelTraction   # only the named FMU(s)
    python build_fmus.py lti --model my.py:sys --name MyController [--dest build/fmus]

Each FMU is built by pythonfmu in a fresh interpreter (a process that has
loaded a pythonfmu FMU builds FMUs without binaries: PITFALL 6). The package
``wmr_models`` and ``fmus/_common/wmr_fmu_base.py`` are bundled into every FMU
as project files under ``resources/``, so the FMU needs only numpy, scipy and
python-control in the host's Python. After building, every FMU is checked with
``fmpy.validation.validate_fmu``; a problem fails the build.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent
FMUS = ROOT / "fmus"
COMMON = FMUS / "_common"
BASE = COMMON / "wmr_fmu_base.py"
LIBRARY = ROOT / "wmr_models"
BUILD_FMUS = ROOT / "build" / "fmus"
BUILD_SYSTEMS = ROOT / "build" / "systems"
SYSTEMS = {
    "omni3_flat": ROOT / "systems" / "omni3_flat.py",
    "wmr3_noslip": ROOT / "systems" / "wmr3_noslip.py",
}
#: the example controller generated from a python-control model (fmus/lti_controller/)
LTI_EXAMPLE = ("LtiPdController", FMUS / "lti_controller" / "example_pd.py", "sys")


class BuildError(RuntimeError):
    """An FMU failed to build or to validate; the message names it."""


def discover() -> dict[str, Path]:
    """FMU name -> wrapper script, for every ``fmus/<Name>/`` with one ``*_fmu.py``."""
    found = {}
    for d in sorted(FMUS.iterdir()):
        if not d.is_dir() or d.name.startswith("_") or not d.name[0].isupper():
            continue
        scripts = sorted(d.glob("*_fmu.py"))
        if len(scripts) != 1:
            raise BuildError(f"{d}: expected exactly one *_fmu.py wrapper script, found {scripts}")
        found[d.name] = scripts[0]
    return found


def _child_env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(COMMON), str(ROOT), *filter(None, [env.get("PYTHONPATH")])]
    )
    return env


def _build_in_this_process(
    name: str, script: Path, dest: Path, extra: list[Path], readme: Path | None
) -> Path:
    """Run pythonfmu's builder (call only in a fresh process)."""
    from pythonfmu.builder import FmuBuilder

    with tempfile.TemporaryDirectory(prefix=f"wmrfmu_{name}_") as tmp:
        doc = None
        if readme is not None and readme.exists():
            doc = Path(tmp) / "documentation"
            doc.mkdir()
            shutil.copy2(readme, doc / "README.md")
        out = FmuBuilder.build_FMU(
            script,
            dest=dest / f"{name}.fmu",
            project_files=[LIBRARY, BASE, *extra],
            documentation_folder=doc,
            canGetAndSetFMUstate=True,
            canSerializeFMUstate=True,
        )
    return Path(out)


def check_fmu(fmu: Path, name: str) -> None:
    """Raise :class:`BuildError` unless ``fmu`` validates and is called ``name``."""
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    problems = validate_fmu(str(fmu))
    if problems:
        raise BuildError(f"{fmu.name}: fmpy.validation found problems: {problems}")
    md = read_model_description(str(fmu))
    if md.modelName != name or md.coSimulation.modelIdentifier != name:
        raise BuildError(f"{fmu.name}: modelName {md.modelName!r} != {name!r}")
    with zipfile.ZipFile(fmu) as zf:
        names = zf.namelist()
    if not any(n.startswith("binaries/") for n in names):
        raise BuildError(f"{fmu.name}: no binaries/ in the FMU (built in a dirty process?)")
    if "resources/wmr_models/__init__.py" not in names:
        raise BuildError(f"{fmu.name}: wmr_models is not bundled under resources/")


def build_fmu(
    name: str,
    script: Path,
    dest: Path = BUILD_FMUS,
    extra: list[Path] | tuple[Path, ...] = (),
    readme: Path | None = None,
) -> Path:
    """Build one FMU in a fresh interpreter, validate it, return its path."""
    dest.mkdir(parents=True, exist_ok=True)
    readme = readme if readme is not None else script.parent / "README.md"
    cmd = [sys.executable, str(Path(__file__).resolve()), "_child", name, str(script), str(dest),
           str(readme), *map(str, extra)]
    proc = subprocess.run(cmd, env=_child_env(), capture_output=True, text=True, cwd=ROOT)
    if proc.returncode != 0:
        raise BuildError(f"building {name} from {script} failed:\n{proc.stdout}\n{proc.stderr}")
    fmu = dest / f"{name}.fmu"
    check_fmu(fmu, name)
    return fmu


def build_systems(fmu_dir: Path = BUILD_FMUS, out_dir: Path = BUILD_SYSTEMS) -> list[Path]:
    """Call ``systems/<name>.py:build_system(fmu_dir, out_ssp)`` for each system file present."""
    built = []
    for name, path in SYSTEMS.items():
        if not path.exists():
            continue
        out_dir.mkdir(parents=True, exist_ok=True)
        out = out_dir / f"{name}.ssp"
        code = (
            "import importlib.util, sys; from pathlib import Path\n"
            f"spec = importlib.util.spec_from_file_location('_wmr_system_{name}', {str(path)!r})\n"
            "m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m)\n"
            f"m.build_system(Path({str(fmu_dir)!r}), Path({str(out)!r}))\n"
        )
        proc = subprocess.run([sys.executable, "-c", code], env=_child_env(), cwd=ROOT,
                              capture_output=True, text=True)
        if proc.returncode != 0:
            raise BuildError(f"building system {name} from {path} failed:\n{proc.stderr}")
        built.append(out)
    return built


def build_all(names: list[str] | None = None, dest: Path = BUILD_FMUS, jobs: int | None = None,
              with_lti_example: bool = True) -> list[Path]:
    """Build the named FMUs (all by default) in parallel fresh processes."""
    scripts = discover()
    unknown = sorted(set(names or []) - set(scripts) - {LTI_EXAMPLE[0]})
    if unknown:
        raise BuildError(f"unknown FMU name(s) {unknown}; known: {sorted(scripts)}")
    todo = {n: s for n, s in scripts.items() if not names or n in names}
    jobs = jobs or max(1, min(len(todo), os.cpu_count() or 1))
    with ThreadPoolExecutor(jobs) as pool:
        futures = {n: pool.submit(build_fmu, n, s, dest) for n, s in todo.items()}
        lti = None
        if with_lti_example and (not names or LTI_EXAMPLE[0] in names):
            lti = pool.submit(build_lti_from_spec, f"{LTI_EXAMPLE[1]}:{LTI_EXAMPLE[2]}",
                              LTI_EXAMPLE[0], dest)
        out = [f.result() for f in futures.values()]
        if lti is not None:
            out.append(lti.result())
    return out


def build_lti_from_spec(spec: str, name: str, dest: Path = BUILD_FMUS, **kw) -> Path:
    """Build a controller FMU from ``FILE.py:ATTR`` naming a python-control LTI system."""
    sys.path.insert(0, str(FMUS / "lti_controller"))
    try:
        from lti_controller_build import build_lti_controller, load_system
    finally:
        sys.path.pop(0)
    return build_lti_controller(load_system(spec), name, dest, **kw)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "_child":
        name, script, dest, readme, *extra = argv[1:]
        _build_in_this_process(name, Path(script), Path(dest), [Path(e) for e in extra],
                               Path(readme))
        return 0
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
    ap.add_argument("--dest", default=str(BUILD_FMUS))
    ap.add_argument("-j", "--jobs", type=int, default=None)
    ap.add_argument("--no-systems", action="store_true", help="do not build build/systems/*.ssp")
    a = ap.parse_args(argv)
    dest = Path(a.dest)
    for fmu in build_all(a.names or None, dest, a.jobs):
        print(f"built {fmu.relative_to(ROOT) if fmu.is_relative_to(ROOT) else fmu}")
    if not a.no_systems and not a.names:
        for ssp in build_systems(dest):
            print(f"built {ssp.relative_to(ROOT) if ssp.is_relative_to(ROOT) else ssp}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BuildError as e:
        print(f"build_fmus.py: {e}", file=sys.stderr)
        sys.exit(1)
