"""Stepping stones: a path of small tilted stones, alternately left and right of the centre line."""

from __future__ import annotations

import numpy as np

from planner.scenes.base import random_tilts, scene, tile
from planner.terrain import Environment


def stepping_stones(
    seed: int = 0,
    stones: int = 13,
    length: tuple[float, float] = (0.26, 0.30),
    width: tuple[float, float] = (0.22, 0.26),
    gap: tuple[float, float] = (0.01, 0.02),
    lateral_gap: tuple[float, float] = (0.01, 0.02),
    height: float = 0.03,
    max_tilt_deg: float = 10.0,
    landing: float = 0.8,
    mu: float = 0.5,
) -> Environment:
    """A flat start landing (x <= 0.15 m), ``stones`` stones and a flat goal landing.

    Stone i is a ``length`` x ``width`` [m] rectangle (each uniform in its range) on the right of
    the centre line for even i and on the left for odd i, its inner edge ``lateral_gap`` / 2 [m]
    from the line; consecutive stones are ``gap`` [m] apart along x (their facing edges), so that
    each step of a walk lands on the next stone. Each stone is raised by U(-height, height) [m]
    and tilted about x and y within +/- ``max_tilt_deg``. The goal landing (``landing`` [m]
    square) follows the last stone after one more gap; the goal disc (radius 0.25 m) is its
    centre. Ranges are (lo, hi) pairs; reproducible from ``seed``.
    """
    rng = np.random.default_rng(seed)
    size = np.c_[rng.uniform(*length, stones), rng.uniform(*width, stones)]
    gaps = rng.uniform(*gap, stones + 1)
    lat = rng.uniform(*lateral_gap, stones)
    z = rng.uniform(-height, height, stones)
    tilts = random_tilts(rng, stones, max_tilt_deg)
    start = tile(0, (0.15 - 0.5 * landing, 0.0, 0.0), (landing, landing), mu=mu)
    out, x = [start], 0.15
    for i in range(stones):
        x += gaps[i]
        side = 1.0 if i % 2 else -1.0
        c = (x + 0.5 * size[i, 0], side * 0.5 * (lat[i] + size[i, 1]), z[i])
        out.append(tile(i + 1, c, size[i], *tilts[i], mu=mu))
        x += size[i, 0]
    x += gaps[-1]
    out.append(tile(stones + 1, (x + 0.5 * landing, 0.0, 0.0), (landing, landing), mu=mu))
    meta = {"seed": seed, "stones": stones, "max_tilt_deg": max_tilt_deg}
    return scene("stepping_stones", out, x + 0.5 * landing, 0.25, **meta)
