"""``python models/train.py category=7 arch=mlp3x256``: train and track one category's networks."""

from __future__ import annotations

import signal
from collections import defaultdict

import hydra
from lightning.pytorch.utilities.exceptions import SIGTERMException
from omegaconf import DictConfig

from models.fit import train_category
from planner.cli import call_or_exit


@hydra.main(version_base="1.3", config_path="../conf", config_name="train")
def main(cfg: DictConfig) -> None:
    try:
        res = call_or_exit(train_category, cfg)
    except SIGTERMException as exc:  # a SystemExit with no code: the process would exit 0
        print("stopped by SIGTERM: the same command continues from the last checkpoint")
        raise SystemExit(128 + signal.SIGTERM) from exc
    m = defaultdict(lambda: float("nan"), res["metrics"])  # MLflow keeps no NaN metric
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
