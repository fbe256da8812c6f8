"""A bundle's scores on the transitions the learned planner asks about (the labelled queries of
studies/queries.py), beside its Fig. 9 figures on a dataset's held-out scenes.

The rows of studies/planner_states.py's JSON keys and tables. Errors are per
optimizer-feasible query (an infeasible query has no label to compare with).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from models.bootstrap import scene_bootstrap
from models.metrics import classifier_metrics, missing_class, regressor_metrics, row_abs_error
from studies.queries import categories


def score(bundle, labelled: dict[str, np.ndarray], thresholds: dict[int, float]) -> dict:
    """Per category: the bundle's accuracy (at ``thresholds``) and regression MAEs on labelled
    queries; ``_vel_err`` keeps the per-query velocity error [mm/s] for paired comparisons."""
    out = {}
    for cat in categories(labelled):
        x, f = labelled[f"x{cat}"], labelled[f"feasible{cat}"].astype(bool)
        prob, _, com, vel = bundle.predict(cat, x)
        com_err = row_abs_error(labelled[f"com{cat}"][f], com[f])
        vel_err = row_abs_error(labelled[f"com_vel{cat}"][f], vel[f])
        out[cat] = {
            "_vel_err": vel_err,  # per optimizer-feasible query [mm/s], for paired comparisons
            "queries": int(labelled[f"queries{cat}"]),
            "labelled": len(x),
            "optimizer_feasible": float(f.mean()),
            "accuracy": float(((np.asarray(prob) >= thresholds[cat]) == f).mean()),
            "mae_com_mm": float(com_err.mean()) if f.any() else None,
            "mae_vel_mm_s": float(vel_err.mean()) if f.any() else None,
            "speed0_median": float(np.median(np.linalg.norm(x[:, -3:], axis=1))),
            "speed_final_median": float(
                np.median(np.linalg.norm(labelled[f"com_vel{cat}"][f], axis=1))
            )
            if f.any()
            else None,
        }
    return out


def paired_differences(scores: dict, labelled: dict, base: str) -> dict:
    """Per compared model and category: the mean of its per-query velocity error minus
    ``base``'s [mm/s], with a 90 % interval that resamples the planner's scenes (queries of one
    scene are correlated; a scene is its name and seed). Needs queries saved with their scene
    seed (``seed{k}``)."""
    out: dict = {}
    for name, sc in scores.items():
        if name == base:
            continue
        out[name] = {}
        for cat, r in sc.items():
            key = f"seed{cat}"
            if key not in labelled or not len(r["_vel_err"]):
                continue
            ids = np.char.add(labelled[f"scene{cat}"].astype(str), labelled[key].astype(str))
            scenes = ids[labelled[f"feasible{cat}"].astype(bool)]
            d = r["_vel_err"] - scores[base][cat]["_vel_err"]
            lo, hi = scene_bootstrap(d, scenes)
            n = len(np.unique(scenes))
            out[name][cat] = {"mean": float(d.mean()), "lo": lo, "hi": hi, "scenes": n}
    return out


def held_out(bundle, data: Path) -> dict:
    """Per category: the Fig. 9 MAEs on the bundle's own held-out scenes (the split stored in the
    bundle, as models/report.py uses it) and the median CoM speeds there."""
    from models.data import NoShardsError, load_category  # Parquet: only where there are rows

    out = {}
    for cat in bundle.categories:
        try:
            d = load_category(data, cat)
        except NoShardsError as exc:  # a category not generated (yet): its columns stay "-"
            print(f"held-out figures: {exc}", flush=True)
            continue
        test_scenes = bundle.meta["categories"][str(cat)]["split"]["test_scenes"]
        te = np.flatnonzero(np.isin(d.scene, test_scenes) & d.feasible)
        _, obj, com, vel = bundle.predict(cat, d.x[te])
        m = regressor_metrics(d.y[te], np.column_stack([obj, com, vel]))
        out[cat] = {
            "mae_com_mm": m["mae_com_mm"],
            "mae_vel_mm_s": m["mae_com_vel_mm_s"],
            "speed0_median": float(np.median(np.linalg.norm(d.x[te, -3:], axis=1))),
            "speed_final_median": float(np.median(np.linalg.norm(d.y[te, 4:7], axis=1))),
        }
    return out


def classifier_row(y: np.ndarray, p: np.ndarray, threshold: float) -> dict:
    """The classifier's scores on labels ``y`` (True: optimizer-feasible) at ``threshold``; a
    score that needs a class the rows lack is None, the reason in ``na``."""
    y = np.asarray(y, dtype=bool)
    m, why = classifier_metrics(y, p, threshold), missing_class(y)
    keep = lambda key, ok: float(m[key]) if ok else None  # noqa: E731
    return {
        "labelled": len(y),
        "feasible_rate": keep("feasible_fraction", len(y) > 0),
        "accuracy": keep("accuracy", len(y) > 0),
        "balanced_accuracy": keep("balanced_accuracy", why is None),
        "roc_auc": keep("roc_auc", why is None),
        "infeasible_recall": keep("infeasible_recall", bool((~y).any())),
        "threshold": float(threshold),
        "na": why,
    }


def classifier_scores(bundle, labelled: dict, thresholds: dict[int, float]) -> dict:
    """``{"scenes": {scene: {cat: row}}, "pooled": {cat: row}}``: :func:`classifier_row` per
    scene and category and over all scenes, each with the planner's query count ``queries``."""
    scenes = [str(s) for s in labelled["scenes"]]
    out: dict = {"scenes": {s: {} for s in scenes}, "pooled": {}}
    for cat in categories(labelled):
        y = labelled[f"feasible{cat}"].astype(bool)
        p = np.asarray(bundle.predict(cat, labelled[f"x{cat}"])[0])
        where, counts = labelled[f"scene{cat}"].astype(str), labelled.get(f"scene_queries{cat}")
        for i, s in enumerate(scenes):
            row = classifier_row(y[where == s], p[where == s], thresholds[cat])
            out["scenes"][s][cat] = {"queries": None if counts is None else int(counts[i]), **row}
        row = classifier_row(y, p, thresholds[cat])
        out["pooled"][cat] = {"queries": int(labelled[f"queries{cat}"]), **row}
    return out
