r"""Force-angle tip-over stability measure (Papadopoulos and Rey, 1996), in 3-D.

Lecture notes: "STABILITY ANALYSIS - FORCE-ANGLE STABILITY MEASURE (FOR WMR)".

Definitions (``p_i`` support points, ``p_c`` centre of mass, all in one frame):

* tip-over axis ``a_i = p_{i+1} - p_i`` (axis ``i`` joins contact ``i`` and
  ``i+1``, indices cyclic; 0-based in arrays, so axis ``n-1`` joins the last
  contact to the first), unit ``â_i``;
* axis normal ``l_i = (I - â_i â_i^T)(p_{i+1} - p_c)``: the shortest vector
  *from the CoM to the axis line* (the paper's convention);
* ``f_i = (I - â_i â_i^T) f_r`` and ``n_i = (â_i â_i^T) n_r``;
* ``f_i* = f_i + (l̂_i x n_i) / |l_i|``: the moment about the axis replaced by
  the equivalent force couple (a force at the CoM, normal to ``l_i``, whose
  moment about the axis line equals ``n_i``);
* ``theta_i = sigma_i * angle(f_i*, l̂_i)`` in ``(-pi, pi]``, computed as
  ``atan2(s (l̂_i x f_i*) . â_i, l̂_i . f_i*)``;
* :math:`\xi = \min_i(\theta_i)\, \lVert f_r \rVert` [N] (rad x N),
  ``critical_axis = argmin``, ``tipover = xi <= 0``.

Sign convention (positive = stable). For contacts ordered counter-clockwise
seen from "up" (``s = +1``), the force points into the support polygon when it
is rotated from ``l̂_i`` about ``+â_i`` by a positive angle, i.e. when
``(l̂_i x f_i*) . â_i > 0``. Papadopoulos and Rey number the contacts
*clockwise* seen from above, which flips ``â_i``; in that numbering the same
rule reads "sigma = +1 when ``(f̂_i* x l̂_i) . â_i > 0``" (as it is usually
quoted; not checked against the text of the paper, which was not available
here). Here either order is accepted:
``s = sign(N . up)`` where ``N = sum_i p_i x p_{i+1}`` (Newell normal of the
polygon, pointing up for counter-clockwise order) and ``up`` is the given
``up`` vector or, by default, the direction from the polygon centroid to the
CoM. Reversing the order changes only which index names an axis, never a
value: ``l_i``, ``f_i``, ``n_i`` and ``f_i*`` do not depend on the sign of ``â_i``.
Check: a box at rest on level ground gives ``theta_i = atan(d_i / h) > 0``,
``d_i`` the horizontal distance from the CoM's projection to edge ``i``, ``h``
the CoM height.

Scalar sanity check (level ground, symmetric track ``2w``, CoM height ``h``,
lateral acceleration ``a`` of the CoM, no moment): for the outer axis
``theta = atan(w/h) - atan(a/|g|)``, so tip-over at ``a/|g| = w/h``, and at
rest ``xi = m |g| atan(w/h)``. On a slope ``beta`` about an axis parallel to a
tip-over axis: ``theta = atan(w/h) - beta`` (see :func:`static_tipover_angle`).

Modelling choices the notes leave open:

* Input order: counter-clockwise or clockwise around the support polygon
  (see above); the polygon must be convex in that order (projected onto the
  Newell plane; collinear intermediate points are allowed). Pass the convex
  hull of the contacts that are actually loaded.
* Non-coplanar contacts (uneven terrain, ``n >= 4``) are allowed: each axis is
  the 3-D line through its two contacts, exactly as in the paper.
* Undefined angle: where ``|f_i*|`` vanishes (no net force and no moment, or a
  force along the axis) the angle is undefined; it is *defined as 0* (no
  restoring margin) and no error is raised, so a monitor keeps running through
  e.g. a free-fall instant. With ``f_r = 0`` the measure is ``xi = 0`` and
  ``tipover`` is True ("no load, no margin").
* Optional height weighting (paper's sensitivity to CoM height, default off):
  ``xi = min_i(theta_i |d_i|) |f_r|`` with ``d_i = -l_i + (l_i . f̂_i*) f̂_i*``
  (the component of the CoM-to-axis vector normal to ``f_i*``); ``xi`` is then
  in N.m and ``critical_axis`` is the argmin of ``theta_i |d_i|``.
* ``f_r`` and ``n_r`` exclude the support reactions: gravity + disturbance -
  inertial (d'Alembert), moments about the CoM (:func:`net_force_moment`).

Errors: fewer than 3 contacts, wrong shapes or non-finite input raise
:class:`ParameterError`; coincident consecutive contacts, collinear contacts,
a CoM on a tip-over axis or in the polygon plane without ``up`` raise
:class:`SingularGeometryError`. Tolerances are relative to the polygon size.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from wmr_models.errors import ParameterError, SingularGeometryError, require_positive

__all__ = [
    "ForceAngleResult",
    "ForceAngleSeries",
    "force_angle_measure",
    "force_angle_measure_series",
    "net_force_moment",
    "static_tipover_angle",
]

_GEOM_RTOL = 1e-9  # relative to the polygon size: degenerate-geometry threshold
_FORCE_RTOL = 1e-12  # relative to the load scale: |f_i*| below this -> theta_i = 0


@dataclass(frozen=True)
class ForceAngleResult:
    """Force-angle measure at one instant.

    Attributes
    ----------
    axes:
        (n, 3) unit tip-over axes ``â_i``, from contact ``i`` to ``i+1`` as given [-].
    normals:
        (n, 3) axis normals ``l_i``, from the CoM to axis ``i`` [m].
    f_star:
        (n, 3) effective forces ``f_i*`` [N].
    theta:
        (n,) signed force angles [rad], positive = stable; axis ``i`` joins
        contact ``i`` and ``(i+1) % n`` (0-based).
    xi:
        Overall measure ``min(theta) |f_r|`` [N] (N.m when weighted).
    critical_axis:
        0-based index of the axis with the least margin.
    tipover:
        True when ``xi <= 0``.
    ccw:
        True when the contacts were given counter-clockwise seen from "up".
    """

    axes: NDArray[np.float64]
    normals: NDArray[np.float64]
    f_star: NDArray[np.float64]
    theta: NDArray[np.float64]
    xi: float
    critical_axis: int
    tipover: bool
    ccw: bool


@dataclass(frozen=True)
class ForceAngleSeries:
    """Force-angle measure over T instants: :class:`ForceAngleResult` fields with a leading T axis.

    ``axes``, ``normals``, ``f_star`` are (T, n, 3); ``theta`` is (T, n) [rad];
    ``xi`` (T,) [N]; ``critical_axis`` (T,) int; ``tipover`` and ``ccw`` (T,) bool.
    """

    axes: NDArray[np.float64]
    normals: NDArray[np.float64]
    f_star: NDArray[np.float64]
    theta: NDArray[np.float64]
    xi: NDArray[np.float64]
    critical_axis: NDArray[np.int64]
    tipover: NDArray[np.bool_]
    ccw: NDArray[np.bool_]

    def at(self, k: int) -> ForceAngleResult:
        """The result at time index ``k``."""
        return ForceAngleResult(
            axes=self.axes[k],
            normals=self.normals[k],
            f_star=self.f_star[k],
            theta=self.theta[k],
            xi=float(self.xi[k]),
            critical_axis=int(self.critical_axis[k]),
            tipover=bool(self.tipover[k]),
            ccw=bool(self.ccw[k]),
        )


def _vec(name: str, value: ArrayLike, shape_tail: tuple[int, ...]) -> NDArray[np.float64]:
    """Convert to float array, check trailing shape and finiteness."""
    arr = np.asarray(value, dtype=float)
    if arr.ndim < len(shape_tail) or arr.shape[arr.ndim - len(shape_tail) :] != shape_tail:
        tail = ", ".join(str(s) for s in shape_tail)
        raise ParameterError(name, f"array of shape {arr.shape}", f"of shape (..., {tail})")
    if not np.all(np.isfinite(arr)):
        raise ParameterError(name, "an array with NaN/inf entries", "finite")
    return arr


def _where(bad: NDArray[np.bool_], batched: bool) -> str:
    """Name the first offending sample and axis (for error messages)."""
    idx = np.argwhere(bad)[0]
    if batched:
        return f" (first at time index {int(idx[0])}, axis {int(idx[-1])})"
    return f" (axis {int(idx[-1])})"


def _support_polygon(contacts: NDArray[np.float64], batched: bool):
    """Checked support polygon of ``contacts`` (T, n, 3): (next points, centroid (T, 3),
    size (T,), unit axes a_hat (T, n, 3), unit Newell normal n_hat (T, 3))."""
    nxt = np.roll(contacts, -1, axis=-2)  # p_{i+1}
    centroid = contacts.mean(axis=-2)  # (T, 3)
    size = np.max(np.linalg.norm(contacts - centroid[:, None, :], axis=-1), axis=-1)  # (T,)
    if np.any(size <= 0.0):
        raise SingularGeometryError("all support points coincide; the support polygon is a point")
    a = nxt - contacts
    a_len = np.linalg.norm(a, axis=-1)  # (T, n)
    bad = a_len <= (_GEOM_RTOL * size)[:, None]
    if np.any(bad):
        raise SingularGeometryError(
            "two consecutive support points coincide, so a tip-over axis is undefined"
            + _where(bad, batched)
            + "; drop the duplicate contact"
        )
    a_hat = a / a_len[..., None]

    # Polygon normal (Newell): points up for counter-clockwise order.
    rel = contacts - centroid[:, None, :]
    normal = np.cross(rel, np.roll(rel, -1, axis=-2)).sum(axis=-2)  # (T, 3), 2*area*unit
    area2 = np.linalg.norm(normal, axis=-1)
    spread = np.linalg.svd(rel, compute_uv=False)[:, 1]  # second principal extent
    if np.any(spread <= _GEOM_RTOL * size):
        raise SingularGeometryError(
            "the support points are collinear (support polygon of zero area); "
            "the force-angle measure needs n >= 3 non-collinear contacts"
        )
    if np.any(area2 <= _GEOM_RTOL * size**2):
        raise ParameterError(
            "contacts",
            "a self-intersecting order (zero signed area)",
            "ordered around a convex support polygon (CW or CCW)",
        )
    n_hat = normal / area2[:, None]
    # Convexity in the given order: every turn has the sense of the Newell normal
    # (true for both orientations, since n_hat flips with the order).
    prv = np.roll(contacts, 1, axis=-2)
    turn = np.einsum("tni,ti->tn", np.cross(contacts - prv, nxt - contacts), n_hat)
    bad = turn < -_GEOM_RTOL * size[:, None] ** 2
    if np.any(bad):
        raise ParameterError(
            "contacts",
            "points out of convex order" + _where(bad, batched).replace("axis", "contact"),
            "ordered around a convex support polygon (CW or CCW)",
            hint="pass the convex hull of the loaded contacts, in order",
        )
    return nxt, centroid, size, a_hat, n_hat


def _perp(v: NDArray[np.float64], a_hat: NDArray[np.float64]) -> NDArray[np.float64]:
    """(I - â â^T) v for v of shape (T, n, 3)."""
    return v - np.einsum("tni,tni->tn", v, a_hat)[..., None] * a_hat


def _up_sign(n_hat, com, centroid, up) -> NDArray[np.float64]:
    """+1 where the polygon is counter-clockwise seen from up, else -1 (T,)."""
    if up is None:
        up_dir = com - centroid
        up_what = "the CoM lies in the plane of the support polygon; pass `up`"
    else:
        up_dir = up
        up_what = "`up` is parallel to the support polygon's plane"
    up_dot = np.einsum("ti,ti->t", n_hat, up_dir)
    up_len = np.linalg.norm(up_dir, axis=-1)
    if np.any(np.abs(up_dot) <= _GEOM_RTOL * up_len):
        raise SingularGeometryError(f"cannot tell which side is up: {up_what}")
    return np.sign(up_dot)


def _core(
    contacts: NDArray[np.float64],
    com: NDArray[np.float64],
    f_r: NDArray[np.float64],
    n_r: NDArray[np.float64],
    up: NDArray[np.float64] | None,
    weighted: bool,
    batched: bool,
) -> dict[str, Any]:
    """Vectorised computation; ``contacts`` (T, n, 3), the others (T, 3)."""
    nxt, centroid, size, a_hat, n_hat = _support_polygon(contacts, batched)
    l_vec = _perp(nxt - com[:, None, :], a_hat)
    l_len = np.linalg.norm(l_vec, axis=-1)
    bad = l_len <= (_GEOM_RTOL * size)[:, None]
    if np.any(bad):
        raise SingularGeometryError(
            "the centre of mass lies on a tip-over axis" + _where(bad, batched)
        )
    l_hat = l_vec / l_len[..., None]
    s = _up_sign(n_hat, com, centroid, up)

    f_i = _perp(np.broadcast_to(f_r[:, None, :], a_hat.shape), a_hat)
    n_i = np.einsum("tni,ti->tn", a_hat, n_r)[..., None] * a_hat
    f_star = f_i + np.cross(l_hat, n_i) / l_len[..., None]

    sin_part = s[:, None] * np.einsum("tni,tni->tn", np.cross(l_hat, f_star), a_hat)
    cos_part = np.einsum("tni,tni->tn", l_hat, f_star)
    theta = np.arctan2(sin_part, cos_part)
    f_norm = np.linalg.norm(f_r, axis=-1)  # (T,)
    load = f_norm + np.linalg.norm(n_r, axis=-1) / l_len.min(axis=-1)
    f_star_len = np.linalg.norm(f_star, axis=-1)
    undefined = f_star_len <= _FORCE_RTOL * load[:, None]
    theta = np.where(undefined, 0.0, theta)

    if weighted:
        with np.errstate(invalid="ignore", divide="ignore"):
            f_hat = np.where(undefined[..., None], 0.0, f_star / f_star_len[..., None])
        d = -l_vec + np.einsum("tni,tni->tn", l_vec, f_hat)[..., None] * f_hat
        score = theta * np.linalg.norm(d, axis=-1)
    else:
        score = theta
    critical = np.argmin(score, axis=-1)
    xi = np.take_along_axis(score, critical[:, None], axis=-1)[:, 0] * f_norm
    return {
        "axes": a_hat,
        "normals": l_vec,
        "f_star": f_star,
        "theta": theta,
        "xi": xi,
        "critical_axis": critical.astype(np.int64),
        "tipover": xi <= 0.0,
        "ccw": s > 0,
    }


def _prepare(
    contacts: ArrayLike,
    com: ArrayLike,
    f_r: ArrayLike,
    n_r: ArrayLike,
    up: ArrayLike | None,
    batched: bool,
) -> tuple[NDArray[np.float64], ...]:
    c = _vec("contacts [m]", contacts, (3,))
    if c.ndim < 2 or c.shape[-2] < 3:
        raise ParameterError(
            "contacts [m]",
            f"array of shape {c.shape}",
            "of shape (n, 3) with n >= 3" + (" or (T, n, 3)" if batched else ""),
            hint="the force-angle measure needs a support polygon, at least 3 contacts",
        )
    if c.ndim > (3 if batched else 2):
        raise ParameterError("contacts [m]", f"array of shape {c.shape}", "of shape (n, 3)")
    vecs = [
        _vec("com [m]", com, (3,)),
        _vec("f_r [N]", f_r, (3,)),
        _vec("n_r [N.m]", n_r, (3,)),
    ]
    if up is not None:
        vecs.append(_vec("up [-]", up, (3,)))
    if not batched:
        for name, v in zip(("com", "f_r", "n_r", "up"), vecs, strict=False):
            if v.ndim != 1:
                raise ParameterError(name, f"array of shape {v.shape}", "of shape (3,)")
        return tuple(x[None] for x in (c, *vecs))
    lead = [x.shape[:-1] for x in vecs] + [c.shape[:-2]]
    try:
        shape = np.broadcast_shapes(*lead)
    except ValueError as exc:
        raise ParameterError(
            "time-series inputs", str(lead), "broadcastable leading shapes (T,) or ()"
        ) from exc
    if len(shape) > 1:
        raise ParameterError("time-series inputs", f"leading shape {shape}", "(T,) or ()")
    t = shape[0] if shape else 1
    c = np.broadcast_to(c, (t, *c.shape[-2:]))
    vecs = [np.broadcast_to(v, (t, 3)) for v in vecs]
    return (c, *vecs)


def force_angle_measure(
    contacts: ArrayLike,
    com: ArrayLike,
    f_r: ArrayLike,
    n_r: ArrayLike = (0.0, 0.0, 0.0),
    *,
    up: ArrayLike | None = None,
    weighted: bool = False,
) -> ForceAngleResult:
    """Force-angle stability measure of one support polygon (see module docstring).

    Parameters
    ----------
    contacts:
        (n, 3) support points [m], n >= 3, in order around the convex support
        polygon, counter-clockwise or clockwise (detected).
    com:
        (3,) centre of mass [m].
    f_r:
        (3,) net force at the CoM, support reactions excluded [N].
    n_r:
        (3,) net moment about the CoM, support reactions excluded [N.m].
    up:
        Optional (3,) direction that counts as "up" for the orientation test;
        default: from the polygon centroid towards the CoM.
    weighted:
        Use the paper's CoM-height weighting ``min(theta_i |d_i|) |f_r|``.

    Returns
    -------
    ForceAngleResult
        ``theta[i]`` for the axis from ``contacts[i]`` to ``contacts[(i+1) % n]``.
    """
    c, p, f, m, *u = _prepare(contacts, com, f_r, n_r, up, batched=False)
    out = _core(c, p, f, m, u[0] if u else None, weighted, batched=False)
    return ForceAngleResult(
        axes=out["axes"][0],
        normals=out["normals"][0],
        f_star=out["f_star"][0],
        theta=out["theta"][0],
        xi=float(out["xi"][0]),
        critical_axis=int(out["critical_axis"][0]),
        tipover=bool(out["tipover"][0]),
        ccw=bool(out["ccw"][0]),
    )


def force_angle_measure_series(
    contacts: ArrayLike,
    com: ArrayLike,
    f_r: ArrayLike,
    n_r: ArrayLike = (0.0, 0.0, 0.0),
    *,
    up: ArrayLike | None = None,
    weighted: bool = False,
) -> ForceAngleSeries:
    """Vectorised :func:`force_angle_measure` over T instants.

    ``contacts`` is (T, n, 3) or (n, 3) (fixed polygon); ``com``, ``f_r``,
    ``n_r``, ``up`` are (T, 3) or (3,) (constant). Same n at every instant.
    Errors name the first offending time index.
    """
    c, p, f, m, *u = _prepare(contacts, com, f_r, n_r, up, batched=True)
    return ForceAngleSeries(**_core(c, p, f, m, u[0] if u else None, weighted, batched=True))


def static_tipover_angle(half_track: float, com_height: float) -> float:
    """Static tip-over angle ``atan(half_track / com_height)`` [rad].

    The slope (or lateral-acceleration angle ``atan(a/g)``) at which the force
    angle of a symmetric vehicle about its downhill axis reaches zero.
    ``half_track`` [m]: horizontal distance from the CoM's projection to the
    axis; ``com_height`` [m]: CoM height above the support plane.
    """
    w = require_positive("half_track [m]", half_track)
    h = require_positive("com_height [m]", com_height)
    return math.atan2(w, h)


def net_force_moment(
    mass: float,
    g_vec: ArrayLike,
    accel: ArrayLike,
    F_dist: ArrayLike | None = None,
    M_dist: ArrayLike | None = None,
    inertia_matrix: ArrayLike | None = None,
    alpha: ArrayLike | None = None,
    omega: ArrayLike | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Net force and moment at the CoM for the force-angle measure (d'Alembert).

    ``f_r = m g + F_dist - m a`` [N] and ``n_r = M_dist - (I alpha + omega x I omega)`` [N.m].

    All vectors in one frame (usually the world frame); moments are about the
    CoM, so gravity contributes no moment. ``inertia_matrix`` [kg.m^2] is the
    inertia tensor about the CoM *expressed in that same frame* (rotate a
    body-frame tensor: ``R I_b R^T``); without it the inertial moment is
    omitted (then ``alpha``/``omega`` must be None). ``alpha`` [rad/s^2] and
    ``omega`` [rad/s] default to zero. ``F_dist``/``M_dist`` default to zero.
    Inputs broadcast over a leading time axis: (3,) or (T, 3), inertia (3, 3)
    or (T, 3, 3).
    """
    m = require_positive("mass [kg]", mass)
    g = _vec("g_vec [m/s^2]", g_vec, (3,))
    a = _vec("accel [m/s^2]", accel, (3,))
    fd = np.zeros(3) if F_dist is None else _vec("F_dist [N]", F_dist, (3,))
    md = np.zeros(3) if M_dist is None else _vec("M_dist [N.m]", M_dist, (3,))
    f_r = m * g + fd - m * a
    if inertia_matrix is None:
        if alpha is not None or omega is not None:
            raise ParameterError(
                "inertia_matrix [kg.m^2]", None, "given when alpha or omega is given"
            )
        f_r, n_r = np.broadcast_arrays(f_r, md)
        return np.array(f_r), np.array(n_r)
    inertia = _vec("inertia_matrix [kg.m^2]", inertia_matrix, (3, 3))
    if not np.allclose(inertia, np.swapaxes(inertia, -1, -2), rtol=1e-9, atol=0.0):
        raise ParameterError("inertia_matrix [kg.m^2]", "a non-symmetric matrix", "symmetric")
    if np.any(np.linalg.eigvalsh(inertia) <= 0.0):
        raise ParameterError("inertia_matrix [kg.m^2]", "a matrix", "positive definite")
    al = np.zeros(3) if alpha is None else _vec("alpha [rad/s^2]", alpha, (3,))
    om = np.zeros(3) if omega is None else _vec("omega [rad/s]", omega, (3,))
    i_al = np.einsum("...ij,...j->...i", inertia, al)
    i_om = np.einsum("...ij,...j->...i", inertia, om)
    n_r = md - (i_al + np.cross(om, i_om))
    f_r, n_r = np.broadcast_arrays(f_r, n_r)
    return np.array(f_r), np.array(n_r)


# --------------------------------------------------------------------------- scalar fast path
def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _norm(a) -> float:
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def _triangle_axes(contacts, com):
    """The checked tip-over axes of three contacts in scalars: (unit axes a_hat, axis
    normals l through the CoM, their lengths, +1 / -1 for a CCW / CW order seen from up)."""
    p = [tuple(float(v) for v in c) for c in contacts]
    cen = tuple((p[0][k] + p[1][k] + p[2][k]) / 3.0 for k in range(3))
    rel = [_sub(q, cen) for q in p]
    size = max(_norm(q) for q in rel)
    if size <= 0.0:
        raise SingularGeometryError("all support points coincide; the support polygon is a point")
    tol_len = _GEOM_RTOL * size
    nrm = (0.0, 0.0, 0.0)
    for i in range(3):
        c = _cross(rel[i], rel[(i + 1) % 3])
        nrm = (nrm[0] + c[0], nrm[1] + c[1], nrm[2] + c[2])
    area2 = _norm(nrm)
    a_hat, a_len = [], []
    for i in range(3):
        a = _sub(p[(i + 1) % 3], p[i])
        la = _norm(a)
        if la <= tol_len:
            raise SingularGeometryError(
                "two consecutive support points coincide, so a tip-over axis is undefined"
                f" (axis {i}); drop the duplicate contact")
        a_hat.append((a[0] / la, a[1] / la, a[2] / la))
        a_len.append(la)
    if area2 <= _GEOM_RTOL * size * size:
        raise SingularGeometryError(
            "the support points are collinear (support polygon of zero area); "
            "the force-angle measure needs n >= 3 non-collinear contacts")
    up_dir = _sub(com, cen)
    up_dot = _dot(nrm, up_dir) / area2
    if abs(up_dot) <= _GEOM_RTOL * _norm(up_dir):
        raise SingularGeometryError("cannot tell which side is up: the CoM lies in the plane "
                                    "of the support polygon; pass `up`")
    s = 1.0 if up_dot > 0.0 else -1.0
    ls, l_lens = [], []
    for i in range(3):
        ah = a_hat[i]
        v = _sub(p[(i + 1) % 3], com)
        k = _dot(v, ah)
        lv = (v[0] - k * ah[0], v[1] - k * ah[1], v[2] - k * ah[2])
        ll = _norm(lv)
        if ll <= tol_len:
            raise SingularGeometryError(f"the centre of mass lies on a tip-over axis (axis {i})")
        ls.append(lv)
        l_lens.append(ll)
    return a_hat, ls, l_lens, s


def force_angle_3(contacts, com, f_r, n_r=(0.0, 0.0, 0.0), weighted: bool = False
                  ) -> tuple[tuple[float, float, float], float, int, bool]:
    """:func:`force_angle_measure` for three contacts in scalar ``math``: the per-step path.

    ``contacts``: three (x, y, z) points; ``com``, ``f_r``, ``n_r``: 3-tuples
    (finite; not checked here). Returns ``(theta, xi, critical_axis, tipover)``
    (``critical_axis`` 0-based), equal to the vector form to rounding
    (``tests/test_fast_paths.py``). A triangle is always convex, so the order
    check is not needed; collinear contacts (zero area), coincident contacts
    and a CoM on an axis raise :class:`SingularGeometryError` like the vector form.
    """
    a_hat, ls, l_lens, s = _triangle_axes(contacts, com)
    f_norm = _norm(f_r)
    load = f_norm + _norm(n_r) / min(l_lens)
    theta, score = [], []
    for i in range(3):
        ah, lv, ll = a_hat[i], ls[i], l_lens[i]
        lh = (lv[0] / ll, lv[1] / ll, lv[2] / ll)
        kf = _dot(f_r, ah)
        kn = _dot(ah, n_r)
        cn = _cross(lh, (kn * ah[0], kn * ah[1], kn * ah[2]))
        fs = (f_r[0] - kf * ah[0] + cn[0] / ll, f_r[1] - kf * ah[1] + cn[1] / ll,
              f_r[2] - kf * ah[2] + cn[2] / ll)
        fs_len = _norm(fs)
        undefined = fs_len <= _FORCE_RTOL * load
        th = 0.0 if undefined else math.atan2(s * _dot(_cross(lh, fs), ah), _dot(lh, fs))
        theta.append(th)
        if weighted:
            fh = (0.0, 0.0, 0.0) if undefined else (fs[0] / fs_len, fs[1] / fs_len,
                                                     fs[2] / fs_len)
            kd = _dot(lv, fh)
            d = (-lv[0] + kd * fh[0], -lv[1] + kd * fh[1], -lv[2] + kd * fh[2])
            score.append(th * _norm(d))
        else:
            score.append(th)
    crit = min(range(3), key=score.__getitem__)
    xi = score[crit] * f_norm
    return (theta[0], theta[1], theta[2]), xi, crit, xi <= 0.0
