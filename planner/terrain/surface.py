"""One planar convex polygonal surface of the terrain, validated on construction."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from numbers import Integral

import numpy as np

from planner.errors import TerrainError
from planner.geometry import polygon_area_normal

KINDS: tuple[str, ...] = ("ground", "wall")
PLANARITY_TOL = 1e-6  # [m] largest vertex distance from the surface plane
AREA_TOL = 1e-8  # [m^2]
#: largest vertex coordinate [m]: far beyond any scene, small enough that areas cannot overflow
COORD_MAX = 1e6


@dataclass(frozen=True, eq=False)
class Surface:
    """A planar convex polygon in the world frame.

    Attributes:
        id: unique identifier within its environment.
        vertices: (N, 3) world-frame vertices [m], counter-clockwise seen from the side the
            normal points to.
        normal: unit outward normal (3,); the side a contact presses against.
        kind: ``"ground"`` (feet) or ``"wall"`` (palms).
        mu: Coulomb friction coefficient (> 0).
    """

    id: int | str
    vertices: np.ndarray
    normal: np.ndarray
    kind: str = "ground"
    mu: float = 0.5

    @classmethod
    def create(
        cls,
        id: int | str,
        vertices,
        normal=None,
        kind: str = "ground",
        mu: float = 0.5,
        source: str | None = None,
    ) -> Surface:
        """Validate and build a surface; ``normal`` defaults to the one implied by the winding.

        Raises:
            TerrainError: naming ``source`` (a file), the surface id and the fault.
        """

        def fail(fault: str) -> TerrainError:
            return TerrainError(fault, source=source, surface=id)

        mu = _check_fields(id, kind, mu, fail)
        v = _check_vertices(vertices, fail)
        area_normal = polygon_area_normal(v)
        area = float(np.linalg.norm(area_normal))
        if area < AREA_TOL:
            raise fail(f"zero area polygon (area {area:.3g} m^2)")
        n_wind = area_normal / area
        if normal is None:
            n = n_wind
        else:
            try:
                n = np.asarray(normal, dtype=float).reshape(-1)
            except (TypeError, ValueError):
                raise fail(f"normal must be a finite non-zero [x, y, z], got {normal!r}") from None
            if n.shape != (3,) or not np.all(np.isfinite(n)) or np.linalg.norm(n) < 1e-9:
                raise fail(f"normal must be a finite non-zero [x, y, z], got {normal!r}")
            if abs(np.linalg.norm(n) - 1.0) > 1e-12:  # keep unit normals bit-exact (round trips)
                n = n / np.linalg.norm(n)
        dist = np.abs((v - v.mean(axis=0)) @ n_wind)
        if dist.max() > PLANARITY_TOL:
            raise fail(f"non-planar vertices (max distance {dist.max():.3g} m from the plane)")
        if normal is not None:
            if float(n @ n_wind) < 0:
                raise fail("wrong winding: vertices are clockwise seen from the normal side")
            if float(n @ n_wind) < 1 - 1e-6:
                raise fail("normal is not perpendicular to the polygon's plane")
        # Convexity and simplicity: every turn left (seen from n) and one full turn in total.
        e = np.roll(v, -1, axis=0) - v
        if np.any(np.linalg.norm(e, axis=1) < 1e-9):
            raise fail("repeated consecutive vertices")
        turns = np.cross(e, np.roll(e, -1, axis=0)) @ n
        if np.any(turns < -1e-12):
            raise fail("non-convex polygon")
        u = e - np.outer(e @ n, n)
        ang = np.arctan2(
            np.cross(u, np.roll(u, -1, axis=0)) @ n, np.sum(u * np.roll(u, -1, axis=0), 1)
        )
        if abs(ang.sum() - 2 * np.pi) > 1e-6:
            raise fail("self-intersecting polygon (winds more than once)")
        v.setflags(write=False)
        n.setflags(write=False)
        return cls(id=id, vertices=v, normal=n, kind=kind, mu=mu)

    @property
    def center(self) -> np.ndarray:
        """Vertex centroid [m]."""
        return self.vertices.mean(axis=0)

    @property
    def tilt(self) -> float:
        """Angle between the normal and world z [rad] (0 for flat ground, pi/2 for walls)."""
        return float(np.arccos(np.clip(self.normal[2], -1.0, 1.0)))

    def inward_edge_normals(self) -> tuple[np.ndarray, np.ndarray]:
        """(edge start points (N, 3), in-plane unit normals pointing inside (N, 3))."""
        e = np.roll(self.vertices, -1, axis=0) - self.vertices
        inward = np.cross(self.normal, e)
        return self.vertices, inward / np.linalg.norm(inward, axis=1, keepdims=True)

    def to_dict(self) -> dict:
        return {
            "id": self.id,
            "kind": self.kind,
            "vertices": [[float(c) for c in p] for p in self.vertices],
            "normal": [float(c) for c in self.normal],
            "mu": float(self.mu),
        }

    @classmethod
    def from_dict(cls, d: Mapping, source: str | None = None) -> Surface:
        if not isinstance(d, Mapping):
            raise TerrainError(f"each surface must be a mapping, got {d!r}", source=source)
        if "id" not in d:
            raise TerrainError(f"surface without an 'id' field: {dict(d)!r}", source=source)
        if "vertices" not in d:
            raise TerrainError("missing field 'vertices'", source=source, surface=d["id"])
        unknown = set(d) - {"id", "kind", "vertices", "normal", "mu"}
        if unknown:
            raise TerrainError(
                f"unknown fields {sorted(unknown)}; valid: id, kind, vertices, normal, mu",
                source=source,
                surface=d["id"],
            )
        return cls.create(
            d["id"],
            d["vertices"],
            d.get("normal"),
            d.get("kind", "ground"),
            d.get("mu", 0.5),
            source=source,
        )


def _check_fields(id, kind, mu, fail) -> float:
    """Validate a surface's id, kind and friction; returns mu as a float."""
    if isinstance(id, bool) or not isinstance(id, (Integral, str)):
        raise fail(f"surface id must be an integer or a string, got {id!r}")
    if not isinstance(kind, str) or kind not in KINDS:
        raise fail(f"unknown kind {kind!r}; valid choices: {', '.join(KINDS)}")
    if isinstance(mu, bool):
        raise fail(f"friction mu must be a number, got {mu!r}")
    try:
        mu = float(mu)
    except (TypeError, ValueError, OverflowError):
        raise fail(f"friction mu must be a number, got {mu!r}") from None
    if not np.isfinite(mu) or mu <= 0:
        raise fail(f"friction mu must be finite and > 0, got {mu!r}")
    return mu


def _check_vertices(vertices, fail) -> np.ndarray:
    """(N, 3) finite float vertices of at least 3 points, within ``COORD_MAX``."""
    if isinstance(vertices, (str, bytes)):
        raise fail(f"vertices must be a list of [x, y, z], got {vertices!r}")
    try:
        v = np.asarray(vertices, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise fail(f"vertices must be a list of [x, y, z], got {vertices!r}") from None
    if v.ndim != 2 or v.shape[1] != 3:
        raise fail(f"vertices must have shape (N, 3), got {v.shape}")
    if len(v) < 3:
        raise fail(f"a polygon needs at least 3 vertices, got {len(v)}")
    if not np.all(np.isfinite(v)):
        raise fail("vertices contain NaN or inf")
    if np.abs(v).max() > COORD_MAX:
        raise fail(f"a vertex coordinate exceeds {COORD_MAX:g} m: {np.abs(v).max():.3g}")
    return v


def rectangle(center, size: tuple[float, float], R: np.ndarray | None = None) -> np.ndarray:
    """Vertices (4, 3) of a rectangle of (length x, width y) [m] centred at ``center``.

    The rectangle lies in the x-y plane of the frame ``R`` (identity: horizontal), counter-clockwise
    seen from that frame's +z.
    """
    lx, ly = 0.5 * size[0], 0.5 * size[1]
    local = np.array([[-lx, -ly, 0.0], [lx, -ly, 0.0], [lx, ly, 0.0], [-lx, ly, 0.0]])
    R = np.eye(3) if R is None else np.asarray(R, dtype=float)
    return np.asarray(center, dtype=float) + local @ R.T
