"""Fig. 7's MIP arm measured on its own: rubble_field seeds x contact counts, each solution
confirmed by the whole-sequence optimizer (docs/mip.md has the command and the table).

One JSON line per trial goes to ``out`` as soon as it ends; a rerun skips the trials already
there (resume). The solve is Fig. 7's (:func:`planner.mip.attempt.plan_and_confirm`, whose
first incumbent and time to the gap fig7's records keep too); on top of it this script rechecks
the footholds and confirms SCIP's first solution as well. The Fig. 7 experiment runner
(planner/evaluate.py) is the full protocol, all arms timed in one process.
"""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from planner.mip.attempt import plan_and_confirm
from planner.mip.check import check_footsteps, confirm
from planner.mip.solve import step_limits
from planner.optimizer import CentroidalOptimizer
from planner.robot import Robot
from planner.scenes.rubble import rubble_field


def trial(seed: int, n_contacts: int, cap_s: float, robot: Robot, optimizer, options=None) -> dict:
    """One trial: plan and confirm (Fig. 7's solve, :func:`plan_and_confirm`), recheck the
    footholds, and confirm SCIP's first solution as well."""
    env = rubble_field(seed=seed)
    att = plan_and_confirm(env, robot, optimizer, n_contacts, cap_s, seed, options)
    res, best = att.res, att.confirmation
    rec = {
        "seed": seed,
        "n_contacts": n_contacts,
        "cap_s": cap_s,
        "status": res.status,
        "found": res.found,
        "first_solution_s": res.first_solution_s,
        "solve_s": res.solve_s,
        "build_s": res.build_s,
        "objective": res.objective,
        "gap": res.gap,
        "stats": res.stats,
    }
    if not res.found:
        return rec
    lim, _ = step_limits("paper60")
    rec["footsteps_ok"] = check_footsteps(env, res.stances, lim, robot.foot_size).ok()
    rec.update(confirmed=best.feasible, confirm_status=best.status, confirm_s=best.wall_s)
    if res.first_stances and _key(res.first_stances) != _key(res.stances):
        com0 = env.start_com(robot.com_height)
        first = confirm(replace(res, stances=res.first_stances), optimizer, com0)
        rec.update(
            first_confirmed=first.feasible,
            first_confirm_status=first.status,
            first_confirm_s=first.wall_s,
        )
    else:
        rec.update(
            first_confirmed=best.feasible,
            first_confirm_status=best.status,
            first_confirm_s=best.wall_s,
        )
    return rec


def _key(stances) -> list[bytes]:
    return [c.position.tobytes() for s in stances for c in s.contacts]


def run(
    out: str | Path,
    seeds: Sequence[int] = (0, 1, 2, 3, 4),
    contacts: Sequence[int] = (12, 18, 24),
    cap_s: float = 120.0,
    options=None,
) -> list[dict]:
    """Run the trials not yet in ``out`` (JSON lines), printing one line per trial."""
    out = Path(out)
    done = []
    if out.is_file():
        done = [json.loads(line) for line in out.read_text().splitlines() if line.strip()]
    have = {(r["seed"], r["n_contacts"]) for r in done}
    robot = Robot()
    optimizer = CentroidalOptimizer(robot)
    for n in contacts:
        for seed in seeds:
            if (seed, n) in have:
                continue
            t0 = time.perf_counter()
            rec = trial(seed, n, cap_s, robot, optimizer, options)
            with out.open("a") as fh:
                fh.write(json.dumps(rec) + "\n")
            done.append(rec)
            print(
                f"n={n} seed={seed} {rec['status']} first {rec['first_solution_s']} "
                f"confirmed {rec.get('confirmed')} ({time.perf_counter() - t0:.1f} s)",
                flush=True,
            )
    return done


def _ms(values: list[float]) -> str:
    return f"{np.mean(values):.2f} ± {np.std(values):.2f}" if values else "-"


def table(records: list[dict]) -> str:
    """Markdown table per contact count: counts, and mean ± std [s] over the trials with a
    solution (time to a confirmed sequence: build + solve + confirmation of the reported one)."""
    rows = [
        "| contacts | solved / trials | SCIP status | first solution [s] | first confirmed "
        "| reported solution [s] | final gap | reported confirmed | confirmation [s] "
        "| to a confirmed sequence [s] |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for n in sorted({r["n_contacts"] for r in records}):
        rs = [r for r in records if r["n_contacts"] == n]
        ok = [r for r in rs if r["found"]]
        conf = [r for r in ok if r.get("confirmed")]
        statuses = ", ".join(
            f"{s} {sum(r['status'] == s for r in rs)}" for s in sorted({r["status"] for r in rs})
        )
        gaps = f"{max(r['gap'] for r in ok):.3f} max" if ok else "-"
        rows.append(
            f"| {n} | {len(ok)}/{len(rs)} | {statuses} "
            f"| {_ms([r['first_solution_s'] for r in ok])} "
            f"| {sum(bool(r.get('first_confirmed')) for r in ok)}/{len(ok)} "
            f"| {_ms([r['solve_s'] for r in ok])} | {gaps} "
            f"| {len(conf)}/{len(ok)} | {_ms([r['confirm_s'] for r in ok])} "
            f"| {_ms([r['solve_s'] + r['confirm_s'] for r in conf])} |"
        )
    return "\n".join(rows)
