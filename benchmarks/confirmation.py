"""Whole-sequence confirmation of learned plans: cold, on a fixed plan set, or as planned.

    OMP_NUM_THREADS=1 python benchmarks/confirmation.py [--repeat 3]
    OMP_NUM_THREADS=1 python benchmarks/confirmation.py [--converged] --screen '{"v": {...}}'
    OMP_NUM_THREADS=1 python benchmarks/confirmation.py --planned [--seeds 15] [--latest 3]
    python benchmarks/confirmation.py --make outputs/corridor*.json   # refresh the plan set

A learned plan is confirmed by ``CentroidalOptimizer.solve_sequence`` on its stances, from the
scene's start CoM at rest (``ContactPlanner.optimize``). By default each confirmation runs in a
new process with a new optimizer, so that it pays everything the first confirmation after
start-up pays (stage functions, composition, nlpsol set-up, plugin loading), and is timed from
the call: ``wall_s`` = ``build_s`` + ``solve_s`` + assembly and the physics check; ``cpu_s`` is
the same span's process CPU time (less sensitive to other jobs on a shared machine). The default
(Ipopt refining a linear solve only where its residual asks, stopping at the agreement gate's
accuracy: ``SEQUENCE_IPOPT``) is interleaved with ``VARIANTS``; each confirmation reports its
minor page faults, and each variant its paired wall time over the default's (same plan, same
round). The plans, ``benchmarks/data/confirmation_plans.json``, are the first 25 contacts of
plans of the learned planner (``time_limit=10``) on rubble_corridor seeds 0, 3, 6 and 11 (the
seeds up to 11 whose plans had at least 25 contacts and whose 25-contact prefix is feasible;
seed 0 is ``make demo``'s plan). Ends with one JSON line.

``--screen JSON`` screens Ipopt options for sequences instead (docs/optimizer.md): every variant
solves the plans and their first 6, 10, 14 and 18 stances in one process, and what it prints is
iteration counts, verdicts and objectives, which load does not move; ``--converged`` puts the
variants over the solve to Ipopt's tolerance (no acceptable stop).

``--planned`` confirms the solutions of the learned planner instead: for scene seeds 0..N-1 of
rubble_field and rubble_corridor, ANA* with the bundled default model (paper60 steps, 300
expansions or 10 s) finds contact sequences, and the latest ``--latest`` of each are confirmed
by the default and the converged solve in one process, interleaved (wall times, build included;
none a first call after start-up). It prints each sequence and the default's agreement with the
converged solve: verdicts and, on sequences both confirm, the share within the agreement gate
(1e-3 relative objective, every knot's CoM within 1 mm and velocity within 1 mm/s).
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


#: variants of the confirmation: ``sequences.ipopt`` (None: the default ``SEQUENCE_IPOPT``;
#: "refine": ``SEQUENCE_REFINE`` alone, the solve run to Ipopt's tolerance; {}: that solve with
#: Ipopt's own refinement); ``plain_malloc`` leaves glibc's allocator as it is (heap.py off)
VARIANTS = {"default": None, "converged": "refine", "plain_ipopt": {}, "plain_malloc": None}


def confirm(plan: dict, variant: str = "default") -> dict:
    """Confirm one plan with a new optimizer in a ``VARIANTS`` setting; times [s] of the whole
    call and of its parts, and the result (objective, final CoM [m])."""
    from planner.optimizer import CentroidalOptimizer
    from planner.optimizer.sequence import SEQUENCE_REFINE
    from planner.robot import Robot

    if variant == "plain_malloc":  # a fresh process: decided at its first confirmation
        os.environ["DYNCONTACT_KEEP_MALLOC"] = "1"
    f0 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    t0, c0 = time.perf_counter(), time.process_time()
    opt = CentroidalOptimizer(Robot())
    ipopt = VARIANTS[variant]
    if ipopt is not None:
        opt.sequences.ipopt = dict(SEQUENCE_REFINE) if ipopt == "refine" else ipopt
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


def confirmation_benchmark(path: str | Path = PLANS, repeat: int = 3, verbose: bool = True) -> dict:
    """Confirm every plan ``repeat`` times, each in a new process; print per-plan figures and
    median / p90 over all confirmations. Returns the summary (``confirmation_25_s`` is the median
    wall time, build included)."""
    plans = json.loads(Path(path).read_text())["plans"]
    variants = list(VARIANTS)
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
    from planner.optimizer.sequence import SEQUENCE_REFINE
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


def planned_confirmations(seeds: int, latest: int) -> dict:
    """Plan scene seeds 0..``seeds``-1 of each scene with the learned planner and confirm the
    latest ``latest`` solutions of each with the default and the converged solve, interleaved;
    print each sequence and return the summary (:func:`planned_summary`)."""
    from models.resolve import resolve_model
    from planner.bundle import load_bundle
    from planner.contact_planner import ContactPlanner, PlannerParams
    from planner.optimizer import CentroidalOptimizer
    from planner.optimizer.sequence import SEQUENCE_REFINE
    from planner.oracles import make_oracle
    from planner.robot import Robot
    from planner.scenes import make_scene
    from planner.transitions import TransitionModel

    robot = Robot()
    bundle = load_bundle(resolve_model("default"))
    params = PlannerParams(time_limit=10.0, max_expansions=300, max_sequences=latest)
    opts = {"default": CentroidalOptimizer(robot), "converged": CentroidalOptimizer(robot)}
    opts["converged"].sequences.ipopt = dict(SEQUENCE_REFINE)
    rows = []
    for scene in ("rubble_field", "rubble_corridor"):
        for seed in range(seeds):
            env = make_scene(scene, seed=seed)
            tm = TransitionModel.from_config(env, robot, "paper60")
            oracle = make_oracle("learned", robot=robot, optimizer=opts["default"], bundle=bundle)
            cp = ContactPlanner(env, robot, tm, oracle, params, opts["default"], seed=seed)
            for sol in cp.search().solutions[-latest:]:
                stances = [s.stance for s in sol.state.path()]
                out = {}
                for name, opt in opts.items():
                    t0 = time.perf_counter()
                    r = opt.solve_sequence(stances, cp.start_com, np.zeros(3))
                    tr = r.trajectory
                    knots = (tr.com, tr.lin_mom / robot.mass) if tr is not None else (None, None)
                    out[name] = (r.feasible, r.objective, time.perf_counter() - t0, r.iterations)
                    out[name] += knots
                rows.append(out)
                cells = "  ".join(
                    f"{k}: {'ok ' if v[0] else 'NO '} {v[2]:.3f} s {v[3]:3d} it {v[1]:.7g}"
                    for k, v in out.items()
                )
                print(f"{scene:16s} seed {seed:3d} stances {len(stances):3d}  {cells}", flush=True)
    return planned_summary(rows)


def planned_summary(rows: list[dict]) -> dict:
    """The default against the converged solve over the sequences (each row: name -> (feasible,
    objective, wall [s], iterations, CoM per knot [m], velocity per knot [m/s])): same verdicts
    and, on those both confirm, the share within the agreement gate and the largest
    differences; iterations and the median / p90 of the per-sequence wall ratio."""
    from optimizer import TOL_COM, TOL_OBJ, TOL_VEL  # benchmarks/optimizer.py

    both = [r for r in rows if r["default"][0] and r["converged"][0]]
    rel = np.array(
        [abs(r["default"][1] - r["converged"][1]) / abs(r["converged"][1]) for r in both]
    )
    com = np.array([np.abs(r["default"][4] - r["converged"][4]).max() for r in both])
    vel = np.array([np.abs(r["default"][5] - r["converged"][5]).max() for r in both])
    ok = (rel <= TOL_OBJ) & (com <= TOL_COM) & (vel <= TOL_VEL)
    ratio = [r["default"][2] / r["converged"][2] for r in rows] or [1.0]
    return {
        "sequences": len(rows),
        "same_verdict": sum(r["default"][0] == r["converged"][0] for r in rows),
        "feasible_default": sum(r["default"][0] for r in rows),
        "feasible_converged": sum(r["converged"][0] for r in rows),
        "gate_share": round(float(ok.mean()), 4) if both else None,
        "max_rel_objective_diff": float(rel.max(initial=0.0)),
        "max_com_diff_m": float(com.max(initial=0.0)),
        "max_vel_diff_m_s": float(vel.max(initial=0.0)),
        "iterations_default": sum(r["default"][3] for r in rows),
        "iterations_converged": sum(r["converged"][3] for r in rows),
        "wall_default_s": round(sum(r["default"][2] for r in rows), 2),
        "wall_converged_s": round(sum(r["converged"][2] for r in rows), 2),
        "wall_default_over_converged_median": round(float(np.percentile(ratio, 50)), 3),
        "wall_default_over_converged_p90": round(float(np.percentile(ratio, 90)), 3),
    }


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
    ap.add_argument("--planned", action="store_true", help="confirm learned-planner solutions")
    ap.add_argument("--seeds", type=int, default=15, help="--planned: scene seeds per scene")
    ap.add_argument("--latest", type=int, default=3, help="--planned: solutions per seed")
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
    if args.planned:
        out = planned_confirmations(args.seeds, args.latest)
        print(
            f"{out['sequences']} sequences: same verdict on {out['same_verdict']}, within the "
            f"gate on {out['gate_share']} of those both confirm; iterations "
            f"{out['iterations_default']} against {out['iterations_converged']}; wall median "
            f"x{out['wall_default_over_converged_median']}"
        )
        print(json.dumps(out))
        return
    print(json.dumps(confirmation_benchmark(args.plans, args.repeat)))


if __name__ == "__main__":
    sys.exit(main())
