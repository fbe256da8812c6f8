"""PNG plots with matplotlib's Agg canvas (no pyplot, no display, no global state)."""

from __future__ import annotations

from pathlib import Path

from planner.atomic import atomic_path


def figure(width: float = 7.0, height: float = 4.0):
    """A new matplotlib Figure [inches], not registered with pyplot."""
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout="constrained")


def save(fig, path: str | Path, dpi: int = 110) -> Path:
    """Write ``fig`` as a PNG, atomically; returns ``path``."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi)
    return Path(path)
