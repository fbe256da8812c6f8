"""Benchmark of the centroidal optimizer: transitions per contact structure, the agreement gate
of the fast path with the reference, and a sequence.

Usage::

    OMP_NUM_THREADS=1 python benchmarks/optimizer.py            # 200 instances per structure
    OMP_NUM_THREADS=1 python benchmarks/optimizer.py --n 20     # quick run

Solves every instance with the fast path (``--optimizer``, conf/optimizer/fast.yaml), Ipopt as
in ipopt.yaml and the reference (ipopt_reference.yaml: tol 1e-8), interleaved instance by
instance (load from other processes hits all alike), and prints per structure median / p90 time
[ms], iterations and converged fraction of each; the agreement gate of the fast path with the
reference; the fast path on the reference's infeasible rows; the linear-momentum LP alone on
every instance (its time, and what it certifies among the reference's infeasible and feasible
rows); the NLP build time; the cost of known-infeasible transitions; a 20-transition sequence;
option variants as time ratios against the fast path (same instances, interleaved) and, last,
one JSON line with the headline figures. Transition times are solve times only (the
certificates, the solver calls and a fallback solve included; no NLP build); ``build_s`` and
``sequence_build_s`` are builds.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from datagen.rows import row_problem
from planner.conf import defaults
from planner.contact import Contact, Stance
from planner.optimizer import CentroidalOptimizer
from planner.optimizer.schedule import build_schedule, transition_schedule
from planner.problems import flat_stance, nominal_com, tilted_rpy, wall_palm
from planner.robot import Robot

STRUCTURES = ("foot_move", "add_palm", "foot_move_with_palm", "break_palm")
#: required shares of the gate: verdicts that agree; labels within tolerance where both feasible
GATE_FEASIBILITY, GATE_LABELS = 0.995, 0.99
#: label tolerances: final CoM [m], final CoM velocity [m/s], relative objective
TOL_COM, TOL_VEL, TOL_OBJ = 1e-3, 1e-3, 1e-3
CERTIFICATES = ("reach_certificate", "momentum_certificate")
#: overrides of the fast path measured against it (docs/optimizer.md keeps the table)
VARIANTS = {
    "fatrop_tol_1e-4": {"solver_options": {"fatrop": {"tol": 1e-4}}},
    "fatrop_tol_1e-5": {"solver_options": {"fatrop": {"tol": 1e-5}}},
    "fatrop_max_iter_20": {"solver_options": {"fatrop": {"max_iter": 20}}},
    "structure_auto": {"solver_options": {"structure_detection": "auto"}},
    "no_fallback": {"fallback": "none"},
    "no_certificate": {"reach_certificate": False},
    "no_momentum_certificate": {"momentum_certificate": "off"},
    "momentum_first": {"momentum_certificate": "first"},
    "ipopt_from_speed_0.2": {"ipopt_from_speed": 0.2},
    "ipopt_from_speed_0.1": {"ipopt_from_speed": 0.1},
}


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


def dataset_problems(version_dir: str, n: int, seed: int) -> dict[str, list]:
    """Transitions the planner met in tilted_random scenes, up to ``n`` per category of the
    version (every category present, feasible and infeasible rows): the world-frame problems
    stored in the provenance columns (each row is one real planner state)."""
    import pyarrow.parquet as pq

    rng = np.random.default_rng(seed)
    out = {}
    for folder in sorted(Path(version_dir).glob("category=*")):
        rows = pq.read_table(folder).to_pylist()
        pick = rng.choice(len(rows), size=min(n, len(rows)), replace=False)
        probs = [row_problem(rows[int(i)]) for i in sorted(pick)]
        out[folder.name] = probs
    return out


def summarize(results: list) -> dict:
    t = np.array([r.solve_time_s for r in results]) * 1e3
    it = np.array([r.iterations for r in results])
    ok = np.array([r.feasible for r in results])
    tf = t[ok] if ok.any() else t
    return {
        "median_ms": float(np.median(t)),
        "p90_ms": float(np.percentile(t, 90)),
        "mean_ms": float(np.mean(t)),
        "median_ms_feasible": float(np.median(tf)),
        "iter_median": float(np.median(it)),
        "converged": float(ok.mean()),
    }


def load_optimizer(robot: Robot, name: str, **overrides) -> CentroidalOptimizer:
    """The optimizer of ``conf/optimizer/<name>.yaml``, with ``overrides`` over its keys."""
    return CentroidalOptimizer(robot, **{**defaults(f"optimizer/{name}.yaml"), **overrides})


def solve_interleaved(opts: dict[str, CentroidalOptimizer], problems: dict[str, list]) -> dict:
    """{optimizer: {structure: [TransitionResult]}}: each instance solved by every optimizer,
    the order rotating from one instance to the next."""
    names = list(opts)
    out: dict[str, dict[str, list]] = {n: {k: [] for k in problems} for n in names}
    i = 0
    for k, probs in problems.items():
        for p in probs:
            for n in names[i % len(names) :] + names[: i % len(names)]:
                out[n][k].append(opts[n].solve_transition(*p))
            i += 1
    return out


@dataclass
class Gate:
    """Agreement of the fast path with the reference over a set of instances.

    Attributes:
        n: instances.
        feasibility_agreement: share with the same verdict.
        label_agreement: share of the rows feasible for both within TOL_COM [m], TOL_VEL [m/s]
            and TOL_OBJ (relative objective).
        both: rows feasible for both.
        only_reference: rows only the reference solves (the fast path rejects them).
        only_fast: rows only the fast path solves.
        worst: the worst label rows (structure, d com [mm], d vel [mm/s], rel. objective,
            reference objective, fast objective, fast solver).
        fast_lower: rows outside the label tolerance where the fast objective is the lower.
        reference_lower: those where the reference's is the lower.
    """

    n: int
    feasibility_agreement: float
    label_agreement: float
    both: int
    only_reference: list = field(default_factory=list)
    only_fast: list = field(default_factory=list)
    worst: list = field(default_factory=list)
    fast_lower: int = 0
    reference_lower: int = 0

    @property
    def passed(self) -> bool:
        return (
            self.feasibility_agreement >= GATE_FEASIBILITY and self.label_agreement >= GATE_LABELS
        )


def gate(reference: dict[str, list], fast: dict[str, list], n_worst: int = 5) -> Gate:
    """Compare per-structure result lists of the reference and the fast path."""
    same, rows, only_ref, only_fast = 0, [], [], []
    for k in reference:
        for i, (a, b) in enumerate(zip(reference[k], fast[k], strict=True)):
            same += a.feasible == b.feasible
            if a.feasible and not b.feasible:
                only_ref.append((k, i, b.status, b.solver))
            elif b.feasible and not a.feasible:
                only_fast.append((k, i, a.status))
            if a.feasible and b.feasible:
                d_com = 1e3 * float(np.linalg.norm(a.com - b.com))
                d_vel = 1e3 * float(np.linalg.norm(a.com_vel - b.com_vel))
                rel = abs(a.objective - b.objective) / max(abs(a.objective), 1e-12)
                rows.append((k, i, d_com, d_vel, rel, a.objective, b.objective, b.solver))
    ok = [r[2] <= 1e3 * TOL_COM and r[3] <= 1e3 * TOL_VEL and r[4] <= TOL_OBJ for r in rows]
    off = [r for r, good in zip(rows, ok, strict=True) if not good]
    n = sum(len(v) for v in reference.values())
    return Gate(
        n=n,
        feasibility_agreement=same / max(n, 1),
        label_agreement=float(np.mean(ok)) if rows else float("nan"),
        both=len(rows),
        only_reference=only_ref,
        only_fast=only_fast,
        worst=sorted(rows, key=lambda r: -max(r[2] / 1.0, r[3] / 1.0, r[4] / TOL_OBJ))[:n_worst],
        fast_lower=sum(r[6] < r[5] for r in off),
        reference_lower=sum(r[5] <= r[6] for r in off),
    )


def print_gate(name: str, g: Gate) -> None:
    verdict = "holds" if g.passed else "FAILS"
    print(
        f"gate [{name}] {verdict}: {g.n} instances, feasibility agreement "
        f"{g.feasibility_agreement:.4f} (>= {GATE_FEASIBILITY}), labels {g.label_agreement:.4f} "
        f"(>= {GATE_LABELS}) on {g.both} feasible for both"
    )
    print(
        f"  only the reference solves {len(g.only_reference)}, only the fast path "
        f"{len(g.only_fast)}; outside tolerance: fast objective lower {g.fast_lower}, "
        f"reference lower {g.reference_lower}"
    )
    for k, i, s in g.only_fast[:5]:
        print(f"    fast-only feasible: {k} #{i} (reference status {s})")
    for k, i, s, solver in g.only_reference[:5]:
        print(f"    reference-only feasible: {k} #{i} (fast: {solver} status {s})")
    for k, i, dc, dv, rel, ja, jb, solver in g.worst:
        print(
            f"    worst: {k} #{i} d com {dc:.3f} mm, d vel {dv:.3f} mm/s, objective "
            f"{ja:.6g} vs {jb:.6g} (rel {rel:.1e}, {solver})"
        )


def real_infeasible_figures(reference: dict, fast: dict) -> dict:
    """The fast path on the rows the reference finds infeasible: time and how each was told;
    and how many rows the reference solves a certificate rejected (must be 0)."""
    pairs = [(a, b) for k in reference for a, b in zip(reference[k], fast[k], strict=True)]
    rows = [b for a, b in pairs if not a.feasible]
    wrong = int(sum(b.solver in CERTIFICATES for a, b in pairs if a.feasible))
    if not rows:
        return {"n": 0, "feasible_certified": wrong}
    t = np.array([r.solve_time_s for r in rows]) * 1e3
    out = {
        "n": len(rows),
        "median_ms": round(float(np.median(t)), 2),
        "p90_ms": round(float(np.percentile(t, 90)), 2),
        "certified": int(sum(r.solver in CERTIFICATES for r in rows)),
        "reach_certified": int(sum(r.solver == "reach_certificate" for r in rows)),
        "momentum_certified": int(sum(r.solver == "momentum_certificate" for r in rows)),
        "wrongly_feasible": int(sum(r.feasible for r in rows)),
        "feasible_certified": wrong,
    }
    print(f"reference-infeasible rows, fast path: {out}")
    return out


def momentum_figures(opt: CentroidalOptimizer, problems: dict, reference: dict) -> dict:
    """The linear-momentum LP alone (planner.optimizer.momentum) on every instance: its time
    (what ``momentum_certificate: first`` adds to a solve, and all it costs on an infeasible
    one) and how many of the reference's infeasible and feasible rows it certifies (the
    latter must be 0)."""
    t, hit, feasible = [], [], []
    for k, probs in problems.items():
        for (stance, move, com, vel), ref in zip(probs, reference[k], strict=True):
            sched = transition_schedule(stance, move, opt.robot, opt.config)
            t0 = time.perf_counter()
            cert = opt.momentum(sched, opt.robot, np.asarray(com), np.asarray(vel), opt.config)
            t.append(time.perf_counter() - t0)
            hit.append(cert is not None)
            feasible.append(ref.feasible)
    ms, hit, feasible = np.array(t) * 1e3, np.array(hit), np.array(feasible)
    out = {
        "median_ms": round(float(np.median(ms)), 2),
        "p90_ms": round(float(np.percentile(ms, 90)), 2),
        "infeasible_median_ms": round(float(np.median(ms[~feasible])), 2)
        if (~feasible).any()
        else None,
        "reference_infeasible": int((~feasible).sum()),
        "infeasible_certified": int((hit & ~feasible).sum()),
        "feasible_certified": int((hit & feasible).sum()),
        "lp_builds": opt.momentum.n_builds,
    }
    print(f"momentum LP alone on every instance: {out}")
    return out


def variant_ratios(
    opt: CentroidalOptimizer, subset: list, reference: list, name: str
) -> dict[str, dict[str, float]]:
    """Median-, mean- and p90-time ratios ({"median": {variant: ratio}, "mean": ..., "p90":
    ...}) of each variant to the fast path on the same instances, solved alternately instance
    by instance (load from other processes hits both), with the label agreement of each with
    the reference."""
    print(f"variants on {len(subset)} instances (time ratio to the fast path, interleaved):")
    ratios: dict[str, float] = {}
    means: dict[str, float] = {}
    p90s: dict[str, float] = {}
    ref = {"subset": reference}

    def compare(vname: str, solve) -> None:
        base, var = [], []
        for i, p in enumerate(subset):
            base.append(opt.solve_transition(*p))
            var.append(solve(i, p, var))
        b, v = summarize(base), summarize(var)
        ratios[vname] = v["median_ms"] / b["median_ms"]
        means[vname], p90s[vname] = v["mean_ms"] / b["mean_ms"], v["p90_ms"] / b["p90_ms"]
        g = gate(ref, {"subset": var})
        print(
            f"  {vname:23s} x{ratios[vname]:.2f} median, x{means[vname]:.2f} mean, "
            f"x{p90s[vname]:.2f} p90  converged {v['converged']:.2f} "
            f"(fast {b['converged']:.2f})  iter {v['iter_median']:.0f} (fast "
            f"{b['iter_median']:.0f})  vs reference: feasibility {g.feasibility_agreement:.3f}"
            f" labels {g.label_agreement:.3f}"
        )

    base_keys = defaults(f"optimizer/{name}.yaml")
    for vname, over in VARIANTS.items():
        keys = {**base_keys, **over}
        if "solver_options" in over:
            so = {**base_keys.get("solver_options", {})}
            for k, v in over["solver_options"].items():
                so[k] = {**so.get(k, {}), **v} if isinstance(v, dict) else v
            keys["solver_options"] = so
        o = CentroidalOptimizer(opt.robot, **keys)
        compare(vname, lambda i, p, var, o=o: o.solve_transition(*p))
    # warm start from the solution of a slightly perturbed instance (the planner's use case)
    seeds = opt.solve_transitions([(st, mv, com + 0.01, vel) for st, mv, com, vel in subset])
    compare("warm_start_neighbour", lambda i, p, var: opt.solve_transition(*p, warm_start=seeds[i]))
    return {"median": ratios, "mean": means, "p90": p90s}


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
    ap.add_argument("--data", default="datasets/v4-heldout/split=val")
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
    masks = build_schedule(stances, opt.robot, opt.config, settle=True).masks()
    t0 = time.perf_counter()
    opt.sequence_built(masks)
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
