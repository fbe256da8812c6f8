"""Plan a contact sequence: ``python planner/run.py env=rubble_field planner=learned model=NAME``.

Writes the plan file (``out``, schema dyncontact.plan/1) and the viewer's HTML and PNG next to it,
and prints a one-screen summary. ``run(cfg)`` is the plain function tests import.
"""

from __future__ import annotations

import time
from pathlib import Path

import hydra
from omegaconf import DictConfig

from planner.cli import call_or_exit
from planner.contact_planner import ContactPlanner
from planner.plan_file import plan_to_dict, summary, write_plan


def run(cfg: DictConfig) -> dict:
    """Plan, optimize, write the plan file and viewer files; returns the plan dictionary.

    ``model=`` (learned planner only) is resolved to a bundle folder here: the entry point is
    where the model registry (the models package) meets the planner, which only ever sees a
    bundle folder.
    """
    model = None
    if cfg.planner.name == "learned" and cfg.get("model") is not None:
        from models.resolve import resolve_model

        model = resolve_model(str(cfg.model), cfg.mlflow.tracking_uri)
    t0 = time.perf_counter()
    planner = ContactPlanner.from_config(cfg, model)
    setup_s = time.perf_counter() - t0
    result = planner.plan()
    sols = result.search.solutions
    timings = {
        "first_solution_s": sols[0].found_at_s if sols else None,
        "planning_s": result.search.elapsed_s,
        "dynamics_s": result.dynamics_s,
        "setup_s": setup_s,
        "heuristic_s": planner.heuristic_build_s,
        "oracle_s": planner.oracle.time_s,
    }
    optimizer = planner.optimizer
    data = plan_to_dict(
        result,
        planner.env,
        planner.robot,
        planner=str(cfg.planner.name),
        seed=int(cfg.seed),
        model=cfg.get("model"),
        timings=timings,
        dt=float(optimizer.config.dt) if optimizer is not None else 0.2,
    )
    out = Path(str(cfg.out))
    write_plan(data, out)
    data["files"] = {"plan": str(out)}
    if cfg.get("viewer", True):
        from planner.viewer import render_plan

        html, png = render_plan(planner.env, planner.robot, result, out.with_suffix(""))
        data["files"].update(html=str(html), png=str(png))
    return data


@hydra.main(version_base="1.3", config_path="../conf", config_name="plan")
def main(cfg: DictConfig) -> None:
    print(summary(call_or_exit(run, cfg)))


if __name__ == "__main__":
    main()
