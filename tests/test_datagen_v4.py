"""Dataset v4: the widened scenes, the start in motion, the held palms walk, the split by scene
seed and the held-out export."""

from __future__ import annotations

import json

import numpy as np
import pyarrow.parquet as pq

from datagen.heldout import export_heldout
from datagen.layout import HELDOUT_INFO, MANIFEST
from datagen.run import generator_config, run
from datagen.schema import labels_sha256
from datagen.split import scene_parts
from datagen.verify import verify_version
from models.data import load_category, split_by_scene
from planner.scenes import tilted_random
from tests.conftest import generate_config as config


def _unit(category: int, *overrides: str):
    from datagen.unit import UnitTask, run_unit

    cfg = generator_config(config("/unused", f"category={category}", *overrides))
    return run_unit(UnitTask(category, 0, 0, cfg)), cfg


def test_v4_scenes_reach_the_transition_models_limits():
    """Steps of up to max_step_height between tiles, the first row flat at 0, walls within their
    distance range; the v4 env config asks for the robot's and the step set's own limits."""
    cfg = config("/unused")
    env, tr, robot = cfg.env, cfg.transitions.kinematics, cfg.robot
    assert env.max_step_height == tr.max_step_height
    assert np.isclose(np.deg2rad(env.max_tilt_deg), robot.max_foot_tilt)
    heights, dists = [], []
    for seed in range(30):
        e = tilted_random(seed=seed, max_step_height=0.35, wall_distance=(0.35, 1.05))
        ground = [s for s in e.surfaces if s.kind == "ground"]
        z = np.array([np.mean(np.asarray(s.vertices)[:, 2]) for s in ground])
        assert np.allclose(z[:3], 0.0)  # the start row
        heights += list(z[3:])
        dists += [abs(np.mean(np.asarray(w.vertices)[:, 1])) for w in e.walls]
    assert 0.0 <= min(heights) and max(heights) <= 0.35 and max(heights) > 0.3
    assert 0.3 < min(dists) and max(dists) < 1.1


def test_start_state_moves_at_the_asked_speed():
    """With start_com_speed [v, v] the first rows of a scene start at speed v, horizontally;
    (0, 0) starts at rest."""
    for speed in (0.0, 0.6):
        u, _ = _unit(0, f"datagen.start_com_speed=[{speed},{speed}]", "datagen.rows_per_unit=3")
        v0 = np.array(u.rows[0]["com_vel0_world"])
        assert np.isclose(np.linalg.norm(v0), speed, atol=1e-12) and v0[2] == 0.0


def test_target_motion_solves_targets_from_moving_states():
    """With target_motion 1 every target row starts at a speed drawn as the start's; the rows
    still come from the unit's walk (more than one stance)."""
    u, _ = _unit(
        0,
        "datagen.start_com_speed=[0.5,0.5]",
        "datagen.target_motion=1.0",
        "datagen.rows_per_unit=8",
    )
    speeds = [np.linalg.norm(r["com_vel0_world"]) for r in u.rows]
    assert len(u.rows) == 8 and np.allclose(speeds, 0.5, atol=1e-12)
    assert len({json.dumps(r["stance_world"]) for r in u.rows}) > 1


def test_walk_with_palms_moves_the_feet_before_the_targets():
    """A break-the-palm unit walks with its palm held: it keeps foot moves with a palm (categories
    2 and 3) as steering rows, where without the walk it makes one only when a state offers no
    target (2 of its 8 steering rows here, against 36 of 55 with the walk)."""
    moves = {}
    for walk in (0, 6):
        u, _ = _unit(
            4,
            f"datagen.walk_with_palms={walk}",
            "datagen.walk_before_palms=0",
            "datagen.target_motion=0",
            "datagen.rows_per_unit=8",
            "datagen.max_solves_per_unit=60",
        )
        assert u.rows and all(r["move_effector"].endswith("palm") for r in u.rows)
        moves[walk] = len(u.side_rows.get(2, [])) + len(u.side_rows.get(3, []))
    assert moves[0] <= 2 and moves[6] >= 10


def test_v4_split_is_a_function_of_the_scene_seed():
    """A scene's side does not depend on the other scenes in the category; the shares follow the
    fractions; v3 keeps its shuffled split."""
    seeds = np.arange(20000, dtype=np.int64) * 7919
    parts = scene_parts(seeds)
    assert np.allclose(np.bincount(parts, minlength=3) / len(seeds), (0.8, 0.1, 0.1), atol=0.01)
    np.testing.assert_array_equal(scene_parts(seeds[::3]), parts[::3])
    assert not np.array_equal(scene_parts(seeds, seed=1), parts)
    rows = np.repeat(seeds[:300], 4)
    tr, va, te = split_by_scene(rows, (0.8, 0.1, 0.1), 0, version="v4")
    for i, idx in enumerate((tr, va, te)):
        assert np.all(scene_parts(rows[idx]) == i)
    assert len(tr) + len(va) + len(te) == len(rows)
    legacy = split_by_scene(rows, (0.8, 0.1, 0.1), 0, version="v3")
    for a, b in zip(legacy, split_by_scene(rows, (0.8, 0.1, 0.1), 0), strict=True):
        np.testing.assert_array_equal(a, b)
    assert not np.array_equal(legacy[2], te)


def test_heldout_export_holds_exactly_the_val_and_test_rows(tmp_path):
    """The export of a small v4 build has the rows of the validation and test scenes of every
    category, one folder per split, verifies against its own manifest, and its labels' hashes
    are those of its rows."""
    run(config(tmp_path, "category=5", "n=8", "shard_size=4", "workers=1"))
    src, dst = tmp_path / "v4", tmp_path / "v4-heldout"
    rows = export_heldout(src, dst, (0.5, 0.25, 0.25), 0)
    assert verify_version(dst) == [] and sum(rows.values()) > 0
    manifest = json.loads((dst / MANIFEST).read_text())
    info = json.loads((dst / HELDOUT_INFO).read_text())
    assert info["split"] == {"fractions": [0.5, 0.25, 0.25], "seed": 0, "parts": ["val", "test"]}
    for k in rows:
        full = load_category(src, k)
        _, va, te = split_by_scene(full.scene, (0.5, 0.25, 0.25), 0, version=full.version)
        if not rows[k]:
            assert len(va) + len(te) == 0
            continue
        held = load_category(dst, k)  # the validation rows, then the test rows
        np.testing.assert_array_equal(held.x, full.x[np.r_[va, te]])
        for s in manifest["categories"][str(k)]["shards"]:
            assert s["labels_sha256"] == labels_sha256(pq.read_table(dst / s["file"]))
            assert s["file"].startswith(("split=val/", "split=test/"))
