"""Ensemble bundles (models/ensemble.py): the planner's bundle averages the members' networks,
its spread is theirs, thresholds are chosen on the averaged probability, and members that
cannot form one ensemble are refused with the file and field named."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from models.data import load_category
from models.ensemble import EnsembleError, build_ensemble, make_ensemble
from models.export import calibrate_thresholds
from models.metrics import ThresholdRule
from planner.bundle import load_bundle
from planner.oracles.learned import LearnedOracle
from tests.conftest import ROOT, subprocess_env
from tests.thresholds import check_threshold

DEFAULT = ROOT / "models" / "zoo" / "cdyn-v4-resmlp"
HELDOUT = ROOT / "datasets" / "v4-heldout"


@pytest.fixture(scope="module")
def members(tmp_path_factory):
    """The default bundle and a copy whose last linear layer of every network is scaled by
    1.05 (another member with other outputs, same features and scenes)."""
    tmp = tmp_path_factory.mktemp("members")
    a, b = tmp / "a", tmp / "b"
    shutil.copytree(DEFAULT, a)
    shutil.copytree(DEFAULT, b)
    meta = json.loads((b / "bundle.json").read_text())
    meta["name"] = "scaled"
    for c in meta["categories"].values():
        for kind in ("classifier", "regressor"):
            spec = c[kind]
            last = [op for op in spec["layers"] if op["op"] == "linear"][-1]
            w = dict(np.load(b / spec["file"]))
            w[last["weight"]] = w[last["weight"]] * 1.05
            np.savez(b / spec["file"], **w)
    (b / "bundle.json").write_text(json.dumps(meta))
    return a, b


def test_the_ensemble_is_the_members_mean_and_its_spread_their_std(members, tmp_path):
    a, b = members
    out = build_ensemble([a, b], "ens", tmp_path / "ens")
    ens, ma, mb = load_bundle(out), load_bundle(a), load_bundle(b)
    assert ens.categories == ma.categories and len(ens.members(3, "regressor")) == 2
    LearnedOracle(ens)  # the planner takes it: features and input sizes of every member
    rng = np.random.default_rng(0)
    for k in (0, 3, 9):
        data = load_category(HELDOUT, k)
        X = data.x[rng.choice(len(data.x), 64, replace=False)]
        pa, pb, pe = ma.predict(k, X), mb.predict(k, X), ens.predict(k, X)
        spread = ens.spread(k, X)
        assert np.abs(pa[2] - pb[2]).max() > 1e-4  # the members differ
        for ya, yb, ye, s in zip(pa, pb, pe, spread, strict=True):
            np.testing.assert_allclose(ye, (ya + yb) / 2, rtol=1e-6, atol=1e-9)
            np.testing.assert_allclose(s, np.abs(ya - yb) / 2, rtol=1e-5, atol=1e-9)
        assert all(np.all(s == 0) for s in ma.spread(k, X))  # one network: no spread


def test_thresholds_are_chosen_on_the_averaged_probability(members, tmp_path):
    a, b = members
    res = make_ensemble([a, b], "ens", tmp_path / "ens", HELDOUT, None)
    assert res["thresholds"] == {}
    assert set(res["metrics"]) >= {"mean_test_roc_auc", "max_test_mae_com_vel_mm_s"}
    rule = ThresholdRule()
    chosen = calibrate_thresholds(res["bundle"], HELDOUT, rule)
    ens = load_bundle(res["bundle"])
    resolved = 0
    for k, entry in chosen.items():
        data = load_category(HELDOUT, int(k))
        val = np.isin(data.scene, ens.meta["categories"][k]["split"]["val_scenes"])
        # on the members' averaged probability, recomputed by brute force
        check_threshold(entry, data.feasible[val], ens.predict(int(k), data.x[val])[0], rule)
        assert ens.threshold(int(k)) == entry["value"]
        resolved += entry["chosen"]
    assert resolved >= 4
    # a dearer infeasible pass moves every resolved threshold up, never below the floor
    dear = calibrate_thresholds(res["bundle"], HELDOUT, ThresholdRule(cost_ratio=5.0))
    assert all(dear[k]["value"] >= chosen[k]["value"] for k in chosen if chosen[k]["chosen"])
    assert any(dear[k]["value"] > chosen[k]["value"] for k in chosen if chosen[k]["chosen"])


def test_members_that_differ_are_refused_naming_the_file_and_field(members, tmp_path):
    a, b = members
    c = tmp_path / "c"
    shutil.copytree(b, c)
    meta = json.loads((c / "bundle.json").read_text())
    meta["categories"]["4"]["split"]["val_scenes"] = meta["categories"]["4"]["split"]["val_scenes"][
        1:
    ]
    (c / "bundle.json").write_text(json.dumps(meta))
    with pytest.raises(EnsembleError, match=r"c/bundle.json: categories.4.split differs"):
        build_ensemble([a, c], "ens", tmp_path / "x")
    with pytest.raises(EnsembleError, match="at least two member bundles, got 1"):
        build_ensemble([a], "ens", tmp_path / "x")
    ens = build_ensemble([a, b], "ens", tmp_path / "ens")
    with pytest.raises(EnsembleError, match="is an ensemble itself"):
        build_ensemble([ens, a], "ens2", tmp_path / "y")
    assert not (tmp_path / "x").exists()  # nothing written for a refused ensemble


def test_the_entry_point_writes_and_registers_the_ensemble(members, tmp_path):
    import subprocess
    import sys

    from mlflow import MlflowClient

    a, b = members
    uri = f"sqlite:///{tmp_path}/mlflow.db"
    res = subprocess.run(
        [
            sys.executable,
            str(ROOT / "models" / "ensemble.py"),
            "name=cdyn-test-ensemble",
            f"members=[{a},{b}]",
            f"out={tmp_path / 'ens'}",
            f"data={HELDOUT}",
            "~threshold",  # HELDOUT is not the members' build
            f"mlflow.tracking_uri={uri}",
            f"mlflow.artifact_root={tmp_path}/mlartifacts",
        ],
        cwd=tmp_path,
        env=subprocess_env(),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-2000:]
    assert "ensemble cdyn-test-ensemble of 2 members" in res.stdout
    assert "registered as cdyn-test-ensemble version 1" in res.stdout
    mv = MlflowClient(tracking_uri=uri).get_model_version_by_alias("cdyn-test-ensemble", "champion")
    assert int(mv.version) == 1
    assert len(load_bundle(tmp_path / "ens").members(0, "classifier")) == 2


def test_an_undefined_category_metric_is_left_out_of_the_summary():
    # category 9's test split can hold no infeasible row: its balanced accuracy and ROC-AUC are
    # NaN, and min() over a list holding NaN depends on the list's order
    from models.export import summarize

    per_cat = {
        "0": {"test_balanced_accuracy": 0.9, "test_mae_com_mm": 4.0},
        "9": {"test_balanced_accuracy": float("nan"), "test_mae_com_mm": 8.0},
        "1": {"test_balanced_accuracy": 0.7, "test_mae_com_mm": 5.0},
    }
    s = summarize(per_cat)
    assert s["mean_test_balanced_accuracy"] == pytest.approx(0.8)
    assert s["min_test_balanced_accuracy"] == 0.7
    assert s["max_test_mae_com_mm"] == 8.0 and s["mean_test_mae_com_mm"] == pytest.approx(17 / 3)
    assert summarize({"9": {"test_roc_auc": float("nan")}}) == {}
