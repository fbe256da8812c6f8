"""Surfaces, environment files and the vectorised terrain queries."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from planner.errors import TerrainError
from planner.geometry import frame_from_normal, matrix_to_rpy, rot_x, rot_y, rpy_to_matrix
from planner.robot import Robot
from planner.scenes import make_scene
from planner.terrain import Environment, Surface
from planner.terrain.surface import rectangle
from planner.transitions.foot import KinematicLimits
from planner.transitions.palm import PalmDirections, PalmTransitions

SQUARE = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]


def test_rpy_matrix_round_trip():
    rng = np.random.default_rng(0)
    rpy = np.column_stack(
        [rng.uniform(-3, 3, 50), rng.uniform(-1.5, 1.5, 50), rng.uniform(-3, 3, 50)]
    )
    R = rpy_to_matrix(rpy)
    assert np.allclose(np.einsum("kij,kil->kjl", R, R), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(R), 1.0)
    assert np.allclose(matrix_to_rpy(R), rpy, atol=1e-9)


def test_frame_from_normal_keeps_heading():
    n = rot_y(0.3) @ rot_x(-0.2) @ np.array([0.0, 0.0, 1.0])
    R = frame_from_normal(n, 0.7)
    assert np.allclose(R[:, 2], n)
    assert np.allclose(R.T @ R, np.eye(3), atol=1e-12)
    heading = np.arctan2(R[1, 0], R[0, 0])
    assert heading == pytest.approx(0.7, abs=0.1)


@pytest.mark.parametrize(
    ("vertices", "kwargs", "fault"),
    [
        ([[0, 0, 0], [1, 0, 0]], {}, "at least 3 vertices"),
        ([[0, 0, 0], [1, 0, 0], [1, 1, 0.1], [0, 1, 0]], {}, "non-planar"),
        ([[0, 0, 0], [2, 0, 0], [1, 0.2, 0], [2, 1, 0], [0, 1, 0]], {}, "non-convex"),
        ([[0, 0, 0], [1, 0, 0], [2, 0, 0]], {}, "zero area"),
        ([[0, 0, 0], [1, 0, np.nan], [1, 1, 0]], {}, "NaN"),
        ([[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]], {"normal": [0, 0, 1]}, "wrong winding"),
        (SQUARE, {"kind": "ceiling"}, "unknown kind 'ceiling'; valid choices: ground, wall"),
        (SQUARE, {"mu": 0.0}, "friction mu must be finite and > 0"),
        (SQUARE, {"mu": -1}, "friction mu"),
    ],
)
def test_bad_surfaces_name_the_fault(vertices, kwargs, fault):
    with pytest.raises(TerrainError) as err:
        Surface.create("s7", vertices, source="scene.yaml", **kwargs)
    msg = str(err.value)
    assert fault in msg
    assert "scene.yaml" in msg and "'s7'" in msg


def test_self_intersecting_pentagram_rejected():
    t = np.deg2rad(90 + 144 * np.arange(5))
    star = np.column_stack([np.cos(t), np.sin(t), np.zeros(5)])
    with pytest.raises(TerrainError, match="self-intersecting"):
        Surface.create(3, star)


def test_bad_file_names_file_surface_and_fault(tmp_path):
    env = make_scene("wide_gap")
    data = env.to_dict()
    data["surfaces"][1]["vertices"][2][2] = 0.3  # lift one vertex: non-planar
    path = tmp_path / "broken.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(TerrainError) as err:
        Environment.load(path)
    assert str(path) in str(err.value) and "surface 1" in str(err.value)
    assert "non-planar" in str(err.value)
    path.write_text("surfaces: [")
    with pytest.raises(TerrainError, match="not valid YAML"):
        Environment.load(path)


@pytest.mark.parametrize("name", ["wide_gap", "rubble_corridor", "tilted_random"])
@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_environment_round_trips_exactly(tmp_path, name, suffix):
    env = make_scene(name)
    path = env.save(tmp_path / f"env{suffix}")
    back = Environment.load(path)
    assert back.to_dict() == env.to_dict()
    for a, b in zip(env.surfaces, back.surfaces, strict=True):
        assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.normal, b.normal)
    if suffix == ".json":
        assert json.loads(path.read_text())["schema"] == "dyncontact.env/1"


def test_vertical_projection_on_tilted_plane():
    R = rot_y(0.3) @ rot_x(0.2)
    s = Surface.create(0, rectangle((0, 0, 0.5), (2.0, 2.0), R))
    q = (
        make_scene("wide_gap")
        .__class__("t", (s,), make_scene("wide_gap").start, make_scene("wide_gap").goal)
        .queries
    )
    rng = np.random.default_rng(1)
    xy = rng.uniform(-0.5, 0.5, size=(200, 2))
    idx, z, n = q.project_vertical(xy)
    assert np.all(idx == 0)
    pts = np.column_stack([xy, z])
    # recomputed: the projected points lie on the plane
    assert np.allclose((pts - s.vertices[0]) @ s.normal, 0.0, atol=1e-12)
    assert np.allclose(n, s.normal)
    idx, z, _ = q.project_vertical(np.array([[5.0, 5.0]]))
    assert idx[0] == -1 and np.isnan(z[0])


def test_footprint_inside_any_orientation():
    env = make_scene("rubble_field")
    q = env.queries
    s = env.surfaces[5]
    rng = np.random.default_rng(2)
    yaw = rng.uniform(-np.pi, np.pi, 300)
    offsets = rng.uniform(-0.35, 0.35, size=(300, 2))
    pos_xy = s.center[:2] + offsets
    idx, z, n = q.project_vertical(pos_xy)
    keep = idx == s.id
    pos = np.column_stack([pos_xy, z])[keep]
    R = frame_from_normal(n[keep], yaw[keep])
    got = q.footprint_inside(idx[keep], pos, R, (0.22, 0.135))
    # brute force: sample the rectangle densely and test each point against the polygon
    u, v = np.meshgrid(np.linspace(-0.11, 0.11, 9), np.linspace(-0.0675, 0.0675, 7))
    local = np.column_stack([u.ravel(), v.ravel()])
    for k in range(len(pos)):
        pts = pos[k] + local @ R[k][:, :2].T
        want = np.all(q.points_inside(np.full(len(pts), s.id), pts, margin=-1e-9))
        assert got[k] == want
    assert got.any() and (~got).any()


def test_palm_ray_cast_hits_front_of_walls_only():
    env = make_scene("rubble_corridor")
    robot = Robot()
    palm = PalmTransitions(env, robot, PalmDirections.from_config(), KinematicLimits.from_config())
    q = env.queries
    o = np.array([1.0, 0.0, 1.3])
    d = np.array([[0.0, 1.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]])
    idx, pts, dist = palm.cast(o, d, np.inf)
    assert env.surfaces[idx[0]].kind == "wall" and env.surfaces[idx[1]].kind == "wall"
    assert idx[2] == -1
    assert np.allclose(q.points_inside(idx[:2], pts[:2], margin=-1e-7), True)
    assert np.allclose(np.linalg.norm(pts[:2] - o, axis=1), dist[:2])
    # from behind a wall (outside the corridor) the ray passes its back face
    behind = np.array([1.0, 2.0, 1.3])
    idx_b, _, _ = palm.cast(behind, np.array([[0.0, -1.0, 0.0]]), 1.0)
    assert idx_b[0] == -1
    idx_b, pts_b, _ = palm.cast(behind, np.array([[0.0, -1.0, 0.0]]), 5.0)
    assert env.surfaces[idx_b[0]].kind == "wall" and pts_b[0, 1] < 0  # the far wall's front


def test_box_collision_against_walls():
    env = make_scene("rubble_corridor")
    q = env.queries
    centers = np.array([[1.8, 0.0, 1.0], [1.8, 0.55, 1.0], [1.8, 3.0, 1.0]])
    hit = q.box_collides(centers, np.zeros(3), (0.15, 0.2, 0.6), kind="wall")
    assert hit.tolist() == [False, True, False]
    # a box rotated 90 degrees is narrower across the corridor
    hit = q.box_collides(
        np.array([[1.8, 0.32, 1.0]] * 2), np.array([0.0, np.pi / 2]), (0.05, 0.45, 0.6), kind="wall"
    )
    assert hit.tolist() == [True, False]


def test_frame_facing_a_wall_head_on_survives_rpy_round_trip():
    for yaw_n in np.linspace(-np.pi, np.pi, 9):
        n = np.array([np.cos(yaw_n), np.sin(yaw_n), 0.0])
        R = frame_from_normal(n, yaw_n + np.pi)  # heading exactly against the normal
        back = rpy_to_matrix(matrix_to_rpy(R))
        assert np.allclose(back[:, 2], n, atol=1e-9)
        assert np.allclose(back, R, atol=1e-9)


@pytest.mark.parametrize("text", ["", "- 1\n- 2\n"])
def test_empty_or_list_file_names_the_file(tmp_path, text):
    path = tmp_path / "empty.yaml"
    path.write_text(text)
    with pytest.raises(TerrainError, match=r"empty\.yaml.*must be a mapping"):
        Environment.load(path)


def _surface(d, **kw):
    d["surfaces"][0].update(kw)


def _drop(d, *keys):
    node = d
    for k in keys[:-1]:
        node = node[k]
    del node[keys[-1]]


TILT = [[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0.5]]
#: every fault the environment file validator knows: (edit of a valid file, message part)
FILE_FAULTS = {
    "not-a-mapping": (lambda d: d.clear() or d.update({"x": 1}), "missing top-level field"),
    "no-surfaces": (lambda d: _drop(d, "surfaces"), "missing top-level field 'surfaces'"),
    "no-start": (lambda d: _drop(d, "start"), "missing top-level field 'start'"),
    "no-goal": (lambda d: _drop(d, "goal"), "missing top-level field 'goal'"),
    "empty-surfaces": (lambda d: d.update(surfaces=[]), "'surfaces' must be a non-empty list"),
    "surfaces-text": (lambda d: d.update(surfaces="abc"), "'surfaces' must be a non-empty list"),
    "surface-not-mapping": (lambda d: d["surfaces"].append(3), "each surface must be a mapping"),
    "surface-no-id": (lambda d: _drop(d, "surfaces", 0, "id"), "surface without an 'id'"),
    "surface-no-vertices": (lambda d: _drop(d, "surfaces", 0, "vertices"), "missing field"),
    "surface-unknown-field": (lambda d: _surface(d, colour="red"), "unknown fields ['colour']"),
    "id-type": (lambda d: _surface(d, id=[1]), "surface id must be an integer or a string"),
    "kind": (lambda d: _surface(d, kind="ceiling"), "unknown kind 'ceiling'"),
    "mu-text": (lambda d: _surface(d, mu="slippery"), "friction mu must be a number, got"),
    "mu-bool": (lambda d: _surface(d, mu=True), "friction mu must be a number, got True"),
    "mu-zero": (lambda d: _surface(d, mu=0), "friction mu must be finite and > 0, got 0"),
    "mu-nan": (lambda d: _surface(d, mu=float("nan")), "friction mu must be finite and > 0"),
    "vertices-text": (lambda d: _surface(d, vertices="square"), "must be a list of [x, y, z]"),
    "vertices-ragged": (lambda d: _surface(d, vertices=[[0, 0], [1, 0, 0]]), "must be a list"),
    "vertices-shape": (lambda d: _surface(d, vertices=[[0, 0]] * 4), "shape (N, 3), got (4, 2)"),
    "two-vertices": (lambda d: _surface(d, vertices=SQUARE[:2]), "at least 3 vertices, got 2"),
    "vertex-inf": (
        lambda d: _surface(d, vertices=[*SQUARE[:3], [0, float("inf"), 0]]),
        "NaN or inf",
    ),
    "vertex-huge": (
        lambda d: _surface(d, vertices=[[1e300 * x for x in v] for v in SQUARE]),
        "a vertex coordinate exceeds",
    ),
    "zero-area": (lambda d: _surface(d, vertices=[[0, 0, 0], [1, 0, 0], [2, 0, 0]]), "zero area"),
    "normal-text": (lambda d: _surface(d, normal="up"), "normal must be a finite non-zero"),
    "normal-zero": (lambda d: _surface(d, normal=[0, 0, 0]), "normal must be a finite non-zero"),
    "normal-tilted": (
        lambda d: _surface(d, vertices=SQUARE, normal=[0, 0.2, 1]),
        "normal is not perpendicular",
    ),
    "wrong-winding": (
        lambda d: _surface(d, vertices=SQUARE[::-1], normal=[0, 0, 1]),
        "wrong winding",
    ),
    "non-planar": (lambda d: _surface(d, vertices=[*TILT[:3], [0, 1, 0]]), "non-planar"),
    "repeated-vertex": (
        lambda d: _surface(d, vertices=[SQUARE[0], *SQUARE], normal=None),
        "repeated consecutive vertices",
    ),
    "non-convex": (
        lambda d: _surface(d, vertices=[[0, 0, 0], [2, 0, 0], [1, 0.2, 0], [2, 1, 0], [0, 1, 0]]),
        "non-convex",
    ),
    "duplicate-ids": (
        lambda d: d["surfaces"].append({**d["surfaces"][0]}),
        "duplicate surface ids",
    ),
    "start-not-list": (lambda d: d.update(start={"left_foot": 1}), "'start' must be a list"),
    "start-contact-text": (lambda d: d["start"].append("hand"), "start contact 2 must be a"),
    "start-missing-field": (lambda d: _drop(d, "start", 0, "rpy"), "missing fields ['rpy']"),
    "start-unknown-surface": (
        lambda d: d["start"][0].update(surface=99),
        "surface 99 is not in the file",
    ),
    "start-effector": (
        lambda d: d["start"][0].update(effector="tail"),
        "unknown end-effector 'tail'",
    ),
    "start-one-foot": (lambda d: d["start"].pop(), "stance needs both feet"),
    "start-two-left": (
        lambda d: d["start"][1].update(effector="left_foot"),
        "two contacts for left_foot",
    ),
    "start-pose-nan": (
        lambda d: d["start"][0].update(position=[0, float("nan"), 0]),
        "non-finite pose",
    ),
    "start-pose-shape": (lambda d: d["start"][0].update(position=[0, 1]), "bad start stance"),
    "goal-not-mapping": (lambda d: d.update(goal=[1, 2]), "'goal' must be a mapping with a"),
    "goal-center-text": (lambda d: d["goal"].update(center="north"), "is not numeric"),
    "goal-center-short": (lambda d: d["goal"].update(center=[1.0]), "2 finite numbers"),
    "goal-center-nan": (
        lambda d: d["goal"].update(center=[1.0, float("nan")]),
        "2 finite numbers",
    ),
    "goal-radius": (lambda d: d["goal"].update(radius=-1), "goal radius must be finite and > 0"),
    "meta": (lambda d: d.update(meta=[1, 2]), "'meta' must be a mapping"),
    "name": (lambda d: d.update(name=7), "'name' must be a string, got 7"),
}


@pytest.mark.parametrize("fault", FILE_FAULTS)
@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_every_validator_fault_names_the_file(tmp_path, fault, suffix):
    edit, message = FILE_FAULTS[fault]
    data = make_scene("wide_gap").to_dict()
    edit(data)
    path = tmp_path / f"scene{suffix}"
    path.write_text(json.dumps(data) if suffix == ".json" else yaml.safe_dump(data))
    with pytest.raises(TerrainError) as err:
        Environment.load(path)
    msg = str(err.value)
    assert message in msg and str(path) in msg, msg
    if suffix == ".yaml":
        print(f"\n{fault}: {msg}")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (b"surfaces: [", "not valid YAML"),
        (b"date: 2001-02-30\n", "not valid YAML"),  # a YAML timestamp out of range
        (b"\xff\xfe\x00garbage", "not UTF-8 text"),
        (b"[" * 100_000, "not valid YAML"),  # deeper than the parser's stack
    ],
)
def test_unparsable_files_name_the_file(tmp_path, text, message):
    path = tmp_path / "scene.yaml"
    path.write_bytes(text)
    with pytest.raises(TerrainError, match=message) as err:
        Environment.load(path)
    assert str(path) in str(err.value)
    with pytest.raises(TerrainError, match="cannot read"):
        Environment.load(tmp_path / "missing.yaml")
    with pytest.raises(TerrainError, match=r"unknown file type '\.txt'; valid: \.yaml"):
        make_scene("wide_gap").save(tmp_path / "scene.txt")
