"""Learned oracle (paper section VII): networks predict feasibility, objective and CoM state.

The oracle only needs the small :class:`TransitionPredictor` interface;
:class:`planner.bundle.ModelBundle` (numpy, no torch) is the implementation the project ships.
This module imports no torch, lightning or mlflow.
"""

from __future__ import annotations

import time
from typing import Protocol, runtime_checkable

import numpy as np

from planner.errors import ConfigError
from planner.oracles.base import DynamicsOracle, OracleResult, TransitionBatch
from planner.transitions.categories import FEATURE_DIMS, com_state_to_world, encode_batch


@runtime_checkable
class TransitionPredictor(Protocol):
    """Per-category classifier and regressor, queried in the canonical frame.

    ``predict(category, X)`` takes the (n, FEATURE_DIMS[category]) features of
    :mod:`planner.transitions.categories` and returns (prob (n,) feasibility probability,
    objective (n,) >= 0, com (n, 3) [m], com_vel (n, 3) [m/s]), CoM state after the transition in
    the canonical (mirrored) frame.
    """

    def predict(
        self, category: int, X: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]: ...


def _check_bundle(bundle) -> None:
    """Fail at start-up, not mid-search: every category present, inputs of the right size."""
    cats = getattr(bundle, "categories", None)
    if cats is None:  # a duck-typed bundle without metadata
        return
    missing = sorted(set(range(len(FEATURE_DIMS))) - set(cats))
    if missing:
        raise ConfigError(
            f"model bundle {getattr(bundle, 'name', '?')} lacks categories "
            f"{missing}; the learned planner needs all of 0..9"
        )
    for k, entry in getattr(bundle, "meta", {}).get("categories", {}).items():
        n = len(entry.get("feature_names", ()))
        if n and n != FEATURE_DIMS[int(k)]:
            raise ConfigError(
                f"model bundle category {k}: {n} input features, the planner's "
                f"category {k} has {FEATURE_DIMS[int(k)]}"
            )


class LearnedOracle(DynamicsOracle):
    """Feasibility = classifier probability >= ``threshold``; d_dyn = predicted objective.

    Args:
        bundle: a :class:`TransitionPredictor` (a :class:`planner.bundle.ModelBundle`).
        threshold: probability above which a transition counts as feasible.
    """

    name = "learned"

    def __init__(self, bundle: TransitionPredictor, threshold: float = 0.5):
        if not isinstance(bundle, TransitionPredictor):
            raise ConfigError(
                f"LearnedOracle needs a TransitionPredictor, got {type(bundle).__name__}"
            )
        _check_bundle(bundle)
        self.bundle, self.threshold = bundle, float(threshold)
        self.calls, self.time_s = 0, 0.0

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
            out.feasible[rows] = np.asarray(prob) >= self.threshold
            out.d_dyn[rows] = np.maximum(np.asarray(obj, dtype=float), 0.0)
            out.com[rows], out.com_vel[rows] = com_w, vel_w
        self.calls += k
        self.time_s += time.perf_counter() - t0
        return out
