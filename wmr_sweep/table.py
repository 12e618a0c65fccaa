"""The results table of a sweep: one row per run, rewritten as runs finish.

Parquet (``sweep.parquet``) when pyarrow is importable, CSV (``sweep.csv``)
otherwise or on request. Each write goes to a temporary file that replaces the
table atomically (``os.replace``), so an interrupted sweep leaves a readable
table with every run finished so far. Columns: ``run_id``, the designed
parameters, ``status`` (``ok`` or ``failed``), ``error``, ``attempts``,
``wall_time_s``, ``cpu_time_s`` (CPU time of the thread that ran it),
``results_path`` (the run's own folder, relative to the
sweep folder), then the metrics (the union over all runs; missing = empty).
"""

from __future__ import annotations

import csv
import json
import math
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from .design import parse_value

FIXED_COLUMNS = ("run_id", "status", "error", "attempts", "wall_time_s", "cpu_time_s",
                 "results_path")


def have_pyarrow() -> bool:
    try:
        import pyarrow  # noqa: F401
        import pyarrow.parquet  # noqa: F401
    except ImportError:
        return False
    return True


def table_path(out_dir: Path, fmt: str = "auto") -> Path:
    """``out_dir/sweep.parquet`` or ``out_dir/sweep.csv`` (``fmt``: auto, parquet, csv)."""
    if fmt not in ("auto", "parquet", "csv"):
        raise ValueError(f"table format {fmt!r}: use auto, parquet or csv")
    if fmt == "auto":
        fmt = "parquet" if have_pyarrow() else "csv"
    return Path(out_dir) / f"sweep.{fmt}"


def _column_type(values: list[Any]) -> str:
    vals = [v for v in values if v is not None]
    if vals and all(isinstance(v, bool) for v in vals):
        return "bool"
    if vals and all(isinstance(v, int) and not isinstance(v, bool) for v in vals):
        return "int"
    if all(isinstance(v, int | float) and not isinstance(v, bool) for v in vals):
        return "float"
    return "str"


def _as_str(v: Any) -> str | None:
    if v is None or isinstance(v, str):
        return v
    return json.dumps(v)


def _columns(rows: list[Mapping[str, Any]], param_names: Iterable[str]) -> list[str]:
    params = [p for p in param_names if p not in FIXED_COLUMNS]
    seen = set(FIXED_COLUMNS) | set(params)
    metrics: list[str] = []
    for r in rows:
        for k in r:
            if k not in seen:
                seen.add(k)
                metrics.append(k)
    return [FIXED_COLUMNS[0], *params, *FIXED_COLUMNS[1:], *metrics]


def write_table(path: Path, rows: list[Mapping[str, Any]], param_names: Iterable[str]) -> None:
    """Write ``rows`` (sorted by run_id) to ``path`` atomically; ``param_names`` come first."""
    rows = sorted(rows, key=lambda r: str(r["run_id"]))
    cols = _columns(rows, param_names)
    tmp = path.with_name(f".{path.name}.tmp")
    if path.suffix == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        arrays, fields = [], []
        for c in cols:
            vals = [r.get(c) for r in rows]
            kind = _column_type(vals)
            typ = {"bool": pa.bool_(), "int": pa.int64(), "float": pa.float64(),
                   "str": pa.string()}[kind]
            if kind == "float":
                vals = [None if v is None else float(v) for v in vals]
            elif kind == "str":
                vals = [_as_str(v) for v in vals]
            arrays.append(pa.array(vals, type=typ))
            fields.append(pa.field(c, typ))
        pq.write_table(pa.Table.from_arrays(arrays, schema=pa.schema(fields)), tmp)
    else:
        with tmp.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(cols)
            for r in rows:
                w.writerow(["" if r.get(c) is None else
                            (repr(r[c]) if isinstance(r[c], float) else _as_str(r[c]))
                            for c in cols])
    os.replace(tmp, path)


def _parse_cell(text: str) -> Any:
    return None if text == "" else parse_value(text, exact=True)


def read_table(path: Path | str) -> list[dict[str, Any]]:
    """The rows of a sweep table (Parquet or CSV) as dicts; empty cells are None."""
    path = Path(path)
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq

        rows = pq.read_table(path).to_pylist()
    else:
        with path.open(newline="") as f:
            rows = [{k: v if k == "run_id" else _parse_cell(v) for k, v in r.items()}
                    for r in csv.DictReader(f)]
    for r in rows:
        for k, v in r.items():
            if isinstance(v, float) and math.isnan(v):
                r[k] = None
    return rows


def find_table(out_dir: Path) -> Path | None:
    """The existing table in ``out_dir`` (Parquet first), or None."""
    for suf in ("parquet", "csv"):
        p = Path(out_dir) / f"sweep.{suf}"
        if p.exists():
            return p
    return None


def index_rows(rows: Iterable[Mapping[str, Any]]) -> dict[str, dict[str, Any]]:
    return {str(r["run_id"]): dict(r) for r in rows}
