r"""Wheel slip and traction (lecture 1, "Modeling of wheel slip").

Slip
----
The lecture defines, for a wheel of radius ``r`` spinning at ``theta_dot`` whose
centre moves at ``v`` (so ``omega* = v / r``):

.. math::

    \lambda = \frac{\dot\theta - \omega^*}{y}, \qquad
    y = \max(\dot\theta, \omega^*)

which lies in [-1, 1] for non-negative speeds: 0 is pure rolling, +1 is
spinning in place (driving), -1 is a locked wheel sliding (braking).

Modelling choices the notes leave open (stated here and in the README):

* **Both signs of speed.** We use the surface speed ``s = r*theta_dot`` and
  ``lambda = (s - v) / max(|s|, |v|)``. For non-negative speeds this is the
  lecture's definition. In general the sign of ``lambda`` is the sign of the
  slip velocity ``s - v`` along the +rolling direction, i.e. the direction of
  the force: driving forwards gives ``lambda > 0`` and a forward force,
  driving backwards (``s < v < 0``) gives ``lambda < 0`` and a backward force;
  ``|lambda|`` is the lecture's slip magnitude either way (the model is
  mirror-symmetric). When ``s`` and ``v`` have opposite signs the ratio leaves
  [-1, 1] (up to 2); we clip it to [-1, 1]: the wheel is then fully slipping,
  the adhesion is that of full slip.
* **Regularisation at zero speed.** The denominator becomes
  ``max(|s|, |v|, v_eps)`` with ``v_eps`` = 0.1 m/s by default. Below
  ``v_eps`` the slip, and hence the force, grows linearly with the slip
  velocity ``s - v``: a viscous-like law of slope ``mu'(0) N / v_eps``. The
  notes give no value; 0.1 m/s keeps the contact time constant of the
  lecture's robot near 1 ms, so an explicit co-simulation step of 1 ms stays
  stable where an omni wheel's rolling speed crosses zero (it does twice per
  revolution on a circle). Smaller ``v_eps`` is more faithful at low speed and
  stiffer: see PITFALLS.md for what 1e-3 rad/s does.
* **Sign of the force.** ``F_t = mu(lambda) * N`` with ``mu`` an odd function of
  ``lambda``: the force on the wheel at the contact opposes the slip velocity
  of the contact point (``v - s``). Positive ``F_t`` pushes the wheel centre
  forward along its rolling direction and brakes the wheel's spin.

Adhesion curves ``mu(lambda)`` (all odd, defined on [-1, 1]; ``s = |lambda|``):

* :class:`PeakedCurve` (model 0, "lecture style", after the typical curve of
  the lecture's Fig. 10 / Dugoff et al. 1970): parameters ``mu_peak``,
  ``slip_peak`` and ``slide_ratio = mu(1)/mu_peak``. A parabola rises from 0
  with slope ``2 mu_peak / slip_peak`` to the peak (zero slope there: stable
  region), then a cubic smooth-step falls to ``slide_ratio*mu_peak`` at full
  slip (zero slope there): the unstable region. C1 everywhere.
* :class:`Burckhardt` (model 1): ``mu = c1 (1 - exp(-c2 s)) - c3 s``, dry
  asphalt coefficients by default (c1 = 1.2801, c2 = 23.99, c3 = 0.52).
* :class:`Pacejka` (model 2), magic formula with ``D = mu_peak``:
  ``mu = D sin(C atan(B s - E (B s - atan(B s))))``.
* :class:`Dugoff` (model 3): longitudinal Dugoff tyre model with the
  longitudinal stiffness proportional to the load (``C_s = c_stiff * N``):
  ``kappa = s/(1-s)``, ``z = mu_peak/(2 c_stiff kappa)``, ``mu = c_stiff kappa``
  for ``z >= 1`` else ``mu_peak (1 - z/2)``. Plain Dugoff saturates at
  ``mu_peak`` and has **no peak and no unstable region**. Dugoff's friction
  reduction with slip speed is available as ``decay``: the friction level
  becomes ``mu_peak (1 - decay * s)``, which gives a falling branch. With
  ``decay = 0`` (default) the model is plain Dugoff.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike

from wmr_models.errors import ParameterError, require_in_range, require_positive

#: Default regularisation speed of the slip denominator [m/s].
V_EPS_DEFAULT = 0.1


def slip_ratio(omega: ArrayLike, v: ArrayLike, r: float, v_eps: float = V_EPS_DEFAULT):
    """Longitudinal slip ``lambda`` in [-1, 1] (see the module docstring).

    Parameters
    ----------
    omega:
        Wheel spin rate ``theta_dot`` [rad/s].
    v:
        Wheel-centre velocity along the rolling direction [m/s].
    r:
        Wheel radius [m], > 0.
    v_eps:
        Regularisation speed [m/s], > 0.

    Python floats take a scalar path with the same arithmetic (bit-identical).
    """
    if type(omega) is float and type(v) is float:
        sf = omega * r
        den_f = max(abs(sf), abs(v), v_eps)
        return min(max((sf - v) / den_f, -1.0), 1.0)
    s = np.asarray(omega, dtype=float) * r
    v = np.asarray(v, dtype=float)
    den = np.maximum(np.maximum(np.abs(s), np.abs(v)), v_eps)
    lam = np.clip((s - v) / den, -1.0, 1.0)
    return lam if lam.ndim else float(lam)


class AdhesionCurve(Protocol):
    """An odd adhesion curve ``mu(lambda)`` on [-1, 1] (dimensionless)."""

    def mu(self, slip: ArrayLike) -> np.ndarray | float: ...

    def dmu(self, slip: ArrayLike) -> np.ndarray | float: ...


def _sign(x: float) -> float:
    """``np.sign`` of a Python float (nan stays nan)."""
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else (0.0 if x == 0.0 else x))


def _odd(fn, slip: ArrayLike):
    if type(slip) is float:  # scalar path (fn takes floats too), same arithmetic
        return _sign(slip) * float(fn(min(abs(slip), 1.0)))
    lam = np.asarray(slip, dtype=float)
    out = np.sign(lam) * fn(np.minimum(np.abs(lam), 1.0))
    return out if out.ndim else float(out)


def _even(fn, slip: ArrayLike):
    if type(slip) is float:  # scalar path, same arithmetic
        return float(fn(min(abs(slip), 1.0)))
    lam = np.asarray(slip, dtype=float)
    out = fn(np.minimum(np.abs(lam), 1.0))
    return out if out.ndim else float(out)


@dataclass(frozen=True)
class PeakedCurve:
    """Lecture-style peaked curve set by ``(mu_peak, slip_peak)`` (model 0).

    ``mu_peak`` [1] in (0, 2], ``slip_peak`` [1] in (0, 1), ``slide_ratio`` [1]
    in (0, 1]: adhesion at full slip as a fraction of the peak.
    """

    mu_peak: float = 0.8
    slip_peak: float = 0.1
    slide_ratio: float = 0.7

    def __post_init__(self) -> None:
        require_in_range("mu_peak [1]", self.mu_peak, 0.0, 2.0, lo_open=True)
        require_in_range("slip_peak [1]", self.slip_peak, 0.0, 1.0, lo_open=True, hi_open=True)
        require_in_range("slide_ratio [1]", self.slide_ratio, 0.0, 1.0, lo_open=True)

    def _mu_pos(self, s: np.ndarray) -> np.ndarray:
        if type(s) is float:  # scalar path: only the branch that is used
            if s <= self.slip_peak:
                x = s / self.slip_peak
                return self.mu_peak * x * (2.0 - x)
            y = (s - self.slip_peak) / (1.0 - self.slip_peak)
            return self.mu_peak * (1.0 - (1.0 - self.slide_ratio) * y * y * (3.0 - 2.0 * y))
        x = s / self.slip_peak
        y = (s - self.slip_peak) / (1.0 - self.slip_peak)
        rise = self.mu_peak * x * (2.0 - x)
        fall = self.mu_peak * (1.0 - (1.0 - self.slide_ratio) * y * y * (3.0 - 2.0 * y))
        return np.where(s <= self.slip_peak, rise, fall)

    def _dmu_pos(self, s: np.ndarray) -> np.ndarray:
        if type(s) is float:  # scalar path: only the branch that is used
            if s <= self.slip_peak:
                return self.mu_peak * (2.0 - 2.0 * (s / self.slip_peak)) / self.slip_peak
            y = (s - self.slip_peak) / (1.0 - self.slip_peak)
            return -self.mu_peak * (1.0 - self.slide_ratio) * 6.0 * y * (1.0 - y) / (
                1.0 - self.slip_peak)
        x = s / self.slip_peak
        y = (s - self.slip_peak) / (1.0 - self.slip_peak)
        rise = self.mu_peak * (2.0 - 2.0 * x) / self.slip_peak
        fall = -self.mu_peak * (1.0 - self.slide_ratio) * 6.0 * y * (1.0 - y) / (
            1.0 - self.slip_peak
        )
        return np.where(s <= self.slip_peak, rise, fall)

    def mu(self, slip: ArrayLike):
        return _odd(self._mu_pos, slip)

    def dmu(self, slip: ArrayLike):
        return _even(self._dmu_pos, slip)


@dataclass(frozen=True)
class Burckhardt:
    """Burckhardt curve ``mu = c1 (1 - exp(-c2 s)) - c3 s`` (model 1); c1, c2 > 0, c3 >= 0."""

    c1: float = 1.2801
    c2: float = 23.99
    c3: float = 0.52

    def __post_init__(self) -> None:
        require_positive("c1 [1]", self.c1)
        require_positive("c2 [1]", self.c2)
        require_in_range("c3 [1]", self.c3, 0.0, math.inf)
        if self.c1 * (1.0 - math.exp(-self.c2)) - self.c3 <= 0.0:
            raise ParameterError("c3 [1]", self.c3, "< c1 (1 - exp(-c2))", "mu(1) must be > 0")

    def mu(self, slip: ArrayLike):
        return _odd(lambda s: self.c1 * (1.0 - np.exp(-self.c2 * s)) - self.c3 * s, slip)

    def dmu(self, slip: ArrayLike):
        return _even(lambda s: self.c1 * self.c2 * np.exp(-self.c2 * s) - self.c3, slip)


@dataclass(frozen=True)
class Pacejka:
    """Magic formula ``mu = D sin(C atan(B s - E (B s - atan(B s))))``, ``D = mu_peak`` (model 2).

    Defaults B = 10, C = 1.9, E = 0.97 (a common dry-road longitudinal set).
    """

    mu_peak: float = 0.8
    B: float = 10.0
    C: float = 1.9
    E: float = 0.97

    def __post_init__(self) -> None:
        require_in_range("mu_peak [1]", self.mu_peak, 0.0, 2.0, lo_open=True)
        require_positive("B [1]", self.B)
        require_in_range("C [1]", self.C, 0.0, 2.0, lo_open=True)
        require_in_range("E [1]", self.E, -math.inf, 1.0)

    def _phi(self, s: np.ndarray) -> np.ndarray:
        bs = self.B * s
        return bs - self.E * (bs - np.arctan(bs))

    def mu(self, slip: ArrayLike):
        return _odd(lambda s: self.mu_peak * np.sin(self.C * np.arctan(self._phi(s))), slip)

    def dmu(self, slip: ArrayLike):
        def d(s: np.ndarray) -> np.ndarray:
            bs = self.B * s
            phi = self._phi(s)
            dphi = self.B * (1.0 - self.E + self.E / (1.0 + bs * bs))
            return self.mu_peak * np.cos(self.C * np.arctan(phi)) * self.C * dphi / (1 + phi * phi)

        return _even(d, slip)


@dataclass(frozen=True)
class Dugoff:
    """Longitudinal Dugoff model with load-proportional stiffness (model 3).

    ``mu_peak`` [1] friction level, ``c_stiff`` [1] longitudinal stiffness per
    unit load (C_s / N), ``decay`` [1] in [0, 1): friction reduction with slip.
    """

    mu_peak: float = 0.8
    c_stiff: float = 10.0
    decay: float = 0.0

    def __post_init__(self) -> None:
        require_in_range("mu_peak [1]", self.mu_peak, 0.0, 2.0, lo_open=True)
        require_positive("c_stiff [1]", self.c_stiff)
        require_in_range("decay [1]", self.decay, 0.0, 1.0, hi_open=True)

    def _mu_pos(self, s: np.ndarray) -> np.ndarray:
        level = self.mu_peak * (1.0 - self.decay * s)
        with np.errstate(divide="ignore", invalid="ignore"):
            kappa = s / np.maximum(1.0 - s, 1e-300)
            z = level / (2.0 * self.c_stiff * np.maximum(kappa, 1e-300))
        linear = self.c_stiff * kappa
        saturated = level * (1.0 - 0.5 * z)
        return np.where(z >= 1.0, linear, saturated)

    def mu(self, slip: ArrayLike):
        return _odd(self._mu_pos, slip)

    def dmu(self, slip: ArrayLike, h: float = 1e-6):
        """Derivative by central differences (the model is only piecewise smooth)."""
        lam = np.asarray(slip, dtype=float)
        out = (np.asarray(self.mu(lam + h)) - np.asarray(self.mu(lam - h))) / (2 * h)
        return out if out.ndim else float(out)


#: Integer codes of the ``model`` parameter (INTERFACES.md, WheelTraction).
MODEL_CODES: dict[int, type] = {0: PeakedCurve, 1: Burckhardt, 2: Pacejka, 3: Dugoff}


def make_curve(model: int, **params: float) -> AdhesionCurve:
    """Build the adhesion curve with integer code ``model`` from keyword parameters.

    Unknown keywords for that model raise ``TypeError`` naming them.
    """
    if model not in MODEL_CODES:
        raise ParameterError("model", model, f"one of {sorted(MODEL_CODES)}")
    cls = MODEL_CODES[model]
    fields = cls.__dataclass_fields__
    unknown = sorted(set(params) - set(fields))
    if unknown:
        raise TypeError(
            f"adhesion model {model} ({cls.__name__}) has no parameter(s) {unknown}; "
            f"allowed: {sorted(fields)}"
        )
    return cls(**params)


def peak_of(curve: AdhesionCurve, n: int = 20001) -> tuple[float, float]:
    """Return ``(slip, mu)`` at the maximum of ``curve`` on [0, 1] (dense sampling)."""
    s = np.linspace(0.0, 1.0, n)
    m = np.asarray(curve.mu(s))
    k = int(np.argmax(m))
    return float(s[k]), float(m[k])


@dataclass(frozen=True)
class TractionModel:
    """Traction at one wheel: slip -> adhesion -> force ``F_t = mu(lambda) N``.

    ``r`` wheel radius [m] > 0; ``v_eps`` regularisation speed [m/s] > 0.
    """

    curve: AdhesionCurve
    r: float = 0.1
    v_eps: float = V_EPS_DEFAULT

    def __post_init__(self) -> None:
        require_positive("r [m]", self.r)
        require_positive("v_eps [m/s]", self.v_eps)

    def evaluate(self, omega: ArrayLike, v_roll: ArrayLike, N: ArrayLike):
        """Return ``(F_t [N], slip [1], mu [1])`` for spin rate, rolling speed and load.

        A negative load (wheel lifted off) gives zero force. Python floats take
        the scalar path of :func:`slip_ratio` and the curves (bit-identical).
        """
        if type(omega) is float and type(v_roll) is float and type(N) is float:
            lam_f = slip_ratio(omega, v_roll, self.r, self.v_eps)
            mu_f = float(self.curve.mu(lam_f))
            return mu_f * max(N, 0.0), lam_f, mu_f
        lam = slip_ratio(omega, v_roll, self.r, self.v_eps)
        mu = self.curve.mu(lam)
        force = mu * np.maximum(np.asarray(N, dtype=float), 0.0)
        if np.ndim(force) == 0:
            force = float(force)
        return force, lam, mu


def traction_partials(model: TractionModel, omega: float, v: float, N: float
                      ) -> tuple[float, float]:
    """``(dF_t/domega [N s/rad], dF_t/dv [N s/m])`` of :meth:`TractionModel.evaluate` (scalars).

    The interface Jacobian of the algebraic slip law, for a coupling that
    linearises ``F_t`` over a communication step (OmniPlatform's
    ``dF_t_domega``/``dF_t_dv_roll`` inputs). Where the slip is clipped or the
    load negative both are 0. The denominator ``max(|s|, |v|, v_eps)`` is
    differentiated on its active branch (at a tie: ``v_eps`` before ``|s|``
    before ``|v|``).
    """
    r = model.r
    s = omega * r
    a_s, a_v, eps = abs(s), abs(v), model.v_eps
    den = max(a_s, a_v, eps)
    raw = (s - v) / den
    if N <= 0.0 or abs(raw) >= 1.0:
        return 0.0, 0.0
    if den == eps:
        dl_ds, dl_dv = 1.0 / den, -1.0 / den
    elif den == a_s:  # lambda = (s - v) / |s|
        dl_ds, dl_dv = math.copysign(1.0, s) * v / (s * s), -1.0 / den
    else:  # lambda = (s - v) / |v|
        dl_ds, dl_dv = 1.0 / den, -math.copysign(1.0, v) * s / (v * v)
    k = float(model.curve.dmu(raw)) * N
    return k * dl_ds * r, k * dl_dv


# --------------------------------------------------------------------------- transient slip
@dataclass(frozen=True)
class TransientTraction:
    """Transient-slip (relaxation-length) traction: the slip is a state ``kappa``.

    The lecture's slip is algebraic: ``F_t`` follows ``omega`` and ``v`` with
    no lag, and where a wheel rolls slower than ``v_eps`` it is a stiff
    viscous law (slope ``mu'(0) N / v_eps``) that an explicit co-simulation
    step must resolve. Real contacts build the slip up over a rolling distance,
    the relaxation length ``sigma`` [m] (Pacejka, *Tire and Vehicle Dynamics*,
    ch. 7: ``sigma dkappa/dt + |V| kappa = V_slip``). Choice made here, so that the
    steady state is the lecture's slip exactly::

        sigma dkappa/dt = (s - v) - D kappa,   s = r omega,   D = max(|s|, |v|, v_eps)
        F_t = mu(clip(kappa, -1, 1)) max(N, 0)

    For constant ``omega`` and ``v``, ``kappa`` relaxes to
    ``(s - v) / D`` (the unclipped slip of :func:`slip_ratio`) with the time
    constant ``sigma / D``, i.e. over a rolling distance ``sigma``; as
    ``sigma -> 0`` the model becomes the algebraic one. ``F_t`` no longer
    feeds through from ``omega`` and ``v`` (only from ``N``), so the stiff
    viscous mode is replaced by the contact's compliance ``mu'(0) N / sigma``
    [N/m]. ``sigma`` [m] > 0 (no value in the notes; the cases state theirs).
    """

    traction: TractionModel
    sigma: float

    def __post_init__(self) -> None:
        require_positive("sigma [m]", self.sigma)

    def slip_rate(self, kappa: ArrayLike, omega: ArrayLike, v: ArrayLike):
        """``dkappa/dt`` [1/s] (scalars or arrays of the same shape)."""
        s = np.asarray(omega, dtype=float) * self.traction.r
        v = np.asarray(v, dtype=float)
        den = np.maximum(np.maximum(np.abs(s), np.abs(v)), self.traction.v_eps)
        out = ((s - v) - den * np.asarray(kappa, dtype=float)) / self.sigma
        return out if out.ndim else float(out)

    def advance(self, kappa: float, omega: float, v: float, h: float) -> float:
        """``kappa`` after ``h`` [s] with ``omega`` and ``v`` held (exact solution)."""
        s = omega * self.traction.r
        den = max(abs(s), abs(v), self.traction.v_eps)
        target = (s - v) / den
        return target + (kappa - target) * math.exp(-den * h / self.sigma)

    def evaluate(self, kappa: float, N: float) -> tuple[float, float, float]:
        """``(F_t [N], slip [1], mu [1])`` for slip state ``kappa`` and load ``N``."""
        lam = min(max(kappa, -1.0), 1.0)
        mu = float(self.traction.curve.mu(lam))
        return mu * max(N, 0.0), lam, mu


def combined_slip_traction(
    curve: AdhesionCurve,
    omega: float,
    v_roll: float,
    v_lat: float,
    N: float,
    r: float,
    v_eps: float = V_EPS_DEFAULT,
) -> tuple[float, float, float, float, float]:
    """Combined longitudinal and lateral traction on a friction circle (scalars).

    Returns ``(F_t [N], F_lat [N], slip [1], slip_lat [1], mu [1])``.

    Modelling choice (the notes treat longitudinal slip only): an isotropic
    *friction circle on the adhesion curve*. With the longitudinal slip
    ``slip`` of :func:`slip_ratio` and the lateral slip
    ``slip_lat = -v_lat / max(|r omega|, |v_roll|, v_eps)`` (same
    denominator; ``v_lat`` is the lateral sliding velocity of the contact
    point, m/s), the resultant slip ``s = |(slip, slip_lat)|`` (scaled back
    to 1 when it exceeds 1: full sliding) gives ``mu = mu(s)`` from the same
    curve, and the force ``mu N`` points along the slip vector:
    ``F_t = mu N slip / s``, ``F_lat = mu N slip_lat / s``, so
    ``|(F_t, F_lat)| <= mu_peak N`` and the force opposes the sliding velocity.

    With ``v_lat == 0`` the result is :meth:`TractionModel.evaluate`'s, bit for
    bit (the same operations), and ``F_lat = slip_lat = 0``. A negative load
    gives zero force. ``mu`` is the resultant coefficient |F|/N with the sign
    of ``slip`` (the longitudinal curve's value when ``v_lat == 0``).
    """
    v_lat = float(v_lat)
    lam = slip_ratio(omega, v_roll, r, v_eps)
    load = max(float(N), 0.0)
    if v_lat == 0.0:
        mu = curve.mu(lam)
        return float(mu * load), 0.0, lam, 0.0, float(mu)
    den = max(abs(float(omega) * r), abs(float(v_roll)), v_eps)
    lam_y = -v_lat / den
    lam_x = (float(omega) * r - float(v_roll)) / den
    s = math.hypot(lam_x, lam_y)
    if s > 1.0:
        lam_x, lam_y, s = lam_x / s, lam_y / s, 1.0
    mu = float(curve.mu(s))
    if s == 0.0:
        return 0.0, 0.0, lam_x, lam_y, 0.0
    return mu * load * lam_x / s, mu * load * lam_y / s, lam_x, lam_y, math.copysign(mu, lam_x)


def combined_slip_partials(
    curve: AdhesionCurve,
    omega: float,
    v_roll: float,
    v_lat: float,
    N: float,
    r: float,
    v_eps: float = V_EPS_DEFAULT,
) -> tuple[float, float, float, float, float, float, float, float]:
    """Interface Jacobian of :func:`combined_slip_traction` (scalars).

    Returns ``(dF_t/domega, dF_t/dv_roll, dF_t/dv_lat, dF_lat/domega,
    dF_lat/dv_roll, dF_lat/dv_lat, dF_t/dN, dF_lat/dN)`` (N s/rad, N s/m,
    N s/m, ..., 1, 1), for a coupling that integrates the linearised traction
    inside another component's step (WMR3Platform). The force is linear in
    the load (``F = N m(omega, v_roll, v_lat)`` for ``N >= 0``), so
    ``dF/dN = m`` exactly, also at ``N = 0`` (a wheel that touches down
    inside the step gets its traction coefficient). The velocity partials
    are central differences with steps ``1e-7 max(v_eps, |v|)`` (the law
    has kinks where the slip denominator switches branch and where the slip
    is clipped: a difference there gives the mean of the two slopes); their
    truncation error is below 1e-6 of the slope on the smooth branches
    (tested against the longitudinal closed form, :func:`traction_partials`).
    """
    load = max(float(N), 0.0)
    x = [float(omega), float(v_roll), float(v_lat)]
    scale = (max(v_eps, abs(x[0]) * r) / r, max(v_eps, abs(x[1])), max(v_eps, abs(x[2])))
    d: list[float] = [0.0] * 6
    for k in range(3):
        hk = 1e-7 * scale[k]
        xp, xm = list(x), list(x)
        xp[k] += hk
        xm[k] -= hk
        fp = combined_slip_traction(curve, xp[0], xp[1], xp[2], 1.0, r, v_eps)
        fm = combined_slip_traction(curve, xm[0], xm[1], xm[2], 1.0, r, v_eps)
        d[k] = load * (fp[0] - fm[0]) / (2.0 * hk)
        d[3 + k] = load * (fp[1] - fm[1]) / (2.0 * hk)
    m_t, m_lat, *_ = combined_slip_traction(curve, x[0], x[1], x[2], 1.0, r, v_eps)
    return d[0], d[1], d[2], d[3], d[4], d[5], float(m_t), float(m_lat)
