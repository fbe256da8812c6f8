"""A long steep downhill slope between flat landings (paper section VIII-B)."""

from __future__ import annotations

import numpy as np

from planner.scenes.base import scene, tile
from planner.terrain import Environment


def steep_slope(
    angle_deg: float = 30.0,
    length: float = 3.0,
    landing: float = 1.2,
    width: float = 1.6,
    mu: float = 0.5,
) -> Environment:
    """Top landing, a slope of ``length`` [m] (measured along the surface) at ``angle_deg``
    downhill along +x, and a bottom landing. The robot starts on the top landing.
    """
    a = np.deg2rad(angle_deg)
    run, drop = length * np.cos(a), length * np.sin(a)
    top = tile(0, (-0.5 * landing + 0.3, 0.0, 0.0), (landing, width), mu=mu)
    x0 = 0.3
    # pitch > 0 about y turns +x downwards: the slope descends along +x
    slope = tile(1, (x0 + 0.5 * run, 0.0, -0.5 * drop), (length, width), pitch=a, mu=mu)
    bottom = tile(2, (x0 + run + 0.5 * landing, 0.0, -drop), (landing, width), mu=mu)
    meta = {"angle_deg": angle_deg, "length": length}
    return scene("steep_slope", (top, slope, bottom), x0 + run + 0.5, 0.3, **meta)
