"""Benchmark of the centroidal optimizer: random transitions per contact structure + a sequence.

Usage::

    OMP_NUM_THREADS=1 python benchmarks/optimizer.py            # 200 instances per structure
    OMP_NUM_THREADS=1 python benchmarks/optimizer.py --n 20     # quick run

Solves every instance with the fast path (``--optimizer``, conf/optimizer/fast.yaml), Ipopt as
in ipopt.yaml and the reference (ipopt_reference.yaml: tol 1e-8), interleaved instance by
instance, and prints per structure median / p90 time [ms], iterations and converged fraction of
each; the agreement gate of the fast path with the reference (benchmarks/agreement.py); the
fast path on the reference's infeasible rows; the linear-momentum LP alone on every instance
(its time, and what it certifies among the reference's infeasible and feasible rows); the NLP
build time; the cost of known-infeasible transitions; a 20-transition sequence; option variants
as time ratios against the fast path (same instances, interleaved) and, last, one JSON line with
the headline figures. Transition times are solve times only (the certificates, the solver
calls and a fallback solve included; no NLP build); ``build_s`` and ``sequence_build_s`` are
builds.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np
from agreement import (
    dataset_problems,
    gate,
    load_optimizer,
    momentum_figures,
    print_gate,
    real_infeasible_figures,
    solve_interleaved,
    summarize,
    variant_ratios,
)

from planner.contact import Contact, Stance
from planner.optimizer import CentroidalOptimizer
from planner.problems import flat_stance, nominal_com, tilted_rpy, wall_palm
from planner.robot import Robot

STRUCTURES = ("foot_move", "add_palm", "foot_move_with_palm", "break_palm")


def random_feet(rng: np.random.Generator) -> Stance:
    """Feet side by side, each on a random tilt up to 20 deg, random heading +-0.3 rad."""
    yaw = rng.uniform(-0.3, 0.3)
    base = flat_stance(yaw=yaw)
    contacts = []
    for c in base.contacts:
        tilt = np.deg2rad(20.0) * rng.uniform(-1, 1, 2) * (rng.random() < 0.5)
        pos = c.position + np.array([rng.uniform(-0.05, 0.05), 0.0, rng.uniform(-0.05, 0.05)])
        contacts.append(Contact(c.effector, pos, tilted_rpy(tilt[0], tilt[1], yaw), "g", 0.5))
    return Stance.of(*contacts)


def random_step(rng: np.random.Generator, stance: Stance) -> tuple[str, Contact]:
    e = "left_foot" if rng.random() < 0.5 else "right_foot"
    c = stance[e]
    yaw = stance.feet_yaw()
    d = np.array([rng.uniform(-0.1, 0.4), rng.uniform(-0.05, 0.05), rng.uniform(-0.1, 0.1)])
    dw = np.array(
        [np.cos(yaw) * d[0] - np.sin(yaw) * d[1], np.sin(yaw) * d[0] + np.cos(yaw) * d[1], d[2]]
    )
    tilt = np.deg2rad(20.0) * rng.uniform(-1, 1, 2) * (rng.random() < 0.5)
    return e, Contact(e, c.position + dw, tilted_rpy(tilt[0], tilt[1], yaw), "g", 0.5)


def random_palm(rng: np.random.Generator, stance: Stance) -> Contact:
    e = "left_palm" if rng.random() < 0.5 else "right_palm"
    return wall_palm(
        e, stance, x=rng.uniform(-0.1, 0.3), side=rng.uniform(0.45, 0.55), z=rng.uniform(1.0, 1.3)
    )


def make_problem(rng: np.random.Generator, robot: Robot, kind: str) -> tuple:
    stance = random_feet(rng)
    com = nominal_com(stance, robot) + rng.uniform(-0.03, 0.03, 3)
    vel = rng.uniform(-0.3, 0.3, 3) * np.array([1.0, 1.0, 0.3])
    if kind == "foot_move":
        return stance, random_step(rng, stance), com, vel
    palm = random_palm(rng, stance)
    if kind == "add_palm":
        return stance, (palm.effector, palm), com, vel
    stance = stance.with_contact(palm)
    if kind == "foot_move_with_palm":
        return stance, random_step(rng, stance), com, vel
    return stance, (palm.effector, None), com, vel


def walk_sequence(n_moves: int) -> list[Stance]:
    """Alternating 0.25 m steps (first a half step), feet only, flat ground."""
    stances = [flat_stance()]
    for i in range(n_moves):
        e = ("left_foot", "right_foot")[i % 2]
        prev = stances[-1]
        c = prev[e]
        dx = 0.125 if i == 0 else 0.25
        stances.append(
            prev.with_contact(Contact(e, c.position + np.array([dx, 0.0, 0.0]), c.rpy, "g", 0.5))
        )
    return stances


def run_variant(opt: CentroidalOptimizer, problems: list, warm: bool = False) -> list:
    return opt.solve_transitions(problems, warm_start=warm)


def parse_args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=200, help="instances per contact structure")
    ap.add_argument("--variants-n", type=int, default=60, help="instances per option variant")
    ap.add_argument("--seq-moves", type=int, default=20, help="moves in the sequence")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--optimizer", default="fast", help="conf/optimizer file of the fast path")
    ap.add_argument("--no-variants", action="store_true")
    ap.add_argument(
        "--jit",
        default="off",
        choices=("on", "off"),
        help="on: also solve every instance with the fast path compiled (optimizer.jit=true, the "
        "default cache; the first run on a machine compiles each NLP it meets for 8-20 s, "
        "untimed: about 10 minutes for the 400 real transitions)",
    )
    ap.add_argument(
        "--source",
        default="auto",
        choices=("auto", "dataset", "synthetic"),
        help="dataset: transitions the planner met in tilted_random scenes, every category of "
        "--data (--n per category); synthetic: random stances; auto: dataset when present",
    )
    ap.add_argument("--data", default="datasets/v3")
    return ap.parse_args()


def _line(name: str, s: dict, extra: str = "") -> str:
    return (
        f"{name:22s} median {s['median_ms']:6.1f} ms  p90 {s['p90_ms']:6.1f} ms  "
        f"iter {s['iter_median']:4.0f}  converged {s['converged']:.2f}{extra}"
    )


def per_structure_figures(results: dict, opts: dict) -> tuple[dict, dict]:
    """({optimizer: summary of all its solves}, {structure: rounded summary of the fast path});
    one line per structure and optimizer."""
    totals, per_structure = {}, {}
    for name, by_structure in results.items():
        print(f"{name} ({opts[name].config.solver}):")
        for k, res in by_structure.items():
            s = summarize(res)
            print("  " + _line(k, s))
            if name == "fast":
                per_structure[k] = {key: round(v, 3) for key, v in s.items()}
        totals[name] = summarize([r for res in by_structure.values() for r in res])
        o = opts[name]
        print(
            "  " + _line("all", totals[name], f"  ({o.build_count} builds, {o.build_time_s:.2f} s)")
        )
    return totals, per_structure


def jit_figures(results: dict, opts: dict) -> dict:
    """The compiled fast path against the fast path on the same instances (interleaved): its
    times, its gate against the reference and the share of solves identical to the fast path's
    (verdict, and the primal solution bit for bit)."""
    fast = [r for res in results["fast"].values() for r in res]
    jit = [r for res in results["fast_jit"].values() for r in res]
    same = [
        a.feasible == b.feasible
        and a.solver == b.solver
        and (a.raw is None) == (b.raw is None)
        and (a.raw is None or np.array_equal(a.raw["x"], b.raw["x"]))
        for a, b in zip(fast, jit, strict=True)
    ]
    s, f = summarize(jit), summarize(fast)
    g = gate(results["reference"], results["fast_jit"])
    cache = opts["fast_jit"].compiled
    print(
        f"compiled fast path: median {s['median_ms']:.2f} ms "
        f"(x{s['median_ms'] / f['median_ms']:.3f} the fast path), p90 {s['p90_ms']:.2f} ms "
        f"(x{s['p90_ms'] / f['p90_ms']:.3f}); identical "
        f"to the fast path on {sum(same)} of {len(same)}; vs reference: feasibility "
        f"{g.feasibility_agreement:.4f}, labels {g.label_agreement:.4f}; builds {cache.stats} "
        f"({opts['fast_jit'].build_time_s:.1f} s) in {cache.directory}"
    )
    return {
        "jit_median_ms": round(s["median_ms"], 2),
        "jit_p90_ms": round(s["p90_ms"], 2),
        "jit_speedup": round(f["median_ms"] / s["median_ms"], 3),
        "jit_p90_speedup": round(f["p90_ms"] / s["p90_ms"], 3),
        "jit_identical": round(float(np.mean(same)), 4),
        "jit_feasibility_agreement": round(g.feasibility_agreement, 4),
        "jit_label_agreement": round(g.label_agreement, 4),
        "jit_builds": dict(cache.stats),
        "jit_build_total_s": round(opts["fast_jit"].build_time_s, 2),
    }


def infeasible_figures(opt: CentroidalOptimizer, rng: np.random.Generator, n: int) -> dict:
    """Known infeasible: 1.5-1.9 m steps (the cost of a rejection, iteration cap included)."""
    far = []
    for _ in range(n):
        st = flat_stance(yaw=rng.uniform(-0.3, 0.3))
        c = st["left_foot"]
        yaw = st.feet_yaw()
        d = rng.uniform(1.5, 1.9) * np.array([np.cos(yaw), np.sin(yaw), 0.0])
        new = Contact("left_foot", c.position + d, c.rpy, "g", 0.5)
        far.append((st, ("left_foot", new), nominal_com(st, opt.robot), rng.uniform(-0.3, 0.3, 3)))
    res = run_variant(opt, far)
    s = summarize(res)
    s["certified"] = float(np.mean([r.solver == "reach_certificate" for r in res]))
    print(_line("infeasible (1.5-1.9 m)", s).replace("converged", "wrongly feasible"))
    return s


def sequence_figures(opt: CentroidalOptimizer, n_moves: int) -> tuple[object, float]:
    """(SequenceResult, build time [s]) of an ``n_moves`` walk on flat ground."""
    stances = walk_sequence(n_moves)
    t0 = time.perf_counter()
    opt.sequence_built(10 * n_moves + opt.config.settle_steps)
    build_s = time.perf_counter() - t0
    seq = opt.solve_sequence(stances, nominal_com(stances[0], opt.robot), np.zeros(3))
    print(
        f"sequence of {n_moves} moves: build {build_s:.2f} s, solve {seq.solve_time_s:.3f} s, "
        f"iter {seq.iterations}, feasible {seq.feasible}, objective {seq.objective:.4f}"
    )
    return seq, build_s


def load_problems(args: argparse.Namespace, robot: Robot, rng) -> tuple[dict, bool]:
    use_data = args.source == "dataset" or (
        args.source == "auto" and (Path(args.data) / "category=4").is_dir()
    )
    if use_data:
        print(f"transitions from {args.data} (tilted_random scenes, planner CoM states)")
        return dataset_problems(args.data, args.n, args.seed), True
    print("synthetic transitions (random stances, see make_problem)")
    return {k: [make_problem(rng, robot, k) for _ in range(args.n)] for k in STRUCTURES}, False


def main() -> None:
    args = parse_args()
    robot = Robot()
    rng = np.random.default_rng(args.seed)
    problems, use_data = load_problems(args, robot, rng)
    opts = {
        "fast": load_optimizer(robot, args.optimizer),
        "ipopt": load_optimizer(robot, "ipopt"),
        "reference": load_optimizer(robot, "ipopt_reference"),
    }
    if args.jit == "on":
        opts["fast_jit"] = load_optimizer(robot, args.optimizer, jit=True)
    opt = opts["fast"]
    t0 = time.perf_counter()
    opt.built(10, [(True, True, False, False)] * 5 + [(True, False, False, False)] * 5)
    build_s = time.perf_counter() - t0
    print(f"NLP build (10 intervals, one structure): {build_s * 1e3:.0f} ms")
    results = solve_interleaved(opts, problems)
    totals, per_structure = per_structure_figures(results, opts)
    g = gate(results["reference"], results["fast"])
    print_gate(args.optimizer, g)
    jit = jit_figures(results, opts) if "fast_jit" in opts else {}
    real_inf = real_infeasible_figures(results["reference"], results["fast"])
    momentum = momentum_figures(opt, problems, results["reference"])
    infeasible = infeasible_figures(opt, rng, max(4, args.n // 10))
    seq, seq_build_s = sequence_figures(opt, args.seq_moves)
    ratios = {}
    if not args.no_variants:
        per = max(1, min(args.variants_n // len(problems), args.n))
        subset = [p for k in problems for p in problems[k][:per]]
        ref_sub = [r for k in problems for r in results["reference"][k][:per]]
        ratios = variant_ratios(opt, subset, ref_sub, args.optimizer)
    fast, ipopt, ref = totals["fast"], totals["ipopt"], totals["reference"]
    from confirmation import confirmation_benchmark  # benchmarks/confirmation.py

    print(
        json.dumps(
            {
                "n_per_structure": args.n,
                "source": "dataset" if use_data else "synthetic",
                "optimizer": args.optimizer,
                "transition_median_ms": round(fast["median_ms"], 2),
                "transition_p90_ms": round(fast["p90_ms"], 2),
                "transition_mean_ms": round(fast["mean_ms"], 2),
                "ipopt_mean_ms": round(ipopt["mean_ms"], 2),
                "transition_iter_median": fast["iter_median"],
                "converged_fraction": round(fast["converged"], 4),
                "reference_median_ms": round(ref["median_ms"], 2),
                "ipopt_median_ms": round(ipopt["median_ms"], 2),
                "ipopt_p90_ms": round(ipopt["p90_ms"], 2),
                "speedup": round(ipopt["median_ms"] / fast["median_ms"], 2),
                "feasibility_agreement": round(g.feasibility_agreement, 4),
                "label_agreement": round(g.label_agreement, 4),
                "gate_passed": bool(g.passed),
                "gate_instances": g.n,
                "build_s": round(build_s, 3),
                "transition_builds": opt.build_count,
                "transition_build_total_s": round(opt.build_time_s, 3),
                "infeasible_median_ms": round(infeasible["median_ms"], 2),
                "infeasible_wrongly_feasible": infeasible["converged"],
                "infeasible_certified": infeasible["certified"],
                "real_infeasible": real_inf,
                "momentum_lp": momentum,
                "sequence_moves": args.seq_moves,
                "sequence_s": round(seq.solve_time_s, 3),
                "sequence_build_s": round(seq_build_s, 3),
                "sequence_feasible": bool(seq.feasible),
                "variant_time_ratios": {
                    k: round(v, 3) for k, v in ratios.get("median", {}).items()
                },
                "variant_mean_ratios": {k: round(v, 3) for k, v in ratios.get("mean", {}).items()},
                "variant_p90_ratios": {k: round(v, 3) for k, v in ratios.get("p90", {}).items()},
                **jit,
                "per_structure": per_structure,
                "confirmation_25_s": confirmation_benchmark(repeat=1)["confirmation_25_s"],
            }
        )
    )


if __name__ == "__main__":
    main()
