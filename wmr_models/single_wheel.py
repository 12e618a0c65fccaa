"""Single-wheel dynamics with slip on an incline (lecture 1, "Modeling of wheel slip", Fig. 9).

Equations
---------
The lecture's wheel, with the incline and an optional axle force added::

    M_w x_ddot     = F_t + F_ext - M_w g sin(beta)
    J_w theta_ddot = tau - F_t r
    F_t            = mu(lambda) N,   N = M_w g cos(beta)

State ``(x, x_dot, theta, theta_dot)`` [m, m/s, rad, rad/s]; ``F_t`` comes from
:class:`wmr_models.traction.TractionModel` (slip ``lambda`` of the wheel-centre
speed ``x_dot`` and the spin ``theta_dot``, so ``F_t > 0`` when the wheel drives
in +x).

Modelling choices the notes leave open
--------------------------------------
* **Frame and incline.** ``x`` runs along the slope, positive *up* the slope for
  ``beta > 0`` (``beta`` in (-pi/2, pi/2); ``beta < 0`` is a descent in +x).
  Gravity contributes ``-M_w g sin(beta)`` along +x and the load
  ``N = M_w g cos(beta)``; the wheel never leaves the ground, and ``N`` has no
  load transfer (a single wheel carries its own weight).
* **What M_w is.** ``M_w`` is all the mass the wheel carries (wheel plus its share
  of a vehicle); ``J_w`` its spin inertia about the axle. The lecture's two
  equations are used as written: no rolling resistance, no compliance, no
  relaxation length (the force follows the slip instantly).
* **Axle force.** ``F_ext`` [N] (default 0) is a force on the axle along +x (a
  drawbar pull or push); it is the "other forces" term of the ideal-rolling
  closed form.
* **Torque.** ``tau`` [N m] is either a constant or a callable ``tau(t, state)``.
* **Slip near zero speed** is regularised by the traction model's ``v_eps``
  (see :mod:`wmr_models.traction`); the steady-slip analysis below assumes
  ``max(|r theta_dot|, |x_dot|) >= v_eps``, where the regularisation is inactive.

Ideal rolling
-------------
With ``x_ddot = r theta_ddot`` and ``F_t`` eliminated::

    a = (tau / r + F_ext - M_w g sin(beta)) / (M_w + J_w / r^2)

and the ground must supply ``F_t = tau / r - J_w a / r^2``: the wheel rolls
without (much) slip only while ``|F_t| / N`` stays well below ``mu_peak``.

Steady slip and its stability (travel in +x, ``x_dot = v > 0``)
---------------------------------------------------------------
With ``s = r theta_dot`` the wheel's surface speed, the slip is a function of
the speed ratio ``rho = s / v`` alone: ``lambda = 1 - 1/rho`` when driving
(``rho >= 1``) and ``lambda = rho - 1`` when braking (``rho < 1``). At a constant
torque both speeds change at constant rates (``F_t`` depends on ``lambda`` only),
so ``rho`` obeys::

    rho_dot = (s_dot - rho v_dot) / v,
    s_dot = r (tau - r F_t) / J_w,   v_dot = (F_t + F_ext) / M_w - g sin(beta)

A *steady slip* ``lambda*`` (speeds growing in proportion) is a zero of
``s_dot - rho v_dot``; it needs the torque::

    tau*(lambda) = r F_t + (J_w rho / r) v_dot                 (SteadySlip.torque)

Linearising ``rho_dot`` about ``lambda*`` at that fixed torque gives the
eigenvalue of the slip dynamics (the same for ``lambda`` and ``rho``, which are
related by a smooth monotone map)::

    sigma = -(v_dot* + mu'(lambda) lambda_rho N (r^2 / J_w + rho / M_w)) / v     [1/s]

with ``lambda_rho = d lambda / d rho`` = ``(1 - lambda)^2`` (driving) or 1
(braking). Equivalently ``sigma = -(r / (J_w v)) d tau* / d rho``: a steady slip
is stable exactly where the steady torque grows with slip. Consequences:

* on the **rising branch** (``mu' > 0``) of an accelerating wheel
  (``v_dot* >= 0``) ``sigma < 0``: stable;
* on the **falling branch** (``mu' < 0``) ``sigma > 0`` as soon as
  ``|mu'| lambda_rho N (r^2/J_w + rho/M_w) > v_dot*``. For a wheel that carries
  a vehicle (``J_w << M_w r^2``) that is all of the falling branch except a
  sliver next to the peak: the lecture's "after the peak ... unstable". For a
  wheel whose spin inertia dominates (``J_w >> M_w r^2``, e.g. the lecture
  robot's I_i = 2 kg m^2 on r = 0.1 m) a gently falling curve can still give
  stable steady slips: the criterion above decides, not the sign of ``mu'``.
* ``sigma`` scales with ``1/v``: at speed the slip evolves slowly.

The free wheel on an incline (``tau = 0``) is the same analysis; rolling down a
slope it brakes (``lambda < 0``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from wmr_models.errors import (
    ParameterError,
    SimulationError,
    require_finite,
    require_in_range,
    require_positive,
)
from wmr_models.integrate import TimeResponse, integrate, output_times
from wmr_models.omni import G_EARTH
from wmr_models.traction import AdhesionCurve, TractionModel

Torque = float | Callable[[float, np.ndarray], float]


@dataclass(frozen=True)
class SingleWheel:
    """A wheel of radius ``r`` [m] > 0 carrying mass ``M_w`` [kg] > 0 with spin
    inertia ``J_w`` [kg m2] > 0 about its axle."""

    M_w: float
    J_w: float
    r: float

    def __post_init__(self) -> None:
        require_positive("M_w [kg]", self.M_w)
        require_positive("J_w [kg.m2]", self.J_w)
        require_positive("r [m]", self.r)

    @property
    def inertia_ratio(self) -> float:
        """``k = J_w / (M_w r^2)`` [1]: 0.5 for a uniform disc carrying only itself."""
        return self.J_w / (self.M_w * self.r**2)

    @property
    def effective_mass(self) -> float:
        """Ideal-rolling inertia along x, ``M_w + J_w / r^2`` [kg]."""
        return self.M_w + self.J_w / self.r**2


def _check_incline(beta: float, g: float) -> None:
    require_in_range("beta [rad]", beta, -math.pi / 2, math.pi / 2, lo_open=True, hi_open=True)
    require_positive("g [m/s2]", g)


def normal_load(wheel: SingleWheel, beta: float = 0.0, g: float = G_EARTH) -> float:
    """``N = M_w g cos(beta)`` [N]."""
    _check_incline(beta, g)
    return wheel.M_w * g * math.cos(beta)


# --------------------------------------------------------------------------- ideal rolling


def ideal_rolling_acceleration(
    wheel: SingleWheel, tau: float = 0.0, beta: float = 0.0, g: float = G_EARTH, F_ext: float = 0.0
) -> float:
    """``a = (tau/r + F_ext - M_w g sin(beta)) / (M_w + J_w/r^2)`` [m/s2] (no slip)."""
    _check_incline(beta, g)
    drive = float(tau) / wheel.r + float(F_ext) - wheel.M_w * g * math.sin(beta)
    return drive / wheel.effective_mass


def ideal_rolling_traction(
    wheel: SingleWheel, tau: float = 0.0, beta: float = 0.0, g: float = G_EARTH, F_ext: float = 0.0
) -> float:
    """Tractive force [N] the ground must supply for rolling without slip."""
    a = ideal_rolling_acceleration(wheel, tau, beta, g, F_ext)
    return float(tau) / wheel.r - wheel.J_w * a / wheel.r**2


# --------------------------------------------------------------------------- dynamics with slip


def _torque(tau: Torque, t: float, state: np.ndarray) -> float:
    return float(tau(t, state)) if callable(tau) else float(tau)


def _check_traction(wheel: SingleWheel, traction: TractionModel) -> None:
    if abs(traction.r - wheel.r) > 1e-12 * wheel.r:
        raise ParameterError("traction.r [m]", traction.r, f"equal to the wheel radius {wheel.r}")


def accelerations(
    wheel: SingleWheel,
    traction: TractionModel,
    state: ArrayLike,
    tau: float,
    beta: float = 0.0,
    g: float = G_EARTH,
    F_ext: float = 0.0,
) -> tuple[float, float, float, float, float]:
    """``(x_ddot, theta_ddot, F_t, slip, mu)`` at one state (unchecked fast path)."""
    _, x_dot, _, theta_dot = state
    N = wheel.M_w * g * math.cos(beta)
    F, lam, mu = traction.evaluate(theta_dot, x_dot, N)
    x_ddot = (F + F_ext) / wheel.M_w - g * math.sin(beta)
    theta_ddot = (tau - F * wheel.r) / wheel.J_w
    return x_ddot, theta_ddot, float(F), float(lam), float(mu)


def rhs(
    t: float,
    state: np.ndarray,
    wheel: SingleWheel,
    traction: TractionModel,
    tau: Torque = 0.0,
    beta: float = 0.0,
    g: float = G_EARTH,
    F_ext: float = 0.0,
) -> np.ndarray:
    """``d/dt (x, x_dot, theta, theta_dot)`` for ``solve_ivp`` (module docstring)."""
    x_ddot, theta_ddot, _, _, _ = accelerations(
        wheel, traction, state, _torque(tau, t, state), beta, g, F_ext
    )
    return np.array([state[1], x_ddot, state[3], theta_ddot])


@dataclass(kw_only=True)
class SingleWheelResult(TimeResponse):
    """Time series of a run (arrays over ``t`` [s]; status from :class:`TimeResponse`)."""

    x: np.ndarray  # [m]
    x_dot: np.ndarray  # [m/s]
    theta: np.ndarray  # [rad]
    theta_dot: np.ndarray  # [rad/s]
    x_ddot: np.ndarray  # [m/s2]
    theta_ddot: np.ndarray  # [rad/s2]
    F_t: np.ndarray  # [N]
    slip: np.ndarray  # [1]
    mu: np.ndarray  # [1]
    tau: np.ndarray  # [N m]


def simulate(
    wheel: SingleWheel,
    traction: TractionModel,
    tau: Torque = 0.0,
    t_end: float = 2.0,
    x0: ArrayLike = (0.0, 0.0, 0.0, 0.0),
    beta: float = 0.0,
    g: float = G_EARTH,
    F_ext: float = 0.0,
    dt_out: float = 0.01,
    rtol: float = 1e-9,
    atol: float = 1e-11,
) -> SingleWheelResult:
    """Integrate the wheel with LSODA (the slip force is stiff near zero speed).

    Output times are ``k * dt_out`` (integer counting) up to ``t_end``. Raises
    :class:`SimulationError` (``partial`` = the result so far) if the solver fails.
    """
    _check_traction(wheel, traction)
    _check_incline(beta, g)
    require_positive("t_end [s]", t_end)
    require_positive("dt_out [s]", dt_out)
    require_finite("F_ext [N]", F_ext)
    y0 = np.asarray(x0, dtype=float)
    if y0.shape != (4,) or not np.all(np.isfinite(y0)):
        raise ParameterError("x0", x0, "four finite numbers (x, x_dot, theta, theta_dot)")
    sol = integrate(rhs, y0, output_times(t_end, dt_out), method="LSODA", rtol=rtol, atol=atol,
                    args=(wheel, traction, tau, beta, g, F_ext))
    Y = sol.x
    k = len(sol.t)
    res = SingleWheelResult(
        sol.t, x=Y[:, 0].copy(), x_dot=Y[:, 1].copy(), theta=Y[:, 2].copy(),
        theta_dot=Y[:, 3].copy(), x_ddot=np.zeros(k), theta_ddot=np.zeros(k), F_t=np.zeros(k),
        slip=np.zeros(k), mu=np.zeros(k), tau=np.zeros(k), success=sol.success,
        message=sol.message,
    )
    for i in range(k):
        tq = _torque(tau, float(sol.t[i]), Y[i])
        acc = accelerations(wheel, traction, Y[i], tq, beta, g, F_ext)
        res.x_ddot[i], res.theta_ddot[i], res.F_t[i], res.slip[i], res.mu[i] = acc
        res.tau[i] = tq
    if not sol.success:
        raise SimulationError(sol.message, partial=res)
    return res


# --------------------------------------------------------------------------- curve regions


@dataclass(frozen=True)
class CurveRegions:
    """Intervals of slip magnitude in [0, 1] where ``dmu/dlambda > 0`` (stable)
    and ``< 0`` (unstable); the curves are odd, so the same holds for ``-lambda``."""

    stable: tuple[tuple[float, float], ...]
    unstable: tuple[tuple[float, float], ...]


def curve_regions(curve: AdhesionCurve, n: int = 4001, tol: float = 1e-12) -> CurveRegions:
    """Split [0, 1] by the sign of ``curve.dmu`` (sampled on ``n`` points, sign
    changes refined with ``brentq``). Points with ``|dmu| <= tol`` belong to neither."""
    if n < 3:
        raise ParameterError("n", n, ">= 3")
    s = np.linspace(0.0, 1.0, n)
    d = np.asarray(curve.dmu(s), dtype=float)
    sign = np.where(d > tol, 1, np.where(d < -tol, -1, 0))
    stable: list[tuple[float, float]] = []
    unstable: list[tuple[float, float]] = []

    def edge(i: int) -> float:
        # boundary between samples i and i+1
        a, b = s[i], s[i + 1]
        da, db = d[i], d[i + 1]
        if da * db < 0.0:
            return float(brentq(lambda u: float(curve.dmu(u)), a, b, xtol=1e-14))
        return float(a if sign[i] == 0 else b)

    i = 0
    while i < n:
        if sign[i] == 0:
            i += 1
            continue
        j = i
        while j + 1 < n and sign[j + 1] == sign[i]:
            j += 1
        lo = 0.0 if i == 0 else edge(i - 1)
        hi = 1.0 if j == n - 1 else edge(j)
        (stable if sign[i] > 0 else unstable).append((lo, hi))
        i = j + 1
    return CurveRegions(tuple(stable), tuple(unstable))


# --------------------------------------------------------------------------- steady slip


def speed_ratio(lam: float) -> tuple[float, float]:
    """``(rho, d lambda / d rho)`` for slip ``lam`` in (-1, 1) (module docstring)."""
    lam = require_in_range("slip [1]", lam, -1.0, 1.0, hi_open=True)
    if lam >= 0.0:
        return 1.0 / (1.0 - lam), (1.0 - lam) ** 2
    return 1.0 + lam, 1.0


@dataclass(frozen=True)
class SteadySlip:
    """Steady slips of ``wheel`` with adhesion ``curve`` on a slope ``beta`` [rad] under
    gravity ``g`` [m/s2] and an external force ``F_ext`` [N] on the centre (module
    docstring: travel in +x, torque constant)."""

    wheel: SingleWheel
    curve: AdhesionCurve
    beta: float = 0.0
    g: float = G_EARTH
    F_ext: float = 0.0

    def acceleration(self, lam: float) -> float:
        """Wheel-centre acceleration ``v_dot`` [m/s2] at slip ``lam``."""
        N = normal_load(self.wheel, self.beta, self.g)
        return (float(self.curve.mu(lam)) * N + self.F_ext) / self.wheel.M_w - self.g * math.sin(
            self.beta)

    def torque(self, lam: float) -> float:
        """Constant torque [N m] under which slip ``lam`` is steady (travel in +x)."""
        rho, _ = speed_ratio(lam)
        F = float(self.curve.mu(lam)) * normal_load(self.wheel, self.beta, self.g)
        return self.wheel.r * F + self.wheel.J_w * rho * self.acceleration(lam) / self.wheel.r

    def slips(self, tau: float, n: int = 4001) -> list[float]:
        """All steady slips in (-1, 1) at constant torque ``tau`` (sign changes of
        ``torque - tau`` on ``n`` samples, refined with ``brentq``), ascending."""
        lam = np.linspace(-1.0, 1.0, n)[:-1]
        lam[-1] = min(lam[-1], 1.0 - 1e-9)

        def f(u: float) -> float:
            return self.torque(u) - tau

        vals = np.array([f(u) for u in lam])
        roots: list[float] = []
        for i in range(len(lam) - 1):
            if vals[i] == 0.0:
                roots.append(float(lam[i]))
            elif vals[i] * vals[i + 1] < 0.0:
                roots.append(float(brentq(f, lam[i], lam[i + 1], xtol=1e-14)))
        return roots

    def eigenvalue(self, lam: float, v: float) -> float:
        """Eigenvalue ``sigma`` [1/s] of the slip dynamics about the steady slip ``lam``
        at its own constant torque ``torque(lam)`` and wheel-centre speed ``v`` > 0.

        ``sigma < 0``: a perturbed slip returns; ``sigma > 0``: it runs away.
        """
        require_positive("v [m/s]", v)
        rho, dlam_drho = speed_ratio(lam)
        N = normal_load(self.wheel, self.beta, self.g)
        F_rho = float(self.curve.dmu(lam)) * dlam_drho * N
        w = self.wheel
        return -(self.acceleration(lam) + F_rho * (w.r**2 / w.J_w + rho / w.M_w)) / v
