"""Heuristics of the contact search: eq. (7) with a Dijkstra or a Euclidean distance.

h(s) = d(s) + w_s d(s) / Delta d_max, with d(s) the distance to go of the weighted mean contact
position: either the Dijkstra distance of a floating box on an SE(2) grid (paper section V) or the
straight-line distance to the goal region.

Dijkstra grid: cells of ``resolution`` [m] over the scene's XY bounds plus ``padding`` [m], times
``yaw_bins`` headings. Edges: the 8 XY neighbours at the same heading (length = XY distance) and
the two adjacent headings in the same cell (cost ``yaw_cost`` [m]). A cell is blocked when the
robot box (half extents ``box_half`` [m], raised ``box_lift`` [m] above the ground under the cell,
or above the start height over gaps) collides with a wall; cells over gaps stay traversable.
Goal cells are those whose centre lies in the goal region, at every heading.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from planner.errors import UnknownChoiceError
from planner.terrain import Environment


class EuclideanHeuristic:
    """Straight-line XY distance [m] to the goal disc (0 inside)."""

    def __init__(self, env: Environment):
        self.center = np.asarray(env.goal.center, dtype=float)
        self.radius = float(env.goal.radius)

    def distance(self, xy: np.ndarray, yaw: np.ndarray | None = None) -> np.ndarray:
        """(K,) distance to go [m] for points (K, 2)."""
        d = np.linalg.norm(np.atleast_2d(xy)[:, :2] - self.center, axis=1) - self.radius
        return np.maximum(d, 0.0)


class DijkstraHeuristic:
    """Distance to go [m] of a floating box on an SE(2) grid, from Dijkstra at the goal."""

    def __init__(
        self,
        env: Environment,
        resolution: float = 0.1,
        yaw_bins: int = 12,
        padding: float = 1.0,
        box_half: tuple[float, float, float] = (0.15, 0.25, 0.6),
        box_lift: float = 0.3,
        yaw_cost: float = 0.0,
        interpolate: bool = False,
    ):
        self.res, self.nyaw, self.interpolate = float(resolution), int(yaw_bins), bool(interpolate)
        lo, hi = env.bounds()
        self.origin = lo[:2] - padding
        self.shape = tuple(np.ceil((hi[:2] + padding - self.origin) / self.res).astype(int) + 1)
        nx, ny = self.shape
        ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
        centers = self.origin + self.res * np.stack([ix, iy], -1).reshape(-1, 2)  # (C, 2)
        free = np.ones((nx * ny, self.nyaw), dtype=bool)
        if env.walls:
            _, zg, _ = env.queries.project_vertical(centers, "ground")
            zg = np.where(np.isfinite(zg), zg, float(env.start.feet_mean()[2]))
            box_c = np.c_[centers, zg + box_lift + box_half[2]]
            # only cells near a wall's XY bounding box can collide
            reach = float(np.hypot(box_half[0], box_half[1]))
            near = np.zeros(len(centers), dtype=bool)
            for w in env.walls:
                wlo, whi = w.vertices[:, :2].min(0) - reach, w.vertices[:, :2].max(0) + reach
                near |= np.all((centers >= wlo) & (centers <= whi), axis=1)
            sel = np.flatnonzero(near)
            for b in range(self.nyaw):
                yaw = b * 2 * np.pi / self.nyaw
                free[sel, b] = ~env.queries.box_collides(
                    box_c[sel], np.full(len(sel), yaw), box_half, kind="wall"
                )
        self.free = free.reshape(nx, ny, self.nyaw)
        goal = env.goal.contains(centers).reshape(nx, ny)
        self.dist = self._dijkstra(goal, float(yaw_cost))  # (nx, ny, nyaw)

    def _dijkstra(self, goal: np.ndarray, yaw_cost: float) -> np.ndarray:
        nx, ny, nb = self.free.shape
        idx = np.arange(nx * ny * nb).reshape(nx, ny, nb)
        rows, cols, w = [], [], []
        for dx, dy in ((1, 0), (0, 1), (1, 1), (1, -1)):
            a = idx[max(0, -dx) : nx - max(0, dx), max(0, -dy) : ny - max(0, dy)]
            b = idx[max(0, dx) : nx - max(0, -dx) or None, max(0, dy) : ny - max(0, -dy) or None]
            fa = self.free.reshape(-1)[a.ravel()]
            fb = self.free.reshape(-1)[b.ravel()]
            ok = fa & fb
            rows.append(a.ravel()[ok])
            cols.append(b.ravel()[ok])
            w.append(np.full(ok.sum(), self.res * np.hypot(dx, dy)))
        if nb > 1:
            a, b = idx, np.roll(idx, -1, axis=2)
            ok = (self.free & np.roll(self.free, -1, axis=2)).ravel()
            rows.append(a.ravel()[ok])
            cols.append(b.ravel()[ok])
            w.append(np.full(ok.sum(), max(yaw_cost, 1e-9)))
        n = nx * ny * nb
        graph = coo_matrix(
            (np.concatenate(w), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)
        ).tocsr()
        sources = idx[goal & np.any(self.free, axis=2)].ravel()
        sources = sources[self.free.reshape(-1)[sources]]
        if len(sources) == 0:
            return np.full((nx, ny, nb), np.inf)
        d = dijkstra(graph, directed=False, indices=sources, min_only=True)
        return d.reshape(nx, ny, nb)

    def distance(self, xy: np.ndarray, yaw: np.ndarray | float = 0.0) -> np.ndarray:
        """(K,) distance to go [m] at points (K, 2) and headings (K,) [rad] (inf if blocked).

        With ``interpolate``, bilinear in the four cells around each point at its heading, so
        that poses a few cm apart are told apart (a nearest-cell value makes plateaus the greedy
        search wanders over); else, or where one of the four is blocked, the nearest cell.
        Points outside the grid use the nearest border cell plus the distance to it.
        """
        p = np.atleast_2d(xy)[:, :2]
        hi = np.array(self.shape) - 1
        f = (p - self.origin) / self.res
        i = np.clip(np.rint(f).astype(int), 0, hi)
        off = np.linalg.norm(p - (self.origin + self.res * i), axis=1)
        off = np.where(np.any((f < -0.5) | (f > np.array(self.shape) - 0.5), axis=1), off, 0.0)
        b = (
            np.rint(np.broadcast_to(yaw, (len(p),)) / (2 * np.pi / self.nyaw)).astype(int)
            % self.nyaw
        )
        lo = np.clip(np.floor(f).astype(int), 0, hi - 1)
        w = np.clip(f - lo, 0.0, 1.0)
        d = self.dist
        cell = d[i[:, 0], i[:, 1], b]
        if not self.interpolate:
            return cell + off
        with np.errstate(invalid="ignore"):  # a blocked (inf) corner at weight 0 gives NaN
            near = (
                (1 - w[:, 0]) * (1 - w[:, 1]) * d[lo[:, 0], lo[:, 1], b]
                + w[:, 0] * (1 - w[:, 1]) * d[lo[:, 0] + 1, lo[:, 1], b]
                + (1 - w[:, 0]) * w[:, 1] * d[lo[:, 0], lo[:, 1] + 1, b]
                + w[:, 0] * w[:, 1] * d[lo[:, 0] + 1, lo[:, 1] + 1, b]
            )
        return np.where(np.isfinite(near) & (off == 0.0), near, cell + off)


def make_heuristic(name: str, env: Environment, **options):
    """``dijkstra`` or ``euclidean`` distance-to-go of eq. (7)."""
    if name == "dijkstra":
        return DijkstraHeuristic(env, **options)
    if name == "euclidean":
        return EuclideanHeuristic(env)
    raise UnknownChoiceError("heuristic", name, ("dijkstra", "euclidean"))
