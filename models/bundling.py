"""Assemble a bundle (all categories) from per-category training runs."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from planner.bundle import BUNDLE_FILE, BUNDLE_SCHEMA
from planner.errors import DyncontactError
from planner.optimizer import OBJECTIVE_UNITS

HEADLINE = (
    "test_accuracy",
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
    """Mean and worst over categories of each headline test metric."""
    summary = {}
    for m in HEADLINE:
        vals = [v[m] for v in metrics.values() if m in v]
        if vals:
            worst_is_min = m in ("test_accuracy", "test_roc_auc")  # else an error: worst = max
            summary[f"mean_{m}"] = sum(vals) / len(vals)
            summary[f"{'min' if worst_is_min else 'max'}_{m}"] = (
                min(vals) if worst_is_min else max(vals)
            )
    return summary


def build_bundle(client, runs: dict[int, str], name: str, out: Path, description: str = "") -> Path:
    """Download each run's ``bundle_part`` and write one bundle folder with ``bundle.json``."""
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
        # checked by planner.bundle.ModelBundle against the optimizer's when the bundle loads
        "objective_units": OBJECTIVE_UNITS,
        "categories": cats,
        "metrics": summarize(metrics),
        "category_metrics": metrics,
    }
    (out / BUNDLE_FILE).write_text(json.dumps(meta, indent=1))
    return out
