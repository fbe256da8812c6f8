"""Terrain from a triangle mesh (any format trimesh reads) and scenes written as meshes.

A mesh is read in metres, z up, each face's normal given by its winding (counter-clockwise seen
from the side a contact presses on). It is split into planar regions, each region's polygon into
convex pieces (:mod:`planner.terrain.regions`); a piece becomes a ground surface when its normal
lies within ``ground_max_tilt_deg`` of +z and it holds the foot, a wall when its normal lies
within ``wall_tol_deg`` of horizontal and it holds the palm; the rest is dropped.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np

from planner.conf import yaml_defaults
from planner.errors import TerrainError
from planner.terrain.surface import COORD_MAX, Surface

#: [m^2] a face of smaller area is degenerate
DEGENERATE_AREA = 1e-12
#: bytes a file may take per face allowed (a guard before parsing a file far too large)
BYTES_PER_FACE = 1024


@dataclass(frozen=True)
@yaml_defaults("env/mesh.yaml", key="limits")
class MeshLimits:
    """How a mesh becomes surfaces (conf/env/mesh.yaml ``limits``): max_faces, angle_tol_deg
    [deg], ground_max_tilt_deg [deg], wall_tol_deg [deg], min_area [m^2]."""

    max_faces: int
    angle_tol_deg: float
    ground_max_tilt_deg: float
    wall_tol_deg: float
    min_area: float

    @classmethod
    def of(cls, limits: MeshLimits | Mapping | None, source: str) -> MeshLimits:
        """``limits`` as MeshLimits; a mapping's unknown keys are refused."""
        if limits is None or isinstance(limits, MeshLimits):
            return limits or cls()
        names = [f.name for f in fields(cls)]
        unknown = sorted(set(limits) - set(names))
        if unknown:
            raise TerrainError(
                f"unknown env.limits keys {unknown}; valid: {', '.join(names)}", source=source
            )
        return cls(**limits)


def read_mesh(mesh, max_faces: int) -> tuple[np.ndarray, np.ndarray, str]:
    """(vertices (V, 3) [m], faces (F, 3), source) of a mesh file or a ``trimesh.Trimesh``.

    Raises:
        TerrainError: naming the file: unreadable, empty, too many faces, face indices out of
            range, non-finite or huge vertices, degenerate faces.
    """
    import trimesh

    if isinstance(mesh, trimesh.Trimesh):
        src = "<trimesh.Trimesh>"
    else:
        src, path = str(mesh), Path(mesh)
        formats = sorted(trimesh.available_formats())
        if path.suffix.lower().lstrip(".") not in formats:
            raise TerrainError(
                f"unknown mesh format {path.suffix!r}; valid: {', '.join(formats)}", source=src
            )
        if not path.is_file():
            raise TerrainError("no such mesh file", source=src)
        size = path.stat().st_size
        if size > BYTES_PER_FACE * max_faces + 65536:
            raise TerrainError(
                f"file of {size} bytes is too large for max_faces {max_faces} "
                f"(env.limits.max_faces)",
                source=src,
            )
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                mesh = trimesh.load(path, force="mesh", process=False)
        except Exception as exc:  # trimesh's loaders raise any type on a malformed file
            msg = f"cannot read the mesh: {type(exc).__name__}: {exc}"
            raise TerrainError(msg, source=src) from exc
        if not isinstance(mesh, trimesh.Trimesh):
            raise TerrainError(f"no triangle mesh in the file ({type(mesh).__name__})", source=src)
    v = np.asarray(mesh.vertices, dtype=float).reshape(-1, 3)
    f = np.asarray(mesh.faces).reshape(-1, 3)
    return (*_checked(v, f, max_faces, src), src)


def _checked(v: np.ndarray, f: np.ndarray, max_faces: int, src: str):
    """The vertices and faces, or the first fault found."""
    if len(f) == 0 or len(v) == 0:
        raise TerrainError("empty mesh: no faces", source=src)
    if len(f) > max_faces:
        raise TerrainError(
            f"too many faces: {len(f)} > max_faces {max_faces} (env.limits.max_faces)", source=src
        )
    if not np.issubdtype(f.dtype, np.integer) or f.min() < 0 or f.max() >= len(v):
        raise TerrainError(f"face indices outside the {len(v)} vertices", source=src)
    bad = ~np.all(np.isfinite(v), axis=1)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise TerrainError(f"{bad.sum()} vertices are NaN or inf (first: vertex {i})", source=src)
    if np.abs(v).max() > COORD_MAX:
        raise TerrainError(f"a vertex coordinate exceeds {COORD_MAX:g} m", source=src)
    area = 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1)
    bad = area < DEGENERATE_AREA
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise TerrainError(
            f"{bad.sum()} degenerate faces (area below {DEGENERATE_AREA:g} m^2; first: face {i})",
            source=src,
        )
    return v, f


def _merged(v: np.ndarray, f: np.ndarray):
    """Exact duplicate vertices merged (an STL repeats each face's), so faces share edges."""
    v, inverse = np.unique(v, axis=0, return_inverse=True)
    return v, inverse.reshape(-1)[f]


def mesh_surfaces(
    mesh,
    limits: MeshLimits | Mapping | None = None,
    mu: float = 0.5,
    foot_size: Sequence[float] | None = None,
    palm_size: Sequence[float] | None = None,
) -> tuple[tuple[Surface, ...], str, list[int]]:
    """(surfaces, source, each surface's planar region) of a mesh file or ``trimesh.Trimesh``;
    ids 0, 1, ... in the order of the regions' first faces. ``foot_size``/``palm_size`` [m]:
    the robot's (None: conf/robot/humanoid.yaml).

    Raises:
        TerrainError: naming the file: a fault of :func:`read_mesh`, or no ground piece that
            holds the foot.
    """
    import shapely

    from planner.robot import Robot
    from planner.terrain import regions

    src = "<trimesh.Trimesh>" if not isinstance(mesh, (str, Path)) else str(mesh)
    lim = MeshLimits.of(limits, src)
    v, f, src = read_mesh(mesh, int(lim.max_faces))
    v, f = _merged(v, f)
    robot = Robot()
    size = {"ground": foot_size or robot.foot_size, "wall": palm_size or robot.palm_size}
    cross = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    area = 0.5 * np.linalg.norm(cross, axis=1)
    normals = cross / (2 * area[:, None])
    ground_z = np.cos(np.deg2rad(lim.ground_max_tilt_deg))
    wall_z = np.sin(np.deg2rad(lim.wall_tol_deg))
    out: list[Surface] = []
    region_of: list[int] = []
    try:
        for r, faces in enumerate(
            regions.planar_regions(f, normals, np.deg2rad(lim.angle_tol_deg))
        ):
            origin, frame = regions.region_frame(v, f[faces], area[faces], normals[faces])
            nz = frame[2, 2]
            kind = "ground" if nz >= ground_z else "wall" if abs(nz) <= wall_z else None
            if kind is None:
                continue
            polygon = regions.region_polygon(v, f[faces], origin, frame)
            for piece in regions.convex_pieces(polygon):
                if piece.area >= lim.min_area and regions.holds(piece, size[kind]):
                    verts = regions.to_world(piece, origin, frame)
                    out.append(Surface.create(len(out), verts, frame[:, 2], kind, mu, src))
                    region_of.append(r)
    except shapely.errors.GEOSException as exc:
        raise TerrainError(f"cannot split the mesh into polygons: {exc}", source=src) from exc
    if not any(s.kind == "ground" for s in out):
        foot = " x ".join(f"{x:g}" for x in size["ground"])
        raise TerrainError(
            f"no surface a foot fits on: no planar region with a normal within "
            f"{lim.ground_max_tilt_deg:g} deg of +z holds the {foot} m foot "
            f"({len(f)} faces, {len(out)} wall pieces)",
            source=src,
        )
    return tuple(out), src, region_of


def surfaces_mesh(surfaces: Sequence[Surface]):
    """One ``trimesh.Trimesh`` of the surfaces' polygons, each fan-triangulated (exact: the
    polygons are convex) and wound counter-clockwise seen from its normal."""
    import trimesh

    verts, faces, n = [], [], 0
    for s in surfaces:
        k = len(s.vertices)
        verts.append(s.vertices)
        faces.append(n + np.c_[np.zeros(k - 2, int), np.arange(1, k - 1), np.arange(2, k)])
        n += k
    return trimesh.Trimesh(np.concatenate(verts), np.concatenate(faces), process=False)


def export_mesh(surfaces, path: str | Path) -> Path:
    """Write an environment's (or a sequence of surfaces') polygons as one mesh file; the
    format is the suffix's (``.obj`` with 17 decimals: the round trip is exact; ``.ply`` and
    ``.stl`` in float32). Returns the path."""
    path = Path(path)
    surfaces = getattr(surfaces, "surfaces", surfaces)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        kw = {"digits": 17} if path.suffix.lower() == ".obj" else {}
        surfaces_mesh(surfaces).export(path, **kw)
    except ValueError as exc:  # trimesh: an unknown export format
        raise TerrainError(f"cannot write the mesh: {exc}", source=str(path)) from exc
    return path
