"""``python models/train.py category=7 arch=mlp3x256``: train and track one category's networks."""

from __future__ import annotations

import hydra
from omegaconf import DictConfig

from models.training import train_category
from planner.cli import call_or_exit


@hydra.main(version_base="1.3", config_path="../conf", config_name="train")
def main(cfg: DictConfig) -> None:
    res = call_or_exit(train_category, cfg)
    m = res["metrics"]
    print(f"category {res['category']} ({cfg.arch.name}): run {res['run_id']}")
    print(
        f"  classifier accuracy {m['test_accuracy']:.1%}  ROC-AUC {m['test_roc_auc']:.3f}  "
        f"Brier {m['test_brier']:.4f}"
    )
    print(
        f"  regressor  MAE objective {m['test_mae_objective']:.2f}  CoM "
        f"{m['test_mae_com_mm']:.1f} mm  velocity {m['test_mae_com_vel_mm_s']:.1f} mm/s"
    )


if __name__ == "__main__":
    main()
