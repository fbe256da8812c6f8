"""studies/planner_states.py: the classifier's skill on the planner's own queries, per scene.

The per-scene figures of the script's JSON line are recounted by hand from the labelled queries
it saved (real planning runs, real optimizer solves, the bundled default model)."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from planner.bundle import DEFAULT_THRESHOLD, load_bundle
from planner.errors import ConfigError, UnknownChoiceError
from planner.transitions.categories import FEATURE_DIMS
from studies.queries import build_env, env_config, held_out_seeds, load_queries, trained_scenes
from studies.query_scores import classifier_row, paired_differences, score
from tests.conftest import ROOT

MODEL = ROOT / "models" / "zoo" / "cdyn-v4-resmlp"
#: infeasible queries (the slope) beside mostly feasible ones (rubble): the per-scene rows meet
#: the n/a cases, the pooled row has both classes in unequal counts (with equal ones, balanced
#: accuracy and accuracy can coincide)
SCENES = ["steep_slope", "rubble_field", "rubble_corridor"]


def run_script(*args: str) -> tuple[dict, str]:
    """(the script's last line, its JSON object; all it printed)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1"}
    out = subprocess.run(
        [sys.executable, "-m", "studies.planner_states", *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
    )
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1]), out.stdout


def oracle_calls(stdout: str) -> dict[str, int]:
    """{scene: transitions its oracle evaluated} from the planner's progress lines (one seed a
    scene): the oracle's own count, kept apart from the recorded queries."""
    hits = re.findall(r"^(\S+) \(mu [^)]*\) seed \d+: \d+ expansions, (\d+) queries", stdout, re.M)
    return {scene: int(n) for scene, n in hits}


def hand_auc(y: np.ndarray, p: np.ndarray) -> float:
    """P(p_feasible > p_infeasible) + 0.5 P(tie), over every feasible-infeasible pair."""
    d = p[y][:, None] - p[~y][None, :]
    return float((d > 0).mean() + 0.5 * (d == 0).mean())


def recount(y: np.ndarray, p: np.ndarray, t: float) -> dict:
    """The row's figures counted by hand; None where a class is absent."""
    pred = p >= t
    has_f, has_i = bool(y.any()), bool((~y).any())
    rec_f = float((pred & y).sum() / y.sum()) if has_f else None
    rec_i = float((~pred & ~y).sum() / (~y).sum()) if has_i else None
    both = has_f and has_i
    return {
        "labelled": len(y),
        "feasible_rate": float(y.mean()) if len(y) else None,
        "accuracy": float((pred == y).mean()) if len(y) else None,
        "balanced_accuracy": 0.5 * (rec_f + rec_i) if both else None,
        "roc_auc": hand_auc(y, p) if both else None,
        "infeasible_recall": rec_i,
    }


def check_row(row: dict, want: dict) -> None:
    for key, v in want.items():
        if v is None:
            assert row[key] is None, key
        else:
            assert row[key] == pytest.approx(v, abs=1e-12), key
    assert (row["na"] is None) == (want["roc_auc"] is not None)  # n/a with its reason


@pytest.mark.slow
def test_per_scene_metrics_recount_from_saved_queries(tmp_path):
    saved = tmp_path / "q.npz"
    args = ["--model", str(MODEL), "--scene", ",".join(SCENES), "--seeds", "1"]
    out, printed = run_script(
        *args, "--search-s", "0.3", "--per-category", "3", "--save", str(saved)
    )
    bundle = load_bundle(MODEL)
    q = load_queries(saved, SCENES)
    assert q["scenes"].tolist() == SCENES == out["scenes"]
    assert out["scene_mu"] == {s: "0.5" for s in SCENES}  # the paper's friction coefficient
    assert set(out["planner_seeds"]["planned"]).isdisjoint(trained_scenes([bundle]))
    cl = out["classifier"]
    cats = sorted(int(k) for k in cl["pooled"])
    assert cats, "the planner asked nothing"
    # bundle.json's stored thresholds (the default where none), read apart from the code
    stored = json.loads((MODEL / "bundle.json").read_text())["categories"]
    asked = dict.fromkeys(SCENES, 0)
    for k in cats:
        y, t = q[f"feasible{k}"].astype(bool), out["thresholds"][str(k)]
        p = np.asarray(bundle.predict(k, q[f"x{k}"])[0])
        assert t == ((stored[str(k)].get("threshold") or {}).get("value") or DEFAULT_THRESHOLD)
        for s in SCENES:
            r = q[f"scene{k}"] == s
            row = cl["scenes"][s][str(k)]
            assert row["labelled"] == min(3, row["queries"])  # up to --per-category of each
            asked[s] += row["queries"]
            check_row(row, recount(y[r], p[r], t))
        pooled = cl["pooled"][str(k)]
        assert pooled["queries"] == sum(cl["scenes"][s][str(k)]["queries"] for s in SCENES)
        check_row(pooled, recount(y, p, t))
        assert out["planner"][str(k)]["accuracy"] == pytest.approx(np.mean((p >= t) == y))
    calls = oracle_calls(printed)  # every transition evaluated is a query of one category
    assert calls and asked == {s: calls.get(s, 0) for s in SCENES}
    again, _ = run_script(
        "--model", str(MODEL), "--scene", ",".join(SCENES), "--queries", str(saved)
    )
    assert again["classifier"] == cl  # the saved queries carry everything the scores need
    low, _ = run_script("--model", str(MODEL), "--queries", str(saved), "--threshold", "0.05")
    for k in cats:  # --threshold overrides every category's, in the scores too
        row = low["classifier"]["pooled"][str(k)]
        assert low["thresholds"][str(k)] == 0.05 == row["threshold"]
        p = np.asarray(bundle.predict(k, q[f"x{k}"])[0])
        check_row(row, recount(q[f"feasible{k}"].astype(bool), p, 0.05))


def test_query_file_without_scene_names(tmp_path):
    """A file without scene names: read as planned on the one --scene,
    an error naming the file and field with several; a missing field is named."""
    old = {
        "x0": np.zeros((2, 3)),
        "feasible0": np.array([True, False]),
        "com0": np.zeros((2, 3)),
        "com_vel0": np.zeros((2, 3)),
        "queries0": np.array(7),
        "seed0": np.array([0, 1]),
    }
    path = tmp_path / "old.npz"
    np.savez(path, **old)
    q = load_queries(path, ["tilted_random"])
    assert q["scene0"].tolist() == ["tilted_random"] * 2
    assert q["scene_queries0"].tolist() == [7] and q["scenes"].tolist() == ["tilted_random"]
    with pytest.raises(ConfigError, match=r"old\.npz: field scene0 missing"):
        load_queries(path, ["tilted_random", "steep_slope"])
    np.savez(path, **{k: v for k, v in old.items() if k != "feasible0"})
    with pytest.raises(ConfigError, match=r"old\.npz: field feasible0 missing"):
        load_queries(path, ["tilted_random"])


def test_scenes_are_conf_env_names_on_held_out_seeds():
    bundle = load_bundle(MODEL)
    trained = trained_scenes([bundle])
    split = bundle.meta["categories"]["0"]["split"]
    assert set(split["train_scenes"]) | set(split["val_scenes"]) <= trained
    first = min(trained)
    seeds, skipped = held_out_seeds(3, first - 1, trained)
    assert skipped[0] == first and len(seeds) == 3 and set(seeds).isdisjoint(trained)
    assert held_out_seeds(3, 10, {11, 13, 99}) == ([10, 12, 14], [11, 13])  # counted by hand
    env = build_env(env_config("steep_slope"), 0)
    assert {s.mu for s in env.surfaces} == {0.5}  # conf/env/steep_slope.yaml's mu
    v4 = env_config("tilted_random_v4")  # its defaults list merged: tilted_random, widened
    assert v4["name"] == "tilted_random" and v4["max_tilt_deg"] == 35.0
    with pytest.raises(UnknownChoiceError, match="tilted_random_v4"):
        env_config("no_such_scene")


def test_classifier_row_by_hand():
    """Two feasible, three infeasible rows at threshold 0.5: counted by hand."""
    y = np.array([True, True, False, False, False])
    row = classifier_row(y, np.array([0.9, 0.4, 0.6, 0.2, 0.1]), 0.5)
    assert row["labelled"] == 5 and row["na"] is None
    assert row["feasible_rate"] == pytest.approx(2 / 5)
    assert row["accuracy"] == pytest.approx(3 / 5)  # rows 0, 3, 4 right
    assert row["balanced_accuracy"] == pytest.approx((1 / 2 + 2 / 3) / 2)
    assert row["roc_auc"] == pytest.approx(5 / 6)  # 0.4 is below 0.6 only: 5 of 6 pairs
    assert row["infeasible_recall"] == pytest.approx(2 / 3)
    one = classifier_row(np.array([False, False]), np.array([0.7, 0.1]), 0.5)
    assert (one["feasible_rate"], one["accuracy"], one["infeasible_recall"]) == (0.0, 0.5, 0.5)
    assert one["balanced_accuracy"] is None and one["roc_auc"] is None
    assert one["na"] == "no feasible rows"
    none = classifier_row(np.array([], dtype=bool), np.array([]), 0.5)
    assert none["labelled"] == 0 and none["accuracy"] is None and none["na"] == "no rows"


def test_score_and_paired_differences_by_hand():
    """Labels set at known offsets from the bundle's own predictions: the MAEs are those offsets'
    mean absolute values [mm], [mm/s]; an infeasible query adds no error."""
    bundle = load_bundle(MODEL)
    x = np.zeros((2, FEATURE_DIMS[0]))
    x[:, -3:] = [[0.3, 0.4, 0.0], [0.0, 0.0, 0.1]]  # initial CoM velocity [m/s]: speeds 0.5, 0.1
    prob, _, com, vel = bundle.predict(0, x)
    com_label = com + np.array([[0.001, -0.002, 0.003], [np.nan] * 3])  # [m]
    vel_label = vel + np.array([[0.0, 0.0, -0.012], [np.nan] * 3])  # [m/s]
    labelled = {
        "x0": x,
        "feasible0": np.array([True, False]),
        "com0": com_label,
        "com_vel0": vel_label,
        "queries0": np.array(9),
    }
    r = score(bundle, labelled, {0: 0.5})[0]
    assert (r["queries"], r["labelled"], r["optimizer_feasible"]) == (9, 2, 0.5)
    assert r["mae_com_mm"] == pytest.approx(2.0) and r["mae_vel_mm_s"] == pytest.approx(4.0)
    assert r["_vel_err"] == pytest.approx([4.0])
    assert r["accuracy"] == np.mean((np.asarray(prob) >= 0.5) == [True, False])
    assert r["speed0_median"] == pytest.approx(0.3)  # median of 0.5 and 0.1
    assert r["speed_final_median"] == pytest.approx(np.linalg.norm(vel_label[0]))
    # paired: the second model's per-query errors minus the first's, on one scene (seed 4)
    scores = {
        "a": {0: {"_vel_err": np.array([1.0, 3.0])}},
        "b": {0: {"_vel_err": np.array([2.0, 7.0])}},
    }
    where = {"scene0": np.array(["s", "s", "s"]), "feasible0": np.array([True, True, False])}
    paired = paired_differences(scores, {**where, "seed0": np.array([4, 4, 4])}, "a")
    assert paired == {"b": {0: {"mean": 2.5, "lo": 2.5, "hi": 2.5, "scenes": 1}}}
    assert paired_differences(scores, where, "a") == {"b": {}}  # saved without scene seeds
