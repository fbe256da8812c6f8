"""Planner speed: expansions per second and time to the first solution, quasi-static and learned.

    python benchmarks/planning.py [--planners quasi_static learned] [--model default]
        [--seeds 10] [--time-limit 5] [--scenes NAME ...]

Runs each planner's search (Dijkstra heuristic, epsilon 0.1; paper60 steps, large_step on
wide_gap) on each scene for each seed (a scene without a seed, such as steep_slope, is the same
scene each time, the search seeded) and reports per planner and scene the median and p90 of
expansions/s and of the first-solution time, the solved count, and the split of the search's
time (transitions, the oracle: the static-balance LP or the network, the rest). The learned
planner's oracle is ``--model`` (a bundle folder, registered model or zoo name). The time to a
first dynamically feasible plan, the optimizer-oracle planner and the paper's tables are
``planner/evaluate.py``'s (``experiment=fig8``, ``planners=[learned,optimizer]``). The last line
is one JSON object, the figures under ``<planner>.<scene>``.
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from planner.contact_planner import ContactPlanner, PlannerParams
from planner.oracles import make_oracle
from planner.robot import Robot
from planner.scenes import SCENES, make_scene
from planner.transitions import TransitionModel

#: the transition set of a scene where it is not paper60
STEPS = {"wide_gap": "large_step"}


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


def scene(name: str, seed: int):
    """The scene ``name`` with scene seed ``seed`` where it takes one."""
    seeded = "seed" in inspect.signature(SCENES[name]).parameters
    return make_scene(name, seed=seed) if seeded else make_scene(name)


def one(name: str, seed: int, time_limit: float, kind: str, bundle=None) -> dict:
    """One search of planner ``kind`` (``quasi_static`` or ``learned`` with ``bundle``)."""
    robot = Robot()
    env = scene(name, seed)
    tm = TimedTransitions(TransitionModel.from_config(env, robot, STEPS.get(name, "paper60")))
    oracle = make_oracle(kind, robot=robot, bundle=bundle)
    planner = ContactPlanner(
        env, robot, tm, oracle, PlannerParams(time_limit=time_limit), seed=seed
    )
    res = planner.search()
    first = res.solutions[0].found_at_s if res.solutions else None
    return {
        "scene": name,
        "seed": seed,
        "expansions": res.expansions,
        "expansions_per_s": res.expansions / res.elapsed_s,
        "first_solution_s": first,
        "solutions": len(res.solutions),
        "elapsed_s": res.elapsed_s,
        "heuristic_s": planner.heuristic_build_s,
        "transitions_s": tm.time_s,
        "oracle_s": oracle.time_s,
    }


def stats(values) -> dict:
    v = np.array([x for x in values if x is not None], dtype=float)
    if len(v) == 0:
        return {"median": None, "p90": None}
    return {"median": float(np.median(v)), "p90": float(np.percentile(v, 90))}


def summarize(rows: list[dict]) -> dict:
    """The figures of one planner on one scene from its searches."""
    e, f = (
        stats(r["expansions_per_s"] for r in rows),
        stats(r["first_solution_s"] for r in rows),
    )
    tot = sum(r["elapsed_s"] for r in rows)
    return {
        "expansions_per_s_median": e["median"],
        "expansions_per_s_p90": e["p90"],
        "first_solution_s_median": f["median"],
        "first_solution_s_p90": f["p90"],
        "solved": sum(r["first_solution_s"] is not None for r in rows),
        "share_transitions": sum(r["transitions_s"] for r in rows) / tot,
        "share_oracle": sum(r["oracle_s"] for r in rows) / tot,
        "heuristic_build_s_median": stats(r["heuristic_s"] for r in rows)["median"],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--planners", nargs="+", default=["quasi_static", "learned"])
    ap.add_argument("--model", default="default", help="the learned planner's model")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=5.0, help="search budget per run [s]")
    ap.add_argument("--scenes", nargs="+", default=["rubble_field", "rubble_corridor"])
    args = ap.parse_args()
    bundle = None
    if "learned" in args.planners:
        from models.resolve import resolve_model
        from planner.bundle import load_bundle

        bundle = load_bundle(resolve_model(args.model))
    summary: dict = {"seeds": args.seeds, "time_limit_s": args.time_limit}
    if bundle is not None:
        summary["model"] = args.model
    for kind in args.planners:
        summary[kind] = {}
        for name in args.scenes:
            rows = [one(name, s, args.time_limit, kind, bundle) for s in range(args.seeds)]
            for r in rows:
                first = r["first_solution_s"]
                print(
                    f"{kind} {name} seed {r['seed']}: {r['expansions_per_s']:.0f} exp/s, first "
                    f"solution {first if first is not None else '-'} s, "
                    f"{r['solutions']} solutions",
                    flush=True,
                )
            summary[kind][name] = summarize(rows)
            print(f"{kind} {name}: {json.dumps(summary[kind][name])}", flush=True)
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
