"""Terrain from meshes: the example mesh's surfaces, scenes exported and read back, errors that
name the file and the fault, and 1,000+ malformed mesh files that raise only TerrainError."""

from __future__ import annotations

import time

import numpy as np
import pytest
import shapely
import trimesh
from hydra import compose, initialize_config_dir

from planner.conf import build_scene
from planner.errors import DyncontactError, TerrainError
from planner.robot import Robot
from planner.scenes import make_scene
from planner.scenes.mesh import mesh_scene
from planner.terrain import Environment
from planner.terrain.mesh import export_mesh, mesh_surfaces
from tests.conftest import CONF, ROOT

EXAMPLE = ROOT / "examples" / "terrain.obj"
ROBOT = Robot()


def test_example_mesh_is_what_its_script_writes(tmp_path):
    from examples.make_mesh import main

    assert main(tmp_path / "t.obj").read_bytes() == EXAMPLE.read_bytes()


def test_example_surfaces_are_convex_pieces_of_the_mesh_that_hold_a_contact():
    surfaces, src, regions = mesh_surfaces(EXAMPLE)
    mesh = trimesh.load(EXAMPLE, process=False)
    assert src == str(EXAMPLE) and len(regions) == len(surfaces)
    for s in surfaces:
        # every vertex lies on the mesh, and the polygon's normal is the faces' below its centre
        assert trimesh.proximity.closest_point(mesh, s.vertices)[1].max() < 1e-6
        _, dist, tri = trimesh.proximity.closest_point(mesh, s.center[None])
        assert dist[0] < 1e-6 and np.allclose(mesh.face_normals[tri[0]], s.normal, atol=1e-6)
        size = ROBOT.foot_size if s.kind == "ground" else ROBOT.palm_size
        assert shapely.Polygon((s.vertices - s.center) @ _plane(s.normal)).area >= np.prod(size)
    tilt = np.rad2deg([s.tilt for s in surfaces])
    ground = [s for s in surfaces if s.kind == "ground"]
    assert {round(float(s.vertices[0, 2]), 3) for s in ground if s.tilt < 1e-6} == {
        0.0,
        0.08,
        0.16,
        0.24,
    }  # floor, two stairs, the landing
    assert np.isclose(tilt, 10.0, atol=1e-5).sum() == 1  # the ramp
    walls = [s for s in surfaces if s.kind == "wall"]
    assert walls and np.allclose(tilt[[s.id for s in walls]], 90.0)
    assert not any(np.isclose(s.normal, [-1, 0, 0]).all() for s in walls)  # 8 cm risers dropped
    # the floor is one region with a hole (under the stairs): its pieces tile it, no overlap
    floor = [s for s in ground if s.tilt < 1e-6 and abs(s.vertices[0, 2]) < 1e-9]
    assert len({regions[s.id] for s in floor}) == 1
    polys = [shapely.Polygon(s.vertices[:, :2]) for s in floor]
    union = shapely.union_all(polys)
    assert sum(p.area for p in polys) == pytest.approx(union.area, rel=1e-9)
    hole = shapely.box(0.6, -0.6, 3.661, 0.6)
    assert union.intersection(hole).area < 1e-6 and union.area > 4.0


def _plane(n):
    from planner.geometry import frame_from_normal

    return frame_from_normal(n, 0.0)[:, :2]


def test_env_mesh_config_builds_the_example():
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose("plan", overrides=["env=mesh", "env.start=[0.2,0,0.3]", "env.goal=[3,0]"])
    env, _, _ = build_scene(cfg)
    assert env.name == "terrain" and env.source == "examples/terrain.obj"
    assert env.goal.center == (3.0, 0.0) and env.start.feet_yaw() == pytest.approx(0.3)
    feet = np.array([c.position for c in env.start.contacts])
    assert np.linalg.norm(feet[0] - feet[1]) == pytest.approx(0.2)
    assert np.allclose(feet.mean(0), [0.2, 0.0, 0.0])


def _start_goal(env: Environment):
    """The start [x, y, yaw] and the goal of a scene, as env=mesh takes them (these scenes'
    feet start about the origin facing +x)."""
    assert np.allclose(env.start.feet_mean()[:2], 0.0)
    return [0.0, 0.0, 0.0], list(env.goal.center), env.goal.radius


@pytest.mark.parametrize("scene", ["wide_gap", "rubble_field", "rubble_corridor", "step_up"])
@pytest.mark.parametrize("suffix,tol", [(".obj", 1e-12), (".ply", 1e-6), (".stl", 1e-6)])
def test_exported_scene_reads_back_as_the_same_surfaces(tmp_path, scene, suffix, tol):
    env = make_scene(str(ROOT / "examples/step_up.yaml") if scene == "step_up" else scene)
    start, goal, r = _start_goal(env)
    path = export_mesh(env, tmp_path / f"{scene}{suffix}")
    back = mesh_scene(path, start, goal, r, limits={"ground_max_tilt_deg": 45.0})
    assert len(back.surfaces) == len(env.surfaces)
    for a, b in zip(env.surfaces, back.surfaces, strict=True):
        assert a.kind == b.kind and np.allclose(a.normal, b.normal, atol=tol)
        assert len(a.vertices) == len(b.vertices)
        d = np.linalg.norm(a.vertices[:, None] - b.vertices[None], axis=2)
        assert d.min(axis=1).max() < 10 * tol  # the same corners, perhaps from another one on
    for c, d in zip(env.start.contacts, back.start.contacts, strict=True):
        assert np.allclose(c.position, d.position, atol=10 * tol)


def test_exported_scene_gives_the_same_plan(tmp_path):
    from planner import api

    env = make_scene(str(ROOT / "examples/step_up.yaml"))
    start, goal, r = _start_goal(env)
    back = mesh_scene(export_mesh(env, tmp_path / "s.obj"), start, goal, r)
    kw = {"planner": "learned", "model": "default", "time_limit": 60}
    kw["overrides"] = ["planner.max_expansions=40"]
    plans = [api.plan(e, **kw) for e in (env, back)]
    assert all(p.success for p in plans)
    a, b = (p.contacts for p in plans)
    assert [c.effector for c in a] == [c.effector for c in b]
    assert np.allclose([c.position for c in a], [c.position for c in b], atol=1e-9)
    assert np.allclose([c.rpy for c in a], [c.rpy for c in b], atol=1e-9)
    ids = [[s.id for s in e.surfaces] for e in (env, back)]
    assert [ids[0].index(c.surface) for c in a] == [ids[1].index(c.surface) for c in b]
    assert plans[0].dynamics.objective == pytest.approx(plans[1].dynamics.objective, rel=1e-6)


def _floor() -> trimesh.Trimesh:
    """A 1 m square slab, 5 cm thick, its top at z = 0, centred at the origin (12 faces)."""
    return trimesh.creation.box(extents=[1.0, 1.0, 0.05]).apply_translation([0, 0, -0.025])


def _write(tmp_path, name: str, data: bytes | str):
    p = tmp_path / name
    p.write_bytes(data.encode() if isinstance(data, str) else data)
    return p


BAD = {
    "empty.stl": (b"", "empty mesh"),
    "nan.obj": ("v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n", "NaN or inf"),
    "flat.obj": ("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "degenerate faces"),
    "tiny.obj": ("v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nf 1 2 3\n", "no surface a foot fits on"),
    "wall.obj": ("v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n", "no surface a foot fits on"),
    "index.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "cannot read"),
    "terrain.abc": ("1 2 3\n", "unknown mesh format '.abc'; valid:"),
    "points.xyz": ("1 2 3\n", "empty mesh: no faces"),
    "garbage.ply": (b"ply\nformat binary_little_endian 1.0\n\x00\xff", "cannot read"),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_mesh_names_the_file_and_the_fault(tmp_path, name):
    data, fault = BAD[name]
    path = _write(tmp_path, name, data)
    with pytest.raises(TerrainError, match=fault) as info:
        mesh_scene(path)
    assert str(path) in str(info.value) and info.value.source == str(path)


def test_mesh_limits_and_start_are_checked(tmp_path):
    path = _floor().export(tmp_path / "floor.stl") and tmp_path / "floor.stl"
    with pytest.raises(TerrainError, match=r"too many faces: 12 > max_faces 4 \(env.limits"):
        mesh_scene(path, limits={"max_faces": 4})
    with pytest.raises(TerrainError, match=r"unknown env.limits keys.*valid: max_faces"):
        mesh_scene(path, limits={"max_face": 4})
    with pytest.raises(TerrainError, match=r"env.start \[3.0, 0.0, 0.0\]: .*no ground"):
        mesh_scene(path, start=[3, 0, 0])
    with pytest.raises(TerrainError, match=r"env.goal \[x, y\] must be 2 finite numbers"):
        mesh_scene(path, goal=[1, 0, 0])
    with pytest.raises(TerrainError, match="no such mesh file"):
        mesh_scene(tmp_path / "missing.stl")


def _malformed(rng: np.random.Generator, i: int, base: dict[str, bytes]) -> tuple[str, bytes]:
    """One malformed mesh file (name, bytes) of kind ``i % 9``."""
    kind, fmt = i % 9, rng.choice(sorted(base))
    data = base[fmt]
    if kind == 0:  # truncated
        return fmt, data[: rng.integers(0, len(data))]
    if kind == 1:  # bytes flipped
        b = bytearray(data)
        for j in rng.integers(0, len(b), size=rng.integers(1, 8)):
            b[j] = rng.integers(0, 256)
        return fmt, bytes(b)
    if kind == 2:  # random garbage
        return fmt, rng.bytes(int(rng.integers(0, 400)))
    m = _floor()
    v = m.vertices.copy()
    if kind == 3:  # non-finite vertices
        v[rng.integers(0, len(v)), rng.integers(0, 3)] = rng.choice([np.nan, np.inf, -np.inf])
    elif kind == 4:  # zero-area faces
        f, j = m.faces.copy(), rng.integers(0, len(m.faces))
        f[j, 1] = f[j, 0]
        return fmt, _export(trimesh.Trimesh(v, f, process=False), fmt)
    elif kind == 5:  # a single triangle too small for a foot
        s = rng.uniform(1e-5, 0.15)
        tri = trimesh.Trimesh([[0, 0, 0], [s, 0, 0], [0, s, 0]], [[0, 1, 2]], process=False)
        return fmt, _export(tri, fmt)
    elif kind == 6:  # more faces than the limit
        n = int(rng.integers(101, 300))
        big = trimesh.creation.icosphere(2).apply_scale(2.0)
        return fmt, _export(trimesh.Trimesh(big.vertices, big.faces[:n], process=False), fmt)
    elif kind == 7:  # huge coordinates
        v[rng.integers(0, len(v))] *= 10.0 ** rng.integers(7, 300)
    else:  # a floor wound clockwise: it faces down
        quad = [[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0]]
        return fmt, _export(trimesh.Trimesh(quad, [[0, 2, 1], [0, 3, 2]], process=False), fmt)
    return fmt, _export(trimesh.Trimesh(v, m.faces, process=False), fmt)


def _export(mesh: trimesh.Trimesh, fmt: str) -> bytes:
    name, _, kind = fmt.partition(":")
    if name == "stl" and kind == "ascii":
        return mesh.export(file_type="stl_ascii").encode()
    out = mesh.export(file_type=name, **({"encoding": kind} if kind else {}))
    return out.encode() if isinstance(out, str) else out


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # trimesh, writing and reading NaN
def test_fuzz_malformed_mesh_files_raise_only_terrain_errors(tmp_path):
    rng = np.random.default_rng(0)
    m = _floor()
    base = {f: _export(m, f) for f in ("stl", "stl:ascii", "obj", "ply:ascii", "ply:binary")}
    n, refused, t0 = 1100, 0, time.perf_counter()
    faults: dict[str, int] = {}
    for i in range(n):
        fmt, data = _malformed(rng, i, base)
        path = _write(tmp_path, f"m{i}.{fmt.partition(':')[0]}", data)
        try:
            mesh_scene(path, goal=[0.2, 0.0], limits={"max_faces": 100})
        except DyncontactError as exc:
            assert isinstance(exc, TerrainError) and str(path) in str(exc), exc
            refused += 1
            key = exc.fault.split(":")[0].split(" (")[0][:40]
            faults[key] = faults.get(key, 0) + 1
    # some truncated or flipped files still hold the floor; every other kind is refused
    assert refused >= 0.95 * n, (refused, faults)
    assert len(faults) >= 6, faults
    print(f"{n} files, {refused} refused in {time.perf_counter() - t0:.2f} s: {faults}")
