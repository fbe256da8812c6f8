"""Resumable training: a checkpoint folder per training configuration, found again by a re-run.

``models/train.py`` keeps, under ``train.checkpoint_root``, one folder per configuration
(``<arch>-cat<k>-<key>``, the key a hash of the resolved config without its MLflow, progress,
thread and checkpoint settings). It holds ``state.json`` (the MLflow run's id and the networks
already fitted) and Lightning's checkpoints, ``<task>/last.ckpt`` after every epoch and
``<task>/best.ckpt``. A run killed mid-fit and started again with the same configuration
continues the same MLflow run from the last checkpoint and tags it ``resumed=true``,
``resumed_from=<checkpoint>``, ``resumed_epoch=<epoch>``; a run killed by SIGTERM (which MLflow
marks FAILED) continues the same way as one killed by SIGKILL (left RUNNING). The folder is
deleted when training ends. Checkpoints are read with ``weights_only=True`` (no code in them is
run).

A configuration that already finished is not trained again: every run is tagged with its
``config_key``, and a re-run (a sweep started again after a kill, ``dvc repro train``) whose key
has a FINISHED run on the same build of the data (its ``data.manifest_sha256`` tag) reports that
run and returns (``train.retrain=true`` trains it again).
"""

from __future__ import annotations

import hashlib
import json
import shutil
from dataclasses import dataclass, field
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from planner.atomic import write_text

STATE_FILE = "state.json"
#: config entries that change where or how verbosely training runs, not what it trains
NOT_IN_KEY = (
    "mlflow",
    "train.progress",
    "train.threads",
    "train.checkpoint_root",
    "train.retrain",
)
#: MLflow statuses of a run that a kill interrupted (SIGKILL leaves RUNNING, SIGTERM FAILED)
INTERRUPTED = ("RUNNING", "FAILED", "KILLED")


def config_key(cfg: DictConfig) -> str:
    """12 hex digits identifying what ``cfg`` trains (see ``NOT_IN_KEY``)."""
    d = OmegaConf.to_container(cfg, resolve=True)
    for dotted in NOT_IN_KEY:
        *parents, leaf = dotted.split(".")
        node = d
        for p in parents:
            node = node.get(p, {})
        node.pop(leaf, None)
    return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:12]


@dataclass
class TrainingState:
    """The checkpoint folder of one training configuration and what it records.

    Attributes:
        folder: ``<checkpoint_root>/<run name>-<config key>``.
        run_id: the MLflow run this configuration trains into (None before it starts).
        done: task -> {"best": best checkpoint path, "epochs": epochs trained}.
    """

    folder: Path
    run_id: str | None = None
    done: dict = field(default_factory=dict)

    @classmethod
    def open(cls, cfg: DictConfig, run_name: str) -> TrainingState:
        root = Path(str(cfg.train.get("checkpoint_root") or "checkpoints"))
        folder = root / f"{run_name}-{config_key(cfg)}"
        path = folder / STATE_FILE
        if not path.is_file():
            return cls(folder)
        d = json.loads(path.read_text())
        return cls(folder, d.get("run_id"), dict(d.get("done", {})))

    def save(self) -> None:
        """Record the state (atomically: a kill leaves the previous state)."""
        write_text(self.folder / STATE_FILE, json.dumps({"run_id": self.run_id, "done": self.done}))

    def task_folder(self, task: str) -> Path:
        return self.folder / task

    def last_checkpoint(self, task: str) -> tuple[Path, int] | None:
        """(``<task>/last.ckpt``, the epoch it ends) when a readable one exists."""
        import torch

        path = self.task_folder(task) / "last.ckpt"
        if not path.is_file():
            return None
        try:
            ckpt = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as exc:  # unreadable: fit this task from its start instead
            print(f"warning: {path} is unreadable ({exc}); fitting {task} from epoch 0")
            return None
        return path, int(ckpt.get("epoch", 0)) + 1

    def finish_task(self, task: str, best: Path, epochs: int) -> None:
        self.done[task] = {"best": str(best), "epochs": int(epochs)}
        self.save()

    def finish(self) -> None:
        """Training ended: the checkpoints now live in the MLflow run; drop the folder."""
        shutil.rmtree(self.folder, ignore_errors=True)

    def reset(self) -> None:
        """Forget a run that is gone (deleted, finished, another store): its checkpoints too."""
        self.run_id = None
        self.done.clear()
        shutil.rmtree(self.folder, ignore_errors=True)


def start_run(state: TrainingState, exp_id: str, run_name: str):
    """(the active MLflow run of ``state``, resumed): the run a kill interrupted, continued,
    else a new one."""
    import mlflow
    from mlflow import MlflowClient

    if state.run_id is not None:
        try:
            status = MlflowClient().get_run(state.run_id).info.status
        except Exception:  # deleted, or another store: start over
            status = None
        if status in INTERRUPTED:
            return mlflow.start_run(run_id=state.run_id), True
        state.reset()
    return mlflow.start_run(experiment_id=exp_id, run_name=run_name), False


def already_trained(cfg: DictConfig, exp_id: str, key: str, name: str) -> dict | None:
    """``train_category``'s result for a configuration that finished on the build ``cfg.data``
    holds now (reported, not trained again), or None: train it (also with ``train.retrain``)."""
    from models.provenance import data_provenance

    if cfg.train.get("retrain", False):
        return None
    sha = data_provenance(cfg.data, int(cfg.category))["manifest_sha256"]
    done = finished_run(exp_id, key, sha)
    if done is None:
        return None
    print(
        f"category {cfg.category} ({name}): already trained on this build of {cfg.data} in run "
        f"{done.info.run_id}; train.retrain=true trains it again"
    )
    return {
        "run_id": done.info.run_id,
        "metrics": {k: v for k, v in done.data.metrics.items() if k.startswith("test_")},
        "category": int(cfg.category),
        "resumed": False,
        "skipped": True,
    }


def finished_run(exp_id: str, key: str, manifest_sha256: str | None):
    """The newest FINISHED run of configuration ``key`` on the build whose manifest hashes to
    ``manifest_sha256``, or None (always None for data without a manifest)."""
    from mlflow import MlflowClient

    if manifest_sha256 is None:
        return None
    runs = MlflowClient().search_runs(
        [exp_id],
        f"tags.config_key = '{key}' and attributes.status = 'FINISHED' and "
        f"tags.`data.manifest_sha256` = '{manifest_sha256}'",
        order_by=["attributes.start_time DESC"],
        max_results=1,
    )
    return runs[0] if runs else None


def resume_tags(state: TrainingState, task: str, last: tuple[Path, int]) -> dict[str, str]:
    """The MLflow tags that say a run continued from a checkpoint."""
    return {
        "resumed": "true",
        "resumed_from": str(last[0].resolve()),
        "resumed_epoch": str(last[1]),
        "resumed_task": task,
    }
