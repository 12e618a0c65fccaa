"""Generic metrics over recorded columns, and PNG plots from a plot spec.

A metric is ``kind`` applied to an expression over result columns, e.g.::

    {name = "radial_error", kind = "max_abs", t_from = 2.0,
     expr = "hypot(Platform.x - 0.0, Platform.y - 2.0) - 2.0", max = 0.05}

Column names (``inst.var``, ``inst.contact[1].x``) are used as written; the
expression may use ``+ - * / ** %``, comparisons, numbers and the functions in
:data:`FUNCTIONS`. It is parsed with :mod:`ast`, every node is checked against
a whitelist (no attribute access, subscripts, names other than columns,
functions and ``pi``/``inf``, no keyword arguments) and the tree is then
*interpreted* node by node over float64 arrays, never passed to ``eval``: every
number is a float64 (``9**9**9`` is ``inf``, not a giant integer), and the
length and node count are bounded (:data:`MAX_LENGTH`, :data:`MAX_NODES`), so
an expression costs at most a few hundred array operations. Kinds: ``max_abs``, ``max``,
``min``, ``mean``, ``rms``, ``final``, ``initial``, ``integral`` (trapezoid
over time). ``t_from`` / ``t_to`` restrict the time window (s). ``max`` /
``min`` turn a metric into a check with a ``passed`` flag.
"""

from __future__ import annotations

import ast
import keyword
import math
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .errors import ScenarioError
from .safefiles import check_relative, inside

FUNCTIONS: dict[str, tuple[Any, int, int]] = {
    # name: (function, min args, max args)
    "abs": (np.abs, 1, 1), "sqrt": (np.sqrt, 1, 1), "hypot": (np.hypot, 2, 2),
    "sin": (np.sin, 1, 1), "cos": (np.cos, 1, 1), "tan": (np.tan, 1, 1),
    "arctan2": (np.arctan2, 2, 2), "atan2": (np.arctan2, 2, 2), "exp": (np.exp, 1, 1),
    "log": (np.log, 1, 1), "minimum": (np.minimum, 2, 2), "maximum": (np.maximum, 2, 2),
    "where": (np.where, 3, 3), "unwrap": (np.unwrap, 1, 1), "deg": (np.degrees, 1, 1),
    "rad": (np.radians, 1, 1), "sign": (np.sign, 1, 1),
    "wrap": (lambda a: (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi, 1, 1),
}
CONSTANTS = {"pi": np.pi, "inf": np.inf}
#: bounds on an expression: its length (characters) and its size (AST nodes). Every
#: node costs one numpy operation over the columns (all numbers are float64, so
#: ``9**9**9`` is inf, not a giant integer), so the work is at most
#: ``MAX_NODES`` array operations.
MAX_LENGTH = 2000
MAX_NODES = 400
_NAME = re.compile(r"[A-Za-z_]\w*(?:\.\w+|\[\d+\])*")
_BINOPS = {ast.Add: np.add, ast.Sub: np.subtract, ast.Mult: np.multiply,
           ast.Div: np.divide, ast.Pow: np.power, ast.Mod: np.mod}
_CMPOPS = {ast.Lt: np.less, ast.LtE: np.less_equal, ast.Gt: np.greater,
           ast.GtE: np.greater_equal, ast.Eq: np.equal, ast.NotEq: np.not_equal}
_UNOPS = {ast.USub: np.negative, ast.UAdd: np.positive, ast.Not: np.logical_not}
KINDS = ("max_abs", "max", "min", "mean", "rms", "final", "initial", "integral")


def _prepare(expr: str) -> tuple[ast.Expression, list[str]]:
    """Parse ``expr`` after replacing column names by placeholders; check every node.

    Returns the tree and the column names in placeholder order."""
    if not isinstance(expr, str):
        raise ScenarioError(f"expression {expr!r} is not a string")
    if len(expr) > MAX_LENGTH:
        raise ScenarioError(f"expression of {len(expr)} characters is longer than the limit "
                            f"{MAX_LENGTH}")
    names: list[str] = []

    def repl(m: re.Match[str]) -> str:
        name = m.group(0)
        if name in FUNCTIONS or name in CONSTANTS or keyword.iskeyword(name):
            return name
        if name not in names:
            names.append(name)
        return f"_c{names.index(name)}"

    try:
        tree = ast.parse(_NAME.sub(repl, expr), mode="eval")
    except SyntaxError as e:
        raise ScenarioError(f"expression {expr!r} is not valid: {e.msg}") from None
    except (ValueError, MemoryError, RecursionError) as e:
        raise ScenarioError(f"expression {expr!r} is not valid: {e}") from None
    nodes = list(ast.walk(tree))
    if len(nodes) > MAX_NODES:
        raise ScenarioError(f"expression {expr!r} has {len(nodes)} nodes, more than the limit "
                            f"{MAX_NODES}")
    for node in nodes:
        _check_node(node, expr)
    return tree, names


def _check_node(node: ast.AST, expr: str) -> None:
    ok = (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Compare, ast.BoolOp, ast.IfExp,
          ast.Call, ast.Name, ast.Load, ast.Constant, ast.operator, ast.unaryop, ast.cmpop,
          ast.boolop)
    if not isinstance(node, ok):
        raise ScenarioError(f"expression {expr!r}: {type(node).__name__} is not allowed")
    if isinstance(node, ast.BinOp) and type(node.op) not in _BINOPS or \
            isinstance(node, ast.UnaryOp) and type(node.op) not in _UNOPS:
        raise ScenarioError(f"expression {expr!r}: operator {type(node.op).__name__} is not "
                            "allowed")
    if isinstance(node, ast.Compare) and any(type(o) not in _CMPOPS for o in node.ops):
        raise ScenarioError(f"expression {expr!r}: only < <= > >= == != comparisons")
    if isinstance(node, ast.Constant) and (isinstance(node.value, bool) or
                                           not isinstance(node.value, int | float)):
        raise ScenarioError(f"expression {expr!r}: constant {node.value!r} is not a number")
    if isinstance(node, ast.Call):
        fn = node.func.id if isinstance(node.func, ast.Name) else None
        if fn not in FUNCTIONS or node.keywords:
            raise ScenarioError(f"expression {expr!r}: only calls of the functions "
                                f"{sorted(FUNCTIONS)} (positional arguments) are allowed")
        _, lo, hi = FUNCTIONS[fn]
        if not lo <= len(node.args) <= hi:
            raise ScenarioError(f"expression {expr!r}: {fn}() takes {lo} argument(s), got "
                                f"{len(node.args)}")
    if isinstance(node, ast.Name) and not (node.id in FUNCTIONS or node.id in CONSTANTS
                                           or re.fullmatch(r"_c\d+", node.id)):
        raise ScenarioError(f"expression {expr!r}: name {node.id!r} is not allowed")


def expression_names(expr: str) -> list[str]:
    """The column names an expression uses (checks the expression on the way)."""
    return _prepare(expr)[1]


def _eval(node: ast.AST, cols: list[np.ndarray]) -> Any:
    if isinstance(node, ast.Expression):
        return _eval(node.body, cols)
    if isinstance(node, ast.Constant):
        return np.float64(node.value)
    if isinstance(node, ast.Name):
        return CONSTANTS[node.id] if node.id in CONSTANTS else cols[int(node.id[2:])]
    if isinstance(node, ast.BinOp):
        return _BINOPS[type(node.op)](_eval(node.left, cols), _eval(node.right, cols))
    if isinstance(node, ast.UnaryOp):
        return _UNOPS[type(node.op)](_eval(node.operand, cols))
    if isinstance(node, ast.Compare):
        left, out = _eval(node.left, cols), True
        for op, right in zip(node.ops, node.comparators, strict=True):
            r = _eval(right, cols)
            out = np.logical_and(out, _CMPOPS[type(op)](left, r))
            left = r
        return out
    if isinstance(node, ast.BoolOp):
        f = np.logical_and if isinstance(node.op, ast.And) else np.logical_or
        vals = [_eval(v, cols) for v in node.values]
        out = vals[0]
        for v in vals[1:]:
            out = f(out, v)
        return out
    if isinstance(node, ast.IfExp):
        return np.where(_eval(node.test, cols), _eval(node.body, cols),
                        _eval(node.orelse, cols))
    assert isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
    return FUNCTIONS[node.func.id][0](*[_eval(a, cols) for a in node.args])


def evaluate(expr: str, data: Mapping[str, np.ndarray]) -> np.ndarray:
    """Evaluate ``expr`` over the columns of ``data`` (see module docstring).

    The expression is interpreted node by node over float64 arrays (no
    ``eval``); its cost is bounded by :data:`MAX_NODES` array operations."""
    tree, names = _prepare(expr)
    cols = []
    for name in names:
        if name not in data:
            raise ScenarioError(f"expression {expr!r}: {name!r} is neither a recorded column "
                                f"nor a known function ({sorted(FUNCTIONS)})")
        cols.append(np.asarray(data[name], dtype=float))
    n = len(next(iter(data.values()))) if data else 0
    try:
        with np.errstate(all="ignore"):
            value = np.asarray(_eval(tree, cols), float)
        return np.broadcast_to(value, (n,))
    except (TypeError, ValueError) as e:
        raise ScenarioError(f"expression {expr!r} cannot be evaluated: {e}") from None


def check_metric_spec(spec: Mapping[str, Any]) -> None:
    """Keys, kind, window and limits of a ``[[metrics]]`` table, and its expression."""
    unknown = set(spec) - {"name", "kind", "expr", "t_from", "t_to", "max", "min", "unit",
                           "description"}
    if unknown:
        raise ScenarioError(f"metric {spec.get('name')!r}: unknown keys {sorted(unknown)}")
    for key in ("name", "kind", "expr"):
        if key not in spec:
            raise ScenarioError(f"metric {spec.get('name', spec)!r} needs {key!r}")
        if not isinstance(spec[key], str):
            raise ScenarioError(f"metric {spec.get('name')!r}: {key} = {spec[key]!r} is not a "
                                "string")
    if spec["kind"] not in KINDS:
        raise ScenarioError(f"metric {spec['name']!r}: kind {spec['kind']!r} not in {KINDS}")
    for key in ("t_from", "t_to", "max", "min"):
        v = spec.get(key, 0.0)
        if isinstance(v, bool) or not isinstance(v, int | float) or math.isnan(v):
            raise ScenarioError(f"metric {spec['name']!r}: {key} = {v!r} is not a number")
    try:
        expression_names(spec["expr"])
    except ScenarioError as e:
        raise ScenarioError(f"metric {spec['name']!r}: {e}") from None


def check_plot_spec(spec: Mapping[str, Any]) -> None:
    """Keys and expressions of a ``[[plots]]`` table; ``file`` must be a relative path
    without ``..`` (it is resolved inside the output folder)."""
    unknown = set(spec) - {"file", "x", "y", "title", "xlabel", "ylabel", "equal_axes",
                           "labels"}
    if unknown:
        raise ScenarioError(f"plot {spec.get('file')!r}: unknown keys {sorted(unknown)}")
    if "file" not in spec or "y" not in spec:
        raise ScenarioError(f"plot {spec.get('file', spec)!r} needs 'file' and 'y'")
    f = spec["file"]
    if not isinstance(f, str) or not f.strip():
        raise ScenarioError(f"plot file {f!r} is not a file name")
    check_relative(f, f"plot file {f!r}")
    if Path(f).suffix.lower() not in (".png", ".pdf", ".svg"):
        raise ScenarioError(f"plot file {f!r}: use a .png, .pdf or .svg name")
    ys = spec["y"] if isinstance(spec["y"], list) else [spec["y"]]
    labels = spec.get("labels", [])
    if not (isinstance(labels, list) and all(isinstance(x, str) for x in labels)):
        raise ScenarioError(f"plot {f!r}: labels must be a list of strings")
    for expr in [spec.get("x", "time"), *ys]:
        try:
            expression_names(expr)
        except ScenarioError as e:
            raise ScenarioError(f"plot {f!r}: {e}") from None


def check_event_spec(spec: Mapping[str, Any]) -> None:
    """An ``[[events]]`` table: ``name``, ``when`` (expression, true where the event
    holds), optional ``message``."""
    unknown = set(spec) - {"name", "when", "message"}
    if unknown:
        raise ScenarioError(f"event {spec.get('name')!r}: unknown keys {sorted(unknown)}")
    for key in ("name", "when"):
        if not isinstance(spec.get(key), str):
            raise ScenarioError(f"event {spec.get('name', spec)!r} needs {key!r} (a string)")
    if not isinstance(spec.get("message", ""), str):
        raise ScenarioError(f"event {spec['name']!r}: message must be a string")
    try:
        expression_names(spec["when"])
    except ScenarioError as e:
        raise ScenarioError(f"event {spec['name']!r}: {e}") from None


def find_event(spec: Mapping[str, Any], data: Mapping[str, np.ndarray]) -> dict[str, Any] | None:
    """``{"name", "when", "first_time", "points", "message"}`` where ``when`` first holds
    in the recorded data, or None when it never does."""
    check_event_spec(spec)
    try:
        hits = evaluate(spec["when"], data) != 0.0
    except ScenarioError as e:
        raise ScenarioError(f"event {spec['name']!r}: {e}") from None
    idx = np.flatnonzero(hits)
    if len(idx) == 0:
        return None
    t = float(np.asarray(data["time"])[idx[0]])
    msg = spec.get("message") or f"{spec['when']} holds"
    return {"name": spec["name"], "when": spec["when"], "first_time": t,
            "points": int(len(idx)), "message": f"{spec['name']} at t = {t:.6g} s: {msg}"}


def spec_names(specs: list[Mapping[str, Any]]) -> set[str]:
    """Every column name used by metric or plot specs."""
    names: set[str] = set()
    for spec in specs:
        if "expr" in spec:
            exprs = [spec["expr"]]
        elif "when" in spec:
            exprs = [spec["when"]]
        else:
            ys = spec["y"] if isinstance(spec["y"], list) else [spec["y"]]
            exprs = [spec.get("x", "time"), *ys]
        for e in exprs:
            names.update(expression_names(e))
    return names


def compute_metric(spec: Mapping[str, Any], data: Mapping[str, np.ndarray]) -> dict[str, Any]:
    """One metric: ``{"name", "value", "passed"?}``."""
    check_metric_spec(spec)
    kind = spec["kind"]
    t = np.asarray(data["time"])
    try:
        y = evaluate(spec["expr"], data)
    except ScenarioError as e:
        raise ScenarioError(f"metric {spec['name']!r}: {e}") from None
    mask = np.ones(len(t), bool)
    if "t_from" in spec:
        mask &= t >= float(spec["t_from"]) - 1e-12
    if "t_to" in spec:
        mask &= t <= float(spec["t_to"]) + 1e-12
    tt, yy = t[mask], y[mask]
    if len(yy) == 0:
        value = float("nan")
    elif kind == "max_abs":
        value = float(np.max(np.abs(yy)))
    elif kind == "max":
        value = float(np.max(yy))
    elif kind == "min":
        value = float(np.min(yy))
    elif kind == "mean":
        value = float(np.mean(yy))
    elif kind == "rms":
        value = float(np.sqrt(np.mean(yy**2)))
    elif kind == "final":
        value = float(yy[-1])
    elif kind == "initial":
        value = float(yy[0])
    else:
        value = float(np.trapezoid(yy, tt)) if len(yy) > 1 else 0.0
    out: dict[str, Any] = {"name": spec["name"], "kind": kind, "expr": spec["expr"],
                           "value": value}
    if "unit" in spec:
        out["unit"] = spec["unit"]
    if "max" in spec or "min" in spec:
        ok = bool(np.isfinite(value))
        if "max" in spec:
            ok &= value <= float(spec["max"])
            out["max"] = float(spec["max"])
        if "min" in spec:
            ok &= value >= float(spec["min"])
            out["min"] = float(spec["min"])
        out["passed"] = ok
    return out


def make_plots(specs: list[Mapping[str, Any]], data: Mapping[str, np.ndarray], out_dir: Path
               ) -> list[str]:
    """PNG files from ``[[plots]]`` specs: ``file``, ``x`` (expr, default time), ``y``
    (list of exprs), optional ``title``, ``xlabel``, ``ylabel``, ``equal_axes``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for spec in specs:
        check_plot_spec(spec)
        path = inside(out_dir, spec["file"], f"plot file {spec['file']!r}")
        ys = spec["y"] if isinstance(spec["y"], list) else [spec["y"]]
        xexpr = spec.get("x", "time")
        x = evaluate(xexpr, data)
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        labels = spec.get("labels", ys)
        for expr, label in zip(ys, labels, strict=False):
            ax.plot(x, evaluate(expr, data), label=label, lw=1.2)
        ax.set_xlabel(spec.get("xlabel", xexpr))
        ax.set_ylabel(spec.get("ylabel", ""))
        ax.set_title(spec.get("title", ""))
        if spec.get("equal_axes"):
            ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(spec["file"])
    return written
