"""Train the classifier and the regressor of one category and track them in MLflow."""

from __future__ import annotations

import json
import tempfile
from dataclasses import asdict
from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

from models.data import TransitionDataModule, first_scenes, load_category, split_by_scene
from models.metrics import classifier_metrics, regressor_metrics
from models.nets import MLPSpec, export_ops
from models.plots import confusion_png, objective_png
from models.tracking import flatten, setup
from planner.bundle import Network


def fit_network(
    spec: MLPSpec, dm: TransitionDataModule, task: str, cfg: DictConfig, logger, workdir: Path
):
    """Fit one network with early stopping; returns the best checkpoint's module and path."""
    import lightning as L
    from lightning.pytorch.callbacks import EarlyStopping, ModelCheckpoint

    from models.module import TransitionNet

    module = TransitionNet(
        asdict(spec),
        len(dm.input_spec["mean"]),
        task,
        lr=cfg.train.lr,
        weight_decay=cfg.train.weight_decay,
        lr_patience=cfg.train.lr_patience,
        loss=str(cfg.train.get("loss", "huber")),
        huber_delta=float(cfg.train.get("huber_delta", 1.0)),
        input_noise=float(cfg.train.get("input_noise", 0.0)),
        objective_weight=float(cfg.train.get("objective_weight", 1.0)),
    )
    monitor = f"{module.prefix}_val_loss"
    ckpt = ModelCheckpoint(dirpath=workdir / task, filename="best", monitor=monitor, save_top_k=1)
    stop = EarlyStopping(monitor=monitor, patience=cfg.train.patience)
    trainer = L.Trainer(
        max_epochs=int(cfg.max_epochs),
        max_steps=int(cfg.train.max_steps),
        logger=logger,
        callbacks=[ckpt, stop],
        accelerator="cpu",
        devices=1,
        deterministic=True,
        enable_progress_bar=bool(cfg.train.progress),
        enable_model_summary=False,
        log_every_n_steps=10,
    )
    trainer.fit(module, dm)
    best = TransitionNet.load_from_checkpoint(ckpt.best_model_path)
    best.eval()
    return best, Path(ckpt.best_model_path), int(trainer.current_epoch)


def export_network(module, dm: TransitionDataModule, task: str, category: int, out: Path) -> dict:
    """Write ``cat<k>_<task>.npz`` into ``out`` and return the network's bundle spec."""
    ops, arrays = export_ops(module.net)
    file = f"cat{category}_{task}.npz"
    np.savez(out / file, **arrays)
    return {
        "file": file,
        "input": dm.input_spec,
        "output": dm.output_spec,
        "layers": ops,
        "arch": asdict(module.spec),
    }


def train_category(cfg: DictConfig) -> dict:
    """Train both networks of ``cfg.category`` on ``cfg.data``; log everything to MLflow.

    Returns:
        {"run_id", "metrics", "bundle_part"} where bundle_part is the exported category folder.
    """
    import lightning as L
    import mlflow
    import torch
    from lightning.pytorch.loggers import MLFlowLogger

    class _RunLogger(MLFlowLogger):
        """Logs into the run opened here, which ends after both networks: Lightning's finalize
        after the classifier's fit would mark it FINISHED, and ``register`` could then bundle
        a run whose regressor is still training."""

        def finalize(self, status: str = "success") -> None:
            if self._initialized and self._checkpoint_callback:
                self._scan_and_log_checkpoints(self._checkpoint_callback)

    k = int(cfg.category)
    spec = MLPSpec(
        **{kk: v for kk, v in OmegaConf.to_container(cfg.model).items() if kk != "_target_"}
    )
    data = load_category(cfg.data, k)
    if cfg.train.get("max_rows") is not None:  # the first whole scenes, for equal-size runs
        data = data.subset(first_scenes(data.scene, int(cfg.train.max_rows)))
    split = split_by_scene(data.scene, tuple(cfg.train.split), int(cfg.train.split_seed))
    torch.set_num_threads(int(cfg.train.threads))
    L.seed_everything(int(cfg.seed), workers=True, verbose=False)
    exp_id = setup(cfg.mlflow.tracking_uri, cfg.mlflow.experiment, cfg.mlflow.artifact_root)
    resolved = OmegaConf.to_container(cfg, resolve=True)
    with (
        mlflow.start_run(experiment_id=exp_id, run_name=f"{spec.name}-cat{k}") as run,
        tempfile.TemporaryDirectory() as tmp,
    ):
        tmp = Path(tmp)
        mlflow.set_tags(
            {
                "category": str(k),
                "model": spec.name,
                "dataset": str(cfg.data),
                "dataset_version": data.version,
                "objective_units": data.objective_units,
                "kind": "category",
            }
        )
        mlflow.log_params(flatten(resolved))
        mlflow.log_params(
            {
                "rows": len(data.x),
                "train_scenes": len(np.unique(data.scene[split[0]])),
                "test_rows": len(split[2]),
            }
        )
        logger = _RunLogger(tracking_uri=mlflow.get_tracking_uri(), run_id=run.info.run_id)
        part = tmp / "bundle_part"
        part.mkdir()
        entry, metrics = {}, {}
        for task in ("classifier", "regressor"):
            dm = TransitionDataModule(
                data,
                split,
                task,
                spec.encoding,
                float(cfg.train.angle_margin),
                int(cfg.train.batch_size),
            )
            module, ckpt, epochs = fit_network(spec, dm, task, cfg, logger, tmp)
            entry[task] = export_network(module, dm, task, k, part)
            mlflow.log_artifact(str(ckpt), artifact_path=f"checkpoints/{task}")
            # evaluate the exported numpy network: what the planner will run
            net = Network(task, entry[task], dict(np.load(part / entry[task]["file"])))
            rows = dm.rows(2)
            if task == "classifier":
                p = net(data.x[rows])
                m = classifier_metrics(data.feasible[rows], p)
                confusion_png(m, tmp / "confusion_matrix.png", f"category {k}")
            else:
                pred = net(data.x[rows])
                m = regressor_metrics(data.y[rows], pred)
                objective_png(
                    data.y[rows, 0],
                    pred[:, 0],
                    tmp / "objective_pred_vs_actual.png",
                    f"category {k}",
                )
            m[f"{task}_epochs"] = epochs
            metrics.update({f"test_{kk}": float(v) for kk, v in m.items()})
        (part / "category.json").write_text(
            json.dumps(
                {
                    "category": k,
                    "dataset_version": data.version,
                    "objective_units": data.objective_units,
                    "feature_names": data.feature_names,
                    "split": {
                        "fractions": list(cfg.train.split),
                        "seed": int(cfg.train.split_seed),
                        # the held-out scenes themselves: reports on other data never mistake
                        # a training scene for a test one
                        "test_scenes": sorted(int(v) for v in np.unique(data.scene[split[2]])),
                        "train_scenes": sorted(int(v) for v in np.unique(data.scene[split[0]])),
                        # early stopping saw these: split=unseen leaves them out too
                        "val_scenes": sorted(int(v) for v in np.unique(data.scene[split[1]])),
                    },
                    **entry,
                },
                indent=1,
            )
        )
        (tmp / "config.yaml").write_text(OmegaConf.to_yaml(cfg, resolve=True))
        mlflow.log_metrics({kk: v for kk, v in metrics.items() if np.isfinite(v)})
        mlflow.log_artifacts(str(part), artifact_path="bundle_part")
        for f in ("config.yaml", "confusion_matrix.png", "objective_pred_vs_actual.png"):
            if (tmp / f).exists():
                mlflow.log_artifact(str(tmp / f))
        return {"run_id": run.info.run_id, "metrics": metrics, "category": k}
