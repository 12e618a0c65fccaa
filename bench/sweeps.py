"""Sweep engine speed-up: ``python -m bench.sweeps`` (also part of ``python -m bench``).

The same 8-run sweep (the omni circle case ``omni-circle-model-based``, a
quarter revolution, mu_peak 0.8 -> 0.1 in 8 steps; each run is ``wmr-cases
run`` into its own folder, plots included) on a process pool of 1 and of 2
processes and on a 2-worker Dask LocalCluster (cluster start included), in
``--rounds`` rounds with the order reversed every other round so that a load
that drifts during the bench biases no executor. Speed-ups are ratios of wall
times within one round, against the 1-process pool (the same spawn and
import costs per worker); ``run_wall_sum_s`` and ``run_cpu_sum_s`` (the
runs' own wall and CPU times added up) show how much of the wall time the
runs spent waiting for a CPU shared with other work.
The load average before and after is recorded: on a shared machine the
ratios are lower than on an idle one. Writes ``bench/out/sweeps.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import tempfile
import time
from pathlib import Path

from bench import report
from wmr_apps.cases.sweep import CaseModel
from wmr_sweep import DaskExecutor, ProcessExecutor, grid, run_sweep

OUT = Path(__file__).resolve().parent / "out"
MUS = [0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1]


def _timed(executor, runs, revolutions: float) -> dict:
    model = CaseModel("omni-circle-model-based", {"revolutions": repr(revolutions)})
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        res = run_sweep(model, runs, d, executor=executor, progress=False)
        wall = time.perf_counter() - t0
    bad = [r["error"] for r in res.rows if r["status"] != "ok"]
    if bad:
        raise RuntimeError(f"bench sweep had failed runs: {bad}")
    return {"wall_s": wall, "run_wall_sum_s": sum(r["wall_time_s"] for r in res.rows),
            "run_cpu_sum_s": sum(r["cpu_time_s"] for r in res.rows),
            "metrics": [r["max_radial_error_m"] for r in res.rows]}


def run(revolutions: float = 0.25, rounds: int = 2) -> dict:
    runs = grid({"mu_peak": MUS})
    makers = {"pool_1": lambda: ProcessExecutor(1), "pool_2": lambda: ProcessExecutor(2),
              "dask_local_2": lambda: DaskExecutor(local=True, workers=2)}
    res: dict = {"runs": len(runs), "case": "omni-circle-model-based",
                 "revolutions": revolutions, "cpus": len(os.sched_getaffinity(0)),
                 "loadavg_before": os.getloadavg(), "rounds": []}
    metrics = []
    for k in range(rounds):
        order = list(makers) if k % 2 == 0 else list(reversed(makers))
        rnd = {name: _timed(makers[name](), runs, revolutions) for name in order}
        metrics += [r.pop("metrics") for r in rnd.values()]
        rnd["speedup_vs_pool_1"] = {n: rnd["pool_1"]["wall_s"] / rnd[n]["wall_s"]
                                    for n in ("pool_2", "dask_local_2")}
        rnd["loadavg_after"] = os.getloadavg()
        res["rounds"].append(rnd)
    res["speedup_vs_pool_1_mean"] = {
        n: statistics.fmean(r["speedup_vs_pool_1"][n] for r in res["rounds"])
        for n in ("pool_2", "dask_local_2")}
    res["same_metrics_on_every_executor"] = all(m == metrics[0] for m in metrics)
    return res


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.sweeps")
    ap.add_argument("--revolutions", type=float, default=0.25,
                    help="length of each run (default a quarter circle, about 2 s CPU)")
    ap.add_argument("--rounds", type=int, default=2)
    args = ap.parse_args(argv)
    res = run(args.revolutions, args.rounds)
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "sweeps.json").write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))
    report.write("sweeps", res)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
