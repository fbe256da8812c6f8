"""Fig. 10: the sum of predicted transition objectives against the whole-sequence objective.

Reads the records of another experiment (``source``, default fig8; no trial is rerun): for each
dynamically feasible trial of the ``planners`` (the learned planner: the quasi-static oracle
predicts no objective), x = the sum of the oracle's objective over the reported plan's edges
(``SearchState.d_dyn``) and y = the whole-sequence optimizer's objective of that plan, both in the
optimizer's objective units. A robust linear fit (Huber loss by reweighted least squares, the
scale from the residuals' median absolute deviation) and the Pearson and Spearman coefficients,
over both scenes and per scene.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from omegaconf import DictConfig

from planner.errors import ConfigError
from planner.experiments import aggregate as agg
from planner.experiments.records import load_records
from planner.plots import figure, save
from planner.tables import write_table

COLUMNS = [
    ("scenes", "scenes"),
    ("n", "trials"),
    ("slope", "Huber slope"),
    ("intercept", "Huber intercept"),
    ("pearson", "Pearson r"),
    ("spearman", "Spearman rho"),
]


def trials(cfg: DictConfig) -> list:
    """None: fig10 reads the records of ``source``."""
    return []


def huber_fit(x: np.ndarray, y: np.ndarray, k: float = 1.345) -> tuple[float, float]:
    """(slope, intercept) of a linear fit with Huber's loss by iteratively reweighted least
    squares, the scale re-estimated each step as 1.4826 x the residuals' median absolute
    deviation (k = 1.345: 95 % efficiency at normal residuals), as robust linear models do."""
    a = np.polyfit(x, y, 1)
    for _ in range(100):
        r = y - np.polyval(a, x)
        scale = 1.4826 * np.median(np.abs(r - np.median(r)))
        if not scale > 0:
            break
        w = np.minimum(1.0, k * scale / np.maximum(np.abs(r), 1e-300))
        a_new = np.polyfit(x, y, 1, w=np.sqrt(w))  # polyfit weights multiply the residuals
        if np.allclose(a_new, a, rtol=1e-10, atol=1e-12):
            a = a_new
            break
        a = a_new
    return float(a[0]), float(a[1])


def points(records: list[dict], planners) -> list[dict]:
    """The records with both objectives, of the given planners."""
    return [
        r
        for r in records
        if r["planner"] in planners
        and r.get("dynamics_success")
        and r.get("predicted_objective_sum") is not None
        and r.get("actual_objective") is not None
    ]


def fit_row(recs: list[dict], label: str) -> dict:
    """Fit and correlations of one set of points."""
    from scipy.stats import pearsonr, spearmanr

    row = {"scenes": label, "n": len(recs)}
    if len(recs) < 3:
        return row
    x = np.array([r["predicted_objective_sum"] for r in recs])
    y = np.array([r["actual_objective"] for r in recs])
    row["slope"], row["intercept"] = huber_fit(x, y)
    row["pearson"] = float(pearsonr(x, y).statistic)
    row["spearman"] = float(spearmanr(x, y).statistic)
    return row


def report(_records: list[dict], cfg: DictConfig, out_dir: Path) -> tuple[str, list[str]]:
    """Write table.md/.csv and predicted_vs_actual.png from the source's records."""
    src = Path(str(cfg.out_root)) / str(cfg.source)
    recs = points(load_records(src), set(cfg.planners))
    if not recs:
        raise ConfigError(
            f"fig10 reads source={cfg.source}'s records under {src / 'trials'}: none has both "
            f"objectives for planners {list(cfg.planners)}; run experiment={cfg.source} first"
        )
    groups = agg.group(recs, "scene")
    table_rows = [fit_row(recs, "+".join(s for (s,) in groups))]
    table_rows += [fit_row(g, scene) for (scene,), g in groups.items()]
    note = (
        f"Fig. 10 from {src}'s records ({', '.join(cfg.planners)}): sum of predicted transition "
        "objectives (x) against the whole-sequence objective (y), objective units."
    )
    md_path, csv_path, md = write_table(out_dir, "table", table_rows, COLUMNS, note)
    fig = figure(5.5, 4.5)
    ax = fig.add_subplot()
    for (scene,), g in groups.items():
        ax.scatter(
            [r["predicted_objective_sum"] for r in g],
            [r["actual_objective"] for r in g],
            s=12,
            label=scene,
        )
    top = table_rows[0]
    if "slope" in top:
        xs = np.linspace(0.0, max(r["predicted_objective_sum"] for r in recs), 50)
        ax.plot(xs, top["slope"] * xs + top["intercept"], "k-", lw=1, label="Huber fit")
    ax.set_xlabel("sum of predicted transition objectives")
    ax.set_ylabel("whole-sequence objective")
    ax.legend(fontsize=8)
    png = save(fig, out_dir / "predicted_vs_actual.png")
    return md, [str(md_path), str(csv_path), str(png)]
