"""Master algorithms on fixture FMUs against closed forms.

Tolerances: the fixture integrator is exact under zero-order hold, so Jacobi on
y' = -a y is explicit Euler *exactly* and Gauss-Seidel on the split oscillator
is symplectic Euler exactly; those comparisons use 1e-12 (a few ulps times the
number of steps). Convergence orders are fitted over a factor 4 in h.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from cosim_fixtures.helpers import (
    chain_system,
    decay_system,
    fmus,
    loop_system,
    oscillator_system,
    without_state_support,
)

from cosim import AlgebraicLoopError, CosimError, LoopOptions, System, simulate
from cosim.algorithms import METHODS, get_algorithm
from cosim.errors import ScenarioError


def run(system, **kw):
    kw.setdefault("keep_in_memory", True)
    return simulate(system, **kw).data


def test_registry_and_unknown_options():
    assert {"jacobi", "gauss-seidel", "adaptive"} <= set(METHODS)
    with pytest.raises(ScenarioError, match="no option"):
        get_algorithm("jacobi", relaxation=0.5)
    with pytest.raises(ScenarioError, match="unknown algorithm"):
        get_algorithm("rk4")


def test_jacobi_decay_is_explicit_euler_exactly():
    h, a = 0.01, 2.0
    d = run(decay_system(a), stop_time=1.0, step_size=h, algorithm="jacobi")
    n = np.arange(len(d["time"]))
    np.testing.assert_allclose(d["time"], n * h, rtol=0, atol=1e-15)
    np.testing.assert_allclose(d["I.y"], (1 - a * h) ** n, rtol=1e-12)
    # the feedthrough output was re-read after its input was set
    np.testing.assert_allclose(d["G.y"], -a * d["I.y"], rtol=1e-14)


def test_jacobi_first_order_in_h():
    errs = []
    hs = [0.02, 0.01, 0.005]
    for h in hs:
        d = run(decay_system(), stop_time=1.0, step_size=h, record=["I.y"])
        errs.append(abs(d["I.y"][-1] - math.exp(-2.0)))
    orders = np.diff(np.log(errs)) / np.diff(np.log(hs))
    assert np.all(np.abs(orders - 1.0) < 0.05), orders


@pytest.mark.parametrize("alg, A", [
    ("jacobi", lambda h: np.array([[1, h], [-h, 1]])),
    ("gauss-seidel", lambda h: np.array([[1, h], [-h, 1 - h * h]])),
])
def test_oscillator_closed_forms(alg, A):
    h, n = 0.05, 40
    d = run(oscillator_system(), stop_time=n * h, step_size=h, algorithm=alg)
    z = np.array([1.0, 0.0])
    M = A(h)
    for k in range(n + 1):
        assert d["I1.y"][k] == pytest.approx(z[0], rel=1e-12, abs=1e-13)
        assert d["I2.y"][k] == pytest.approx(z[1], rel=1e-12, abs=1e-13)
        z = M @ z




def _chain_closed_forms(h: float, n: int, w: float = 5.0):
    """i.y_n under Gauss-Seidel (i sees the source's new value: 3 h sum_{k=1..n} sin(w t_k))
    and under Jacobi (held value: 3 h sum_{k=0..n-1} sin(w t_k))."""
    src = np.sin(w * h * np.arange(n + 1))
    gs = np.concatenate([[0.0], 3 * h * np.cumsum(src[1:])])
    jac = np.concatenate([[0.0], 3 * h * np.cumsum(src[:-1])])
    return gs, jac


def test_gauss_seidel_order_follows_dependencies():
    """A time-varying source tells the schemes apart: Gauss-Seidel in the dependency
    order feeds each step the upstream's new output (plant: drop the input refresh
    before each step, or step in declaration order -> the Jacobi sum, off by 3 h sin)."""
    h, n = 0.1, 10
    gs, jac = _chain_closed_forms(h, n)
    assert np.max(np.abs(gs - jac)) > 0.1  # the test can tell them apart
    r = simulate(chain_system(), stop_time=n * h, step_size=h, algorithm="gauss-seidel",
                 keep_in_memory=True)
    assert r.summary["algorithm_stats"]["order"] == ["src", "g", "i"]
    np.testing.assert_allclose(r.data["i.y"], gs, rtol=1e-12, atol=1e-14)
    d = run(chain_system(), stop_time=n * h, step_size=h, algorithm="jacobi")
    np.testing.assert_allclose(d["i.y"], jac, rtol=1e-12, atol=1e-14)


def test_gauss_seidel_user_order_is_used_and_checked():
    """order=[...] overrides the topological order: integrator first means it steps with
    the values of the last exchange, i.e. the Jacobi sum."""
    h, n = 0.1, 10
    _, jac = _chain_closed_forms(h, n)
    r = simulate(chain_system(), stop_time=n * h, step_size=h, algorithm="gauss-seidel",
                 algorithm_options={"order": ["i", "g", "src"]}, keep_in_memory=True)
    assert r.summary["algorithm_stats"]["order"] == ["i", "g", "src"]
    np.testing.assert_allclose(r.data["i.y"], jac, rtol=1e-12, atol=1e-14)
    with pytest.raises(ScenarioError, match="must list every instance"):
        simulate(chain_system(), stop_time=h, step_size=h, algorithm="gauss-seidel",
                 algorithm_options={"order": ["i", "g"]})


def test_algebraic_loop_fixed_point():
    k1, k2, b1, b2 = 0.5, 0.8, 1.0, 2.0
    y1 = (k1 * b2 + b1) / (1 - k1 * k2)
    r = simulate(loop_system(k1, k2, b1, b2), stop_time=1.0, step_size=0.25,
                 keep_in_memory=True)
    d = r.data
    np.testing.assert_allclose(d["G1.y"], y1, rtol=1e-8)
    np.testing.assert_allclose(d["G2.y"], k2 * y1 + b2, rtol=1e-8)
    np.testing.assert_allclose(d["I.y"], y1 * d["time"], rtol=1e-8, atol=1e-12)
    (loop,) = r.summary["loops"]
    assert sorted(loop["members"]) == ["G1.u", "G1.y", "G2.u", "G2.y"]
    assert len(loop["torn_inputs"]) == 1  # one torn input breaks a two-gain loop
    assert loop["solves"] == 5 and loop["fallbacks"] == 0


@pytest.mark.parametrize("method, fallbacks", [("newton", 0), ("fixed-point", 1)])
def test_algebraic_loop_with_gain_above_one(method, fallbacks):
    k1, k2, b1, b2 = 2.0, 1.5, 1.0, 2.0  # loop gain 3: plain iteration diverges
    y1 = (k1 * b2 + b1) / (1 - k1 * k2)
    r = simulate(loop_system(k1, k2, b1, b2), stop_time=0.25, step_size=0.25,
                 keep_in_memory=True, loop=LoopOptions(method=method))
    np.testing.assert_allclose(r.data["G1.y"], y1, rtol=1e-8)
    # fixed-point diverges at t0 and hands over to scipy.optimize.root; at t1 it
    # starts from the solution and stops at once
    assert r.summary["loops"][0]["fallbacks"] == fallbacks


def test_algebraic_loop_without_solution_is_reported(tmp_path):
    with pytest.raises(AlgebraicLoopError, match="did not converge") as ei:
        simulate(loop_system(1.0, 1.0, 1.0, 0.0), tmp_path, stop_time=0.5, step_size=0.25)
    assert ei.value.time == 0.0 and ei.value.variables[0] in ("G1.u", "G2.u")
    summary = (tmp_path / "summary.json").read_text()
    assert '"failed"' in summary and ei.value.variables[0] in summary


def test_multirate_steps_and_holds():
    f = fmus()
    s = System("mr")
    s.add_instance("src", f["CosimSource"], {"c": 36.0})  # 36 km/h = 10 m/s
    s.add_instance("i", f["CosimIntegrator"], step_multiple=4)
    s.connect("src.y", "i.u")
    d = run(s, stop_time=1.0, step_size=0.1)
    assert d["i.steps"][-1] == 3  # at n = 0, 4, 8 with 4, 4, 2 macro steps
    expected = 10.0 * np.minimum(np.floor(np.arange(11) / 4) * 0.4, 1.0)
    expected[-1] = 10.0
    np.testing.assert_allclose(d["i.y"], expected, rtol=1e-12, atol=1e-12)


def test_adaptive_rejects_then_meets_tolerance():
    errs = {}
    for rtol in (1e-2, 1e-4):
        r = simulate(decay_system(), stop_time=1.0, step_size=0.25, algorithm="adaptive",
                     algorithm_options={"rtol": rtol, "atol": 1e-8}, keep_in_memory=True)
        st = r.summary["algorithm_stats"]
        t = r.data["time"]
        assert t[-1] == 1.0 and np.all(np.diff(t) > 0)
        assert st["rejected"] >= 1 and st["h_min"] < 0.25
        errs[rtol] = abs(r.data["I.y"][-1] - math.exp(-2.0))
    # explicit Euler with h = 0.25 is off by 0.11. Local error ~ rtol with step
    # count ~ rtol^-1/2 gives a global error ~ rtol^1/2: a factor 10 for 100x rtol
    assert errs[1e-2] < 0.05
    assert errs[1e-4] < errs[1e-2] / 5


def test_adaptive_needs_state_support(tmp_path):
    s = decay_system()
    s.swap("G", without_state_support(fmus()["CosimGain"], tmp_path / "G.fmu"))
    with pytest.raises(CosimError, match="canGetAndSetFMUstate"):
        simulate(s, stop_time=1.0, step_size=0.25, algorithm="adaptive")


def test_stop_time_must_be_whole_multiple():
    with pytest.raises(ScenarioError, match="whole multiple"):
        simulate(decay_system(), stop_time=1.0, step_size=0.3)


def test_direct_exchange_lags_feedthrough():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        d = run(decay_system(), stop_time=0.05, step_size=0.01,
                algorithm_options={"exchange": "direct"})
    # libcosim-style: G.y at t0 comes from G.u's start value 0, and lags one step
    assert d["G.y"][0] == 0.0
    np.testing.assert_allclose(d["G.y"][1:], -2.0 * d["I.y"][:-1], rtol=1e-14)
