"""Benchmark of the centroidal optimizer: random transitions per contact structure + a sequence.

Usage::

    OMP_NUM_THREADS=1 python benchmarks/optimizer.py            # 200 instances per structure
    OMP_NUM_THREADS=1 python benchmarks/optimizer.py --n 20     # quick run

Prints per-structure median / p90 solve time [ms], iterations and converged fraction, the NLP
build time, the cost of known-infeasible transitions, a 20-transition sequence, solver option
variants as time ratios against the default (same instances, same process, interleaved) and,
last, one JSON line with the headline figures. Times are solve times only (no NLP build).
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from planner.contact import Contact, Stance
from planner.optimizer import CentroidalOptimizer
from planner.problems import flat_stance, nominal_com, tilted_rpy, wall_palm
from planner.robot import Robot

STRUCTURES = ("foot_move", "add_palm", "foot_move_with_palm", "break_palm")
#: dataset categories holding each structure (Fig. 3): 0 move a foot, 1 add a palm,
#: 2 move the inner foot (one palm), 4 break the palm
CATEGORY_OF = {"foot_move": 0, "add_palm": 1, "foot_move_with_palm": 2, "break_palm": 4}


def dataset_problems(version_dir: str, n: int, seed: int) -> dict[str, list]:
    """Transitions the planner met in tilted_random scenes: the world-frame problems stored in a
    dataset version's provenance columns (each row is one scene's real planner state)."""
    import pyarrow.parquet as pq

    rng = np.random.default_rng(seed)
    out = {}
    for kind, k in CATEGORY_OF.items():
        rows = pq.read_table(Path(version_dir) / f"category={k}").to_pylist()
        pick = rng.choice(len(rows), size=min(n, len(rows)), replace=False)
        probs = []
        for i in pick:
            r = rows[int(i)]
            st = Stance(
                tuple(
                    Contact(e, p[:3], p[3:], None, 0.5)
                    for e, p in zip(r["stance_effectors"], r["stance_world"], strict=True)
                )
            )
            pose = r["new_pose_world"]
            new = None if pose is None else Contact(r["move_effector"], pose[:3], pose[3:], None)
            probs.append(
                (
                    st,
                    (r["move_effector"], new),
                    np.array(r["com0_world"]),
                    np.array(r["com_vel0_world"]),
                )
            )
        out[kind] = probs
    return out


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


def summarize(results: list) -> dict:
    t = np.array([r.solve_time_s for r in results]) * 1e3
    it = np.array([r.iterations for r in results])
    ok = np.array([r.feasible for r in results])
    tf = t[ok] if ok.any() else t
    return {
        "median_ms": float(np.median(t)),
        "p90_ms": float(np.percentile(t, 90)),
        "median_ms_feasible": float(np.median(tf)),
        "iter_median": float(np.median(it)),
        "converged": float(ok.mean()),
    }


def run_variant(opt: CentroidalOptimizer, problems: list, warm: bool = False) -> list:
    return opt.solve_transitions(problems, warm_start=warm)


def parse_args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=200, help="instances per contact structure")
    ap.add_argument("--variants-n", type=int, default=60, help="instances per option variant")
    ap.add_argument("--seq-moves", type=int, default=20, help="moves in the sequence")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--no-fatrop", action="store_true")
    ap.add_argument(
        "--source",
        default="auto",
        choices=("auto", "dataset", "synthetic"),
        help="dataset: transitions the planner met in tilted_random scenes (from "
        "--data); synthetic: random stances; auto: dataset when present",
    )
    ap.add_argument("--data", default="datasets/v3")
    return ap.parse_args()


def _line(name: str, s: dict, extra: str = "") -> str:
    return (
        f"{name:22s} median {s['median_ms']:6.1f} ms  p90 {s['p90_ms']:6.1f} ms  "
        f"iter {s['iter_median']:4.0f}  converged {s['converged']:.2f}{extra}"
    )


def per_structure_figures(opt: CentroidalOptimizer, problems: dict) -> tuple[dict, dict]:
    """(summary of every solve, {structure: rounded summary}), one line printed per structure."""
    all_res, per_structure = [], {}
    for k in STRUCTURES:
        res = run_variant(opt, problems[k])
        all_res += res
        s = summarize(res)
        per_structure[k] = {key: round(v, 3) for key, v in s.items()}
        print(_line(k, s))
    total = summarize(all_res)
    print(_line("all", total, f"  (builds: {opt.build_count}, {opt.build_time_s:.2f} s)"))
    return total, per_structure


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
    s = summarize(run_variant(opt, far))
    print(_line("infeasible (1.5-1.9 m)", s).replace("converged", "wrongly feasible"))
    return s


def sequence_figures(opt: CentroidalOptimizer, n_moves: int) -> tuple[object, float]:
    """(SequenceResult, build time [s]) of an ``n_moves`` walk on flat ground."""
    stances = walk_sequence(n_moves)
    t0 = time.perf_counter()
    opt.built(10 * n_moves + opt.config.settle_steps)
    build_s = time.perf_counter() - t0
    seq = opt.solve_sequence(stances, nominal_com(stances[0], opt.robot), np.zeros(3))
    print(
        f"sequence of {n_moves} moves: build {build_s:.2f} s, solve {seq.solve_time_s:.3f} s, "
        f"iter {seq.iterations}, feasible {seq.feasible}, objective {seq.objective:.4f}"
    )
    return seq, build_s


VARIANTS = {
    "limited_memory": {"ipopt": {"hessian_approximation": "limited-memory", "max_iter": 200}},
    "mu_monotone": {"ipopt": {"mu_strategy": "monotone"}},
    "tol_1e-6": {"ipopt": {"tol": 1e-6, "acceptable_tol": 1e-5}},
    "tol_1e-3": {"ipopt": {"tol": 1e-3, "acceptable_tol": 1e-2}},
    "max_iter_100": {"ipopt": {"max_iter": 100}},
    "shared_structure": {"structure": "shared"},
    "fatrop": {"solver": "fatrop"},
}


def variant_ratios(opt: CentroidalOptimizer, subset: list, fatrop: bool) -> dict[str, float]:
    """Median-time ratio of each option variant to the default on the same instances; the
    default and the variant are solved alternately, instance by instance, so that load from
    other processes on this 2-core machine affects both alike."""
    print(f"variants on {len(subset)} instances (time ratio to the default, interleaved):")
    ratios: dict[str, float] = {}

    def compare(name: str, solve) -> None:
        base, var = [], []
        for i, p in enumerate(subset):
            base.append(opt.solve_transition(*p))
            var.append(solve(i, p, var))
        b, v = summarize(base), summarize(var)
        ratios[name] = v["median_ms"] / b["median_ms"]
        print(
            f"  {name:22s} x{ratios[name]:.2f} time  converged {v['converged']:.2f} "
            f"(default {b['converged']:.2f})  iter {v['iter_median']:.0f} "
            f"(default {b['iter_median']:.0f})  max |d objective| {_obj_diff(base, var):.1e}"
        )

    for name, over in VARIANTS.items():
        if name == "fatrop" and not fatrop:
            continue
        try:
            o = CentroidalOptimizer(opt.robot, **over)
            compare(name, lambda i, p, var, o=o: o.solve_transition(*p))
            print(f"  {'':22s} builds {o.build_count} ({o.build_time_s:.2f} s)")
        except Exception as exc:  # a variant that fails is reported, the others still run
            print(f"  {name} failed: {type(exc).__name__}: {exc}")
    compare(
        "warm_start_previous",
        lambda i, p, var: opt.solve_transition(*p, warm_start=var[i - 1] if i else None),
    )
    # warm start from the solution of a slightly perturbed instance (the planner's use case)
    seeds = run_variant(opt, [(st, mv, com + 0.01, vel) for st, mv, com, vel in subset])
    compare("warm_start_neighbour", lambda i, p, var: opt.solve_transition(*p, warm_start=seeds[i]))
    return ratios


def main() -> None:
    args = parse_args()
    robot = Robot()
    rng = np.random.default_rng(args.seed)
    use_data = args.source == "dataset" or (
        args.source == "auto" and (Path(args.data) / "category=4").is_dir()
    )
    if use_data:
        problems = dataset_problems(args.data, args.n, args.seed)
        print(f"transitions from {args.data} (tilted_random scenes, planner CoM states)")
    else:
        problems = {k: [make_problem(rng, robot, k) for _ in range(args.n)] for k in STRUCTURES}
        print("synthetic transitions (random stances, see make_problem)")
    opt = CentroidalOptimizer(robot)
    t0 = time.perf_counter()
    opt.built(10, [(True, True, False, False)] * 5 + [(True, False, False, False)] * 5)
    build_s = time.perf_counter() - t0
    print(f"NLP build (10 intervals, one structure): {build_s * 1e3:.0f} ms")
    total, per_structure = per_structure_figures(opt, problems)
    n_builds, build_total = opt.build_count, opt.build_time_s
    infeasible = infeasible_figures(opt, rng, max(4, args.n // 10))
    seq, seq_build_s = sequence_figures(opt, args.seq_moves)
    nv = min(args.variants_n, args.n)
    subset = [p for k in STRUCTURES for p in problems[k][: max(1, nv // len(STRUCTURES))]]
    ratios = variant_ratios(opt, subset, fatrop=not args.no_fatrop)
    from confirmation import confirmation_benchmark  # benchmarks/confirmation.py

    print(
        json.dumps(
            {
                "n_per_structure": args.n,
                "source": "dataset" if use_data else "synthetic",
                "transition_median_ms": round(total["median_ms"], 2),
                "transition_p90_ms": round(total["p90_ms"], 2),
                "transition_iter_median": total["iter_median"],
                "converged_fraction": round(total["converged"], 4),
                "build_s": round(build_s, 3),
                "transition_builds": n_builds,
                "transition_build_total_s": round(build_total, 3),
                "infeasible_median_ms": round(infeasible["median_ms"], 2),
                "infeasible_wrongly_feasible": infeasible["converged"],
                "sequence_moves": args.seq_moves,
                "sequence_s": round(seq.solve_time_s, 3),
                "sequence_build_s": round(seq_build_s, 3),
                "sequence_feasible": seq.feasible,
                "variant_time_ratios": {k: round(v, 3) for k, v in ratios.items()},
                "per_structure": per_structure,
                "confirmation_25_s": confirmation_benchmark(repeat=1)["confirmation_25_s"],
            }
        )
    )


def _obj_diff(base: list, res: list) -> float:
    """Largest relative objective difference where both solves are feasible."""
    base_obj = [r.objective if r.feasible else float("nan") for r in base]
    d = [
        abs(a - r.objective) / max(1e-9, abs(a))
        for a, r in zip(base_obj, res, strict=True)
        if r.feasible and np.isfinite(a)
    ]
    return max(d) if d else float("nan")


if __name__ == "__main__":
    main()
