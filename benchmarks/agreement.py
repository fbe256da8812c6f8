"""The agreement gate of the fast transition path against the reference (issue 14).

Every instance is solved by each optimizer in turn (interleaved, so load from other processes
hits all alike); the gate compares the fast path's verdicts and labels with the reference's
(``conf/optimizer/ipopt_reference.yaml``: Ipopt at tol 1e-8). Used by benchmarks/optimizer.py.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from datagen.rows import row_problem
from planner.conf import defaults
from planner.optimizer import CentroidalOptimizer
from planner.optimizer.schedule import transition_schedule
from planner.robot import Robot

#: required shares (issue 14): verdicts that agree; labels within tolerance where both feasible
GATE_FEASIBILITY, GATE_LABELS = 0.995, 0.99
#: label tolerances: final CoM [m], final CoM velocity [m/s], relative objective
TOL_COM, TOL_VEL, TOL_OBJ = 1e-3, 1e-3, 1e-3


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
    """The optimizer of ``conf/optimizer/<name>.yaml`` (its keys over ipopt.yaml's defaults),
    with ``overrides`` over both."""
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


CERTIFICATES = ("reach_certificate", "momentum_certificate")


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
