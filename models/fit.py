"""Train the classifier and the regressor of one category and track them in MLflow."""

from __future__ import annotations

import json
import tempfile
from dataclasses import asdict
from pathlib import Path

import numpy as np
from hydra.utils import instantiate
from lightning.pytorch.loggers import MLFlowLogger
from omegaconf import DictConfig, OmegaConf

from models.data import (
    CategoryData,
    TransitionDataModule,
    first_scenes,
    load_category,
    split_by_scene,
)
from models.metrics import classifier_metrics, regressor_metrics
from models.nets import MLPSpec, export_ops
from models.plots import confusion_png, objective_png
from models.provenance import check_resumed_build, data_provenance
from models.tracking import flatten, setup
from planner.network import Network


def fit_network(
    spec: MLPSpec,
    dm: TransitionDataModule,
    task: str,
    cfg: DictConfig,
    logger,
    workdir: Path,
    ckpt_path: Path | None = None,
):
    """Fit one network with early stopping; returns the best checkpoint's module, its path and
    the epochs trained.

    Lightning writes ``workdir/<task>/last.ckpt`` after every epoch (and ``best.ckpt``); with
    ``ckpt_path`` the fit continues from that checkpoint (epoch, optimizer, early stopping).
    """
    import lightning as L
    from lightning.pytorch.callbacks import EarlyStopping, ModelCheckpoint

    from models.module import MODULE_KEYS, TransitionNet

    module = TransitionNet(
        asdict(spec),
        len(dm.input_spec["mean"]),
        task,
        **{key: cfg.train[key] for key in MODULE_KEYS},
    )
    monitor = f"{module.prefix}_val_loss"
    ckpt = ModelCheckpoint(
        dirpath=workdir / task, filename="best", monitor=monitor, save_top_k=1, save_last=True
    )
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
    trainer.fit(module, dm, ckpt_path=ckpt_path, weights_only=True)
    best = TransitionNet.load_from_checkpoint(ckpt.best_model_path, weights_only=True)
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


def data_module(
    data: CategoryData, split: tuple, task: str, spec: MLPSpec, cfg: DictConfig
) -> TransitionDataModule:
    """The data module of ``task`` on ``split``, as training builds it from ``cfg.train``."""
    return TransitionDataModule(
        data,
        split,
        task,
        spec.encoding,
        cfg.train.angle_margin,
        cfg.train.batch_size,
        physics=spec.physics,
    )


def fit_exported(spec: MLPSpec, dm: TransitionDataModule, task: str, cfg: DictConfig, seed: int):
    """(the exported numpy network, epochs trained) of ``task`` fitted with ``seed``, without
    MLflow or checkpoints kept: for benchmarks that compare recipes and data sizes."""
    import lightning as L

    L.seed_everything(int(seed), workers=True, verbose=False)
    with tempfile.TemporaryDirectory() as tmp:
        module, _, epochs = fit_network(spec, dm, task, cfg, False, Path(tmp))
        entry = export_network(module, dm, task, dm.data.category, Path(tmp))
        return Network(task, entry, dict(np.load(Path(tmp) / entry["file"]))), epochs


TASKS = ("classifier", "regressor")
#: the figure each task's evaluation writes (logged with the run)
FIGURES = {"classifier": "confusion_matrix.png", "regressor": "objective_pred_vs_actual.png"}


class _RunLogger(MLFlowLogger):
    """Logs into the run :func:`train_category` opens, which ends after both networks:
    Lightning's finalize after the classifier's fit would mark it FINISHED, and ``register``
    could then bundle a run whose regressor is still training."""

    def finalize(self, status: str = "success") -> None:
        if self._initialized and self._checkpoint_callback:
            self._scan_and_log_checkpoints(self._checkpoint_callback)


def load_split(cfg: DictConfig) -> tuple[CategoryData, tuple]:
    """The rows of ``cfg.category`` (the first ``train.max_rows`` of whole scenes if set) and
    their (train, val, test) scene split."""
    data = load_category(cfg.data, int(cfg.category))
    if cfg.train.max_rows is not None:
        data = data.subset(first_scenes(data.scene, int(cfg.train.max_rows)))
    split = split_by_scene(
        data.scene, tuple(cfg.train.split), int(cfg.train.split_seed), version=data.version
    )
    return data, split


def evaluate_network(
    task: str, entry: dict, part: Path, data: CategoryData, rows: np.ndarray, figure: Path
) -> dict:
    """Test metrics of the exported numpy network (what the planner runs) on ``rows``; writes
    the task's figure."""
    net = Network(task, entry, dict(np.load(part / entry["file"])))
    pred = net(data.x[rows])
    title = f"category {data.category}"
    if task == "classifier":
        m = classifier_metrics(data.feasible[rows], pred)
        confusion_png(m, figure, title)
    else:
        m = regressor_metrics(data.y[rows], pred)
        objective_png(data.y[rows, 0], pred[:, 0], figure, title)
    return m


def _scenes(data: CategoryData, rows: np.ndarray) -> list[int]:
    return sorted(int(v) for v in np.unique(data.scene[rows]))


def part_meta(
    cfg: DictConfig, data: CategoryData, split: tuple, entry: dict, provenance: dict
) -> dict:
    """The ``category.json`` of a bundle part: the networks, features, the scenes split and the
    build trained on (:func:`models.provenance.data_provenance`)."""
    return {
        "category": data.category,
        "dataset_version": data.version,
        "build": provenance,
        "feature_names": data.feature_names,
        "split": {
            "fractions": list(cfg.train.split),
            "seed": int(cfg.train.split_seed),
            # the held-out scenes themselves: reports on other data never mistake a training
            # scene for a test one
            "test_scenes": _scenes(data, split[2]),
            "train_scenes": _scenes(data, split[0]),
            # early stopping saw these: split=unseen leaves them out too
            "val_scenes": _scenes(data, split[1]),
        },
        **entry,
    }


def log_inputs(
    cfg: DictConfig, spec: MLPSpec, data: CategoryData, split: tuple, provenance: dict
) -> None:
    """Tags and parameters of the active run: what was trained on what (the build's hashes as
    ``data.*`` tags)."""
    import mlflow

    tags = {"category": str(data.category), "model": spec.name, "dataset": str(cfg.data)}
    mlflow.set_tags({**tags, "dataset_version": data.version, "kind": "category"})
    mlflow.set_tags({f"data.{k}": str(v) for k, v in provenance.items() if v is not None})
    mlflow.log_params(flatten(OmegaConf.to_container(cfg, resolve=True)))
    mlflow.log_params(
        {
            "rows": len(data.x),
            "train_scenes": len(np.unique(data.scene[split[0]])),
            "test_rows": len(split[2]),
        }
    )


def log_outputs(cfg: DictConfig, workdir: Path, part: Path, metrics: dict) -> None:
    """Metrics, the bundle part, the resolved config and the figures of the active run."""
    import mlflow

    (workdir / "config.yaml").write_text(OmegaConf.to_yaml(cfg, resolve=True))
    mlflow.log_metrics({k: v for k, v in metrics.items() if np.isfinite(v)})
    mlflow.log_artifacts(str(part), artifact_path="bundle_part")
    for f in ("config.yaml", *FIGURES.values()):
        mlflow.log_artifact(str(workdir / f))


def _fit_or_reuse(state, task, spec, dm, cfg, logger):
    """The fitted network of ``task``: its best checkpoint when an earlier (killed) run
    finished it, else a fit continued from its last checkpoint, else a fresh fit."""
    import mlflow

    from models.module import TransitionNet
    from models.resume import resume_tags

    if task in state.done:
        done = state.done[task]
        module = TransitionNet.load_from_checkpoint(done["best"], weights_only=True).eval()
        return module, Path(done["best"]), int(done["epochs"])
    last = state.last_checkpoint(task)
    if last is not None:
        mlflow.set_tags(resume_tags(state, task, last))
        print(f"resuming the {task} of run {state.run_id} from {last[0]} (epoch {last[1]})")
    module, ckpt, epochs = fit_network(
        spec, dm, task, cfg, logger, state.folder, last[0] if last else None
    )
    state.finish_task(task, ckpt, epochs)
    return module, ckpt, epochs


def train_category(cfg: DictConfig) -> dict:
    """Train both networks of ``cfg.category`` on ``cfg.data``; log everything to MLflow.

    Resumable (:mod:`models.resume`): a run killed mid-fit and started again with the same
    config continues its MLflow run from the last Lightning checkpoint; a config that already
    finished on this build is reported, not trained again (unless ``train.retrain``).

    Returns:
        {"run_id", "metrics", "category", "resumed", "skipped"}; the run holds the exported
        ``bundle_part``.
    """
    import lightning as L
    import mlflow
    import torch

    from models.resume import TrainingState, already_trained, config_key, start_run

    spec = instantiate(cfg.arch)
    exp_id = setup(cfg.mlflow.tracking_uri, cfg.mlflow.experiment, cfg.mlflow.artifact_root)
    key = config_key(cfg)
    done = already_trained(cfg, exp_id, key, spec.name)
    if done is not None:
        return done
    data, split = load_split(cfg)
    provenance = data_provenance(cfg.data, data.category)  # the build just loaded
    torch.set_num_threads(int(cfg.train.threads))
    L.seed_everything(int(cfg.seed), workers=True, verbose=False)
    run_name = f"{spec.name}-cat{data.category}"
    state = TrainingState.open(cfg, run_name)
    active, resumed = start_run(state, exp_id, run_name)
    with active as run, tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        if not resumed:
            log_inputs(cfg, spec, data, split, provenance)
            state.run_id = run.info.run_id
            state.save()
        else:  # a killed run continues only on the build it started on
            check_resumed_build(run.info.run_id, provenance, cfg.data, state.folder)
        mlflow.set_tag("config_key", key)
        logger = _RunLogger(tracking_uri=mlflow.get_tracking_uri(), run_id=run.info.run_id)
        part = tmp / "bundle_part"
        part.mkdir()
        entry, metrics = {}, {}
        for task in TASKS:
            dm = data_module(data, split, task, spec, cfg)
            module, ckpt, epochs = _fit_or_reuse(state, task, spec, dm, cfg, logger)
            entry[task] = export_network(module, dm, task, data.category, part)
            mlflow.log_artifact(str(ckpt), artifact_path=f"checkpoints/{task}")
            m = evaluate_network(task, entry[task], part, data, dm.rows(2), tmp / FIGURES[task])
            m[f"{task}_epochs"] = epochs
            metrics.update({f"test_{kk}": float(v) for kk, v in m.items()})
        meta = part_meta(cfg, data, split, entry, provenance)
        (part / "category.json").write_text(json.dumps(meta, indent=1))
        log_outputs(cfg, tmp, part, metrics)
    state.finish()
    return {
        "run_id": run.info.run_id,
        "metrics": metrics,
        "category": data.category,
        "resumed": resumed,
        "skipped": False,
    }
