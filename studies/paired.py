"""Two experiment runs compared trial by trial (same scene, seed and planner).

    python -m studies.paired results/fig8 results/fig8-other [--seeds 20] [--best-of 1]

For each scene and planner with trials in both runs: the pairs, each run's successes (a
confirmed plan), median reported objective and median time to the first confirmed plan (a
failure counts as the budget), and the paired median of B / A with a 90 % bootstrap interval
over the pairs both confirmed (objective) or all pairs (time). ``--best-of K`` also recomputes,
from run A's own confirmations, the objective that ``planner.confirm_best_of=K`` would have
reported and the confirmation time it saves: each record keeps every confirmation's objective
and wall time.
"""

from __future__ import annotations

import argparse
from collections import defaultdict
from pathlib import Path

import numpy as np

from planner.confirmation import cheapest_confirmed
from planner.experiments.records import load_records


def _by_key(folder: Path, seeds: int | None) -> dict:
    out = {}
    for r in load_records(folder):
        if seeds is None or r["seed"] < seeds:
            out[(r["scene"], r["planner"], r["seed"])] = r
    return out


def _time(r) -> float:
    t = r.get("first_confirmed_s")
    return float(r["budget_s"]) if t is None else float(t)


def _ci(ratios: np.ndarray, rng) -> tuple[float, float, float]:
    if len(ratios) == 0:
        return np.nan, np.nan, np.nan
    boot = np.median(rng.choice(ratios, (2000, len(ratios))), axis=1)
    return float(np.median(ratios)), *map(float, np.quantile(boot, [0.05, 0.95]))


def reported_with(r: dict, best_of: int) -> tuple[float | None, float]:
    """(objective, confirmation wall [s]) that ``confirm_best_of=best_of`` reports, from the
    record's confirmations (latest first, as :meth:`ContactPlanner.optimize` runs them; a
    window wider than the run's ends where its confirmations end)."""
    done = {c["index"]: c for c in r["confirmations"]}

    def outcome(i):
        c = done.get(i)
        return None if c is None else (c["feasible"], c["objective"])

    chosen, tried = cheapest_confirmed(range(len(r["solutions"]) - 1, -1, -1), outcome, best_of)
    spent = sum(done[i]["wall_s"] for i in tried)
    return (None if chosen is None else done[chosen]["objective"]), spent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("a", type=Path)
    ap.add_argument("b", type=Path)
    ap.add_argument("--seeds", type=int, default=None, help="seeds 0..N-1 only")
    ap.add_argument("--best-of", type=int, default=None)
    args = ap.parse_args()
    A, B = _by_key(args.a, args.seeds), _by_key(args.b, args.seeds)
    groups = defaultdict(list)
    for k in sorted(set(A) & set(B)):
        groups[k[:2]].append(k)
    rng = np.random.default_rng(0)
    print(f"A = {args.a}, B = {args.b}")
    for (scene, planner), keys in sorted(groups.items()):
        ra, rb = [A[k] for k in keys], [B[k] for k in keys]
        ok = [(a, b) for a, b in zip(ra, rb, strict=True) if a["confirmed"] and b["confirmed"]]
        obj = np.array([b["actual_objective"] / a["actual_objective"] for a, b in ok])
        t = np.array([_time(b) / _time(a) for a, b in zip(ra, rb, strict=True)])
        med = lambda rs, f: float(np.median([f(r) for r in rs]))  # noqa: E731
        objs = lambda rs: [r["actual_objective"] for r in rs if r["confirmed"]]  # noqa: E731
        print(f"{scene} {planner}: {len(keys)} pairs")
        print(
            f"  confirmed A {sum(r['confirmed'] for r in ra)}, B {sum(r['confirmed'] for r in rb)}"
        )
        print(
            f"  median objective A {np.median(objs(ra)):.0f}, B {np.median(objs(rb)):.0f}; "
            "paired B/A median %.3f (90%% CI %.3f-%.3f)" % _ci(obj, rng)
        )
        print(
            f"  median first confirmed A {med(ra, _time):.2f} s, B {med(rb, _time):.2f} s; "
            "paired B/A median %.3f (90%% CI %.3f-%.3f)" % _ci(t, rng)
        )
    if args.best_of is not None:
        print(f"A's confirmations: confirm_best_of={args.best_of} against the run's own")
        for scene, planner in sorted({k[:2] for k in A}):
            rs = [r for k, r in A.items() if k[:2] == (scene, planner) and r["confirmed"]]
            alt = [reported_with(r, args.best_of) for r in rs]
            o_run = np.array([r["actual_objective"] for r in rs])
            o_alt = np.array([o for o, _ in alt], dtype=float)
            extra = np.array([r["dynamics_s"] - s for r, (_, s) in zip(rs, alt, strict=True)])
            cheaper = int(np.sum(o_run < o_alt))
            print(
                f"{scene} {planner}: {len(rs)} confirmed; max/median objective run "
                f"{o_run.max() / np.median(o_run):.2f}, best_of={args.best_of} "
                f"{np.nanmax(o_alt) / np.nanmedian(o_alt):.2f}; cheaper in {cheaper} trials; "
                f"extra confirmation median {np.median(extra):.2f} s, p90 "
                f"{np.quantile(extra, 0.9):.2f} s"
            )


if __name__ == "__main__":
    main()
