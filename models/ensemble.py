"""``python models/ensemble.py name=NAME members=[DIR,DIR,...] out=DIR``: average bundles.

Writes an ensemble bundle (models/ensembling.py) of member bundles trained on the same build,
chooses its feasibility thresholds on that build's validation scenes and, with
``register=true``, registers it in MLflow like ``models/register.py`` does.
"""

from __future__ import annotations

import hydra
from omegaconf import DictConfig

from planner.cli import call_or_exit


def ensemble(cfg: DictConfig) -> dict:
    """Build (and register) the ensemble; returns its folder, thresholds, metrics, version."""
    from models.ensembling import make_ensemble
    from models.metrics import ThresholdRule
    from models.registry import register_bundle

    res = make_ensemble(
        list(cfg.members),
        cfg.name,
        cfg.out,
        cfg.data,
        ThresholdRule.from_config(cfg.get("threshold")),
        cfg.description,
    )
    res["version"] = None
    if cfg.register:
        tags = {"dataset": cfg.data, "architecture": "ensemble"}
        mv = register_bundle(
            res["bundle"], cfg.name, cfg.alias, cfg.mlflow.tracking_uri, cfg.mlflow.experiment, tags
        )
        res["version"] = mv.version
    return res


@hydra.main(version_base="1.3", config_path="../conf", config_name="ensemble")
def main(cfg: DictConfig) -> None:
    res = call_or_exit(ensemble, cfg)
    where = "" if res["version"] is None else f", registered as {cfg.name} version {res['version']}"
    print(f"ensemble {cfg.name} of {len(cfg.members)} members in {res['bundle']}{where}")
    for k, v in res["metrics"].items():
        print(f"  {k}: {v:.4g}")
    for k, t in res["thresholds"].items():
        print(f"  category {k}: threshold {t['value']:.3f}" + ("" if t["chosen"] else " (default)"))


if __name__ == "__main__":
    main()
