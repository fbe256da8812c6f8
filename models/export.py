"""Assemble a bundle (all categories) from per-category training runs, and choose each
category's feasibility threshold on its validation scenes."""

from __future__ import annotations

import json
import math
import shutil
from dataclasses import asdict
from pathlib import Path

import numpy as np

from models.metrics import ThresholdRule
from models.provenance import common_build
from planner.bundle import BUNDLE_FILE, BUNDLE_SCHEMA, DEFAULT_THRESHOLD
from planner.errors import DyncontactError
from planner.optimizer import OBJECTIVE_UNITS

HEADLINE = (
    "test_accuracy",
    "test_balanced_accuracy",
    "test_roc_auc",
    "test_mae_objective",
    "test_mae_com_mm",
    "test_mae_com_vel_mm_s",
)


def latest_runs(client, experiment: str, model: str, dataset: str | None) -> dict[int, str]:
    """{category: run id} of the newest finished category run of ``model`` (and ``dataset``)."""
    exp = client.get_experiment_by_name(experiment)
    if exp is None:
        raise DyncontactError(f"no MLflow experiment {experiment!r}: train first")
    filt = f"tags.kind = 'category' and tags.model = '{model}' and attributes.status = 'FINISHED'"
    if dataset:
        filt += f" and tags.dataset = '{dataset}'"
    out: dict[int, str] = {}
    for r in client.search_runs([exp.experiment_id], filt, order_by=["attributes.start_time DESC"]):
        out.setdefault(int(r.data.tags["category"]), r.info.run_id)
    return dict(sorted(out.items()))


def summarize(metrics: dict[str, dict[str, float]]) -> dict[str, float]:
    """Mean and worst over categories of each headline test metric.

    A category where a metric is undefined (NaN: balanced accuracy and ROC-AUC of a test split
    holding one class) is left out of that metric's mean and worst, as a run that logged none.
    """
    summary = {}
    for m in HEADLINE:
        vals = [v[m] for v in metrics.values() if m in v and math.isfinite(v[m])]
        if vals:
            # scores: the worst is the min; errors: the max
            worst_is_min = m in ("test_accuracy", "test_balanced_accuracy", "test_roc_auc")
            summary[f"mean_{m}"] = sum(vals) / len(vals)
            summary[f"{'min' if worst_is_min else 'max'}_{m}"] = (
                min(vals) if worst_is_min else max(vals)
            )
    return summary


def build_bundle(client, runs: dict[int, str], name: str, out: Path, description: str = "") -> Path:
    """Download each run's ``bundle_part`` and write one bundle folder with ``bundle.json``.

    Raises:
        MixedBuildsError: the runs trained on different builds of the data
            (:func:`models.provenance.common_build`).
    """
    import mlflow

    out = Path(out)
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    cats, metrics, versions = {}, {}, set()
    tmp = out / ".download"
    for k, run_id in sorted(runs.items()):
        part = Path(
            mlflow.artifacts.download_artifacts(
                run_id=run_id, artifact_path="bundle_part", dst_path=str(tmp / str(k))
            )
        )
        entry = json.loads((part / "category.json").read_text())
        for kind in ("classifier", "regressor"):
            shutil.copy(part / entry[kind]["file"], out / entry[kind]["file"])
        versions.add(entry["dataset_version"])
        cats[str(k)] = {
            key: entry[key]
            for key in ("classifier", "regressor", "feature_names", "split", "dataset_version")
        }
        cats[str(k)]["build"] = entry.get("build")  # None: a run from before the record
        run = client.get_run(run_id)
        cats[str(k)]["run_id"] = run_id
        metrics[str(k)] = {
            m: run.data.metrics[m] for m in sorted(run.data.metrics) if m.startswith("test_")
        }
    shutil.rmtree(tmp)
    meta = {
        "schema": BUNDLE_SCHEMA,
        "name": name,
        "description": description,
        "dataset_version": ",".join(sorted(versions)),
        # one build for every category, or no bundle (models/provenance.py)
        "dataset_build": common_build({int(k): c["build"] for k, c in cats.items()}),
        # checked by planner.bundle.ModelBundle against the optimizer's when the bundle loads
        "objective_units": OBJECTIVE_UNITS,
        "categories": cats,
        "metrics": summarize(metrics),
        "category_metrics": metrics,
    }
    (out / BUNDLE_FILE).write_text(json.dumps(meta, indent=1))
    return out


def calibrate_thresholds(
    bundle_dir: str | Path, data_dir: str | Path, rule: ThresholdRule | None = None
) -> dict[str, dict]:
    """Choose each category's feasibility threshold on its validation scenes and store it in
    the bundle's ``bundle.json`` (``categories.<k>.threshold``).

    The threshold is the planner's operating point of :class:`models.metrics.ThresholdRule`
    (:func:`models.metrics.choose_threshold`); the test scenes are never looked at to choose
    it, and its test scores are stored beside it (``test_at_threshold``). A category without
    data in ``data_dir`` keeps ``DEFAULT_THRESHOLD`` and its entry says why. The bundle's
    summary ``metrics`` are then recomputed with accuracy and balanced accuracy at the stored
    thresholds (:func:`_at_thresholds`); ``category_metrics`` keep the runs' own, at 0.5.

    Returns:
        {category: the stored threshold entry}.
    """
    from models.data import NoShardsError, load_category
    from models.metrics import choose_threshold, classifier_metrics, finite_or_none
    from planner.bundle import load_bundle

    rule = rule or ThresholdRule()
    bundle = load_bundle(bundle_dir)
    meta_path = Path(bundle_dir) / BUNDLE_FILE
    meta = json.loads(meta_path.read_text())
    out = {}
    for k in bundle.categories:
        try:
            data = load_category(data_dir, k)
        except NoShardsError:
            out[str(k)] = _threshold_entry({"reason": f"no shards of category {k} in {data_dir}"})
            continue
        split = meta["categories"][str(k)]["split"]
        val = np.flatnonzero(np.isin(data.scene, split["val_scenes"]))
        p = bundle.predict(k, data.x[val])[0]
        chosen = choose_threshold(data.feasible[val], p, rule)
        entry = _threshold_entry({**chosen, "rule": asdict(rule), "data": str(data_dir)})
        # the runs' test metrics are at 0.5, as trained; these are at the planner's threshold
        # (chosen above on validation rows only, then scored on the test scenes)
        test = np.flatnonzero(np.isin(data.scene, split.get("test_scenes", [])))
        if len(test):
            m = classifier_metrics(
                data.feasible[test], bundle.predict(k, data.x[test])[0], entry["value"]
            )
            # NaN (a class absent from the test scenes) is stored as null: JSON has no NaN
            entry["test_at_threshold"] = {key: finite_or_none(m[key]) for key in TEST_AT_THRESHOLD}
        out[str(k)] = entry
    for k, entry in out.items():
        meta["categories"][k]["threshold"] = entry
    if meta.get("category_metrics"):
        meta["metrics"] = summarize(_at_thresholds(meta["category_metrics"], out))
    meta_path.write_text(json.dumps(meta, indent=1))
    return out


def _at_thresholds(category_metrics: dict, entries: dict) -> dict:
    """The runs' test metrics (``category_metrics``, at 0.5 as trained) with accuracy and
    balanced accuracy at each category's stored threshold (``test_at_threshold``), so that the
    bundle's summary ``metrics`` are the planner's, as an ensemble's are; ROC-AUC and the MAEs
    do not depend on the threshold. An undefined score (null) becomes NaN, which
    :func:`summarize` leaves out."""
    per_cat = {}
    for k, m in category_metrics.items():
        at = (entries.get(k) or {}).get("test_at_threshold") or {}
        per_cat[k] = dict(m)
        for key in ("accuracy", "balanced_accuracy"):
            if key in at:
                per_cat[k][f"test_{key}"] = math.nan if at[key] is None else float(at[key])
    return per_cat


#: the test scores stored beside a chosen threshold (``test_at_threshold``)
TEST_AT_THRESHOLD = (
    "feasible_fraction",
    "recall",
    "accuracy",
    "balanced_accuracy",
    "infeasible_recall",
    "infeasible_precision",
    "tp",
    "fp",
    "fn",
    "tn",
)


def _threshold_entry(chosen: dict) -> dict:
    """The ``threshold`` record of bundle.json: the value the planner uses (the default where
    none could be chosen), whether the validation rows resolved it, the split it was chosen on
    and what it achieved there."""
    value = chosen.get("threshold")
    return {
        "value": DEFAULT_THRESHOLD if value is None else value,
        "chosen": bool(chosen.get("chosen")),
        "split": "val",
        **{k: v for k, v in chosen.items() if k not in ("threshold", "chosen")},
    }
