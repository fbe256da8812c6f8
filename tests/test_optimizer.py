"""Centroidal optimizer: physics recomputed from returned trajectories, not trusted."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from planner.conf import defaults
from planner.errors import ConfigError
from planner.optimizer import (
    CentroidalOptimizer,
    OptimizerConfig,
    check_trajectory,
)
from planner.robot import Robot
from tests.physics import TOL_SEQUENCE, assert_physical, objective_from_trajectory
from tests.problems import (
    flat_stance,
    foot,
    mirror_problem,
    nominal_com,
    slope_stance,
    step,
    transform_problem,
    wall_palm,
)

ZERO = np.zeros(3)
#: Ipopt alone (conf/optimizer/ipopt.yaml), not the default fast path
IPOPT = defaults("optimizer/ipopt.yaml")


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot()


@pytest.fixture(scope="module")
def opt(robot: Robot) -> CentroidalOptimizer:
    return CentroidalOptimizer(robot, **IPOPT)


@pytest.fixture(scope="module")
def step_result(opt, robot):
    st = flat_stance()
    return opt.solve_transition(st, step(st, "left_foot", 0.3), nominal_com(st, robot), ZERO)


def test_flat_step_feasible_and_physical(step_result, robot):
    res = step_result
    assert res.feasible, res.message
    assert res.status == "Solve_Succeeded" and res.max_violation < 1e-5
    assert 0 < res.iterations <= 50 and np.isfinite(res.objective)
    assert res.trajectory.n_intervals == 10
    assert_physical(res, robot)
    # Phase 2: the moving (left) foot is in the air, the new contact binds only the last knot.
    assert res.trajectory.active[:5, 0].all() and not res.trajectory.active[5:, 0].any()
    np.testing.assert_allclose(res.trajectory.knot_position[-1, 0], [0.3, 0.1, 0.0])
    # The trajectory solves *this* problem: the checker's limits come from the solver's arrays,
    # so compare those arrays with the inputs here.
    st = flat_stance()
    traj = res.trajectory
    np.testing.assert_allclose(traj.com[0], nominal_com(st, robot), atol=1e-9)
    np.testing.assert_allclose(traj.lin_mom[0] / robot.mass, ZERO, atol=1e-9)
    for j, eff in enumerate(("left_foot", "right_foot")):
        np.testing.assert_allclose(traj.position[0, j], st[eff].position, atol=1e-12)
        np.testing.assert_allclose(traj.rpy[0, j], st[eff].rpy, atol=1e-12)
        assert traj.mu[0, j] == st[eff].mu == 0.5


def test_checker_catches_corruption(step_result, robot):
    traj = step_result.trajectory
    assert check_trajectory(traj, robot).max_violation < 1e-5
    kick = np.zeros_like(traj.lin_mom)
    kick[5, 2] = 0.05 * robot.mass  # 5 cm/s jump of the CoM velocity at one knot
    bad = {
        "dynamics_lin": dict(lin_mom=traj.lin_mom + kick),
        "friction_cone": dict(force=traj.force + np.array([0.6 * robot.weight, 0.0, 0.0])),
        "cop": dict(cop=traj.cop + 0.2),
        "com_box": dict(com=traj.com + np.array([0.0, 0.0, 0.5])),
        "finite": dict(
            com=np.where(np.arange(traj.com.size).reshape(traj.com.shape) == 4, np.nan, traj.com)
        ),
    }
    for family, change in bad.items():
        rep = check_trajectory(dataclasses.replace(traj, **change), robot)
        assert rep.violations[family] > 1e-2, (family, rep.violations)
        assert not rep.ok(1e-3)


@pytest.mark.parametrize(
    "what, move",
    [
        ("step 1.5 m", lambda st: step(st, "left_foot", 1.5)),
        ("foot beyond leg reach", lambda st: step(st, "left_foot", 0.0, 0.0, -1.2)),
    ],
)
def test_known_infeasible(opt, robot, what, move):
    st = flat_stance()
    res = opt.solve_transition(st, move(st), nominal_com(st, robot), ZERO)
    assert not res.feasible, what
    assert res.message


@pytest.mark.parametrize("structure", ["shared", "auto"])
def test_palm_structures_and_build_cache(robot, structure):
    opt = CentroidalOptimizer(robot, **{**IPOPT, "structure": structure})
    st = flat_stance()
    com = nominal_com(st, robot)
    palm = wall_palm("left_palm", st)
    with_palm = st.with_contact(palm)
    problems = [
        (st, ("left_palm", palm), com, ZERO),
        (with_palm, step(with_palm, "right_foot", 0.2), com, ZERO),
        (with_palm, ("left_palm", None), com, ZERO),
    ]
    first = opt.solve_transitions(problems)
    for res in first:
        assert res.feasible, res.message
        assert_physical(res, robot)
    add, _, brk = first
    np.testing.assert_allclose(add.trajectory.knot_position[-1, 2], palm.position)
    assert add.trajectory.active[:, 2].sum() == 0  # the palm only binds the final knot
    assert brk.trajectory.active[:5, 2].all() and not brk.trajectory.active[5:, 2].any()
    builds = opt.build_count
    assert builds == (1 if structure == "shared" else 3)
    # Solving many more instances of these structures never rebuilds.
    again = opt.solve_transitions([(s, m, c + 0.01, v) for s, m, c, v in problems] * 2)
    assert all(r.feasible for r in again)
    assert opt.build_count == builds
    if structure == "shared":
        assert list(opt.builds) == [(10, None)]
    for a, b in zip(first, again[:3], strict=True):
        # a 1 cm CoM shift: a similar optimum (SI objectives of these are ~0.01)
        assert b.objective == pytest.approx(a.objective, rel=0.5, abs=0.01)


def test_warm_start(opt, robot, step_result):
    st = flat_stance()
    res = opt.solve_transition(
        st, step(st, "left_foot", 0.32), nominal_com(st, robot), ZERO, warm_start=step_result
    )
    assert res.feasible and res.warm
    assert res.objective == pytest.approx(step_result.objective, rel=0.2)


def test_translation_rotation_invariance(opt, robot):
    st = flat_stance()
    move = step(st, "right_foot", 0.25, -0.05)
    com, vel = nominal_com(st, robot) + np.array([0.02, 0.0, 0.0]), np.array([0.1, 0.05, 0.0])
    base = opt.solve_transition(st, move, com, vel)
    assert base.feasible
    yaw, shift = 0.7, np.array([3.0, -2.0, 0.4])
    moved = opt.solve_transition(*transform_problem(st, move, com, vel, yaw, shift))
    assert moved.feasible
    assert moved.objective == pytest.approx(base.objective, rel=1e-4, abs=1e-7)
    c, s = np.cos(yaw), np.sin(yaw)
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    np.testing.assert_allclose(moved.com, rot @ base.com + shift, atol=1e-4)


def test_mirror_symmetry(opt, robot):
    st = flat_stance()
    move = step(st, "left_foot", 0.25, 0.05)
    com, vel = nominal_com(st, robot), np.array([0.1, 0.1, 0.0])
    base = opt.solve_transition(st, move, com, vel)
    mirrored = opt.solve_transition(*mirror_problem(st, move, com, vel))
    assert base.feasible and mirrored.feasible
    assert mirrored.objective == pytest.approx(base.objective, rel=1e-4, abs=1e-7)
    m = np.array([1.0, -1.0, 1.0])
    np.testing.assert_allclose(mirrored.com, m * base.com, atol=1e-4)
    np.testing.assert_allclose(mirrored.com_vel, m * base.com_vel, atol=1e-4)


@pytest.mark.parametrize("angle_deg, feasible", [(0.0, True), (30.0, False)])
def test_standing_on_slope_sequence(opt, robot, angle_deg, feasible):
    st = slope_stance(np.deg2rad(angle_deg), mu=0.5)
    stances = [st, st.with_contact(foot("left_foot", rpy=tuple(st["left_foot"].rpy), y=0.12))]
    res = opt.solve_sequence(stances, nominal_com(st, robot), ZERO)
    assert res.feasible is feasible, res.message
    if feasible:
        assert_physical(res, robot, final_rest=True)
        assert res.transition_starts == [0, 10]
        assert res.trajectory.final_rest


def test_sequence_walk_ends_at_rest(opt, robot):
    st = flat_stance()
    stances = [st]
    for i, e in enumerate(["left_foot", "right_foot", "left_foot"]):
        stances.append(stances[-1].with_contact(step(stances[-1], e, 0.3 if i else 0.15)[1]))
    res = opt.solve_sequence(stances, nominal_com(st, robot), [0.1, 0.0, 0.0])
    assert res.feasible, res.message
    assert_physical(res, robot, True, tol_dyn=TOL_SEQUENCE, tol_path=TOL_SEQUENCE)
    np.testing.assert_allclose(res.com_vel, 0.0, atol=1e-8)
    assert res.trajectory.n_intervals == 3 * 10 + 5


def test_failure_paths_never_raise(opt, robot):
    st = flat_stance()
    com = nominal_com(st, robot)
    nan = opt.solve_transition(st, step(st, "left_foot", 0.3), [np.nan, 0, 0.85], ZERO)
    assert not nan.feasible and nan.status == "invalid_input" and "non-finite" in nan.message
    bad = opt.solve_transition(st, ("left_palm", None), com, ZERO)  # no palm to break
    assert not bad.feasible and bad.message
    seq = opt.solve_sequence(
        [st, st.with_contact(foot("left_foot", 0.3)).with_contact(foot("right_foot", 0.3))],
        com,
        ZERO,
    )
    assert not seq.feasible and "one move" in seq.message


def test_config_overrides_and_mapping(robot):
    o = CentroidalOptimizer(robot, {"weights": {"cop": 2.0}}, ipopt={"max_iter": 20})
    assert o.config.weights.cop == 2.0 and o.config.weights.force == 0.01
    assert o.config.ipopt_options["max_iter"] == 20 and o.config.ipopt_options["tol"] == 1e-4
    with pytest.raises(Exception, match="unknown optimizer option"):
        OptimizerConfig().with_overrides(nonsense=1)


@pytest.mark.parametrize("override", [{"structure": "shared"}, {"solver": "fatrop"}])
def test_variants_agree_with_default(step_result, robot, override):
    st = flat_stance()
    o = CentroidalOptimizer(robot, **{**IPOPT, **override})
    res = o.solve_transition(st, step(st, "left_foot", 0.3), nominal_com(st, robot), ZERO)
    assert res.feasible, res.message
    assert res.objective == pytest.approx(step_result.objective, rel=1e-3)
    assert_physical(res, robot)


@pytest.mark.parametrize(("mu", "feasible"), [(0.5, False), (0.9, True)])
def test_both_feet_on_a_30_degree_slope_needs_friction(opt, mu, feasible):
    """With every contact on one 30 deg plane the net force lies in that plane's friction cone:
    below mu = tan 30 / cos 45 (inner pyramid) the CoM must accelerate downhill through the whole
    transition, which the CoM bound forbids, whatever the initial velocity."""
    from planner.contact import Contact, Stance
    from planner.scenes import make_scene
    from planner.scenes.base import stance_on

    env = make_scene("steep_slope")
    st = stance_on(env.surfaces, (1.5, 0.0))
    st = Stance(tuple(Contact(c.effector, c.position, c.rpy, c.surface, mu) for c in st.contacts))
    lf = st["left_foot"]
    down = np.array([np.cos(np.pi / 6), 0.0, -np.sin(np.pi / 6)])  # along the slope
    new = Contact("left_foot", lf.position + 0.25 * down, lf.rpy, lf.surface, mu)
    com = st.feet_mean() + np.array([0.0, 0.0, opt.robot.com_height])
    for speed in (0.0, 0.5):
        res = opt.solve_transition(st, ("left_foot", new), com, speed * down)
        assert res.feasible is feasible, (mu, speed, res.status, res.max_violation)


def test_objective_recomputed_from_trajectory(robot):
    """The returned objective is the documented formula of the returned trajectory, for a step
    started in motion and a step with a palm on a wall."""
    o = CentroidalOptimizer(robot, **IPOPT)
    st = flat_stance()
    com = nominal_com(st, robot)
    palm = wall_palm("left_palm", st)
    problems = [
        (st, step(st, "left_foot", 0.3, 0.05), com, np.array([0.3, 0.1, 0.0])),
        (st.with_contact(palm), step(st.with_contact(palm), "right_foot", 0.2), com, ZERO),
    ]
    for res in o.solve_transitions(problems):
        assert res.feasible, res.message
        assert_physical(res, robot)
        want = objective_from_trajectory(res.trajectory, robot, o.config)
        assert res.objective == pytest.approx(want, rel=1e-6)


def test_retired_options_are_refused(robot):
    """The scaled objective and the inlined wrench sums are gone: asking for them is an error
    that lists the valid options."""
    for retired in ({"objective_units": "scaled"}, {"lift_wrench": False}):
        with pytest.raises(ConfigError, match=r"unknown optimizer option.*valid: dt"):
            CentroidalOptimizer(robot, **retired)


# ------------------------------------------------------------------------------ the fast path
def _from_conf(robot: Robot, name: str, **over) -> CentroidalOptimizer:
    return CentroidalOptimizer(robot, **{**defaults(f"optimizer/{name}.yaml"), **over})


@pytest.fixture(scope="module")
def fast(robot):
    return _from_conf(robot, "fast")


@pytest.fixture(scope="module")
def reference(robot):
    return _from_conf(robot, "ipopt_reference")


def shared_problems(robot: Robot) -> list:
    """The test problems above: flat steps (at rest and in motion), the palm structures, a step
    on tilted feet."""
    st = flat_stance()
    com = nominal_com(st, robot)
    palm = wall_palm("left_palm", st)
    with_palm = st.with_contact(palm)
    slope = slope_stance(np.deg2rad(15.0), mu=0.8)
    ahead = com + np.array([0.02, 0.0, 0.0])
    return [
        (st, step(st, "left_foot", 0.3), com, ZERO),
        (st, step(st, "left_foot", 0.3, 0.05), com, np.array([0.3, 0.1, 0.0])),
        (st, step(st, "right_foot", 0.25, -0.05), ahead, np.array([0.1, 0.05, 0])),
        (st, ("left_palm", palm), com, ZERO),
        (with_palm, step(with_palm, "right_foot", 0.2), com, ZERO),
        (with_palm, ("left_palm", None), com, ZERO),
        (slope, step(slope, "left_foot", 0.2), nominal_com(slope, robot), ZERO),
    ]


def test_fast_path_is_physical_and_agrees_with_the_reference(fast, reference, robot):
    """The fast path's labels: recomputed physics, and the gate's tolerances against Ipopt at
    tol 1e-8 (1 mm final CoM, 1 mm/s final velocity, 1e-3 relative objective)."""
    for prob in shared_problems(robot):
        ref, res = reference.solve_transition(*prob), fast.solve_transition(*prob)
        assert ref.feasible and res.feasible, (res.solver, res.message)
        assert res.solver in ("fatrop", "ipopt_fallback")
        assert_physical(res, robot)
        assert np.linalg.norm(res.com - ref.com) <= 1e-3
        assert np.linalg.norm(res.com_vel - ref.com_vel) <= 1e-3
        assert res.objective == pytest.approx(ref.objective, rel=1e-3)
        want = objective_from_trajectory(res.trajectory, robot, fast.config)
        assert res.objective == pytest.approx(want, rel=1e-6)


def test_moving_starts_go_to_ipopt_with_the_same_labels(reference, robot):
    """``ipopt_from_speed``: starts faster than it skip fatrop (Ipopt with the fallback's
    options), the others do not; labels within the gate's tolerances either way."""
    routed = _from_conf(robot, "fast", ipopt_from_speed=0.2)
    solvers = []
    for prob in shared_problems(robot):
        ref, res = reference.solve_transition(*prob), routed.solve_transition(*prob)
        assert ref.feasible and res.feasible, (res.solver, res.message)
        moving = np.linalg.norm(prob[3]) > 0.2
        assert (res.solver == "ipopt_direct") == moving
        assert np.linalg.norm(res.com - ref.com) <= 1e-3
        assert res.objective == pytest.approx(ref.objective, rel=1e-3)
        solvers.append(res.solver)
    assert "ipopt_direct" in solvers and "fatrop" in solvers  # both branches ran
    with pytest.raises(ConfigError, match="ipopt_from_speed"):
        OptimizerConfig(ipopt_from_speed=-1.0)


def test_fatrop_labels_do_not_depend_on_the_order_of_solves(robot):
    """Adding the left and the right palm share the interval pattern but not the rows of the
    final knot: solved one after the other on one optimizer they give what a fresh optimizer
    gives (CasADi's fatrop interface keeps stale multipliers of unbounded rows)."""
    st = flat_stance()
    com = nominal_com(st, robot)
    left, right = wall_palm("left_palm", st), wall_palm("right_palm", st)
    o = _from_conf(robot, "fast", fallback="none")
    o.solve_transition(st, ("left_palm", left), com, np.array([0.2, 0.1, 0.0]))
    after = o.solve_transition(st, ("right_palm", right), com, ZERO)
    fresh = _from_conf(robot, "fast", fallback="none").solve_transition(
        st, ("right_palm", right), com, ZERO
    )
    assert after.feasible and fresh.feasible
    assert after.iterations == fresh.iterations
    assert after.objective == pytest.approx(fresh.objective, rel=1e-12)


def test_manual_fatrop_structure_is_the_detected_one(robot, reference):
    """The declared stages are those fatrop's detection finds; both solve to the reference's
    label (their iterates differ: the detected problem is not passed in the same form)."""
    from planner.optimizer.fast import fatrop_structure

    st = flat_stance()
    prob = (st, step(st, "left_foot", 0.3), nominal_com(st, robot), ZERO)
    auto = _from_conf(robot, "fast", solver_options={"structure_detection": "auto"})
    manual = _from_conf(robot, "fast")
    a, m = auto.solve_transition(*prob), manual.solve_transition(*prob)
    (built,) = auto.builds.values()
    stats = built.solver.stats()
    declared = fatrop_structure(built.layout)
    assert [declared[k] for k in ("nx", "nu", "ng")] == [stats[k] for k in ("nx", "nu", "ng")]
    ref = reference.solve_transition(*prob)
    for res in (a, m):
        assert res.feasible and res.objective == pytest.approx(ref.objective, rel=1e-3)
        assert np.linalg.norm(res.com_vel - ref.com_vel) <= 1e-3


def test_reach_certificate_rejects_only_the_unreachable(fast, reference, robot):
    """The certificate never fires on a transition the reference solves; it proves the 1.5 m
    step and the foot below leg reach infeasible without a solve."""
    from planner.optimizer.fast import reach_certificate
    from planner.optimizer.schedule import transition_schedule

    cfg = fast.config
    for prob in shared_problems(robot):
        sched = transition_schedule(prob[0], prob[1], robot, cfg)
        tol = cfg.feasibility_tol
        assert reach_certificate(sched, robot, cfg.final_com_lo, cfg.final_com_hi, tol) is None
    st = flat_stance()
    com = nominal_com(st, robot)
    for move in (step(st, "left_foot", 1.5), step(st, "left_foot", 0.0, 0.0, -1.2)):
        res = fast.solve_transition(st, move, com, ZERO)
        assert not res.feasible and res.solver == "reach_certificate" and res.iterations == 0
        assert "reach certificate" in res.message
        assert not reference.solve_transition(st, move, com, ZERO).feasible


def test_a_stalled_fast_solve_falls_back_to_ipopt(robot, step_result, monkeypatch):
    import planner.optimizer.outcome as outcome

    checked = []
    check = outcome.check_trajectory
    monkeypatch.setattr(outcome, "check_trajectory", lambda *a: checked.append(1) or check(*a))
    st = flat_stance()
    prob = (st, step(st, "left_foot", 0.3), nominal_com(st, robot), ZERO)
    capped = {"solver_options": {"fatrop": {"max_iter": 3}}}
    res = _from_conf(robot, "fast", **capped).solve_transition(*prob)
    assert res.feasible and res.solver == "ipopt_fallback" and res.iterations > 3
    assert res.objective == pytest.approx(step_result.objective, rel=1e-9)
    assert len(checked) == 1  # Ipopt's solution; fatrop's stalled iterate is not read
    res = _from_conf(robot, "fast", **capped, fallback="none").solve_transition(*prob)
    assert not res.feasible and res.solver == "fatrop"
    # without a fallback the failed iterate is the answer: rebuilt and checked as before
    assert len(checked) == 2 and res.trajectory is not None and res.violations
    with pytest.raises(ConfigError, match="'none' or 'ipopt'"):
        CentroidalOptimizer(robot, fallback="snopt")
