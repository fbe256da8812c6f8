"""Test metrics of Fig. 9 and the classifier's scores, in numpy.

The feasibility classifier is scored with metrics that its base rate cannot meet: on a category
where 98 % of the rows are feasible, "always feasible" has 98 % accuracy, a balanced accuracy
of 0.5 and no infeasible recall. Probabilities ``p`` are of the *feasible* class; the infeasible
class is the positive one of ``infeasible_precision`` / ``infeasible_recall`` (the planner's
costly error is an infeasible transition passed as feasible).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from planner.conf import yaml_defaults
from planner.errors import ConfigError

#: the final CoM speed [m/s] from which a row ends moving (the error analyses' minority regime:
#: benchmarks/error_anatomy.py, benchmarks/label_sensitivity.py)
MOVING = 0.1

#: why a metric that needs both classes is n/a (see :func:`missing_class`)
NO_INFEASIBLE = "no infeasible rows"
NO_FEASIBLE = "no feasible rows"


def missing_class(y: np.ndarray) -> str | None:
    """The reason ROC-AUC and balanced accuracy are undefined on labels ``y``, else None."""
    y = np.asarray(y, dtype=bool)
    if len(y) == 0:
        return "no rows"
    if y.all():
        return NO_INFEASIBLE
    if not y.any():
        return NO_FEASIBLE
    return None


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


def _ratio(num: int, den: int) -> float:
    return num / den if den else float("nan")


def classifier_metrics(y: np.ndarray, p: np.ndarray, threshold: float = 0.5) -> dict[str, float]:
    """Scores of feasibility probabilities ``p`` against labels ``y`` (True: feasible).

    A row is predicted feasible when ``p >= threshold``. ``balanced_accuracy`` is the mean of
    the feasible and the infeasible recall (0.5 for a constant prediction); it and ``roc_auc``
    are NaN when a class is absent (:func:`missing_class` says which). ``precision`` and
    ``recall`` are the feasible class's, ``infeasible_*`` the infeasible class's.
    """
    y = np.asarray(y, dtype=bool)
    p = np.asarray(p, dtype=float)
    pred = p >= threshold
    tp, fp = int(np.sum(pred & y)), int(np.sum(pred & ~y))
    fn, tn = int(np.sum(~pred & y)), int(np.sum(~pred & ~y))
    recall, inf_recall = _ratio(tp, tp + fn), _ratio(tn, tn + fp)
    return {
        "accuracy": (tp + tn) / max(1, len(y)),
        "balanced_accuracy": 0.5 * (recall + inf_recall),
        "precision": _ratio(tp, tp + fp),
        "recall": recall,
        "infeasible_precision": _ratio(tn, tn + fn),
        "infeasible_recall": inf_recall,
        "roc_auc": roc_auc(y, p),
        "brier": float(np.mean((p - y) ** 2)) if len(y) else float("nan"),
        "feasible_fraction": float(y.mean()) if len(y) else float("nan"),
        "threshold": float(threshold),
        "tp": tp,
        "fp": fp,
        "fn": fn,
        "tn": tn,
    }


def reliability(y: np.ndarray, p: np.ndarray, bins: int = 10) -> dict[str, np.ndarray]:
    """The calibration (reliability) curve: per equal-width probability bin, the mean
    predicted probability, the observed feasible fraction and the row count (empty bins NaN)."""
    y = np.asarray(y, dtype=float)
    p = np.asarray(p, dtype=float)
    b = np.clip((p * bins).astype(int), 0, bins - 1)
    count = np.bincount(b, minlength=bins).astype(float)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_p = np.bincount(b, weights=p, minlength=bins) / count
        frac = np.bincount(b, weights=y, minlength=bins) / count
    return {"edges": np.linspace(0.0, 1.0, bins + 1), "mean_p": mean_p, "frac": frac, "n": count}


@dataclass(frozen=True)
@yaml_defaults("threshold/default.yaml")
class ThresholdRule:
    """How a category's feasibility threshold, the planner's operating point, is chosen on its
    validation scenes.

    A feasible transition the classifier rejects loses the planner a branch; an infeasible one
    it passes costs a failed whole-sequence confirmation. The threshold minimises
    ``(1 - feasible passed) + cost_ratio * infeasible passed`` over the validation rows (with
    ``cost_ratio`` 1: the balanced-accuracy optimum), among the thresholds that pass at least
    ``min_feasible_passed`` of the feasible rows, so that no category starves the search.

    Attributes:
        min_feasible_passed: least share of feasible validation rows passed, in [0, 1].
        min_infeasible: fewest infeasible validation rows that resolve the trade-off; with
            fewer, the category takes ``default`` (lowered where it passes too few feasible rows).
        cost_ratio: cost of an infeasible row passed relative to a feasible one rejected, per rate.
        default: the threshold of a category whose rows cannot resolve the trade-off.
    """

    # defaults: conf/threshold/default.yaml
    min_feasible_passed: float
    min_infeasible: int
    cost_ratio: float
    default: float

    def __post_init__(self):
        for key in ("min_feasible_passed", "default"):
            v = getattr(self, key)
            if isinstance(v, bool) or not isinstance(v, int | float) or not 0.0 <= v <= 1.0:
                raise ConfigError(f"threshold.{key} must lie in [0, 1], got {v!r}")
        if not self.cost_ratio > 0:
            raise ConfigError(f"threshold.cost_ratio must be > 0, got {self.cost_ratio!r}")
        if int(self.min_infeasible) != self.min_infeasible or self.min_infeasible < 1:
            raise ValueError(
                f"threshold.min_infeasible must be an integer >= 1, got {self.min_infeasible!r}"
            )

    @classmethod
    def from_config(cls, node) -> ThresholdRule | None:
        """The rule of a config's ``threshold`` node (a mapping; None or null: no thresholds).

        Raises:
            ConfigError: a key that is not a field (the message lists the valid ones) or a
                value out of range.
        """
        if node is None:
            return None
        node = dict(node)
        valid = [f.name for f in fields(cls)]
        unknown = sorted(set(node) - set(valid))
        if unknown:
            raise ConfigError(f"threshold: unknown keys {unknown}; valid: {valid}")
        return cls(**node)


def choose_threshold(y: np.ndarray, p: np.ndarray, rule: ThresholdRule | None = None) -> dict:
    """The feasibility threshold of :class:`ThresholdRule` on validation rows (y, p).

    The confusion of a threshold t changes only at the rows' probabilities, so the candidates
    are 0 and the midpoints between consecutive distinct probabilities (a row is never on the
    edge). Ties in cost go to the lower threshold, which passes more feasible rows.

    Args:
        y: labels (True: feasible), p: feasibility probabilities, both (N,); the validation
            rows, never the test ones.
        rule: the operating point's rule.

    Returns:
        {"threshold", "chosen", "n_rows", "n_infeasible", "feasible_passed",
        "infeasible_rejected", "infeasible_passed", "reason"}: ``chosen`` is False where the
        rows cannot resolve the trade-off (``reason`` says why, ``threshold`` is the default).
    """
    rule = rule or ThresholdRule()
    y, p = np.asarray(y, dtype=bool), np.asarray(p, dtype=float)
    out = {"n_rows": len(y), "n_infeasible": int((~y).sum())}
    u = np.unique(p)
    cand = np.concatenate([[0.0], 0.5 * (u[1:] + u[:-1])]) if len(u) else np.array([0.0])
    # rows passed at each candidate: those with p >= the candidate
    tpr = _passed(p[y], cand)
    fpr = _passed(p[~y], cand)
    ok = tpr >= rule.min_feasible_passed - 1e-12 if y.any() else np.ones(len(cand), bool)
    if out["n_infeasible"] < rule.min_infeasible or not y.any():
        t = float(rule.default)
        if y.any() and _passed(p[y], np.array([t]))[0] < rule.min_feasible_passed - 1e-12:
            t = float(cand[ok].max())  # the highest that still passes enough feasible rows
        why = (
            f"{out['n_infeasible']} infeasible validation rows cannot resolve the trade-off "
            f"(it needs at least {rule.min_infeasible}): the default {rule.default:g}"
            if y.any()
            else "no feasible validation rows: the default"
        )
        return {**out, **_at(y, p, t), "chosen": False, "reason": why}
    cost = (1.0 - tpr) + rule.cost_ratio * fpr
    cost[~ok] = np.inf
    t = float(cand[int(np.argmin(cost))])
    return {**out, **_at(y, p, t), "chosen": True, "reason": None}


def _passed(q: np.ndarray, cand: np.ndarray) -> np.ndarray:
    """Share of the probabilities ``q`` at or above each candidate threshold (NaN: no rows)."""
    if len(q) == 0:
        return np.full(len(cand), np.nan)
    q = np.sort(q)
    return 1.0 - np.searchsorted(q, cand, side="left") / len(q)


def _at(y: np.ndarray, p: np.ndarray, t: float) -> dict:
    """Threshold ``t`` with the shares of feasible rows it passes and infeasible it rejects."""
    fe = float(np.mean(p[y] >= t)) if y.any() else None
    bad = (~y).any()
    return {
        "threshold": t,
        "feasible_passed": fe,
        "infeasible_passed": float(np.mean(p[~y] >= t)) if bad else None,
        "infeasible_rejected": float(np.mean(p[~y] < t)) if bad else None,
    }


def regressor_metrics(y: np.ndarray, pred: np.ndarray) -> dict[str, float]:
    """Fig. 9 regression columns: MAE of the objective, final CoM [mm], CoM velocity [mm/s],
    and the objective's scores that its heavy tail does not dominate.

    ``mae_*`` are mean absolute errors over samples and axes (the literal MAE); ``dist_*`` are the
    stricter mean Euclidean (3-D) errors, reported beside them. The objective's distribution is
    heavy-tailed (its mean is many times its median), so its MAE measures the tail; the median
    absolute error, the median relative error (over rows with a non-zero objective) and
    Spearman's rank correlation say how well the regressor prices and orders typical
    transitions, which is what the planner's edge costs need.
    """
    from scipy.stats import spearmanr

    e = pred - y
    ae = np.abs(e[:, 0])
    nz = y[:, 0] != 0
    rho = spearmanr(pred[:, 0], y[:, 0]).statistic if len(y) > 2 else np.nan
    return {
        "mean_objective": float(np.mean(y[:, 0])),
        "median_objective": float(np.median(y[:, 0])),
        "mae_objective": float(np.mean(ae)),
        "median_ae_objective": float(np.median(ae)),
        "median_re_objective": float(np.median(ae[nz] / np.abs(y[nz, 0]))) if nz.any() else np.nan,
        "spearman_objective": float(rho),
        "mae_com_mm": float(np.mean(row_abs_error(y[:, 1:4], pred[:, 1:4]))),
        "mae_com_vel_mm_s": float(np.mean(row_abs_error(y[:, 4:7], pred[:, 4:7]))),
        "dist_com_mm": float(1e3 * np.mean(np.linalg.norm(e[:, 1:4], axis=1))),
        "dist_com_vel_mm_s": float(1e3 * np.mean(np.linalg.norm(e[:, 4:7], axis=1))),
    }


def row_abs_error(y: np.ndarray, pred: np.ndarray, scale: float = 1e3) -> np.ndarray:
    """Per row, the mean over axes of ``|pred - y|`` times ``scale`` (1e3: [m] to [mm], [m/s] to
    [mm/s]). Their mean is the MAE (every row has the same axes); the per-row errors are what
    scene intervals and paired comparisons resample."""
    return scale * np.abs(np.asarray(pred) - np.asarray(y)).mean(axis=1)


def finite_or_none(value):
    """``value`` as JSON and YAML store a score: None where it is undefined (None, NaN, or
    infinite: neither format keeps NaN), else ``value`` itself (an int stays an int)."""
    return None if value is None or not math.isfinite(float(value)) else value
