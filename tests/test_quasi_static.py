"""Quasi-static oracle: the optimizer's contact model and reach limits, checked by recomputing
the physics of the LP's answers."""

from __future__ import annotations

import numpy as np
import pytest

from planner.contact import Contact, Stance
from planner.contact_planner import ContactPlanner, PlannerParams
from planner.optimizer import OptimizerConfig
from planner.optimizer.schedule import shoulder_offset_world
from planner.oracles import QuasiStaticOracle, TransitionBatch, make_oracle
from planner.robot import FEET, Robot
from planner.scenes import make_scene
from planner.scenes.base import stance_on, tile
from planner.transitions import TransitionModel
from tests.problems import flat_stance, mirror_problem, step, wall_palm

ROBOT = Robot()
CONFIG = OptimizerConfig()


def slope_stance(angle_deg: float, mu: float, yaw: float = 0.0) -> Stance:
    surfaces = (tile(0, (0.0, 0.0, 0.0), (2.0, 2.0), pitch=np.deg2rad(angle_deg), mu=mu),)
    return stance_on(surfaces, (0.0, 0.0), yaw)


def batch_of(stance: Stance, moves: list) -> TransitionBatch:
    from planner.optimizer.schedule import apply_move

    after = [apply_move(stance, m) for m in moves]
    com = stance.feet_mean() + np.array([0.0, 0.0, ROBOT.com_height])
    return TransitionBatch(stance, moves, after, com, np.zeros(3))


def check_physics(prob, sol) -> None:
    """Recompute the optimizer's constraints and the static equilibrium from an LP answer."""
    assert sol.feasible
    up = -np.asarray(ROBOT.gravity) / np.linalg.norm(ROBOT.gravity)
    f_sum, m_sum = np.zeros(3), np.zeros(3)
    for c, F, z, T in zip(prob.held, sol.force, sol.cop, sol.torque, strict=True):
        lx, ly = ROBOT.support(c.effector)
        a = c.mu / np.sqrt(2.0)  # the optimizer's inner square pyramid
        assert F[2] >= -1e-12
        assert abs(F[0]) <= a * F[2] + 1e-9 and abs(F[1]) <= a * F[2] + 1e-9
        assert abs(z[0]) <= 0.5 * lx * CONFIG.cop_margin + 1e-9
        assert abs(z[1]) <= 0.5 * ly * CONFIG.cop_margin + 1e-9
        ct = CONFIG.torsion_factor * c.mu * 0.5 * min(lx, ly)
        assert abs(T) <= ct * F[2] + 1e-9
        R = c.rotation
        fw = R @ F
        cop = c.position + R[:, 0] * z[0] + R[:, 1] * z[1]
        f_sum += fw
        m_sum += np.cross(cop - sol.com, fw) + T * R[:, 2]
    assert np.linalg.norm(f_sum - up) < 1e-6  # body weights
    assert np.linalg.norm(m_sum) < 1e-6  # body weights m, about the CoM
    for c, heading in prob.reach:
        lo, hi = ROBOT.reach(c.effector)
        shoulder = sol.com + shoulder_offset_world(ROBOT, c.effector, heading)
        d = np.linalg.norm(shoulder - c.position)
        assert lo - 1e-6 <= d <= hi + 1e-6, (c.effector, d)


def test_lp_answers_satisfy_the_optimizer_constraints_when_recomputed():
    oracle = QuasiStaticOracle(ROBOT)
    s = flat_stance()
    with_palm = s.with_contact(wall_palm("left_palm", s))
    problems = [
        oracle.stance_problem(s),
        oracle.stance_problem(slope_stance(15.0, 0.5)),
        oracle.stance_problem(slope_stance(25.0, 0.7, yaw=np.pi / 4)),
        oracle.transition_problem(
            s, step(s, "left_foot", 0.3), s.with_contact(step(s, "left_foot", 0.3)[1])
        ),
        oracle.transition_problem(
            with_palm,
            step(with_palm, "right_foot", 0.25),
            with_palm.with_contact(step(with_palm, "right_foot", 0.25)[1]),
        ),
        oracle.transition_problem(with_palm, ("left_palm", None), s),
    ]
    sols = oracle.solve(problems)
    for prob, sol in zip(problems, sols, strict=True):
        check_physics(prob, sol)
    # one foot in the air: the CoM is over the stance foot's rectangle
    right = s["right_foot"].position
    assert abs(sols[3].com[0] - right[0]) <= 0.11 + 1e-6
    assert abs(sols[3].com[1] - right[1]) <= 0.0675 + 1e-6


def test_slope_the_optimizer_cannot_hold_is_refused():
    # tan 30 deg = 0.577: inside the true cone of mu 0.7 (the old 4-edge pyramid on the cone
    # accepted it) but beyond the inner square pyramid's mu / sqrt 2 = 0.495 along a foot axis
    assert 0.7 / np.sqrt(2.0) < np.tan(np.deg2rad(30.0)) < 0.7
    oracle = QuasiStaticOracle(ROBOT)
    ok, com = oracle.static_feasible([slope_stance(30.0, 0.7), slope_stance(30.0, 1.0)])
    assert not ok[0] and np.all(np.isnan(com[0]))
    assert ok[1]  # mu / sqrt 2 = 0.707 > 0.577: the same slope with more friction holds


def test_flat_walking_steps_are_accepted():
    env = make_scene("wide_gap")  # flat ground before the gap
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    cands = tm.candidates(env.start)
    oracle = QuasiStaticOracle(ROBOT)
    res = oracle.evaluate(
        TransitionBatch(
            env.start, cands.moves, cands.stances, env.start_com(ROBOT.com_height), np.zeros(3)
        )
    )
    feet = [i for i, (e, c) in enumerate(cands.moves) if e.endswith("foot")]
    normal = [
        i
        for i in feet
        if np.linalg.norm(
            cands.moves[i][1].position[:2] - env.start[cands.moves[i][0]].position[:2]
        )
        <= 0.4
    ]
    assert len(normal) >= 10
    assert res.feasible[normal].all()
    assert np.all(res.d_dyn == 0) and np.all(res.com_vel == 0)
    probs = [oracle.transition_problem(env.start, cands.moves[i], cands.stances[i]) for i in normal]
    for prob, sol in zip(probs, oracle.solve(probs), strict=True):
        check_physics(prob, sol)


def gap_edge_stance() -> Stance:
    return Stance.of(
        Contact("left_foot", [0.45, 0.1, 0.0], [0, 0, 0], 0, 0.5),
        Contact("right_foot", [0.45, -0.1, 0.0], [0, 0, 0], 0, 0.5),
    )


def test_wide_gap_stride_is_refused_and_the_planner_finds_no_plan():
    env = make_scene("wide_gap")
    tm = TransitionModel.from_config(env, ROBOT, "large_step")
    st = gap_edge_stance()
    cands = tm.candidates(st)
    across = [i for i, (_, c) in enumerate(cands.moves) if c is not None and c.position[0] > 1.1]
    assert across  # the large-step set offers the 0.8 m strides over the gap
    batch = TransitionBatch(st, cands.moves, cands.stances, np.array([0.45, 0, 0.85]), np.zeros(3))
    res = QuasiStaticOracle(ROBOT).evaluate(batch)
    assert not res.feasible[across].any()
    assert res.feasible.any()  # shorter steps stay possible
    # Reach alone would allow it: without the optimizer's CoM box (z >= com_height - 0.1 and
    # within 0.25 m of the new feet mean) a CoM crouched below 0.78 m over the front of the
    # stance foot is within 1.05 m of the landing foot.
    loose = QuasiStaticOracle(ROBOT, com_box=False).evaluate(batch)
    assert loose.feasible[across].all()
    assert np.all(loose.com[across, 2] < 0.78)
    planner = ContactPlanner(
        env,
        ROBOT,
        tm,
        make_oracle("quasi_static", robot=ROBOT),
        PlannerParams(time_limit=60.0, max_expansions=300),
    )
    result = planner.search()
    assert result.solutions == []


def mirrored_batch(batch: TransitionBatch) -> TransitionBatch:
    from planner.optimizer.schedule import apply_move

    probs = [mirror_problem(batch.stance, m, batch.com, batch.com_vel) for m in batch.moves]
    st, com = probs[0][0], probs[0][2]
    moves = [p[1] for p in probs]
    return TransitionBatch(st, moves, [apply_move(st, m) for m in moves], com, np.zeros(3))


@pytest.mark.parametrize("scene", ["rubble_corridor", "rubble_field"])
def test_mirrored_stances_get_the_same_verdicts(scene):
    env = make_scene(scene, seed=0)
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    oracle = QuasiStaticOracle(ROBOT)
    states, verdicts, palms = [(env.start, env.start_com(ROBOT.com_height))], [], 0
    for st, com in states:  # the start and some of its balanced children (list grows)
        cands = tm.candidates(st)
        # plus long steps of each foot, most of them beyond what the CoM box and reach allow
        long = [step(st, e, dx, dy) for e in FEET for dx in (0.5, 0.7) for dy in (-0.2, 0.2)]
        moves = [*cands.moves, *long]
        after = [*cands.stances, *(st.with_contact(m[1]) for m in long)]
        batch = TransitionBatch(st, moves, after, com, np.zeros(3))
        res = oracle.evaluate(batch)
        res_m = QuasiStaticOracle(ROBOT).evaluate(mirrored_batch(batch))
        assert np.array_equal(res.feasible, res_m.feasible)
        ok = res.feasible
        assert np.allclose(res_m.com[ok, 1], -res.com[ok, 1], atol=1e-5)
        verdicts += list(ok)
        palms += sum(e.endswith("palm") for e, _ in cands.moves)
        if len(states) < 6:
            keep = np.flatnonzero(ok[: len(cands.moves)])[::9]
            states += [(after[i], res.com[i]) for i in keep]
    assert 0 < sum(verdicts) < len(verdicts)  # both verdicts occur
    if scene == "rubble_corridor":
        assert palms > 0


def test_batched_lp_matches_one_by_one_and_options_are_checked():
    env = make_scene("steep_slope")
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    cands = tm.candidates(env.start)
    oracle = QuasiStaticOracle(ROBOT)
    stances = [*cands.stances, slope_stance(30.0, 0.5), slope_stance(0.0, 0.5)]
    batch, _ = oracle.static_feasible(stances)
    single = np.array([oracle.static_feasible([s])[0][0] for s in stances])
    assert np.array_equal(batch, single)
    assert not batch[-2] and batch[-1]
    with pytest.raises(Exception, match="lever_shares"):
        QuasiStaticOracle(ROBOT, lever_shares=[1.5])
    with pytest.raises(Exception, match="unknown option"):
        make_oracle("quasi_static", robot=ROBOT, n_edges=4)
