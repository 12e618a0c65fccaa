"""The fresh-process FMU builder (pythonfmu) and the checks every built FMU passes.

Each FMU is built by pythonfmu in a fresh interpreter
(``python -m wmr_fmi_tools.builder SPEC``): a process that has loaded a
pythonfmu FMU builds FMUs without binaries (PITFALL 6). With ``bundle=True``
(the project's FMUs) the package ``wmr_models``, the FMU runtime of this
package (:data:`RUNTIME`: the base class, the model-description patch, the
faces) and the wrapper import ``wmr_fmu_base.py`` go into ``resources/``, so
the FMU needs only numpy, scipy and python-control in the host's Python.
After building, every FMU is checked with ``fmpy.validation.validate_fmu``.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import zipfile
from collections.abc import Callable, Iterable, Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path

#: modules of this package bundled into every FMU (they import no host-side code)
RUNTIME = ("__init__.py", "slave.py", "modeldesc.py", "faces.py", "experiments.py",
           "requirements.py")


class BuildError(RuntimeError):
    """An FMU failed to build or to validate; the message names it."""


@dataclass
class BuildSpec:
    """What one child build needs (JSON-serialised onto its command line)."""

    name: str
    script: str
    dest: str
    readme: str | None = None
    extra: list[str] = field(default_factory=list)
    bundle: bool = True
    serialize: bool = True
    state: bool = True


def discover(fmus_dir: Path) -> dict[str, Path]:
    """FMU name -> wrapper script, for every ``fmus_dir/<Name>/`` with one ``*_fmu.py``."""
    found = {}
    for d in sorted(fmus_dir.iterdir()):
        if not d.is_dir() or d.name.startswith("_") or not d.name[0].isupper():
            continue
        scripts = sorted(d.glob("*_fmu.py"))
        if len(scripts) != 1:
            raise BuildError(f"{d}: expected exactly one *_fmu.py wrapper script, found {scripts}")
        found[d.name] = scripts[0]
    return found


def _stage_runtime(tmp: Path) -> list[Path]:
    """Project files of a bundled FMU, staged in ``tmp``."""
    import wmr_fmu_base

    import wmr_models

    pkg = tmp / "wmr_fmi_tools"
    pkg.mkdir()
    here = Path(__file__).resolve().parent
    for name in RUNTIME:
        shutil.copy2(here / name, pkg / name)
    return [Path(wmr_models.__file__).resolve().parent, pkg,
            Path(wmr_fmu_base.__file__).resolve()]


def _build_here(spec: BuildSpec) -> Path:
    """Run pythonfmu's builder (call only in a fresh process)."""
    from pythonfmu.builder import FmuBuilder

    with tempfile.TemporaryDirectory(prefix=f"wmrfmu_{spec.name}_") as tmp:
        doc = None
        readme = Path(spec.readme) if spec.readme else None
        if readme is not None and readme.exists():
            doc = Path(tmp) / "documentation"
            doc.mkdir()
            shutil.copy2(readme, doc / "README.md")
        files = [Path(e) for e in spec.extra]
        if spec.bundle:
            stage = Path(tmp) / "stage"
            stage.mkdir()
            files = [*_stage_runtime(stage), *files]
        out = FmuBuilder.build_FMU(
            Path(spec.script),
            dest=Path(spec.dest) / f"{spec.name}.fmu",
            project_files=files,
            documentation_folder=doc,
            canGetAndSetFMUstate=spec.state,
            canSerializeFMUstate=spec.serialize,
        )
    return Path(out)


def check_fmu(fmu: Path, name: str, bundled: bool = True) -> None:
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
    if bundled and "resources/wmr_models/__init__.py" not in names:
        raise BuildError(f"{fmu.name}: wmr_models is not bundled under resources/")


def build_fmu(name: str, script: Path, dest: Path, extra: list[Path] | tuple[Path, ...] = (),
              readme: Path | None = None, *, bundle: bool = True,
              serialize: bool = True, state: bool = True, check: bool = True,
              cwd: Path | None = None) -> Path:
    """Build one FMU in a fresh interpreter, validate it (:func:`check_fmu`), return its path.

    ``readme`` defaults to ``README.md`` next to the script (left out when
    absent); ``bundle=False`` builds a plain pythonfmu slave (no project files
    besides ``extra``); ``state``/``serialize``: canGetAndSetFMUstate /
    canSerializeFMUstate; ``check=False`` leaves the check to the caller (an FMU
    whose model description is patched afterwards).
    """
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    readme = readme if readme is not None else Path(script).parent / "README.md"
    spec = BuildSpec(name, str(Path(script).resolve()), str(dest.resolve()), str(readme),
                     [str(e) for e in extra], bundle, serialize, state)
    cmd = [sys.executable, "-m", "wmr_fmi_tools.builder", json.dumps(asdict(spec))]
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd or dest)
    if proc.returncode != 0:
        raise BuildError(f"building {name} from {script} failed:\n{proc.stdout}\n{proc.stderr}")
    fmu = dest / f"{name}.fmu"
    if check:
        check_fmu(fmu, name, bundle)
    return fmu


def build_plain_fmus(scripts: Mapping[str, Path], dest: Path, *, state: bool = True,
                     patch: Callable[[str, Path], None] | None = None,
                     check: bool = True) -> dict[str, Path]:
    """Build plain pythonfmu slaves (test fixtures: nothing bundled) into ``dest``.

    Each script is copied into a fresh folder first (unique module names:
    PITFALL 5); ``patch(name, fmu)`` may rewrite the model description
    (:func:`wmr_fmi_tools.modeldesc.patch_fmu`) before :func:`check_fmu`.
    """
    out = {}
    with tempfile.TemporaryDirectory() as work:
        for name, script in scripts.items():
            src = Path(work) / Path(script).name
            shutil.copy(script, src)
            fmu = build_fmu(name, src, dest, bundle=False, serialize=False, state=state,
                            check=False, cwd=Path(work))
            if patch is not None:
                patch(name, fmu)
            if check:
                check_fmu(fmu, name, bundled=False)
            out[name] = fmu
    return out


def cached(build: Callable[[Path], object], names: Iterable[str], cache_root: Path,
           sources: Iterable[Path]) -> dict[str, Path]:
    """``cache_root/<hash of sources and this toolchain>/<name>.fmu``, built once.

    ``build(folder)`` writes the FMUs into a folder. Safe under pytest-xdist: each
    builder works in its own folder and renames it into place; a loser of the
    race uses the winner's folder.
    """
    names = list(names)
    digest = hashlib.sha256()
    here = Path(__file__).resolve().parent
    for path in [*sources, here / "builder.py", here / "modeldesc.py"]:
        digest.update(Path(path).read_bytes())
    final = Path(cache_root) / digest.hexdigest()[:16]
    if not all((final / f"{n}.fmu").exists() for n in names):
        Path(cache_root).mkdir(parents=True, exist_ok=True)
        work = Path(tempfile.mkdtemp(dir=cache_root, prefix=".tmp-"))
        build(work)
        try:
            os.rename(work, final)
        except OSError:
            shutil.rmtree(work, ignore_errors=True)
    return {n: final / f"{n}.fmu" for n in names}


if __name__ == "__main__":
    _build_here(BuildSpec(**json.loads(sys.argv[1])))
