"""Results on disk: ``results.csv`` streamed in chunks, ``summary.json``.

The CSV has a ``time`` column (s) then one column per recorded
``instance.variable``. The header is on disk as soon as the recorder is
made. Rows are buffered in a preallocated array of ``chunk`` rows and
appended to the file when it is full or when ``flush_s`` (1 s) has passed
since the last write, so memory stays bounded whatever the run length and a
run killed from outside (SIGKILL, out of memory) keeps its rows up to the
last second; a failed run flushes what it has, so the results up to the
failure stay on disk. Numbers are written with ``repr``
(shortest round-trip form), so reading the CSV back gives the same doubles.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np


class CsvRecorder:
    """Append rows ``(time, values...)`` to ``path`` with bounded memory."""

    #: the clock of the time-based flush (a test replaces it)
    clock = staticmethod(time.monotonic)

    def __init__(self, path: Path, columns: Sequence[str], chunk: int = 2000,
                 flush_s: float = 1.0) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.columns = list(columns)
        self.buf = np.empty((max(1, int(chunk)), len(self.columns) + 1))
        self.n = 0
        self.rows = 0
        self._f = self.path.open("w", newline="")
        self._f.write(",".join(["time", *self.columns]) + "\n")
        self._f.flush()
        self.flush_s = float(flush_s)
        self._last = self.clock()

    def append(self, t: float, values: np.ndarray) -> None:
        row = self.buf[self.n]
        row[0] = t
        row[1:] = values
        self.n += 1
        if self.n == len(self.buf) or self.clock() - self._last >= self.flush_s:
            self.flush()

    def flush(self) -> None:
        if self.n:
            self._f.write("".join(",".join(map(repr, r)) + "\n" for r in self.buf[: self.n]
                                  .tolist()))
            self.rows += self.n
            self.n = 0
        self._f.flush()
        self._last = self.clock()

    def close(self) -> None:
        if not self._f.closed:
            self.flush()
            self._f.close()


def read_results(path: Path) -> dict[str, np.ndarray]:
    """Read a ``results.csv`` back as ``{column: array}``."""
    with Path(path).open() as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.size == 0:
        return {h: np.empty(0) for h in header}
    return {h: data[:, i] for i, h in enumerate(header)}


def _clean(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _clean(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_clean(v) for v in x]
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None if math.isnan(x) else ("inf" if x > 0 else "-inf")
    if isinstance(x, Path):
        return str(x)
    return x


def write_summary(path: Path, summary: dict[str, Any]) -> None:
    """Write ``summary.json`` (non-finite floats become null / "inf")."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text(json.dumps(_clean(summary), indent=2) + "\n")
