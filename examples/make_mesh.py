"""Write the example terrain mesh: ``python examples/make_mesh.py [out]`` (examples/terrain.obj).

A floor, three 8 cm stairs to a landing, a 10 degree ramp down and a wall beside the stairs [m],
z up, the robot starting at the origin facing +x. Each face is a planar polygon, holes and
notches included, triangulated (earcut): the mesh a CAD or scanning tool would give.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import trimesh
from shapely.geometry import Polygon, box

OUT = Path(__file__).with_name("terrain.obj")
HALF, RISE, DEPTH, X0, WALL = 0.6, 0.08, 0.35, 0.6, (0.2, 2.0, 0.68, 1.6)


def face(poly: Polygon, origin, u, v, normal=None) -> trimesh.Trimesh:
    """``poly`` (2-D, in the frame ``origin + x u + y v``) triangulated, wound counter-clockwise
    seen from ``normal`` (default u x v)."""
    pts, tris = trimesh.creation.triangulate_polygon(poly, engine="earcut")
    origin, u, v = (np.asarray(a, float) for a in (origin, u, v))
    normal = np.cross(u, v) if normal is None else np.asarray(normal, float)
    verts = origin + pts[:, :1] * u + pts[:, 1:2] * v
    n = np.cross(verts[tris[:, 1]] - verts[tris[:, 0]], verts[tris[:, 2]] - verts[tris[:, 0]])
    flip = n @ normal < 0
    tris[flip] = tris[flip][:, ::-1]
    return trimesh.Trimesh(verts, tris, process=False)


def terrain() -> trimesh.Trimesh:
    """The example mesh: every face of the floor, stairs, landing, ramp and wall."""
    top, x_land = 3 * RISE, X0 + 2 * DEPTH
    x_ramp = x_land + 1.0
    x_end = x_ramp + top / np.tan(np.deg2rad(10.0))
    wx0, wx1, wy, wz = WALL
    ex, ey, ez = np.eye(3)
    o = np.zeros(3)
    steps = [(X0 + DEPTH * k, RISE * j) for k in (2, 1, 0) for j in (k + 1, k)]
    profile = Polygon([(X0, 0), (x_end, 0), (x_ramp, top), *steps[:-1]])  # seen from -y: x, z
    floor = box(-0.6, -0.9, 4.6, 0.9).difference(box(X0, -HALF, x_end, HALF))
    parts = [face(floor.difference(box(wx0, HALF, wx1, wy)), o, ex, ey)]
    for k in range(3):
        x1 = X0 + DEPTH * (k + 1) if k < 2 else x_ramp
        z = RISE * (k + 1)
        parts.append(face(box(X0 + DEPTH * k, -HALF, x1, HALF), z * ez, ex, ey))
        parts.append(face(box(-HALF, RISE * k, HALF, z), (X0 + DEPTH * k) * ex, ey, ez, -ex))
    length = np.hypot(x_end - x_ramp, top)
    slope = np.array([x_end - x_ramp, 0.0, -top]) / length
    parts.append(face(box(0, -HALF, length, HALF), [x_ramp, 0, top], slope, ey))
    parts.append(face(profile, -HALF * ey, ex, ez, -ey))  # the stairs' sides
    parts.append(face(profile.intersection(box(wx1, 0, x_end, 1)), HALF * ey, ex, ez, ey))
    wall = box(wx0, 0, wx1, wz)
    parts.append(face(wall.difference(profile), HALF * ey, ex, ez, -ey))  # beside the stairs
    parts.append(face(wall, wy * ey, ex, ez, ey))
    parts.append(face(box(wx0, HALF, wx1, wy), wz * ez, ex, ey))
    for x, n in ((wx0, -ex), (wx1, ex)):
        parts.append(face(box(HALF, 0, wy, wz), x * ex, ey, ez, n))
    mesh = trimesh.util.concatenate(parts)
    mesh.merge_vertices()
    mesh.vertices = np.round(mesh.vertices, 9)  # the file's text does not depend on rounding
    return mesh


def main(out: str | Path = OUT) -> Path:
    out = Path(out)
    terrain().export(out, file_type="obj", include_normals=False, header=None)
    return out


if __name__ == "__main__":
    print(main(*sys.argv[1:]))
