"""Quasi-static oracle: static equilibrium LP with linearised contact wrench cones."""

from __future__ import annotations

import numpy as np
import pytest

from planner.oracles import QuasiStaticOracle, TransitionBatch
from planner.robot import Robot
from planner.scenes import make_scene
from planner.scenes.base import stance_on, tile
from planner.transitions import TransitionModel

ROBOT = Robot()


def slope_stance(angle_deg: float, mu: float):
    surfaces = (tile(0, (0.0, 0.0, 0.0), (2.0, 2.0), pitch=np.deg2rad(angle_deg), mu=mu),)
    return stance_on(surfaces, (0.0, 0.0))


def test_flat_stance_is_statically_feasible_with_com_over_the_feet():
    oracle = QuasiStaticOracle(ROBOT)
    ok, com = oracle.static_feasible([slope_stance(0.0, 0.5)])
    assert ok[0]
    assert np.allclose(com[0], [0.0, 0.0, ROBOT.com_height], atol=1e-6)


@pytest.mark.parametrize(
    ("angle", "mu", "feasible"), [(30.0, 0.5, False), (30.0, 0.7, True), (20.0, 0.5, True)]
)
def test_slope_balance_follows_the_friction_cone(angle, mu, feasible):
    ok, _ = QuasiStaticOracle(ROBOT).static_feasible([slope_stance(angle, mu)])
    assert bool(ok[0]) is feasible  # tan 30 = 0.577 > 0.5


def test_batched_lp_matches_one_by_one():
    env = make_scene("steep_slope")
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    s = env.start
    near = s.with_contact(s["left_foot"]).with_contact(s["right_foot"])
    cands = tm.candidates(near)
    stances = [*cands.stances, slope_stance(30.0, 0.5), slope_stance(0.0, 0.5)]
    oracle = QuasiStaticOracle(ROBOT)
    batch, _ = oracle.static_feasible(stances)
    single = np.array([oracle.static_feasible([st])[0][0] for st in stances])
    assert np.array_equal(batch, single)
    assert not batch[-2] and batch[-1]
    res = oracle.evaluate(TransitionBatch(s, cands.moves, cands.stances, np.zeros(3), np.zeros(3)))
    assert np.all(res.d_dyn == 0) and np.all(res.com_vel == 0)
