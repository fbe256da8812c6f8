"""One trial of an experiment: search, confirm, optimize, and the record of it.

A trial is (scene, seed, planner[, n_contacts][, mu]). The protocol (paper section VIII):

1. ANA* searches the full budget and keeps every improving solution with the time it was found.
2. **First confirmed plan**: the solutions are given to the whole-sequence optimizer in the
   order found until one is feasible. Its time is the search time at which that solution was
   found plus the wall time of every confirmation up to and including it (each NLP's build
   included): the time an anytime planner that confirms as it goes would hand over a plan.
3. **Reported plan** (Fig. 8): the solutions are optimized from the latest back until one is
   feasible, then ``planner.confirm_best_of - 1`` earlier ones, and the cheapest feasible is
   reported (:meth:`ContactPlanner.optimize`); its count of optimizations is Fig. 8 column 3.
   Results are cached by solution, so no sequence is solved twice between 2 and 3.

All times are [s]; a trial without a confirmed plan has ``first_confirmed_s`` None.
"""

from __future__ import annotations

import os
import time
from dataclasses import asdict, dataclass

import numpy as np

from planner.geometry import rpy_to_matrix
from planner.plan_file import num_contacts, plan_to_dict
from planner.robot import FEET, PALMS


@dataclass(frozen=True)
class Trial:
    """One trial's identity.

    Attributes:
        scene: scene name (conf/env/<scene>.yaml).
        seed: scene and search seed.
        planner: ``quasi_static``, ``learned``, ``optimizer`` (conf/planner/) or ``mip``.
        n_contacts: contacts given to the mixed-integer planner (``mip`` only).
        mu: the scene's friction coefficient (``env.mu``; None: the scene's own).
    """

    scene: str
    seed: int
    planner: str
    n_contacts: int | None = None
    mu: float | None = None

    @property
    def name(self) -> str:
        """File-name-safe id, e.g. ``rubble_field-s003-learned``."""
        tail = f"-n{self.n_contacts}" if self.n_contacts is not None else ""
        tail += f"-mu{self.mu:.2f}" if self.mu is not None else ""
        return f"{self.scene}-s{self.seed:03d}-{self.planner}{tail}"

    def to_dict(self) -> dict:
        return {k: v for k, v in asdict(self).items() if k != "mu" or v is not None}


def confirm_in_order(planner, search, cache: dict) -> dict:
    """Step 2 of the protocol: confirm solutions in the order found until one is feasible.

    Args:
        planner: the ContactPlanner that searched (its optimizer confirms).
        search: the ANA* result.
        cache: solution index -> (SequenceResult, wall [s]), filled here.

    Returns:
        first_confirmed_s [s] (None when none is feasible), first_confirmed_index, tested_first
        (confirmations run in this order).
    """
    spent = 0.0
    for i, sol in enumerate(search.solutions):
        if i not in cache:
            cache[i] = planner.confirm(sol)
        res, wall = cache[i]
        spent += wall
        if res.feasible:
            return {
                "first_confirmed_s": float(sol.found_at_s) + spent,
                "first_confirmed_index": i,
                "tested_first": i + 1,
            }
    return {
        "first_confirmed_s": None,
        "first_confirmed_index": None,
        "tested_first": len(search.solutions),
    }


def feet_inside(env, robot, path) -> bool | None:
    """Whether every foot of every stance of ``path`` lies wholly inside its surface, its support
    rectangle rebuilt from the contact's rpy (None without a path)."""
    feet = [c for s in path for c in s.stance.contacts if c.effector in FEET]
    if not feet:
        return None
    index = {s.id: i for i, s in enumerate(env.surfaces)}
    idx = np.array([index[c.surface] for c in feet])
    R = rpy_to_matrix(np.array([c.rpy for c in feet]))
    pos = np.array([c.position for c in feet])
    return bool(np.all(env.queries.footprint_inside(idx, pos, R, robot.foot_size)))


def search_trial(planner, *, name: str = "", time_limit: float | None = None) -> dict:
    """Search, confirm in the order found, optimize latest to first: a trial's measurements.

    Args:
        planner: a built ContactPlanner with an optimizer.
        name: the planner's name in the plan dictionary.
        time_limit: search budget [s] (None: the planner's params).
    """
    search = planner.search(time_limit)
    cache: dict = {}
    first = confirm_in_order(planner, search, cache)
    result = planner.optimize(search, cache)
    order = list(cache)  # each sequence solved once, in the order they ran
    data = plan_to_dict(
        result, planner.env, planner.robot, planner=name, seed=planner.seed, dt=_dt(planner)
    )
    path = result.path() if result.dynamics_feasible else []
    sols = search.solutions
    return {
        "planning_success": bool(result.planning_success),
        "dynamics_success": bool(result.dynamics_feasible),
        "confirmed": first["first_confirmed_s"] is not None,
        "first_solution_s": float(sols[0].found_at_s) if sols else None,
        **first,
        "search_s": float(search.elapsed_s),
        "expansions": int(search.expansions),
        "solutions": data["solutions"],
        "confirmations": [
            {
                "index": i,
                "wall_s": cache[i][1],
                "feasible": bool(cache[i][0].feasible),
                "status": cache[i][0].status,
                "objective": float(cache[i][0].objective),
            }
            for i in order
        ],
        "tested_sequences": int(result.tested_sequences),
        "dynamics_s": float(result.dynamics_s),
        "chosen_index": result.chosen if result.dynamics_feasible else None,
        "contacts": num_contacts(path) if path else None,
        "feet_inside": feet_inside(planner.env, planner.robot, path),
        "uses_palms": any(c.effector in PALMS for s in path for c in s.stance.contacts)
        if path
        else None,
        "n_intervals": max(len(data["dynamics"]["steps"]) - 1, 0),
        "metrics": data["metrics"],
        # Fig. 10: the oracle's objective per edge (SearchState.d_dyn; 0 for quasi-static)
        "predicted_objective_sum": float(sum(s.d_dyn for s in path)) if path else None,
        "actual_objective": data["dynamics"]["objective"] if path else None,
        "message": result.message,
    }


def _dt(planner) -> float:
    opt = planner.optimizer
    return float(opt.config.dt) if opt is not None else 0.2


def run_job(job: dict) -> dict:
    """Run one trial from a job (a worker's unit); returns its record (not yet written).

    Args:
        job: ``trial`` (Trial.to_dict()), ``config`` (the resolved plan config), ``model`` (the
            bundle folder or None), ``experiment``, ``code_version``, ``machine``; fig7's MIP
            arm also ``mip_options``.
    """
    from omegaconf import OmegaConf

    from planner.contact_planner import ContactPlanner

    os.environ.setdefault("OMP_NUM_THREADS", "1")
    trial = Trial(**job["trial"])
    cfg = OmegaConf.create(job["config"])
    started = time.time()
    t0 = time.perf_counter()
    if trial.planner == "mip":
        from planner.experiments.mip_arm import mip_trial

        body = mip_trial(cfg, trial, job.get("mip_options"))
    else:
        planner = ContactPlanner.from_config(cfg, job.get("model"))
        setup_s = time.perf_counter() - t0
        body = {"setup_s": setup_s, **search_trial(planner, name=trial.planner)}
    return {
        "experiment": job["experiment"],
        "name": trial.name,
        **trial.to_dict(),
        **body,
        "wall_s": time.perf_counter() - t0,
        "started_at": started,
        "budget_s": float(cfg.time_limit),
        "config": job["config"],
        "model": job.get("model"),
        "mip_options": job.get("mip_options"),  # what a resumed run is checked against
        "code_version": job.get("code_version"),
        "machine": job.get("machine"),
    }
