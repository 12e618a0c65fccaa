"""The consistent exchange's speed rules (issue 11) keep every value the same.

Two rules of :mod:`cosim.plan` / :mod:`cosim.master` cut FMU calls per step:
the exchange first reads only the outputs that depend on no connected input
(each feedthrough output is read once, at its level), and sets are deferred
to just before the first read of an output depending on them and merged per
instance (:func:`cosim.plan.defer_sets`). A third removes the value copies:
signals are numbered in exchange order (:func:`cosim.plan.renumber`) so that
each batched get/set passes its range of the value array to the FMU. Under
FMI's ``ModelStructure`` none can change a value, so the check is exact
equality with the plain order (original numbering, read every output, set
every level at once) on the omni3 fast system,
whose exchange has feedthrough chains, an algebraic loop and multi-level sets.
The plan is also checked structurally: each connected input is written exactly
once per exchange, and before any read of an output that depends on it.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
FMUS = ROOT / "build" / "fmus"
SSP = ROOT / "build" / "systems" / "omni3_flat_linearised.ssp"
NEEDED = ["Trajectory", "ComputedTorqueController", "OmniPlatform", "WheelTraction",
          "TerrainContact", "StabilityMonitor"]
pytestmark = [
    pytest.mark.fmu,
    pytest.mark.systems,
]
CIRCLE = {"Trajectory.shape": 2, "Trajectory.radius": 2.0, "Trajectory.speed": 0.75}


def _system():
    from cosim import read_ssp
    from cosim.scenario import apply_overrides

    s = read_ssp(SSP)
    apply_overrides(s, CIRCLE, {})
    return s


def _run(**kw):
    from cosim import simulate

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = simulate(_system(), stop_time=0.3, step_size=1e-2, keep_in_memory=True,
                     profile=True, **kw)
    return r.data, r.summary


def test_plan_writes_each_input_once_and_before_it_is_needed():
    from cosim.plan import make_plan

    resolved = _system().validate(warn=False)
    plan = make_plan(resolved)
    inputs = {int(k) for k in plan.c_dst}
    deps = {}  # output signal -> the connected inputs of its instance it depends on
    for k, (inst, var) in enumerate(plan.vars):
        if var.causality == "output":
            names = resolved.infos[inst].dependencies.get(var.name, ())
            deps[k] = {plan.index[f"{inst}.{n}"] for n in names
                       if plan.index.get(f"{inst}.{n}") in inputs}
    written: list[int] = []

    def walk(ops):
        for op in ops:
            if op.kind == "set":
                written.extend(k for _, _, ks in op.batches for k in ks)
            elif op.kind == "get":
                for _, _, ks in op.batches:
                    for k in ks:
                        missing = deps[k] - set(written)
                        assert not missing, (plan.names[k], [plan.names[j] for j in missing])
            elif op.kind == "loop":
                written.extend(op.loop.torn)
                walk(op.loop.ops)

    walk(plan.ops)
    assert sorted(written) == sorted(inputs)  # every input once, none twice
    sm = [b for op in plan.ops if op.kind == "set" for b in op.batches
          if b[0] == "StabilityMonitor"]
    assert len(sm) == 1  # its three levels of inputs merged into one call


def test_call_saving_rules_change_no_value(monkeypatch):
    fast, s_fast = _run()
    import cosim.master as master
    import cosim.plan as plan

    bind = master.Coupling._bind

    def bind_plain(self):
        bind(self)
        self.state_out_groups = self.all_out_groups  # read every output first

    monkeypatch.setattr(plan, "defer_sets", lambda p, ops, depends: ops)
    monkeypatch.setattr(plan, "renumber", lambda p, order: None)
    monkeypatch.setattr(master.Coupling, "_bind", bind_plain)
    plain, s_plain = _run()
    assert fast.keys() == plain.keys()
    for name in fast:
        np.testing.assert_array_equal(fast[name], plain[name], err_msg=name)
    steps = s_fast["macro_steps"]
    calls_fast = s_fast["timing"]["fmu_calls"] / steps
    calls_plain = s_plain["timing"]["fmu_calls"] / steps
    assert calls_fast <= calls_plain - 5  # measured: 7 fewer calls per step


def test_consistent_exchange_copies_no_value():
    """Every get/set of the omni3 exchange (loop included) hands the FMU its range of
    the value array (no buffer copy)."""
    from cosim.master import Coupling

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cs = Coupling(_system().validate(warn=False), start_time=0.0, stop_time=1.0)
    try:
        groups = list(cs.state_out_groups)

        def walk(ops):
            for op in ops:
                groups.extend(op.groups)
                if op.loop is not None:
                    groups.extend(op.loop.set_groups)
                    walk(op.loop.ops)

        walk(cs.ops)
        assert len(groups) >= 25  # measured: 28
        assert [(g.slave.name, g.names) for g in groups if g.copy] == []
    finally:
        cs.close()
