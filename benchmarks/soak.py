"""Soak test: many seeded rubble scenes planned with the learned planner in one process.

    python benchmarks/soak.py [--trials 100] [--model default] [--max-expansions 300]
        [--time-limit 10] [--max-sequences 3] [--max-growth-mb 150] [--max-peak-mb 4000]

Trial ``i`` plans ``rubble_field`` with scene seed ``i`` and search seed ``i``: ANA* with the
learned oracle (the bundled default model, resolved by :func:`models.resolve.resolve_model`),
paper60 steps, stopped by a machine-independent expansion budget (``--max-expansions``) or the
time limit, whichever comes first; then the whole-sequence dynamics optimization confirms the
solutions, latest first, at most ``--max-sequences`` of them (``ContactPlanner.plan``). A trial
succeeds when a dynamically feasible plan comes out. Every failure is listed with its reason (the
planner's message, or the exception). Two times are reported per trial: ``search_s`` (ANA* alone)
and ``total_s`` (scene build, planner set-up, search and the confirming optimization).

Memory: the resident set size after each trial (``/proc/self/status`` VmRSS) and the process's
peak (``getrusage`` ru_maxrss). ``rss_growth_mb`` is the RSS after the last trial minus the RSS
after trial 10 (after trial 1 with fewer than 10 trials): what a leak would show once the caches
(heuristic grids, the optimizer's compiled problems) are warm. The exit status is 1 when the
peak passes its bound, or the growth passes ``--max-growth-mb`` plus ``--mb-per-build`` for
each NLP built after trial 10, or the growth in trials that built none passes
``--max-growth-mb``, or when a trial raised. The optimizer builds one NLP per sequence of
contact patterns and keeps the latest four (``CentroidalOptimizer.builds``, about 14 MiB each;
with ``sequences.patterns = False`` one per length, about 50 MiB each, all kept), so a build
costs memory until it is dropped: ``rss_growth_no_build_mb`` sums the RSS changes of the
trials after trial 10 that built no new NLP, the part of the growth a leak would have to
explain. The last
line is JSON with ``trials``, ``successes``, ``peak_rss_mb`` and ``rss_growth_mb``, among others.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import time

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
#: the trial after which caches count as warm: the RSS growth is measured from here
WARM_TRIAL = 10


def rss_mb() -> float:
    """Current resident set size [MiB] (Linux /proc; the peak elsewhere)."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return peak_rss_mb()


def peak_rss_mb() -> float:
    """Peak resident set size of this process [MiB] (ru_maxrss is in KiB on Linux)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def trial(seed: int, bundle, opt, params: PlannerParams) -> dict:
    """Plan rubble_field seed ``seed``; the outcome, its reason and times (never raises)."""
    t0 = time.perf_counter()
    try:
        env = make_scene("rubble_field", seed=seed)
        tm = TransitionModel.from_config(env, ROBOT, "paper60")
        oracle = make_oracle("learned", robot=ROBOT, optimizer=opt, bundle=bundle)
        res = ContactPlanner(env, ROBOT, tm, oracle, params, opt, seed=seed).plan()
    except Exception as exc:  # a soak test lists a crash as a failure and goes on
        return {
            "seed": seed,
            "success": False,
            "error": True,
            "reason": f"{type(exc).__name__}: {exc}",
            "search_s": None,
            "total_s": time.perf_counter() - t0,
        }
    reason = res.message
    if not res.search.solutions and res.search.expansions >= (params.max_expansions or np.inf):
        # ContactPlanner's message names the time limit for any budget
        reason = f"no contact sequence reaches the goal within {params.max_expansions} expansions"
    return {
        "seed": seed,
        "success": bool(res.success),
        "error": False,
        "reason": reason,
        "solutions": len(res.search.solutions),
        "expansions": res.search.expansions,
        "search_s": res.search.elapsed_s,
        "total_s": time.perf_counter() - t0,
    }


def quantiles(values) -> tuple[float | None, float | None]:
    v = np.array([x for x in values if x is not None], dtype=float)
    if not len(v):
        return None, None
    return round(float(np.median(v)), 3), round(float(np.percentile(v, 90)), 3)


def summarize(rows: list[dict], rss: list[float], builds: list[int], args) -> dict:
    """The summary dictionary (the last line's JSON) of the trials."""
    warm = min(WARM_TRIAL, len(rss)) - 1
    growth = rss[-1] - rss[warm]
    no_build = sum(
        rss[i] - rss[i - 1] for i in range(warm + 1, len(rss)) if builds[i] == builds[i - 1]
    )
    search_med, search_p90 = quantiles(r["search_s"] for r in rows)
    total_med, total_p90 = quantiles(r["total_s"] for r in rows)
    peak = peak_rss_mb()
    return {
        "trials": len(rows),
        "successes": sum(r["success"] for r in rows),
        "errors": sum(r["error"] for r in rows),
        "failures": [{"seed": r["seed"], "reason": r["reason"]} for r in rows if not r["success"]],
        "search_median_s": search_med,
        "search_p90_s": search_p90,
        "total_median_s": total_med,
        "total_p90_s": total_p90,
        "peak_rss_mb": round(peak, 1),
        "rss_warm_mb": round(rss[warm], 1),
        "rss_last_mb": round(rss[-1], 1),
        "rss_growth_mb": round(growth, 1),
        "rss_growth_from_trial": warm + 1,
        "rss_growth_no_build_mb": round(no_build, 1),
        "nlp_builds_warm": builds[warm],
        "nlp_builds_last": builds[-1],
        "max_expansions": args.max_expansions,
        "time_limit_s": args.time_limit,
        "within_bounds": bool(
            peak <= args.max_peak_mb
            and no_build <= args.max_growth_mb
            and growth <= args.max_growth_mb + args.mb_per_build * (builds[-1] - builds[warm])
        ),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=100)
    ap.add_argument("--model", default="default", help="models.resolve reference")
    ap.add_argument("--max-expansions", type=int, default=300, help="search budget per trial")
    ap.add_argument("--time-limit", type=float, default=10.0, help="search time limit [s]")
    ap.add_argument("--max-sequences", type=int, default=3, help="sequences optimized per trial")
    ap.add_argument(
        "--max-growth-mb", type=float, default=150.0, help="RSS growth bound [MiB], new NLPs aside"
    )
    ap.add_argument(
        "--mb-per-build", type=float, default=80.0, help="RSS allowed per new NLP build [MiB]"
    )
    ap.add_argument("--max-peak-mb", type=float, default=4000.0, help="peak RSS bound [MiB]")
    args = ap.parse_args()
    if args.trials < 1:
        ap.error(f"--trials must be >= 1, got {args.trials}")
    bundle = load_bundle(resolve_model(args.model))
    opt = CentroidalOptimizer(ROBOT)
    params = PlannerParams(
        time_limit=args.time_limit,
        max_expansions=args.max_expansions,
        max_sequences=args.max_sequences,
    )
    print(f"soak: {args.trials} rubble_field trials, model {bundle.name} ({bundle.path})")
    rows, rss, builds = [], [], []
    for seed in range(args.trials):
        r = trial(seed, bundle, opt, params)
        rows.append(r)
        rss.append(rss_mb())
        builds.append(opt.build_count)
        state = "ok  " if r["success"] else ("ERR " if r["error"] else "fail")
        search = "-" if r["search_s"] is None else f"{r['search_s']:.2f}"
        print(
            f"trial {seed:3d} {state} search {search} s, total {r['total_s']:.2f} s, "
            f"rss {rss[-1]:.0f} MiB: {r['reason']}",
            flush=True,
        )
    s = summarize(rows, rss, builds, args)
    for f in s["failures"]:
        print(f"failed: seed {f['seed']}: {f['reason']}")
    print(
        f"{s['successes']} of {s['trials']} trials dynamically feasible ({s['errors']} raised); "
        f"search median {s['search_median_s']} s, p90 {s['search_p90_s']} s; through the "
        f"confirming optimization median {s['total_median_s']} s, p90 {s['total_p90_s']} s"
    )
    print(
        f"memory: peak {s['peak_rss_mb']} MiB (bound {args.max_peak_mb}), RSS after trial "
        f"{s['rss_growth_from_trial']} {s['rss_warm_mb']} MiB, after the last "
        f"{s['rss_last_mb']} MiB: growth {s['rss_growth_mb']} MiB; "
        f"NLPs built {s['nlp_builds_warm']} -> {s['nlp_builds_last']}, growth in trials that "
        f"built none {s['rss_growth_no_build_mb']} MiB (bound {args.max_growth_mb}; "
        f"{args.mb_per_build} MiB more per build)"
    )
    print(json.dumps(s))
    return 0 if s["within_bounds"] and s["errors"] == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
