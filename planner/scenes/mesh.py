"""A scene on a triangle mesh: ``env=mesh env.path=<file> env.start=[x,y,yaw] env.goal=[x,y]``."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from planner.errors import TerrainError
from planner.scenes.base import FOOT_HALF_WIDTH, stance_on
from planner.terrain import Environment, GoalRegion
from planner.terrain.mesh import MeshLimits, mesh_surfaces

#: the example mesh, written by examples/make_mesh.py
EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "terrain.obj"


def _numbers(value, n: int, what: str, src: str) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError, OverflowError):
        a = np.array([])
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise TerrainError(f"{what} must be {n} finite numbers, got {value!r}", source=src)
    return a


def mesh_scene(
    path=EXAMPLE,
    start: Sequence[float] = (0.0, 0.0, 0.0),
    goal: Sequence[float] = (4.1, 0.0),
    goal_radius: float = 0.3,
    mu: float = 0.5,
    foot_size: Sequence[float] | None = None,
    palm_size: Sequence[float] | None = None,
    limits: MeshLimits | Mapping | None = None,
) -> Environment:
    """The surfaces of a mesh (:func:`planner.terrain.mesh.mesh_surfaces`), a start and a goal.

    Args:
        path: a mesh file (any format trimesh reads) or a ``trimesh.Trimesh`` (default: the
            example mesh).
        start: [x, y, yaw] ([m], [m], [rad]): the feet are placed on the ground below (x, y),
            at the stance width, facing yaw.
        goal: [x, y] [m], the goal disc's centre; goal_radius [m].
        mu, foot_size, palm_size, limits: as in conf/env/mesh.yaml.
    """
    surfaces, src, region_of = mesh_surfaces(path, limits, mu, foot_size, palm_size)
    x, y, yaw = _numbers(start, 3, "env.start [x, y, yaw]", src).tolist()
    gx, gy = _numbers(goal, 2, "env.goal [x, y]", src).tolist()
    r = float(_numbers(goal_radius, 1, "env.goal_radius", src)[0])
    if r <= 0:
        raise TerrainError(f"env.goal_radius must be > 0 [m], got {goal_radius!r}", source=src)
    try:
        stance = stance_on(surfaces, (x, y), yaw)
    except TerrainError:
        raise TerrainError(
            f"env.start {[x, y, yaw]}: no ground surface under both feet "
            f"(stance width {2 * FOOT_HALF_WIDTH:g} m)",
            source=src,
        ) from None
    name = Path(src).stem if isinstance(path, (str, Path)) else "mesh"
    meta = {"generator": "mesh", "path": src, "limits": vars(MeshLimits.of(limits, src))}
    meta["regions"] = region_of  # the planar region of each surface (the viewer's colours)
    return Environment(name, surfaces, stance, GoalRegion((gx, gy), r), meta, src)
