"""benchmarks/planner_states.py: the classifier's skill on the planner's own queries, per scene.

The per-scene figures of the script's JSON line are recounted by hand from the labelled queries
it saved (real planning runs, real optimizer solves, the bundled default model)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from planner.bundle import load_bundle
from planner.errors import ConfigError, UnknownChoiceError
from planner.experiments.queries import (
    build_env,
    env_config,
    held_out_seeds,
    load_queries,
    trained_scenes,
)
from tests.conftest import ROOT

MODEL = ROOT / "models" / "zoo" / "cdyn-mlp3x256"
#: all-infeasible queries (the slope) beside mostly feasible ones (rubble) in the tiny runs so
#: far: the per-scene rows meet the n/a cases, the pooled row has both classes in unequal counts
#: (with equal ones, balanced accuracy and accuracy can coincide)
SCENES = ["steep_slope", "rubble_field", "rubble_corridor"]


def run_script(*args: str) -> dict:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1"}
    out = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "planner_states.py"), *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
    )
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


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
    out = run_script(*args, "--search-s", "0.3", "--per-category", "3", "--save", str(saved))
    bundle = load_bundle(MODEL)
    q = load_queries(saved, SCENES)
    assert q["scenes"].tolist() == SCENES == out["scenes"]
    assert out["scene_mu"] == {s: "0.5" for s in SCENES}  # the paper's friction coefficient
    assert set(out["planner_seeds"]["planned"]).isdisjoint(trained_scenes([bundle]))
    cl = out["classifier"]
    cats = sorted(int(k) for k in cl["pooled"])
    assert cats, "the planner asked nothing"
    for k in cats:
        y, t = q[f"feasible{k}"].astype(bool), out["thresholds"][str(k)]
        p = np.asarray(bundle.predict(k, q[f"x{k}"])[0])
        assert t == bundle.threshold(k)
        for i, s in enumerate(SCENES):
            r = q[f"scene{k}"] == s
            row = cl["scenes"][s][str(k)]
            assert row["labelled"] == int(r.sum()) <= 3
            assert row["queries"] == int(q[f"scene_queries{k}"][i]) >= row["labelled"]
            check_row(row, recount(y[r], p[r], t))
        check_row(cl["pooled"][str(k)], recount(y, p, t))
        assert out["planner"][str(k)]["accuracy"] == pytest.approx(np.mean((p >= t) == y))
    again = run_script("--model", str(MODEL), "--scene", ",".join(SCENES), "--queries", str(saved))
    assert again["classifier"] == cl  # the saved queries carry everything the scores need


def test_query_file_without_scene_names(tmp_path):
    """A file saved before queries kept their scene name: read as planned on the one --scene,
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
    assert skipped == [first] and first not in seeds and len(seeds) == 3
    env = build_env(env_config("steep_slope"), 0)
    assert {s.mu for s in env.surfaces} == {0.5}  # conf/env/steep_slope.yaml's mu
    v4 = env_config("tilted_random_v4")  # its defaults list merged: tilted_random, widened
    assert v4["name"] == "tilted_random" and v4["max_tilt_deg"] == 35.0
    with pytest.raises(UnknownChoiceError, match="tilted_random_v4"):
        env_config("no_such_scene")
