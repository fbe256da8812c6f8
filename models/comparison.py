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

#: the paired quantities: (label, unit format); "com" and "vel" are the MAEs [mm], [mm/s]
PAIRED = {
    "balanced_accuracy": ("bal. acc.", "+.3f"),
    "roc_auc": ("ROC-AUC", "+.3f"),
    "com": ("CoM MAE mm", "+.1f"),
    "vel": ("vel MAE mm/s", "+.1f"),
}


def same_rows(a: dict, b: dict) -> bool:
    """Whether two rows of :func:`models.reporting.evaluate` scored the same data rows."""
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


def _cell(v: float, fmt: str) -> str:
    return "n/a" if not np.isfinite(v) else format(v, fmt.lstrip("+"))


def _model_cells(r: dict | None) -> str:
    if r is None:
        return "- | - | - | - | - | -"
    return (
        f"{r['feasible_fraction']:.1%} | {r['accuracy']:.1%} | "
        f"{_cell(r['balanced_accuracy'], '.3f')} | {_cell(r['roc_auc'], '.3f')} | "
        f"{_cell(r['mae_com_mm'], '.1f')} | {_cell(r['mae_com_vel_mm_s'], '.1f')}"
    )


def _diff_cells(ref: dict | None, r: dict | None, draws: int, seed: int, level: float) -> str:
    if r is None or ref is None or not same_rows(ref, r):  # different rows: no paired figure
        return " | ".join("-" for _ in PAIRED)
    cells = []
    for q, (_, fmt) in PAIRED.items():
        m, lo, hi = paired_difference(ref, r, q, draws, seed, level)
        if not np.isfinite(m):
            cells.append("n/a")
        elif not np.isfinite(lo):  # no draw held both classes
            cells.append(f"{m:{fmt}}")
        else:
            cells.append(f"{m:{fmt}} ({lo:{fmt}} to {hi:{fmt}})")
    return " | ".join(cells)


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
    cols = "base rate | accuracy | bal. acc. | ROC-AUC | CoM MAE mm | vel MAE mm/s"
    lines = [f"#### Scores (reference: {ref_name})", "", "| cat | model | " + cols + " |"]
    lines.append("|" + "---|" * 8)
    for k in cats:
        lines += [f"| {k} | {n} | {_model_cells(row[n].get(k))} |" for n in names]
    if others:
        diff_cols = " | ".join(f"{label} ({level:.0%} CI)" for label, _ in PAIRED.values())
        lines += ["", f"#### Paired differences: model minus {ref_name}", ""]
        lines += ["| cat | model | " + diff_cols + " |", "|" + "---|" * (2 + len(PAIRED))]
        for k in cats:
            for n in others:
                cells = _diff_cells(row[ref_name].get(k), row[n].get(k), draws, seed, level)
                lines.append(f"| {k} | {n} | {cells} |")
        lines += [
            "",
            f"Intervals: {draws} scene resamples (seed {seed}), the same scenes for both models "
            "in each draw. Balanced accuracy and ROC-AUC: higher is better; MAEs: lower is "
            "better. '-': the models were scored on different rows (use split=unseen).",
        ]
    return "\n".join(lines)
