"""The whole robot as one FMU: wall time of ``Omni3Flat.fmu`` against our master.

    python -m bench.container [--stop 1.0] [--rounds 2]

The same 1 s of the circle (``wmr_apps/systems/omni3_flat.py``, h = 0.25 ms, 4000
steps) three ways, each timed around the run only (FMU loading included, the
interpreter start not), each in a fresh process, in alternating rounds:

- ``container_fmpy``: ``fmpy.simulate_fmu`` on ``build/fmus/Omni3Flat.fmu``
  (the container's C runtime calls the eight pythonfmu FMUs);
- ``master_direct``: our master on the same system with the container's
  exchange (Jacobi, ``exchange="direct"``, ``init_passes=2``);
- ``master_default``: our master with the system's default consistent
  exchange (loops solved at every communication point).

Prints the times and the ratios to ``master_direct`` (one run on one
machine: compare ratios, not seconds). Needs ``make fmus``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

from bench import report

ROOT = Path(__file__).resolve().parents[1]

_CONTAINER = """
import json, os, sys, time
from fmpy import simulate_fmu
t0 = time.perf_counter()
simulate_fmu(sys.argv[1], stop_time=float(sys.argv[2]), output_interval=2.5e-4,
             output=["x", "y", "psi", "F_t[1]", "xi"])
print(json.dumps(time.perf_counter() - t0)); sys.stdout.flush(); os._exit(0)
"""

_MASTER = """
import json, os, sys, time, warnings
from pathlib import Path
from cosim import simulate
from wmr_apps.systems import omni3_flat as m
s = m.omni3_flat_system(Path(sys.argv[1]))
opts = json.loads(sys.argv[3])
warnings.simplefilter("ignore")
t0 = time.perf_counter()
simulate(s, stop_time=float(sys.argv[2]), keep_in_memory=True, algorithm_options=opts,
         record=["OmniPlatform.x", "OmniPlatform.y", "OmniPlatform.psi", "WheelTraction1.F_t",
                 "StabilityMonitor.xi"])
print(json.dumps(time.perf_counter() - t0)); sys.stdout.flush(); os._exit(0)
"""


def _timed(code: str, *args: str) -> float:
    proc = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=1800)
    if proc.returncode != 0:
        raise RuntimeError(proc.stdout + proc.stderr)
    return float(proc.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=1.0)
    ap.add_argument("--rounds", type=int, default=2)
    a = ap.parse_args(argv)
    fmus = ROOT / "build" / "fmus"
    runs = {
        "container_fmpy": lambda: _timed(_CONTAINER, str(fmus / "Omni3Flat.fmu"), repr(a.stop)),
        "master_direct": lambda: _timed(_MASTER, str(fmus), repr(a.stop),
                                        json.dumps({"exchange": "direct", "init_passes": 2})),
        "master_default": lambda: _timed(_MASTER, str(fmus), repr(a.stop), "{}"),
    }
    times: dict[str, list[float]] = {k: [] for k in runs}
    for r in range(a.rounds):
        order = list(runs) if r % 2 == 0 else list(reversed(runs))
        for k in order:
            times[k].append(runs[k]())
    base = min(times["master_direct"])
    out = {k: {"s": v, "ratio_to_master_direct": min(v) / base} for k, v in times.items()}
    print(json.dumps(out, indent=2))
    (report.OUT / "container.json").write_text(json.dumps(out, indent=2) + "\n")
    report.write("container", out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
