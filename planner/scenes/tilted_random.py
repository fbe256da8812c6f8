"""The training scene generator of Fig. 3 (right): random tilts, random wall pose (section VII)."""

from __future__ import annotations

import numpy as np

from planner.scenes.base import random_tilts, scene, tile, wall
from planner.terrain import Environment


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
    max_step_height: float = 0.0,
    wall_tilt_deg: float | None = None,
    slope_deg: float = 0.0,
) -> Environment:
    """A grid of ground tiles, each tilted randomly in x and y, and up to one wall per side.

    Walls: see :func:`_walls` (``wall_tilt_deg`` None: ``max_tilt_deg``). With
    ``max_step_height`` [m] > 0 every tile but the first row is raised by a uniform height in
    [0, max_step_height]; with ``slope_deg`` [deg] > 0 one roll and pitch, uniform in
    +/- slope_deg, is added to every tile past the first row, so that both feet can stand on
    tiles tilted the same way. The first row is flat and at height 0 (a valid start stance).
    Reproducible from ``seed``.
    """
    rng = np.random.default_rng(seed)
    tilts = random_tilts(rng, rows * cols, max_tilt_deg)
    tilts[:cols] = 0.0
    walls = _walls(
        rng,
        rows * cols,
        rows * pitch,
        pitch,
        wall_distance,
        wall_yaw_deg,
        wall_probability,
        max_tilt_deg if wall_tilt_deg is None else wall_tilt_deg,
        mu,
    )
    heights = _steps_and_slope(rng, tilts, cols, max_step_height, slope_deg)
    y0, size = -0.5 * (cols - 1) * pitch, (pitch - gap, pitch - gap)
    ground = []
    for i, (r, c) in enumerate((r, c) for r in range(rows) for c in range(cols)):
        center = ((r - 0.5) * pitch, y0 + c * pitch, heights[i])
        ground.append(tile(i, center, size, tilts[i, 0], tilts[i, 1], mu=mu))
    meta = {"seed": seed, "max_tilt_deg": max_tilt_deg, "walls": len(walls)}
    if max_step_height > 0.0 or slope_deg > 0.0:
        meta.update(max_step_height=max_step_height, slope_deg=slope_deg)
    return scene("tilted_random", ground + walls, goal_distance, 0.3, **meta)


def _walls(rng, first_id, length, pitch, distance, yaw_deg, probability, tilt_deg, mu) -> list:
    """Up to one wall per side of the path: present with ``probability``, at a uniform distance
    in ``distance`` [m] from the centre line, yawed by up to +/- ``yaw_deg`` and tilted and
    leaned by up to +/- ``tilt_deg`` [deg]; 3 m long and 2 m high, centred 1.2 m up."""
    walls = []
    for sign in (1.0, -1.0):
        if rng.uniform() > probability:
            continue
        dist = rng.uniform(*distance)
        dyaw = np.deg2rad(rng.uniform(-yaw_deg, yaw_deg))
        tilt, lean = random_tilts(rng, 1, tilt_deg)[0]
        yaw = -sign * np.pi / 2 + dyaw
        walls.append(
            wall(
                first_id + len(walls),
                (0.5 * length - 0.75 * pitch, sign * dist, 1.2),
                length,
                2.0,
                yaw,
                tilt=tilt,
                lean=lean,
                mu=mu,
            )
        )
    return walls


def _steps_and_slope(rng, tilts: np.ndarray, cols: int, step: float, slope_deg: float):
    """Tile heights [m] (tiles past the first row U(0, step)) and, in place, the scene's slope
    added to those tiles' ``tilts`` [rad]. Drawn after the walls and only when asked for, so
    that turning them off leaves the other draws as they are."""
    heights = np.zeros(len(tilts))
    if step > 0.0:
        heights[cols:] = rng.uniform(0.0, step, size=len(tilts) - cols)
    if slope_deg > 0.0:
        tilts[cols:] += random_tilts(rng, 1, slope_deg)[0]
    return heights
