"""The Fig. 9 table: per-category accuracy and regression errors of a bundle on a dataset."""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from models.data import CategoryData, NoShardsError, load_category
from models.metrics import classifier_metrics, regressor_metrics, scene_bootstrap
from planner.bundle import ModelBundle
from planner.errors import DyncontactError, UnknownChoiceError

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
    "mean_objective",
    "paper_mean_objective",
    "mae_objective",
    "paper_mae_objective",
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


def category_row(bundle: ModelBundle, data: CategoryData, idx: np.ndarray) -> dict:
    """The Fig. 9 row of ``bundle`` on rows ``idx`` of one category, the paper's beside it."""
    k = data.category
    p, obj, com, vel = bundle.predict(k, data.x[idx])
    c = classifier_metrics(data.feasible[idx], p)
    f = data.feasible[idx]
    y = data.y[idx][f]
    r = regressor_metrics(y, np.column_stack([obj, com, vel])[f]) if f.any() else {}
    # per feasible row, the mean over axes of the absolute error [mm], [mm/s]: their row mean
    # is the MAE; kept (not in the CSV) for the intervals and paired comparisons
    err = {
        "scene": data.scene[idx][f],
        "com": 1e3 * np.abs(com[f] - y[:, 1:4]).mean(axis=1),
        "vel": 1e3 * np.abs(vel[f] - y[:, 4:7]).mean(axis=1),
    }
    ci = {q: scene_bootstrap(err[q], err["scene"], level=CI_LEVEL) for q in ("com", "vel")}
    paper = PAPER[k]
    return {
        "category": k,
        "test_rows": len(idx),
        "feasible_fraction": c["feasible_fraction"],
        "accuracy": c["accuracy"],
        "paper_accuracy": paper[0] / 100,
        "mean_objective": r.get("mean_objective", np.nan),
        "paper_mean_objective": paper[1],
        "mae_objective": r.get("mae_objective", np.nan),
        "paper_mae_objective": paper[2],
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
    }


def evaluate(
    bundle: ModelBundle,
    data_dir: str | Path,
    split: str = "test",
    unseen_by: Sequence[ModelBundle] = (),
) -> list[dict]:
    """Per-category metrics of ``bundle`` on ``data_dir`` (categories without shards there are
    left out).

    Args:
        split: ``test``: the bundle's own held-out scenes (stored in the bundle); ``val``: its
            early-stopping scenes (for choosing between recipes without looking at ``test``);
            ``unseen``: every row of a scene the bundle was not trained on; ``all``: every row.
        unseen_by: with ``unseen``, also leave out the training scenes of these bundles, so that
            models trained on different data are scored on the same rows (``compare``).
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
        idx = split_rows(data.scene, split, own, others)
        if len(idx):
            rows.append(category_row(bundle, data, idx))
    return rows


def markdown(rows: list[dict], title: str) -> str:
    head = (
        "| cat | test rows | feasible | accuracy (paper) | mean objective (paper) | "
        "MAE objective (paper) | MAE CoM mm (paper) | MAE vel mm/s (paper) | test scenes | "
        f"CoM mm {CI_LEVEL:.0%} CI | vel mm/s {CI_LEVEL:.0%} CI |"
    )
    lines = [f"### {title}", "", head, "|" + "---|" * 11]
    for r in rows:
        lines.append(
            f"| {r['category']} | {r['test_rows']} | {r['feasible_fraction']:.1%} | "
            f"{r['accuracy']:.1%} ({r['paper_accuracy']:.1%}) | "
            f"{r['mean_objective']:.2f} ({r['paper_mean_objective']:.2f}) | "
            f"{r['mae_objective']:.3f} ({r['paper_mae_objective']:.2f}) | "
            f"{r['mae_com_mm']:.1f} ({r['paper_mae_com_mm']:.1f}) | "
            f"{r['mae_com_vel_mm_s']:.1f} ({r['paper_mae_com_vel_mm_s']:.1f}) | "
            f"{r['test_scenes']} | {r['mae_com_mm_lo']:.1f}-{r['mae_com_mm_hi']:.1f} | "
            f"{r['mae_com_vel_mm_s_lo']:.1f}-{r['mae_com_vel_mm_s_hi']:.1f} |"
        )
    lines += [
        "",
        "Objectives are in the paper's SI units, times dt = 0.2 s. The "
        f"{CI_LEVEL:.0%} intervals resample the test scenes (rows of a scene stay together).",
        "",
    ]
    return "\n".join(lines)


def paired_difference(a: dict, b: dict, quantity: str = "vel") -> tuple[float, float, float]:
    """Mean of ``b``'s minus ``a``'s per-row error and its paired scene-bootstrap interval.

    ``a`` and ``b`` are rows of :func:`evaluate` for one category on the same data and split; a
    negative difference means ``b`` errs less. Both models are scored on the same rows, so the
    scene-to-scene spread that widens each model's own interval cancels in the difference.

    Raises:
        DyncontactError: if the two rows were not scored on the same test rows.
    """
    ea, eb = a["_errors"], b["_errors"]
    if not np.array_equal(ea["scene"], eb["scene"]):
        raise DyncontactError(
            f"category {a['category']}: the two models were scored on different test rows "
            "(their bundles hold different test scenes); compare them with split=unseen"
        )
    d = eb[quantity] - ea[quantity]
    lo, hi = scene_bootstrap(d, ea["scene"], level=CI_LEVEL)
    return float(d.mean()) if len(d) else float("nan"), lo, hi


def write(rows: list[dict], out_stem: str | Path, title: str) -> tuple[Path, Path]:
    out = Path(out_stem)
    out.parent.mkdir(parents=True, exist_ok=True)
    md, cs = out.with_suffix(".md"), out.with_suffix(".csv")
    md.write_text(markdown(rows, title))
    with open(cs, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    return md, cs


def compare_markdown(tables: dict[str, list[dict]]) -> str:
    """Models side by side; beside every model after the first, its velocity MAE minus the
    first's with the paired scene-bootstrap interval where both were scored on the same rows."""
    names = list(tables)
    base = names[0]
    head = "| cat | " + " | ".join(
        f"{n} acc | {n} CoM mm | {n} vel mm/s"
        + (f" | vel - {base} ({CI_LEVEL:.0%} CI)" if i else "")
        for i, n in enumerate(names)
    )
    lines = [head + " |", "|---|" + "---|---|---|" * len(names) + "---|" * (len(names) - 1)]
    cats = sorted({r["category"] for t in tables.values() for r in t})
    for k in cats:
        ref = next((r for r in tables[base] if r["category"] == k), None)
        cells = []
        for i, n in enumerate(names):
            r = next((r for r in tables[n] if r["category"] == k), None)
            cells.append(
                "- | - | -"
                if r is None
                else f"{r['accuracy']:.1%} | {r['mae_com_mm']:.1f} | {r['mae_com_vel_mm_s']:.1f}"
            )
            if i:
                same = (
                    r is not None
                    and ref is not None
                    and np.array_equal(r["_errors"]["scene"], ref["_errors"]["scene"])
                )
                if same:
                    m, lo, hi = paired_difference(ref, r)
                    cells.append(f"{m:+.1f} ({lo:+.1f} to {hi:+.1f})")
                else:  # different held-out scenes: no paired figure
                    cells.append("-")
        lines.append(f"| {k} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
