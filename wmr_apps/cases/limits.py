"""Physical ranges of the ``wmr-cases`` parameters, checked before a case runs.

:func:`check_params` is called by :func:`wmr_apps.cases.coerce_params`, so
every case's parameters pass through it: every number must be finite, and
the parameters named in :data:`RANGES` (by name, for every case that has
them; :data:`CASE_RANGES` overrides a name for one case) must lie in their
range. A violation raises :class:`ValueError` naming the case, the key, the
value and the allowed range, and ``wmr-cases`` exits with status 2 before
anything runs. The library's own checks (``PlatformInertia``, ``TorusWheel``,
...) still apply inside the run; these ranges catch the meaningless values
early (a negative friction coefficient, a zero mass, a one-point output grid).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Range:
    """``gt < x``, ``ge <= x``, ``x < lt``, ``x <= le`` (None: no bound); ``integer``."""

    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    integer: bool = False

    def violated(self, x: float) -> bool:
        return ((self.gt is not None and not x > self.gt)
                or (self.ge is not None and not x >= self.ge)
                or (self.lt is not None and not x < self.lt)
                or (self.le is not None and not x <= self.le))

    def __str__(self) -> str:
        parts = []
        if self.gt is not None:
            parts.append(f"> {self.gt:g}")
        if self.ge is not None:
            parts.append(f">= {self.ge:g}")
        if self.lt is not None:
            parts.append(f"< {self.lt:g}")
        if self.le is not None:
            parts.append(f"<= {self.le:g}")
        return (" and ".join(parts) or "finite") + (" (an integer)" if self.integer else "")


POSITIVE = Range(gt=0.0)
NONNEGATIVE = Range(ge=0.0)
FRACTION = Range(ge=0.0, le=1.0)
HALF_PI = math.pi / 2

#: parameter name -> range, for every case that has the parameter
RANGES: dict[str, Range] = {
    # omni robot (lecture 1): inertia, load transfer, gains, adhesion, reference
    "M_p": POSITIVE, "I_p": POSITIVE, "I_w": POSITIVE, "h_com": NONNEGATIVE,
    "Kp": NONNEGATIVE, "Kv": NONNEGATIVE, "Ki": NONNEGATIVE, "tau_max": POSITIVE,
    "mu_peak": POSITIVE, "slip_peak": Range(gt=0.0, le=1.0), "slide_ratio": FRACTION,
    "v_eps": POSITIVE, "speed": POSITIVE, "radius": POSITIVE, "revolutions": POSITIVE,
    "mu_peaks": POSITIVE, "workers": Range(ge=1, integer=True),
    # torus wheel (lecture 2)
    "r1": POSITIVE, "r2": POSITIVE, "mass": POSITIVE, "degree": Range(ge=1, le=5, integer=True),
    "tilt0": Range(gt=-HALF_PI, lt=HALF_PI), "max_tilt": Range(gt=0.0, le=HALF_PI),
    "max_wheel_tilt": Range(gt=0.0, lt=HALF_PI),
    "rtol": Range(gt=0.0, lt=1.0), "patch_size": POSITIVE, "start_u": FRACTION,
    "start_v": FRACTION, "amplitude": NONNEGATIVE, "speed0": Range(),
    # three-wheeled robot (lecture 3): friction, terrain shape, stabilisation
    "mu": NONNEGATIVE, "k_stab": NONNEGATIVE, "slope_rad": Range(gt=-HALF_PI, lt=HALF_PI),
    "bump_height": NONNEGATIVE,
    # every case: time span, output grid, random seed
    "t_end": POSITIVE, "n_out": Range(ge=2, integer=True), "seed": Range(ge=0, integer=True),
}
#: case name -> {parameter: range} replacing :data:`RANGES` for that case
CASE_RANGES: dict[str, dict[str, Range]] = {
    "omni-curve-stability": {"t_end": NONNEGATIVE},  # 0 = one lap of the figure eight
}
# the studies (cases/studies.py): workers 0 = the usable CPUs; sweep execution settings
_STUDY = {"workers": Range(ge=0, integer=True), "retries": Range(ge=0, integer=True),
          "timeout_s": NONNEGATIVE, "samples": Range(ge=1, integer=True),
          "mu_min": POSITIVE, "mu_max": POSITIVE, "slip_min": Range(gt=0.0, le=1.0),
          "slip_max": Range(gt=0.0, le=1.0), "roughnesses": NONNEGATIVE,
          "wavelength_min": POSITIVE}
CASE_RANGES.update({"wmr3-tipover-map": _STUDY, "omni-mu-montecarlo": _STUDY,
                    "wmr3-tipover-point": {"roughness": NONNEGATIVE,
                                           "wavelength_min": POSITIVE}})
#: parameter name -> (environment variable, default cap, what grows with it): sizes refused
#: before the run, because memory or time grow with them (n_out = 1e9 or t_end = 1e9 grew
#: to gigabytes in seconds); the environment variable raises the cap
CAPS: dict[str, tuple[str, float, str]] = {
    "n_out": ("WMR_MAX_N_OUT", 1_000_000, "output samples kept in memory"),
    "t_end": ("WMR_MAX_T_END", 3600.0, "simulated seconds (the solver keeps its steps)"),
    "revolutions": ("WMR_MAX_REVOLUTIONS", 1000.0, "laps simulated"),
    "samples": ("WMR_MAX_RUNS", 100_000, "runs of the sweep design"),
    "mu_peaks": ("WMR_MAX_RUNS", 100_000, "runs of the sweep"),
}


def cap(key: str) -> float:
    """The cap of :data:`CAPS` ``key``, from its environment variable when set."""
    import os

    env, default, _ = CAPS[key]
    text = os.environ.get(env, "").strip()
    if not text:
        return float(default)
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"environment variable {env}={text[:50]!r} is not a number") from None
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"environment variable {env}={text[:50]!r} must be a number > 0")
    return value


def _check_cap(case: str, key: str, value: Any) -> None:
    if key not in CAPS:
        return
    env, _, what = CAPS[key]
    size = len(value) if isinstance(value, list | tuple) else value
    if isinstance(size, bool) or not isinstance(size, int | float) or not math.isfinite(size):
        return
    limit = cap(key)
    if size > limit:
        shown = f"{len(value)} values" if isinstance(value, list | tuple) else f"{value!r}"
        raise ValueError(f"case {case!r}: {key} = {shown} is more than the limit {limit:g} "
                         f"of {what}; set the environment variable {env} to raise it")


#: parameter name -> allowed values (strings)
CHOICES: dict[str, tuple[str, ...]] = {
    "controller": ("pid", "computed_torque", "lqr"),
    "start": ("rest", "on_reference"),  # omni circle sweeps (omni_cases.STARTS)
    "model": ("noslip", "compliant"),  # wmr3 stability cases (wmr3_compliant_case.MODELS)
}


def _check_number(case: str, key: str, x: Any, rng: Range | None) -> None:
    if isinstance(x, bool) or not isinstance(x, int | float):
        return
    if not math.isfinite(x):
        raise ValueError(f"case {case!r}: {key} = {x!r} is not finite")
    if rng is None:
        return
    if rng.integer and float(x) != int(x):
        raise ValueError(f"case {case!r}: {key} = {x!r} must be an integer")
    if rng.violated(float(x)):
        raise ValueError(f"case {case!r}: {key} = {x!r} is out of range; it must be {rng}")


def check_params(case: str, params: Mapping[str, Any]) -> None:
    """Raise :class:`ValueError` for the first parameter outside its range (module doc)."""
    overrides = CASE_RANGES.get(case, {})
    for key, value in params.items():
        rng = overrides.get(key, RANGES.get(key))
        if key in CHOICES and isinstance(value, str) and value not in CHOICES[key]:
            raise ValueError(f"case {case!r}: {key} = {value!r}; use one of "
                             f"{', '.join(CHOICES[key])}")
        _check_cap(case, key, value)
        values = value if isinstance(value, list | tuple) else [value]
        if isinstance(value, list | tuple) and not value and key in RANGES:
            raise ValueError(f"case {case!r}: {key} is empty")
        for x in values:
            _check_number(case, key, x, rng)
