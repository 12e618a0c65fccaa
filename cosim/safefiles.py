"""Paths and archives from files the user did not write: one rule, limits, cleanup.

**The path rule.** Every path that comes from a scenario or an archive and
names something *written* or *unpacked* (a plot ``file``, a sweep run's folder,
an archive entry, an SSD component ``source`` or ``.ssv`` ``source``) is
resolved inside its base folder (the output folder, the archive root) by
:func:`inside`, or refused: absolute paths, ``..`` that climbs out, and links
that point out are errors naming the file that asked for it. Paths a scenario
*reads* (its ``ssp`` and ``[swap]`` FMUs) are the user's own choice and may
point anywhere (they are resolved against the scenario's folder).

**Archives** (``.ssp``, ``.fmu``) are read with :class:`ArchiveLimits`:
at most ``max_entries`` entries, ``max_total_bytes`` uncompressed, no entry
expanding more than ``max_ratio`` times (entries above ``ratio_floor_bytes``),
no links, devices or absolute / climbing names. The limits are checked on the
central directory before anything is written; Python's :mod:`zipfile` never
produces more than an entry's declared size (and checks its CRC), so the
declared sizes bound the work. A corrupt entry (bad CRC, truncated data)
raises the caller's error type naming the archive and the entry.

**Temporary folders** come from :func:`make_temp_dir` and are removed by
:func:`cleanup_temp` (from a :func:`temp_scope` on every exit path of the CLIs,
and by an ``atexit`` hook at the normal interpreter exit).
"""

from __future__ import annotations

import atexit
import shutil
import stat
import tempfile
import zipfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from .errors import CosimError, ScenarioError


@dataclass(frozen=True)
class ArchiveLimits:
    """Limits on an archive read from disk (defaults fit the project's SSPs by 100x)."""

    max_entries: int = 10_000
    max_total_bytes: int = 2 * 1024**3
    max_ratio: float = 200.0
    #: entries smaller than this may compress better than ``max_ratio`` (tiny XML files)
    ratio_floor_bytes: int = 1024**2


DEFAULT_LIMITS = ArchiveLimits()


def inside(base: str | Path, rel: str | Path, what: str,
           error: type[CosimError] = ScenarioError) -> Path:
    """``base / rel`` resolved, if it stays inside ``base``; else ``error`` naming ``what``.

    ``what`` says who asked (e.g. ``"scenario x.toml: plot file"``)."""
    text = check_relative(str(rel), what, error)
    root = Path(base).resolve()
    target = (root / text).resolve()
    if target != root and root not in target.parents:
        raise error(f"{what}: {text!r} leads outside {root} (no '..' out of it, no links "
                    "pointing out)")
    return target


def check_relative(text: str, what: str, error: type[CosimError] = ScenarioError) -> str:
    """``text`` if it is a relative path that does not climb out with ``..``."""
    if not text.strip():
        raise error(f"{what}: empty path")
    if "\x00" in text:
        raise error(f"{what}: path {text!r} contains a NUL character")
    norm = text.replace("\\", "/")
    if Path(text).is_absolute() or norm.startswith("/") or (len(text) > 1 and text[1] == ":"):
        raise error(f"{what}: {text!r} is an absolute path; give a relative one")
    if ".." in PurePosixPath(norm).parts:
        raise error(f"{what}: {text!r} climbs out with '..'")
    return text


def safe_name(name: str, what: str, error: type[CosimError] = ScenarioError) -> str:
    """A single path component for a file or folder name (no separators, not '.'/'..')."""
    if not name or name in (".", "..") or any(c in name for c in "/\\\x00") or \
            (len(name) > 1 and name[1] == ":"):
        raise error(f"{what}: {name!r} is not a plain file name (no '/', '\\', '..')")
    return name


def _is_link(info: zipfile.ZipInfo) -> bool:
    fmt = stat.S_IFMT(info.external_attr >> 16)
    return info.create_system == 3 and fmt not in (0, stat.S_IFREG, stat.S_IFDIR)


def _check_entry_name(name: str, label: str, error: type[CosimError]) -> None:
    norm = name.replace("\\", "/")
    parts = PurePosixPath(norm).parts
    if norm.startswith("/") or (len(norm) > 1 and norm[1] == ":") or ".." in parts or \
            "\x00" in name:
        raise error(f"{label}: entry {name!r} is an absolute path or climbs out with '..'")


def check_archive(zf: zipfile.ZipFile, label: str, error: type[CosimError],
                  limits: ArchiveLimits = DEFAULT_LIMITS) -> list[zipfile.ZipInfo]:
    """The entries of ``zf`` after checking names, links and ``limits``."""
    infos = zf.infolist()
    if len(infos) > limits.max_entries:
        raise error(f"{label}: {len(infos)} entries, more than the limit {limits.max_entries}")
    total = 0
    for info in infos:
        name = info.filename
        if _is_link(info):
            raise error(f"{label}: entry {name!r} is a link or special file; archives may "
                        "hold only plain files and folders")
        _check_entry_name(name, label, error)
        total += info.file_size
        if total > limits.max_total_bytes:
            raise error(f"{label}: expands to more than {limits.max_total_bytes} bytes "
                        "(archive limit)")
        if info.file_size > limits.ratio_floor_bytes and \
                info.file_size > limits.max_ratio * max(info.compress_size, 1):
            ratio = info.file_size / max(1, info.compress_size)
            raise error(f"{label}: entry {name!r} expands {ratio:.0f}x ({info.file_size} "
                        f"bytes), more than the limit {limits.max_ratio:g}x")
    return infos


def open_archive(path: str | Path, label: str, error: type[CosimError]) -> zipfile.ZipFile:
    """Open a zip archive, with ``error`` (not a traceback) when it is not one."""
    try:
        return zipfile.ZipFile(path)
    except zipfile.BadZipFile as e:
        raise error(f"{label}: not a zip archive ({e})") from e
    except OSError as e:
        raise error(f"{label}: cannot be read ({e.strerror or e})") from e


def safe_extract(path: str | Path, dest: str | Path, label: str | None = None,
                 error: type[CosimError] = CosimError,
                 limits: ArchiveLimits = DEFAULT_LIMITS) -> Path:
    """Extract the zip ``path`` into ``dest`` under the rules of the module docstring."""
    label = label or str(path)
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    with open_archive(path, label, error) as zf:
        infos = check_archive(zf, label, error, limits)
        for info in infos:
            target = inside(dest, info.filename, f"{label}: entry", error) \
                if info.filename.strip("/") else dest
            if info.is_dir():
                target.mkdir(parents=True, exist_ok=True)
                continue
            target.parent.mkdir(parents=True, exist_ok=True)
            try:
                with zf.open(info) as src, open(target, "wb") as out:
                    shutil.copyfileobj(src, out, 1024 * 1024)
            except Exception as e:  # noqa: BLE001 - BadZipFile (CRC), EOFError, zlib.error
                raise error(f"{label}: entry {info.filename!r} is corrupt "
                            f"({type(e).__name__}: {e})") from e
    return dest


# ------------------------------------------------------------------ temp folders
_TEMP_DIRS: list[str] = []


def make_temp_dir(prefix: str) -> str:
    """A new temporary folder, removed by :func:`cleanup_temp` (or the enclosing scope)."""
    d = tempfile.mkdtemp(prefix=prefix)
    _TEMP_DIRS.append(d)
    return d


def cleanup_temp(keep: int = 0) -> None:
    """Remove every temporary folder made since there were ``keep`` of them."""
    while len(_TEMP_DIRS) > keep:
        shutil.rmtree(_TEMP_DIRS.pop(), ignore_errors=True)


@contextmanager
def temp_scope() -> Iterator[None]:
    """Temporary folders made inside the ``with`` block are removed when it exits,
    whatever the exit (return, error, KeyboardInterrupt)."""
    mark = len(_TEMP_DIRS)
    try:
        yield
    finally:
        cleanup_temp(mark)


atexit.register(cleanup_temp)
