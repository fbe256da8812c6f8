"""Stepping stones, rubble with gaps and the step adjustment: geometry measured from the scenes,
adjusted steps recomputed against their polygons, and a real plan's feet inside their stones."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hydra import compose, initialize_config_dir

from planner.conf import defaults
from planner.geometry import rpy_to_matrix
from planner.robot import PALMS, Robot
from planner.run import run
from planner.scenes import make_scene
from planner.transitions import TransitionModel
from tests.conftest import CONF

ROBOT = Robot()


def foot_overhang(surface: dict | object, position, rpy, size=ROBOT.foot_size) -> float:
    """Largest distance [m] a corner of the foot rectangle lies outside ``surface``'s polygon or
    off its plane (<= 0: wholly inside), recomputed from the vertices."""
    v = np.asarray(surface["vertices"] if isinstance(surface, dict) else surface.vertices)
    n = np.asarray(surface["normal"] if isinstance(surface, dict) else surface.normal)
    R = rpy_to_matrix(np.asarray(rpy))
    lx, ly = 0.5 * size[0], 0.5 * size[1]
    corners = [
        np.asarray(position) + R[:, :2] @ q for q in ((lx, ly), (-lx, ly), (-lx, -ly), (lx, -ly))
    ]
    worst = -np.inf
    for a, b in zip(v, np.roll(v, -1, axis=0), strict=True):
        inward = np.cross(n, b - a)
        inward /= np.linalg.norm(inward)
        worst = max(worst, *(-(c - a) @ inward for c in corners))
    off_plane = max(abs((c - v[0]) @ n) for c in corners)
    return max(worst, off_plane - 1e-6)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_stepping_stones_geometry(seed):
    env = make_scene("stepping_stones", seed=seed)
    stones = sorted(env.ground, key=lambda s: s.center[0])[1:-1]
    assert len(stones) == 13
    for i, (s, t) in enumerate(itertools.pairwise(stones)):
        assert np.sign(s.center[1]) == (1 if i % 2 else -1) and np.sign(t.center[1]) != np.sign(
            s.center[1]
        )
        gap = t.vertices[:, 0].min() - s.vertices[:, 0].max()
        assert -0.02 < gap < 0.03  # 1-2 cm along x, the tilt moves the edges a little
    for s in stones:
        along = np.linalg.norm(s.vertices[1] - s.vertices[0])
        across = np.linalg.norm(s.vertices[2] - s.vertices[1])
        assert 0.26 <= along <= 0.30 and 0.22 <= across <= 0.26
        assert np.rad2deg(s.tilt) <= 10.0 * np.sqrt(2) + 1e-9
        inner = np.abs(s.vertices[:, 1]).min()
        assert 0.0 < inner < 0.012
    assert make_scene("stepping_stones", seed=seed).to_dict() == env.to_dict()
    assert make_scene("stepping_stones", seed=seed + 10).to_dict() != env.to_dict()


@pytest.mark.parametrize("seed", [0, 1])
def test_rubble_gaps_geometry(seed):
    env = make_scene("rubble_gaps", seed=seed)
    assert len(env.ground) == 18
    x = sorted({round(float(s.center[0]), 9) for s in env.ground})
    rows = [[s for s in env.ground if abs(s.center[0] - c) < 1e-9] for c in x]
    for a, b in itertools.pairwise(rows):
        gap = min(t.vertices[:, 0].min() for t in b) - max(t.vertices[:, 0].max() for t in a)
        assert 0.0 < gap < 0.15  # 10-15 cm between the rows' edges, less where tiles tilt
    assert env.goal.center[0] == pytest.approx(3.7)


def _models(env, radius: float):
    cfg = defaults("transitions/paper60.yaml")
    cfg["kinematics"]["adjust_radius"] = radius
    return TransitionModel.from_config(env, ROBOT, cfg)


def _key(move) -> tuple:
    eff, c = move
    return (eff,) if c is None else (eff, c.position.tobytes(), c.rpy.tobytes(), c.surface)


@pytest.mark.parametrize("name", ["stepping_stones", "rubble_field", "rubble_corridor"])
def test_adjustment_keeps_fitting_steps_and_fits_the_rest(name):
    """Every step that fits without the adjustment is there, bit for bit, with it; the added
    steps lie wholly inside their surfaces, within the radius of a step-set pose; palms keep."""
    env = make_scene(name, seed=0)
    off, on = _models(env, 0.0), _models(env, 0.06)
    surfaces = {s.id: s for s in env.surfaces}
    stance = env.start
    for _ in range(3):
        a, b = off.candidates(stance), on.candidates(stance)
        key = [_key(m) for m in b.moves]
        assert all(_key(m) in key for m in a.moves)
        added = [(e, c) for e, c in b.moves if e not in PALMS and c is not None]
        assert len(added) > len([m for m in a.moves if m[0] not in PALMS])
        for _e, c in added:
            assert foot_overhang(surfaces[c.surface], c.position, c.rpy) <= 1e-9
        assert [_key(m) for m in a.moves if m[0] in PALMS] == [
            _key(m) for m in b.moves if m[0] in PALMS
        ]
        stance = b.stances[len(b) // 2]


def test_a_stepping_stones_plan_keeps_its_feet_on_the_stones(tmp_path):
    """A real quasi-static plan over three stones: confirmed by the optimizer, every foot of
    every stance wholly inside its surface."""
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose(
            config_name="plan",
            overrides=[
                "env=stepping_stones",
                "env.stones=3",
                "planner=quasi_static",
                "planner.max_expansions=150",
                "time_limit=60",
                "viewer=false",
                f"out={tmp_path / 'plan.json'}",
            ],
        )
    plan = run(cfg)
    assert plan["success"]
    surfaces = {s["id"]: s for s in plan["surfaces"]}
    feet = [c for st in plan["stances"] for c in st if c["effector"].endswith("foot")]
    assert len({c["surface"] for c in feet} & {1, 2, 3}) >= 2  # on the stones
    for c in feet:
        assert foot_overhang(surfaces[c["surface"]], c["position"], c["rpy"]) <= 1e-9
