"""Whole-sequence NLPs composed per contact pattern: the per-structure SX build's NLP."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from planner.conf import defaults
from planner.optimizer import CentroidalOptimizer, OptimizerConfig
from planner.optimizer.problem import assemble, build_nlp
from planner.optimizer.schedule import build_schedule
from planner.optimizer.sequence import (
    SEQUENCE_IPOPT,
    SEQUENCE_REFINE,
    MappedSequences,
    compose,
    groups,
)
from planner.robot import Robot
from tests.physics import TOL_SEQUENCE, assert_physical, objective_from_trajectory
from tests.problems import flat_stance, nominal_com, slope_stance, step, wall_palm

ZERO = np.zeros(3)


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot()


def walk(moves: int, palm: bool = False) -> list:
    """A flat walk of ``moves`` foot steps, with a wall palm placed first if ``palm``."""
    st = flat_stance()
    stances = [st]
    if palm:
        stances.append(st.with_contact(wall_palm("left_palm", st)))
    for i in range(moves):
        e = ("left_foot", "right_foot")[i % 2]
        stances.append(stances[-1].with_contact(step(stances[-1], e, 0.25 if i else 0.12)[1]))
    return stances


def direct(robot: Robot) -> CentroidalOptimizer:
    """The per-structure SX build of the whole horizon, solved by Ipopt."""
    return CentroidalOptimizer(
        robot, **{**defaults("optimizer/ipopt.yaml"), "structure": "per_structure"}
    )


def _assert_derivatives_equal(sx: dict, lay, p: np.ndarray, fns: dict) -> None:
    """g, f, dg/dx, df/dx and the Lagrangian Hessian of composed functions are the SX NLP's
    at a random point (``on`` = 1 appended to p)."""
    rng = np.random.default_rng(0)
    x, lam, sigma = rng.normal(size=lay.nx), rng.normal(size=lay.ng), 0.7
    lam_s, sig_s = ca.SX.sym("lam", lay.ng), ca.SX.sym("sigma")
    hess = ca.triu(ca.hessian(sig_s * sx["f"] + ca.dot(lam_s, sx["g"]), sx["x"])[0])
    ref = ca.Function(
        "ref",
        [sx["x"], sx["p"], sig_s, lam_s],
        [sx["f"], sx["g"], ca.gradient(sx["f"], sx["x"]), ca.jacobian(sx["g"], sx["x"]), hess],
    )(x, p, sigma, lam)
    p_on = np.concatenate([p, np.ones(lay.n)])
    f, grad = fns["grad_f"](x, p_on)
    g, jac = fns["jac_g"](x, p_on)
    got = [f, g, grad, jac, fns["hess_lag"](x, p_on, sigma, lam)]
    for a, b in zip(ref, got, strict=True):
        a, b = np.asarray(ca.densify(a)), np.asarray(ca.densify(b))
        np.testing.assert_allclose(b, a, rtol=1e-10, atol=1e-9 * max(1.0, np.abs(a).max()))


def _assert_layout_names_the_symbols(sx: dict, lay) -> None:
    """The layout's sizes are build_nlp's and its starts index build_nlp's symbols: x_k, u_k of
    each effector, s_k and the knot and contact parameters."""
    x, p = sx["x"], sx["p"]
    assert (x.shape[0], p.shape[0], sx["g"].shape[0]) == (lay.nx, lay.np, lay.ng)
    for k in range(lay.n + 1):
        assert str(x[lay.x[k]]) == f"x{k}_0" and str(p[lay.p_knot[k]]) == f"pk{k}_0"
        if k < lay.n:
            assert str(x[lay.s[k]]) == f"s{k}_0" and str(p[lay.p_contact[k]]) == f"pc{k}_0"
            for j, i in enumerate(lay.u[k]):
                assert i is None or str(x[i]) == f"u{k}_{j}_0"


def test_pattern_nlp_is_the_per_structure_build(robot):
    """Per-pattern composition: build_nlp(n, masks)'s layout and functions, groups covering the
    horizon once (one pattern each, interval 0 alone), and only the first interval's pattern
    built in the first-interval variant."""
    cfg = OptimizerConfig()
    stances = walk(2, palm=True)
    sched = build_schedule(stances, robot, cfg, settle=True)
    masks = sched.masks()
    sx, lay = build_nlp(sched.n_intervals, robot, cfg, masks)
    _assert_layout_names_the_symbols(sx, lay)
    gr = groups(masks)
    assert gr[0] == (True, [0]) and not any(first for first, _ in gr[1:])
    assert sorted(k for _, ks in gr for k in ks) == list(range(len(masks)))
    assert all(len({masks[k] for k in ks}) == 1 for _, ks in gr)
    assert len({masks[ks[0]] for _, ks in gr[1:]}) == len(gr) - 1  # one group per pattern
    # patterns recur apart, so the stage-order index vectors are exercised below
    assert any(ks != list(range(ks[0], ks[-1] + 1)) for _, ks in gr)
    seq = MappedSequences(robot, cfg, lambda: ("ipopt", {}))
    assert seq.build(masks).layout == lay
    _, fns = compose(masks, seq.stages)
    args = assemble(lay, sched, robot, cfg, nominal_com(stances[0], robot), ZERO)
    _assert_derivatives_equal(sx, lay, args["p"], fns)
    assert sorted(first for _, first in seq._stages) == [False] * len(set(masks[1:])) + [True]


@pytest.mark.parametrize("kind", ["walk", "palm_walk", "slope"])
def test_same_optimum_as_the_direct_build(robot, kind):
    """The mapped NLP is the direct one: same objective (rel 1e-6), same trajectory, and the
    physics recomputed from the returned arrays holds (both solved to Ipopt's tolerance:
    without the sequences' acceptable stop)."""
    if kind == "slope":
        st = slope_stance(np.deg2rad(10.0), mu=0.6)
        stances = [st, st.with_contact(step(st, "left_foot", 0.15)[1])]
    else:
        stances = walk(3, palm=kind == "palm_walk")
    com, vel = nominal_com(stances[0], robot), np.array([0.1, 0.0, 0.0])
    ref = direct(robot).solve_sequence(stances, com, vel)
    opt = CentroidalOptimizer(robot)
    opt.sequences.ipopt = dict(SEQUENCE_REFINE)
    res = opt.solve_sequence(stances, com, vel)
    sched = build_schedule(stances, robot, opt.config, settle=True)
    assert list(opt.builds) == [("sequence", sched.masks())]
    assert ref.feasible and res.feasible, (ref.message, res.message)
    assert res.objective == pytest.approx(ref.objective, rel=1e-6)
    # the Ipopt options differ (the sequences' refinement rule), so do Ipopt's iterates: the
    # optimum agrees within the solver tolerance, not to rounding
    np.testing.assert_allclose(res.trajectory.com, ref.trajectory.com, atol=2e-5)
    assert_physical(res, robot, final_rest=True)
    assert res.objective == pytest.approx(
        objective_from_trajectory(res.trajectory, robot, opt.config), rel=1e-6
    )
    assert res.transition_starts == ref.transition_starts


def test_acceptable_stop_is_within_the_agreement_gate(robot):
    """The sequences' acceptable stop (SEQUENCE_STOP) against the solve run to Ipopt's tolerance
    on the same per-pattern build: the same verdicts, objectives within the gate's 1e-3 relative,
    the CoM at every knot within 1 mm and its velocity within 1 mm/s, the physics recomputed
    from the returned arrays, never more iterations, and fewer where the stop fires."""
    st = slope_stance(np.deg2rad(10.0), mu=0.6)
    problems = [
        walk(3),
        walk(3, palm=True),
        [st, st.with_contact(step(st, "left_foot", 0.15)[1])],
    ]
    converged = CentroidalOptimizer(robot)
    converged.sequences.ipopt = dict(SEQUENCE_REFINE)
    opt = CentroidalOptimizer(robot)
    fired = 0
    for stances in problems:
        com, vel = nominal_com(stances[0], robot), np.array([0.1, 0.0, 0.0])
        ref = converged.solve_sequence(stances, com, vel)
        res = opt.solve_sequence(stances, com, vel)
        assert ref.feasible and res.feasible, (ref.message, res.message)
        assert res.objective == pytest.approx(ref.objective, rel=1e-3)
        np.testing.assert_allclose(res.trajectory.com, ref.trajectory.com, atol=1e-3)
        vel_diff = (res.trajectory.lin_mom - ref.trajectory.lin_mom) / robot.mass
        assert np.abs(vel_diff).max() <= 1e-3
        assert_physical(res, robot, True, tol_dyn=TOL_SEQUENCE, tol_path=TOL_SEQUENCE)
        assert res.iterations <= ref.iterations
        if res.status == "Solved_To_Acceptable_Level":
            fired += 1
            assert res.iterations < ref.iterations
    assert fired >= 1


def test_pattern_builds_reuse_stage_functions_and_never_rebuild(robot):
    """Per-pattern builds: one per pattern sequence (two lengths: two builds), the second
    builds no stage function its patterns share with the first, and re-solving an instance of
    a built sequence (another start CoM) never rebuilds."""
    opt = CentroidalOptimizer(robot)
    stances = walk(3)
    com = nominal_com(stances[0], robot)
    assert opt.solve_sequence(stances[:3], com, ZERO).feasible
    cached = len(opt.sequences._stages)
    res = opt.solve_sequence(stances, com, ZERO)
    assert res.feasible and opt.build_count == 2
    assert len(opt.sequences._stages) == cached  # a flat walk: the same patterns
    again = opt.solve_sequence(stances, com + 0.01, ZERO)
    assert again.feasible and opt.build_count == 2


def test_only_the_latest_few_pattern_builds_are_kept(robot):
    """Only the latest ``sequences.pattern_builds`` pattern sequences stay cached (each
    confirmed plan has its own), and the build time of those dropped still counts in
    ``build_time_s``."""
    opt = CentroidalOptimizer(robot)
    assert opt.sequences.ipopt == SEQUENCE_IPOPT
    assert SEQUENCE_IPOPT["min_refinement_steps"] == 0
    assert opt.sequences.pattern_builds == 4
    opt.sequences.pattern_builds = 2
    stances = walk(4)
    com = nominal_com(stances[0], robot)
    spent = []
    for n in (2, 3, 4):  # three pattern sequences
        assert opt.solve_sequence(stances[:n], com, ZERO).feasible
        spent.append(opt.build_time_s)
    assert opt.build_count == 3 and len(opt.builds) == 2
    assert [k[0] for k in opt.builds] == ["sequence"] * 2
    assert spent[0] < spent[1] < spent[2]  # nothing lost with the evicted build
    assert opt.solve_sequence(stances[:4], com + 0.01, ZERO).feasible
    assert opt.build_count == 3  # the latest is still cached
    assert opt.solve_sequence(stances[:2], com, ZERO).feasible
    assert opt.build_count == 4  # the first was evicted: built again


def test_sequences_run_to_at_least_100_iterations_unless_told():
    """ipopt.yaml caps transitions at 50 Ipopt iterations, which feasible 25-contact sequences
    reach; sequences get SEQUENCE_MIN_ITER, a larger cap of the optimizer stays, and
    ``sequences.ipopt`` sets its own."""
    opt = CentroidalOptimizer(Robot(), **defaults("optimizer/ipopt.yaml"))
    assert opt.config.ipopt_options["max_iter"] == 50
    assert opt.sequences.options()["ipopt"]["max_iter"] == 100
    reference = CentroidalOptimizer(Robot(), ipopt={**opt.config.ipopt_options, "max_iter": 300})
    assert reference.sequences.options()["ipopt"]["max_iter"] == 300
    opt.sequences.ipopt = {"max_iter": 20}
    assert opt.sequences.options()["ipopt"]["max_iter"] == 20
