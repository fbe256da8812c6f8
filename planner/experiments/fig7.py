"""Fig. 7: time to a dynamically feasible contact sequence on the rubble field.

Arms: the learned planner, the quasi-static planner (their time is the first confirmed plan of
:mod:`planner.experiments.trial`) and a mixed-integer contact planner given the number of
contacts (``mip_contacts``, paper: 12, 18, 24), whose solution is confirmed by the same
whole-sequence optimizer (:mod:`planner.experiments.mip_arm`; it needs ``planner.mip``). Every
trial is capped at ``time_limit`` [s]. Mean and standard deviation over the confirmed seeds as
in Fig. 7, with the count of seeds where the arm gave up beside them; with MIP trials, the
solver's own table (``mip.md``, docs/mip.md's) below it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

from planner.experiments import aggregate as agg
from planner.experiments.configs import seeds
from planner.experiments.mip_arm import MIP_COLUMNS, mip_rows, require_mip
from planner.experiments.trial import Trial
from planner.plots import figure, save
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
    """Write table.md/.csv, times.png and, with MIP trials, mip.md/.csv; returns (markdown,
    files)."""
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
    files = [str(md_path), str(csv_path), str(save(fig, out_dir / "times.png"))]
    mip = mip_rows(records)
    if mip:
        mip_note = (
            "MIP arm per contact count: mean ± std (population) over the trials with a "
            "solution; first solution: build + SCIP's first incumbent; reported: build + solve "
            "to the gap limit or the cap; to a confirmed sequence: the MIP call + confirmation."
        )
        *paths, mip_md = write_table(out_dir, "mip", mip, MIP_COLUMNS, mip_note)
        md += "\n" + mip_md
        files += [str(p) for p in paths]
    return md, files
