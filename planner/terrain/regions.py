"""Planar regions of a triangle mesh and their convex pieces (the polygons that surfaces are).

A region is a set of faces joined by shared edges whose normals lie within an angle of the
region's first face's normal. Its polygon is the union of its faces projected into the region's
plane; a non-convex polygon (or one with holes) is cut into convex pieces: a constrained Delaunay
triangulation whose triangles are merged greedily across their longest shared edges while the
union stays convex (Hertel-Mehlhorn).
"""

from __future__ import annotations

from collections import deque

import numpy as np
import shapely
from scipy.sparse import coo_matrix
from shapely.affinity import translate
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from planner.geometry import frame_from_normal

CONVEX_TOL = 1e-9  # relative area difference to the convex hull below which a polygon is convex


def planar_regions(faces: np.ndarray, normals: np.ndarray, angle_tol: float) -> list[np.ndarray]:
    """Face indices of each region, regions in the order of their first face.

    Args:
        faces: (F, 3) vertex indices of the triangles.
        normals: (F, 3) unit face normals.
        angle_tol: largest angle between a face's normal and its region's first face's [rad].
    """
    n = len(faces)
    edges = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    _, edge_id = np.unique(edges, axis=0, return_inverse=True)
    owner = np.repeat(np.arange(n), 3)
    by_edge = coo_matrix((np.ones(3 * n), (edge_id.ravel(), owner))).tocsr()
    adjacency = (by_edge.T @ by_edge).tocsr()  # faces sharing an edge (and each face itself)
    region = np.full(n, -1)
    out, cos_tol = [], np.cos(angle_tol)
    for seed in range(n):
        if region[seed] >= 0:
            continue
        region[seed] = len(out)
        members, queue = [seed], deque([seed])
        while queue:
            f = queue.popleft()
            nb = adjacency.indices[adjacency.indptr[f] : adjacency.indptr[f + 1]]
            nb = nb[(region[nb] < 0) & (normals[nb] @ normals[seed] >= cos_tol)]
            region[nb] = len(out)
            members.extend(nb.tolist())
            queue.extend(nb.tolist())
        out.append(np.array(sorted(members)))
    return out


def region_frame(vertices: np.ndarray, faces: np.ndarray, areas: np.ndarray, normals: np.ndarray):
    """(origin (3,), frame (3, 3) with columns u, v, n) of a region's plane: n the area-weighted
    mean normal, the origin the area-weighted centroid of the faces [m]."""
    n = areas @ normals
    n = n / np.linalg.norm(n)
    origin = areas @ vertices[faces].mean(axis=1) / areas.sum()
    return origin, frame_from_normal(n, 0.0)


def region_polygon(vertices: np.ndarray, faces: np.ndarray, origin, frame):
    """The union of the faces projected into the plane (``origin``, ``frame``) [m], 2-D."""
    tri = (vertices[faces] - origin) @ frame[:, :2]  # (F, 3, 2)
    return shapely.union_all(shapely.polygons(tri))


def _is_convex(p) -> bool:
    return (
        isinstance(p, Polygon)
        and not p.interiors
        and p.convex_hull.area - p.area <= CONVEX_TOL * max(p.area, 1e-300)
    )


def convex_pieces(polygon) -> list[Polygon]:
    """Convex pieces covering a 2-D (multi)polygon, holes allowed, each counter-clockwise."""
    parts = getattr(polygon, "geoms", [polygon])
    out = []
    for part in parts:
        if not isinstance(part, Polygon) or part.is_empty or part.area <= 0:
            continue
        part = part.simplify(0.0)
        out.extend([part] if _is_convex(part) else _hertel_mehlhorn(part))
    return [orient(p.convex_hull, 1.0) for p in out if p.area > 0]


def _hertel_mehlhorn(polygon: Polygon) -> list[Polygon]:
    """Merge a constrained Delaunay triangulation's triangles while the unions stay convex."""
    tris = [t for t in shapely.constrained_delaunay_triangles(polygon).geoms if t.area > 0]
    shared: dict[tuple, list[int]] = {}
    for i, t in enumerate(tris):
        c = np.asarray(t.exterior.coords)[:3]
        for a, b in ((0, 1), (1, 2), (2, 0)):
            key = tuple(sorted((tuple(c[a]), tuple(c[b]))))
            shared.setdefault(key, []).append(i)
    diagonals = sorted(
        (k for k, v in shared.items() if len(v) == 2),
        key=lambda k: -np.hypot(k[0][0] - k[1][0], k[0][1] - k[1][1]),
    )
    root, piece = list(range(len(tris))), dict(enumerate(tris))

    def find(i: int) -> int:
        while root[i] != i:
            i = root[i]
        return i

    for k in diagonals:
        a, b = (find(i) for i in shared[k])
        if a == b:
            continue
        merged = shapely.union(piece[a], piece[b])
        if _is_convex(merged):
            root[b], piece[a] = a, merged
            del piece[b]
    return list(piece.values())


def holds(piece: Polygon, size, angles: int = 12) -> bool:
    """Whether a rectangle of ``size`` (length, width) [m] fits inside the convex ``piece`` at
    one of ``angles`` headings: the intersection of the piece translated by minus each corner
    is where the rectangle's centre may go."""
    lx, ly = 0.5 * np.asarray(size, dtype=float) * (1 - 1e-6)
    if piece.area < 4 * lx * ly:
        return False
    for th in np.linspace(0.0, np.pi, angles, endpoint=False):
        c, s = np.cos(th), np.sin(th)
        where = piece
        for x, y in ((lx, ly), (-lx, ly), (-lx, -ly), (lx, -ly)):
            where = where.intersection(translate(piece, -(c * x - s * y), -(s * x + c * y)))
            if where.is_empty:
                break
        if not where.is_empty:
            return True
    return False


def to_world(piece: Polygon, origin, frame) -> np.ndarray:
    """(N, 3) world vertices [m] of a 2-D piece of the plane (``origin``, ``frame``)."""
    xy = np.asarray(piece.exterior.coords)[:-1]
    return origin + xy @ frame[:, :2].T
