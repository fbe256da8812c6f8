"""The linear-momentum certificate: a relaxation of the checker's limits, so never wrong.

Soundness is tested the way it is argued: a trajectory the checker accepts is a point of the LP
(its rows recomputed at that point), so the LP of a feasible transition cannot be infeasible.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from datagen.layout import shard_files
from datagen.rows import row_problem
from planner.conf import defaults
from planner.contact import Contact
from planner.errors import ConfigError
from planner.optimizer import CentroidalOptimizer, OptimizerConfig, check_trajectory
from planner.optimizer.momentum import MomentumCertifier, _Rows, build_momentum_lp
from planner.optimizer.schedule import build_schedule, transition_schedule
from planner.robot import EFFECTORS, Robot
from tests.problems import flat_stance, nominal_com, slope_stance, step, wall_palm

HELDOUT = Path(__file__).resolve().parents[1] / "datasets" / "v4-heldout"
SLACK = 1.5e-3  # what MomentumCertifier uses: 1.5 x feasibility_tol


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot()


@pytest.fixture(scope="module")
def config() -> OptimizerConfig:
    return OptimizerConfig()


def lp_point(lp, traj, robot: Robot) -> np.ndarray:
    """The LP variables of a trajectory: r, L = l / M per knot, contact-frame forces in body
    weights per interval and contact."""
    x = np.zeros(lp.a.shape[1])
    n = traj.n_intervals
    x[: 6 * (n + 1)] = np.hstack([traj.com, traj.lin_mom / robot.mass]).ravel()
    for k, row in enumerate(lp.forces):
        for j, e in row:
            i = EFFECTORS.index(e)
            rot = Contact(e, traj.position[k, i], traj.rpy[k, i], None).rotation
            x[j : j + 3] = rot.T @ traj.force[k, i] / robot.weight
    return x


def _problems(robot: Robot):
    st = flat_stance()
    palm = wall_palm("left_palm", st)
    with_palm = st.with_contact(palm)
    return [
        (st, step(st, "left_foot", 0.3), nominal_com(st, robot), np.zeros(3)),
        (st, step(st, "right_foot", 0.2, dz=0.15), nominal_com(st, robot), np.array([0.3, 0, 0])),
        (st, ("left_palm", palm), nominal_com(st, robot), np.zeros(3)),
        (with_palm, ("left_palm", None), nominal_com(st, robot), np.array([0.1, 0.1, 0])),
        (slope_stance(0.3), step(slope_stance(0.3), "left_foot", 0.2), nominal_com(st, robot), 0),
    ]


def test_a_feasible_trajectory_is_a_point_of_its_lp(robot, config):
    opt = CentroidalOptimizer(robot, solver="ipopt")
    certify = MomentumCertifier()
    for stance, move, com, vel in _problems(robot):
        vel = np.broadcast_to(np.asarray(vel, dtype=float), (3,))
        res = opt.solve_transition(stance, move, com, vel)
        assert res.feasible, res.message
        assert check_trajectory(res.trajectory, robot).ok(config.feasibility_tol)
        sched = transition_schedule(stance, move, robot, config)
        lp = build_momentum_lp(
            sched, robot, com, vel, config.final_com_lo, config.final_com_hi, config.dt, SLACK
        )
        x = lp_point(lp, res.trajectory, robot)
        # the solver's point satisfies the relaxation with room to spare ...
        assert lp.violation(x) == 0.0
        # ... and no longer once the CoM is moved out of the final box (the rows do bind)
        y = x.copy()
        y[6 * sched.n_intervals + 2] += 0.5
        assert lp.violation(y) > 0.1
        assert certify(sched, robot, com, vel, config) is None


def test_a_slope_without_friction_is_certified_and_the_reference_agrees(robot, config):
    """Both feet on a 35 deg slope at mu 0.3: the pyramid holds 12 deg, so the CoM slides out of
    reach within the transition's 2 s."""
    st = slope_stance(np.deg2rad(35.0), mu=0.3)
    move = step(st, "left_foot", 0.2)
    com = nominal_com(st, robot)
    sched = transition_schedule(st, move, robot, config)
    cert = MomentumCertifier()(sched, robot, com, np.zeros(3), config)
    assert cert is not None and "momentum certificate" in cert.message()
    ipopt = defaults("optimizer/ipopt.yaml")
    tight = {**ipopt["ipopt"], "tol": 1e-8, "max_iter": 300}
    reference = CentroidalOptimizer(robot, **{**ipopt, "ipopt": tight})
    assert not reference.solve_transition(st, move, com, np.zeros(3)).feasible
    # the same step on a 10 deg slope is feasible, and not certified
    st10 = slope_stance(np.deg2rad(10.0), mu=0.3)
    move10 = step(st10, "left_foot", 0.2)
    sched10 = transition_schedule(st10, move10, robot, config)
    com10 = nominal_com(st10, robot)
    assert MomentumCertifier()(sched10, robot, com10, np.zeros(3), config) is None


def test_where_the_fast_path_uses_it(robot):
    st = slope_stance(np.deg2rad(35.0), mu=0.3)
    move, com = step(st, "left_foot", 0.2), nominal_com(st, robot)
    fast = {
        **defaults("optimizer/ipopt.yaml"),
        "solver": "fatrop",
        "fallback": "ipopt",
        "solver_options": {"structure_detection": "auto"},
    }
    after, first, off = (
        CentroidalOptimizer(robot, **{**fast, "momentum_certificate": m})
        for m in ("fallback", "first", "off")
    )
    r_after, r_first, r_off = (
        o.solve_transition(st, move, com, np.zeros(3)) for o in (after, first, off)
    )
    assert (r_after.solver, r_first.solver, r_off.solver) == (
        "momentum_certificate",
        "momentum_certificate",
        "ipopt_fallback",
    )
    assert not (r_after.feasible or r_first.feasible or r_off.feasible)
    assert r_after.iterations > 0 and r_first.iterations == 0  # fatrop ran first, or nothing
    assert r_after.solve_time_s > 0 and r_first.solve_time_s > 0
    with pytest.raises(ConfigError, match="off, fallback, first"):
        OptimizerConfig(momentum_certificate="always")


def _heldout_rows(category: int, limit: int) -> list[tuple]:
    rows = pq.read_table(shard_files(HELDOUT, category)).to_pylist()[:limit]
    return [(*row_problem(r), r) for r in rows]


@pytest.mark.parametrize("category", [0, 6])
def test_no_labelled_feasible_row_is_certified(robot, config, category):
    """Held-out rows of dataset v4 (labelled by the optimizer): none labelled feasible is
    certified infeasible, and the LP does certify some of those labelled infeasible."""
    certify = MomentumCertifier()
    hits = {True: 0, False: 0}
    counts = {True: 0, False: 0}
    for st, move, com, vel, row in _heldout_rows(category, 160):
        sched = transition_schedule(st, move, robot, config)
        cert = certify(sched, robot, np.asarray(com), np.asarray(vel), config)
        counts[row["feasible"]] += 1
        hits[row["feasible"]] += cert is not None
    assert counts[True] > 50 and counts[False] > 10
    assert hits[True] == 0
    assert hits[False] >= 0.5 * counts[False]


def test_a_whole_sequence_is_a_point_of_its_lp(robot, config):
    """Sequences (boxes at every transition end, a settle phase ending at rest): the optimum of
    a palm walk is a point of its LP, and ``first`` leaves the walk feasible."""
    st = flat_stance()
    stances = [st, st.with_contact(wall_palm("left_palm", st))]
    for i, e in enumerate(("left_foot", "right_foot", "left_foot")):
        stances.append(stances[-1].with_contact(step(stances[-1], e, 0.25 if i else 0.12)[1]))
    com = nominal_com(st, robot)
    res = CentroidalOptimizer(robot, momentum_certificate="first").solve_sequence(
        stances, com, np.zeros(3)
    )
    assert res.feasible, res.message
    sched = build_schedule(stances, robot, config, settle=True)
    lp = build_momentum_lp(
        sched, robot, com, np.zeros(3), config.final_com_lo, config.final_com_hi, config.dt, SLACK
    )
    x = lp_point(lp, res.trajectory, robot)
    assert lp.violation(x) == 0.0
    y = x.copy()
    y[6 * sched.n_intervals + 3] += 0.1  # moving at the end: the rest bound binds
    assert lp.violation(y) > 0.05


def test_rows_are_their_blocks_with_explicit_zeros():
    """_Rows puts each block on its columns, row after row, with scalar or per-row bounds, and
    keeps a block's zeros as entries: the sparsity pattern (a HiGHS solver's key) is the
    blocks', whatever their values."""
    rows = _Rows()
    rows.add([0, 2], [[1.0, 2.0]], -1.0, 1.0)
    rows.add([1, 2, 3], np.arange(6.0).reshape(2, 3), np.array([0.0, 1.0]), np.inf)
    a, lo, hi = rows.matrix(4)
    want = [[1.0, 0.0, 2.0, 0.0], [0.0, 0.0, 1.0, 2.0], [0.0, 3.0, 4.0, 5.0]]
    np.testing.assert_array_equal(a.toarray(), want)
    assert a.nnz == 8 and a.has_sorted_indices  # the zero at (1, 1) is an entry
    np.testing.assert_array_equal(lo, [-1.0, 0.0, 1.0])
    np.testing.assert_array_equal(hi, [1.0, np.inf, np.inf])
    rows.add([0], [[1.0], [2.0]], np.float32(0.5), np.array([3.0]))  # numpy scalar, (1,)
    _, lo, hi = rows.matrix(4)
    np.testing.assert_array_equal(lo[3:], [0.5, 0.5])
    np.testing.assert_array_equal(hi[3:], [3.0, 3.0])
