"""The training scene generator of Fig. 3 (right): random tilts, random wall pose (section VII)."""

from __future__ import annotations

import numpy as np

from planner.scenes.base import random_tilts, stance_on, tile, wall
from planner.terrain import Environment, GoalRegion


def tilted_random(
    seed: int = 0,
    rows: int = 6,
    cols: int = 3,
    pitch: float = 0.5,
    gap: float = 0.0,
    max_tilt_deg: float = 20.0,
    wall_distance: tuple[float, float] = (0.45, 0.9),
    wall_yaw_deg: float = 30.0,
    wall_probability: float = 0.8,
    goal_distance: float = 2.5,
    mu: float = 0.5,
) -> Environment:
    """A grid of ground tiles, each tilted randomly in x and y, and up to one wall per side.

    Each wall exists with ``wall_probability``; its distance from the path's centre line is uniform
    in ``wall_distance`` [m] and its orientation is rotated about vertical by up to
    +/- wall_yaw_deg and tilted like the ground. The first tile row is flat so that every scene has
    a valid start stance. Reproducible from ``seed``.
    """
    rng = np.random.default_rng(seed)
    tilts = random_tilts(rng, rows * cols, max_tilt_deg)
    tilts[:cols] = 0.0
    y0 = -0.5 * (cols - 1) * pitch
    surfaces = []
    for r in range(rows):
        for c in range(cols):
            i = r * cols + c
            surfaces.append(
                tile(
                    i,
                    ((r - 0.5) * pitch, y0 + c * pitch, 0.0),
                    (pitch - gap, pitch - gap),
                    roll=tilts[i, 0],
                    pitch=tilts[i, 1],
                    mu=mu,
                )
            )
    length = rows * pitch
    walls = []
    for sign in (1.0, -1.0):
        if rng.uniform() > wall_probability:
            continue
        dist = rng.uniform(*wall_distance)
        dyaw = np.deg2rad(rng.uniform(-wall_yaw_deg, wall_yaw_deg))
        tilt, lean = random_tilts(rng, 1, max_tilt_deg)[0]
        yaw = -sign * np.pi / 2 + dyaw
        walls.append(
            wall(
                len(surfaces) + len(walls),
                (0.5 * length - 0.75 * pitch, sign * dist, 1.2),
                length,
                2.0,
                yaw,
                tilt=tilt,
                lean=lean,
                mu=mu,
            )
        )
    surfaces = tuple(surfaces + walls)
    meta = {
        "generator": "tilted_random",
        "seed": seed,
        "max_tilt_deg": max_tilt_deg,
        "walls": len(walls),
    }
    return Environment(
        "tilted_random",
        surfaces,
        stance_on(surfaces, (0.0, 0.0)),
        GoalRegion((goal_distance, 0.0), 0.3),
        meta,
    )
