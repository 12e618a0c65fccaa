"""The compliant case against the no-slip case (monolithic): ``python -m bench.compliant_case``.

For each stability case (plane, incline, obstacle, two hills at their defaults, and the
two hills with ``t_end = 2.7`` s, past the compliant robot's lift-off) runs
``wmr-cases run wmr3-stability-KEY`` with ``model=noslip`` and ``model=compliant`` in
this one process, alternating, ``--repeat`` times (default 3), and reports the ratio of
the median integration loops (the summaries' ``wall_s``: the solver loop without the
plots and files) and the median CPU time of each whole case. On the two hills the
no-slip case stops at 2.3 s at its lift-off event; the compliant case runs on.

Writes ``bench/out/compliant_case.json`` and its table in ``docs/performance.md``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

from bench import report
from wmr_apps.cases.runner import run_case

OUT = Path(__file__).resolve().parent / "out"
#: (label, case, overrides common to both models)
CASES = (("plane", "wmr3-stability-plane", {}),
         ("incline", "wmr3-stability-incline", {}),
         ("obstacle", "wmr3-stability-obstacle", {}),
         ("uneven", "wmr3-stability-uneven", {}),
         ("uneven to 2.7 s", "wmr3-stability-uneven", {"t_end": "2.7"}))


def _once(case: str, over: dict, model: str, out: Path) -> tuple[float, float, dict]:
    c0 = time.process_time()
    s = run_case(case, out, {**over, "model": model})
    return float(s["wall_s"]), time.process_time() - c0, s


def measure(repeat: int) -> dict:
    """The ratios of every case (module doc)."""
    res: dict = {"repeat": repeat, "cases": {}}
    with tempfile.TemporaryDirectory() as tmp:
        for label, case, over in CASES:
            runs: dict[str, list] = {"noslip": [], "compliant": []}
            for k in range(repeat):
                for model in ("noslip", "compliant"):
                    runs[model].append(_once(case, over, model,
                                             Path(tmp) / f"{label}-{model}-{k}"))
            med = {m: (statistics.median(r[0] for r in v), statistics.median(r[1] for r in v))
                   for m, v in runs.items()}  # fmt: skip
            last = {m: v[-1][2] for m, v in runs.items()}
            res["cases"][label] = {
                "loop_ratio_compliant_to_noslip": med["compliant"][0] / med["noslip"][0],
                "case_cpu_ratio_compliant_to_noslip": med["compliant"][1] / med["noslip"][1],
                "noslip_loop_s": med["noslip"][0], "compliant_loop_s": med["compliant"][0],
                "noslip_t_end_s": last["noslip"].get("t_end_reached_s",
                                                     last["noslip"].get("t_end_s")),
                "compliant_liftoff_time_s": last["compliant"].get("liftoff_time_s"),
            }  # fmt: skip
            print(label, json.dumps(res["cases"][label]))
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="runs of each model per case")
    a = ap.parse_args()
    if a.repeat < 1:
        ap.error("--repeat must be >= 1")
    res = measure(a.repeat)
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "compliant_case.json").write_text(json.dumps(res, indent=2))
    report.write("compliant_case", res)


if __name__ == "__main__":
    main()
