"""Learned oracle (paper section VII): networks predict feasibility, objective and CoM state.

The oracle needs only the :class:`TransitionPredictor` interface, which
:class:`planner.bundle.ModelBundle` (numpy, no torch) implements.
"""

from __future__ import annotations

import time
import warnings
from typing import Protocol, runtime_checkable

import numpy as np

from planner.bundle import BUNDLE_FILE, DEFAULT_THRESHOLD, BundleError
from planner.errors import ConfigError
from planner.network import encode_inputs
from planner.oracles.base import DynamicsOracle, OracleResult, TransitionBatch
from planner.transitions.categories import (
    FEATURE_DIMS,
    com_state_to_world,
    encode_batch,
    feature_names,
)


@runtime_checkable
class TransitionPredictor(Protocol):
    """Per-category classifier and regressor: ``predict(category, X)`` takes the
    (n, FEATURE_DIMS[category]) canonical features of :mod:`planner.transitions.categories` and
    returns (feasibility probability (n,), objective (n,) >= 0, com (n, 3) [m], com_vel (n, 3)
    [m/s]), the CoM state after the transition in the canonical (mirrored) frame."""

    def predict(
        self, category: int, X: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]: ...


def _check_bundle(bundle) -> None:
    """Fail at start-up, not mid-search: every category present, each network's inputs the
    planner's features (count and names) and of the size its first layer takes."""
    cats = getattr(bundle, "categories", None)
    if cats is None:  # a duck-typed bundle without metadata
        return
    where = getattr(bundle, "path", None)
    where = f"{where / BUNDLE_FILE}" if where is not None else getattr(bundle, "name", "?")
    missing = sorted(set(range(len(FEATURE_DIMS))) - set(cats))
    if missing:
        raise BundleError(
            f"{where}: model bundle {getattr(bundle, 'name', '?')} lacks categories "
            f"{missing}; the learned planner needs all of 0..{len(FEATURE_DIMS) - 1}"
        )
    for k, entry in getattr(bundle, "meta", {}).get("categories", {}).items():
        k = int(k)
        names = list(entry.get("feature_names", ()))
        if names and len(names) != FEATURE_DIMS[k]:
            raise BundleError(
                f"{where}: category {k}: {len(names)} input features, the planner's "
                f"category {k} has {FEATURE_DIMS[k]}"
            )
        want = feature_names(k)
        diff = [(i, a, b) for i, (a, b) in enumerate(zip(names, want, strict=False)) if a != b]
        if names and diff:
            i, a, b = diff[0]
            raise BundleError(
                f"{where}: category {k}: feature {i} is {a!r}, the planner's is {b!r} "
                f"({len(diff)} of {len(want)} names differ)"
            )
        nets = getattr(bundle, "members", None) or getattr(bundle, "net", None)
        if nets is not None:
            for kind in ("classifier", "regressor"):
                found = nets(k, kind)
                for net in found if isinstance(found, tuple) else (found,):
                    _check_input_size(net, k, kind, where)


def _check_input_size(net, k: int, kind: str, where: str) -> None:
    """The encoded features of category ``k`` match the network's stored input statistics and
    its first linear layer."""
    n = encode_inputs(np.zeros((1, FEATURE_DIMS[k])), net.spec["input"]).shape[1]
    sizes = {"input mean": len(net.spec["input"].get("mean", ())) or n}
    first = next((op for op in net.spec["layers"] if op.get("op") == "linear"), None)
    if first is not None and first.get("weight") in net.weights:
        sizes["first layer"] = int(net.weights[first["weight"]].shape[-1])
    bad = {what: m for what, m in sizes.items() if m != n}
    if bad:
        raise BundleError(
            f"{where}: category {k} {kind}: input size {bad} where the planner's "
            f"{FEATURE_DIMS[k]} features encode to {n}"
        )


def bundle_thresholds(bundle) -> dict[int, float]:
    """{category: threshold} stored in ``bundle`` (``ModelBundle.threshold``); a predictor
    without stored thresholds gets ``DEFAULT_THRESHOLD`` for every category."""
    get = getattr(bundle, "threshold", None)
    cats = getattr(bundle, "categories", None) or range(len(FEATURE_DIMS))
    return {int(k): float(get(k)) if callable(get) else DEFAULT_THRESHOLD for k in cats}


class LearnedOracle(DynamicsOracle):
    """Feasibility = classifier probability >= the category's threshold; d_dyn = predicted
    objective.

    Args:
        bundle: a :class:`TransitionPredictor` (a :class:`planner.bundle.ModelBundle`).
        threshold: probability at or above which a transition counts as feasible, for every
            category. None: each category's threshold stored in the bundle (0.5 where none
            is); a number overrides the stored ones, with a warning naming them.
    """

    name = "learned"

    def __init__(self, bundle: TransitionPredictor, threshold: float | None = None):
        if not isinstance(bundle, TransitionPredictor):
            raise ConfigError(
                f"LearnedOracle needs a TransitionPredictor, got {type(bundle).__name__}"
            )
        _check_bundle(bundle)
        self.bundle = bundle
        stored = bundle_thresholds(bundle)
        if threshold is None:
            self.thresholds, self.threshold_source = stored, "bundle"
        else:
            t = float(threshold)
            if not 0.0 <= t <= 1.0:
                raise ConfigError(f"planner.oracle.threshold must lie in [0, 1], got {threshold}")
            self.thresholds = dict.fromkeys(stored, t)
            self.threshold_source = "planner.oracle.threshold"
            if any(v != t for v in stored.values()):
                warnings.warn(
                    f"planner.oracle.threshold={t} overrides the bundle's per-category "
                    f"thresholds {stored}",
                    stacklevel=2,
                )
        self.calls, self.time_s = 0, 0.0

    @property
    def threshold(self) -> float | None:
        """The one threshold of every category, or None when they differ."""
        values = set(self.thresholds.values())
        return values.pop() if len(values) == 1 else None

    def evaluate(self, batch: TransitionBatch) -> OracleResult:
        t0 = time.perf_counter()
        k = len(batch)
        out = OracleResult.empty(k)
        if k == 0:
            return out
        _, mirrored, groups = encode_batch(batch.stance, batch.moves, batch.com, batch.com_vel)
        for cat, (rows, X) in groups.items():
            prob, obj, com_c, vel_c = self.bundle.predict(cat, X)
            com_w, vel_w = com_state_to_world(
                batch.stance, mirrored[rows], np.asarray(com_c), np.asarray(vel_c)
            )
            # a non-finite prediction is no transition: its CoM would poison every query below
            finite = np.isfinite(np.column_stack([prob, obj, com_w, vel_w])).all(axis=1)
            t = self.thresholds.get(cat, DEFAULT_THRESHOLD)
            out.feasible[rows] = (np.asarray(prob) >= t) & finite
            out.d_dyn[rows] = np.maximum(np.nan_to_num(np.asarray(obj, dtype=float)), 0.0)
            out.com[rows], out.com_vel[rows] = com_w, vel_w
        self.calls += k
        self.time_s += time.perf_counter() - t0
        return out
