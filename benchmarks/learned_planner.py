"""The learned planner on the paper's scenes: time to a first dynamically feasible plan.

    python benchmarks/learned_planner.py [--model models/zoo/cdyn-mlp3x256] [--seeds 20]
        [--search-s 2] [--optimizer-seeds 5] [--optimizer-time-limit 60]

For each rubble_field seed: ANA* with the learned oracle (paper60 steps, Dijkstra heuristic,
epsilon 0.1) searches for ``--search-s``; its solutions are then given, in the order found, to the
whole-sequence dynamics optimization; the first one it confirms is the first dynamically feasible
plan, timed by when the search found it. On the first ``--optimizer-seeds`` seeds the
optimizer-oracle planner (the optimizer on every edge) runs too, and the ratio of first-solution
times is measured in this process. wide_gap (large_step set) and steep_slope are planned with the
learned and quasi-static planners. Ends with one JSON line.
"""

from __future__ import annotations

import argparse
import json
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from models.resolve import resolve_model
from planner.bundle import load_bundle
from planner.contact_planner import ContactPlanner, PlannerParams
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


def first_feasible(planner, search_s: float, max_tests: int = 6) -> dict:
    """Search, then confirm solutions in the order found; the first confirmed one counts."""
    res = planner.search(search_s)
    out = {
        "solutions": len(res.solutions),
        "expansions": res.expansions,
        "first_solution_s": res.solutions[0].found_at_s if res.solutions else None,
        "first_feasible_s": None,
        "confirmed": False,
        "tested": 0,
        "dynamics_s": 0.0,
    }
    for sol in res.solutions[:max_tests]:
        stances = [s.stance for s in sol.state.path()]
        seq = planner.optimizer.solve_sequence(stances, planner.start_com, np.zeros(3))
        out["tested"] += 1
        out["dynamics_s"] += seq.solve_time_s
        if seq.feasible:
            out.update(
                first_feasible_s=sol.found_at_s,
                confirmed=True,
                contacts=len(stances) + 1,
                objective=float(seq.objective),
            )
            break
    return out


def stats(v):
    v = np.array([x for x in v if x is not None], dtype=float)
    if not len(v):
        return None, None
    return float(np.median(v)), float(np.percentile(v, 90))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--model",
        default="models/zoo/cdyn-mlp3x256",
        help="a bundle folder, registered model or zoo name (models.resolve)",
    )
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--search-s", type=float, default=2.0)
    ap.add_argument("--optimizer-seeds", type=int, default=5)
    ap.add_argument("--optimizer-time-limit", type=float, default=60.0)
    args = ap.parse_args()
    bundle = load_bundle(resolve_model(args.model))
    opt = CentroidalOptimizer(ROBOT)
    rows = []
    for seed in range(args.seeds):
        r = first_feasible(planner_for("rubble_field", seed, "learned", bundle, opt), args.search_s)
        rows.append(r)
        print(
            f"rubble_field seed {seed:2d}: first solution {r['first_solution_s']}, first "
            f"dynamically feasible {r['first_feasible_s']} s ({r['tested']} tested, "
            f"{r['expansions']} expansions)",
            flush=True,
        )
    med, p90 = stats(r["first_feasible_s"] for r in rows)
    learned_first, optimizer_first = [], []
    for seed in range(min(args.optimizer_seeds, args.seeds)):
        p = planner_for("rubble_field", seed, "optimizer", bundle, opt)
        res = p.search(args.optimizer_time_limit)
        t = res.solutions[0].found_at_s if res.solutions else None
        optimizer_first.append(t)
        learned_first.append(rows[seed]["first_solution_s"])
        print(
            f"optimizer oracle seed {seed}: first solution {t} s "
            f"(learned {rows[seed]['first_solution_s']} s)",
            flush=True,
        )
    pairs = [
        (a, b)
        for a, b in zip(optimizer_first, learned_first, strict=True)
        if a is not None and b is not None
    ]
    ratio = float(np.median([a / b for a, b in pairs])) if pairs else None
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
    summary = {
        "trials": len(rows),
        "first_feasible_median_s": med,
        "first_feasible_p90_s": p90,
        "first_solution_median_s": stats(r["first_solution_s"] for r in rows)[0],
        "dynamics_confirmed": sum(r["confirmed"] for r in rows),
        "optimizer_oracle_ratio": ratio,
        "optimizer_oracle_first_solution_s": optimizer_first,
        "learned_first_solution_s_same_seeds": learned_first,
        "optimizer_time_limit_s": args.optimizer_time_limit,
        "scenes": scenes,
    }
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
