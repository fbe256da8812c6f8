"""``python models/register.py name=cdyn-v4-resmlp arch=resmlp``: bundle the categories' newest
runs of an architecture and register them as a new version."""

from __future__ import annotations

import tempfile
from pathlib import Path

import hydra
from omegaconf import DictConfig, OmegaConf

from planner.cli import call_or_exit


def register(cfg: DictConfig) -> dict:
    """Build the bundle from runs and register it; returns name, version, runs and metrics."""
    import json
    import shutil

    import mlflow
    from mlflow import MlflowClient

    from models.export import build_bundle, calibrate_thresholds, latest_runs
    from models.metrics import ThresholdRule
    from models.provenance import check_same_build
    from models.tracking import register_bundle, setup

    setup(cfg.mlflow.tracking_uri, cfg.mlflow.experiment, cfg.mlflow.artifact_root)
    client = MlflowClient(tracking_uri=mlflow.get_tracking_uri())
    runs = (
        {int(k): str(v) for k, v in OmegaConf.to_container(cfg.runs).items()}
        if cfg.runs
        else latest_runs(client, cfg.mlflow.experiment, cfg.arch.name, cfg.data)
    )
    missing = sorted(set(range(10)) - set(runs))
    if missing:
        print(f"warning: no run for categories {missing}; the bundle leaves them out")
    with tempfile.TemporaryDirectory() as tmp:
        bundle = build_bundle(client, runs, cfg.name, Path(tmp) / cfg.name, cfg.description)
        rule = ThresholdRule.from_config(cfg.get("threshold"))
        thresholds = {}
        if rule is not None:  # the validation scenes of the build the runs trained on
            build = json.loads((bundle / "bundle.json").read_text())["dataset_build"]
            check_same_build(build, cfg.data, "choosing the thresholds")
            thresholds = calibrate_thresholds(bundle, cfg.data, rule)
        meta = (bundle / "bundle.json").read_text()
        tags = {"dataset": cfg.data, "architecture": cfg.arch.name}
        mv = register_bundle(
            bundle, cfg.name, cfg.alias, cfg.mlflow.tracking_uri, cfg.mlflow.experiment, tags=tags
        )
        if cfg.out:
            shutil.copytree(bundle, cfg.out, dirs_exist_ok=True)
    metrics = json.loads(meta)["metrics"]
    for k, v in metrics.items():
        client.set_model_version_tag(cfg.name, mv.version, k, f"{v:.6g}")
    return {
        "name": cfg.name,
        "version": mv.version,
        "alias": cfg.alias,
        "runs": runs,
        "metrics": metrics,
        "thresholds": thresholds,
    }


@hydra.main(version_base="1.3", config_path="../conf", config_name="register")
def main(cfg: DictConfig) -> None:
    res = call_or_exit(register, cfg)
    print(
        f"registered {res['name']} version {res['version']} (alias {res['alias']}) from "
        f"{len(res['runs'])} category runs"
    )
    for k, v in res["metrics"].items():
        print(f"  {k}: {v:.4g}")
    for k, t in res["thresholds"].items():
        print(f"  category {k} threshold {t['value']:.4f} ({threshold_text(t)})")


def threshold_text(t: dict) -> str:
    """What a stored threshold entry achieved on its validation rows, in words."""
    if "feasible_passed" not in t:
        return f"default kept: {t['reason']}"
    pct = lambda v: "-" if v is None else f"{v:.1%}"  # noqa: E731
    how = (
        f"passes {pct(t['feasible_passed'])} of the feasible and rejects "
        f"{pct(t['infeasible_rejected'])} of the {t['n_infeasible']} infeasible validation rows"
    )
    return how if t["chosen"] else f"{how}; {t['reason']}"


if __name__ == "__main__":
    main()
