"""Test metrics of Fig. 9 and the classifier's usual scores, in numpy."""

from __future__ import annotations

import numpy as np


def roc_auc(y: np.ndarray, p: np.ndarray) -> float:
    """Area under the ROC curve (Mann-Whitney U with tied ranks); NaN with one class only."""
    y = np.asarray(y, dtype=bool)
    n_pos, n_neg = int(y.sum()), int((~y).sum())
    if n_pos == 0 or n_neg == 0:
        return float("nan")
    order = np.argsort(p, kind="mergesort")
    ranks = np.empty(len(p))
    sp = np.asarray(p)[order]
    i = 0
    while i < len(sp):  # average ranks of ties
        j = i
        while j + 1 < len(sp) and sp[j + 1] == sp[i]:
            j += 1
        ranks[order[i : j + 1]] = 0.5 * (i + j) + 1
        i = j + 1
    return float((ranks[y].sum() - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))


def classifier_metrics(y: np.ndarray, p: np.ndarray, threshold: float = 0.5) -> dict[str, float]:
    """accuracy, precision, recall, ROC-AUC and Brier score of probabilities ``p``."""
    y = np.asarray(y, dtype=bool)
    pred = np.asarray(p) >= threshold
    tp, fp = int(np.sum(pred & y)), int(np.sum(pred & ~y))
    fn, tn = int(np.sum(~pred & y)), int(np.sum(~pred & ~y))
    return {
        "accuracy": (tp + tn) / max(1, len(y)),
        "precision": tp / (tp + fp) if tp + fp else float("nan"),
        "recall": tp / (tp + fn) if tp + fn else float("nan"),
        "roc_auc": roc_auc(y, p),
        "brier": float(np.mean((np.asarray(p) - y) ** 2)),
        "feasible_fraction": float(y.mean()) if len(y) else float("nan"),
        "tp": tp,
        "fp": fp,
        "fn": fn,
        "tn": tn,
    }


def regressor_metrics(y: np.ndarray, pred: np.ndarray) -> dict[str, float]:
    """Fig. 9 regression columns: MAE of the objective, final CoM [mm], CoM velocity [mm/s].

    ``mae_*`` are mean absolute errors over samples and axes (the literal MAE); ``dist_*`` are the
    stricter mean Euclidean (3-D) errors, reported beside them.
    """
    e = pred - y
    return {
        "mean_objective": float(np.mean(y[:, 0])),
        "mae_objective": float(np.mean(np.abs(e[:, 0]))),
        "mae_com_mm": float(1e3 * np.mean(np.abs(e[:, 1:4]))),
        "mae_com_vel_mm_s": float(1e3 * np.mean(np.abs(e[:, 4:7]))),
        "dist_com_mm": float(1e3 * np.mean(np.linalg.norm(e[:, 1:4], axis=1))),
        "dist_com_vel_mm_s": float(1e3 * np.mean(np.linalg.norm(e[:, 4:7], axis=1))),
    }


def scene_bootstrap(
    errors: np.ndarray,
    scenes: np.ndarray,
    n_boot: int = 2000,
    level: float = 0.9,
    seed: int = 0,
) -> tuple[float, float]:
    """Interval of the row-mean of ``errors`` when the test *scenes* are resampled.

    Rows of one scene are correlated (a walk visits similar states), and a few scenes can carry
    most of a held-out MAE, so the interval resamples scenes with replacement, not rows: the
    uncertainty of a figure measured on a few dozen held-out scenes. For two models scored on
    the same rows, pass the per-row difference of their errors to get a paired interval.

    Args:
        errors: per-row error, shape (N,), in the unit of the reported figure.
        scenes: per-row scene id, shape (N,).
        n_boot: bootstrap resamples.
        level: central coverage of the interval (0.9: the 5th to the 95th percentile).
        seed: resampling seed (the interval is deterministic).

    Returns:
        (lo, hi); (NaN, NaN) without rows.
    """
    errors, scenes = np.asarray(errors, dtype=float), np.asarray(scenes)
    if errors.shape != scenes.shape:
        raise ValueError(f"errors {errors.shape} and scenes {scenes.shape} differ in shape")
    if len(errors) == 0:
        return float("nan"), float("nan")
    _, inv = np.unique(scenes, return_inverse=True)
    sums = np.bincount(inv, weights=errors)
    counts = np.bincount(inv).astype(float)
    rng = np.random.default_rng(seed)
    draw = rng.multinomial(len(sums), np.full(len(sums), 1.0 / len(sums)), size=n_boot)
    means = (draw @ sums) / (draw @ counts)
    tail = 50.0 * (1.0 - level)
    lo, hi = np.percentile(means, [tail, 100.0 - tail])
    return float(lo), float(hi)
