"""The mixed-integer contact planner (planner/mip): real SCIP solves on tiny scenes, the
footholds recomputed from the returned stances, one rubble_field plan confirmed by the
whole-sequence optimizer."""

from __future__ import annotations

import itertools
import subprocess
import sys

import numpy as np
import pytest

from planner.errors import ConfigError, DyncontactError, UnknownChoiceError
from planner.mip import MipOptions, check_footsteps, confirm, plan_mip, step_limits
from planner.mip.layout import make_layout
from planner.optimizer import CentroidalOptimizer, OptimizerConfig, SequenceResult
from planner.optimizer.schedule import build_schedule
from planner.robot import Robot
from planner.scenes.base import stance_on, tile
from planner.scenes.rubble import rubble_field
from planner.terrain import Environment, GoalRegion
from planner.transitions.steps import load_step_set
from tests.conftest import ROOT

pytest.importorskip("pyscipopt")

ROBOT = Robot()


def two_tiles() -> Environment:
    """A flat start tile and a second one pitched by 8 deg and rolled by -5 deg beyond a 5 cm
    gap; the goal (1.1, 0) lies on the second."""
    surfaces = (
        tile(0, (0.1, 0.0, 0.0), (0.8, 0.8)),
        tile(1, (1.0, 0.0, 0.02), (0.9, 0.8), roll=np.deg2rad(-5.0), pitch=np.deg2rad(8.0)),
    )
    return Environment(
        "two_tiles", surfaces, stance_on(surfaces, (0.0, 0.0)), GoalRegion((1.1, 0.0), 0.15)
    )


def test_footsteps_lie_on_their_surfaces_within_the_step_limits_and_end_in_the_goal():
    env = two_tiles()
    res = plan_mip(env, ROBOT, 8, 30.0, options={"gap": 0.0})
    assert res.found and res.status == "optimal", res.message
    assert len(res.stances) == 8 - 1 and res.stances[0] is env.start
    steps = load_step_set(ROOT / "conf/transitions/paper60.yaml").steps_left
    used = set()
    for a, b in itertools.pairwise(res.stances):
        moved = [
            f for f in ("left_foot", "right_foot") if not np.allclose(a[f].position, b[f].position)
        ]
        assert len(moved) == 1
        foot = moved[0]
        new, stay = b[foot], b["right_foot" if foot == "left_foot" else "left_foot"]
        s = env.surface(new.surface)
        used.add(s.id)
        # recomputed: on the plane, inside every edge, normal of the contact = surface normal
        assert abs(float(s.normal @ (new.position - s.vertices[0]))) <= 1e-6
        starts, inward = s.inward_edge_normals()
        assert np.all(np.einsum("ij,ij->i", inward, new.position - starts) >= -1e-6)
        assert np.allclose(new.normal, s.normal, atol=1e-9)
        # in the step set's bounding box from the stance foot (yaw 0: world axes)
        d = new.position - stay.position
        dy = d[1] if foot == "left_foot" else -d[1]
        assert steps[:, 0].min() - 1e-6 <= d[0] <= steps[:, 0].max() + 1e-6
        assert steps[:, 1].min() - 1e-6 <= dy <= steps[:, 1].max() + 1e-6
        assert abs(d[2]) <= 0.35
    assert used == {0, 1}  # the tilted tile is used, the start tile is left
    assert env.goal.contains(res.stances[-1].feet_mean())
    lim, _ = step_limits("paper60")
    assert check_footsteps(env, res.stances, lim, ROBOT.foot_size).ok()


def test_too_few_contacts_to_reach_the_goal_is_infeasible():
    env = two_tiles()
    res = plan_mip(env, ROBOT, 4, 30.0)  # two steps: the feet mean advances 0.4 m at most
    assert res.status == "infeasible" and not res.found
    assert res.stances == [] and res.objective is None


def test_footprint_option_keeps_the_whole_foot_inside():
    env = two_tiles()
    res = plan_mip(env, ROBOT, 8, 30.0, options={"footprint": True})
    assert res.found, res.message
    lim, _ = step_limits("paper60")
    assert check_footsteps(env, res.stances, lim, ROBOT.foot_size, footprint=True).ok()


def test_layout_matches_the_optimizers_schedule():
    """The MIP's intervals and reach contacts are the whole-sequence optimizer's."""
    env = two_tiles()
    res = plan_mip(env, ROBOT, 6, 30.0)
    assert res.found
    cfg = OptimizerConfig()
    sched = build_schedule(res.stances, ROBOT, cfg, settle=True)
    lay = make_layout(len(res.stances) - 1, "left_foot", cfg)
    assert lay.n_intervals == sched.n_intervals
    holds = [res.stances[0]["left_foot"], res.stances[0]["right_foot"]]
    holds += [s[f] for s, f in zip(res.stances[1:], lay.feet[2:], strict=True)]
    for k, cs in enumerate(sched.knot_contacts):
        got = sorted(tuple(holds[h].position) for h in lay.knot_holds[k])
        assert got == sorted(tuple(c.position) for c in cs.values())


def test_rubble_field_plan_goes_to_the_sequence_optimizer():
    env = rubble_field(seed=0)
    # SCIP stops at its first incumbent (about 2 s alone); the limit only guards a stuck solve,
    # so it leaves room for a machine shared with other jobs
    res = plan_mip(env, ROBOT, 12, 120.0, options={"solutions": 1})
    assert res.found, res.message
    assert res.n_contacts == 12 and len(res.stances) == 11
    assert 0 < res.build_s <= res.first_solution_s <= res.solve_s + 1e-9
    lim, _ = step_limits("paper60")
    assert check_footsteps(env, res.stances, lim, ROBOT.foot_size).ok()
    out = confirm(res, CentroidalOptimizer(ROBOT), env.start_com(ROBOT.com_height))
    assert isinstance(out.result, SequenceResult) and out.wall_s > 0
    assert out.feasible == out.result.feasible and out.status == out.result.status
    assert len(out.result.stances) == 11
    # every 12-contact point-contact plan of seeds 0-4 confirms (docs/mip.md); the optimizer's
    # own recomputed violation is within its tolerance
    assert out.feasible, out.status
    assert out.result.max_violation <= OptimizerConfig().feasibility_tol


def test_fig7_mip_trial_confirms_the_reported_and_the_first_solution(tmp_path):
    from hydra import compose, initialize_config_dir

    from planner.evaluate import run

    overrides = ["experiment=fig7", f"out_root={tmp_path}", "seeds=1", "time_limit=60"]
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("evaluate", overrides=[*overrides, "arms=[mip]", "mip_contacts=[12]"])
    cfg.mip = {"solutions": 2}  # stop at SCIP's second incumbent: a first and a reported one
    out = run(cfg)
    (rec,) = out["records"]
    assert rec["planning_success"] and rec["footsteps_ok"], rec["mip"]["status"]
    assert 0 < rec["mip"]["build_s"] <= rec["first_incumbent_s"] <= rec["mip"]["solve_s"] + 1e-9
    assert rec["confirmed"] and rec["first_incumbent_confirmed"], rec
    assert rec["confirmations"][0]["wall_s"] > 0 and rec["first_incumbent_confirm_s"] > 0
    assert "| 12 | 1/1 |" in out["table"]  # fig7's MIP table (docs/mip.md's)
    assert run(cfg)["ran"] == 0  # resumed, not rerun


def test_options_come_from_the_conf_node():
    from hydra import compose, initialize_config_dir
    from hydra.utils import instantiate

    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose(overrides=["+mip=default", "mip.gap=0.1"])
    assert instantiate(cfg.mip) == MipOptions.of(cfg.mip) == MipOptions.of({"gap": 0.1})
    assert MipOptions().gap == 0.05  # conf/mip/default.yaml's


def test_bad_options_and_counts_are_named():
    with pytest.raises(ConfigError, match=r"unknown mip option.*'gapp'"):
        MipOptions.of({"gapp": 0.1})
    with pytest.raises(UnknownChoiceError, match=r"cost.*valid choices: l1, quadratic"):
        MipOptions.of({"cost": "l2"})
    with pytest.raises(ConfigError, match="n_contacts must be an integer >= 3"):
        plan_mip(two_tiles(), ROBOT, 2, 1.0)


def test_missing_pyscipopt_says_how_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "pyscipopt", None)  # what an absent package raises
    with pytest.raises(DyncontactError, match=r"pip install -c constraints.txt pyscipopt"):
        plan_mip(two_tiles(), ROBOT, 6, 1.0)


def test_importing_planner_mip_does_not_need_pyscipopt():
    code = "import sys, planner.mip; print('pyscipopt' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"
