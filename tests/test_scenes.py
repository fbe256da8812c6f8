"""Each scene's defining numbers, measured from the generated geometry (not from the config)."""

from __future__ import annotations

import numpy as np
import pytest

from planner.errors import UnknownChoiceError
from planner.scenes import SCENES, make_scene


def axis_tilts(normal: np.ndarray) -> tuple[float, float]:
    """(tilt about x, tilt about y) [deg] of a plane with this normal (n = Ry(p) Rx(r) e_z)."""
    return float(np.rad2deg(-np.arcsin(normal[1]))), float(
        np.rad2deg(np.arctan2(normal[0], normal[2]))
    )


def test_wide_gap_is_half_a_metre():
    env = make_scene("wide_gap")
    near, far = sorted(env.ground, key=lambda s: s.center[0])
    gap = far.vertices[:, 0].min() - near.vertices[:, 0].max()
    assert gap == pytest.approx(0.5, abs=1e-9)
    assert all(np.allclose(s.normal, [0, 0, 1]) for s in env.surfaces)
    assert env.start.feet_mean()[0] < near.vertices[:, 0].max() < env.goal.center[0]
    assert env.goal.center[0] > far.vertices[:, 0].min()


def test_steep_slope_is_30_degrees_and_3_m():
    env = make_scene("steep_slope")
    slopes = [s for s in env.surfaces if s.tilt > 0.1]
    assert len(slopes) == 1
    s = slopes[0]
    assert np.rad2deg(s.tilt) == pytest.approx(30.0, abs=1e-9)
    assert s.normal[0] > 0  # descends along +x, the walking direction
    along = max(
        np.linalg.norm(a - b)
        for a in s.vertices
        for b in s.vertices
        if abs((a - b) @ [0, 1, 0]) < 1e-9
    )
    assert along == pytest.approx(3.0, abs=1e-9)
    assert env.goal.center[0] > s.vertices[:, 0].max()
    drop = s.vertices[:, 2].max() - s.vertices[:, 2].min()
    assert drop == pytest.approx(1.5, abs=1e-9)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_rubble_field_numbers(seed):
    env = make_scene("rubble_field", seed=seed)
    assert len(env.surfaces) == 14 and all(s.kind == "ground" for s in env.surfaces)
    tilts = np.array([axis_tilts(s.normal) for s in env.surfaces])
    assert np.all(np.abs(tilts) <= 20.0 + 1e-9)
    assert np.abs(tilts).max() > 10.0  # really tilted, not flat
    dist = np.linalg.norm(np.asarray(env.goal.center) - env.start.feet_mean()[:2])
    assert dist == pytest.approx(3.4, abs=0.1)
    # reproducible from its seed, different across seeds
    again = make_scene("rubble_field", seed=seed)
    assert again.to_dict() == env.to_dict()
    assert make_scene("rubble_field", seed=seed + 10).to_dict() != env.to_dict()


def test_rubble_corridor_has_usable_walls():
    env = make_scene("rubble_corridor", seed=0)
    walls, ground = env.walls, env.ground
    assert len(ground) == 14 and len(walls) >= 2
    assert {np.sign(w.center[1]) for w in walls} == {-1.0, 1.0}  # both sides
    for w in walls:
        assert abs(w.normal[2]) < np.sin(np.deg2rad(20.0)) + 1e-9  # near vertical
        assert w.normal[1] * w.center[1] < 0  # faces the corridor
        # within arm reach of a shoulder above the centre line
        assert 0.3 < abs(w.center[1]) < 1.0
    tilts = np.array([axis_tilts(s.normal) for s in ground])
    assert np.all(np.abs(tilts) <= 20.0 + 1e-9)


def test_tilted_random_varies_with_seed():
    envs = [make_scene("tilted_random", seed=s) for s in range(12)]
    for env in envs:
        tilts = np.array([axis_tilts(s.normal) for s in env.ground])
        assert np.all(np.abs(tilts) <= 20.0 + 1e-9)
    wall_yaws = [np.arctan2(w.normal[1], w.normal[0]) for e in envs for w in e.walls]
    wall_dist = [abs(w.center[1]) for e in envs for w in e.walls]
    assert len(wall_yaws) >= 12  # walls appear in most scenes
    assert np.ptp(wall_dist) > 0.2 and np.ptp(np.abs(wall_yaws)) > 0.3
    assert make_scene("tilted_random", seed=3).to_dict() == envs[3].to_dict()


@pytest.mark.parametrize("name", sorted(SCENES))
def test_start_stance_lies_on_its_surfaces(name):
    env = make_scene(name)
    q = env.queries
    index = {s.id: i for i, s in enumerate(env.surfaces)}
    for c in env.start.contacts:
        i = index[c.surface]
        assert q.points_inside(np.array([i]), c.position[None])[0]
        assert np.allclose(c.normal, env.surfaces[i].normal, atol=1e-9)


def test_unknown_scene_lists_choices():
    with pytest.raises(UnknownChoiceError, match=r"valid choices: .*rubble_corridor, rubble_field"):
        make_scene("moon")
