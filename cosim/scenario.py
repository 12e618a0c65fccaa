"""TOML scenario files: which system, how to run it, what to record and judge.

Format (every key except ``[scenario] ssp`` optional; unknown keys are errors)::

    [scenario]
    name = "pid-straight-line"
    description = "..."
    ssp = "../build/systems/omni3_flat.ssp"   # relative to this file
    start_time = 0.0
    stop_time = 10.0                           # s
    step_size = 1e-3                           # s
    algorithm = "jacobi"                       # jacobi | gauss-seidel | adaptive
    algorithm_options = {}                     # e.g. {exchange = "direct"}
    record_every = 10
    record = ["Platform.x", "Platform.y"]      # default: every output
    loop = {rtol = 1e-9, atol = 1e-9, maxiter = 100, relaxation = 1.0}
    nonfinite = "stop"                         # or "flag" (cosim.run)

    [parameters]                               # "instance.variable" = value, or
    "Trajectory.shape" = 1                     # a system parameter's name = value
    terrain = "two-hills"                      # (every variable it binds gets it)

    [swap]                                     # instance = FMU path (relative to file)
    Controller = "../build/fmus/PIDController.fmu"

    [[metrics]]   # see cosim.metrics
    [[plots]]     # see cosim.metrics.make_plots

    [[events]]    # conditions reported as warnings (summary "events", terminal)
    name = "lift-off"
    when = "TerrainContact.N[1] < 0"            # an expression as in cosim.metrics
    message = "wheel 1 lost contact"

    [sweep]       # optional: a design (cosim.sweep), runs into OUT/runs/<id>/, OUT/sweep.parquet
    parameters = ["mu_peak"]      # system parameters or "instance.variable", all set to the value
    values = [0.8, 0.4, 0.08]     # or grid = {...} / list = [...] / random = {...}

Command-line options (``--set``, ``--swap``, ``--algorithm``, ``--step``,
``--stop-time``) override the file. Paths in ``--swap`` are relative to the
current directory.

Checks: :func:`load_scenario` checks every key's type and range (times finite,
step > 0, loop options known, expressions parsed and whitelisted, plot files
relative without ``..``); :func:`run_scenario` checks, before any FMU is
loaded, that every column a metric, plot or event uses is recorded. Paths
that are *written* (plot files, sweep run folders) are resolved inside the
output folder (:mod:`cosim.safefiles`); the ``ssp`` and ``[swap]`` paths are
read and may point anywhere.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

from wmr_sweep import DesignError, Run, from_spec

from .algorithms import METHODS
from .checks import run_checks
from .errors import CosimError, ScenarioError, shorten
from .master import LoopOptions
from .metrics import (
    check_event_spec,
    check_metric_spec,
    check_plot_spec,
    compute_metric,
    find_event,
    make_plots,
    spec_names,
)
from .overrides import apply_overrides, parse_assignment
from .recording import read_results, write_summary
from .run import NONFINITE_MODES, RunResult, simulate
from .safefiles import inside, safe_name, temp_scope
from .ssp import read_ssp
from .system import ResolvedSystem, Value
from .views import ScenarioView, registered, view_files

__all__ = ["Scenario", "apply_overrides", "design_of", "load_scenario", "parse_assignment",
           "run_scenario"]


_SCENARIO_KEYS = {"name", "description", "ssp", "start_time", "stop_time", "step_size",
                  "algorithm", "algorithm_options", "record_every", "record", "loop",
                  "nonfinite"}
_TOP_KEYS = {"scenario", "parameters", "swap", "metrics", "plots", "sweep", "events"}


@dataclass
class Scenario:
    """A parsed scenario (paths resolved)."""

    name: str
    ssp: Path
    description: str = ""
    start_time: float | None = None
    stop_time: float | None = None
    step_size: float | None = None
    algorithm: str | None = None
    algorithm_options: dict[str, Any] = field(default_factory=dict)
    record_every: int = 1
    record: list[str] | None = None
    loop: dict[str, Any] = field(default_factory=dict)
    parameters: dict[str, Value] = field(default_factory=dict)
    swap: dict[str, Path] = field(default_factory=dict)
    metrics: list[dict[str, Any]] = field(default_factory=list)
    plots: list[dict[str, Any]] = field(default_factory=list)
    sweep: dict[str, Any] = field(default_factory=dict)
    source: Path | None = None
    #: "stop" (default) or "flag": what a non-finite recorded output does (cosim.run)
    nonfinite: str = "stop"
    #: [[events]]: conditions reported as warnings when they hold (e.g. lift-off)
    events: list[dict[str, Any]] = field(default_factory=list)
    #: the view tables (e.g. [animation]) by name, each checked by its registered
    #: cosim.views.ViewTable: what ``--animate`` / ``--rerun`` ... draw
    views: dict[str, ScenarioView] = field(default_factory=dict)


#: the largest scenario file read (bytes); ``WMR_MAX_INPUT_BYTES`` raises it
DEFAULT_MAX_INPUT_BYTES = 16 * 1024**2


def max_input_bytes() -> int:
    """The size limit of a scenario file: ``WMR_MAX_INPUT_BYTES`` when set, else 16 MiB."""
    import os

    text = os.environ.get("WMR_MAX_INPUT_BYTES", "").strip()
    try:
        value = int(float(text)) if text else DEFAULT_MAX_INPUT_BYTES
    except ValueError:
        raise ScenarioError(f"WMR_MAX_INPUT_BYTES={text[:50]!r} is not a number") from None
    return max(value, 1)


def _fail(p: Path, msg: str) -> ScenarioError:
    return ScenarioError(shorten(f"scenario {p}: {msg}"))  # values echoed are cut


def _number(p: Path, key: str, value: Any, *, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise _fail(p, f"{key} = {value!r} is not a number")
    if not math.isfinite(value):
        raise _fail(p, f"{key} = {value!r} is not finite")
    if positive and value <= 0:
        raise _fail(p, f"{key} = {value!r} must be > 0")
    return float(value)


def _typed(p: Path, key: str, value: Any, typ: type | tuple[type, ...], what: str) -> Any:
    if not isinstance(value, typ) or isinstance(value, bool) and typ is int:
        raise _fail(p, f"{key} = {value!r} is not {what}")
    return value


def _check_loop(p: Path, loop: dict[str, Any]) -> dict[str, Any]:
    known = {f.name: f.type for f in fields(LoopOptions)}
    unknown = set(loop) - set(known)
    if unknown:
        raise _fail(p, f"unknown loop option(s) {sorted(unknown)}; known: {sorted(known)}")
    for k, v in loop.items():
        if k in ("method",):
            _typed(p, f"loop.{k}", v, str, "a string")
        elif k == "newton_fallback":
            _typed(p, f"loop.{k}", v, bool, "true or false")
        elif k == "maxiter":
            _typed(p, f"loop.{k}", v, int, "an integer")
        else:
            _number(p, f"loop.{k}", v)
    try:
        LoopOptions(**loop)
    except CosimError as e:
        raise _fail(p, str(e)) from None
    return loop


def _check_scenario_table(p: Path, sc: dict[str, Any]) -> None:
    """Types and ranges of the ``[scenario]`` keys (so that nothing fails mid-run)."""
    for key in ("name", "description", "ssp", "algorithm"):
        if key in sc:
            _typed(p, key, sc[key], str, "a string")
    if "name" in sc:
        safe_name(sc["name"], f"scenario {p}: name")
    for key in ("start_time", "stop_time"):
        if key in sc:
            _number(p, key, sc[key])
    if "step_size" in sc:
        _number(p, "step_size", sc["step_size"], positive=True)
    if "stop_time" in sc and sc["stop_time"] <= sc.get("start_time", 0.0):
        raise _fail(p, f"stop_time = {sc['stop_time']} is not after start_time "
                       f"{sc.get('start_time', 0.0)}")
    if "algorithm" in sc and sc["algorithm"] not in METHODS:
        raise _fail(p, f"algorithm {sc['algorithm']!r} is unknown; known: {sorted(METHODS)}")
    if "record_every" in sc and (_typed(p, "record_every", sc["record_every"], int,
                                        "an integer") < 1):
        raise _fail(p, f"record_every = {sc['record_every']} must be >= 1")
    if "record" in sc and not (isinstance(sc["record"], list) and
                               all(isinstance(r, str) for r in sc["record"])):
        raise _fail(p, "record must be a list of \"instance.variable\" strings")
    for key in ("algorithm_options", "loop"):
        if key in sc:
            _typed(p, key, sc[key], dict, "a table")
    _check_loop(p, dict(sc.get("loop", {})))
    if sc.get("nonfinite", "stop") not in NONFINITE_MODES:
        raise _fail(p, f"nonfinite = {sc['nonfinite']!r}; use one of {NONFINITE_MODES}")


def _check_tables(p: Path, doc: dict[str, Any]) -> None:
    for key in ("parameters", "swap", "sweep"):
        if key in doc:
            _typed(p, f"[{key}]", doc[key], dict, "a table")
    for k, v in doc.get("parameters", {}).items():
        if not _parameter_key(k):
            raise _fail(p, f"[parameters] {k!r} is neither a system parameter's NAME nor "
                           "\"INSTANCE.VARIABLE\"")
        if not isinstance(v, bool | int | float | str):
            raise _fail(p, f"[parameters] {k} = {v!r} is not a number, Boolean or string")
        if isinstance(v, float) and not math.isfinite(v):
            raise _fail(p, f"[parameters] {k} = {v!r} is not finite")
    for k, v in doc.get("swap", {}).items():
        _typed(p, f"[swap] {k}", v, str, "a path string")
    for key in ("metrics", "plots", "events"):
        items = doc.get(key, [])
        if not (isinstance(items, list) and all(isinstance(m, dict) for m in items)):
            raise _fail(p, f"{key} must be an array of tables ([[{key}]])")
    try:
        for m in doc.get("metrics", []):
            check_metric_spec(m)
        for pl in doc.get("plots", []):
            check_plot_spec(pl)
        for ev in doc.get("events", []):
            check_event_spec(ev)
    except ScenarioError as e:
        raise _fail(p, str(e)) from None


def _parameter_key(key: Any) -> bool:
    """``key`` names a system parameter (``NAME``) or ``INSTANCE.VARIABLE``."""
    if not isinstance(key, str) or not key.strip() or key != key.strip():
        return False
    inst, dot, var = key.partition(".")
    return bool(inst and var) if dot else all(c.isalnum() or c in "_[]" for c in key)


def load_scenario(path: str | Path) -> Scenario:
    """Parse and check a scenario TOML file (see module docstring).

    Every key is checked for its type and range here, so that a bad scenario is
    refused (:class:`ScenarioError`, naming the file and the key) before a run."""
    p = Path(path)
    try:
        size, cap = p.stat().st_size, max_input_bytes()
        if size > cap:
            raise _fail(p, f"{size} bytes, more than the limit {cap} for a scenario file (set "
                           "the environment variable WMR_MAX_INPUT_BYTES to raise it)")
        doc = tomllib.loads(p.read_text())
    except OSError as e:
        raise ScenarioError(f"scenario {p}: cannot be read ({e.strerror or e})") from e
    except UnicodeDecodeError as e:
        raise ScenarioError(f"scenario {p}: not a UTF-8 text file ({e.reason})") from e
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"scenario {p}: not valid TOML ({e})") from e
    known = _TOP_KEYS | set(registered())
    unknown = set(doc) - known
    if unknown:
        raise _fail(p, f"unknown table(s) {sorted(unknown)}; known {sorted(known)} (a view "
                       "table such as [animation] is known once the application registers "
                       "its views: run the scenario with wmr-cosim)")
    sc = _typed(p, "[scenario]", doc.get("scenario", {}), dict, "a table")
    unknown = set(sc) - _SCENARIO_KEYS
    if unknown:
        raise _fail(p, f"unknown [scenario] key(s) {sorted(unknown)}; known "
                       f"{sorted(_SCENARIO_KEYS)}")
    if "ssp" not in sc:
        raise _fail(p, "[scenario] needs 'ssp'")
    _check_scenario_table(p, sc)
    _check_tables(p, doc)
    base = p.resolve().parent
    return Scenario(
        name=sc.get("name", p.stem), ssp=(base / sc["ssp"]).resolve(),
        description=sc.get("description", ""), start_time=sc.get("start_time"),
        stop_time=sc.get("stop_time"), step_size=sc.get("step_size"),
        algorithm=sc.get("algorithm"), algorithm_options=dict(sc.get("algorithm_options", {})),
        record_every=int(sc.get("record_every", 1)), record=sc.get("record"),
        loop=dict(sc.get("loop", {})), parameters=dict(doc.get("parameters", {})),
        swap={k: (base / v).resolve() for k, v in doc.get("swap", {}).items()},
        metrics=list(doc.get("metrics", [])), plots=list(doc.get("plots", [])),
        sweep=_check_sweep(p, doc.get("sweep", {})), source=p,
        nonfinite=sc.get("nonfinite", "stop"), events=list(doc.get("events", [])),
        views={name: ScenarioView(t, t.check(doc[name], f"scenario {p}: [{name}]"))
               for name, t in registered().items() if name in doc},
    )


def _check_sweep(p: Path, sw: dict[str, Any]) -> dict[str, Any]:
    if not sw:
        return {}
    if "values" in sw:
        if not (isinstance(sw.get("parameters"), list) and
                all(_parameter_key(n) for n in sw["parameters"])):
            raise _fail(p, "[sweep] parameters must be a list of system parameter names or "
                           "\"INSTANCE.VARIABLE\" strings")
        if not (isinstance(sw["values"], list) and
                all(isinstance(v, bool | int | float | str) for v in sw["values"])):
            raise _fail(p, "[sweep] values must be a list of numbers, Booleans or strings")
    try:
        runs = design_of(sw)
    except ScenarioError as e:
        raise _fail(p, str(e)) from e
    bad = [n for n in runs[0].all_params if not _parameter_key(n)]
    if bad:
        raise _fail(p, f"[sweep] parameter(s) {bad} are neither system parameter names nor "
                       "INSTANCE.VARIABLE")
    return dict(sw)


def design_of(spec: dict[str, Any]) -> list[Run]:
    """The runs of a ``[sweep]`` table (:func:`wmr_sweep.from_spec`); a bad table raises
    ScenarioError. The sweep itself runs in :func:`cosim.sweep.run_scenario_sweep`."""
    try:
        return from_spec(spec)
    except DesignError as exc:
        raise ScenarioError(f"[sweep]: {exc}") from exc


def run_scenario(sc: Scenario, out_dir: str | Path, *, parameters: dict[str, Value] | None = None,
                 swap: dict[str, Path] | None = None, algorithm: str | None = None,
                 step_size: float | None = None, stop_time: float | None = None,
                 algorithm_options: dict[str, Any] | None = None, progress: bool = False,
                 raise_on_error: bool = False, profile: bool = False,
                 nonfinite: str | None = None, fmu_log: bool = False,
                 views: dict[str, Path] | None = None, real_time: float | None = None) -> RunResult:
    """Run a scenario, then compute its metrics and plots into ``summary.json`` / PNGs.

    ``views``: {file option: path} of the registered view files (:mod:`cosim.views`,
    e.g. ``{"animate": "robot.gif"}``), drawn from the scenario's view table
    (relative paths inside ``out_dir``); ``real_time``: pacing factor (cosim.run).

    The SSP's extraction folder is removed when this returns (whatever the exit).
    A metric or plot that cannot be computed sets ``metrics_error`` and
    ``passed = false`` in the summary; the run's status stays what the run was."""
    with temp_scope():
        return _run_scenario(sc, Path(out_dir), parameters=parameters, swap=swap,
                             algorithm=algorithm, step_size=step_size, stop_time=stop_time,
                             algorithm_options=algorithm_options, progress=progress,
                             raise_on_error=raise_on_error, profile=profile,
                             nonfinite=nonfinite, fmu_log=fmu_log,
                             views=_view_paths(sc, Path(out_dir), views or {}),
                             real_time=real_time)


def _check_columns(sc: Scenario, resolved: ResolvedSystem) -> None:
    """Every column a metric, plot or event uses must be recorded (checked before the run)."""
    infos = resolved.infos
    cols = set(sc.record) if sc.record is not None else \
        {f"{i}.{o}" for i in resolved.system.instances for o in infos[i].outputs}
    for name, view in sc.views.items():
        missing = sorted(set(view.table.columns(view.spec)) - cols)
        if missing:
            raise ScenarioError(f"scenario {sc.source or sc.name}: [{name}] uses "
                                f"{', '.join(missing)}, which is not recorded")
    for what, specs in (("metric", sc.metrics), ("plot", sc.plots), ("event", sc.events)):
        for spec in specs:
            missing = sorted(spec_names([spec]) - cols - {"time"})
            if missing:
                label = spec.get("name", spec.get("file"))
                hint = "add it to [scenario] record" if sc.record is not None else \
                    "no instance has such an output"
                raise ScenarioError(f"scenario {sc.source or sc.name}: {what} {label!r} uses "
                                    f"{', '.join(missing)}, which is not recorded ({hint})")


def _run_scenario(sc: Scenario, out: Path, *, parameters: dict[str, Value] | None,
                  swap: dict[str, Path] | None, algorithm: str | None, step_size: float | None,
                  stop_time: float | None, algorithm_options: dict[str, Any] | None,
                  progress: bool, raise_on_error: bool, profile: bool,
                  nonfinite: str | None, fmu_log: bool, views: dict[str, Path],
                  real_time: float | None) -> RunResult:
    if out.exists() and not out.is_dir():
        raise ScenarioError(f"output folder {out} exists and is not a folder")
    for spec in sc.plots:
        inside(out, spec["file"], f"scenario {sc.source}: plot file")
    system = read_ssp(sc.ssp)
    apply_overrides(system, {**sc.parameters, **(parameters or {})}, {**sc.swap, **(swap or {})})
    resolved = system.validate()
    _check_columns(sc, resolved)
    run_checks(resolved)  # the application's checks (cosim.checks), before any FMU loads
    alg = algorithm or sc.algorithm
    opts = dict(algorithm_options if algorithm_options is not None else
                (sc.algorithm_options if alg in (None, sc.algorithm) else {}))
    res = simulate(resolved, out, stop_time=stop_time if stop_time is not None else sc.stop_time,
                   step_size=step_size if step_size is not None else sc.step_size,
                   start_time=sc.start_time, algorithm=alg, algorithm_options=opts,
                   record=sc.record, record_every=sc.record_every,
                   loop=LoopOptions(**sc.loop), progress=progress, profile=profile,
                   raise_on_error=raise_on_error, nonfinite=nonfinite or sc.nonfinite,
                   logging_on=fmu_log, real_time=real_time)
    summary = res.summary
    summary["scenario"] = sc.name
    summary["description"] = sc.description
    if (out / "results.csv").exists() and (sc.metrics or sc.plots or sc.events or views):
        _judge(sc, res, out)
        _write_views(sc, res, out, views)
        write_summary(out / "summary.json", summary)
    return res


def _view_paths(sc: Scenario, out: Path, asked: dict[str, Path | None]) -> dict[str, Path]:
    """The view files asked for (option -> path), checked before the run (inside ``out``)."""
    files = view_files()
    paths: dict[str, Path] = {}
    for option, path in asked.items():
        if path is None:
            continue
        if option not in files:
            raise ScenarioError(f"--{option}: no view of that name is registered "
                                f"(registered: {sorted(files) or 'none'})")
        table, vf = files[option]
        if table.name not in sc.views:
            raise ScenarioError(f"--{option}: scenario {sc.source or sc.name} has no "
                                f"[{table.name}] table {table.about}".rstrip())
        if Path(path).suffix.lower() not in vf.suffixes:
            raise ScenarioError(f"--{option} {path}: the file must end in "
                                f"{' or '.join(vf.suffixes)}")
        paths[option] = _view_target(out, Path(path), option)
        if vf.ready is not None:
            vf.ready()  # e.g. the package that writes it is installed: refused before the run
    return paths


def _view_target(out: Path, path: Path, option: str) -> Path:
    """``path`` (relative: to ``out``) if it lies inside ``out``; its folder is made now,
    so that a missing one is not found only after the run."""
    target = path.resolve() if path.is_absolute() else inside(out, path, f"--{option}")
    if out.resolve() not in target.parents:
        raise ScenarioError(f"--{option} {path}: the file must be inside the output folder "
                            f"{out} (give a name relative to --out, without '..')")
    target.parent.mkdir(parents=True, exist_ok=True)
    return target


def _write_views(sc: Scenario, res: RunResult, out: Path, views: dict[str, Path]) -> None:
    """Draw the run's view files (also from a failed run's partial rows)."""
    if not views:
        return
    data = read_results(out / "results.csv")
    for option, path in views.items():
        view, vf = next((v, f) for v in sc.views.values() for f in v.table.files
                        if f.option == option)  # there: checked by _view_paths
        try:
            res.summary.update(vf.write(data, view.spec, path))
        except (*view.table.errors, ScenarioError) as e:
            res.summary.setdefault("warnings", []).append(f"no {option} view: {e}")


def _judge(sc: Scenario, res: RunResult, out: Path) -> None:
    """Metrics, events and plots of a run (also of a failed or interrupted one)."""
    summary = res.summary
    data = read_results(out / "results.csv")
    if len(data["time"]) == 0:
        return
    try:
        summary["events"] = [e for e in (find_event(ev, data) for ev in sc.events) if e]
        summary["warnings"] = [e["message"] for e in summary["events"]]
        summary["metrics"] = {m["name"]: compute_metric(m, data) for m in sc.metrics}
        checks = [m["passed"] for m in summary["metrics"].values() if "passed" in m]
        summary["passed"] = bool(res.status == "ok" and all(checks))
        summary["plots"] = make_plots(sc.plots, data, out) if len(data["time"]) > 1 else []
    except ScenarioError as e:
        summary["metrics_error"] = str(e)
        summary["passed"] = False
