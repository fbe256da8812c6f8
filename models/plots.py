"""Report figures: a confusion matrix and predicted-vs-actual objective (matplotlib PNGs)."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def confusion_png(m: dict, path: Path, title: str) -> Path:
    plt = _plt()
    cm = np.array([[m["tn"], m["fp"]], [m["fn"], m["tp"]]])
    fig, ax = plt.subplots(figsize=(3.6, 3.2), dpi=120)
    ax.imshow(cm, cmap="Blues")
    for (i, j), v in np.ndenumerate(cm):
        ax.text(j, i, str(v), ha="center", va="center")
    ax.set_xticks([0, 1], ["infeasible", "feasible"])
    ax.set_yticks([0, 1], ["infeasible", "feasible"])
    ax.set_xlabel("predicted")
    ax.set_ylabel("actual")
    ax.set_title(f"{title}: accuracy {m['accuracy']:.1%}")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def objective_png(actual: np.ndarray, pred: np.ndarray, path: Path, title: str) -> Path:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(3.8, 3.6), dpi=120)
    ax.scatter(actual, pred, s=4, alpha=0.5)
    hi = float(max(np.max(actual, initial=1.0), np.max(pred, initial=1.0)))
    ax.plot([0, hi], [0, hi], "k--", linewidth=0.8)
    ax.set_xlabel("actual objective")
    ax.set_ylabel("predicted objective")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
