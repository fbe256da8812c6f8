"""Fig. 8: the quasi-static and the learned planner on rubble field and rubble corridor.

Per scene and planner: the paper's 12 columns (success counts, mean tested sequences, the
dynamics objective and the motion metrics of :func:`planner.plan_file.compute_metrics`), the
honest timings (first solution, first confirmed plan: medians over all trials with a failure as
the budget, its p90, the confirmed count) and the share of plans that use palms; the paper's row
beside ours (``paper:`` in conf/experiment/fig8.yaml).
"""

from __future__ import annotations

from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from planner.experiments import aggregate as agg
from planner.experiments.configs import seeds
from planner.experiments.trial import Trial
from planner.plan_file import METRICS
from planner.plots import figure, save
from planner.tables import write_table

#: Fig. 8 columns 4-12, in the paper's order (plan-file metric names)
PAPER_COLUMNS = ("planning", "dynamics", "tested", *METRICS)
TIMING_COLUMNS = [
    ("first_solution_med", "first solution med [s]"),
    ("first_confirmed_med", "first confirmed med [s]"),
    ("first_confirmed_p90", "first confirmed p90 [s]"),
    ("confirmed", "confirmed"),
    ("palms", "palm share"),
    ("contacts", "contacts (mean)"),
]
COLUMNS = [
    ("scene", "scene"),
    ("planner", "planner"),
    ("source", "source"),
    ("planning", "(1) planning"),
    ("dynamics", "(2) dynamics"),
    ("tested", "(3) tested"),
    ("objective", "(4) objective"),
    ("lin_mom", "(5) lin mom"),
    ("lin_mom_rate", "(6) lin mom rate"),
    ("ang_mom", "(7) ang mom"),
    ("ang_mom_rate", "(8) ang mom rate"),
    ("force_rms", "(9) RMS force"),
    ("torque", "(10) torque"),
    ("lateral_force", "(11) lateral force"),
    ("cop_clearance", "(12) CoP clearance"),
    *TIMING_COLUMNS,
]


def trials(cfg: DictConfig) -> list[Trial]:
    """Every (scene, planner, seed) of ``scenes`` x ``planners`` x ``seeds``, seed by seed: an
    interrupted run holds the same seeds for every scene and planner."""
    return [
        Trial(str(scene), seed, str(planner))
        for seed in seeds(cfg)
        for scene in cfg.scenes
        for planner in cfg.planners
    ]


def summarize(records: list[dict], budget: float) -> dict:
    """One table row from the records of one scene and planner (see the module docstring)."""
    n = len(records)
    planned = [r for r in records if r["planning_success"]]
    feasible = [r for r in records if r["dynamics_success"]]
    row = {
        "source": "ours",
        "planning": f"{len(planned)}/{n}",
        "dynamics": f"{len(feasible)}/{len(planned)}",
        "tested": agg.mean_of(planned, lambda r: r["tested_sequences"]),
        "objective": agg.mean_of(feasible, lambda r: r["actual_objective"]),
        "first_solution_med": agg.median_with_budget(
            (r["first_solution_s"] for r in records), budget
        ),
        "first_confirmed_med": agg.median_with_budget(
            (r["first_confirmed_s"] for r in records), budget
        ),
        "first_confirmed_p90": agg.percentile_with_budget(
            (r["first_confirmed_s"] for r in records), budget, 90
        ),
        "confirmed": f"{agg.count(records, 'confirmed')}/{n}",
        "palms": agg.mean_of(feasible, lambda r: float(r["uses_palms"])),
        "contacts": agg.mean_of(feasible, lambda r: r["contacts"]),
    }
    for m in METRICS[1:]:
        row[m] = agg.step_weighted_mean(records, m)
    return row


def paper_row(cfg: DictConfig, scene: str, planner: str) -> dict | None:
    """The paper's Fig. 8 row of ``scene`` and ``planner`` (None when it has none)."""
    paper = cfg.get("paper") or {}
    values = OmegaConf.select(paper, f"{scene}.{planner}") if paper else None
    if values is None:
        return None
    return {"source": "paper", **dict(zip(PAPER_COLUMNS, list(values), strict=True))}


def rows(records: list[dict], cfg: DictConfig) -> list[dict]:
    """Our row and the paper's for each scene and planner, in config order."""
    groups = agg.group(records, "scene", "planner")
    out = []
    for scene in cfg.scenes:
        for planner in cfg.planners:
            recs = groups.get((scene, planner), [])
            if not recs:
                continue
            ref = paper_row(cfg, scene, planner)
            if ref is not None:
                out.append({"scene": scene, "planner": planner, **ref})
            out.append({"scene": scene, "planner": planner, **summarize(recs, cfg.time_limit)})
    return out


def report(records: list[dict], cfg: DictConfig, out_dir: Path) -> tuple[str, list[str]]:
    """Write table.md/.csv and the timing and metric plots; returns (markdown, files)."""
    note = (
        f"Fig. 8 protocol, {cfg.time_limit:g} s search budget. Timing medians and p90 are over "
        f"all trials, a trial without a confirmed plan (or solution) counting as the budget "
        f"({cfg.time_limit:g} s); (5)-(12) are means over all time steps of the dynamically "
        "feasible trials; palm share and contacts over those trials."
    )
    table_rows = rows(records, cfg)
    md_path, csv_path, md = write_table(out_dir, "table", table_rows, COLUMNS, note)
    files = [str(md_path), str(csv_path)]
    files.append(str(plot_times(records, cfg, out_dir / "first_confirmed.png")))
    files.append(str(plot_ratios(table_rows, out_dir / "ratio_to_paper.png")))
    return md, files


def plot_times(records: list[dict], cfg: DictConfig, path: Path) -> Path:
    """First-confirmed time of every trial per scene and planner, failures at the budget."""
    fig = figure(7.0, 4.0)
    ax = fig.add_subplot()
    groups = agg.group(records, "scene", "planner")
    labels, data = [], []
    for (scene, planner), recs in groups.items():
        labels.append(f"{scene}\n{planner}")
        data.append(agg.with_budget((r["first_confirmed_s"] for r in recs), cfg.time_limit))
    ax.boxplot(data, showfliers=True)
    ax.set_xticks(range(1, len(labels) + 1), labels, fontsize=8)
    ax.axhline(cfg.time_limit, color="r", ls="--", lw=1, label="budget (failures)")
    ax.set_yscale("log")
    ax.set_ylabel("time to first confirmed plan [s]")
    ax.legend(loc="upper left", fontsize=8)
    return save(fig, path)


def plot_ratios(table_rows: list[dict], path: Path) -> Path:
    """Ours / paper for columns (4)-(12), one bar group per scene and planner."""
    import numpy as np

    pairs = {}
    for r in table_rows:
        pairs.setdefault((r["scene"], r["planner"]), {})[r["source"]] = r
    fig = figure(8.0, 4.0)
    ax = fig.add_subplot()
    x = np.arange(len(METRICS))
    keep = [(k, v) for k, v in pairs.items() if "paper" in v and "ours" in v]
    width = 0.8 / max(len(keep), 1)
    for j, ((scene, planner), v) in enumerate(keep):
        ratio = [
            (v["ours"].get(m) or np.nan) / v["paper"][m] if v["paper"].get(m) else np.nan
            for m in METRICS
        ]
        ax.bar(x + j * width, ratio, width, label=f"{scene} {planner}")
    if not keep:  # an experiment without paper rows (smoke): say so on the plot
        ax.text(0.5, 0.5, "no paper rows in this experiment", ha="center", transform=ax.transAxes)
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xticks(x + 0.4 - width / 2, [f"({i + 4})" for i in range(len(METRICS))])
    ax.set_ylabel("ours / paper")
    ax.set_yscale("log")
    if keep:
        ax.legend(fontsize=7)
    return save(fig, path)
