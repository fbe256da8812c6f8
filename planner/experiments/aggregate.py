"""Aggregates over trial records, failures counted honestly.

A time of a failed trial (None) counts as the budget in medians and percentiles: the planner gave
nothing within it, so the statistic is over all trials, never over the successes alone. Means and
standard deviations (Fig. 7's form) are over the successes, always reported with the success
count beside them.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

import numpy as np


def with_budget(values: Iterable[float | None], budget: float) -> np.ndarray:
    """The values with every None (a failure) replaced by ``budget`` [s]."""
    return np.array([budget if v is None else float(v) for v in values], dtype=float)


def percentile_with_budget(values: Iterable[float | None], budget: float, q: float) -> float | None:
    """``q``-th percentile over all trials, a failure counting as ``budget``; None without
    trials."""
    v = with_budget(values, budget)
    return float(np.percentile(v, q)) if len(v) else None


def median_with_budget(values: Iterable[float | None], budget: float) -> float | None:
    """Median over all trials (:func:`percentile_with_budget` at q = 50), a failure counting as
    ``budget``; None without trials."""
    return percentile_with_budget(values, budget, 50.0)


def mean_std(values: Iterable[float | None]) -> tuple[float | None, float | None, int]:
    """(mean, sample standard deviation, count) over the values that are not None."""
    v = np.array([float(x) for x in values if x is not None], dtype=float)
    if not len(v):
        return None, None, 0
    return float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else 0.0, len(v)


def count(records: Sequence[dict], key: str) -> int:
    """Number of records whose ``key`` is true."""
    return sum(bool(r.get(key)) for r in records)


def mean_of(records: Sequence[dict], get: Callable[[dict], float | None]) -> float | None:
    """Mean of ``get(record)`` over the records where it is not None."""
    v = [get(r) for r in records]
    v = [float(x) for x in v if x is not None]
    return float(np.mean(v)) if v else None


def step_weighted_mean(records: Sequence[dict], metric: str) -> float | None:
    """Mean of a per-trial metric weighted by its trial's knot intervals: the mean over all time
    steps of all dynamically feasible trials, as Fig. 8's columns 5-12 are defined."""
    pairs = [
        (r["metrics"][metric], r.get("n_intervals") or 0)
        for r in records
        if r.get("dynamics_success") and r.get("metrics", {}).get(metric) is not None
    ]
    w = np.array([n for _, n in pairs], dtype=float)
    if not len(pairs) or w.sum() <= 0:
        return None
    return float(np.dot([m for m, _ in pairs], w) / w.sum())


def group(records: Iterable[dict], *keys: str) -> dict[tuple, list[dict]]:
    """Records grouped by the values of ``keys``, groups in first-seen order."""
    out: dict[tuple, list[dict]] = {}
    for r in records:
        out.setdefault(tuple(r.get(k) for k in keys), []).append(r)
    return out
