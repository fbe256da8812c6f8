"""Run one of the paper's experiments: ``python planner/evaluate.py experiment=<name>``.

``<name>`` is a file of conf/experiment/ (fig8, fig7, fig10, smoke). Stores one JSON record per
trial under ``results/<name>/trials/`` (an interrupted run resumes), runs trials in ``workers=``
processes, writes the table (markdown and CSV) and the PNG plots under ``results/<name>/`` and
prints the table; the work is :func:`planner.experiments.protocol.evaluate`.
"""

from __future__ import annotations

import os

# before numpy and the solvers load, so that workers=1 (trials in this process) runs single-threaded
os.environ.setdefault("OMP_NUM_THREADS", "1")

import hydra
from omegaconf import DictConfig

from planner.cli import call_or_exit
from planner.experiments.protocol import evaluate


def run(cfg: DictConfig, progress=None) -> dict:
    """Resolve ``model=`` to a bundle folder when the experiment has learned-planner trials (as
    in planner/run.py, the entry point is where the model registry meets the planner), then
    evaluate."""
    model = None
    if cfg.get("model") is not None and "learned" in _planners(cfg):
        from models.resolve import resolve_model

        model = resolve_model(str(cfg.model), cfg.mlflow.tracking_uri)
    return evaluate(cfg, model, progress=progress)


def _planners(cfg: DictConfig) -> list[str]:
    """fig7's ``arms`` when set, else ``planners`` (fig8, fig10)."""
    return [str(p) for p in (cfg.get("arms") or cfg.get("planners") or [])]


@hydra.main(version_base="1.3", config_path="../conf", config_name="evaluate")
def main(cfg: DictConfig) -> None:
    out = call_or_exit(run, cfg)
    print(f"{out['out_dir']}: {out['ran']} trial(s) run, {out['skipped']} resumed")
    print(out["table"])
    for f in out["files"]:
        print(f"  {f}")


if __name__ == "__main__":
    main()
