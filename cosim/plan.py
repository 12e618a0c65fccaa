"""The exchange plan of a resolved system: pure data, computed without loading any FMU.

:func:`make_plan` reads only the model descriptions (through
:class:`cosim.system.ResolvedSystem`); the runtime (:mod:`cosim.master`)
binds the plan to loaded instances, and ``wmr-cosim info`` prints it.

Choices made here:

- Signals are the outputs that are connected or recorded and the connected
  inputs, numbered in one table (:attr:`Plan.names`); the runtime keeps their
  values in one float64 array. Only connected outputs take part in the
  exchange; an output that is only recorded is read at the recorded points.
- Graph: an edge output -> input per connection and input -> output of the
  same instance when the output depends on it (``ModelStructure/Outputs``; no
  ``dependencies`` attribute = all inputs). Its strongly connected components
  with more than one node are algebraic loops
  (``scipy.sparse.csgraph.connected_components``). The components are visited
  in topological order grouped into levels (``graphlib.TopologicalSorter``
  rounds: a component's level is the length of the longest path to it), so
  each level costs one set/get call per instance and type.
- A loop is torn at a few of its inputs (greedy: while the loop minus the torn
  inputs has a cycle, tear the input of the largest remaining cycle (ties: the
  one holding the lowest signal number) that feeds most signals in it (ties:
  the lowest number)); the rest of the loop is evaluated in topological
  order, so one evaluation is one Gauss-Seidel sweep (solver:
  :mod:`cosim.loops`).
- Sets are deferred (:func:`defer_sets`): an input set at one level is written
  only just before the first later get (or loop) that reads an output of its
  instance depending on it (``ModelStructure``), else at the end of the
  exchange; the deferred sets of one instance are merged into one call. Values
  are the same (an output that does not depend on an input is not changed by
  it), with fewer calls: in omni3_flat one call for each of the
  StabilityMonitor's and OmniPlatform's later-level inputs instead of two or three.
- Signal numbers follow the exchange (:func:`exchange_layout`, applied by
  :func:`renumber` once tears and levels are chosen on the first numbering):
  each instance's outputs in the order the consistent exchange reads them,
  then its inputs in the order it writes them, so every batched get/set of
  that exchange is a contiguous range of the runtime's value array (the
  runtime then passes that range to ``fmi2GetReal``/``fmi2SetReal`` itself,
  without a copy).
- Gauss-Seidel instance order: a topological order of the instance graph (an
  edge A -> B per connection of an output of A to an input of B); instances
  of one cycle keep their declaration order, and among instances ready at the
  same time the one declared first goes first.
"""

from __future__ import annotations

import heapq
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from graphlib import TopologicalSorter

import numpy as np
from scipy.sparse import coo_array
from scipy.sparse.csgraph import connected_components

from .errors import CosimError
from .system import ResolvedSystem, VariableInfo

Batch = tuple[str, str, list[int]]  #: (instance, FMI type of the call, signal numbers)


@dataclass
class Op:
    """One step of an exchange: ``gather`` (inputs from their sources), ``set``, ``get``,
    or ``loop`` (solve an algebraic loop)."""

    kind: str
    batches: list[Batch] = field(default_factory=list)
    dst: np.ndarray | None = None
    src: np.ndarray | None = None
    fac: np.ndarray | None = None
    off: np.ndarray | None = None
    loop: LoopPlan | None = None


@dataclass
class LoopPlan:
    """An algebraic loop: torn inputs, their sources, the ops of one evaluation."""

    torn: list[int]
    members: list[int]
    src: np.ndarray
    fac: np.ndarray
    off: np.ndarray
    set_batches: list[Batch]
    ops: list[Op]


@dataclass
class Plan:
    """Signals, connections and the exchange order of a system (module docstring)."""

    instances: list[str]
    names: list[str]  #: "instance.variable" of every signal
    vars: list[tuple[str, VariableInfo]]
    index: dict[str, int]
    record_names: list[str]
    record_idx: np.ndarray
    c_dst: np.ndarray
    c_src: np.ndarray
    c_fac: np.ndarray
    c_off: np.ndarray
    out_idx: dict[str, list[int]]  #: connected outputs of each instance
    in_idx: dict[str, list[int]]  #: connected inputs of each instance
    extra_idx: dict[str, list[int]]  #: recorded, not connected
    ops: list[Op] = field(default_factory=list)
    loops: list[LoopPlan] = field(default_factory=list)
    feedthrough_outputs: list[int] = field(default_factory=list)
    gauss_seidel: list[str] = field(default_factory=list)

    @property
    def identity(self) -> bool:
        """True when every connection is a plain copy (no unit conversion)."""
        return bool(np.all(self.c_fac == 1.0) and np.all(self.c_off == 0.0))

    @property
    def check_idx(self) -> np.ndarray:
        """Connected outputs, sorted: checked for finite values after each exchange."""
        return np.array(sorted(k for ks in self.out_idx.values() for k in ks), dtype=np.intp)

    @property
    def continuous_outputs(self) -> np.ndarray:
        """Connected continuous Real outputs (the adaptive scheme's error estimate)."""
        return np.array([k for k in self.check_idx if self.vars[k][1].type == "Real"
                         and self.vars[k][1].variability == "continuous"], dtype=np.intp)

    def batches(self, idx: Iterable[int]) -> list[Batch]:
        """``idx`` split by instance (declaration order) and call type."""
        out: list[Batch] = []
        mine: dict[str, dict[str, list[int]]] = {n: {} for n in self.instances}
        for k in sorted(idx):
            inst, var = self.vars[k]
            t = "Integer" if var.type == "Enumeration" else var.type
            mine[inst].setdefault(t, []).append(k)
        for inst in self.instances:
            out += [(inst, t, ks) for t, ks in mine[inst].items()]
        return out

    def sources(self, dst: Sequence[int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(src, factor, offset)`` of the connections into the inputs ``dst``."""
        pos = {int(d): k for k, d in enumerate(self.c_dst)}
        ks = [pos[int(n)] for n in dst]
        return self.c_src[ks], self.c_fac[ks], self.c_off[ks]

    def describe_loops(self) -> list[dict[str, list[str]]]:
        return [{"members": [self.names[k] for k in lp.members],
                 "torn_inputs": [self.names[k] for k in lp.torn]} for lp in self.loops]


# ---------------------------------------------------------------------- graph helpers
def strong_components(nodes: Sequence[int], edges: Iterable[tuple[int, int]]) -> list[list[int]]:
    """Strongly connected components of the graph on ``nodes`` (each sorted)."""
    pos = {n: i for i, n in enumerate(nodes)}
    e = [(pos[a], pos[b]) for a, b in edges if a in pos and b in pos]
    n = len(nodes)
    if not n:
        return []
    rows = np.array([a for a, _ in e], dtype=np.intp)
    cols = np.array([b for _, b in e], dtype=np.intp)
    graph = coo_array((np.ones(len(e)), (rows, cols)), shape=(n, n)).tocsr()
    _, labels = connected_components(graph, directed=True, connection="strong")
    comps: dict[int, list[int]] = {}
    for i, lab in enumerate(labels):
        comps.setdefault(int(lab), []).append(nodes[i])
    return sorted((sorted(c) for c in comps.values()), key=lambda c: c[0])


def levels(comps: list[list[int]], edges: Iterable[tuple[int, int]]) -> list[int]:
    """Level of each component in the condensation (longest path from a source)."""
    comp_of = {n: ci for ci, c in enumerate(comps) for n in c}
    ts: TopologicalSorter = TopologicalSorter({ci: () for ci in range(len(comps))})
    for a, b in edges:
        ca, cb = comp_of.get(a), comp_of.get(b)
        if ca is not None and cb is not None and ca != cb:
            ts.add(cb, ca)
    ts.prepare()
    level = [0] * len(comps)
    lv = 0
    while ts.is_active():
        ready = ts.get_ready()
        for ci in ready:
            level[ci] = lv
        ts.done(*ready)
        lv += 1
    return level


def stable_topological_order(comps: list[list[int]],
                             edges: Iterable[tuple[int, int]]) -> list[int]:
    """Indices of ``comps`` in topological order, lowest first node first among ready ones."""
    comp_of = {n: ci for ci, c in enumerate(comps) for n in c}
    ts: TopologicalSorter = TopologicalSorter({ci: () for ci in range(len(comps))})
    for a, b in edges:
        ca, cb = comp_of[a], comp_of[b]
        if ca != cb:
            ts.add(cb, ca)
    ts.prepare()
    heap: list[tuple[int, int]] = []
    order: list[int] = []
    while ts.is_active():
        for ci in ts.get_ready():
            heapq.heappush(heap, (comps[ci][0], ci))
        _, ci = heapq.heappop(heap)
        order.append(ci)
        ts.done(ci)
    return order


# ---------------------------------------------------------------------- plan building
def _signals(resolved: ResolvedSystem, record: Sequence[str] | None
             ) -> tuple[list[str], list[tuple[str, VariableInfo]], dict[str, int], list[str],
                        set[str]]:
    names: list[str] = []
    vars_: list[tuple[str, VariableInfo]] = []
    index: dict[str, int] = {}

    def add(inst: str, var: VariableInfo) -> None:
        key = f"{inst}.{var.name}"
        if key not in index:
            index[key] = len(names)
            names.append(key)
            vars_.append((inst, var))

    for c in resolved.connections:
        add(c.connection.src_instance, c.src)
        add(c.connection.dst_instance, c.dst)
    infos = resolved.infos
    if record is None:
        record = [f"{i}.{o}" for i in resolved.system.instances for o in infos[i].outputs]
    extra: set[str] = set()
    for key in record:
        inst, _, var = key.partition(".")
        if inst not in infos or var not in infos[inst].variables:
            raise CosimError(f"cannot record {key!r}: no such instance variable")
        v = infos[inst].variables[var]
        if v.type == "String":
            raise CosimError(f"cannot record String variable {key!r}")
        if key not in index:
            extra.add(key)
        add(inst, v)
    return names, vars_, index, list(record), extra


def make_plan(resolved: ResolvedSystem, record: Sequence[str] | None = None) -> Plan:
    """The exchange plan of ``resolved`` recording ``record`` (default: every output)."""
    names, vars_, index, record_names, extra = _signals(resolved, record)
    conns = resolved.connections
    instances = list(resolved.system.instances)
    c_dst = np.array([index[c.connection.dst] for c in conns], dtype=np.intp)
    c_src = np.array([index[c.connection.src] for c in conns], dtype=np.intp)
    inputs = {int(i) for i in c_dst}
    sources = {int(i) for i in c_src}
    out_idx: dict[str, list[int]] = {n: [] for n in instances}
    in_idx: dict[str, list[int]] = {n: [] for n in instances}
    extra_idx: dict[str, list[int]] = {n: [] for n in instances}
    for k, (inst, var) in enumerate(vars_):
        if var.causality == "output" and k in sources:
            out_idx[inst].append(k)
        elif k in inputs:
            in_idx[inst].append(k)
        elif names[k] in extra:
            extra_idx[inst].append(k)
    plan = Plan(instances, names, vars_, index, record_names,
                np.array([index[k] for k in record_names], dtype=np.intp), c_dst, c_src,
                np.array([c.factor for c in conns], dtype=float),
                np.array([c.offset for c in conns], dtype=float), out_idx, in_idx, extra_idx)
    _plan_exchange(plan, resolved, inputs, sources)
    plan.gauss_seidel = gauss_seidel_order(resolved)
    renumber(plan, exchange_layout(plan))
    return plan


def exchange_layout(plan: Plan) -> list[int]:
    """The signals in the order of the exchange (module docstring): per instance its
    outputs as the consistent exchange reads them (state outputs first), then its
    inputs as it writes them, then the rest."""
    outs: dict[str, list[int]] = {n: [] for n in plan.instances}
    ins: dict[str, list[int]] = {n: [] for n in plan.instances}
    seen: set[int] = set()

    def put(batches: list[Batch]) -> None:
        for inst, _, ks in batches:
            for k in ks:
                if k not in seen:
                    seen.add(k)
                    (outs if plan.vars[k][1].causality == "output" else ins)[inst].append(k)

    def walk(ops: list[Op]) -> None:
        for op in ops:
            put(op.batches)
            if op.loop is not None:
                put(op.loop.set_batches)
                walk(op.loop.ops)

    fed = set(plan.feedthrough_outputs)
    put(plan.batches(k for ks in plan.out_idx.values() for k in ks if k not in fed))
    walk(plan.ops)
    order = [k for n in plan.instances for k in outs[n] + ins[n]]
    return order + [k for k in range(len(plan.names)) if k not in seen]


def renumber(plan: Plan, order: list[int]) -> None:
    """Renumber the signals of ``plan`` in place: signal ``order[j]`` becomes ``j``.
    Nothing else changes (tears, levels and call order were chosen before)."""
    perm = np.empty(len(order), dtype=np.intp)
    perm[np.asarray(order, dtype=np.intp)] = np.arange(len(order))

    def ks_(ks: Iterable[int]) -> list[int]:
        return [int(perm[k]) for k in ks]

    def arr(a: np.ndarray | None) -> np.ndarray | None:
        return None if a is None else perm[np.asarray(a, dtype=np.intp)]

    def ops_(ops: list[Op]) -> None:
        for op in ops:
            op.batches = [(i, t, ks_(ks)) for i, t, ks in op.batches]
            op.dst, op.src = arr(op.dst), arr(op.src)
            if op.loop is not None:
                lp = op.loop
                lp.torn, lp.members, lp.src = ks_(lp.torn), ks_(lp.members), arr(lp.src)
                lp.set_batches = [(i, t, ks_(ks)) for i, t, ks in lp.set_batches]
                ops_(lp.ops)

    plan.names = [plan.names[k] for k in order]
    plan.vars = [plan.vars[k] for k in order]
    plan.index = {n: j for j, n in enumerate(plan.names)}
    plan.record_idx, plan.c_dst, plan.c_src = (arr(plan.record_idx), arr(plan.c_dst),
                                               arr(plan.c_src))
    for d in (plan.out_idx, plan.in_idx, plan.extra_idx):
        for inst in d:
            d[inst] = sorted(ks_(d[inst]))
    plan.feedthrough_outputs = sorted(ks_(plan.feedthrough_outputs))
    ops_(plan.ops)


def _plan_exchange(plan: Plan, resolved: ResolvedSystem, inputs: set[int],
                   sources: set[int]) -> None:
    """Fill ``plan.ops``, ``plan.loops`` and ``plan.feedthrough_outputs``."""
    edges = [(int(s), int(d)) for s, d in zip(plan.c_src, plan.c_dst, strict=True)]
    outputs = [k for k, (_, v) in enumerate(plan.vars) if v.causality == "output"
               and k in sources]
    for k in outputs:
        inst, var = plan.vars[k]
        for dep in resolved.infos[inst].dependencies.get(var.name, ()):
            j = plan.index.get(f"{inst}.{dep}")
            if j is not None and j in inputs:
                edges.append((j, k))
    fed = {b for _, b in edges}
    plan.feedthrough_outputs = sorted(k for k in outputs if k in fed)
    depends: dict[int, set[int]] = {}  # input -> the outputs of its instance depending on it
    for a, b in edges:
        if a in inputs and b not in inputs:
            depends.setdefault(a, set()).add(b)
    comps = strong_components(sorted(set(outputs) | inputs), edges)
    level = levels(comps, edges)
    for lv in range(max(level, default=-1) + 1):
        here = [c for c, lc in zip(comps, level, strict=True) if lc == lv]
        ins = [c[0] for c in here if len(c) == 1 and c[0] in inputs]
        outs = [c[0] for c in here if len(c) == 1 and c[0] not in inputs] if lv > 0 else []
        plan.ops += _level_ops(plan, ins, outs)
        for comp in (c for c in here if len(c) > 1):
            lp = _make_loop(plan, comp, inputs, edges)
            plan.loops.append(lp)
            plan.ops.append(Op("loop", loop=lp))
    plan.ops = defer_sets(plan, plan.ops, depends)


def _reads(op: Op) -> set[int]:
    """The signals a get op (or every get op inside a loop) reads."""
    if op.kind == "get":
        return {k for _, _, ks in op.batches for k in ks}
    if op.kind == "loop":
        return set().union(*(_reads(o) for o in op.loop.ops))
    return set()


def defer_sets(plan: Plan, ops: list[Op], depends: dict[int, set[int]]) -> list[Op]:
    """``ops`` with each set moved to just before the first op that reads an output
    depending on it (or to the end), merged per instance (module docstring)."""
    out: list[Op] = []
    pending: dict[str, list[int]] = {}  # instance -> deferred inputs

    def flush(insts: Iterable[str]) -> None:
        ks = [k for i in insts for k in pending.pop(i)]
        if ks:
            out.append(Op("set", batches=plan.batches(ks)))

    for op in ops:
        if op.kind == "set":
            for inst, _, ks in op.batches:
                pending.setdefault(inst, []).extend(ks)
            continue
        if op.kind in ("get", "loop"):
            read = _reads(op)
            due = [i for i, ks in pending.items()
                   if any(depends.get(k, set()) & read for k in ks)]
            flush(due)
        out.append(op)
    flush(list(pending))
    return out


def _level_ops(plan: Plan, ins: list[int], outs: list[int]) -> list[Op]:
    ops = []
    if ins:
        src, fac, off = plan.sources(ins)
        ops.append(Op("gather", dst=np.array(ins, dtype=np.intp), src=src, fac=fac, off=off))
        ops.append(Op("set", batches=plan.batches(ins)))
    if outs:
        ops.append(Op("get", batches=plan.batches(outs)))
    return ops


def _tear(comp: list[int], inputs: set[int], edges: list[tuple[int, int]]) -> set[int]:
    """Greedy tear set of one loop (module docstring)."""
    cset = set(comp)
    inner = [(a, b) for a, b in edges if a in cset and b in cset]
    succ: dict[int, list[int]] = {}
    for a, b in inner:
        succ.setdefault(a, []).append(b)
    tear: set[int] = set()
    while True:
        cycles = [c for c in strong_components(comp, [(a, b) for a, b in inner if b not in tear])
                  if len(c) > 1]
        if not cycles:
            return tear
        big = set(max(cycles, key=len))
        cands = [n for n in big if n in inputs and n not in tear]
        tear.add(max(cands, key=lambda n: (sum(w in big for w in succ.get(n, ())), -n)))


def _make_loop(plan: Plan, comp: list[int], inputs: set[int],
               edges: list[tuple[int, int]]) -> LoopPlan:
    for n in comp:
        if n in inputs and plan.vars[n][1].type != "Real":
            raise CosimError(f"algebraic loop through non-Real input {plan.names[n]}")
    tear = _tear(comp, inputs, edges)
    cset = set(comp)
    inner = [(a, b) for a, b in edges if a in cset and b in cset and b not in tear]
    single = [[n] for n in comp]
    level = dict(zip(comp, levels(single, inner), strict=True))
    ops: list[Op] = []
    for lv in range(1, max(level.values()) + 1):
        ins = [n for n in comp if level[n] == lv and n in inputs]
        outs = [n for n in comp if level[n] == lv and n not in inputs]
        ops += _level_ops(plan, ins, outs)
    torn = sorted(tear)
    src, fac, off = plan.sources(torn)
    return LoopPlan(torn, sorted(comp), src, fac, off, plan.batches(torn), ops)


def gauss_seidel_order(resolved: ResolvedSystem) -> list[str]:
    """Instance names in Gauss-Seidel order (module docstring)."""
    names = list(resolved.system.instances)
    pos = {n: i for i, n in enumerate(names)}
    edges = [(pos[c.connection.src_instance], pos[c.connection.dst_instance])
             for c in resolved.connections]
    comps = strong_components(list(range(len(names))), edges)
    return [names[i] for ci in stable_topological_order(comps, edges) for i in comps[ci]]
