"""matplotlib for the cases' plots, imported when a case draws (not when it is registered).

Importing every topic module (the catalogue, :mod:`wmr_apps.cases`) stays cheap
this way: ``matplotlib.pyplot`` takes longer to import than the rest of a case.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

#: the title suffix of the lecture cases' plots
RECON = "reconstruction, not the lecture's data"


def pyplot() -> Any:
    """``matplotlib.pyplot`` on the file backend (Agg)."""
    import matplotlib  # optional until a case plots: a heavy import

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_series(
    path: Path,
    t,
    ys: list[tuple[np.ndarray, str]],
    ylabel: str,
    title: str,
    logy: bool = False,
    vlines: list[tuple[float, str]] | None = None,
) -> None:
    """Curves ``ys`` ((y, label) pairs) over t in one figure at ``path`` (7 x 4 in, 110 dpi):
    |y| on a log axis when ``logy``, dotted vertical lines at ``vlines`` ((t, label)), the
    title with the :data:`RECON` suffix."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4))
    for y, lab in ys:
        (ax.semilogy if logy else ax.plot)(t, np.abs(y) if logy else y, label=lab)
    for tv, lab in vlines or []:
        ax.axvline(tv, color="k", ls=":", label=lab)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{title} ({RECON})", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
