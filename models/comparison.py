"""Models side by side on the same held-out rows, with paired scene-bootstrap intervals.

``python models/report.py compare=A,B,C`` scores every model on the same rows; each model other
than the reference gets, per category, its difference from the reference in balanced accuracy,
ROC-AUC and the CoM and velocity MAEs, with an interval from resampling the scenes (1000 draws,
seeded; every draw the same scenes for both models, so scene difficulty cancels).
"""

from __future__ import annotations

import numpy as np

from models.bootstrap import (
    paired_interval,
    weighted_balanced_accuracy,
    weighted_mean,
    weighted_roc_auc,
)
from planner.errors import DyncontactError
from planner.tables import markdown

#: the paired quantities: (label, unit format); "com" and "vel" are the MAEs [mm], [mm/s]
PAIRED = {
    "balanced_accuracy": ("bal. acc.", "+.3f"),
    "roc_auc": ("ROC-AUC", "+.3f"),
    "com": ("CoM MAE mm", "+.1f"),
    "vel": ("vel MAE mm/s", "+.1f"),
}


def same_rows(a: dict, b: dict) -> bool:
    """Whether two rows of :func:`models.scores.evaluate` scored the same data rows."""
    ca, cb = a["_clf"], b["_clf"]
    return np.array_equal(ca["scene"], cb["scene"]) and np.array_equal(ca["y"], cb["y"])


def _statistic(row: dict, quantity: str):
    if quantity in ("com", "vel"):
        return weighted_mean(row["_errors"][quantity]), row["_errors"]["scene"]
    c = row["_clf"]
    if quantity == "balanced_accuracy":
        return weighted_balanced_accuracy(c["y"], c["pred"]), c["scene"]
    return weighted_roc_auc(c["y"], c["p"]), c["scene"]


def paired_difference(
    a: dict, b: dict, quantity: str = "vel", draws: int = 1000, seed: int = 0, level: float = 0.9
) -> tuple[float, float, float]:
    """``b``'s minus ``a``'s ``quantity`` on the same rows and its paired scene-bootstrap
    interval: (difference, lo, hi).

    ``quantity`` is one of ``PAIRED``: for the MAEs a negative difference means ``b`` errs
    less, for balanced accuracy and ROC-AUC a positive one means ``b`` scores higher.

    Raises:
        DyncontactError: if the two rows were not scored on the same rows.
    """
    if not same_rows(a, b):
        raise DyncontactError(
            f"category {a['category']}: the two models were scored on different rows (their "
            "bundles hold different test scenes); compare them with split=unseen"
        )
    sa, scenes = _statistic(a, quantity)
    sb, _ = _statistic(b, quantity)
    return paired_interval(sa, sb, scenes, draws, seed, level)


#: a model's scores in the comparison table
SCORE_COLUMNS = (
    ("category", "cat"),
    ("model", "model"),
    ("feasible_fraction", "base rate", ".1%"),
    ("accuracy", "accuracy", ".1%"),
    ("balanced_accuracy", "bal. acc.", ".3f"),
    ("roc_auc", "ROC-AUC", ".3f"),
    ("mae_com_mm", "CoM MAE mm", ".1f"),
    ("mae_com_vel_mm_s", "vel MAE mm/s", ".1f"),
)


def _diff_cells(ref: dict | None, r: dict | None, draws: int, seed: int, level: float) -> dict:
    """{quantity: "difference (lo to hi)"} of model ``r`` against ``ref`` ("-": other rows)."""
    if r is None or ref is None or not same_rows(ref, r):  # different rows: no paired figure
        return dict.fromkeys(PAIRED, "-")
    cells = {}
    for q, (_, fmt) in PAIRED.items():
        m, lo, hi = paired_difference(ref, r, q, draws, seed, level)
        if not np.isfinite(m):
            cells[q] = "n/a"
        elif not np.isfinite(lo):  # no draw held both classes
            cells[q] = f"{m:{fmt}}"
        else:
            cells[q] = f"{m:{fmt}} ({lo:{fmt}} to {hi:{fmt}})"
    return cells


def compare_markdown(
    tables: dict[str, list[dict]],
    reference: str | None = None,
    draws: int = 1000,
    seed: int = 0,
    level: float = 0.9,
) -> str:
    """Per category, every model's scores (accuracy beside the base rate) and, for each model
    but ``reference`` (default: the first), its paired differences from the reference."""
    names = list(tables)
    ref_name = reference or names[0]
    others = [n for n in names if n != ref_name]
    cats = sorted({r["category"] for t in tables.values() for r in t})
    row = {n: {r["category"]: r for r in tables[n]} for n in names}
    # a model without rows in a category: "-"; a score its rows cannot define: "n/a"
    absent = {q: "-" for q, *_ in SCORE_COLUMNS}
    scores = [{**(row[n].get(k) or absent), "category": k, "model": n} for k in cats for n in names]
    lines = [
        f"#### Scores (reference: {ref_name})",
        "",
        markdown(scores, SCORE_COLUMNS, missing="n/a"),
    ]
    if others:
        diff_cols = (
            ("category", "cat"),
            ("model", "model"),
            *((q, f"{label} ({level:.0%} CI)") for q, (label, _) in PAIRED.items()),
        )
        diffs = [
            {
                "category": k,
                "model": n,
                **_diff_cells(row[ref_name].get(k), row[n].get(k), draws, seed, level),
            }
            for k in cats
            for n in others
        ]
        lines += [
            f"#### Paired differences: model minus {ref_name}",
            "",
            markdown(diffs, diff_cols),
        ]
        lines += [
            f"Intervals: {draws} scene resamples (seed {seed}), the same scenes for both models "
            "in each draw. Balanced accuracy and ROC-AUC: higher is better; MAEs: lower is "
            "better. '-': the models were scored on different rows (use split=unseen).",
        ]
    return "\n".join(lines)
