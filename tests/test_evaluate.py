"""planner/evaluate.py and planner/experiments: records, resume, workers, honest aggregates."""

from __future__ import annotations

import json
import shutil
import sys

import numpy as np
import pytest
from hydra import compose, initialize_config_dir

from planner.errors import ConfigError, DyncontactError
from planner.evaluate import run
from planner.experiments import aggregate as agg
from planner.experiments import fig7, fig8
from planner.experiments.fig10 import huber_fit
from planner.experiments.records import load_records, read_record, record_path
from tests.conftest import CONF

#: fields that differ between two runs of the same trial (wall clocks, provenance)
TIMING = {
    "setup_s",
    "first_solution_s",
    "first_confirmed_s",
    "search_s",
    "dynamics_s",
    "wall_s",
    "started_at",
    "code_version",
}


def evaluate_config(*overrides: str):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose("evaluate", overrides=list(overrides))


def smoke(out_root, *overrides: str) -> dict:
    return run(evaluate_config("experiment=smoke", f"out_root={out_root}", *overrides), print)


@pytest.fixture(scope="module")
def smoke_run(tmp_path_factory):
    root = tmp_path_factory.mktemp("results")
    return root, smoke(root)


def untimed(rec: dict) -> dict:
    out = {k: v for k, v in rec.items() if k not in TIMING}
    out["solutions"] = [{k: v for k, v in s.items() if k != "found_at_s"} for s in rec["solutions"]]
    out["confirmations"] = [
        {k: v for k, v in c.items() if k != "wall_s"} for c in rec["confirmations"]
    ]
    return out


def test_smoke_writes_records_table_and_plots(smoke_run):
    root, out = smoke_run
    folder = root / "smoke"
    assert out["ran"] == 4 and out["skipped"] == 0
    recs = load_records(folder)
    assert sorted(r["name"] for r in recs) == sorted(
        f"rubble_field-s00{s}-{p}" for p in ("learned", "quasi_static") for s in (0, 1)
    )
    for name in ("table.md", "table.csv"):
        assert "rubble_field" in (folder / name).read_text()
    for png in ("first_confirmed.png", "ratio_to_paper.png"):
        assert (folder / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rec = recs[0]
    assert rec["config"]["planner"]["w_s"] == 3.0 and rec["config"]["seed"] == rec["seed"]
    assert rec["config"]["planner"]["max_expansions"] == 40 and rec["machine"]["cores"] >= 1


def test_first_confirmed_time_is_search_time_plus_every_confirmation(smoke_run):
    """Recomputed from the record: found_at of the accepted solution + the wall of each
    confirmation in the order found up to it; the paper order's count matches its walls."""
    confirmed = 0
    for rec in load_records(smoke_run[0] / "smoke"):
        walls = {c["index"]: c for c in rec["confirmations"]}
        assert len(walls) == len(rec["confirmations"])  # no sequence solved twice
        i = rec["first_confirmed_index"]
        if i is None:  # a failure: no time, and no confirmation accepted any solution
            assert rec["first_confirmed_s"] is None
            assert not any(c["feasible"] for c in rec["confirmations"])
            continue
        confirmed += 1
        assert walls[i]["feasible"]
        assert all(not walls[j]["feasible"] for j in range(i))
        expect = rec["solutions"][i]["found_at_s"] + sum(walls[j]["wall_s"] for j in range(i + 1))
        assert rec["first_confirmed_s"] == pytest.approx(expect, rel=1e-9)
        latest = range(len(rec["solutions"]) - 1, -1, -1)[: rec["tested_sequences"]]
        assert rec["dynamics_s"] == pytest.approx(sum(walls[j]["wall_s"] for j in latest))
        # reported: from the latest back to the first feasible, then confirm_best_of - 1 more;
        # the cheapest feasible of them
        ok = [j for j in latest if walls[j]["feasible"]]
        best_of = rec["config"]["planner"]["confirm_best_of"]
        n_sol = len(rec["solutions"])
        assert rec["tested_sequences"] == min(list(latest).index(ok[0]) + best_of, n_sol)
        assert rec["chosen_index"] == min(ok, key=lambda j: walls[j]["objective"])
        assert rec["actual_objective"] == pytest.approx(walls[rec["chosen_index"]]["objective"])
        assert rec["actual_objective"] == rec["metrics"]["objective"]
        if rec["planner"] == "learned":
            assert rec["predicted_objective_sum"] > 0
        else:
            assert rec["predicted_objective_sum"] == 0
    assert confirmed >= 2  # both learned trials confirm within 40 expansions


def test_rerun_resumes_and_a_partial_record_is_rerun(smoke_run, tmp_path):
    shutil.copytree(smoke_run[0], tmp_path, dirs_exist_ok=True)
    folder = tmp_path / "smoke"
    before = {p.name: p.stat().st_mtime_ns for p in (folder / "trials").glob("*.json")}
    out = smoke(tmp_path)
    assert (out["ran"], out["skipped"]) == (0, 4)
    victim = record_path(folder, "rubble_field-s001-learned")
    victim.write_text(victim.read_text()[:200])  # a run killed while writing without atomic
    assert read_record(victim) is None
    out = smoke(tmp_path)
    assert (out["ran"], out["skipped"]) == (1, 3)
    after = {p.name: p.stat().st_mtime_ns for p in (folder / "trials").glob("*.json")}
    assert {k for k in before if before[k] != after[k]} == {victim.name}
    assert read_record(victim)["complete"] is True


def test_a_record_of_another_config_is_not_resumed(smoke_run, tmp_path):
    shutil.copytree(smoke_run[0], tmp_path, dirs_exist_ok=True)
    with pytest.raises(ConfigError, match=r"rubble_field-s000-.*recorded with another config"):
        smoke(tmp_path, "max_expansions=41")


@pytest.mark.slow
def test_two_workers_give_the_records_of_one(smoke_run, tmp_path):
    out = smoke(tmp_path, "workers=2")
    assert out["ran"] == 4
    one = {r["name"]: untimed(r) for r in load_records(smoke_run[0] / "smoke")}
    two = {r["name"]: untimed(r) for r in load_records(tmp_path / "smoke")}
    assert one == two


def test_fig10_reads_the_source_records(smoke_run, tmp_path):
    shutil.copytree(smoke_run[0], tmp_path, dirs_exist_ok=True)
    out = run(evaluate_config("experiment=fig10", f"out_root={tmp_path}", "source=smoke"))
    assert out["ran"] == 0 and "| rubble_field | 2 |" in out["table"]
    assert (tmp_path / "fig10" / "predicted_vs_actual.png").stat().st_size > 0
    with pytest.raises(ConfigError, match="run experiment=nothing first"):
        run(evaluate_config("experiment=fig10", f"out_root={tmp_path}", "source=nothing"))


def test_fig7_search_arms_and_a_clear_error_without_planner_mip(tmp_path):
    cfg = evaluate_config(
        "experiment=fig7", f"out_root={tmp_path}", "seeds=1", "max_expansions=30", "time_limit=20"
    )
    cfg.arms = ["learned", "quasi_static"]
    out = run(cfg)
    assert out["ran"] == 2 and "| learned | 1/1 | 0 |" in out["table"]
    assert "0.098 ± 0.037" in out["table"]


def test_fig7_mip_arm_is_confirmed_and_capped(tmp_path, monkeypatch):
    cfg = evaluate_config(
        "experiment=fig7", f"out_root={tmp_path}", "seeds=1", "time_limit=20", "arms=[mip]"
    )
    cfg.mip_contacts = [12]
    out = run(cfg)
    (rec,) = out["records"]
    assert rec["planner"] == "mip" and rec["contacts"] == 12
    assert len(rec["confirmations"]) == int(rec["planning_success"])
    if rec["confirmed"]:  # the time is the MIP call's plus the confirmation's wall
        wall = rec["confirmations"][0]["wall_s"]
        assert rec["first_confirmed_s"] == pytest.approx(rec["search_s"] + wall)
    if rec["planning_success"]:  # SCIP's first incumbent, within the MIP call's wall
        assert 0 < rec["mip"]["build_s"] <= rec["first_incumbent_s"] <= rec["search_s"]
    # the time to the gap is the reported solve's, kept only when SCIP stopped at the gap
    reached = rec["planning_success"] and rec["mip"]["status"] in ("gaplimit", "optimal")
    assert rec["gap_reached_s"] == (rec["mip"]["solve_s"] if reached else None)
    # a sequence confirmed after the cap is a failure in the table, not a late success
    late = {**rec, "confirmed": True, "first_confirmed_s": 25.0}
    (row,) = fig7.rows([late], cfg)
    assert row["confirmed"] == "0/1" and row["gave_up"] == 1 and row["median"] == 20.0
    # without planner.mip the arm stops before any trial with an error naming it
    monkeypatch.setitem(sys.modules, "planner.mip", None)
    with pytest.raises(DyncontactError, match=r"planner\.mip"):
        run(evaluate_config("experiment=fig7", f"out_root={tmp_path / 'x'}", "arms=[mip]"))


def record(t, planned=True, feasible=True, **kw):
    return {
        "planning_success": planned,
        "dynamics_success": feasible,
        "confirmed": t is not None,
        "first_confirmed_s": t,
        "first_solution_s": None if not planned else 0.1,
        "tested_sequences": 1,
        "actual_objective": 100.0 if feasible else None,
        "uses_palms": False,
        "contacts": 12,
        "n_intervals": kw.pop("n", 10),
        "metrics": kw.pop("metrics", {}),
        **kw,
    }


def test_failures_count_as_the_budget_in_medians():
    recs = [record(1.0), record(None, feasible=False), record(3.0), record(None, False, False)]
    recs.append(record(2.0))
    times = [r["first_confirmed_s"] for r in recs]
    assert agg.median_with_budget(times, 30.0) == 3.0  # successes alone would give 2.0
    assert agg.percentile_with_budget(times, 30.0, 90) == 30.0
    row = fig8.summarize(recs, 30.0)
    assert row["planning"] == "4/5" and row["dynamics"] == "3/4" and row["confirmed"] == "3/5"
    assert row["first_confirmed_med"] == 3.0 and row["first_solution_med"] == pytest.approx(0.1)
    assert agg.mean_std(times) == (2.0, 1.0, 3)


def test_motion_metrics_are_means_over_all_time_steps():
    recs = [
        record(1.0, n=10, metrics={"lin_mom": 1.0}),
        record(1.0, n=30, metrics={"lin_mom": 5.0}),
    ]
    recs.append(record(None, feasible=False, n=100, metrics={"lin_mom": 99.0}))
    assert agg.step_weighted_mean(recs, "lin_mom") == pytest.approx((10 + 150) / 40)


def test_huber_fit_ignores_outliers_least_squares_does_not():
    rng = np.random.default_rng(0)
    x = np.linspace(0.0, 100.0, 40)
    y = 2.0 * x + 5.0 + rng.normal(0.0, 1.0, x.size)
    y[::8] += 400.0  # 5 gross outliers
    slope, intercept = huber_fit(x, y)
    assert slope == pytest.approx(2.0, abs=0.1) and intercept == pytest.approx(5.0, abs=3.0)
    assert abs(np.polyfit(x, y, 1)[1] - 5.0) > 20.0


def test_paper_rows_are_the_papers_fig8(tmp_path):
    cfg = evaluate_config("experiment=fig8", f"out_root={tmp_path}")
    row = fig8.paper_row(cfg, "rubble_corridor", "learned")
    assert row["dynamics"] == "49/50" and row["objective"] == 2392.5
    assert row["cop_clearance"] == 0.0173
    assert json.dumps(fig8.paper_row(cfg, "rubble_field", "quasi_static")).count(",") == 12
