"""The Fig. 9 table and the classifier's scores: per category, on one split by scene.

Accuracy is never shown without the feasible base rate beside it: on a category that is 98 %
feasible, "always feasible" scores 98 %. The classifier table adds what the base rate cannot
meet: balanced accuracy, ROC-AUC, the infeasible class's precision and recall, and the Brier
score, at the threshold the planner uses (the bundle's per category unless ``threshold`` is
given). A reliability PNG shows each category's calibration.
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from datagen.split import PARTS
from models.bootstrap import scene_bootstrap
from models.data import (
    SHUFFLED_SPLIT_VERSIONS,
    CategoryData,
    NoShardsError,
    load_category,
    split_by_scene,
)
from models.metrics import (
    classifier_metrics,
    missing_class,
    regressor_metrics,
    reliability,
    row_abs_error,
)
from planner.bundle import ModelBundle
from planner.errors import DyncontactError, UnknownChoiceError
from planner.tables import cell
from planner.tables import markdown as markdown_table

#: Fig. 9 of the paper: accuracy [%], mean actual objective, MAE objective, CoM [mm], vel [mm/s]
PAPER = {
    0: (90.3, 1436.10, 62.45, 7.5, 6.6),
    1: (97.0, 740.85, 40.38, 6.0, 5.4),
    2: (95.3, 164.96, 20.70, 9.0, 5.4),
    3: (93.5, 119.85, 11.07, 6.7, 4.7),
    4: (94.3, 516.53, 45.06, 7.1, 4.1),
    5: (95.2, 87.80, 12.39, 9.1, 4.1),
    6: (98.1, 53.47, 8.10, 7.3, 4.1),
    7: (96.6, 50.66, 17.28, 8.1, 2.4),
    8: (96.1, 88.00, 15.18, 9.0, 3.0),
    9: (98.3, 62.40, 7.56, 8.1, 3.7),
}
COLUMNS = (
    "category",
    "test_rows",
    "feasible_fraction",
    "accuracy",
    "paper_accuracy",
    "balanced_accuracy",
    "roc_auc",
    "roc_auc_note",
    "infeasible_precision",
    "infeasible_recall",
    "brier",
    "threshold",
    "mean_objective",
    "paper_mean_objective",
    "mae_objective",
    "paper_mae_objective",
    "median_objective",
    "median_ae_objective",
    "median_re_objective",
    "spearman_objective",
    "mae_com_mm",
    "paper_mae_com_mm",
    "mae_com_vel_mm_s",
    "paper_mae_com_vel_mm_s",
    "test_scenes",
    "mae_com_mm_lo",
    "mae_com_mm_hi",
    "mae_com_vel_mm_s_lo",
    "mae_com_vel_mm_s_hi",
)
#: the classifier's scores that its base rate cannot meet (infeasible: the positive class)
CLASSIFIER_SCORES = (
    "balanced_accuracy",
    "roc_auc",
    "infeasible_precision",
    "infeasible_recall",
    "brier",
)
#: the objective's scores that its heavy tail does not dominate (models.metrics.regressor_metrics)
OBJECTIVE_SCORES = (
    "median_objective",
    "median_ae_objective",
    "median_re_objective",
    "spearman_objective",
)
#: the rows a report scores (see :func:`evaluate`)
SPLITS = ("test", "val", "unseen", "all")
#: coverage of the scene-bootstrap intervals (the ``*_lo``/``*_hi`` columns)
CI_LEVEL = 0.9


def split_rows(scene: np.ndarray, split: str, own: dict, others: Sequence[dict] = ()) -> np.ndarray:
    """Indices of the rows (scene ids ``scene``) that ``split`` scores; ``own`` is the bundle's
    stored split of the category, ``others`` those of the compared bundles (see evaluate)."""
    if split == "test":  # the bundle's own held-out scenes, wherever they are in the data
        return np.flatnonzero(np.isin(scene, own["test_scenes"]))
    if split == "val":
        return np.flatnonzero(np.isin(scene, own["val_scenes"]))
    if split == "unseen":  # no training or early-stopping scene of any of the models
        seen = [
            np.asarray(sp[key]) for sp in (own, *others) for key in ("train_scenes", "val_scenes")
        ]
        return np.flatnonzero(~np.isin(scene, np.concatenate(seen)))
    return np.arange(len(scene))


def hash_split_rows(
    scene: np.ndarray, split: str, own: dict, what: str, version: str = "v4"
) -> np.ndarray:
    """Indices of the rows whose scene the scene hash (:func:`models.data.split_by_scene`, with
    the bundle's stored fractions and seed) puts on ``split``'s side.

    Raises:
        DyncontactError: one of those scenes is a training scene of the bundle (``what``).
    """
    parts = split_by_scene(scene, tuple(own["fractions"]), int(own["seed"]), version)
    idx = parts[PARTS.index(split)]
    trained = np.intersect1d(scene[idx], np.asarray(own["train_scenes"]))
    if len(trained):
        raise DyncontactError(
            f"{what}: {len(trained)} of the data's {split} scenes by the scene hash are training "
            f"scenes of the bundle (first: {trained[0]}): not a split of the dataset it trained on"
        )
    return idx


def category_row(
    bundle: ModelBundle, data: CategoryData, idx: np.ndarray, threshold: float | None = None
) -> dict:
    """The Fig. 9 row of ``bundle`` on rows ``idx`` of one category, the paper's beside it, and
    the classifier's scores at ``threshold`` (None: the bundle's threshold of the category)."""
    k = data.category
    p, obj, com, vel = bundle.predict(k, data.x[idx])
    t = bundle.threshold(k) if threshold is None else float(threshold)
    f = data.feasible[idx]
    c = classifier_metrics(f, p, t)
    y = data.y[idx][f]
    r = regressor_metrics(y, np.column_stack([obj, com, vel])[f]) if f.any() else {}
    # per feasible row, the mean over axes of the absolute error [mm], [mm/s]: their row mean
    # is the MAE; kept (not in the CSV) for the intervals and paired comparisons
    err = {
        "scene": data.scene[idx][f],
        "com": row_abs_error(y[:, 1:4], com[f]),
        "vel": row_abs_error(y[:, 4:7], vel[f]),
    }
    ci = {q: scene_bootstrap(err[q], err["scene"], level=CI_LEVEL) for q in ("com", "vel")}
    paper = PAPER[k]
    return {
        "category": k,
        "test_rows": len(idx),
        "feasible_fraction": c["feasible_fraction"],
        "accuracy": c["accuracy"],
        "paper_accuracy": paper[0] / 100,
        **{q: c[q] for q in CLASSIFIER_SCORES},
        "roc_auc_note": missing_class(f) or "",
        "threshold": t,
        "mean_objective": r.get("mean_objective", np.nan),
        "paper_mean_objective": paper[1],
        "mae_objective": r.get("mae_objective", np.nan),
        "paper_mae_objective": paper[2],
        **{q: r.get(q, np.nan) for q in OBJECTIVE_SCORES},
        "mae_com_mm": r.get("mae_com_mm", np.nan),
        "paper_mae_com_mm": paper[3],
        "mae_com_vel_mm_s": r.get("mae_com_vel_mm_s", np.nan),
        "paper_mae_com_vel_mm_s": paper[4],
        "test_scenes": len(np.unique(data.scene[idx])),
        "mae_com_mm_lo": ci["com"][0],
        "mae_com_mm_hi": ci["com"][1],
        "mae_com_vel_mm_s_lo": ci["vel"][0],
        "mae_com_vel_mm_s_hi": ci["vel"][1],
        "_errors": err,
        # every scored row: labels, probabilities and predictions (paired classifier intervals)
        "_clf": {"scene": data.scene[idx], "y": f, "p": p, "pred": p >= t},
    }


def evaluate(
    bundle: ModelBundle,
    data_dir: str | Path,
    split: str = "test",
    unseen_by: Sequence[ModelBundle] = (),
    threshold: float | None = None,
    by_hash: bool = False,
) -> list[dict]:
    """Per-category metrics of ``bundle`` on ``data_dir`` (categories without shards there are
    left out).

    Args:
        split: ``test``: the bundle's own held-out scenes (stored in the bundle); ``val``: its
            early-stopping scenes (for choosing between recipes without looking at ``test``);
            ``unseen``: every row of a scene the bundle was not trained on; ``all``: every row.
        unseen_by: with ``unseen``, also leave out the training scenes of these bundles, so that
            models trained on different data are scored on the same rows (``compare``).
        threshold: the feasibility threshold of the classifier scores; None: the bundle's.
        by_hash: with ``test`` / ``val`` on a dataset split by scene hash (v4 on): every row of
            the data's test / validation scenes by that hash, not only the scenes the bundle
            stored (a bundle trained on a smaller build of the dataset stored fewer). So bundles
            trained on different builds are scored on the same rows; a scene the bundle trained
            on is an error.
    """
    if split not in SPLITS:
        raise UnknownChoiceError("split", split, SPLITS)
    rows = []
    for k in bundle.categories:
        try:
            data = load_category(data_dir, k)
        except NoShardsError:
            continue
        own = bundle.meta["categories"][str(k)]["split"]
        others = [o.meta["categories"][str(k)]["split"] for o in unseen_by if k in o.categories]
        version = bundle.meta["categories"][str(k)].get("dataset_version")
        if by_hash and split in ("test", "val") and version not in (None, *SHUFFLED_SPLIT_VERSIONS):
            idx = hash_split_rows(data.scene, split, own, f"{bundle.name} category {k}", version)
        else:
            idx = split_rows(data.scene, split, own, others)
        if len(idx):
            rows.append(category_row(bundle, data, idx, threshold))
    return rows


def _with_paper(key: str, spec: str, paper_spec: str | None = None):
    """A column cell "ours (paper)" of ``key`` and ``paper_<key>``."""
    return lambda r: f"{cell(r[key], spec)} ({cell(r['paper_' + key], paper_spec or spec)})"


#: the Fig. 9 table: ours beside the paper's, and the scene-bootstrap intervals
FIG9_COLUMNS = (
    ("category", "cat"),
    ("test_rows", "test rows"),
    ("feasible_fraction", "feasible base rate", ".1%"),
    ("_accuracy", "accuracy (paper)"),
    ("_mean_objective", "mean objective (paper)"),
    ("_mae_objective", "MAE objective (paper)"),
    ("_mae_com_mm", "MAE CoM mm (paper)"),
    ("_mae_com_vel_mm_s", "MAE vel mm/s (paper)"),
    ("test_scenes", "test scenes"),
    ("_com_ci", f"CoM mm {CI_LEVEL:.0%} CI"),
    ("_vel_ci", f"vel mm/s {CI_LEVEL:.0%} CI"),
)
OBJECTIVE_COLUMNS = (
    ("category", "cat"),
    ("median_objective", "median objective", ".2f"),
    ("mean_objective", "mean objective", ".1f"),
    ("mae_objective", "MAE", ".1f"),
    ("median_ae_objective", "median abs. error", ".3f"),
    ("median_re_objective", "median rel. error", ".1%"),
    ("spearman_objective", "Spearman", ".3f"),
)
CLASSIFIER_COLUMNS = (
    ("category", "cat"),
    ("test_rows", "rows"),
    ("feasible_fraction", "feasible base rate", ".1%"),
    ("accuracy", "accuracy", ".1%"),
    ("_balanced_accuracy", "balanced accuracy"),
    ("_roc_auc", "ROC-AUC"),
    ("infeasible_precision", "infeasible precision", ".3f"),
    ("infeasible_recall", "infeasible recall", ".3f"),
    ("brier", "Brier", ".4f"),
    ("threshold", "threshold", ".3f"),
)


def _cells(r: dict) -> dict:
    """A report row with the composite cells of :data:`FIG9_COLUMNS` and the classifier's."""
    note = f" ({r['roc_auc_note']})" if r["roc_auc_note"] else ""
    out = {
        **r,
        "_accuracy": _with_paper("accuracy", ".1%")(r),
        "_mean_objective": _with_paper("mean_objective", ".2f")(r),
        "_mae_objective": _with_paper("mae_objective", ".3f", ".2f")(r),
        "_mae_com_mm": _with_paper("mae_com_mm", ".1f")(r),
        "_mae_com_vel_mm_s": _with_paper("mae_com_vel_mm_s", ".1f")(r),
        "_balanced_accuracy": cell(r["balanced_accuracy"], ".3f", "n/a") + note,
        "_roc_auc": cell(r["roc_auc"], ".3f", "n/a") + note,
    }
    for q in ("com", "vel"):
        key = "mae_com_mm" if q == "com" else "mae_com_vel_mm_s"
        out[f"_{q}_ci"] = f"{cell(r[key + '_lo'], '.1f')}-{cell(r[key + '_hi'], '.1f')}"
    return out


def classifier_markdown(rows: list[dict]) -> str:
    """The classifier table: accuracy beside its base rate, and the scores the base rate
    cannot meet (n/a with the reason where a class is absent)."""
    return markdown_table([_cells(r) for r in rows], CLASSIFIER_COLUMNS, missing="n/a")


def markdown(rows: list[dict], title: str) -> str:
    cells = [_cells(r) for r in rows]
    lines = [
        f"### {title}",
        "",
        markdown_table(cells, FIG9_COLUMNS),
        "Objectives are in the paper's SI units, times dt = 0.2 s. The "
        f"{CI_LEVEL:.0%} intervals resample the test scenes (rows of a scene stay together). "
        "An accuracy is only as good as its distance from the feasible base rate (a classifier "
        "that always says feasible scores the base rate); the paper's accuracy sits beside ours.",
        "",
        "#### Objective",
        "",
        markdown_table(cells, OBJECTIVE_COLUMNS, missing="n/a"),
        "Which figures compare with the paper's: the final CoM and velocity MAE are the same "
        "quantities in the same units, on other random scenes. The objective's MAE does not: "
        "the objective is heavy-tailed (its mean is many times its median), so its MAE is set "
        "by a few costly transitions and by how far the scenes reach toward infeasibility, "
        "which differ from the paper's; the median absolute and relative errors and Spearman's "
        "rank correlation say how well the regressor prices and orders typical transitions, "
        "which is what the planner's edge costs use.",
        "",
        "#### Feasibility classifier",
        "",
        classifier_markdown(rows),
        "Infeasible is the positive class of precision and recall: infeasible recall is the "
        "share of infeasible transitions the planner rejects. Balanced accuracy is the mean of "
        "the feasible and infeasible recalls (0.5 for a constant answer). Scores at the "
        "threshold shown (the bundle's per category, 0.5 where it stores none).",
        "",
    ]
    return "\n".join(lines)


def calibration_curves(rows: list[dict], bins: int = 10) -> dict[int, dict]:
    """The reliability curve of each category's scored rows (for plots.reliability_png)."""
    return {
        r["category"]: {
            **reliability(r["_clf"]["y"], r["_clf"]["p"], bins),
            "base_rate": r["feasible_fraction"],
        }
        for r in rows
    }


def output(out_stem: str | Path, ending: str) -> Path:
    """``<out_stem><ending>``: the ending appended to the whole stem, so that a stem with a dot
    (``reports/zoo.v5``) keeps it (``Path.with_suffix`` would replace ``.v5``); a stem that
    already ends in ``.md`` or ``.csv`` loses that first."""
    out = Path(out_stem)
    name = out.name[: -len(out.suffix)] if out.suffix in (".md", ".csv") else out.name
    return out.with_name(name + ending)


def write(rows: list[dict], out_stem: str | Path, title: str) -> tuple[Path, Path, Path]:
    """``<out>.md``, ``<out>.csv`` and the reliability plot ``<out>.calibration.png``."""
    from models.plots import reliability_png

    Path(out_stem).parent.mkdir(parents=True, exist_ok=True)
    md, cs = output(out_stem, ".md"), output(out_stem, ".csv")
    png = output(out_stem, ".calibration.png")
    md.write_text(markdown(rows, title))
    with open(cs, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    reliability_png(calibration_curves(rows), png, f"calibration: {title}")
    return md, cs, png
