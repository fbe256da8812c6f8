"""Rubble field and rubble corridor: randomly tilted tiles, walls for palms (section VIII-C, D)."""

from __future__ import annotations

import numpy as np

from planner.scenes.base import random_tilts, scene, tile, wall
from planner.terrain import Environment


def _tiles(
    rng,
    rows: int,
    cols: int,
    pitch_x: float,
    pitch_y: float,
    gap: float,
    max_tilt_deg: float,
    start_tilt_deg: float,
    mu: float,
):
    tilts = random_tilts(rng, rows * cols, max_tilt_deg)
    # the start row is tilted less, so that the robot can stand still at the start
    tilts[:cols] *= start_tilt_deg / max_tilt_deg
    y0, size = -0.5 * (cols - 1) * pitch_y, (pitch_x - gap, pitch_y - gap)
    out = []
    for i, (r, c) in enumerate((r, c) for r in range(rows) for c in range(cols)):
        roll, pitch = tilts[i]
        out.append(tile(i, (r * pitch_x, y0 + c * pitch_y, 0.0), size, roll, pitch, mu=mu))
    return out


def rubble_field(
    seed: int = 0,
    rows: int = 7,
    cols: int = 2,
    pitch_x: float = 0.6,
    pitch_y: float = 0.5,
    gap: float = 0.02,
    max_tilt_deg: float = 20.0,
    start_tilt_deg: float = 5.0,
    goal_x: float = 3.4,
    mu: float = 0.5,
) -> Environment:
    """``rows`` x ``cols`` (14 by default) tiles, each tilted in x and y within +/- max_tilt_deg.

    The robot starts on the first row at x = 0, whose tiles are tilted within +/- start_tilt_deg
    only (a standing start must be statically possible); the goal is at x = ``goal_x`` [m]
    (about 3.4 m away, as in the paper). Reproducible from ``seed``.
    """
    rng = np.random.default_rng(seed)
    ground = _tiles(rng, rows, cols, pitch_x, pitch_y, gap, max_tilt_deg, start_tilt_deg, mu)
    return scene("rubble_field", ground, goal_x, 0.25, seed=seed, max_tilt_deg=max_tilt_deg)


def rubble_gaps(
    seed: int = 0,
    rows: int = 9,
    length: tuple[float, float] = (0.36, 0.44),
    width: tuple[float, float] = (0.46, 0.50),
    gap: tuple[float, float] = (0.10, 0.15),
    lateral_gap: float = 0.02,
    max_tilt_deg: float = 20.0,
    start_tilt_deg: float = 5.0,
    goal_x: float = 3.7,
    mu: float = 0.5,
) -> Environment:
    """Rubble with gaps: ``rows`` rows of two tilted tiles, the rows ``gap`` [m] apart along x.

    Each row's tile length (along x) is uniform in ``length`` [m], each tile's width in
    ``width`` [m], each gap in ``gap`` [m]; the two tiles of a row are ``lateral_gap`` [m] apart
    at the centre line. Tilts as :func:`rubble_field`; the first row (centred at x = 0, where
    the robot starts) within +/- start_tilt_deg. Reproducible from ``seed``.
    """
    rng = np.random.default_rng(seed)
    lengths, gaps = rng.uniform(*length, rows), rng.uniform(*gap, rows)
    widths = rng.uniform(*width, (rows, 2))
    tilts = random_tilts(rng, 2 * rows, max_tilt_deg)
    tilts[:2] *= start_tilt_deg / max_tilt_deg
    out, x = [], -0.5 * lengths[0]
    for r in range(rows):
        for c, side in enumerate((1.0, -1.0)):
            y = side * 0.5 * (lateral_gap + widths[r, c])
            roll, pitch = tilts[2 * r + c]
            size = (lengths[r], widths[r, c])
            out.append(tile(2 * r + c, (x + 0.5 * lengths[r], y, 0.0), size, roll, pitch, mu=mu))
        x += lengths[r] + gaps[r]
    return scene("rubble_gaps", out, goal_x, 0.25, seed=seed, max_tilt_deg=max_tilt_deg)


def rubble_corridor(
    seed: int = 0,
    rows: int = 7,
    cols: int = 2,
    pitch_x: float = 0.6,
    pitch_y: float = 0.5,
    gap: float = 0.02,
    max_tilt_deg: float = 20.0,
    start_tilt_deg: float = 5.0,
    wall_distance: float = 0.62,
    wall_segments: int = 3,
    wall_height: float = 2.0,
    wall_center_z: float = 1.2,
    goal_x: float = 3.4,
    mu: float = 0.5,
) -> Environment:
    """The rubble field between two walls at +/- ``wall_distance`` [m] that palms can use.

    Each side has ``wall_segments`` wall panels centred at ``wall_center_z`` [m], each tilted about
    its normal and leaned within +/- max_tilt_deg.
    """
    rng = np.random.default_rng(seed)
    ground = _tiles(rng, rows, cols, pitch_x, pitch_y, gap, max_tilt_deg, start_tilt_deg, mu)
    length = rows * pitch_x
    seg = length / wall_segments
    walls = []
    tilts = random_tilts(rng, 2 * wall_segments, max_tilt_deg)
    for side, (y, yaw) in enumerate(((wall_distance, -np.pi / 2), (-wall_distance, np.pi / 2))):
        for j in range(wall_segments):
            k = side * wall_segments + j
            x = -0.5 * pitch_x + (j + 0.5) * seg
            walls.append(
                wall(
                    len(ground) + k,
                    (x, y, wall_center_z),
                    seg - 0.02,
                    wall_height,
                    yaw,
                    tilt=tilts[k, 0],
                    lean=tilts[k, 1],
                    mu=mu,
                )
            )
    meta = {"seed": seed, "max_tilt_deg": max_tilt_deg, "wall_distance": wall_distance}
    return scene("rubble_corridor", (*ground, *walls), goal_x, 0.25, **meta)
