"""A stored feasibility threshold checked by recomputing it by brute force on its rows."""

from __future__ import annotations

import numpy as np

from models.metrics import ThresholdRule


def check_threshold(th: dict, y: np.ndarray, p: np.ndarray, rule: ThresholdRule) -> None:
    """``th`` (a ``choose_threshold`` result or a bundle.json threshold entry, value under
    ``threshold`` or ``value``) is the rule's operating point on validation rows (y, p): its
    shares are the true ones, it passes at least the rule's share of the feasible rows, and no
    other threshold that does has a lower cost (every distinct probability and 0 tried)."""
    y, p = np.asarray(y, bool), np.asarray(p, float)
    t = th["threshold"] if "threshold" in th else th["value"]
    assert th["n_rows"] == len(y) and th["n_infeasible"] == (~y).sum()
    if y.any():
        assert th["feasible_passed"] == np.mean(p[y] >= t) >= rule.min_feasible_passed - 1e-12
    if (~y).any():
        assert th["infeasible_rejected"] == np.mean(p[~y] < t)
    if not th["chosen"]:
        assert (~y).sum() < rule.min_infeasible and "cannot resolve" in th["reason"]
        lowered = t < rule.default and np.mean(p[y] >= rule.default) < rule.min_feasible_passed
        assert t == rule.default or lowered
        return
    assert (~y).sum() >= rule.min_infeasible

    def cost(c: float) -> float:
        return (1 - np.mean(p[y] >= c)) + rule.cost_ratio * np.mean(p[~y] >= c)

    best = cost(t)
    for c in np.concatenate([[0.0], np.unique(p)]):
        if np.mean(p[y] >= c) >= rule.min_feasible_passed - 1e-12:
            assert cost(c) >= best - 1e-12, (c, cost(c), t, best)
