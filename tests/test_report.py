"""Classifier scores the base rate cannot meet, thresholds chosen on validation scenes and
stored in the bundle, the paired scene-bootstrap comparison and the zoo leaderboard: numpy
metrics against hand-computed values, and the published bundle on the fixture rows
(tests/data/v4)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import warnings

import numpy as np
import pytest
import yaml
from hydra import compose, initialize_config_dir

from models.bootstrap import paired_interval, weighted_balanced_accuracy, weighted_roc_auc
from models.data import load_category
from models.metrics import (
    ThresholdRule,
    choose_threshold,
    classifier_metrics,
    missing_class,
    roc_auc,
)
from planner.bundle import BundleError, load_bundle
from planner.errors import ConfigError
from tests.conftest import CONF, ROOT
from tests.thresholds import check_threshold

#: the published default bundle, which :func:`bundled` copies without its stored thresholds
PUBLISHED = ROOT / "models" / "zoo" / "cdyn-v4-resmlp"
DATA = ROOT / "tests" / "data" / "v4"
#: a rule the fixture's few infeasible validation rows can resolve
RULE = ThresholdRule(min_feasible_passed=0.5, min_infeasible=2)


def test_classifier_scores_by_hand():
    # 6 feasible, 4 infeasible; predicted feasible at p >= 0.5
    y = np.array([1, 1, 1, 1, 1, 1, 0, 0, 0, 0], dtype=bool)
    p = np.array([0.9, 0.8, 0.7, 0.6, 0.4, 0.3, 0.8, 0.2, 0.1, 0.45])
    m = classifier_metrics(y, p)
    assert (m["tp"], m["fn"], m["fp"], m["tn"]) == (4, 2, 1, 3)
    assert m["accuracy"] == pytest.approx(7 / 10) and m["feasible_fraction"] == 0.6
    assert m["balanced_accuracy"] == pytest.approx(0.5 * (4 / 6 + 3 / 4))
    assert m["infeasible_precision"] == pytest.approx(3 / 5)  # 3 of 5 rejected are infeasible
    assert m["infeasible_recall"] == pytest.approx(3 / 4)  # 3 of 4 infeasible rejected
    assert m["brier"] == pytest.approx(np.mean((p - y) ** 2))
    # the base rate's classifier: always feasible scores the base rate, balanced accuracy 0.5
    const = classifier_metrics(y, np.ones(10))
    assert const["accuracy"] == 0.6 and const["balanced_accuracy"] == 0.5
    assert const["infeasible_recall"] == 0.0 and np.isnan(const["infeasible_precision"])
    # a threshold moves the predictions
    assert classifier_metrics(y, p, threshold=0.85)["tp"] == 1


def test_roc_auc_ties_and_one_class_splits():
    # feasible {0.5, 0.8}, infeasible {0.5, 0.2}: pairs 0.5-0.5 tie (1/2), three ordered
    y = np.array([1, 0, 1, 0], dtype=bool)
    p = np.array([0.5, 0.5, 0.8, 0.2])
    assert roc_auc(y, p) == pytest.approx(3.5 / 4)
    assert roc_auc(y, np.full(4, 0.3)) == 0.5  # all tied
    assert roc_auc(y, 1 - p) == pytest.approx(0.5 / 4)
    one = np.ones(3, dtype=bool)
    m = classifier_metrics(one, np.array([0.9, 0.2, 0.6]))
    assert np.isnan(m["roc_auc"]) and np.isnan(m["balanced_accuracy"])
    assert missing_class(one) == "no infeasible rows" and missing_class(~one) == "no feasible rows"
    assert missing_class(y) is None and missing_class(np.array([], bool)) == "no rows"


def test_weighted_scores_are_the_scores_of_repeated_rows():
    """A bootstrap weight is a row repeated: the weighted ROC-AUC and balanced accuracy equal
    the plain ones on the rows repeated that often (ties included)."""
    rng = np.random.default_rng(3)
    y = rng.random(60) < 0.7
    p = np.round(rng.random(60), 1)  # many ties
    w = rng.integers(0, 4, size=(5, 60)).astype(float)
    auc = weighted_roc_auc(y, p)(w)
    bal = weighted_balanced_accuracy(y, p >= 0.5)(w)
    for d in range(5):
        rep = np.repeat(np.arange(60), w[d].astype(int))
        assert auc[d] == pytest.approx(roc_auc(y[rep], p[rep]), abs=1e-12)
        want = classifier_metrics(y[rep], p[rep])["balanced_accuracy"]
        assert bal[d] == pytest.approx(want, abs=1e-12)


def test_paired_interval_resamples_scenes():
    rng = np.random.default_rng(0)
    scenes = np.repeat(np.arange(30), 8)
    y = rng.random(240) < 0.6
    p = np.clip(0.4 * y + 0.6 * rng.random(240), 0, 1)
    a = weighted_roc_auc(y, p)
    assert paired_interval(a, a, scenes) == (0.0, 0.0, 0.0)
    # b: the scores of a, made better on every infeasible row; a strictly positive interval
    b = weighted_roc_auc(y, np.where(y, p, 0.5 * p))
    diff, lo, hi = paired_interval(a, b, scenes, draws=500, seed=1)
    assert 0 < lo <= diff <= hi
    assert paired_interval(a, b, scenes, draws=500, seed=1) == (diff, lo, hi)  # seeded


def test_threshold_by_hand_default_and_floor():
    y = np.array([0, 0, 0, 0, 0, 1, 1, 1, 1], dtype=bool)
    p = np.array([0.9, 0.7, 0.4, 0.3, 0.1, 0.95, 0.8, 0.6, 0.5])
    # between 0.4 and 0.5: every feasible row passes, 2 of 5 infeasible; cost 0.4, the least
    t = choose_threshold(y, p, ThresholdRule(min_feasible_passed=0.5, min_infeasible=1))
    assert t["threshold"] == pytest.approx(0.45) and t["chosen"] and t["reason"] is None
    assert t["feasible_passed"] == 1.0 and t["infeasible_rejected"] == pytest.approx(0.6)
    # an infeasible pass costing 3x: 0.75 (cost 0.5 + 3 x 0.2) beats 0.45 (3 x 0.4) ...
    t = choose_threshold(y, p, ThresholdRule(0.5, 1, 3.0, 0.5))
    assert t["threshold"] == pytest.approx(0.75) and t["feasible_passed"] == 0.5
    # ... unless the floor forbids it: at 75 % feasible passed, 0.45 again
    t = choose_threshold(y, p, ThresholdRule(0.75, 1, 3.0, 0.5))
    assert t["threshold"] == pytest.approx(0.45)
    # 5 infeasible rows do not resolve the trade-off at min_infeasible 20: the default, said
    t = choose_threshold(y, p, ThresholdRule(0.5, 20, 1.0, 0.5))
    assert not t["chosen"] and t["threshold"] == 0.5 and "needs at least 20" in t["reason"]
    # a default that passes too few feasible rows is lowered to the highest that passes enough
    t = choose_threshold(y, p, ThresholdRule(0.9, 20, 1.0, 0.7))
    assert t["threshold"] == pytest.approx(0.45) and t["feasible_passed"] == 1.0
    none = choose_threshold(np.ones(4, bool), np.array([0.2, 0.5, 0.7, 0.9]))
    assert not none["chosen"] and none["infeasible_rejected"] is None
    with pytest.raises(ConfigError, match=r"min_feasible_passed must lie in \[0, 1\], got 1.5"):
        ThresholdRule(min_feasible_passed=1.5)
    with pytest.raises(ConfigError, match=r"unknown keys \['rate'\]; valid: \['min_feas"):
        ThresholdRule.from_config({"rate": 0.05})


def test_threshold_is_the_least_cost_one_above_the_floor():
    rng = np.random.default_rng(7)
    for _ in range(30):
        y = rng.random(300) < 0.8
        p = np.round(rng.random(300) * (0.5 + 0.5 * y), 2)
        rule = ThresholdRule(
            float(rng.choice([0.5, 0.9, 0.97])), 20, float(rng.choice([0.3, 1, 3])), 0.5
        )
        check_threshold(choose_threshold(y, p, rule), y, p, rule)


@pytest.fixture(scope="module")
def bundled(tmp_path_factory):
    """The published bundle as published before bundles stored thresholds: every category at
    the default 0.5."""
    folder = tmp_path_factory.mktemp("published") / PUBLISHED.name
    shutil.copytree(PUBLISHED, folder)
    meta = json.loads((folder / "bundle.json").read_text())
    for entry in meta["categories"].values():
        entry.pop("threshold", None)
    (folder / "bundle.json").write_text(json.dumps(meta))
    return folder


@pytest.fixture(scope="module")
def calibrated_once(tmp_path_factory, bundled):
    """A copy of the published bundle whose validation scenes are every fixture scene that is
    not one of its test scenes (the published split holds no infeasible fixture row), with
    thresholds chosen on them. The published folder itself is never written."""
    from models.data import load_category
    from models.export import calibrate_thresholds

    folder = tmp_path_factory.mktemp("bundle") / "calibrated"
    shutil.copytree(bundled, folder)
    meta = json.loads((folder / "bundle.json").read_text())
    for k in (0, 2, 3, 4):
        split = meta["categories"][str(k)]["split"]
        scenes = np.unique(load_category(DATA, k).scene)
        split["val_scenes"] = sorted(set(scenes.tolist()) - set(split["test_scenes"]))
        split["train_scenes"] = sorted(set(split["train_scenes"]) - set(split["val_scenes"]))
    (folder / "bundle.json").write_text(json.dumps(meta))
    return folder, calibrate_thresholds(folder, DATA, RULE)


@pytest.fixture
def calibrated(calibrated_once, tmp_path):
    """A private copy of :func:`calibrated_once` (a test may break it)."""
    folder, chosen = calibrated_once
    shutil.copytree(folder, tmp_path / "calibrated")
    return tmp_path / "calibrated", chosen


def test_calibrated_bundle_stores_thresholds_old_ones_default(calibrated, bundled):
    folder, chosen = calibrated
    old, new = load_bundle(bundled), load_bundle(folder)
    assert all(old.threshold(k) == 0.5 for k in old.categories)  # published without them
    meta = json.loads((folder / "bundle.json").read_text())["categories"]
    for k in range(10):
        th = meta[str(k)]["threshold"]
        assert th == chosen[str(k)] and th["split"] == "val"
        assert new.threshold(k) == th["value"]
        if k in (1, 5, 6, 7, 8, 9):  # no rows of these categories in the fixture
            assert th["value"] == 0.5 and not th["chosen"] and "no shards" in th["reason"]
    # the summary metrics are the planner's: accuracy and balanced accuracy at these thresholds
    # (the categories without test rows keep the runs' own, at 0.5 as trained)
    full = json.loads((folder / "bundle.json").read_text())
    acc = [
        (meta[k]["threshold"].get("test_at_threshold") or {}).get("accuracy", m["test_accuracy"])
        for k, m in full["category_metrics"].items()
    ]
    assert full["metrics"]["min_test_accuracy"] == pytest.approx(min(acc))
    assert full["metrics"]["mean_test_accuracy"] == pytest.approx(np.mean(acc))
    # the fixture's categories hold infeasible validation rows: thresholds chosen on them,
    # recomputed here by brute force
    for k in ("0", "2", "3", "4"):
        th = meta[k]["threshold"]
        data = load_category(DATA, int(k))
        val = np.isin(data.scene, meta[k]["split"]["val_scenes"])
        check_threshold(th, data.feasible[val], new.predict(int(k), data.x[val])[0], RULE)
        # scored on the test scenes at the chosen threshold: the counts are the test rows'
        test = th.get("test_at_threshold")
        data = load_category(DATA, int(k))
        rows = np.isin(data.scene, meta[k]["split"]["test_scenes"])
        assert (test is None) == (not rows.any())
        if test is None:
            continue
        assert test["tp"] + test["fp"] + test["fn"] + test["tn"] == rows.sum()
        assert test["tn"] + test["fp"] == (~data.feasible[rows]).sum()
    bad = json.loads((folder / "bundle.json").read_text())
    bad["categories"]["3"]["threshold"]["value"] = 1.5
    (folder / "bundle.json").write_text(json.dumps(bad))
    with pytest.raises(BundleError, match=r"categories\.3\.threshold\.value must be .* got 1\.5"):
        load_bundle(folder)


def test_learned_oracle_uses_the_bundle_thresholds_unless_set(calibrated, bundled, tmp_path):
    from planner.oracles import LearnedOracle, TransitionBatch, make_oracle
    from planner.robot import Robot
    from planner.scenes import make_scene
    from planner.transitions import TransitionModel
    from planner.transitions.categories import encode_batch

    env = make_scene("steep_slope")
    robot = Robot()
    cands = TransitionModel.from_config(env, robot, "paper60").candidates(env.start)
    com = np.array([0.0, 0.0, 1.0])
    batch = TransitionBatch(env.start, cands.moves, cands.stances, com, np.zeros(3))
    folder = tmp_path / "set"
    shutil.copytree(bundled, folder)
    bundle = load_bundle(folder)
    _, _, groups = encode_batch(batch.stance, batch.moves, batch.com, batch.com_vel)
    prob = {k: bundle.predict(k, X)[0] for k, (_, X) in groups.items()}
    meta = json.loads((folder / "bundle.json").read_text())
    for k, p in prob.items():  # a threshold inside each category's probabilities
        meta["categories"][str(k)]["threshold"] = {"value": float(np.median(p))}
    (folder / "bundle.json").write_text(json.dumps(meta))
    bundle = load_bundle(folder)
    want = np.zeros(len(batch), bool)
    for k, (rows, _) in groups.items():
        want[rows] = prob[k] >= bundle.threshold(k)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no override: no warning
        oracle = make_oracle("learned", bundle=bundle, threshold=None)
    res = oracle.evaluate(batch)
    assert oracle.threshold_source == "bundle"
    np.testing.assert_array_equal(res.feasible, want)
    with pytest.warns(UserWarning, match=r"planner.oracle.threshold=0.5 overrides"):
        fixed = LearnedOracle(bundle, threshold=0.5)
    assert fixed.threshold == 0.5 and fixed.threshold_source == "planner.oracle.threshold"
    every = np.zeros(len(batch), bool)
    for k, (rows, _) in groups.items():
        every[rows] = prob[k] >= 0.5
    np.testing.assert_array_equal(fixed.evaluate(batch).feasible, every)
    assert not np.array_equal(want, every)  # the stored thresholds made a difference
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # an old bundle and 0.5: nothing is overridden
        assert LearnedOracle(load_bundle(bundled), 0.5).threshold == 0.5
    assert LearnedOracle(load_bundle(bundled)).thresholds == dict.fromkeys(range(10), 0.5)
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose("plan", overrides=["planner=learned"])
    assert cfg.planner.oracle.threshold is None  # the bundle's, by default


def report_cfg(tmp_path, *overrides):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose(
            "report",
            overrides=[f"data={DATA}", f"out={tmp_path}/r", "bootstrap.draws=200", *overrides],
        )


def test_report_prints_base_rates_scores_and_calibration(calibrated, tmp_path):
    from models.report import report

    folder, _ = calibrated
    out = report(report_cfg(tmp_path, f"model={folder}", "split=val"))
    assert (tmp_path / "r.calibration.png").stat().st_size > 0
    rows = {r["category"]: r for r in out["rows"]}
    assert sorted(rows) == [0, 2, 3, 4]  # the fixture's validation scenes of the bundle
    stored = json.loads((folder / "bundle.json").read_text())["categories"]
    for k, r in rows.items():
        assert r["threshold"] == stored[str(k)]["threshold"]["value"]  # as bundle.json holds it
        # on the scenes it was chosen on, the stored shares are the report's
        assert r["infeasible_recall"] == pytest.approx(
            stored[str(k)]["threshold"]["infeasible_rejected"]
        )
        # balanced accuracy recounted: the mean of the two classes' recalls at the threshold
        y, passed = r["_clf"]["y"], r["_clf"]["p"] >= r["threshold"]
        if y.all() or not y.any():
            assert np.isnan(r["balanced_accuracy"]) and r["roc_auc_note"]
        else:
            bal = 0.5 * (passed[y].mean() + (~passed[~y]).mean())
            assert r["balanced_accuracy"] == pytest.approx(bal, abs=1e-12)
    text = out["text"]
    assert "| cat | rows | feasible base rate | accuracy | balanced accuracy | ROC-AUC |" in text
    acc = f"{rows[2]['accuracy']:.1%}"
    printed = [ln for ln in text.splitlines() if ln.startswith("| 2 |") and acc in ln]
    assert len(printed) == 2  # the Fig. 9 and the classifier tables
    for line in printed:  # every accuracy printed has its base rate in the row
        assert f"{rows[2]['feasible_fraction']:.1%}" in line
    with open(tmp_path / "r.csv") as f:
        header = f.readline().strip().split(",")
    assert header[2:6] == ["feasible_fraction", "accuracy", "paper_accuracy", "balanced_accuracy"]


def test_output_names_keep_a_dotted_stem_and_touch_no_other_report(tmp_path):
    """`out=reports/zoo.v5` writes zoo.v5.md, zoo.v5.compare.md, ...; it once wrote zoo.md and
    zoo.compare.md, over another report (Path.with_suffix replaced `.v5`)."""
    from models.scores import output

    assert output(tmp_path / "zoo.v5", ".compare.md") == tmp_path / "zoo.v5.compare.md"
    assert output(tmp_path / "zoo.v5", ".md") == tmp_path / "zoo.v5.md"
    assert output(tmp_path / "r", ".calibration.png") == tmp_path / "r.calibration.png"
    assert output(tmp_path / "f9.md", ".csv") == tmp_path / "f9.csv"  # a stem given as the .md


def test_compare_pairs_against_the_best_on_validation(calibrated, bundled, tmp_path):
    from models.report import report

    folder, _ = calibrated
    ov = ["split=all", "reference=best_val", f"compare=[{bundled},{folder}]"]
    out = report(report_cfg(tmp_path, *ov))
    # the reference is the one the ranking rule puts first on each bundle's validation scenes
    # (a tie keeps the order named); the two differ only in their thresholds
    from models.leaderboard import rank_key, table_scores
    from models.scores import evaluate

    key = {
        str(p): rank_key(table_scores(evaluate(load_bundle(p), DATA, "val")))
        for p in (bundled, folder)
    }
    best = str(folder) if key[str(folder)] > key[str(bundled)] else str(bundled)
    assert out["reference"] == best
    text = out["text"]
    assert f"reference {out['reference']}: the best on validation scenes" in text
    scores, paired = text.split("Paired differences")
    # both MAEs beside the scores, the same for the same networks
    rows0 = [ln for ln in scores.splitlines() if ln.startswith("| 0 |")]
    assert "| CoM MAE mm | vel MAE mm/s |" in scores and len(rows0) == 2
    vel = {float(ln.strip("|").split("|")[-1]) for ln in rows0}
    assert len(vel) == 1 and 0.0 < vel.pop() < 1e3
    # the same networks: ROC-AUC and MAEs differ by exactly 0; only the threshold moved
    row0 = next(ln for ln in paired.splitlines() if ln.startswith("| 0 |"))
    cells = [c.strip() for c in row0.strip("|").split("|")]
    assert cells[3] == "+0.000 (+0.000 to +0.000)"
    assert cells[4] == cells[5] == "+0.0 (+0.0 to +0.0)"
    assert len(list(tmp_path.glob("r.*.calibration.png"))) == 2
    # a dotted stem: its own files, and the report of the plain stem left as it was
    before = (tmp_path / "r.compare.md").read_text()
    report(report_cfg(tmp_path, *ov, f"out={tmp_path}/r.v2"))
    assert (tmp_path / "r.v2.compare.md").is_file()
    assert len(list(tmp_path.glob("r.v2.*.calibration.png"))) == 2
    assert (tmp_path / "r.compare.md").read_text() == before


def test_zoo_publish_list_and_rank(calibrated, bundled, tmp_path):
    from models.leaderboard import rank
    from models.provenance import data_provenance
    from models.publishing import index_entry

    folder, _ = calibrated
    entry = index_entry(folder, "cdyn-cal", 1, "calibrated copy", data_dir=DATA)
    assert sorted(entry["held_out"]["categories"]) == [0, 2, 3, 4]  # the bundle's test scenes
    assert sorted(entry["validation"]["categories"]) == [0, 2, 3, 4]
    assert set(entry["inference_us_per_sample"]) == {"batch1", "batch64"}
    manifest = json.loads((DATA / "_manifest.json").read_bytes())
    for part in ("held_out", "validation"):  # the rows that scored it, recorded
        assert entry[part]["manifest_rows"] == manifest["rows"]
        assert entry[part]["manifest_sha256"] == data_provenance(DATA, 0)["manifest_sha256"]
    assert all(v > 0 for v in entry["inference_us_per_sample"].values())
    index = yaml.safe_load((ROOT / "models" / "zoo.yaml").read_text())
    index["models"] = [e for e in index["models"] if e["name"] == PUBLISHED.name]
    for part in ("held_out", "validation", "inference_us_per_sample"):  # published without
        index["models"][0].pop(part)
    index["models"][0]["bundled"] = str(PUBLISHED)
    index["models"].append({**entry, "bundled": str(folder)})
    index["default"] = "cdyn-cal"
    path = tmp_path / "zoo.yaml"
    path.write_text(yaml.safe_dump(index, sort_keys=False))
    run = [sys.executable, "models/zoo.py", "--index", str(path)]
    res = subprocess.run([*run, "list"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert res.returncode == 0, res.stderr
    board = [ln for ln in res.stdout.splitlines() if ln.startswith("| ")]
    cats = entry["held_out"]["categories"]
    # the published entry: its headline metrics where they hold the figure, else "-"
    pub = index["models"][0]
    m = pub["metrics"]
    assert board[1] == (
        f"|  | {pub['name']} v{pub['version']} | v4 | - | - | {m['min_test_roc_auc']:.3f} | - | "
        f"- | {m['max_test_mae_com_mm']:.1f} | {m['max_test_mae_com_vel_mm_s']:.1f} | - | - |"
    )
    # the new one: category 0's held-out scenes here are all feasible, its classifier scores n/a
    # and out of the figures, which the other categories give
    assert cats[0]["roc_auc"] is None and cats[0]["balanced_accuracy"] is None
    # the worst classification scores count only categories with enough infeasible rows
    from models.leaderboard import MIN_INFEASIBLE

    ok = [c for c in cats.values() if round(c["n"] * (1 - c["base_rate"])) >= MIN_INFEASIBLE]
    bal = [c["balanced_accuracy"] for c in ok if c["balanced_accuracy"] is not None]
    auc = [c["roc_auc"] for c in ok if c["roc_auc"] is not None]
    worst = {key: [c[key] for c in cats.values()] for key in next(iter(cats.values()))}
    t = entry["inference_us_per_sample"]
    assert bal and auc
    assert board[2] == (
        f"| * | cdyn-cal v1 | v4 | {np.mean(bal):.3f} | {min(bal):.3f} | {min(auc):.3f} | "
        f"{min(worst['spearman_objective']):.3f} | {max(worst['median_re_objective']):.1%} | "
        f"{max(worst['mae_com_mm']):.1f} | {max(worst['mae_com_vel_mm_s']):.1f} | "
        f"{t['batch1']:.1f} | {t['batch64']:.2f} |"
    )
    res = subprocess.run([*run, "rank"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert res.returncode == 0, res.stderr
    assert "best on validation: cdyn-cal" in res.stdout
    assert f"{PUBLISHED.name}: no validation scores published" in res.stdout
    better = {0: {"balanced_accuracy": 0.95, "roc_auc": 0.97, "mae_com_mm": 8.0}}
    worse_auc = {0: {"balanced_accuracy": 0.9504, "roc_auc": 0.90, "mae_com_mm": 5.0}}
    undefined = {0: {"balanced_accuracy": None, "roc_auc": None, "mae_com_mm": 1.0}}
    # balanced accuracy rounded to 0.001 ties, so ROC-AUC decides; undefined ranks last
    assert rank({"u": undefined, "w": worse_auc, "b": better}) == ["b", "w", "u"]


def test_scoring_by_scene_hash_takes_every_held_out_scene_of_the_data():
    """On the build a bundle trained on, the scene hash gives exactly its stored validation and
    test scenes; a bundle of a smaller build (fewer stored scenes) is scored on all of the
    data's, so the zoo's entries are scored on the same rows; a trained-on scene is refused."""
    from models.data import load_category
    from models.scores import hash_split_rows, split_rows
    from planner.errors import DyncontactError

    heldout = ROOT / "datasets" / "v4-heldout"
    own = json.loads((ROOT / "models" / "zoo" / "cdyn-v4-resmlp" / "bundle.json").read_text())
    own = own["categories"]["9"]["split"]
    scene = load_category(heldout, 9).scene
    for split in ("test", "val"):
        by_hash = hash_split_rows(scene, split, own, "cat 9")
        assert len(by_hash) > 100
        np.testing.assert_array_equal(by_hash, split_rows(scene, split, own))
    fewer = {**own, "test_scenes": own["test_scenes"][: len(own["test_scenes"]) // 2]}
    assert len(split_rows(scene, "test", fewer)) < len(hash_split_rows(scene, "test", fewer, ""))
    np.testing.assert_array_equal(
        hash_split_rows(scene, "test", fewer, ""), hash_split_rows(scene, "test", own, "")
    )
    leaked = {**own, "train_scenes": [*own["train_scenes"], int(scene[by_hash[0]])]}
    with pytest.raises(DyncontactError, match=r"cat 9: 1 of the data's val scenes .* training"):
        hash_split_rows(scene, "val", leaked, "cat 9")
