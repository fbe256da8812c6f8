"""Checks of a planning problem made before any search, so that a bad environment file is
reported at once (a :class:`planner.errors.TerrainError` naming the scene, the contact or goal
and the value), not as a search that finds nothing: a start stance on its surfaces and statically
balanced, and a goal region some ground surface reaches.
"""

from __future__ import annotations

import numpy as np

from planner.errors import TerrainError
from planner.robot import FEET, Robot
from planner.terrain import Environment

#: [m] how far a start contact may lie off its surface's plane or outside its polygon (files
#: written by hand round their coordinates)
CONTACT_TOL = 1e-3


def _off_surface(env: Environment, contact) -> str | None:
    """Why ``contact`` is not on a surface of ``env`` (None when it is)."""
    q = env.queries
    kind = "ground" if contact.effector in FEET else "wall"
    if contact.surface is not None:
        ids = [s.id for s in env.surfaces]
        if contact.surface not in ids:
            return f"its surface {contact.surface!r} is not in the scene (ids: {ids})"
        candidates = [ids.index(contact.surface)]
    else:
        candidates = list(q.indices(kind))
    p = contact.position
    on = q.points_inside(
        np.asarray(candidates, dtype=int),
        np.repeat(p[None], len(candidates), axis=0),
        margin=-CONTACT_TOL,
        plane_tol=CONTACT_TOL,
    )
    if on.any():
        return None
    where = f"surface {contact.surface!r}" if contact.surface is not None else f"any {kind} surface"
    return f"position {np.round(p, 4).tolist()} [m] is not on {where}"


def _xy_distance(polygon_xy: np.ndarray, point: np.ndarray) -> float:
    """Distance [m] on the XY plane from ``point`` (2,) to a convex polygon (N, 2), 0 inside."""
    a, b = polygon_xy, np.roll(polygon_xy, -1, axis=0)
    e, w = b - a, point - a
    cross = e[:, 0] * w[:, 1] - e[:, 1] * w[:, 0]
    if np.all(cross >= 0) or np.all(cross <= 0):
        return 0.0
    t = np.clip(np.sum(w * e, axis=1) / np.maximum(np.sum(e * e, axis=1), 1e-12), 0.0, 1.0)
    return float(np.min(np.linalg.norm(w - t[:, None] * e, axis=1)))


def check_goal(env: Environment) -> None:
    """Raise when no ground surface reaches the goal disc (on the XY plane)."""
    g = env.goal
    center = np.asarray(g.center, dtype=float)
    dist = {s.id: _xy_distance(s.vertices[:, :2], center) for s in env.ground}
    if not dist:
        raise TerrainError(
            "no ground surface: the feet have nothing to stand on", source=env.source or env.name
        )
    nearest = min(dist, key=dist.get)
    if dist[nearest] > g.radius:
        raise TerrainError(
            f"no ground surface reaches the goal region (center {list(g.center)} [m], radius "
            f"{g.radius} m); the nearest, surface {nearest!r}, is {dist[nearest]:.3f} m from "
            f"its center",
            source=env.source or env.name,
        )


def check_start(env: Environment, robot: Robot) -> None:
    """Raise when a start contact is off its surface or the start is not statically balanced
    (the quasi-static oracle's LP: contact forces inside the friction cones that hold the
    robot's weight with the CoM above the feet)."""
    from planner.oracles.quasi_static import QuasiStaticOracle

    for c in env.start.contacts:
        why = _off_surface(env, c)
        if why is not None:
            raise TerrainError(f"start contact {c.effector}: {why}", source=env.source or env.name)
    feasible, _ = QuasiStaticOracle(robot).static_feasible([env.start])
    if not feasible[0]:
        mu = sorted({float(c.mu) for c in env.start.contacts})
        raise TerrainError(
            f"the start stance ({', '.join(env.start.effectors)}; friction {mu}) is not "
            "statically balanced: no contact forces inside the friction cones hold the robot's "
            "weight (quasi-static LP)",
            source=env.source or env.name,
        )


def check_problem(env: Environment, robot: Robot) -> None:
    """Every pre-search check: the start on its surfaces and balanced, the goal reachable."""
    check_start(env, robot)
    check_goal(env)
