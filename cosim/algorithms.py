"""Master algorithms: a registry of co-simulation schemes with one call-order contract.

Contract (every scheme; compare libcosim ``algorithm.hpp``, scipy ``OdeSolver``)
--------------------------------------------------------------------------------
Time is integer ticks: ``t = t0 + n * tick`` (never ``t += h``). The driver
(:func:`cosim.run.simulate`) does::

    alg = METHODS[name](**options)            # unknown options raise ScenarioError
    tick = alg.setup(coupling, h, t_stop)     # once, after fmi2ExitInitializationMode
    alg.initialize(coupling)                  # the initial exchange at t0
    n = 0
    while n < n_end:
        n = alg.advance(coupling, n)          # returns the new tick count (> n)
        record(t0 + n * tick)

Before ``advance(cs, n)`` the coupled system is *consistent at t_n*: every
connected input holds ``factor * source + offset``, feedthrough outputs were
re-read after their inputs were set, algebraic loops are solved. ``advance``
calls ``fmi2DoStep`` on the instances due at ``t_n`` in a scheme-specific
order and leaves the system consistent at the returned tick (it ends with
``cs.exchange()``). ``cs.time`` holds the current communication point for
error messages.

Schemes
-------
``jacobi``
    All due instances step from t_n with the inputs held at t_n (zero-order
    hold), then one exchange at t_{n+1}. ``exchange="direct"`` reproduces
    libcosim 0.11 / FMPy's SSP loop: the initial and every later exchange
    read all outputs once and then write all inputs, so a feedthrough output
    is read before its new inputs arrive (it lags one step, loops are not
    iterated, and at t0 it shows the value computed from the start inputs).
    ``init_passes=k`` (direct exchange only) repeats the initial read/write
    pass k times at t0, so feedthrough chains up to k deep carry their t0
    values into the first step. libcosim iterates get/set during
    initialization: with FMUs whose outputs follow their inputs there (ours)
    it matches ``init_passes >= 2`` to rounding on omni3_flat; with
    ``init_passes=1`` the whole run lags it by one step (bench/).
``gauss-seidel``
    Instances step one after another in the order of a topological sort of the
    instance graph (an edge A->B for every connection of an output of A to an
    input of B); each instance's inputs are recomputed from the newest outputs
    just before its step. Cycles of that graph (strongly connected components)
    keep the declaration order of their instances, unless ``order=[...]`` is
    given. Ends with a full exchange.
``adaptive``
    Step doubling with rollback: from a saved FMU state (fmi2GetFMUstate), one
    step of ``m`` ticks and two of ``m/2`` are taken with the base scheme
    (``base="jacobi"`` or ``"gauss-seidel"``); the scaled difference of the
    continuous Real outputs ``err = max |y_2 - y_1| / (atol + rtol |y_2|)``
    accepts the finer result when ``err <= 1``; otherwise the state is restored
    and ``m`` halves. ``m`` doubles after an error below 1/8 (first-order
    local error ~ m^2, so doubling multiplies it by about 4). Step sizes are
    powers of two times ``tick = h / 2**levels``; needs canGetAndSetFMUstate.

Multi-rate: an instance with ``step_multiple = k`` steps only at ticks
``n % k == 0`` with ``h_i = min(k, n_end - n) * h``. Its outputs are not read
while its step runs ahead of the macro time: they keep the value of its last
finished communication point until the macro time reaches the end of its step
(causal hold; fixed-step schemes only, the adaptive scheme steps every
instance every step).
"""

from __future__ import annotations

import math
import warnings
from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np

from .errors import CosimError, CosimWarning, ScenarioError, StepSizeError
from .host import Slave
from .master import Coupling


class Algorithm(ABC):
    """Base class of a scheme (see the module docstring for the contract)."""

    name: ClassVar[str]
    options: ClassVar[dict[str, Any]] = {}

    def __init__(self, **options: Any) -> None:
        unknown = set(options) - set(self.options)
        if unknown:
            raise ScenarioError(f"algorithm {self.name!r} has no option(s) {sorted(unknown)}; "
                                f"known: {sorted(self.options)}")
        self.opts = {**self.options, **options}
        self.stats: dict[str, Any] = {}

    def setup(self, cs: Coupling, h: float, t_stop: float) -> float:
        """Prepare for ``cs``; return the tick length (s)."""
        self.cs = cs
        self.h = float(h)
        self.n_end = _ticks(t_stop - cs.t0, self.h, "stop time - start time", "step size")
        return self.h

    def initialize(self, cs: Coupling) -> None:
        """The initial exchange at t0 (default: consistent, loops solved)."""
        cs.exchange()

    @abstractmethod
    def advance(self, cs: Coupling, n: int) -> int:
        """Advance from tick ``n``; return the new tick (contract in module docstring)."""


def _ticks(span: float, tick: float, what: str, unit: str) -> int:
    if not (tick > 0 and math.isfinite(tick)):
        raise ScenarioError(f"{unit} must be > 0, got {tick}")
    n = round(span / tick)
    if n < 1 or abs(n * tick - span) > 1e-9 * max(abs(span), tick):
        raise ScenarioError(f"{what} = {span:.12g} s is not a positive whole multiple of the "
                            f"{unit} {tick:.12g} s")
    return n


class FixedStep(Algorithm):
    """Shared multi-rate bookkeeping of the fixed-step schemes."""

    def due(self, cs: Coupling, n: int) -> list[tuple[Slave, int]]:
        if not self.multi:  # single rate: every instance, one macro step
            return self.every
        out = []
        for s in self.order:
            k = s.step_multiple
            if n % k == 0:
                out.append((s, min(k, self.n_end - n)))
        return out

    def mark_busy(self, n_new: int) -> None:
        """Instances whose step ends after tick ``n_new`` hold their outputs."""
        for s in self.multi:
            k = s.step_multiple
            s.busy = n_new % k != 0 and n_new < self.n_end


class Jacobi(FixedStep):
    """Parallel (Jacobi) fixed-step scheme."""

    name = "jacobi"
    options = {"exchange": "consistent", "init_passes": 1}

    def setup(self, cs: Coupling, h: float, t_stop: float) -> float:
        tick = super().setup(cs, h, t_stop)
        if self.opts["exchange"] not in ("consistent", "direct"):
            raise ScenarioError("jacobi option exchange must be 'consistent' or 'direct'")
        if int(self.opts["init_passes"]) < 1:
            raise ScenarioError("jacobi option init_passes must be >= 1")
        self.direct = self.opts["exchange"] == "direct"
        self.order = list(cs.slaves.values())
        self.multi = [s for s in self.order if s.step_multiple > 1]
        self.every = [(s, 1) for s in self.order]
        return tick

    def initialize(self, cs: Coupling) -> None:
        for _ in range(int(self.opts["init_passes"]) if self.direct else 1):
            cs.exchange(direct=self.direct)

    def advance(self, cs: Coupling, n: int) -> int:
        t = cs.t0 + n * self.h
        cs.time = t
        for s, k in self.due(cs, n):
            cs.do_step(s, t, k * self.h)
        cs.time = cs.t0 + (n + 1) * self.h
        if self.multi:
            self.mark_busy(n + 1)
        cs.exchange(direct=self.direct)
        return n + 1


def gauss_seidel_order(cs: Coupling, order: list[str] | None = None) -> list[Slave]:
    """Instances in Gauss-Seidel order (:mod:`cosim.plan`), or in ``order`` (checked)."""
    names = list(cs.slaves)
    if order is not None:
        if sorted(order) != sorted(names):
            raise ScenarioError(f"gauss-seidel order {order} must list every instance {names}")
        return [cs.slaves[n] for n in order]
    return [cs.slaves[n] for n in cs.plan.gauss_seidel]


class GaussSeidel(FixedStep):
    """Sequential (Gauss-Seidel) fixed-step scheme."""

    name = "gauss-seidel"
    options = {"order": None}

    def setup(self, cs: Coupling, h: float, t_stop: float) -> float:
        tick = super().setup(cs, h, t_stop)
        self.order = gauss_seidel_order(cs, self.opts["order"])
        self.multi = [s for s in self.order if s.step_multiple > 1]
        self.every = [(s, 1) for s in self.order]
        self.stats["order"] = [s.name for s in self.order]
        return tick

    def advance(self, cs: Coupling, n: int) -> int:
        t = cs.t0 + n * self.h
        cs.time = t
        due = self.due(cs, n)
        for i, (s, k) in enumerate(due):
            if i > 0:
                cs.set_inputs([s])
            cs.do_step(s, t, k * self.h)
            if k == 1:
                cs.get_outputs([s])
        cs.time = cs.t0 + (n + 1) * self.h
        if self.multi:
            self.mark_busy(n + 1)
        cs.exchange()
        return n + 1


class Adaptive(Algorithm):
    """Step-doubling adaptive scheme with rollback (see module docstring)."""

    name = "adaptive"
    options = {"rtol": 1e-3, "atol": 1e-6, "levels": 10, "max_factor": 64, "base": "jacobi",
               "on_min_step": "warn"}

    def setup(self, cs: Coupling, h: float, t_stop: float) -> float:
        super().setup(cs, h, t_stop)
        o = self.opts
        bad = [s.name for s in cs.slaves.values() if not s.info.can_get_set_state]
        if bad:
            raise CosimError(f"adaptive stepping needs canGetAndSetFMUstate; {bad} lack it")
        bad = [s.name for s in cs.slaves.values() if not s.info.can_handle_variable_step]
        if bad:
            raise CosimError(f"adaptive stepping needs canHandleVariableCommunicationStepSize; "
                             f"{bad} lack it")
        if o["base"] not in ("jacobi", "gauss-seidel"):
            raise ScenarioError("adaptive option base must be 'jacobi' or 'gauss-seidel'")
        if o["on_min_step"] not in ("warn", "error"):
            raise ScenarioError("adaptive option on_min_step must be 'warn' or 'error'")
        levels = int(o["levels"])
        if levels < 1:
            raise ScenarioError("adaptive option levels must be >= 1")
        self.tick = self.h / 2**levels
        self.n_end = self.n_end * 2**levels
        self.m = 2**levels  # current step in ticks (starts at h)
        self.m_max = 2**levels * int(o["max_factor"])
        self.order = list(cs.slaves.values()) if o["base"] == "jacobi" \
            else gauss_seidel_order(cs)
        self.err_idx = cs.plan.continuous_outputs
        self.stats.update(accepted=0, rejected=0, min_step_forced=0, h_min=math.inf, h_max=0.0)
        return self.tick

    def _step(self, cs: Coupling, n: int, m: int) -> None:
        t = cs.t0 + n * self.tick
        h = m * self.tick
        cs.time = t
        if self.opts["base"] == "jacobi":
            for s in self.order:
                cs.do_step(s, t, h)
        else:
            for i, s in enumerate(self.order):
                if i > 0:
                    cs.set_inputs([s])
                cs.do_step(s, t, h)
                cs.get_outputs([s])
        cs.time = cs.t0 + (n + m) * self.tick
        cs.exchange()

    def advance(self, cs: Coupling, n: int) -> int:
        o = self.opts
        while True:
            m = min(self.m, self.n_end - n)
            saved = cs.save_state()
            try:
                if m < 2:
                    self._step(cs, n, m)
                    self.stats["min_step_forced"] += 1
                    if o["on_min_step"] == "error":
                        raise StepSizeError(f"step size reached its minimum {self.tick:.3g} s "
                                            f"at t = {cs.t0 + n * self.tick:.9g} s")
                    if self.stats["min_step_forced"] == 1:
                        warnings.warn("adaptive step at its minimum; accepting without an error "
                                      "estimate", CosimWarning, stacklevel=2)
                    err = 0.0
                else:
                    self._step(cs, n, m)
                    y1 = cs.v[self.err_idx].copy()
                    cs.restore_state(saved)
                    half = m // 2
                    self._step(cs, n, half)
                    self._step(cs, n + half, m - half)
                    y2 = cs.v[self.err_idx]
                    scale = o["atol"] + o["rtol"] * np.maximum(np.abs(y1), np.abs(y2))
                    err = float(np.max(np.abs(y2 - y1) / scale, initial=0.0))
                if err <= 1.0:
                    self.stats["accepted"] += 1
                    hs = m * self.tick
                    self.stats["h_min"] = min(self.stats["h_min"], hs)
                    self.stats["h_max"] = max(self.stats["h_max"], hs)
                    if err < 0.125 and self.m * 2 <= self.m_max:
                        self.m *= 2
                    return n + m
                self.stats["rejected"] += 1
                cs.restore_state(saved)
                self.m = max(1, m // 2)
            finally:
                cs.free_state(saved)


METHODS: dict[str, type[Algorithm]] = {a.name: a for a in (Jacobi, GaussSeidel, Adaptive)}


def get_algorithm(name: str, **options: Any) -> Algorithm:
    """Instantiate the registered scheme ``name`` with ``options``."""
    try:
        cls = METHODS[name]
    except KeyError:
        raise ScenarioError(f"unknown algorithm {name!r}; known: {sorted(METHODS)}") from None
    return cls(**options)
