"""matplotlib for the cases' plots, imported when a case draws (not when it is registered).

Importing every topic module (the catalogue, :mod:`wmr_apps.cases`) stays cheap
this way: ``matplotlib.pyplot`` takes longer to import than the rest of a case.
"""

from __future__ import annotations

from typing import Any


def pyplot() -> Any:
    """``matplotlib.pyplot`` on the file backend (Agg)."""
    import matplotlib  # optional until a case plots: a heavy import

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt
