"""Building blocks shared by the scene generators."""

from __future__ import annotations

import numpy as np

from planner.contact import Contact, Stance
from planner.errors import TerrainError
from planner.geometry import frame_from_normal, matrix_to_rpy, rot_x, rot_y, rot_z
from planner.terrain import Environment, GoalRegion
from planner.terrain.queries import TerrainQueries
from planner.terrain.surface import Surface, rectangle

FOOT_HALF_WIDTH = 0.1  # [m] lateral offset of each foot from the stance centre line


def tile(sid, center, size, roll=0.0, pitch=0.0, yaw=0.0, mu=0.5) -> Surface:
    """A ground rectangle (length x, width y) [m] tilted by roll about x and pitch about y [rad]."""
    R = rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)
    return Surface.create(sid, rectangle(center, size, R), kind="ground", mu=mu)


def wall(sid, center, length, height, yaw, tilt=0.0, lean=0.0, mu=0.5) -> Surface:
    """A wall rectangle facing the direction ``yaw`` [rad] (its outward normal heading).

    Args:
        center: centre of the wall rectangle [m]; tilt and lean rotate about it, so placing it at
            shoulder height keeps the wall's distance to the shoulders.
        length: horizontal extent [m]; height: vertical extent [m].
        yaw: heading of the outward normal [rad].
        tilt: rotation of the wall about its normal [rad]; lean: rotation about its horizontal
            axis, tipping the top towards (+) or away from (-) the normal side [rad].
    """
    # Local frame: x along the wall, y up, z = outward normal.
    R = rot_z(yaw) @ np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    R = R @ rot_x(-lean) @ rot_z(tilt)
    return Surface.create(sid, rectangle(center, (length, height), R), kind="wall", mu=mu)


def stance_on(surfaces, center_xy, yaw: float = 0.0) -> Stance:
    """Both feet projected vertically onto ``surfaces`` around ``center_xy`` [m], facing ``yaw``."""
    q = TerrainQueries(surfaces)
    side = np.array([-np.sin(yaw), np.cos(yaw)])
    xy = np.array(
        [
            np.asarray(center_xy) + FOOT_HALF_WIDTH * side,
            np.asarray(center_xy) - FOOT_HALF_WIDTH * side,
        ]
    )
    idx, z, n = q.project_vertical(xy)
    if np.any(idx < 0):
        raise TerrainError(f"start stance at {center_xy} has no ground under a foot")
    contacts = []
    for eff, i, p, zz, nn in zip(("left_foot", "right_foot"), idx, xy, z, n, strict=True):
        R = frame_from_normal(nn, yaw)
        contacts.append(
            Contact(eff, [p[0], p[1], zz], matrix_to_rpy(R), surfaces[i].id, surfaces[i].mu)
        )
    return Stance(tuple(contacts))


def scene(name: str, surfaces, goal_x: float, radius: float, **meta) -> Environment:
    """A generated scene: the feet start at the origin facing +x, the goal disc is centred at
    (goal_x, 0) [m]; ``meta`` (the generator's parameters) is kept for provenance."""
    surfaces = tuple(surfaces)
    start, goal = stance_on(surfaces, (0.0, 0.0)), GoalRegion((goal_x, 0.0), radius)
    return Environment(name, surfaces, start, goal, {"generator": name, **meta})


def random_tilts(rng: np.random.Generator, n: int, max_tilt_deg: float) -> np.ndarray:
    """(n, 2) roll and pitch [rad] uniform in +/- max_tilt_deg."""
    return np.deg2rad(rng.uniform(-max_tilt_deg, max_tilt_deg, size=(n, 2)))
