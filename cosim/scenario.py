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

    [parameters]                               # "instance.variable" = value
    "Trajectory.shape" = 1

    [swap]                                     # instance = FMU path (relative to file)
    Controller = "../build/fmus/PIDController.fmu"

    [[metrics]]   # see cosim.metrics
    [[plots]]     # see cosim.metrics.make_plots

    [sweep]       # optional: a design (cosim.sweep), runs into OUT/runs/<id>/, OUT/sweep.parquet
    parameters = ["WheelTraction1.mu_peak", "WheelTraction2.mu_peak"]  # all set to the value
    values = [0.8, 0.4, 0.08]     # or grid = {...} / list = [...] / random = {...}

Command-line options (``--set``, ``--swap``, ``--algorithm``, ``--step``,
``--stop-time``) override the file. Paths in ``--swap`` are relative to the
current directory.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import ScenarioError
from .master import LoopOptions
from .metrics import compute_metric, make_plots
from .recording import read_results, write_summary
from .run import RunResult, simulate
from .ssp import read_ssp
from .system import System, Value

_SCENARIO_KEYS = {"name", "description", "ssp", "start_time", "stop_time", "step_size",
                  "algorithm", "algorithm_options", "record_every", "record", "loop"}
_TOP_KEYS = {"scenario", "parameters", "swap", "metrics", "plots", "sweep"}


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


def load_scenario(path: str | Path) -> Scenario:
    """Parse a scenario TOML file (see module docstring)."""
    p = Path(path)
    try:
        doc = tomllib.loads(p.read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise ScenarioError(f"{p}: {e}") from e
    unknown = set(doc) - _TOP_KEYS
    if unknown:
        raise ScenarioError(f"{p}: unknown table(s) {sorted(unknown)}; known {sorted(_TOP_KEYS)}")
    sc = doc.get("scenario", {})
    unknown = set(sc) - _SCENARIO_KEYS
    if unknown:
        raise ScenarioError(f"{p}: unknown [scenario] key(s) {sorted(unknown)}")
    if "ssp" not in sc:
        raise ScenarioError(f"{p}: [scenario] needs 'ssp'")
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
    )


def _check_sweep(p: Path, sw: dict[str, Any]) -> dict[str, Any]:
    if not sw:
        return {}
    from .sweep import design_of

    try:
        design_of(sw)
    except ScenarioError as e:
        raise ScenarioError(f"{p}: {e}") from e
    return dict(sw)


def run_sweep(sc: Scenario, out_dir: str | Path, **kw: Any) -> dict[str, Any]:
    """Run ``sc`` once per run of its ``[sweep]`` design on the sweep engine; see
    :func:`cosim.sweep.run_scenario_sweep` (executors, table ``out_dir/sweep.parquet``,
    runs in ``out_dir/runs/<run_id>/``, ``out_dir/sweep_summary.json``)."""
    from .sweep import run_scenario_sweep

    return run_scenario_sweep(sc, out_dir, **kw)


def parse_assignment(text: str, what: str) -> tuple[str, str]:
    key, sep, value = text.partition("=")
    if not sep or not key.strip():
        raise ScenarioError(f"{what} {text!r} is not of the form NAME=VALUE")
    return key.strip(), value.strip()


def parse_value(text: str) -> Value:
    """CLI value: int, float, true/false, else string."""
    low = text.lower()
    if low in ("true", "false"):
        return low == "true"
    for conv in (int, float):
        try:
            return conv(text)
        except ValueError:
            pass
    return text


def apply_overrides(system: System, parameters: dict[str, Value], swap: dict[str, Path]) -> None:
    """Swap FMUs and set ``instance.variable`` values on ``system``."""
    for inst, fmu in swap.items():
        if not Path(fmu).exists():
            raise ScenarioError(f"--swap {inst}: FMU {fmu} does not exist")
        system.swap(inst, fmu)
    for key, value in parameters.items():
        inst, _, var = key.partition(".")
        if not var:
            raise ScenarioError(f"parameter {key!r} is not of the form INSTANCE.VARIABLE")
        system.set_parameter(inst, var, value)


def run_scenario(sc: Scenario, out_dir: str | Path, *, parameters: dict[str, Value] | None = None,
                 swap: dict[str, Path] | None = None, algorithm: str | None = None,
                 step_size: float | None = None, stop_time: float | None = None,
                 algorithm_options: dict[str, Any] | None = None, progress: bool = False,
                 raise_on_error: bool = False, profile: bool = False) -> RunResult:
    """Run a scenario, then compute its metrics and plots into ``summary.json`` / PNGs."""
    out = Path(out_dir)
    system = read_ssp(sc.ssp)
    apply_overrides(system, {**sc.parameters, **(parameters or {})}, {**sc.swap, **(swap or {})})
    alg = algorithm or sc.algorithm
    opts = dict(algorithm_options if algorithm_options is not None else
                (sc.algorithm_options if alg in (None, sc.algorithm) else {}))
    res = simulate(system, out, stop_time=stop_time if stop_time is not None else sc.stop_time,
                   step_size=step_size if step_size is not None else sc.step_size,
                   start_time=sc.start_time, algorithm=alg, algorithm_options=opts,
                   record=sc.record, record_every=sc.record_every,
                   loop=LoopOptions(**sc.loop), progress=progress, profile=profile,
                   raise_on_error=raise_on_error)
    summary = res.summary
    summary["scenario"] = sc.name
    summary["description"] = sc.description
    if (out / "results.csv").exists() and (sc.metrics or sc.plots):
        data = read_results(out / "results.csv")
        try:
            summary["metrics"] = {m["name"]: compute_metric(m, data) for m in sc.metrics}
            checks = [m["passed"] for m in summary["metrics"].values() if "passed" in m]
            summary["passed"] = bool(res.status == "ok" and all(checks))
            summary["plots"] = make_plots(sc.plots, data, out) if len(data["time"]) > 1 else []
        except ScenarioError as e:
            summary["metrics_error"] = str(e)
            summary["passed"] = False
        write_summary(out / "summary.json", summary)
    return res
