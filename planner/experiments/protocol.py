"""An experiment from its config (conf/evaluate.yaml + conf/experiment/<name>.yaml): trials,
records, table and plots under ``<out_root>/<name>/``.

Each kind (``fig8``, ``fig7``, ``fig10``, ``slope``) is a module of this package with
``trials(cfg)`` (the Trial list; empty for kinds that read another experiment's records),
optionally ``more_trials(cfg, records)`` (the next round's trials from the records so far, empty
when done: a search over trials) and ``report(records, cfg,
out_dir)`` (writes the table as markdown and CSV and the PNG plots, returns the markdown). A
trial's plan config is conf/plan.yaml composed with ``env=<scene> planner=<planner> seed=<seed>``
and the experiment's ``plan`` overrides, resolved, so every record carries the config it ran.
"""

from __future__ import annotations

import importlib
import json
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from planner.errors import ConfigError, UnknownChoiceError
from planner.experiments.configs import compose
from planner.experiments.records import (
    code_version,
    load_records,
    machine,
    read_record,
    record_path,
)
from planner.experiments.runner import run_jobs
from planner.experiments.trial import Trial

KINDS = ("fig8", "fig7", "fig10", "slope")


def kind_module(kind: str):
    """The module of experiment kind ``kind``."""
    if kind not in KINDS:
        raise UnknownChoiceError("experiment kind (kind=)", kind, KINDS)
    return importlib.import_module(f"planner.experiments.{kind}")


def out_dir(cfg: DictConfig) -> Path:
    """``<out_root>/<name>``: the experiment's records, tables and plots."""
    return Path(str(cfg.out_root)) / str(cfg.name)


def plan_config(cfg: DictConfig, trial: Trial, cache: dict | None = None) -> dict:
    """The resolved plan config of ``trial`` (composed once per scene and planner)."""
    cache = {} if cache is None else cache
    # the MIP arm has no search: it needs only the scene, robot and optimizer of a plan config
    planner = "quasi_static" if trial.planner == "mip" else trial.planner
    key = (trial.scene, planner, trial.mu)
    if key not in cache:
        p = cfg.plan
        overrides = [
            f"env={trial.scene}",
            f"planner={planner}",
            f"optimizer={p.optimizer}",
            f"transitions={p.transitions}",
            f"time_limit={cfg.time_limit}",
            "viewer=false",
            *[str(o) for o in p.overrides],
        ]
        if trial.mu is not None:
            overrides.append(f"env.mu={trial.mu}")
        if cfg.get("max_expansions") is not None:
            overrides.append(f"planner.max_expansions={int(cfg.max_expansions)}")
        cache[key] = OmegaConf.to_container(compose("plan", overrides), resolve=False)
    node = OmegaConf.create(cache[key])
    node.seed = int(trial.seed)
    node.model = str(cfg.model) if trial.planner == "learned" else None
    return json.loads(json.dumps(OmegaConf.to_container(node, resolve=True)))


def make_jobs(cfg: DictConfig, trials: list[Trial], model: str | None) -> list[dict]:
    """One job per trial: its name, identity, resolved plan config, model folder, provenance."""
    cache: dict = {}
    common = {"experiment": str(cfg.name), "code_version": code_version(), "machine": machine()}
    mip = OmegaConf.to_container(cfg.mip, resolve=True) if cfg.get("mip") else None
    return [
        {
            **common,
            "name": t.name,
            "trial": t.to_dict(),
            "config": plan_config(cfg, t, cache),
            "model": str(model) if model is not None and t.planner == "learned" else None,
            "mip_options": mip if t.planner == "mip" else None,
        }
        for t in trials
    ]


def check_resumable(jobs: list[dict], folder: Path) -> None:
    """A finished record made with another config (or model) than its job's is not resumed:
    raise rather than mix two protocols in one table."""
    for job in jobs:
        path = record_path(folder, job["name"])
        rec = read_record(path)
        if rec is None:
            continue
        same = all(rec.get(k) == job[k] for k in ("config", "model", "mip_options"))
        if not same:
            diff = sorted(
                k
                for k in set(rec.get("config", {})) | set(job["config"])
                if rec.get("config", {}).get(k) != job["config"].get(k)
            )
            raise ConfigError(
                f"{path}: recorded with another config (differs in {diff or ['model or mip']}); "
                f"use another name= for this protocol or delete {folder / 'trials'}"
            )


def evaluate(cfg: DictConfig, model: str | Path | None = None, progress=None) -> dict:
    """Run (or resume) the experiment ``cfg`` describes and write its table and plots.

    Args:
        cfg: the composed evaluate config.
        model: the learned oracle's bundle folder (trials with ``planner=learned``).
        progress: a line printer for the progress lines (default: stderr).

    Returns:
        ``out_dir``, ``ran`` and ``skipped`` trial counts, ``records`` (this command's trials),
        ``table`` (markdown) and ``files`` (written paths).
    """
    mod = kind_module(str(cfg.kind))
    folder = out_dir(cfg)
    trials, names, records = mod.trials(cfg), set(), []
    counts = {"ran": 0, "skipped": 0}
    while trials:
        if any(t.planner == "learned" for t in trials) and model is None:
            raise ConfigError("the learned planner's trials need model= (a bundle folder or name)")
        jobs = make_jobs(cfg, trials, model)
        check_resumable(jobs, folder)
        for k, v in run_jobs(jobs, folder, workers=int(cfg.workers), progress=progress).items():
            counts[k] += v
        names |= {j["name"] for j in jobs}
        records = [r for r in load_records(folder) if r["name"] in names]
        trials = mod.more_trials(cfg, records) if hasattr(mod, "more_trials") else []
    table, files = mod.report(records, cfg, folder)
    return {"out_dir": str(folder), **counts, "records": records, "table": table, "files": files}
