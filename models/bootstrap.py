"""Scene bootstrap: the scene resample, the interval of a mean, and paired metric intervals.

Rows of one scene are correlated (a walk visits similar states), so a resample draws *scenes*
with replacement and weighs each row by how often its scene was drawn. Two models scored on the
same rows share every draw: the spread of the per-draw difference of their metrics is the paired
interval, much narrower than either model's own, since scene-to-scene difficulty cancels.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

import numpy as np

#: one statistic of weighted rows: (row weights (draws, N)) -> per-draw values (draws,)
Statistic = Callable[[np.ndarray], np.ndarray]


def scene_draws(
    n_scenes: int, draws: int = 1000, seed: int = 0, chunk: int = 250
) -> Iterator[np.ndarray]:
    """Scene counts of ``draws`` resamples, in chunks of shape (<= chunk, n_scenes).

    Each draw picks ``n_scenes`` scenes with replacement; entry (d, s) is how often draw d
    picked scene s, so every row sums to ``n_scenes``. Seeded, and the chunking does not change
    the draws: the same (n_scenes, draws, seed) give the same counts for any ``chunk``.
    """
    rng = np.random.default_rng(seed)
    done = 0
    while done < draws:
        m = min(chunk, draws - done)
        yield rng.multinomial(n_scenes, np.full(n_scenes, 1.0 / max(1, n_scenes)), size=m)
        done += m


def scene_weights(
    scenes: np.ndarray, draws: int = 1000, seed: int = 0, chunk: int = 250
) -> Iterator[np.ndarray]:
    """Row weights of ``draws`` scene resamples, in chunks of (<= chunk, N).

    Each draw picks as many scenes as there are, with replacement (:func:`scene_draws`); a row's
    weight is the number of times its scene was picked. Seeded: the same scenes give the same
    draws.
    """
    _, inv = np.unique(np.asarray(scenes), return_inverse=True)
    n_scenes = int(inv.max()) + 1 if len(inv) else 0
    for counts in scene_draws(n_scenes, draws, seed, chunk):
        yield counts[:, inv].astype(float)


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
    # per scene, not per row: a draw's mean is (counts . scene sums) / (counts . scene sizes)
    draw = np.concatenate(list(scene_draws(len(sums), n_boot, seed)))
    means = (draw @ sums) / (draw @ counts)
    tail = 50.0 * (1.0 - level)
    lo, hi = np.percentile(means, [tail, 100.0 - tail])
    return float(lo), float(hi)


def weighted_mean(values: np.ndarray) -> Statistic:
    """The weighted row mean of ``values`` (an MAE from per-row errors)."""
    v = np.asarray(values, dtype=float)

    def stat(w: np.ndarray) -> np.ndarray:
        with np.errstate(invalid="ignore", divide="ignore"):
            return (w @ v) / w.sum(axis=1)

    return stat


def weighted_balanced_accuracy(y: np.ndarray, pred: np.ndarray) -> Statistic:
    """Mean of the weighted feasible and infeasible recalls (NaN in a draw without a class)."""
    y, pred = np.asarray(y, dtype=bool), np.asarray(pred, dtype=bool)
    hit = (pred == y).astype(float)

    def stat(w: np.ndarray) -> np.ndarray:
        with np.errstate(invalid="ignore", divide="ignore"):
            pos = (w[:, y] @ hit[y]) / w[:, y].sum(axis=1)
            neg = (w[:, ~y] @ hit[~y]) / w[:, ~y].sum(axis=1)
        return 0.5 * (pos + neg)

    return stat


def weighted_roc_auc(y: np.ndarray, p: np.ndarray) -> Statistic:
    """ROC-AUC with row weights: the weighted share of (feasible, infeasible) pairs ordered,
    ties counting one half; with unit weights it is :func:`models.metrics.roc_auc`."""
    y, p = np.asarray(y, dtype=bool), np.asarray(p, dtype=float)
    order = np.argsort(p, kind="mergesort")
    _, start = np.unique(p[order], return_index=True)  # first sorted index of each tie group
    ys = y[order]

    def stat(w: np.ndarray) -> np.ndarray:
        ws = w[:, order]
        pos = np.add.reduceat(ws * ys, start, axis=1)  # weight of each tie group's classes
        neg = np.add.reduceat(ws * ~ys, start, axis=1)
        below = np.cumsum(neg, axis=1) - neg  # infeasible weight strictly below the group
        with np.errstate(invalid="ignore", divide="ignore"):
            num = (pos * (below + 0.5 * neg)).sum(axis=1)
            return num / (pos.sum(axis=1) * neg.sum(axis=1))

    return stat


def paired_interval(
    a: Statistic,
    b: Statistic,
    scenes: np.ndarray,
    draws: int = 1000,
    seed: int = 0,
    level: float = 0.9,
    min_defined: float = 0.9,
) -> tuple[float, float, float]:
    """(b - a on all rows, lo, hi): the difference of one statistic between two models on the
    same rows and its ``level`` scene-bootstrap interval.

    A draw whose resampled scenes lack a class leaves ROC-AUC and balanced accuracy undefined;
    the interval is NaN unless at least ``min_defined`` of the draws define it (an interval
    over the few draws that happen to hold both classes would be a conditional one)."""
    n = len(scenes)
    full = np.ones((1, n))
    diff = float((b(full) - a(full))[0]) if n else float("nan")
    d = np.concatenate([b(w) - a(w) for w in scene_weights(scenes, draws, seed)]) if n else []
    d = np.asarray(d, dtype=float)
    d = d[np.isfinite(d)]
    if len(d) == 0 or len(d) < min_defined * draws:
        return diff, float("nan"), float("nan")
    tail = 50.0 * (1.0 - level)
    lo, hi = np.percentile(d, [tail, 100.0 - tail])
    return diff, float(lo), float(hi)
