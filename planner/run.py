"""Plan a contact sequence: ``python planner/run.py env=rubble_field planner=learned model=NAME``.

Writes the plan file (``out``, schema dyncontact.plan/1) and the viewer's HTML and PNG next to it,
and prints a one-screen summary. ``run(cfg)`` is the plain function tests import.
"""

from __future__ import annotations

from pathlib import Path

import hydra
from omegaconf import DictConfig

from planner import api
from planner.cli import call_or_exit
from planner.plan_file import summary


def run(cfg: DictConfig) -> dict:
    """Plan, optimize, write the plan file and viewer files; returns the plan dictionary.

    ``model=`` (learned planner only) is resolved to a bundle folder by :func:`api.load_model`:
    the entry points are where the model registry (the models package) meets the planner,
    which only ever sees a bundle folder.
    """
    bundle = None
    if cfg.planner.name == "learned" and cfg.get("model") is not None:
        bundle = api.load_model(str(cfg.model), cfg.mlflow.tracking_uri)
    plan = api.plan_config(cfg, bundle)
    out = Path(str(cfg.out))
    plan.save(out)
    data = plan.to_dict()
    data["files"] = {"plan": str(out)}
    if cfg.get("viewer", True):
        html, png = plan.show(out.with_suffix(""))
        data["files"].update(html=str(html), png=str(png))
    return data


@hydra.main(version_base="1.3", config_path="../conf", config_name="plan")
def main(cfg: DictConfig) -> None:
    print(summary(call_or_exit(run, cfg)))


if __name__ == "__main__":
    main()
