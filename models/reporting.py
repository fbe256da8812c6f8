"""The Fig. 9 table: per-category accuracy and regression errors of a bundle on a dataset."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from models.data import load_category
from models.metrics import classifier_metrics, regressor_metrics
from planner.bundle import ModelBundle
from planner.errors import DyncontactError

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
)


def evaluate(bundle: ModelBundle, data_dir: str | Path, split: str = "test") -> list[dict]:
    """Per-category metrics of ``bundle`` on ``data_dir``.

    Args:
        split: ``test``: the bundle's own held-out scenes (stored in the bundle); ``unseen``:
            every row of a scene the bundle was not trained on; ``all``: every row.
    """
    rows = []
    for k in bundle.categories:
        try:
            data = load_category(data_dir, k)
        except DyncontactError:  # a dataset may lack some categories
            continue
        idx = np.arange(len(data.x))
        s = bundle.meta["categories"][str(k)]["split"]
        if split == "test":  # the bundle's own held-out scenes, wherever they are in `data`
            idx = np.flatnonzero(np.isin(data.scene, s["test_scenes"]))
        elif split == "unseen":  # every row from a scene the bundle was not trained on
            idx = np.flatnonzero(~np.isin(data.scene, s["train_scenes"]))
        if len(idx) == 0:
            continue
        p, obj, com, vel = bundle.predict(k, data.x[idx])
        c = classifier_metrics(data.feasible[idx], p)
        f = data.feasible[idx]
        r = (
            regressor_metrics(data.y[idx][f], np.column_stack([obj, com, vel])[f])
            if f.any()
            else {}
        )
        paper = PAPER[k]
        rows.append(
            {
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
            }
        )
    return rows


def markdown(rows: list[dict], title: str) -> str:
    head = (
        "| cat | test rows | feasible | accuracy (paper) | mean objective (paper) | "
        "MAE objective (paper) | MAE CoM mm (paper) | MAE vel mm/s (paper) |"
    )
    lines = [f"### {title}", "", head, "|" + "---|" * 8]
    for r in rows:
        lines.append(
            f"| {r['category']} | {r['test_rows']} | {r['feasible_fraction']:.1%} | "
            f"{r['accuracy']:.1%} ({r['paper_accuracy']:.1%}) | "
            f"{r['mean_objective']:.2f} ({r['paper_mean_objective']:.2f}) | "
            f"{r['mae_objective']:.3f} ({r['paper_mae_objective']:.2f}) | "
            f"{r['mae_com_mm']:.1f} ({r['paper_mae_com_mm']:.1f}) | "
            f"{r['mae_com_vel_mm_s']:.1f} ({r['paper_mae_com_vel_mm_s']:.1f}) |"
        )
    lines += [
        "",
        "Objectives are in this project's scaled units (momenta / M, forces / body "
        "weight), so they are not comparable with the paper's values in magnitude.",
        "",
    ]
    return "\n".join(lines)


def write(rows: list[dict], out_stem: str | Path, title: str) -> tuple[Path, Path]:
    out = Path(out_stem)
    out.parent.mkdir(parents=True, exist_ok=True)
    md, cs = out.with_suffix(".md"), out.with_suffix(".csv")
    md.write_text(markdown(rows, title))
    with open(cs, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)
    return md, cs


def compare_markdown(tables: dict[str, list[dict]]) -> str:
    names = list(tables)
    head = "| cat | " + " | ".join(f"{n} acc | {n} CoM mm | {n} vel mm/s" for n in names) + " |"
    lines = [head, "|---|" + "---|---|---|" * len(names)]
    cats = sorted({r["category"] for t in tables.values() for r in t})
    for k in cats:
        cells = []
        for n in names:
            r = next((r for r in tables[n] if r["category"] == k), None)
            cells.append(
                "- | - | -"
                if r is None
                else f"{r['accuracy']:.1%} | {r['mae_com_mm']:.1f} | {r['mae_com_vel_mm_s']:.1f}"
            )
        lines.append(f"| {k} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
