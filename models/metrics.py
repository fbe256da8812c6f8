"""Test metrics of Fig. 9 and the classifier's scores, in numpy.

The feasibility classifier is scored with metrics that its base rate cannot meet: on a category
where 98 % of the rows are feasible, "always feasible" has 98 % accuracy, a balanced accuracy
of 0.5 and no infeasible recall. Probabilities ``p`` are of the *feasible* class; the infeasible
class is the positive one of ``infeasible_precision`` / ``infeasible_recall`` (the planner's
costly error is an infeasible transition passed as feasible).
"""

from __future__ import annotations

import math

import numpy as np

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


def _refused(t: float, passed: float, feasible: float, least: float) -> dict:
    """The guard's verdict on a candidate threshold ``t`` (see :func:`choose_threshold`)."""
    return {
        "threshold": None,
        "candidate": t,
        "infeasible_passed": passed,
        "feasible_passed": feasible,
        "reason": f"the threshold {t:.4g} that passes {passed:.1%} of the infeasible rows passes "
        f"only {feasible:.1%} of the feasible ones (min_feasible_passed {least:g}): the "
        "classifier does not separate them at this rate",
    }


def choose_threshold(
    y: np.ndarray,
    p: np.ndarray,
    max_infeasible_passed: float,
    min_feasible_passed: float | None = None,
) -> dict:
    """The lowest feasibility threshold whose false-feasible rate on (y, p) is within a rate.

    The false-feasible rate of a threshold t is the fraction of infeasible rows with
    ``p >= t``; it only falls as t rises, so the lowest admissible t lies just above the
    probability of the infeasible row ranked ``floor(rate * n_infeasible) + 1``-th from the
    top. Every t up to the next probability of any row has the same confusion on these rows;
    the midpoint of the two is returned, so that the binding infeasible row is not on the edge.

    A positive rate below ``1 / n_infeasible`` cannot be resolved on these rows: it lets no
    infeasible row pass, so the threshold would be set by the single most confident infeasible
    row (on 7 rows at 5 %, a threshold of 0.9999998 that passed no feasible row either). Such a
    category gets no threshold (None, with the reason), as one without infeasible rows.

    Args:
        y: labels (True: feasible), p: feasibility probabilities, both (N,); the validation
            rows, never the test ones.
        max_infeasible_passed: the stated rate of infeasible rows passed as feasible, in [0, 1].
        min_feasible_passed: optional guard, in [0, 1]: where the threshold that meets the rate
            passes a smaller share of the feasible rows (a classifier that cannot separate the
            classes at that rate), no threshold is chosen (None, with the reason, and the
            candidate's ``candidate`` and passed shares).

    Returns:
        {"threshold", "max_infeasible_passed", "n_rows", "n_infeasible", "infeasible_passed",
        "feasible_passed", "reason"}: with no infeasible row the threshold is None (the caller
        keeps its default) and ``reason`` says why.
    """
    rate = float(max_infeasible_passed)
    if not 0.0 <= rate <= 1.0:
        raise ValueError(f"max_infeasible_passed must lie in [0, 1], got {rate!r}")
    y, p = np.asarray(y, dtype=bool), np.asarray(p, dtype=float)
    out = {"max_infeasible_passed": rate, "n_rows": len(y), "n_infeasible": int((~y).sum())}
    q = np.sort(p[~y])[::-1]  # infeasible probabilities, highest first
    if len(q) == 0:
        return {**out, "threshold": None, "reason": "no infeasible rows in the validation scenes"}
    if 0.0 < rate and rate * len(q) < 1.0 - 1e-9:
        need = int(np.ceil(1.0 / rate - 1e-9))
        return {
            **out,
            "threshold": None,
            "reason": f"{len(q)} infeasible validation rows cannot resolve a rate of {rate:g} "
            f"(it needs at least {need})",
        }
    allowed = int(np.floor(rate * len(q) + 1e-9))
    if allowed >= len(q):
        t = 0.0
    else:
        binding = q[allowed]
        above = p[p > binding]
        # capped at 1: a bundle stores a probability (rows at p == 1 then pass, and are counted)
        t = 0.5 * (binding + above.min()) if len(above) else min(1.0, np.nextafter(binding, 2))
    passed = float(np.mean(p[~y] >= t))
    over = passed > rate + 1e-12  # infeasible rows at p = 1 pass any threshold
    feasible = float(np.mean(p[y] >= t)) if y.any() else None
    if min_feasible_passed is not None and feasible is not None and feasible < min_feasible_passed:
        return {**out, **_refused(float(t), passed, feasible, min_feasible_passed)}
    return {
        **out,
        "threshold": float(t),
        "infeasible_passed": passed,
        "feasible_passed": feasible,
        "reason": (
            f"infeasible rows at p = 1 pass every threshold: {passed:.3f} passed > {rate:g}"
            if over
            else None
        ),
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
