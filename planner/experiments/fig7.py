"""Fig. 7: time to a dynamically feasible contact sequence on the rubble field.

Arms: the learned planner, the quasi-static planner (their time is the first confirmed plan of
:mod:`planner.experiments.trial`) and a mixed-integer contact planner given the number of
contacts (``mip_contacts``, paper: 12, 18, 24), whose solution is confirmed by the same
whole-sequence optimizer; its time is the wall time of the MIP call (build and solve) plus the
confirmation's. Every trial is capped at ``time_limit`` [s]. Mean and standard deviation over
the confirmed seeds as in Fig. 7, with the count of seeds where the arm gave up beside them.

The MIP arm needs ``planner.mip`` (:func:`planner.mip.attempt.plan_and_confirm`, the solve that
docs/mip.md's measurement shares); its records also keep SCIP's first incumbent
(``first_incumbent_s``) and time to the gap limit (``gap_reached_s``).
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

from planner.errors import DyncontactError
from planner.experiments import aggregate as agg
from planner.experiments.protocol import seeds
from planner.experiments.trial import Trial
from planner.plan import compute_metrics, dynamics_steps
from planner.plots import figure, save
from planner.robot import PALMS
from planner.tables import write_table

COLUMNS = [
    ("arm", "arm"),
    ("confirmed", "confirmed"),
    ("gave_up", "gave up"),
    ("mean", "mean [s]"),
    ("std", "std [s]"),
    ("median", "median, failures as cap [s]"),
    ("paper", "paper [s]"),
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


def trials(cfg: DictConfig) -> list[Trial]:
    """Each arm x seed on ``scene``; the mip arm once per ``mip_contacts`` entry."""
    out = []
    for arm in cfg.arms:
        if arm == "mip":
            require_mip()  # fail before any trial runs, not in the middle of the protocol
            ns = [int(n) for n in cfg.mip_contacts]
            out += [Trial(str(cfg.scene), s, "mip", n) for n in ns for s in seeds(cfg)]
        else:
            out += [Trial(str(cfg.scene), s, str(arm)) for s in seeds(cfg)]
    return out


def mip_trial(cfg: DictConfig, trial: Trial, options: dict | None) -> dict:
    """One MIP trial: plan with ``n_contacts`` contacts, confirm its sequence
    (:func:`planner.mip.attempt.plan_and_confirm`). Beside the Fig. 7 fields the record keeps
    SCIP's ``first_incumbent_s``, ``gap_reached_s`` and ``final_gap``."""
    from planner.planning import build_scene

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
    )
    if ok:
        steps = dynamics_steps(seq.trajectory)
        out["n_intervals"] = len(steps) - 1
        out["actual_objective"] = float(seq.objective)
        out["metrics"] = compute_metrics(
            steps, robot.support_dict(), robot.weight, float(seq.objective)
        )
    return out


def _arm(r: dict) -> str:
    return f"mip {r['n_contacts']} contacts" if r["planner"] == "mip" else r["planner"]


def _paper(cfg: DictConfig, arm: str) -> dict:
    key = arm.replace(" contacts", "").replace(" ", "_")
    v = OmegaConf.select(cfg, f"paper.{key}")
    if v is None:
        return {"paper": None, "paper_mean": None, "paper_std": None}
    return {"paper": f"{v[0]} ± {v[1]}", "paper_mean": float(v[0]), "paper_std": float(v[1])}


def within_cap(t: float | None, cap: float) -> float | None:
    """A time to a confirmed sequence [s], or None when there is none within ``cap`` [s]: a
    sequence confirmed after the cap counts as a failure, never as a late success."""
    return t if t is not None and t <= cap else None


def rows(records: list[dict], cfg: DictConfig) -> list[dict]:
    """One row per arm: confirmed count, mean and std over the confirmed, capped median."""
    out = []
    cap = float(cfg.time_limit)
    for (arm,), recs in agg.group(({**r, "arm": _arm(r)} for r in records), "arm").items():
        times = [within_cap(r["first_confirmed_s"], cap) for r in recs]
        mean, std, n = agg.mean_std(times)
        out.append(
            {
                "arm": arm,
                "confirmed": f"{n}/{len(recs)}",
                "gave_up": len(recs) - n,
                "mean": mean,
                "std": std,
                "median": agg.median_with_budget(times, cap),
                **_paper(cfg, arm),
            }
        )
    return out


def report(records: list[dict], cfg: DictConfig, out_dir: Path) -> tuple[str, list[str]]:
    """Write table.md/.csv and times.png; returns (markdown, files)."""
    note = (
        f"Fig. 7 protocol on {cfg.scene}: time to a dynamically feasible (confirmed) contact "
        f"sequence, cap {cfg.time_limit:g} s per trial. Mean and std over the confirmed seeds; "
        "'gave up': seeds without a confirmed sequence within the cap (one confirmed later "
        "counts as given up); the median counts those as the cap."
    )
    table_rows = rows(records, cfg)
    md_path, csv_path, md = write_table(out_dir, "table", table_rows, COLUMNS, note)
    fig = figure(6.0, 3.5)
    ax = fig.add_subplot()
    x = np.arange(len(table_rows))
    for dx, src, label in ((-0.2, "", "ours"), (0.2, "paper_", "paper")):
        mean = [r[f"{src}mean"] or np.nan for r in table_rows]
        std = [r[f"{src}std"] or 0.0 for r in table_rows]
        ax.bar(x + dx, mean, 0.4, yerr=std, label=label, capsize=3)
    ax.legend(fontsize=8)
    ax.set_xticks(x, [f"{r['arm']}\n({r['confirmed']})" for r in table_rows], fontsize=8)
    ax.set_yscale("log")
    ax.set_ylabel("time to a confirmed sequence [s]")
    png = save(fig, out_dir / "times.png")
    return md, [str(md_path), str(csv_path), str(png)]
