"""Inference time per sample of a model bundle, as the planner runs it (numpy, float32)."""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from planner.bundle import ModelBundle
from planner.transitions import FEATURE_DIMS


def time_calls(fn: Callable[[], object], repeats: int) -> np.ndarray:
    """Wall times [s] of ``repeats`` calls of ``fn`` after one untimed warm-up call."""
    fn()  # warm up: first-call allocations and caches are not the steady state
    t = np.empty(repeats)
    for i in range(repeats):
        t0 = time.perf_counter()
        fn()
        t[i] = time.perf_counter() - t0
    return t


def inference_us_per_sample(
    bundle: ModelBundle, batches: tuple[int, ...] = (1, 64), repeats: int = 100, seed: int = 0
) -> dict[str, float]:
    """{"batch<B>": microseconds per sample} of ``bundle.predict`` (classifier and regressor of
    one category, as the learned oracle calls them): per category, the median over ``repeats``
    calls on B random standardised-scale inputs, divided by B; then the mean over categories.

    Absolute times depend on the machine and its load: compare models measured in one process.
    """
    rng = np.random.default_rng(seed)
    out = {}
    for b in batches:
        per_cat = []
        for k in bundle.categories:
            x = rng.normal(size=(b, FEATURE_DIMS[k]))
            t = time_calls(lambda k=k, x=x: bundle.predict(k, x), repeats)
            per_cat.append(np.median(t) / b)
        out[f"batch{b}"] = round(1e6 * float(np.mean(per_cat)), 3)
    return out
