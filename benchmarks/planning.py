"""Quasi-static planner speed: expansions per second and time to the first solution.

    python benchmarks/planning.py [--seeds 10] [--time-limit 5] [--scenes NAME ...]

Runs the quasi-static planner (paper60 steps, Dijkstra heuristic, epsilon 0.1) on each scene for
each seed and reports the median and p90 of expansions/s and of the first-solution time, plus the
split of one expansion's time (transitions, static-balance LP, rest). The last line is one JSON
object with those figures.
"""

from __future__ import annotations

import argparse
import json
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from planner.contact_planner import ContactPlanner, PlannerParams
from planner.oracles import QuasiStaticOracle
from planner.robot import Robot
from planner.scenes import make_scene
from planner.transitions import TransitionModel


class TimedTransitions:
    """Wraps a TransitionModel and accumulates the candidate-generation time [s]."""

    def __init__(self, model: TransitionModel):
        self.model, self.time_s = model, 0.0

    def candidates(self, stance):
        t0 = time.perf_counter()
        out = self.model.candidates(stance)
        self.time_s += time.perf_counter() - t0
        return out

    @property
    def max_travel(self):
        return self.model.max_travel


def one(scene: str, seed: int, time_limit: float) -> dict:
    robot = Robot()
    env = make_scene(scene, seed=seed)
    tm = TimedTransitions(TransitionModel.from_config(env, robot, "paper60"))
    oracle = QuasiStaticOracle(robot)
    planner = ContactPlanner(
        env, robot, tm, oracle, PlannerParams(time_limit=time_limit), seed=seed
    )
    res = planner.search()
    first = res.solutions[0].found_at_s if res.solutions else None
    return {
        "scene": scene,
        "seed": seed,
        "expansions": res.expansions,
        "expansions_per_s": res.expansions / res.elapsed_s,
        "first_solution_s": first,
        "solutions": len(res.solutions),
        "elapsed_s": res.elapsed_s,
        "heuristic_s": planner.heuristic_build_s,
        "transitions_s": tm.time_s,
        "lp_s": oracle.time_s,
    }


def stats(values) -> dict:
    v = np.array([x for x in values if x is not None], dtype=float)
    if len(v) == 0:
        return {"median": None, "p90": None}
    return {"median": float(np.median(v)), "p90": float(np.percentile(v, 90))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=5.0, help="search budget per run [s]")
    ap.add_argument("--scenes", nargs="+", default=["rubble_field", "rubble_corridor"])
    args = ap.parse_args()
    summary: dict = {
        "planner": "quasi_static",
        "seeds": args.seeds,
        "time_limit_s": args.time_limit,
    }
    for scene in args.scenes:
        rows = [one(scene, s, args.time_limit) for s in range(args.seeds)]
        for r in rows:
            print(
                f"{scene} seed {r['seed']}: {r['expansions_per_s']:.0f} exp/s, first solution "
                f"{r['first_solution_s'] if r['first_solution_s'] is not None else '-'} s, "
                f"{r['solutions']} solutions",
                flush=True,
            )
        e, f = (
            stats(r["expansions_per_s"] for r in rows),
            stats(r["first_solution_s"] for r in rows),
        )
        tot = sum(r["elapsed_s"] for r in rows)
        summary[scene] = {
            "expansions_per_s_median": e["median"],
            "expansions_per_s_p90": e["p90"],
            "first_solution_s_median": f["median"],
            "first_solution_s_p90": f["p90"],
            "solved": sum(r["first_solution_s"] is not None for r in rows),
            "share_transitions": sum(r["transitions_s"] for r in rows) / tot,
            "share_lp": sum(r["lp_s"] for r in rows) / tot,
            "heuristic_build_s_median": stats(r["heuristic_s"] for r in rows)["median"],
        }
        print(f"{scene}: {json.dumps(summary[scene])}", flush=True)
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
