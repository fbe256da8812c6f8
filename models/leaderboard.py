"""Ranking models, and the zoo's leaderboard table.

The default model is the best on **validation** scenes (the bundles' early-stopping scenes),
never on test ones, so that the published test figures stay unseen by the choice. The rule
(:func:`rank_key`), applied to per-category validation scores:

1. the highest worst-category balanced accuracy (the planner is only as good as its worst
   category, and balanced accuracy is the score the base rate cannot meet), rounded to 0.001;
2. then the highest worst-category ROC-AUC, rounded to 0.001;
3. then the lowest worst-category final CoM MAE [mm].

Categories where a score is n/a (a class absent from the validation scenes) are left out of that
score's minimum, and so, for the two classification scores, are categories with fewer than
:data:`MIN_INFEASIBLE` infeasible rows, whose few rows cannot resolve them; a model with no
defined score ranks below every model that has one.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from models.metrics import finite_or_none
from planner.tables import markdown

#: the per-category scores of a zoo entry's ``held_out`` / ``validation`` tables
ENTRY_SCORES = (
    "n",
    "base_rate",
    "accuracy",
    "balanced_accuracy",
    "roc_auc",
    "mae_com_mm",
    "mae_com_vel_mm_s",
    "mae_objective",
    "median_ae_objective",
    "median_re_objective",
    "spearman_objective",
)

#: the headline metric that stands in for a leaderboard figure where an entry has no table
HEADLINE_FALLBACK = {
    "mean_roc_auc": "mean_test_roc_auc",
    "min_roc_auc": "min_test_roc_auc",
    "max_mae_com_mm": "max_test_mae_com_mm",
    "max_mae_com_vel_mm_s": "max_test_mae_com_vel_mm_s",
}


#: the fewest infeasible rows a category needs for its balanced accuracy and ROC-AUC to count in
#: a worst-category score (conf/threshold/default.yaml's ``min_infeasible``; the zoo's floors)
MIN_INFEASIBLE = 20


def _resolved(c: Mapping) -> bool:
    """Whether a category's rows hold at least :data:`MIN_INFEASIBLE` infeasible ones (a table
    without counts: assumed so)."""
    n, rate = c.get("n"), c.get("base_rate")
    return n is None or rate is None or round(n * (1.0 - rate)) >= MIN_INFEASIBLE


def _finite(values) -> list[float]:
    return [float(v) for v in values if finite_or_none(v) is not None]


def summary(per_category: Mapping) -> dict[str, float | None]:
    """Mean and worst over categories ({category: {score: value}}) of the ranked scores and of
    the velocity error (shown, not ranked on)."""
    out: dict[str, float | None] = {}
    worst_of = (
        ("balanced_accuracy", min),
        ("roc_auc", min),
        ("mae_com_mm", max),
        ("mae_com_vel_mm_s", max),
        ("spearman_objective", min),
        ("median_re_objective", max),
    )
    classification = ("balanced_accuracy", "roc_auc")
    resolved = [c for c in per_category.values() if _resolved(c)]
    for q, worst in worst_of:
        cats = resolved if q in classification else per_category.values()
        vals = _finite(c.get(q) for c in cats)
        out[f"mean_{q}"] = sum(vals) / len(vals) if vals else None
        out[f"{worst.__name__}_{q}"] = worst(vals) if vals else None
    return out


def rank_key(per_category: Mapping) -> tuple[float, float, float]:
    """The sort key of the ranking rule (module docstring): larger is better."""
    s = summary(per_category)
    bal, auc, com = s["min_balanced_accuracy"], s["min_roc_auc"], s["max_mae_com_mm"]
    return (
        round(bal, 3) if bal is not None else -math.inf,
        round(auc, 3) if auc is not None else -math.inf,
        -com if com is not None else -math.inf,
    )


#: the default's latency budget [us per sample] at batch 1 and 64 (numpy, one thread): the
#: planner queries one transition at a time in its greedy phase and batches of tens otherwise
LATENCY_BUDGET_US = {"batch1": 100.0, "batch64": 10.0}


def within_budget(inference_us: Mapping, budget: Mapping = LATENCY_BUDGET_US) -> bool:
    """Whether an entry's published inference times meet every batch size's budget (an entry
    without a time does not)."""
    return all(
        inference_us.get(b) is not None and float(inference_us[b]) <= t for b, t in budget.items()
    )


def rank(validation: Mapping[str, Mapping]) -> list[str]:
    """Model names, best first, by :func:`rank_key` of their validation scores
    ({name: {category: {score: value}}}); ties keep the given order."""
    return sorted(validation, key=lambda n: rank_key(validation[n]), reverse=True)


def table_scores(rows: list[dict]) -> dict[int, dict]:
    """{category: {score: value}} of rows of :func:`models.scores.evaluate`, as a zoo entry
    stores them (NaN as None: YAML and JSON keep no NaN)."""
    keys = {"n": "test_rows", "base_rate": "feasible_fraction"}
    out = {}
    for r in rows:
        vals = {q: r[keys.get(q, q)] for q in ENTRY_SCORES}
        finite = {q: finite_or_none(v) for q, v in vals.items()}
        out[int(r["category"])] = {
            q: None if v is None else round(float(v), 6) for q, v in finite.items()
        }
        out[int(r["category"])]["n"] = int(r["test_rows"])
    return out


#: the leaderboard's columns: an entry's held-out summary (:func:`summary`) and latency
LEADERBOARD_COLUMNS = (
    ("default", ""),
    ("model", "model"),
    ("dataset", "dataset"),
    ("mean_balanced_accuracy", "bal. acc. mean", ".3f"),
    ("min_balanced_accuracy", "bal. acc. min", ".3f"),
    ("min_roc_auc", "ROC-AUC min", ".3f"),
    ("min_spearman_objective", "obj. Spearman min", ".3f"),
    ("max_median_re_objective", "obj. median rel. err. max", ".1%"),
    ("max_mae_com_mm", "CoM MAE max mm", ".1f"),
    ("max_mae_com_vel_mm_s", "vel MAE max mm/s", ".1f"),
    ("batch1", "us/sample b1", ".1f"),
    ("batch64", "us/sample b64", ".2f"),
)


def leaderboard(entries: Mapping, default: str | None) -> str:
    """One row per zoo entry, on its held-out scenes: mean and worst-category balanced accuracy,
    worst ROC-AUC, the objective's worst Spearman rank correlation and median relative error,
    the worst CoM and velocity MAE, and the inference time per sample; ``*`` marks the default.
    Entries without the per-category figures fall back to their headline metrics where those
    hold the figure, else print ``-``."""
    rows = []
    for e in entries.values():
        per_category = e.held_out.get("categories", {})
        s = summary(per_category)
        for key, headline in HEADLINE_FALLBACK.items():
            if not per_category:  # an entry published without the per-category figures
                s[key] = e.metrics.get(headline)
        rows.append(
            {
                **s,
                **e.inference_us,
                "default": "*" if e.name == default else "",
                "model": f"{e.name} v{e.version}",
                "dataset": e.dataset_version,
            }
        )
    return markdown(rows, LEADERBOARD_COLUMNS).rstrip("\n")
