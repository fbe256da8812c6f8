"""The learned planner on the paper's scenes: time to a first dynamically feasible plan.

    python benchmarks/learned_planner.py [--model default] [--seeds 20]
        [--search-s 2] [--optimizer-seeds 5] [--optimizer-time-limit 60]

For each rubble_field seed, the trial of planner/experiments/trial.py (the protocol of
``planner/evaluate.py``): ANA* with the learned oracle (paper60 steps, Dijkstra heuristic,
epsilon 0.1) searches for ``--search-s``; its solutions are given, in the order found, to the
whole-sequence dynamics optimization until one is feasible. Keys of the final JSON line:

- ``first_confirmed_median_s`` / ``_p90_s``: the first confirmed plan, timed as the search time
  of the accepted solution plus the wall of every confirmation up to it (builds included); a
  seed without one counts as the budget ``--search-s``. ``successes``: seeds whose reported plan
  (latest to first, the paper's order) is dynamically feasible; ``dynamics_confirmed``: seeds
  with a first confirmed plan.
- ``first_feasible_median_s`` / ``_p90_s``: when the search *found* the solution the
  confirmation accepts (no confirmation time: not yet a plan in hand), failures as the budget.
- ``first_solution_median_s``: the first (unconfirmed) solution, failures as the budget.
- ``optimizer_oracle_ratio``: on the first ``--optimizer-seeds`` seeds the optimizer-oracle
  planner (the optimizer on every edge) runs the same trial with ``--optimizer-time-limit``; the
  ratio is its median first confirmed time over the learned planner's on the same seeds, each
  failure counting as its planner's budget, measured in this process.

wide_gap (large_step set) and steep_slope are planned with the learned and quasi-static planners.
"""

from __future__ import annotations

import argparse
import json
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")


from models.resolve import resolve_model
from planner.bundle import load_bundle
from planner.contact_planner import ContactPlanner, PlannerParams
from planner.experiments.aggregate import median_with_budget, percentile_with_budget
from planner.experiments.trial import search_trial
from planner.optimizer import CentroidalOptimizer
from planner.oracles import make_oracle
from planner.robot import Robot
from planner.scenes import make_scene
from planner.transitions import TransitionModel

ROBOT = Robot()


def planner_for(scene, seed, kind, bundle, opt, steps="paper60", **scene_kw):
    env = (
        make_scene(scene, seed=seed, **scene_kw)
        if "seed" in _params(scene)
        else make_scene(scene, **scene_kw)
    )
    tm = TransitionModel.from_config(env, ROBOT, steps)
    oracle = make_oracle(kind, robot=ROBOT, optimizer=opt, bundle=bundle)
    return ContactPlanner(env, ROBOT, tm, oracle, PlannerParams(), opt, seed=seed)


def _params(scene):
    import inspect

    from planner.scenes import SCENES

    return inspect.signature(SCENES[scene]).parameters


def first_feasible(planner, search_s: float) -> dict:
    """The experiments' trial (planner/experiments/trial.py) plus the old benchmark's keys."""
    r = search_trial(planner, name="learned", time_limit=search_s)
    i = r["first_confirmed_index"]
    return {
        **r,
        "first_feasible_s": r["solutions"][i]["found_at_s"] if i is not None else None,
        "tested": len(r["confirmations"]),
    }


def stats(v, budget: float):
    """(median, p90) over all trials, a failure (None) counting as ``budget`` [s]."""
    v = list(v)
    return median_with_budget(v, budget), percentile_with_budget(v, budget, 90)


def learned_rows(args, bundle, opt) -> list[dict]:
    rows = []
    for seed in range(args.seeds):
        r = first_feasible(planner_for("rubble_field", seed, "learned", bundle, opt), args.search_s)
        rows.append(r)
        print(
            f"rubble_field seed {seed:2d}: first solution {r['first_solution_s']}, first "
            f"confirmed {r['first_confirmed_s']} s (found at {r['first_feasible_s']} s; "
            f"{r['tested']} confirmation(s), {r['expansions']} expansions)",
            flush=True,
        )
    return rows


def optimizer_oracle(args, rows, bundle, opt) -> dict:
    """The optimizer-oracle planner's trials on the first seeds and the ratio (module doc)."""
    out = {k: [] for k in ("opt_sol", "opt_conf", "learned_sol", "learned_conf")}
    for seed in range(min(args.optimizer_seeds, args.seeds)):
        p = planner_for("rubble_field", seed, "optimizer", bundle, opt)
        r = search_trial(p, name="optimizer", time_limit=args.optimizer_time_limit)
        out["opt_sol"].append(r["first_solution_s"])
        out["opt_conf"].append(r["first_confirmed_s"])
        out["learned_sol"].append(rows[seed]["first_solution_s"])
        out["learned_conf"].append(rows[seed]["first_confirmed_s"])
        print(
            f"optimizer oracle seed {seed}: first solution {r['first_solution_s']} s, first "
            f"confirmed {r['first_confirmed_s']} s (learned {rows[seed]['first_confirmed_s']} s)",
            flush=True,
        )
    opt_med = median_with_budget(out["opt_conf"], args.optimizer_time_limit)
    learned_med = median_with_budget(out["learned_conf"], args.search_s)
    out["ratio"] = opt_med / learned_med if opt_med is not None and learned_med else None
    return out


def other_scenes(bundle, opt) -> dict:
    scenes = {}
    for scene, steps in (("wide_gap", "large_step"), ("steep_slope", "paper60")):
        for kind in ("learned", "quasi_static"):
            p = planner_for(scene, 0, kind, bundle, opt, steps=steps)
            res = p.plan(10.0)
            scenes[f"{scene}_{kind}"] = {
                "success": bool(res.success),
                "solutions": len(res.search.solutions),
                "message": res.message,
            }
            print(f"{scene} {kind}: {res.message}", flush=True)
    return scenes


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--model",
        default="default",
        help="a bundle folder, registered model or zoo name (models.resolve)",
    )
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--search-s", type=float, default=2.0)
    ap.add_argument("--optimizer-seeds", type=int, default=5)
    ap.add_argument("--optimizer-time-limit", type=float, default=60.0)
    args = ap.parse_args()
    bundle = load_bundle(resolve_model(args.model))
    opt = CentroidalOptimizer(ROBOT)
    rows = learned_rows(args, bundle, opt)
    oo = optimizer_oracle(args, rows, bundle, opt)
    budget = args.search_s
    med, p90 = stats((r["first_feasible_s"] for r in rows), budget)
    conf_med, conf_p90 = stats((r["first_confirmed_s"] for r in rows), budget)
    summary = {
        "trials": len(rows),
        "first_feasible_median_s": med,
        "first_feasible_p90_s": p90,
        "first_confirmed_median_s": conf_med,
        "first_confirmed_p90_s": conf_p90,
        "successes": sum(r["dynamics_success"] for r in rows),
        "first_solution_median_s": stats((r["first_solution_s"] for r in rows), budget)[0],
        "dynamics_confirmed": sum(r["confirmed"] for r in rows),
        "optimizer_oracle_ratio": oo["ratio"],
        "optimizer_oracle_first_solution_s": oo["opt_sol"],
        "optimizer_oracle_first_confirmed_s": oo["opt_conf"],
        "learned_first_solution_s_same_seeds": oo["learned_sol"],
        "learned_first_confirmed_s_same_seeds": oo["learned_conf"],
        "optimizer_time_limit_s": args.optimizer_time_limit,
        "search_s": budget,
        "scenes": other_scenes(bundle, opt),
    }
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
