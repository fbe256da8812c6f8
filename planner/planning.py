"""Plan a scene from a composed plan config (conf/plan.yaml): build, search, optimize, write.

The library half of ``python planner/run.py``; the entry point resolves ``model=`` to a bundle
folder (the only place where the model registry meets the planner) and calls :func:`plan`.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from hydra.utils import get_method, instantiate
from omegaconf import DictConfig, OmegaConf


def _instantiate(node, **kwargs):
    """``hydra.utils.instantiate``, but a DyncontactError raised by the target (an unknown scene,
    an unknown solver) comes out as itself: Hydra would wrap it in an InstantiationException,
    which the entry points' error handling does not know."""
    from hydra.errors import InstantiationException

    from planner.errors import DyncontactError

    try:
        return instantiate(node, **kwargs)
    except InstantiationException as exc:
        cause = exc.__cause__
        while cause is not None and not isinstance(cause, DyncontactError):
            cause = cause.__cause__
        if cause is None:
            raise
        raise cause from exc


def build_scene(cfg: DictConfig):
    """(env, robot, optimizer) of a composed plan config; optimizer None without one."""
    env = _instantiate(cfg.env)
    robot = _instantiate(cfg.robot)
    optimizer = _instantiate(cfg.optimizer, robot=robot) if cfg.get("optimizer") else None
    return env, robot, optimizer


def build(cfg: DictConfig, model: str | Path | None = None):
    """(env, robot, optimizer, ContactPlanner) from a composed plan config.

    Args:
        cfg: the plan config (env, robot, optimizer, transitions, planner, seed).
        model: the learned oracle's bundle folder (``planner=learned``), else None.
    """
    from planner.contact_planner import ContactPlanner, PlannerParams
    from planner.transitions import TransitionModel

    env, robot, optimizer = build_scene(cfg)
    transitions = TransitionModel.from_config(
        env, robot, OmegaConf.to_container(cfg.transitions, resolve=True)
    )
    oracle_cfg = OmegaConf.to_container(cfg.planner.oracle, resolve=True)
    # the oracle factory gets live objects (robot, optimizer): call _target_ ourselves
    factory = get_method(oracle_cfg.pop("_target_", "planner.oracles.make_oracle"))
    model = None if model is None else str(model)
    oracle = factory(robot=robot, optimizer=optimizer, model=model, **oracle_cfg)
    params = PlannerParams.from_config(OmegaConf.to_container(cfg.planner, resolve=True))
    planner = ContactPlanner(env, robot, transitions, oracle, params, optimizer, seed=int(cfg.seed))
    return env, robot, optimizer, planner


def plan(cfg: DictConfig, model: str | Path | None = None) -> dict:
    """Plan, optimize, write the plan file and viewer files; returns the plan dictionary.

    Args:
        cfg: the plan config.
        model: the learned oracle's bundle folder, else None.
    """
    from planner.plan import plan_to_dict, write_plan

    t0 = time.perf_counter()
    env, robot, optimizer, planner = build(cfg, model)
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
    dt = float(optimizer.config.dt) if optimizer is not None else 0.2
    data = plan_to_dict(
        result,
        env,
        robot,
        planner=str(cfg.planner.name),
        seed=int(cfg.seed),
        model=cfg.get("model"),
        timings=timings,
        dt=dt,
    )
    out = Path(str(cfg.out))
    write_plan(data, out)
    data["files"] = {"plan": str(out)}
    if cfg.get("viewer", True):
        data["files"].update(_render(env, robot, result, out))
    return data


def _render(env, robot, result, out: Path) -> dict:
    try:
        from planner.viewer import render
    except ImportError as exc:  # plotly/matplotlib missing: the plan file is still written
        print(f"viewer unavailable ({exc}); skipping the HTML/PNG files", file=sys.stderr)
        return {}
    import numpy as np

    path = result.path()
    contacts = list(path[0].stance.contacts) if path else list(env.start.contacts)
    contacts += [s.move[1] for s in path[1:] if s.move and s.move[1] is not None]
    paths = {}
    if path:
        paths["predicted CoM"] = np.array([s.com for s in path])
    traj = getattr(result.sequence, "trajectory", None)
    if traj is not None and np.all(np.isfinite(traj.com)):
        paths["optimized CoM"] = traj.com
    html, png = render(env, out.with_suffix(""), contacts=contacts, com_paths=paths, robot=robot)
    return {"html": str(html), "png": str(png)}


def summary(data: dict) -> str:
    """One screen of text about a plan dictionary."""
    t = data["timings"]

    def s(x, fmt="{:.3f} s"):
        return "-" if x is None else fmt.format(x)

    lines = [
        f"dyncontact plan: env={data['env']} planner={data['planner']} seed={data['seed']}",
        f"  success:        {data['success']}  ({data['message']})",
        f"  solutions:      {len(data['solutions'])} improving; contacts in the plan: "
        f"{len(data['contacts'])}; sequences optimized: {data['tested_sequences']}",
        f"  first solution: {s(t['first_solution_s'])}",
        f"  planning time:  {s(t['planning_s'])}  ({data['search']['expansions']} expansions)",
        f"  dynamics time:  {s(t['dynamics_s'])}",
        f"  objective:      {s(data['dynamics']['objective'], '{:.2f}')}",
    ]
    if data["solutions"]:
        costs = ", ".join(f"{x['cost']:.2f}@{x['found_at_s']:.2f}s" for x in data["solutions"][-5:])
        lines.append(f"  costs (last 5): {costs}")
    for k, v in data.get("files", {}).items():
        lines.append(f"  {k + ':':15} {v}")
    return "\n".join(lines)
