"""Plan a contact sequence: ``python planner/run.py env=rubble_field planner=learned model=NAME``.

Writes the plan file (``out``, schema dyncontact.plan/1) and the viewer's HTML and PNG next to it,
and prints a one-screen summary. ``run(cfg)`` is the plain function tests import; the work is
:func:`planner.planning.plan`.
"""

from __future__ import annotations

import hydra
from omegaconf import DictConfig

from planner.cli import call_or_exit
from planner.planning import plan, summary


def run(cfg: DictConfig) -> dict:
    """Resolve ``model=`` (learned planner only) to a bundle folder, then plan.

    This entry point is where the model registry (the models package) meets the planner: the
    planner itself only ever sees a bundle folder.
    """
    model = None
    if cfg.planner.name == "learned" and cfg.get("model") is not None:
        from models.resolve import resolve_model

        model = resolve_model(str(cfg.model), cfg.mlflow.tracking_uri)
    return plan(cfg, model)


@hydra.main(version_base="1.3", config_path="../conf", config_name="plan")
def main(cfg: DictConfig) -> None:
    print(summary(call_or_exit(run, cfg)))


if __name__ == "__main__":
    main()
