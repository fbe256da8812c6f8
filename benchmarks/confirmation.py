"""Whole-sequence confirmation of learned plans, build included, in a fresh process per solve.

    OMP_NUM_THREADS=1 python benchmarks/confirmation.py [--repeat 3] [--baseline]
    OMP_NUM_THREADS=1 python benchmarks/confirmation.py [--converged] --screen '{"v": {...}}'
    python benchmarks/confirmation.py --make outputs/corridor*.json   # refresh the plan set

A learned plan is confirmed by ``CentroidalOptimizer.solve_sequence`` on its stances, from the
scene's start CoM at rest (``ContactPlanner.optimize``). Each confirmation here runs in a new
process with a new optimizer, so that it pays everything the first confirmation after start-up
pays (stage functions, composition, nlpsol set-up, plugin loading), and is timed from the call:
``wall_s`` = ``build_s`` + ``solve_s`` + assembly and the physics check; ``cpu_s`` is the same
span's process CPU time (less sensitive to other jobs on a shared machine). The default path
(per contact pattern, Ipopt refining a linear solve only where its residual asks, stopping at
the agreement gate's accuracy: ``SEQUENCE_STOP``) is interleaved with the same solve run to
Ipopt's tolerance (``converged``, the default of session 20), the shared mapped build that was
the default before session 20 (``mapped``:
one build per length, Ipopt's refinement), the same with glibc's allocator left as it is
(``mapped_mmap``: ``DYNCONTACT_KEEP_MALLOC=1``, the path before planner.optimizer.heap) and the
per-pattern build with Ipopt's refinement (``patterns_refine``); each confirmation reports its
minor page faults, and each variant its paired wall time over the default's (same plan, same
round). ``--baseline`` also times the per-length SX build
(``sequences.bucket = 0``). The
plans, ``benchmarks/data/confirmation_plans.json``, are the first 25 contacts of plans of the
learned planner (cdyn-mlp3x256, ``time_limit=10``) on rubble_corridor seeds 0, 3, 6 and 11 (the
seeds up to 11 whose plans had at least 25 contacts and whose 25-contact prefix is feasible;
seed 0 is ``make demo``'s plan). Ends with one JSON line.

``--screen JSON`` screens Ipopt options for sequences instead (docs/optimizer.md, *Toward
0.5 s*): every variant solves the plans and their first 6, 10, 14 and 18 stances in one process,
and what it prints is iteration counts, verdicts and objectives, which load does not move;
``--converged`` puts the variants over the solve to Ipopt's tolerance (no acceptable stop).
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import resource
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

PLANS = Path(__file__).with_name("data") / "confirmation_plans.json"


def compact_plan(plan: dict, contacts: int = 25) -> dict:
    """A plan file's confirmation problem: its first ``contacts`` contacts (stances with each
    contact's surface friction) and the start CoM [m]."""
    mu = {s["id"]: float(s["mu"]) for s in plan["surfaces"]}
    stances, seen = [], 0
    for st in plan["stances"]:
        # the start stance's contacts, then one per move that places an effector (not a break)
        seen = len(st) if not stances else seen + int(len(st) >= len(stances[-1]))
        stances.append([_rounded({**c, "mu": mu[c["surface"]]}) for c in st])
        if seen >= contacts:
            break
    return {
        "env": plan["env"],
        "seed": plan["seed"],
        "com": plan["predicted_com"][0],
        "stances": stances,
    }


def _rounded(contact: dict) -> dict:
    """Poses to 1e-10 (m, rad): a smaller file, and the plan is the problem it stores."""
    return {k: [round(v, 10) for v in x] if isinstance(x, list) else x for k, x in contact.items()}


def plan_stances(plan: dict) -> list:
    """Stance objects of a compact plan."""
    from planner.contact import Contact, Stance

    return [
        Stance(
            tuple(
                Contact(c["effector"], c["position"], c["rpy"], c["surface"], c["mu"]) for c in st
            )
        )
        for st in plan["stances"]
    ]


#: sequences' Ipopt options before session 20: ipopt.yaml's (its cap of 50 iterations)
BEFORE = {"max_iter": 50}
#: variants: (sequences.patterns, sequences.bucket, sequences.ipopt); None leaves the default,
#: "refine" is buckets.SEQUENCE_REFINE (imported with the planner, in the confirming process)
VARIANTS = {
    "default": (None, None, None),  # per pattern, no forced refinement, the acceptable stop
    "converged": (None, None, "refine"),  # without the acceptable stop: session 20's default
    "mapped": (False, None, BEFORE),  # one shared build per length, Ipopt's refinement (before)
    "mapped_mmap": (False, None, BEFORE),  # the same, glibc's allocator left as is (heap.py)
    "patterns_refine": (True, None, {}),  # per pattern, Ipopt's refinement
    "sx_per_length": (False, 0, BEFORE),
}


def confirm(plan: dict, variant: str = "patterns") -> dict:
    """Confirm one plan with a new optimizer in a ``VARIANTS`` build; times [s] of the whole
    call and of its parts, and the result (objective, final CoM [m])."""
    from planner.optimizer import CentroidalOptimizer
    from planner.optimizer.buckets import SEQUENCE_REFINE
    from planner.robot import Robot

    if variant == "mapped_mmap":  # a fresh process: decided at its first confirmation
        os.environ["DYNCONTACT_KEEP_MALLOC"] = "1"
    f0 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    t0, c0 = time.perf_counter(), time.process_time()
    opt = CentroidalOptimizer(Robot())
    patterns, bucket, ipopt = VARIANTS[variant]
    ipopt = dict(SEQUENCE_REFINE) if ipopt == "refine" else ipopt
    if patterns is not None:
        opt.sequences.patterns = patterns
    if ipopt is not None:
        opt.sequences.ipopt = ipopt
    if bucket is not None:
        opt.sequences.bucket = bucket
    res = opt.solve_sequence(plan_stances(plan), plan["com"], np.zeros(3))
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return {
        "minor_faults": resource.getrusage(resource.RUSAGE_SELF).ru_minflt - f0,
        "wall_s": wall,
        "cpu_s": cpu,
        "build_s": opt.build_time_s,
        "solve_s": res.solve_time_s,
        "feasible": bool(res.feasible),
        "objective": float(res.objective),
        "iterations": res.iterations,
        "com": res.com.tolist(),
        "intervals": res.trajectory.n_intervals if res.trajectory is not None else None,
    }


def _fresh(job: tuple[dict, str]) -> dict:
    return confirm(*job)


def _stats(rows: list[dict], key: str) -> tuple[float, float]:
    v = np.array([r[key] for r in rows])
    return float(np.median(v)), float(np.percentile(v, 90))


def confirmation_benchmark(
    path: str | Path = PLANS, repeat: int = 3, baseline: bool = False, verbose: bool = True
) -> dict:
    """Confirm every plan ``repeat`` times, each in a new process; print per-plan figures and
    median / p90 over all confirmations. Returns the summary (``confirmation_25_s`` is the median
    wall time, build included)."""
    plans = json.loads(Path(path).read_text())["plans"]
    variants = ["default", "converged", "mapped", "mapped_mmap", "patterns_refine"]
    variants += ["sx_per_length"] * baseline
    rows: dict[str, list[dict]] = {k: [] for k in variants}
    ctx = mp.get_context("spawn")  # a new interpreter: nothing built or loaded before
    for _ in range(repeat):
        for i, plan in enumerate(plans):
            for name in variants:  # interleaved: shared-machine load hits all
                with ctx.Pool(1) as pool:
                    r = pool.apply(_fresh, ((plan, name),))
                rows[name].append({"plan": i, **r})
    out: dict = {"plans": len(plans), "repeat": repeat}
    for name, rs in rows.items():
        med, p90 = _stats(rs, "wall_s")
        out[name] = {"wall_median_s": round(med, 3), "wall_p90_s": round(p90, 3)}
        for key in ("build_s", "solve_s", "cpu_s"):
            out[name][key.replace("_s", "_median_s")] = round(_stats(rs, key)[0], 3)
        out[name]["minor_faults_median"] = int(_stats(rs, "minor_faults")[0])
        out[name]["feasible"] = float(np.mean([r["feasible"] for r in rs]))
        if verbose:
            _print_rows(name, rs, len(plans))
    ref = {r["plan"]: r for r in rows["default"]}  # the default confirmation
    for name in variants:
        if name != "default":
            out[name].update(_agreement(rows[name], ref))
            # paired (same plan, same round): the variant's wall time over the default's
            pairs = zip(rows[name], rows["default"], strict=True)
            ratios = [a["wall_s"] / b["wall_s"] for a, b in pairs]
            out[name]["wall_over_default_median"] = round(float(np.median(ratios)), 3)
            if verbose:
                print(f"{name} / default wall, paired: median x{np.median(ratios):.3f}")
    out["confirmation_25_s"] = out["default"]["wall_median_s"]
    return out


def _agreement(rows: list[dict], ref: dict[int, dict]) -> dict:
    """Largest differences to the reference rows of the same plan: objective (relative), final
    CoM [m], and whether every feasibility verdict is equal."""
    rel = [
        abs(r["objective"] - ref[r["plan"]]["objective"]) / abs(ref[r["plan"]]["objective"])
        for r in rows
    ]
    com = [np.linalg.norm(np.subtract(r["com"], ref[r["plan"]]["com"])) for r in rows]
    same = all(r["feasible"] == ref[r["plan"]]["feasible"] for r in rows)
    return {"max_rel_objective_diff": max(rel), "max_com_diff_m": max(com), "same_verdicts": same}


def _print_rows(name: str, rows: list[dict], n_plans: int) -> None:
    print(
        f"{name}: plan intervals  build_s  solve_s  wall_s   cpu_s  iter   faults  feasible"
        "  objective"
    )
    for i in range(n_plans):
        rs = [r for r in rows if r["plan"] == i]
        b, s, w, c, f = (
            np.median([r[k] for r in rs])
            for k in ("build_s", "solve_s", "wall_s", "cpu_s", "minor_faults")
        )
        r0 = rs[0]
        print(
            f"  {i:4d} {r0['intervals']:9d} {b:8.3f} {s:8.3f} {w:7.3f} {c:7.3f}"
            f" {r0['iterations']:5d} {f:8.0f}  {r0['feasible']!s:8}  {r0['objective']:.9g}"
        )


def screen_options(
    path: str | Path,
    variants: dict[str, dict],
    prefixes=(6, 10, 14, 18),
    converged: bool = False,
) -> dict:
    """Ipopt options for sequences screened by iteration count (which a machine's load does not
    move): each variant (``sequences.ipopt`` over the default's, or over ``SEQUENCE_REFINE``
    alone, the solve to Ipopt's tolerance, if ``converged``) solves every plan and its first
    ``prefixes`` stances in one process, warm; the first variant is the reference. Prints and
    returns per variant the iterations, how many were not feasible, the largest objective
    difference to the reference on problems both solve, and the total solve time [s]."""
    from planner.optimizer import CentroidalOptimizer
    from planner.optimizer.buckets import SEQUENCE_REFINE
    from planner.robot import Robot

    plans = json.loads(Path(path).read_text())["plans"]
    problems = [
        (plan_stances(p)[:k], p["com"]) for p in plans for k in (*prefixes, len(p["stances"]))
    ]
    out: dict = {}
    for name, opts in variants.items():
        opt = CentroidalOptimizer(Robot())
        base = dict(SEQUENCE_REFINE) if converged else opt.sequences.ipopt
        opt.sequences.ipopt = {**base, **opts}
        rs = [opt.solve_sequence(st, com, np.zeros(3)) for st, com in problems]
        ref = out[next(iter(out))]["results"] if out else rs
        rel = [
            abs(a.objective - b.objective) / abs(b.objective)
            for a, b in zip(rs, ref, strict=True)
            if a.feasible and b.feasible
        ]
        out[name] = {
            "iterations": [r.iterations for r in rs],
            "total": sum(r.iterations for r in rs),
            "not_feasible": sum(not r.feasible for r in rs),
            "max_rel_objective_diff": max(rel, default=0.0),
            "solve_s": round(sum(r.solve_time_s for r in rs), 2),
            "results": rs,
        }
        o = out[name]
        print(
            f"{name:24s} iterations {o['total']:4d} {o['iterations']}  not feasible "
            f"{o['not_feasible']}  objective within {o['max_rel_objective_diff']:.1e}  "
            f"solves {o['solve_s']:.2f} s",
            flush=True,
        )
    return {k: {q: v for q, v in o.items() if q != "results"} for k, o in out.items()}


def make_plans(files: list[str], out: Path = PLANS, contacts: int = 25) -> None:
    """Write the compact plan set from plan files of ``planner/run.py``."""
    plans = [compact_plan(json.loads(Path(f).read_text()), contacts) for f in files]
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"contacts": contacts, "plans": plans}, separators=(",", ":")) + "\n")
    print(f"wrote {len(plans)} plans to {out}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plans", default=str(PLANS))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--baseline", action="store_true", help="also time the per-length SX build")
    ap.add_argument("--make", nargs="+", metavar="PLAN_JSON", help="write the plan set")
    ap.add_argument(
        "--screen",
        metavar="JSON",
        help="screen sequences' Ipopt options by iterations instead, e.g. '{\"default\": {}, "
        '"recalc_y": {"recalc_y": "yes"}}\' (the first variant is the reference)',
    )
    ap.add_argument(
        "--converged",
        action="store_true",
        help="with --screen: variants over the solve to Ipopt's tolerance (no acceptable stop)",
    )
    args = ap.parse_args()
    if args.make:
        make_plans(args.make, Path(args.plans))
        return
    if args.screen:
        variants = json.loads(args.screen)
        print(json.dumps(screen_options(args.plans, variants, converged=args.converged)))
        return
    print(json.dumps(confirmation_benchmark(args.plans, args.repeat, args.baseline)))


if __name__ == "__main__":
    sys.exit(main())
