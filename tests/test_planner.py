"""End-to-end contact planning: every oracle, time limits, plan files with recomputed physics."""

from __future__ import annotations

import itertools
import time

import numpy as np
import pytest
from hydra import compose, initialize_config_dir

from planner.contact_planner import ContactPlanner, PlannerParams
from planner.errors import ConfigError
from planner.optimizer import CentroidalOptimizer
from planner.oracles import make_oracle
from planner.plan_file import METRICS, SCHEMA, read_plan
from planner.robot import Robot
from planner.run import run
from planner.scenes import make_scene
from planner.transitions import TransitionModel
from tests.conftest import CONF
from tests.physics import FLAT, check_plan_physics
from tests.problems import flat_env

ROBOT = Robot()


class FakeBundle:
    """Predicts every transition feasible, objective 1, CoM still at its initial position."""

    def predict(self, category, X):
        n = len(X)
        return np.ones(n), np.ones(n), X[:, -6:-3], np.zeros((n, 3))


@pytest.fixture(scope="module")
def optimizer():
    return CentroidalOptimizer(ROBOT)


def cfg_of(*overrides):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose(config_name="plan", overrides=list(overrides))


@pytest.mark.parametrize("kind", ["quasi_static", "optimizer", "learned"])
def test_every_planner_reaches_the_goal_of_a_flat_scene(kind, optimizer):
    env = flat_env(goal_x=0.8)
    oracle = make_oracle(kind, robot=ROBOT, optimizer=optimizer, bundle=FakeBundle())
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    # An expansion budget, not a time limit: the first solution comes at expansion 7 for every
    # oracle, however slow the machine (the optimizer costs ~10 ms per edge, more under load).
    params = PlannerParams(time_limit=300.0, max_expansions=12)
    planner = ContactPlanner(env, ROBOT, tm, oracle, params, seed=0)
    res = planner.search()
    assert res.solutions, f"{kind}: no solution"
    assert res.expansions <= 12
    costs = [s.cost for s in res.solutions]
    assert all(b < a for a, b in itertools.pairwise(costs))
    for s in res.solutions:
        path = s.state.path()
        assert env.goal.contains(path[-1].stance.feet_mean())
        assert path[0].stance is env.start
        assert s.cost == pytest.approx(path[-1].g)


def test_time_limit_honoured_by_the_planner():
    """The search checks its deadline between expansions: it may overrun the limit by at most
    the expansion running when the limit passed (measured here: each oracle call is timed), not
    by a machine-dependent constant."""
    env = make_scene("rubble_field", seed=1)
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    oracle = make_oracle("quasi_static", robot=ROBOT)
    calls: list[float] = []
    evaluate = oracle.evaluate

    def timed(batch):
        t = time.perf_counter()
        out = evaluate(batch)
        calls.append(time.perf_counter() - t)
        return out

    oracle.evaluate = timed
    planner = ContactPlanner(env, ROBOT, tm, oracle, PlannerParams(time_limit=1.0, epsilon=0.5))
    t0 = time.perf_counter()
    res = planner.search()
    wall = time.perf_counter() - t0
    assert res.elapsed_s >= 0.99  # it ran to its limit (the open list is not exhausted in 1 s)
    # the overrun: the last expansion (its oracle call and its bookkeeping, ~ms)
    assert wall - 1.0 <= max(calls) + 0.05 and res.elapsed_s <= wall


def test_steep_slope_has_no_quasi_static_plan(tmp_path, capsys):
    cfg = cfg_of(
        "env=steep_slope",
        "planner=quasi_static",
        "time_limit=2",
        f"out={tmp_path / 'slope.json'}",
        "viewer=false",
    )
    data = run(cfg)
    assert not data["success"] and not data["planning_success"] and data["solutions"] == []
    # it searched its whole budget (stopped by the limit, not by an exhausted open list)
    assert "no contact sequence reaches the goal (time limit reached)" in data["message"]
    assert data["timings"]["planning_s"] >= 2.0
    assert data["search"]["expansions"] > 0  # it searched: candidates existed but none balanced
    assert read_plan(tmp_path / "slope.json")["contacts"] == []


def test_learned_planner_without_a_model_says_so(tmp_path):
    with pytest.raises(ConfigError, match="model"):
        run(cfg_of(*FLAT, "planner=learned", f"out={tmp_path / 'x.json'}"))


def test_optimizer_planner_short_rubble_is_dynamically_feasible(tmp_path):
    cfg = cfg_of(
        "env=rubble_field",
        "+env.rows=3",
        "+env.goal_x=1.2",
        "planner=optimizer",
        "time_limit=8",
        f"out={tmp_path / 'opt.json'}",
        "viewer=false",
    )
    data = run(cfg)
    assert data["success"], data["message"]
    assert data["dynamics"]["feasible"] and data["tested_sequences"] >= 1
    check_plan_physics(data, ROBOT)


def test_plan_file_round_trip_and_physics(tmp_path):
    cfg = cfg_of(*FLAT, "planner=quasi_static", "time_limit=1", f"out={tmp_path / 'p.json'}")
    out = run(cfg)
    data = read_plan(tmp_path / "p.json")
    assert data["schema"] == SCHEMA and data["success"]
    assert (tmp_path / "p.html").is_file() and (tmp_path / "p.png").is_file()
    for key in (
        "env",
        "seed",
        "planner",
        "model",
        "surfaces",
        "robot",
        "solutions",
        "tested_sequences",
        "contacts",
        "timings",
        "dynamics",
        "metrics",
    ):
        assert key in data
    assert set(data["robot"]["support"]) == {"left_foot", "right_foot", "left_palm", "right_palm"}
    assert set(data["timings"]) >= {"first_solution_s", "planning_s", "dynamics_s"}
    assert set(data["metrics"]) == set(METRICS)
    assert all(v is not None and np.isfinite(v) for v in data["metrics"].values())
    assert [c["effector"] for c in data["contacts"][:2]] == ["left_foot", "right_foot"]
    assert data["solutions"][-1]["num_contacts"] == len(data["contacts"])
    assert out["timings"]["first_solution_s"] <= data["timings"]["planning_s"]
    check_plan_physics(data, ROBOT)


def test_oracle_option_typo_is_an_error():
    with pytest.raises(ConfigError, match=r"treshold.*valid: \['threshold'\]"):
        make_oracle("learned", bundle=FakeBundle(), treshold=0.4)


def test_dyn_scale_is_the_search_configs_and_weighs_the_edge_cost(optimizer):
    """d_dyn = dyn_scale x objective, dyn_scale from conf/planner/search.yaml unless given; each
    child's edge cost is eq. (6): d + w_s + w_dyn dyn_scale d_dyn."""
    from planner.conf import defaults
    from planner.search.ana_star import SearchContext

    env = flat_env()
    tm = TransitionModel.from_config(env, ROBOT, "paper38")
    oracle = make_oracle("optimizer", optimizer=optimizer)
    planner = ContactPlanner(env, ROBOT, tm, oracle, PlannerParams())
    assert planner.dyn_scale == defaults("planner/search.yaml")["dyn_scale"] == 2.0
    fixed = ContactPlanner(env, ROBOT, tm, oracle, PlannerParams(dyn_scale=7.0))
    assert fixed.dyn_scale == 7.0
    start = fixed.start()
    ctx = SearchContext(g_of=lambda key: np.inf, G=np.inf, deadline=np.inf)
    children = fixed.successors(start, ctx)[:3]
    assert children
    p = fixed.params
    for child, cost in children:
        d = np.linalg.norm(child.stance.mean_position()[:2] - start.stance.mean_position()[:2])
        assert cost == pytest.approx(d + p.w_s + p.w_dyn * 7.0 * child.d_dyn)
    with pytest.raises(ConfigError, match=r"planner\.dyn_scale must be >= 0"):
        PlannerParams.from_config({"dyn_scale": -1})


def test_expansion_budget_stops_the_search_and_is_validated():
    env = make_scene("rubble_field", seed=1)
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    params = PlannerParams.from_config({"time_limit": 60.0, "max_expansions": 5, "epsilon": 0.5})
    res = ContactPlanner(env, ROBOT, tm, make_oracle("quasi_static", robot=ROBOT), params).search()
    assert res.expansions == 5 and res.elapsed_s < 60.0
    for bad in (0, -3, 2.5, True):
        with pytest.raises(ConfigError, match=r"planner\.max_expansions must be a positive"):
            PlannerParams.from_config({"max_expansions": bad})


def test_reported_plan_is_the_cheapest_confirmed_of_the_latest_feasible_ones(optimizer):
    env = flat_env(goal_x=1.0)
    oracle = make_oracle("quasi_static", robot=ROBOT)
    tm = TransitionModel.from_config(env, ROBOT, "paper60")
    search = ContactPlanner(
        env, ROBOT, tm, oracle, PlannerParams(time_limit=300.0, max_expansions=400), seed=0
    ).search()
    n = len(search.solutions)
    assert n >= 3, f"the test needs several improving solutions, got {n}"
    cache: dict = {}
    for best_of in (1, 2, n):
        params = PlannerParams(time_limit=300.0, confirm_best_of=best_of)
        planner = ContactPlanner(env, ROBOT, tm, oracle, params, optimizer, seed=0)
        res = planner.optimize(search, cache)
        # recompute: from the latest back, the first feasible opens a window of best_of solutions
        first = next(i for i in range(n - 1, -1, -1) if cache[i][0].feasible)
        window = [i for i in range(first, max(first - best_of, -1), -1)]
        feasible = [i for i in window if cache[i][0].feasible]
        assert res.chosen == min(feasible, key=lambda i: cache[i][0].objective)
        assert res.tested_sequences == (n - 1 - first) + len(window)
        assert res.sequence is cache[res.chosen][0]
    with pytest.raises(ConfigError, match="confirm_best_of"):
        PlannerParams.from_config({"confirm_best_of": 0})


def test_the_confirmation_window_of_a_replay_ends_where_its_records_end():
    from planner.confirmation import cheapest_confirmed

    # latest first: 5 infeasible, 4 feasible (opens a window of 2), 3 cheaper, 2 cheapest
    out = {5: (False, 1.0), 4: (True, 9.0), 3: (True, 7.0), 2: (True, 1.0)}
    assert cheapest_confirmed([5, 4, 3, 2], out.get, 2) == (3, [5, 4, 3])
    assert cheapest_confirmed([5, 4, 3, 2], out.get, 5) == (2, [5, 4, 3, 2])  # 1 is not recorded
    assert cheapest_confirmed([5], out.get, 1) == (None, [5])
