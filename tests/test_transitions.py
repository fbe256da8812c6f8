"""Transition model: step sets, foot and palm candidates, categories and canonical features."""

from __future__ import annotations

import numpy as np
import pytest

from planner.contact import Contact, Stance
from planner.geometry import matrix_to_rpy, rot_z, rpy_to_matrix
from planner.robot import Robot
from planner.scenes import make_scene
from planner.transitions import (
    FEATURE_DIMS,
    TransitionModel,
    classify,
    com_state_to_world,
    encode_batch,
    load_step_set,
    transition_features,
)
from tests.problems import flat_env

ROBOT = Robot()


@pytest.mark.parametrize(("name", "n"), [("paper38", 38), ("paper60", 60), ("large_step", 24)])
def test_step_set_sizes_and_mirroring(name, n):
    s = load_step_set(name)
    assert len(s) == n
    right = s.for_foot("right_foot")
    assert np.allclose(right[:, 0], s.steps_left[:, 0])
    assert np.allclose(right[:, 1:], -s.steps_left[:, 1:])
    assert np.all(right[:, 1] < 0)


def test_foot_candidates_on_flat_ground_are_valid():
    env = flat_env()
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    c = tm.candidates(env.start)
    assert len(c) > 60  # both feet, most of the 60 steps fit on the slab
    q = env.queries
    for (eff, contact), st in zip(c.moves, c.stances, strict=True):
        assert eff == contact.effector
        R = rpy_to_matrix(contact.rpy)
        assert q.footprint_inside(np.array([0]), contact.position[None], R[None], ROBOT.foot_size)[
            0
        ]
        assert abs(contact.position[2]) < 1e-9
        other = st["right_foot" if eff == "left_foot" else "left_foot"]
        local = rot_z(other.yaw).T @ (contact.position - other.position)
        assert local[1] > 0 if eff == "left_foot" else local[1] < 0
        com = st.feet_mean() + np.array([0, 0, ROBOT.com_height])
        for f in ("left_foot", "right_foot"):
            d = np.linalg.norm(com - st[f].position)
            assert ROBOT.leg_reach[0] <= d <= ROBOT.leg_reach[1]


def test_no_foot_candidates_in_a_gap_and_large_steps_cross_it():
    env = make_scene("wide_gap")
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    near = Stance.of(
        *[
            env.contact_on(c.effector, c.position + np.array([0.45, 0, 0]), c.rpy, c.surface)
            for c in env.start.contacts
        ]
    )
    xs = [m[1].position[0] for m in tm.candidates(near).moves]
    assert all(x <= 0.6 or x >= 1.1 for x in xs) and max(xs) <= 0.6
    big = TransitionModel.from_config(env, ROBOT, "large_step")
    assert max(m[1].position[0] for m in big.candidates(near).moves) >= 1.1


def test_foot_tilt_limit():
    env = make_scene("steep_slope", angle_deg=40.0)  # steeper than max_foot_tilt (35 deg)
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    assert all(m[1].surface != 1 for m in tm.candidates(env.start).moves)


def test_palm_candidates_reach_walls_only_where_there_are_walls():
    env = make_scene("rubble_corridor", seed=0)
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    moves = tm.candidates(env.start).moves
    palms = [m for m in moves if m[0].endswith("palm")]
    assert {m[0] for m in palms} == {"left_palm", "right_palm"}
    for eff, c in palms:
        assert env.surface(c.surface).kind == "wall"
        assert np.allclose(c.normal, env.surface(c.surface).normal)
        assert (c.position[1] > 0) == (eff == "left_palm")
        sh = env.start.feet_mean() + ROBOT.shoulder_in_feet_frame(eff)
        assert np.linalg.norm(c.position - sh) <= ROBOT.arm_reach[1] + 1e-9
    st = env.start.with_contact(palms[0][1])
    acts = tm.candidates(st).moves
    assert (palms[0][0], None) in acts  # break the palm
    flat = flat_env()
    assert all(
        m[0].endswith("foot")
        for m in TransitionModel.from_config(flat, ROBOT, "paper60").candidates(flat.start).moves
    )


def _stance_with_palms(env, palms):
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    st = env.start
    for p in palms:
        st = st.with_contact(next(m[1] for m in tm.candidates(st).moves if m[0] == p))
    return tm, st


def test_all_ten_categories_and_sizes():
    env = make_scene("rubble_corridor", seed=0)
    seen = {}
    for palms in ((), ("left_palm",), ("right_palm",), ("left_palm", "right_palm")):
        tm, st = _stance_with_palms(env, palms)
        com = st.feet_mean() + np.array([0.02, -0.01, ROBOT.com_height])
        _, mir, groups = encode_batch(st, tm.candidates(st).moves, com, [0.1, 0.0, 0.0])
        for c, (rows, X) in groups.items():
            assert X.shape == (len(rows), FEATURE_DIMS[c])
            angles = X[:, [3, 4, 5]]
            assert np.all((angles >= -np.pi) & (angles < np.pi))
            seen[c] = seen.get(c, set()) | set(mir[rows].tolist())
    assert set(seen) == set(range(10))
    assert FEATURE_DIMS == (24, 24, 30, 30, 24, 30, 30, 36, 30, 36)
    assert all(v == {False, True} for v in seen.values())


def test_classify_inner_outer_foot():
    env = make_scene("rubble_corridor", seed=0)
    tm, st = _stance_with_palms(env, ("right_palm",))
    moves = tm.candidates(st).moves
    rf = next(m for m in moves if m[0] == "right_foot")
    lf = next(m for m in moves if m[0] == "left_foot")
    assert classify(st, rf) == (2, True)  # inner foot: same side as the palm
    assert classify(st, lf) == (3, True)


def _reflect(c: Contact) -> Contact:
    """Mirror image about the x-z plane built independently of the code under test:
    position S p and orientation S R S with S = diag(1, -1, 1), left and right swapped."""
    S = np.diag([1.0, -1.0, 1.0])
    side = {"left": "right", "right": "left"}
    name = side[c.effector.split("_")[0]] + "_" + c.effector.split("_")[1]
    return Contact(name, S @ c.position, matrix_to_rpy(S @ c.rotation @ S), c.surface, c.mu)


def _transform(c: Contact, R, t) -> Contact:
    return Contact(c.effector, R @ c.position + t, matrix_to_rpy(R @ c.rotation), c.surface, c.mu)


def test_features_invariant_to_yaw_and_translation_and_mirror():
    env = make_scene("rubble_corridor", seed=0)
    tm, st = _stance_with_palms(env, ("left_palm",))
    move = next(m for m in tm.candidates(st).moves if m[0] == "left_foot")
    com, vel = st.feet_mean() + np.array([0.03, 0.02, 0.84]), np.array([0.2, -0.1, 0.0])
    cat, mir, x = transition_features(st, move, com, vel)
    R, t = rot_z(0.7), np.array([1.0, -2.0, 0.3])
    st2 = Stance(tuple(_transform(c, R, t) for c in st.contacts))
    move2 = (move[0], _transform(move[1], R, t))
    cat2, mir2, x2 = transition_features(st2, move2, R @ com + t, R @ vel)
    assert (cat2, mir2) == (cat, mir) and np.allclose(x2, x, atol=1e-9)
    st3 = Stance(tuple(_reflect(c) for c in st.contacts))
    move3 = ("right_foot", _reflect(move[1]))
    cat3, mir3, x3 = transition_features(st3, move3, com * [1, -1, 1], vel * [1, -1, 1])
    assert cat3 == cat and mir3 != mir and np.allclose(x3, x, atol=1e-9)
    # the inverse map returns the CoM state to the world
    pw, vw = com_state_to_world(st3, [mir3], x3[None, -6:-3], x3[None, -3:])
    assert np.allclose(pw[0], com * [1, -1, 1]) and np.allclose(vw[0], vel * [1, -1, 1])


def _same_contacts(a, b):
    assert [m[0] for m in a.moves] == [m[0] for m in b.moves]
    for (_, x), (_, y) in zip(a.moves, b.moves, strict=True):
        if x is None or y is None:
            assert x is y
            continue
        assert (x.effector, x.surface, x.mu) == (y.effector, y.surface, y.mu)
        assert x.position.tobytes() == y.position.tobytes()
        assert x.rpy.tobytes() == y.rpy.tobytes()


def test_cached_candidates_are_those_of_a_fresh_model():
    """The foot and palm caches (per other-foot pose, per pair of feet poses) change nothing:
    along a walk that comes back to cached poses, with palms added and broken, every stance's
    candidates equal a fresh model's, bit for bit."""
    env = make_scene("rubble_corridor", seed=0)
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    rng = np.random.default_rng(0)
    st = env.start
    for _ in range(12):
        cands = tm.candidates(st)
        _same_contacts(cands, TransitionModel.from_config(env, ROBOT, "paper60").candidates(st))
        assert len(tm.candidates(st)) == len(cands)  # from the caches
        st = cands.stances[int(rng.integers(len(cands)))]
