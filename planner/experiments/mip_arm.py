"""Fig. 7's mixed-integer arm: one trial, and its solver table.

A trial plans ``n_contacts`` contacts with :func:`planner.mip.plan_and_confirm` (SCIP, then the
whole-sequence optimizer on the reported plan); its time to a confirmed sequence is the wall
time of the MIP call (build and solve) plus the confirmation's. The record also keeps SCIP's
first incumbent (``first_incumbent_s``), its time to the gap limit (``gap_reached_s``), the
footholds rechecked apart from the model (``footsteps_ok``, :func:`planner.mip.check_footsteps`)
and the confirmation of the first incumbent (``first_incumbent_confirmed``), so
:func:`mip_rows` gives docs/mip.md's table from fig7's records.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np
from omegaconf import DictConfig

from planner.errors import DyncontactError
from planner.plan_file import compute_metrics, dynamics_steps
from planner.robot import PALMS

#: the solver table's columns (:func:`mip_rows`); times [s] are mean ± std over the solved
MIP_COLUMNS = [
    ("contacts", "contacts"),
    ("solved", "solved / trials"),
    ("statuses", "SCIP status"),
    ("first_incumbent", "first solution [s]"),
    ("first_incumbent_confirmed", "first confirmed"),
    ("reported", "reported solution [s]"),
    ("gap", "final gap, max", ".3f"),
    ("reported_confirmed", "reported confirmed"),
    ("confirmation", "confirmation [s]"),
    ("to_confirmed", "to a confirmed sequence [s]"),
]


def require_mip():
    """``planner.mip.plan_and_confirm``, or a DyncontactError naming the missing module."""
    try:
        from planner.mip import plan_and_confirm
    except ImportError as exc:
        raise DyncontactError(
            f"fig7's mip arm needs planner.mip.plan_and_confirm, which this checkout lacks "
            f"({exc}); run the other arms with 'arms=[learned,quasi_static]'"
        ) from None
    return plan_and_confirm


def mip_trial(cfg: DictConfig, trial, options: dict | None) -> dict:
    """One MIP trial of ``trial`` (a :class:`planner.experiments.trial.Trial`): plan with its
    ``n_contacts`` contacts, confirm the reported plan, recheck its footholds and confirm SCIP's
    first incumbent (see the module docstring)."""
    from planner.conf import build_scene

    plan_and_confirm = require_mip()
    t0 = time.perf_counter()
    env, robot, optimizer = build_scene(cfg)
    setup_s = time.perf_counter() - t0
    att = plan_and_confirm(
        env, robot, optimizer, trial.n_contacts, float(cfg.time_limit), trial.seed, options
    )
    res, mip_s = att.res, att.mip_s
    out = {
        "setup_s": setup_s,
        "planning_success": bool(res.found),
        "first_solution_s": mip_s if res.found else None,
        "search_s": mip_s,
        "mip": {k: getattr(res, k, None) for k in ("status", "solve_s", "build_s", "objective")},
        **att.solver_times(),
        "message": str(getattr(res, "message", "")),
        **{k: None for k in ("first_confirmed_s", "actual_objective", "metrics", "uses_palms")},
        "confirmed": False,
        "dynamics_success": False,
        "confirmations": [],
        "tested_sequences": 0,
        "contacts": int(trial.n_contacts),
        "predicted_objective_sum": None,
    }
    if not res.found:
        return out
    conf = att.confirmation
    seq, wall, ok = conf.result, conf.wall_s, conf.feasible
    out.update(
        confirmations=[{"index": 0, "wall_s": wall, "feasible": ok, "status": conf.status}],
        tested_sequences=1,
        confirmed=ok,
        dynamics_success=ok,
        first_confirmed_s=mip_s + wall if ok else None,
        uses_palms=any(c.effector in PALMS for s in res.stances for c in s.contacts),
        **_checks(env, robot, optimizer, att),
    )
    if ok:
        steps = dynamics_steps(seq.trajectory)
        out["n_intervals"] = len(steps) - 1
        out["actual_objective"] = float(seq.objective)
        out["metrics"] = compute_metrics(
            steps, robot.support_dict(), robot.weight, float(seq.objective)
        )
    return out


def _checks(env, robot, optimizer, att) -> dict:
    """The footholds of the reported plan rechecked, and SCIP's first incumbent confirmed (the
    reported plan's confirmation where the two are the same stances)."""
    from planner.mip import check_footsteps, confirm, step_limits

    res, first = att.res, att.confirmation
    lim, _ = step_limits("paper60")
    if res.first_stances and _key(res.first_stances) != _key(res.stances):
        com0 = env.start_com(robot.com_height)
        first = confirm(replace(res, stances=res.first_stances), optimizer, com0)
    return {
        "footsteps_ok": check_footsteps(env, res.stances, lim, robot.foot_size).ok(),
        "first_incumbent_confirmed": first.feasible,
        "first_incumbent_confirm_status": first.status,
        "first_incumbent_confirm_s": first.wall_s,
    }


def _key(stances) -> list[bytes]:
    return [c.position.tobytes() for s in stances for c in s.contacts]


def _mean_std(values: list[float]) -> str | None:
    """``mean ± std`` (population) [s], None without values."""
    return f"{np.mean(values):.2f} ± {np.std(values):.2f}" if values else None


def mip_rows(records: list[dict]) -> list[dict]:
    """One row of :data:`MIP_COLUMNS` per contact count of the MIP records: counts, SCIP's
    statuses, and mean ± std [s] over the trials with a solution (the time to a confirmed
    sequence over the confirmed ones)."""
    out = []
    for n in sorted({r["n_contacts"] for r in records if r["planner"] == "mip"}):
        rs = [r for r in records if r["planner"] == "mip" and r["n_contacts"] == n]
        ok = [r for r in rs if r["planning_success"]]
        conf = [r for r in ok if r["confirmed"]]
        status = [r["mip"]["status"] for r in rs]
        first_ok = sum(bool(r.get("first_incumbent_confirmed")) for r in ok)
        out.append(
            {
                "contacts": n,
                "solved": f"{len(ok)}/{len(rs)}",
                "statuses": ", ".join(f"{s} {status.count(s)}" for s in sorted(set(status))),
                "first_incumbent": _mean_std([r["first_incumbent_s"] for r in ok]),
                "first_incumbent_confirmed": f"{first_ok}/{len(ok)}",
                "reported": _mean_std([r["mip"]["solve_s"] for r in ok]),
                "gap": max((r["final_gap"] for r in ok), default=None),
                "reported_confirmed": f"{len(conf)}/{len(ok)}",
                "confirmation": _mean_std([r["confirmations"][0]["wall_s"] for r in ok]),
                "to_confirmed": _mean_std([r["first_confirmed_s"] for r in conf]),
            }
        )
    return out
