"""Animations of a robot's motion: path, support polygon, contacts, critical tip-over axis.

One record, :class:`RobotMotion`, holds what a run sampled (times, contact
points, CoM, optionally wheel centres, contact forces, the force-angle margin
and its critical axis); :func:`animate` draws it as a top view and writes a GIF
(matplotlib's Pillow writer, always available) or an MP4 (ffmpeg, taken from
``imageio-ffmpeg`` when that package is installed). :mod:`wmr_apps.rerun_log`
writes the same record as a 3-D Rerun recording.

What a frame shows (choices of ours, the notes draw no such picture):

* the terrain's height as a shaded image when a height function is given;
* the CoM path: the whole path faint, the part travelled so far solid;
* the support polygon (convex hull of the contacts, drawn in contact order,
  the robot's outline for the force-angle measure), the contact points, the
  wheel centres (if sampled) and the contact forces' in-plane parts as arrows;
* the critical tip-over axis (axis i joins contacts i and i+1, the convention
  of :mod:`wmr_models.stability`) drawn thick, coloured by xi on a fixed
  colour scale from 0 N (red, tipping) to the run's largest xi (green).

Frames are the samples themselves, thinned evenly to at most ``max_frames``
(the first and last sample are always frames), so a run of N samples gives
``min(N, max_frames)`` frames.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

Vec = NDArray[np.float64]

#: height function z = f(x, y) (arrays in, array out) for the background
HeightFn = Callable[[Vec, Vec], Vec]


class AnimationError(ValueError):
    """Bad motion data or an output format that cannot be written; the message says why."""


@dataclass(frozen=True)
class RobotMotion:
    """A sampled run of one robot, everything in the ground frame {0}.

    t (N,) s; contacts (N, n, 3) m, n >= 3 contact points in order (axis i
    joins contact i and i+1); com (N, 3) m; optional: centres (N, n, 3) m wheel
    centres, forces (N, n, 3) N force on wheel i from the ground, xi (N,) N
    force-angle margin, critical_axis (N,) 0-based index of the critical axis,
    normal_load (N, n) N and slip (N, n) (time series for the Rerun recording),
    name (a title).
    """

    t: Vec
    contacts: Vec
    com: Vec
    centres: Vec | None = None
    forces: Vec | None = None
    xi: Vec | None = None
    critical_axis: NDArray[np.int64] | None = None
    normal_load: Vec | None = None
    slip: Vec | None = None
    name: str = "robot"

    def __post_init__(self) -> None:
        t = np.asarray(self.t, dtype=float)
        if t.ndim != 1 or t.size < 1:
            raise AnimationError(f"t must be a 1-D array of sample times, got shape {t.shape}")
        if not np.all(np.isfinite(t)) or np.any(np.diff(t) < 0):
            raise AnimationError("t must be finite and non-decreasing")
        n = len(t)
        c = np.asarray(self.contacts, dtype=float)
        if c.ndim != 3 or c.shape[0] != n or c.shape[2] != 3 or c.shape[1] < 3:
            raise AnimationError(f"contacts must have shape ({n}, n >= 3, 3), got {c.shape}")
        shapes = {"com": (n, 3), "centres": c.shape, "forces": c.shape, "xi": (n,),
                  "critical_axis": (n,), "normal_load": c.shape[:2], "slip": c.shape[:2]}
        for name, shape in shapes.items():
            value = getattr(self, name)
            if value is not None and np.shape(value) != shape:
                raise AnimationError(f"{name} must have shape {shape}, got {np.shape(value)}")
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "contacts", c)

    @property
    def n_contacts(self) -> int:
        return int(self.contacts.shape[1])

    def frame_indices(self, max_frames: int) -> NDArray[np.int64]:
        """Sample indices used as frames: all, or ``max_frames`` evenly spaced (ends kept)."""
        if max_frames < 2:
            raise AnimationError(f"max_frames must be >= 2, got {max_frames}")
        n = len(self.t)
        if n <= max_frames:
            return np.arange(n)
        return np.unique(np.round(np.linspace(0, n - 1, max_frames)).astype(np.int64))


def _writer(path: Path, fps: float):
    from matplotlib import animation

    suffix = path.suffix.lower()
    if suffix == ".gif":
        return animation.PillowWriter(fps=fps)
    if suffix == ".mp4":
        ffmpeg = shutil.which("ffmpeg")
        if ffmpeg is None:
            try:
                import imageio_ffmpeg
            except ImportError as exc:
                raise AnimationError(
                    f"{path}: MP4 needs ffmpeg; install imageio-ffmpeg "
                    f"(pip install imageio-ffmpeg) or write a .gif instead") from exc
            ffmpeg = imageio_ffmpeg.get_ffmpeg_exe()
        import matplotlib as mpl

        mpl.rcParams["animation.ffmpeg_path"] = ffmpeg
        return animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    raise AnimationError(f"{path}: unknown animation format {suffix!r}; use .gif or .mp4")


def view_extent(m: RobotMotion) -> tuple[float, float, float, float]:
    """A square (x0, x1, y0, y1) around every point of the motion, with a margin (m)."""
    pts = [m.contacts.reshape(-1, 3), m.com]
    if m.centres is not None:
        pts.append(m.centres.reshape(-1, 3))
    allp = np.concatenate(pts)
    lo, hi = allp[:, :2].min(axis=0), allp[:, :2].max(axis=0)
    pad = 0.15 * float(max(hi - lo)) + 0.2
    cx, cy = (lo + hi) / 2
    half = float(max(hi - lo)) / 2 + pad
    return cx - half, cx + half, cy - half, cy + half


class _TopView:
    """The artists of one top-view figure: static parts drawn once, :meth:`show` per frame."""

    def __init__(self, ax, motion: RobotMotion, height: HeightFn | None) -> None:
        import matplotlib.pyplot as plt
        from matplotlib.patches import Polygon

        self.m, self.ax = motion, ax
        fig = ax.figure
        x0, x1, y0, y1 = view_extent(motion)
        n = motion.n_contacts
        if height is not None:
            X, Y = np.meshgrid(np.linspace(x0, x1, 80), np.linspace(y0, y1, 80))
            im = ax.imshow(height(X, Y), origin="lower", extent=(x0, x1, y0, y1),
                           cmap="terrain", alpha=0.55, interpolation="bilinear")
            fig.colorbar(im, ax=ax, shrink=0.6, pad=0.02, label="terrain height [m]")
        ax.plot(motion.com[:, 0], motion.com[:, 1], color="0.5", lw=0.8, ls="--")
        (self.trail,) = ax.plot([], [], "k-", lw=1.6, label="CoM path")
        self.poly = Polygon(np.zeros((n, 2)), closed=True, fc="tab:blue", alpha=0.25,
                            ec="tab:blue", label="support polygon")
        ax.add_patch(self.poly)
        (self.pts,) = ax.plot([], [], "o", color="tab:blue", ms=6, label="contacts")
        (self.com,) = ax.plot([], [], "kx", ms=8, mew=2, label="CoM")
        (self.ctr,) = ax.plot([], [], "s", color="tab:orange", ms=4,
                              label="wheel centres" if motion.centres is not None else None)
        (self.axis,) = ax.plot([], [], "-", lw=4, solid_capstyle="round",
                               label="critical axis (colour: xi)")
        self.cmap = plt.get_cmap("RdYlGn")
        xi_max = float(np.nanmax(motion.xi)) if motion.xi is not None else 1.0
        self.xi_max = xi_max if np.isfinite(xi_max) and xi_max > 0 else 1.0
        if motion.xi is not None:
            sm = plt.cm.ScalarMappable(cmap=self.cmap, norm=plt.Normalize(0.0, self.xi_max))
            fig.colorbar(sm, ax=ax, shrink=0.6, pad=0.02, label="xi [N]")
        self.quiv = None
        if motion.forces is not None:
            fmax = float(np.nanmax(np.linalg.norm(motion.forces[:, :, :2], axis=2))) or 1.0
            zeros = np.zeros(n)
            self.quiv = ax.quiver(zeros, zeros, zeros, zeros, angles="xy", scale_units="xy",
                                  scale=fmax / (0.15 * (x1 - x0)), color="tab:red", width=0.006,
                                  label="contact force (in-plane)")
        self.text = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", fontsize=9,
                            bbox={"fc": "white", "alpha": 0.7, "ec": "none"})
        ax.set(xlim=(x0, x1), ylim=(y0, y1), aspect="equal", xlabel="x [m]", ylabel="y [m]")
        ax.set_title(motion.name, fontsize=10)
        ax.legend(loc="lower right", fontsize=6, framealpha=0.8)
        fig.tight_layout()

    def show(self, k: int) -> None:
        """Set every moving artist to sample ``k``."""
        m = self.m
        c = m.contacts[k]
        self.trail.set_data(m.com[: k + 1, 0], m.com[: k + 1, 1])
        self.poly.set_xy(c[:, :2])
        self.pts.set_data(c[:, 0], c[:, 1])
        self.com.set_data([m.com[k, 0]], [m.com[k, 1]])
        if m.centres is not None:
            self.ctr.set_data(m.centres[k, :, 0], m.centres[k, :, 1])
        label = f"t = {m.t[k]:.2f} s"
        if m.critical_axis is not None:
            i = int(m.critical_axis[k])
            j = (i + 1) % m.n_contacts
            self.axis.set_data([c[i, 0], c[j, 0]], [c[i, 1], c[j, 1]])
            xi = float(m.xi[k]) if m.xi is not None else self.xi_max
            self.axis.set_color(self.cmap(np.clip(xi / self.xi_max, 0.0, 1.0)))
            label += f"\ncritical axis {i + 1}"
        if m.xi is not None:
            label += f"\nxi = {float(m.xi[k]):.1f} N"
        if self.quiv is not None:
            self.quiv.set_offsets(c[:, :2])
            self.quiv.set_UVC(m.forces[k, :, 0], m.forces[k, :, 1])
        self.text.set_text(label)


def animate(
    motion: RobotMotion,
    path: str | Path,
    *,
    height: HeightFn | None = None,
    fps: float = 15.0,
    max_frames: int = 120,
    dpi: int = 80,
) -> int:
    """Write ``motion`` as an animation to ``path`` (``.gif`` or ``.mp4``).

    ``height``: the terrain's z = f(x, y) for a shaded background (optional).
    Returns the number of frames written.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    writer = _writer(path, fps)
    frames = motion.frame_indices(max_frames)
    fig, ax = plt.subplots(figsize=(7.5, 6))
    try:
        view = _TopView(ax, motion, height)
        with writer.saving(fig, str(path), dpi):
            for k in frames:
                view.show(int(k))
                writer.grab_frame()
    finally:
        plt.close(fig)
    return len(frames)
