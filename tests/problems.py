"""Shared test problems: the standard problems of :mod:`planner.problems` (the benchmarks use
them too).
"""

from planner.problems import (
    HALF_WIDTH,
    flat_env,
    flat_stance,
    foot,
    mirror_contact,
    mirror_problem,
    nominal_com,
    slope_stance,
    step,
    tilted_rpy,
    transform_contact,
    transform_problem,
    wall_palm,
)

__all__ = [
    "HALF_WIDTH",
    "flat_env",
    "flat_stance",
    "foot",
    "mirror_contact",
    "mirror_problem",
    "nominal_com",
    "slope_stance",
    "step",
    "tilted_rpy",
    "transform_contact",
    "transform_problem",
    "wall_palm",
]
