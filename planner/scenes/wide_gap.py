"""Flat ground with a wide gap across the path (paper section VIII-A)."""

from __future__ import annotations

from planner.scenes.base import scene, tile
from planner.terrain import Environment


def wide_gap(
    gap: float = 0.5,
    gap_start: float = 0.6,
    length_before: float = 1.6,
    length_after: float = 1.6,
    width: float = 1.6,
    goal_after: float = 0.7,
    mu: float = 0.5,
) -> Environment:
    """Two flat ground slabs separated by a gap of ``gap`` [m] along x.

    The robot starts at x = 0 facing +x; the gap spans x in [gap_start, gap_start + gap]; the goal
    is ``goal_after`` [m] past the gap's far edge.
    """
    near = tile(0, (gap_start - 0.5 * length_before, 0.0, 0.0), (length_before, width), mu=mu)
    x_far = gap_start + gap
    far = tile(1, (x_far + 0.5 * length_after, 0.0, 0.0), (length_after, width), mu=mu)
    meta = {"gap": gap, "gap_start": gap_start}
    return scene("wide_gap", (near, far), x_far + goal_after, 0.3, **meta)
