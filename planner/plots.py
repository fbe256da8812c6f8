"""PNG plots on matplotlib's Agg canvas: the one plotting helper (no pyplot, no display, no
global figure state).

``fig = figure(w, h)`` gives a Figure with constrained layout; draw on ``fig.add_subplot()`` or
``fig.subplots(rows, cols, squeeze=False)``; ``save(fig, path)`` writes the PNG atomically.
"""

from __future__ import annotations

from pathlib import Path

from planner.atomic import atomic_path


def figure(width: float = 7.0, height: float = 4.0):
    """A new matplotlib Figure of ``width`` x ``height`` inches, not registered with pyplot."""
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout="constrained")


def save(fig, path: str | Path, dpi: int = 110) -> Path:
    """Write ``fig`` as a PNG at ``dpi``, atomically; returns ``path``."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi)
    return Path(path)
