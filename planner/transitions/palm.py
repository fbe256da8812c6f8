"""Palm contact candidates: rays from the approximated shoulder to walls (Fig. 2 right).

For each palm, rays leave the shoulder (``robot.shoulder_offset`` in the mean-feet frame, mirrored
for the right arm) over a fixed fan of directions: azimuths measured from the feet heading
towards the palm's side, times elevations above the horizontal. The first front-side hit on a wall
within ``robot.arm_reach`` whose palm rectangle lies inside the wall polygon is a candidate; the
palm frame has z along the wall normal and x along the feet heading projected on the wall.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from planner.conf import defaults
from planner.contact import Contact, Stance
from planner.errors import ConfigError
from planner.geometry import frame_from_normal, matrix_to_rpy
from planner.robot import Robot
from planner.terrain import Environment
from planner.transitions.foot import CACHE_SIZE, KinematicLimits, rotate_z, shoulder_world


@dataclass(frozen=True)
class PalmDirections:
    """The ray fan of palm transitions (conf/transitions/ ``palm``).

    Attributes:
        azimuth_deg: angles from the feet heading towards the palm's side [deg].
        elevation_deg: angles above the horizontal [deg].
    """

    azimuth_deg: tuple[float, ...]
    elevation_deg: tuple[float, ...]

    @classmethod
    def from_config(cls, cfg: Mapping | None = None) -> PalmDirections:
        """From a ``palm`` mapping; None: conf/transitions/paper60.yaml's (the planner's default
        transition model)."""
        if cfg is None:
            cfg = defaults("transitions/paper60.yaml")["palm"]
        try:
            return cls(
                tuple(float(a) for a in cfg["azimuth_deg"]),
                tuple(float(e) for e in cfg["elevation_deg"]),
            )
        except KeyError as exc:
            raise ConfigError(
                f"transitions.palm needs {exc.args[0]!r}; keys: azimuth_deg, elevation_deg"
            ) from None

    def local(self, palm: str) -> np.ndarray:
        """(D, 3) unit ray directions in the mean-feet frame for ``palm``."""
        side = 1.0 if palm.startswith("left") else -1.0
        az = np.deg2rad(np.array(self.azimuth_deg))[:, None] * side
        el = np.deg2rad(np.array(self.elevation_deg))[None, :]
        d = np.stack(
            np.broadcast_arrays(np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)),
            axis=-1,
        )
        return d.reshape(-1, 3)


class PalmTransitions:
    """Palm candidates of a stance by ray casting against the scene's walls (none without
    walls), with the robot's shoulder offset, arm reach and palm size."""

    def __init__(
        self, env: Environment, robot: Robot, directions: PalmDirections, limits: KinematicLimits
    ):
        self.env, self.robot, self.directions, self.limits = env, robot, directions, limits
        self.has_walls = len(env.walls) > 0
        self.ids = [s.id for s in env.surfaces]
        self.mus = np.array([s.mu for s in env.surfaces])
        self._local = {p: directions.local(p) for p in ("left_palm", "right_palm")}
        self._walls = env.queries.indices("wall") if self.has_walls else np.zeros(0, dtype=int)
        self._cache: dict[tuple, tuple | None] = {}

    def cast(self, origin: np.ndarray, dirs: np.ndarray, max_distance: float):
        """First front-side wall hit of rays from one origin, vectorised over the few walls.

        Args:
            origin: (3,) ray origin [m]; dirs: (D, 3) unit directions; max_distance: [m].

        Returns:
            (surface index (D,), -1 on a miss; hit points (D, 3) [m]; distances (D,) [m]).
        """
        q, w = self.env.queries, self._walls
        n, v0 = q.normals[w], q.vertices[w, 0]  # (W, 3)
        denom = dirs @ n.T  # (D, W); < 0: the ray meets the front side
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.sum((v0 - origin) * n, axis=1)[None] / denom
            t = np.where(np.isfinite(t), t, -1.0)
        pts = origin + t[..., None] * dirs[:, None, :]  # (D, W, 3)
        V, N = q.vertices[w], q.inward[w]  # (W, Vn, 3)
        edge = np.einsum("dwvi,wvi->dwv", pts[:, :, None, :] - V[None], N)
        valid_edge = np.linalg.norm(N, axis=2) > 0.5
        inside = np.all((edge >= -1e-12) | ~valid_edge[None], axis=2)
        ok = (denom < -1e-12) & (t > 0) & (t <= max_distance) & inside
        t = np.where(ok, t, np.inf)
        best = np.argmin(t, axis=1)
        rows = np.arange(len(dirs))
        dist = t[rows, best]
        hit = np.isfinite(dist)
        idx = np.where(hit, w[best], -1)
        return idx, np.where(hit[:, None], pts[rows, best], np.nan), dist

    def candidates(self, stance: Stance, palm: str) -> list[Contact]:
        """New contacts of ``palm`` reachable from ``stance``'s feet (empty without walls)."""
        if not self.has_walls:
            return []
        hits = self._hits(stance, palm)
        if hits is None:
            return []
        idx, pts, R, inside, keys, made = hits
        if palm in stance:
            inside = inside & (
                np.linalg.norm(pts - stance[palm].position, axis=1) >= self.limits.min_move
            )
        sel = [int(i) for i in np.flatnonzero(inside)]
        new = [i for i in sel if i not in made]
        if new:  # matrix_to_rpy works row by row: the same angles in any batch
            rpy = matrix_to_rpy(R[new])
            for j, i in enumerate(new):
                made[i] = Contact(palm, pts[i], rpy[j], self.ids[idx[i]], float(self.mus[idx[i]]))
        out, seen = [], set()
        for i in sel:
            if keys[i] in seen:  # two rays can hit the same point (a corner)
                continue
            seen.add(keys[i])
            out.append(made[i])
        return out

    def _hits(self, stance: Stance, palm: str):
        """The fan's wall hits from ``stance``'s feet: (surfaces, points, frames, footprint
        inside, rounded points, {row: Contact}), or None when no ray reaches a wall. Cached per
        pair of feet poses, which many states share."""
        feet = [stance[f] for f in ("left_foot", "right_foot")]
        key = (palm, *[b for c in feet for b in (c.position.tobytes(), c.rpy.tobytes())])
        if key in self._cache:
            return self._cache[key]
        if len(self._cache) >= CACHE_SIZE:
            self._cache.clear()
        r, q = self.robot, self.env.queries
        heading = stance.feet_yaw()
        origin = shoulder_world(r, palm, stance.feet_mean(), np.array([heading]))[0]
        loc = self._local[palm]
        dirs = rotate_z(loc, np.full(len(loc), heading))
        idx, pts, dist = self.cast(origin, dirs, r.arm_reach[1])
        ok = (idx >= 0) & (dist >= r.arm_reach[0]) & (dist <= r.arm_reach[1])
        hits = None
        if np.any(ok):
            idx, pts = idx[ok], pts[ok]
            R = frame_from_normal(q.normals[idx], heading)
            inside = q.footprint_inside(idx, pts, R, r.palm_size, self.limits.palm_margin)
            keys = [tuple(np.round(p, 3)) for p in pts]
            hits = (idx, pts, R, inside, keys, {})
        self._cache[key] = hits
        return hits
