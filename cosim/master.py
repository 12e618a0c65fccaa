"""Runtime of a co-simulation: loaded FMU instances, signal values, data exchange.

:class:`Coupling` loads the instances of a validated system (through the FMU
host :mod:`cosim.host`), binds the exchange plan (:mod:`cosim.plan`, pure
data) to them and offers the primitives the algorithms of
:mod:`cosim.algorithms` are written in. That interface, and nothing else, is
what a scheme may use (compare libcosim's ``algorithm``/``simulator`` split):

* ``t0``, ``time`` (the current communication point, for error messages);
* ``slaves``: instance name -> :class:`cosim.host.Slave` in declaration
  order (a scheme reads ``name``, ``step_multiple``, ``info`` and sets ``busy``);
* ``plan``: the :class:`cosim.plan.Plan` (``gauss_seidel``,
  ``continuous_outputs``);
* ``do_step(slave, t, h)``, ``get_outputs(slaves)``, ``set_inputs(slaves)``,
  ``exchange(direct)``;
* ``v`` (the signal values, read-only for a scheme) and
  ``save_state`` / ``restore_state`` / ``free_state``.

Speed: value references are resolved once; every instance gets one ctypes
buffer per (direction, type, group) and is read and written with one raw
``fmi2GetReal``/``fmi2SetReal`` call per group (the ctypes functions of fmpy's
``FMU2Slave``, called without fmpy's per-call list building). All signal
values live in one float64 array ``v``; a connection is one gather
``v[dst] = factor * v[src] + offset``.

- The initial exchange runs after ``fmi2ExitInitializationMode`` at ``t0``
  (FMI 2.0 allows setting continuous inputs and getting outputs there).
  FMUs whose initial outputs need inputs during initialization mode are not
  served by this.
- ``exchange(direct=True)`` is the plain scheme of libcosim and FMPy's SSP
  loop: read every output once, then write every input; feedthrough outputs
  then lag one step and loops are not iterated.
"""

from __future__ import annotations

import ctypes
import shutil
import time as _time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np

from .errors import AlgebraicLoopError, FMUError
from .host import Slave
from .host3 import make_slave
from .loops import LoopOptions, LoopStats
from .loops import solve as solve_loop
from .plan import Batch, LoopPlan, Op, Plan, make_plan
from .safefiles import make_temp_dir, safe_extract
from .system import ResolvedSystem
from .values import CTYPES, call_name, status_label

__all__ = ["Coupling", "LoopOptions", "Slave", "Timing"]


@dataclass
class Timing:
    """Accumulated wall time (s) in FMU calls, filled when profiling is on."""

    do_step: float = 0.0
    get_set: float = 0.0
    calls: int = 0


class _Group:
    """One batched get or set of same-typed variables of one instance.

    A Real group whose signals are one contiguous range of ``v`` (the plan's
    numbering makes the consistent exchange's groups so) hands that range of
    ``v`` to the FMU itself (``copy`` False); any other group goes through its
    own buffer, copied from or into ``v``.
    """

    __slots__ = ("slave", "comp", "type", "idx", "names", "n", "vr", "buf", "view", "fn", "call",
                 "copy")

    def __init__(self, slave: Slave, kind: str, type_: str, plan: Plan, idx: list[int],
                 v: np.ndarray) -> None:
        vars_ = [plan.vars[k][1] for k in idx]
        self.slave = slave
        self.comp = slave.comp
        self.type = type_
        self.idx = np.asarray(idx, dtype=np.intp)
        self.names = [v.name for v in vars_]
        self.n = len(vars_)
        self.vr = (ctypes.c_uint * self.n)(*[v.vr for v in vars_])
        contiguous = self.n > 0 and bool(np.all(np.diff(self.idx) == 1))
        self.copy = not (type_ == "Real" and contiguous)
        if self.copy:
            self.buf = (CTYPES[type_] * self.n)()
            self.view = np.ctypeslib.as_array(self.buf)
        else:  # the range v[idx[0]:idx[0] + n] itself (v is never reallocated)
            self.buf = (ctypes.c_double * self.n).from_address(
                v.ctypes.data + v.itemsize * int(self.idx[0]))
            self.view = v[int(self.idx[0]):int(self.idx[0]) + self.n]
        self.call = call_name(kind, type_)
        self.fn = slave.fn[self.call]


@dataclass
class _Ops:
    """A plan :class:`~cosim.plan.Op` bound to instances."""

    kind: str
    groups: list[_Group]
    dst: np.ndarray | None
    src: np.ndarray | None
    fac: np.ndarray | None
    off: np.ndarray | None
    loop: _Loop | None


@dataclass
class _Loop:
    """A plan :class:`~cosim.plan.LoopPlan` bound to instances, with its statistics."""

    u_idx: np.ndarray
    src_idx: np.ndarray
    fac: np.ndarray
    off: np.ndarray
    set_groups: list[_Group]
    ops: list[_Ops]
    stats: LoopStats
    #: the loop's output signals (checked for NaN/inf when the loop fails)
    outputs: np.ndarray
    #: the torn inputs are plain copies of their sources (no unit conversion)
    identity: bool = False
    #: ``u -> g(u)``: one evaluation of the loop (bound once, not per step)
    evaluate: Callable[[np.ndarray], np.ndarray] | None = None


class Coupling:
    """Loaded FMU instances of a :class:`ResolvedSystem` and their data exchange."""

    def __init__(self, resolved: ResolvedSystem, *, start_time: float, stop_time: float | None,
                 record: Sequence[str] | None = None, loop: LoopOptions | None = None,
                 profile: bool = False, logging_on: bool = False) -> None:
        self.resolved = resolved
        self.system = resolved.system
        self.t0 = float(start_time)
        self.loop_options = loop or LoopOptions()
        self.profile = profile
        self.timing = Timing()
        self.time = self.t0
        self.plan = make_plan(resolved, record)
        self._tmp = make_temp_dir("cosim-")
        self.slaves: dict[str, Slave] = {}
        self._loops: list[_Loop] = []
        #: while a failed loop is re-solved: the NaN/inf outputs seen (else None)
        self._seen_nonfinite: list[tuple[int, float]] | None = None
        try:
            self._load(stop_time, logging_on)
            self._bind()
        except BaseException:
            self.close()
            raise

    # ------------------------------------------------------------------ set-up
    def _load(self, stop_time: float | None, logging_on: bool) -> None:
        unzipped: dict[Path, str] = {}
        for inst in self.system.instances.values():
            info = self.resolved.infos[inst.name]
            if info.path not in unzipped:
                d = Path(self._tmp) / f"{len(unzipped)}_{info.model_identifier}"
                unzipped[info.path] = str(safe_extract(info.path, d, f"FMU {info.path}"))
            try:
                slave = make_slave(inst.name, info, unzipped[info.path], inst.step_multiple,
                                   logging_on)
            except Exception as e:  # noqa: BLE001
                raise FMUError(inst.name, "fmi2Instantiate", str(e)) from e
            self.slaves[inst.name] = slave
            slave.setup_experiment(self.t0, stop_time)
            for name, value in self.system.instance_values(inst.name).items():
                slave.set_value(info.variables[name], value)
        for slave in self.slaves.values():
            slave.enter_initialization(self.t0)
        for slave in self.slaves.values():
            slave.exit_initialization(self.t0)

    def _groups(self, kind: str, batches: list[Batch]) -> list[_Group]:
        return [_Group(self.slaves[inst], kind, t, self.plan, ks, self.v)
                for inst, t, ks in batches]

    def _bind_ops(self, ops: list[Op]) -> list[_Ops]:
        return [_Ops(op.kind, self._groups(op.kind, op.batches), op.dst,
                     op.src, op.fac, op.off,
                     self._bind_loop(op.loop) if op.loop is not None else None) for op in ops]

    def _bind_loop(self, lp: LoopPlan) -> _Loop:
        names = self.plan.names
        outs = [k for k in lp.members if self.plan.vars[k][1].causality == "output"]
        loop = _Loop(np.array(lp.torn, dtype=np.intp), lp.src, lp.fac, lp.off,
                     self._groups("set", lp.set_batches), self._bind_ops(lp.ops),
                     LoopStats([names[k] for k in lp.torn], [names[k] for k in lp.members]),
                     np.array(outs, dtype=np.intp))
        loop.identity = bool(np.all(loop.fac == 1.0) and np.all(loop.off == 0.0))
        loop.evaluate = partial(self._loop_eval, loop)
        self._loops.append(loop)
        return loop

    def _bind(self) -> None:
        plan = self.plan
        self.v = np.zeros(len(plan.names))
        self.c_dst, self.c_src, self.c_fac, self.c_off = plan.c_dst, plan.c_src, plan.c_fac, \
            plan.c_off
        self.c_identity = plan.identity
        self.source_of = {int(d): k for k, d in enumerate(plan.c_dst)}
        self.out_groups = {n: self._groups("get", plan.batches(plan.out_idx[n]))
                           for n in self.slaves}
        self.in_groups = {n: self._groups("set", plan.batches(plan.in_idx[n]))
                          for n in self.slaves}
        self.extra_groups = [g for n in self.slaves
                             for g in self._groups("get", plan.batches(plan.extra_idx[n]))]
        self.all_out_groups = [g for gs in self.out_groups.values() for g in gs]
        #: the outputs that depend on no connected input: the consistent exchange reads
        #: these first and each feedthrough output once, at its level of the plan
        fed = set(plan.feedthrough_outputs)
        self.state_out_groups = self._groups(
            "get", plan.batches(k for ks in plan.out_idx.values() for k in ks if k not in fed))
        self.all_in_groups = [g for gs in self.in_groups.values() for g in gs]
        self.check_idx = plan.check_idx
        self.record_idx = plan.record_idx
        self.ops = self._bind_ops(plan.ops)

    # ------------------------------------------------------------ plan views
    @property
    def loops(self) -> list[LoopStats]:
        """Each algebraic loop: torn inputs (``names``), ``members`` and solver counters."""
        return [lp.stats for lp in self._loops]

    @property
    def signal_names(self) -> list[str]:
        return self.plan.names

    @property
    def record_names(self) -> list[str]:
        return self.plan.record_names

    @property
    def feedthrough_outputs(self) -> list[int]:
        return self.plan.feedthrough_outputs

    # ------------------------------------------------------------ primitives
    def _get(self, g: _Group) -> None:
        if g.slave.busy:
            return
        self._call(g)
        if g.copy:
            self.v[g.idx] = g.view

    def _set(self, g: _Group) -> None:
        if g.copy:
            g.view[:] = self.v[g.idx]
        self._call(g)

    def _call(self, g: _Group) -> None:
        """The raw get/set call of ``g`` (timed when profiling); raises above warning."""
        s = self._timed_call(g) if self.profile else g.fn(g.comp, g.vr, g.n, g.buf)
        if s > 1:
            g.slave.check(g.call, s, self.time, ", ".join(g.names))

    def _timed_call(self, g: _Group) -> int:
        """The raw get/set call of ``g``, its wall time added to :attr:`timing` (profiling:
        only the C call is timed, so the master's own work counts as master overhead)."""
        t_a = _time.perf_counter()
        s = g.fn(g.comp, g.vr, g.n, g.buf)
        self.timing.get_set += _time.perf_counter() - t_a
        self.timing.calls += 1
        return s

    def do_step(self, slave: Slave, t: float, h: float) -> None:
        """``fmi2DoStep(t, h)`` on one instance; raises :class:`FMUError` on failure."""
        if self.profile:
            t_a = _time.perf_counter()
            s = slave.raw_do_step(slave.comp, t, h, 1)
            self.timing.do_step += _time.perf_counter() - t_a
            self.timing.calls += 1
        else:
            s = slave.raw_do_step(slave.comp, t, h, 1)
        if s > 1:
            raise slave.error("fmi2DoStep", f"returned status {s} ({status_label(s)}) "
                              f"for the step from t = {t:.9g} s with h = {h:.9g} s",
                              time=t, status=s)

    def get_outputs(self, slaves: Iterable[Slave] | None = None) -> None:
        """Read every output signal of ``slaves`` (default: all) into ``v``."""
        groups = self.all_out_groups if slaves is None else \
            [g for s in slaves for g in self.out_groups[s.name]]
        for g in groups:
            self._get(g)

    def set_inputs(self, slaves: Iterable[Slave] | None = None) -> None:
        """Compute the inputs of ``slaves`` from the connections and write them."""
        if slaves is None:
            self._gather_all()
            for g in self.all_in_groups:
                self._set(g)
            return
        for s in slaves:
            groups = self.in_groups[s.name]
            for g in groups:
                ks = [self.source_of[int(i)] for i in g.idx]
                self.v[g.idx] = self.c_fac[ks] * self.v[self.c_src[ks]] + self.c_off[ks]
            for g in groups:
                self._set(g)

    def _gather_all(self) -> None:
        if self.c_identity:
            self.v[self.c_dst] = self.v[self.c_src]
        else:
            self.v[self.c_dst] = self.c_fac * self.v[self.c_src] + self.c_off

    def exchange(self, direct: bool = False) -> None:
        """Make inputs and feedthrough outputs consistent at ``self.time``.

        Reads the outputs that depend on no connected input, then follows the
        plan (feedthrough chains in topological order, each feedthrough output
        read once at its level, algebraic loops iterated). ``direct=True``: read
        all outputs once and write all inputs (no feedthrough propagation).
        """
        if direct:
            self.get_outputs()
            self.set_inputs()
        else:
            for g in self.state_out_groups:
                self._get(g)
            self._run_ops(self.ops)
        self.check_finite()

    def check_finite(self) -> None:
        """Raise :class:`FMUError` naming the first non-finite output (NaN/inf)."""
        vals = self.v[self.check_idx]
        if not np.isfinite(vals.sum()):
            bad = int(self.check_idx[np.flatnonzero(~np.isfinite(vals))[0]])
            inst, var = self.plan.vars[bad]
            raise self.slaves[inst].error(call_name("get", var.type),
                                          f"output is {float(self.v[bad])!r}",
                                          variable=var.name,
                                          time=self.time)

    def _run_ops(self, ops: list[_Ops]) -> None:
        for op in ops:
            if op.kind == "gather":
                if self.c_identity:
                    self.v[op.dst] = self.v[op.src]
                else:
                    self.v[op.dst] = op.fac * self.v[op.src] + op.off
            elif op.kind == "set":
                for g in op.groups:
                    self._set(g)
            elif op.kind == "get":
                for g in op.groups:
                    self._get(g)
            else:
                self._solve_loop(op.loop)

    def _loop_eval(self, loop: _Loop, u: np.ndarray) -> np.ndarray:
        self.v[loop.u_idx] = u
        for g in loop.set_groups:
            self._set(g)
        self._run_ops(loop.ops)
        if self._seen_nonfinite is not None and not self._seen_nonfinite:
            bad = self._loop_nonfinite(loop)
            if bad is not None:
                self._seen_nonfinite.append(bad)
        if loop.identity:
            return self.v[loop.src_idx]
        return loop.fac * self.v[loop.src_idx] + loop.off

    def _loop_nonfinite(self, loop: _Loop) -> tuple[int, float] | None:
        """(signal, value) of the first NaN/inf output of the loop in ``v``, or None."""
        vals = self.v[loop.outputs]
        if np.isfinite(vals.sum()):
            return None
        k = int(loop.outputs[np.flatnonzero(~np.isfinite(vals))[0]])
        return k, float(self.v[k])

    def _solve_loop(self, loop: _Loop) -> None:
        """Solve the loop; a failure caused by a NaN/inf output names that output's FMU."""
        u0 = self.v[loop.u_idx]  # a copy (fancy indexing)
        try:
            solve_loop(loop.stats, loop.evaluate, u0, self.loop_options, self.time)
        except AlgebraicLoopError as e:
            # the cause is looked for only after a failure (no cost per evaluation on
            # the way): the same solve once more, watching every evaluation for NaN/inf
            self._seen_nonfinite = []
            try:
                solve_loop(loop.stats, loop.evaluate, u0, self.loop_options, self.time)
            except AlgebraicLoopError:
                pass
            seen, self._seen_nonfinite = self._seen_nonfinite, None
            if not seen:
                raise
            k, value = seen[0]
            inst, var = self.plan.vars[k]
            raise self.slaves[inst].error(
                call_name("get", var.type), f"output is {value!r} inside the algebraic loop "
                f"over {', '.join(loop.stats.names)}, so the loop could not converge",
                variable=var.name, time=self.time) from e

    # ------------------------------------------------------------ recording
    def recorded_values(self) -> np.ndarray:
        """Current values of the recorded variables (reads unsignalled ones)."""
        for g in self.extra_groups:
            self._get(g)
        return self.v[self.record_idx]

    # ------------------------------------------------------------ state
    def save_state(self) -> tuple[list, np.ndarray]:
        """fmi2GetFMUstate of every instance plus a copy of the signal values."""
        return [s.get_state(self.time) for s in self.slaves.values()], self.v.copy()

    def restore_state(self, saved: tuple[list, np.ndarray]) -> None:
        states, v = saved
        for s, st in zip(self.slaves.values(), states, strict=True):
            s.set_state(st, self.time)
        self.v[:] = v

    def free_state(self, saved: tuple[list, np.ndarray]) -> None:
        for s, st in zip(self.slaves.values(), saved[0], strict=True):
            s.free_state(st)

    # ------------------------------------------------------------ teardown
    def close(self) -> None:
        for s in self.slaves.values():
            s.free()
        shutil.rmtree(self._tmp, ignore_errors=True)

    def __enter__(self) -> Coupling:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
