"""A sandbox for the bad-input tests and the checks every case makes.

Each case runs a CLI (in process: ``cosim.cli.main`` / ``wmr_apps.cases.cli.main``)
in a sandbox ``root/`` with ``in/`` (the inputs), ``out/`` (the output folder),
``tmp/`` (``tempfile``'s folder for the run) and ``cwd/`` (the working folder),
and asserts the contract of issue 12:

- the exit status (2 invalid input before the run, 1 run failed, 130 interrupt);
- exactly one ``error:`` line on stderr, naming every culprit given;
- no Python traceback anywhere in stdout/stderr;
- nothing created, changed or removed under ``root/`` outside ``out/`` and
  ``tmp/`` (inputs untouched, nothing escaped upwards: payloads that try to
  escape are aimed at ``root/`` itself, ``tmp/..`` or ``out/..``);
- ``tmp/`` empty afterwards (no extraction folder left behind).
"""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import zipfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from cosim import System
from cosim.ssp import write_ssp

from .build import fault_fmu


@dataclass
class Box:
    root: Path
    inp: Path
    out: Path
    tmp: Path
    cwd: Path


ROOT = Path(__file__).resolve().parents[2]


def box_env(box: Box) -> dict[str, str]:
    """The environment of a CLI subprocess: temp files in the box, the checkout importable."""
    return {**os.environ, "TMPDIR": str(box.tmp),
            "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}


def interrupt_once_started(box: Box, argv: Sequence[str], started: Path,
                           settle: float) -> tuple[int, str, str]:
    """Run ``python -m *argv`` in the box; once ``started`` exists (within 60 s) wait
    ``settle`` s and send SIGINT: (exit status, stdout, stderr)."""
    proc = subprocess.Popen([sys.executable, "-m", *map(str, argv)], cwd=box.cwd,
                            env=box_env(box), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while not started.exists():
            assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
            time.sleep(0.05)
        time.sleep(settle)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    return proc.returncode, out, err


def make_box(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Box:
    root = tmp_path / "root"
    box = Box(root, root / "in", root / "out", root / "tmp", root / "cwd")
    for d in (box.inp, box.tmp, box.cwd):
        d.mkdir(parents=True)
    monkeypatch.setattr(tempfile, "tempdir", str(box.tmp))
    monkeypatch.setenv("TMPDIR", str(box.tmp))
    monkeypatch.chdir(box.cwd)
    return box


def snapshot(root: Path, exclude: Sequence[Path]) -> dict[str, tuple[int, int]]:
    """Every file and folder under ``root`` but ``exclude``: {path: (size, mtime_ns)}."""
    out: dict[str, tuple[int, int]] = {}
    skip = {p.resolve() for p in exclude}
    stack = [root]
    while stack:
        d = stack.pop()
        for p in d.iterdir():
            if p.resolve() in skip:
                continue
            st = p.lstat()
            out[str(p.relative_to(root))] = (st.st_size if p.is_file() else 0, st.st_mtime_ns)
            if p.is_dir() and not p.is_symlink():
                stack.append(p)
    return out


@dataclass
class Outcome:
    rc: int
    out: str
    err: str
    summary: dict[str, Any] | None


def _call(main: Callable[[list[str]], int], argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as e:  # argparse
        return e.code if isinstance(e.code, int) else 2


def check_cli(box: Box, capsys: pytest.CaptureFixture, main: Callable[[list[str]], int],
              argv: list[str], rc: int, *culprits: str) -> Outcome:
    """Run ``main(argv)`` and assert the contract of the module docstring."""
    before = snapshot(box.root, (box.out, box.tmp))
    code = _call(main, [str(a) for a in argv])
    cap = capsys.readouterr()
    text = cap.out + cap.err
    assert code == rc, f"exit status {code}, expected {rc}:\n{text}"
    assert "Traceback" not in text, text
    if rc != 0:
        errors = [line for line in cap.err.splitlines() if "error:" in line]
        assert len(errors) == 1, f"expected one error line:\n{cap.err}"
        for c in culprits:
            assert c in errors[0], f"{c!r} not named in: {errors[0]}"
    after = snapshot(box.root, (box.out, box.tmp))
    changed = sorted(set(before.items()) ^ set(after.items()))
    assert not changed, f"written outside out/ and tmp/: {changed}"
    left = sorted(p.name for p in box.tmp.iterdir())
    assert not left, f"temporary files left behind: {left}"
    sj = box.out / "summary.json"
    summary = json.loads(sj.read_text()) if sj.is_file() else None
    return Outcome(code, cap.out, cap.err, summary)


# ------------------------------------------------------------------ inputs
def fault_system(a: dict[str, Any] | None = None, b: dict[str, Any] | None = None,
                 loop: bool = False) -> System:
    """``A.y -> B.u`` (and ``B.y -> A.u`` when ``loop``) of two BadInputFault instances;
    1 s in steps of 0.1 s. Defaults: A.y = 1 (b = 1), B.y = 2 A.y."""
    f = fault_fmu()
    s = System("faulty")
    s.add_instance("A", f, {"b": 1.0, **(a or {})})
    s.add_instance("B", f, {"k": 2.0, **(b or {})})
    s.connect("A.y", "B.u")
    if loop:
        s.connect("B.y", "A.u")
    s.experiment.stop_time = 1.0
    s.experiment.step_size = 0.1
    return s


def write_fault_ssp(path: Path, **kw: Any) -> Path:
    return write_ssp(fault_system(**kw), path)


def rezip(src: Path, dest: Path, *, ssd: Callable[[str], str] | None = None,
          add: Sequence[tuple[zipfile.ZipInfo | str, bytes]] = (),
          drop: Sequence[str] = ()) -> Path:
    """Copy the archive ``src`` to ``dest``, editing the SSD text, adding or dropping entries."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dest, "w", zipfile.ZIP_DEFLATED) as zout:
        for name in zin.namelist():
            if name in drop:
                continue
            data = zin.read(name)
            if name == "SystemStructure.ssd" and ssd is not None:
                data = ssd(data.decode()).encode()
            zout.writestr(name, data)
        for info, data in add:
            zout.writestr(info, data)
    return dest


def zip_bytes(entries: dict[str, bytes]) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, data in entries.items():
            zf.writestr(name, data)
    return buf.getvalue()


def scenario_text(ssp: Path, scenario: str = "", tables: str = "", name: str = "faulty") -> str:
    """A scenario TOML naming ``ssp``, with extra ``[scenario]`` lines and tables."""
    return f'[scenario]\nname = "{name}"\nssp = "{ssp.as_posix()}"\n{scenario}\n{tables}\n'
