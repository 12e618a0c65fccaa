"""A cheap model with fault injection, to test and demonstrate the engine (no robot, no FMI).

:func:`toy_model` computes closed-form metrics of a damped oscillator
``x'' + 2 zeta w x' + w^2 x = 0``, x(0) = 1, x'(0) = 0 (``w``, ``zeta``
parameters) plus a seeded random draw (``seed``), and on request misbehaves:

- ``fail = true``: raises ``ValueError``;
- ``crash_marker = PATH``: the first time (PATH does not exist yet) it creates
  PATH and kills its own process with SIGKILL (a worker dying mid-run);
  ``crash_always = true`` kills it every time;
- ``sleep_s``: busy-waits in small sleeps first (for timeouts and speed-up
  measurements);
- ``spin_s``: burns CPU in Python for that long (a CPU-bound run);
- ``interrupt = true``: raises ``KeyboardInterrupt`` (a user stopping the sweep).
"""

from __future__ import annotations

import math
import os
import signal
import time
from pathlib import Path
from typing import Any

import numpy as np


def toy_model(params: dict[str, Any], run_dir: Path) -> dict[str, Any]:
    w = float(params.get("w", 1.0))
    zeta = float(params.get("zeta", 0.1))
    if params.get("interrupt"):
        raise KeyboardInterrupt
    if params.get("fail"):
        raise ValueError(f"toy model asked to fail (w = {w})")
    marker = params.get("crash_marker")
    if marker and (params.get("crash_always") or not Path(marker).exists()):
        Path(marker).touch()
        os.kill(os.getpid(), signal.SIGKILL)
    t_end = time.perf_counter() + float(params.get("sleep_s", 0.0))
    while time.perf_counter() < t_end:
        time.sleep(0.01)
    t_spin = time.perf_counter() + float(params.get("spin_s", 0.0))
    acc = 0.0
    while time.perf_counter() < t_spin:
        acc += sum(math.sin(k) for k in range(1000))
    rng = np.random.default_rng(int(params.get("seed", 0)))
    wd = w * math.sqrt(max(1.0 - zeta * zeta, 0.0))
    (run_dir / "toy.txt").write_text(f"w={w} zeta={zeta}\n")
    return {"decay_time_s": 1.0 / (zeta * w) if zeta > 0 else None,
            "damped_frequency": wd, "noise": float(rng.normal()), "pid": os.getpid()}
