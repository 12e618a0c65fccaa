"""Algebraic-loop solver: ``u = g(u)`` on the torn inputs of a loop.

The exchange plan (:mod:`cosim.plan`) tears each loop at a few inputs ``u``;
one evaluation ``g(u)`` sets them, runs the rest of the loop in topological
order and returns the new values of the torn inputs from their sources. The
solver knows nothing else about FMUs: it calls ``evaluate(u)``.

Convergence test: ``max |g(u) - u| / (atol + rtol |g(u)|) <= 1``, starting
from the previous step's values. Default method: quasi-Newton on
``r = g(u) - u`` with a finite-difference Jacobian (n extra evaluations) kept
across steps, updated by Broyden's good formula and recomputed when the
residual does not halve; alternative: fixed-point iteration with relaxation
``w``. When either fails within ``maxiter`` (or diverges),
``scipy.optimize.root`` (``hybr``) is tried from the initial guess; if that
fails too, :class:`AlgebraicLoopError` stops the run. On success the last
evaluation is at the solution, so the FMUs and the signal values agree with it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .errors import AlgebraicLoopError, CosimError, FMUError

Evaluate = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class LoopOptions:
    """Algebraic-loop solver settings (dimensionless tolerances on the torn inputs)."""

    rtol: float = 1e-9
    atol: float = 1e-9
    maxiter: int = 100
    relaxation: float = 1.0
    newton_fallback: bool = True
    #: "newton": quasi-Newton on r(u) = g(u) - u with a finite-difference Jacobian kept
    #: across steps and refreshed when convergence slows; "fixed-point": relaxed
    #: iteration u <- u + w (g(u) - u). Both fall back to scipy.optimize.root.
    method: str = "newton"

    def __post_init__(self) -> None:
        if self.method not in ("newton", "fixed-point"):
            raise CosimError(f"loop method must be 'newton' or 'fixed-point', got {self.method}")
        if not (0.0 < self.relaxation <= 1.0):
            raise CosimError(f"loop relaxation must be in (0, 1], got {self.relaxation}")
        if self.maxiter < 1 or self.rtol < 0 or self.atol <= 0:
            raise CosimError("loop maxiter must be >= 1, rtol >= 0 and atol > 0")


@dataclass
class LoopStats:
    """What one loop cost so far, and the Jacobian kept across steps."""

    names: list[str]  #: torn inputs
    members: list[str] = field(default_factory=list)  #: every signal of the loop
    iterations: int = 0
    solves: int = 0
    fallbacks: int = 0
    jacobians: int = 0
    J_inv: np.ndarray | None = None


#: loops up to this many torn inputs use the scalar paths below (numpy calls on a
#: few elements cost more than the arithmetic); the same formulas either way
_SMALL = 8


def scaled_error(r: np.ndarray, g: np.ndarray, opt: LoopOptions) -> float:
    """``max |r| / (atol + rtol |g|)``; NaN if any term is NaN."""
    if len(r) > _SMALL:
        return float(np.max(np.abs(r) / (opt.atol + opt.rtol * np.abs(g))))
    a, t = opt.atol, opt.rtol
    es = [abs(x) / (a + t * abs(y)) for x, y in zip(r.tolist(), g.tolist(), strict=True)]
    return math.nan if math.isnan(sum(es)) else max(es)  # the terms are >= 0 or NaN


def _bounded(du: np.ndarray, u: np.ndarray) -> bool:
    """Every |du_i| <= 1e6 (|u_i| + 1) (False for NaN)."""
    if len(du) > _SMALL:
        return bool(np.all(np.abs(du) <= 1e6 * (np.abs(u) + 1.0)))
    return all(abs(d) <= 1e6 * (abs(x) + 1.0) for d, x in zip(du.tolist(), u.tolist(),
                                                             strict=True))


def _jacobian_inverse(st: LoopStats, evaluate: Evaluate, u: np.ndarray,
                      r: np.ndarray) -> np.ndarray | None:
    """Inverse of the finite-difference Jacobian of r(u) = g(u) - u (None if singular)."""
    n = len(u)
    J = np.empty((n, n))
    for j in range(n):
        du = 1.5e-8 * max(abs(u[j]), 1.0)
        x = u.copy()
        x[j] += du
        J[:, j] = ((evaluate(x) - x) - r) / du
    st.jacobians += 1
    st.iterations += n
    try:
        return np.linalg.inv(J)
    except np.linalg.LinAlgError:
        return None


def _broyden(J_inv: np.ndarray, du: np.ndarray, dr: np.ndarray) -> np.ndarray:
    """Good Broyden update of the inverse Jacobian."""
    Jdr = J_inv @ dr
    den = float(du @ Jdr)
    if abs(den) > 1e-300:
        return J_inv + np.outer(du - Jdr, du @ J_inv) / den
    return J_inv


def newton(st: LoopStats, evaluate: Evaluate, u: np.ndarray,
           opt: LoopOptions) -> tuple[bool, float]:
    """Quasi-Newton iteration; returns ``(converged, scaled error)``."""
    g = evaluate(u)
    st.iterations += 1
    r = g - u
    err = scaled_error(r, g, opt)
    refreshed = False
    for _ in range(opt.maxiter):
        if err <= 1.0:
            return True, err
        if not math.isfinite(err):
            return False, err
        if st.J_inv is None:
            st.J_inv = _jacobian_inverse(st, evaluate, u, r)
            refreshed = True
            if st.J_inv is None:
                return False, err
            g = evaluate(u)  # the FMUs hold the last perturbed point
        du = -st.J_inv @ r
        if not _bounded(du, u):
            return False, err  # a near-singular Jacobian: no trustworthy solution
        u_new = u + du
        g_new = evaluate(u_new)
        st.iterations += 1
        r_new = g_new - u_new
        err_new = scaled_error(r_new, g_new, opt)
        if err_new > 0.5 * err and not refreshed:
            st.J_inv = None  # slow or diverging: refresh the Jacobian once
            refreshed = True
            if err_new > err:
                evaluate(u)
                continue
        elif err_new <= 0.5 * err:
            st.J_inv = _broyden(st.J_inv, du, r_new - r)
        u, r, err = u_new, r_new, err_new
    return err <= 1.0, err


def fixed_point(st: LoopStats, evaluate: Evaluate, u: np.ndarray,
                opt: LoopOptions) -> tuple[bool, float]:
    """Relaxed fixed-point iteration; returns ``(converged, scaled error)``."""
    w = opt.relaxation
    err = math.inf
    for _ in range(opt.maxiter):
        g = evaluate(u)
        st.iterations += 1
        r = g - u
        err = scaled_error(r, g, opt)
        if not math.isfinite(err):
            break
        u = u + w * r if w != 1.0 else g
        if err <= 1.0:
            evaluate(u)  # leave FMUs and values consistent with u
            return True, err
    return False, err


def _root_fallback(st: LoopStats, evaluate: Evaluate, u0: np.ndarray, opt: LoopOptions,
                   time: float, err: float) -> None:
    from scipy.optimize import root

    st.fallbacks += 1
    try:
        sol = root(lambda x: evaluate(x) - x, u0, method="hybr",
                   options={"xtol": 1e-13, "maxfev": 200 * (len(u0) + 1)})
        x = sol.x
        g = evaluate(x)
        err2 = scaled_error(g - x, g, opt)
    except FMUError:
        raise
    except Exception as e:  # noqa: BLE001
        raise AlgebraicLoopError(st.names, time, err, f"root failed: {e}") from e
    if err2 <= 1.0:
        evaluate(g)
        return
    raise AlgebraicLoopError(
        st.names, time, min(err, err2),
        f"{opt.method} iteration ({opt.maxiter} iterations, relaxation {opt.relaxation}) and "
        f"scipy.optimize.root(hybr) both failed: {sol.message}")


def solve(st: LoopStats, evaluate: Evaluate, u0: np.ndarray, opt: LoopOptions,
          time: float) -> None:
    """Solve ``u = evaluate(u)`` from ``u0`` (module docstring); raise on failure."""
    st.solves += 1
    if opt.method == "newton":
        ok, err = newton(st, evaluate, u0.copy(), opt)
    else:
        ok, err = fixed_point(st, evaluate, u0, opt)
    if ok:
        return
    if opt.newton_fallback:
        _root_fallback(st, evaluate, u0, opt, time, err)
        return
    raise AlgebraicLoopError(st.names, time, err,
                             f"{opt.method} iteration failed after {opt.maxiter} iterations")
