"""The models' figures (a confusion matrix, predicted against actual objective, calibration),
drawn with the one plotting helper, :mod:`planner.plots`."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from planner.plots import figure, save


def confusion_png(m: dict, path: Path, title: str) -> Path:
    cm = np.array([[m["tn"], m["fp"]], [m["fn"], m["tp"]]])
    fig = figure(3.6, 3.2)
    ax = fig.add_subplot()
    ax.imshow(cm, cmap="Blues")
    for (i, j), v in np.ndenumerate(cm):
        ax.text(j, i, str(v), ha="center", va="center")
    ax.set_xticks([0, 1], ["infeasible", "feasible"])
    ax.set_yticks([0, 1], ["infeasible", "feasible"])
    ax.set_xlabel("predicted")
    ax.set_ylabel("actual")
    ax.set_title(f"{title}: accuracy {m['accuracy']:.1%}")
    return save(fig, path)


def objective_png(actual: np.ndarray, pred: np.ndarray, path: Path, title: str) -> Path:
    fig = figure(3.8, 3.6)
    ax = fig.add_subplot()
    ax.scatter(actual, pred, s=4, alpha=0.5)
    hi = float(max(np.max(actual, initial=1.0), np.max(pred, initial=1.0)))
    ax.plot([0, hi], [0, hi], "k--", linewidth=0.8)
    ax.set_xlabel("actual objective")
    ax.set_ylabel("predicted objective")
    ax.set_title(title)
    return save(fig, path)


def reliability_png(curves: dict[int, dict], path: Path, title: str) -> Path:
    """Calibration of the feasibility classifier: one panel per category, the observed feasible
    fraction of each probability bin against its mean predicted probability (the diagonal is
    perfect calibration; the marker area follows the bin's row count).

    Args:
        curves: {category: :func:`models.metrics.reliability` of its rows, plus "base_rate"}.
    """
    cats = sorted(curves)
    cols = min(5, max(1, len(cats)))
    rows = -(-len(cats) // cols) or 1
    fig = figure(2.6 * cols, 2.6 * rows)
    axes = fig.subplots(rows, cols, squeeze=False)
    for ax in axes.flat[len(cats) :]:
        ax.set_axis_off()
    for ax, k in zip(axes.flat, cats, strict=False):
        c = curves[k]
        ok = c["n"] > 0
        ax.plot([0, 1], [0, 1], "k--", linewidth=0.7)
        size = 8 + 60 * c["n"][ok] / max(1.0, c["n"].max())
        ax.plot(c["mean_p"][ok], c["frac"][ok], "-", color="tab:blue", linewidth=0.8)
        ax.scatter(c["mean_p"][ok], c["frac"][ok], s=size, color="tab:blue")
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.set_title(f"cat {k}: n {int(c['n'].sum())}, base {c['base_rate']:.1%}", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("predicted p(feasible)", fontsize=7)
    for ax in axes[:, 0]:
        ax.set_ylabel("observed feasible", fontsize=7)
    fig.suptitle(title, fontsize=9)
    return save(fig, path)
