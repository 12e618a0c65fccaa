"""Scenario sweeps on the generic sweep engine (:mod:`wmr_sweep`).

A scenario's ``[sweep]`` table is a :func:`wmr_sweep.design.from_spec` design
over ``instance.variable`` parameters::

    [sweep]                          # the original form: every value on all names
    parameters = ["WheelTraction1.mu_peak", "WheelTraction2.mu_peak"]
    values = [0.8, 0.4, 0.08]

    [sweep]                          # a grid (or list = [...], or random + samples + seed)
    grid = {"WheelTraction1.mu_peak" = [0.8, 0.2], "Trajectory.speed" = [0.5, 0.75]}
    tie = {"WheelTraction1.mu_peak" = ["WheelTraction2.mu_peak", "WheelTraction3.mu_peak"]}

:func:`run_scenario_sweep` runs them (``wmr-cosim run`` of a scenario with a
``[sweep]``). Each run is :func:`cosim.scenario.run_scenario` into ``OUT/runs/<run_id>/``
(results.csv, summary.json, plots); a run whose co-simulation fails is a
failed row with the master's message. The table ``OUT/sweep.parquet`` (or
``.csv``) has the parameters, status, error, the scenario's metrics and
``passed``; ``OUT/sweep_summary.json`` lists the runs as before.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from wmr_sweep import ProcessExecutor, SerialExecutor, SweepError, run_sweep

from .errors import CosimError, ScenarioError
from .overrides import apply_overrides
from .recording import write_summary
from .safefiles import temp_scope
from .scenario import Scenario, design_of, run_scenario
from .ssp import read_ssp


@dataclass(frozen=True)
class ScenarioModel:
    """Sweep model: one scenario run with the designed parameters (picklable)."""

    scenario: Scenario
    options: dict[str, Any] = field(default_factory=dict)

    def __call__(self, params: dict[str, Any], run_dir: Path) -> dict[str, Any]:
        kw = dict(self.options)
        kw["parameters"] = {**(kw.get("parameters") or {}), **params}
        res = run_scenario(self.scenario, run_dir, **kw)
        out = {n: m["value"] for n, m in res.summary.get("metrics", {}).items()}
        out["passed"] = res.summary.get("passed")
        out["error_kind"] = res.summary.get("error_kind")
        if res.status == "interrupted":
            raise KeyboardInterrupt
        if res.status != "ok":
            exc = CosimError(res.error or "run failed")
            exc.metrics = out  # type: ignore[attr-defined] - kept in the failed row
            raise exc
        return out


def _check_names(sc: Scenario, params: dict[str, Any]) -> None:
    """Every designed name is a system parameter or an instance's variable of the
    scenario's system (checked once, before any run)."""
    with temp_scope():
        system = read_ssp(sc.ssp)
        try:
            apply_overrides(system, {**sc.parameters, **params}, {})
        except ScenarioError as e:
            raise ScenarioError(f"scenario {sc.source or sc.name}: [sweep] parameters: {e}") \
                from None


def run_scenario_sweep(sc: Scenario, out_dir: str | Path, *, workers: int | None = None,
                       executor: Any = None, timeout_s: float | None = None,
                       resume: bool = False, rerun_failed: bool = False,
                       table_format: str = "auto", progress: bool = True,
                       overwrite: bool = False,
                       **kw: Any) -> dict[str, Any]:
    """Run the sweep of ``sc``; ``kw`` are :func:`run_scenario` options for every run.

    ``executor`` (a :mod:`wmr_sweep.executors` instance) wins over ``workers``
    (a local process pool of that many processes; 1 = serial in this process).
    ``overwrite``: replace the table of an earlier sweep in ``out_dir`` (refused
    without it or ``resume``).
    """
    runs = design_of(sc.sweep)
    _check_names(sc, runs[0].all_params)
    if executor is None:
        if workers is not None and int(workers) < 1:
            raise ScenarioError(f"sweep workers must be >= 1, got {workers}")
        executor = (SerialExecutor() if workers == 1 or len(runs) == 1 else
                    ProcessExecutor(workers))
    kw["progress"] = False  # one bar for the sweep, none per run
    try:
        res = run_sweep(ScenarioModel(sc, kw), runs, out_dir, executor=executor,
                        timeout_s=timeout_s, resume=resume, rerun_failed=rerun_failed,
                        overwrite=overwrite,
                        progress=progress, table_format=table_format, description=sc.name,
                        context={"scenario": sc.name, "ssp": str(sc.ssp), "options": kw})
    except (SweepError, ValueError) as exc:
        raise ScenarioError(str(exc)) from exc
    names = list(dict.fromkeys(k for r in runs for k in r.params))
    rows = [{"run_id": r["run_id"], "params": {k: r.get(k) for k in names},
             "value": r.get(names[0]), "status": r["status"], "error": r["error"],
             "error_kind": r.get("error_kind"),
             "passed": r.get("passed"), "results_path": r["results_path"],
             "metrics": {k: v for k, v in r.items() if k not in names and k not in
                         ("run_id", "status", "error", "attempts", "wall_time_s", "cpu_time_s",
                          "results_path", "passed", "error_kind")}}
            for r in res.rows]
    summary = {"scenario": sc.name, "parameters": names,
               "executor": getattr(executor, "name", "?"),
               "workers": getattr(executor, "workers", None), "table": res.table.name,
               "skipped": res.n_skipped, "runs": rows,
               "passed": all(r["status"] == "ok" and r["passed"] is not False for r in rows)}
    write_summary(Path(out_dir) / "sweep_summary.json", summary)
    return summary

