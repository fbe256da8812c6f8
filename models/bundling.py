"""Assemble a bundle (all categories) from per-category training runs."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from planner.bundle import BUNDLE_FILE, BUNDLE_SCHEMA
from planner.errors import DyncontactError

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
    cats, metrics, versions, units = {}, {}, set(), set()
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
        units.add(entry.get("objective_units", "scaled"))  # parts before the option: scaled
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
    if len(units) > 1:  # the planner scales one objective; mixed units would mis-rank edges
        raise DyncontactError(
            f"runs {runs} were trained on data of different objective units {sorted(units)}; "
            "bundle categories of one objective_units"
        )
    meta = {
        "schema": BUNDLE_SCHEMA,
        "name": name,
        "description": description,
        "dataset_version": ",".join(sorted(versions)),
        "objective_units": units.pop() if units else "scaled",
        "categories": cats,
        "metrics": summarize(metrics),
        "category_metrics": metrics,
    }
    (out / BUNDLE_FILE).write_text(json.dumps(meta, indent=1))
    return out


def bound_objectives(bundle_dir: str | Path, data_dir: str | Path) -> dict[int, float]:
    """Add ``objective_log1p_max`` to a bundle whose regressors were trained before it existed.

    The bound is what training stores now: the largest log(1 + J / J_median) over the feasible
    rows of each category's training scenes (``split.train_scenes``), so ``data_dir`` must be
    the dataset the bundle was trained on; the stored median is recomputed as the check. The
    objective's test metrics (``test_mae_objective``, the only ones the bound changes) are
    recomputed on the bundle's test scenes, as training computes them.

    Returns:
        The bound per category (log units; J_max = J_median expm1(bound) [objective units]).
    """
    import numpy as np

    from models.data import load_category, log_objective, objective_median
    from models.metrics import regressor_metrics
    from planner.bundle import Network

    path = Path(bundle_dir) / BUNDLE_FILE
    meta = json.loads(path.read_text())
    out = {}
    for k, cat in sorted(meta["categories"].items(), key=lambda kv: int(kv[0])):
        reg_path = Path(bundle_dir) / cat["regressor"]["file"]
        spec = cat["regressor"]
        o = spec.get("output", {})
        if "objective_log1p" not in o:
            continue  # the objective was not learned in log units: nothing to bound
        data = load_category(data_dir, int(k))
        rows = np.isin(data.scene, cat["split"]["train_scenes"]) & data.feasible
        obj = data.y[rows, 0]
        median = objective_median(obj) if len(obj) else float("nan")
        if not np.isclose(median, o["objective_log1p"], rtol=1e-9):
            raise DyncontactError(
                f"{data_dir} category {k}: the training scenes' median objective is {median!r}, "
                f"not the {o['objective_log1p']!r} that {path} (regressor {reg_path.name}) was "
                "trained with; give the dataset the bundle was trained on"
            )
        o["objective_log1p_max"] = out[int(k)] = float(log_objective(obj, median).max())
        test = np.isin(data.scene, cat["split"]["test_scenes"]) & data.feasible
        if test.any() and k in meta.get("category_metrics", {}):
            net = Network("regressor", spec, dict(np.load(reg_path)))
            m = regressor_metrics(data.y[test], net(data.x[test]))
            meta["category_metrics"][k]["test_mae_objective"] = m["mae_objective"]
    if "category_metrics" in meta:
        meta["metrics"] = summarize(meta["category_metrics"])
    path.write_text(json.dumps(meta, indent=1))
    return out
