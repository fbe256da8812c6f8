"""Where a model's held-out regression error sits: scenes, speeds, unbalanceable stances.

    python -m studies.error_anatomy [--model default] [--data DIR]
        [--categories 0,1,...] [--mu 0.5] [--split test|val|train]

For each category, on the model's own held-out scenes (the split stored in the bundle; ``--data``
defaults to the bundle's dataset version; ``--split train`` scores its training scenes instead,
which needs the training rows: the generalisation gap), the per-row velocity error (mean over
axes of the absolute error [mm/s], whose row mean is the Fig. 9 MAE) is broken down three ways:

- **by scene:** the median scene's MAE, and the share of the total error carried by the worst
  10 % of the rows and by the two worst scenes. A held-out MAE measured on a few dozen scenes can
  be carried by a handful of them; the 90 % scene-bootstrap interval says how far it can move.
- **by final CoM speed** [m/s]: the optimizer's label; and the rows that end moving (at
  ``MOVING`` m/s or more) as one group: their share of the rows and of the error, their MAE,
  the median relative error |v_pred - v| / |v| and the median cosine between v_pred and v
  (the direction right, the size wrong, or both).
- **the objective's ranking:** Spearman's rank correlation and the median absolute error of the
  predicted objective (what the planner's edge cost needs), beside its MAE.
- **by forced acceleration** [m/s^2] of the stance held during the whole transition (the initial
  contacts without the one that moves or breaks): the size of the smallest CoM acceleration any
  set of contact forces inside the optimizer's friction pyramids (|f_t| <= mu / sqrt(2) f_n per
  axis) can produce (:func:`planner.forced.physics_features`, the physics inputs of
  ``resmlp_physics``). Zero means the stance can hold the robot at rest; above zero, the feet
  stand on surfaces too steep for their friction and every trajectory must accelerate.

The last line is one JSON object.
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from models.metrics import MOVING, row_abs_error
from models.resolve import resolve_model
from planner.bundle import load_bundle
from planner.forced import physics_features, physics_spec
from planner.transitions.categories import CATEGORIES

ROOT = Path(__file__).resolve().parents[1]
SPEED_BANDS = (0.0, 0.1, 0.3, 0.6, 1.0, np.inf)  # final CoM speed [m/s]
ACCEL_BANDS = (0.0, 1e-6, 0.5, 1.5, np.inf)  # forced acceleration [m/s^2]


def _bands(values, errors, edges) -> list[dict]:
    out = []
    for lo, hi in itertools.pairwise(edges):
        m = (values >= lo) & (values < hi)
        if m.any():
            out.append(
                {
                    "lo": lo,
                    "hi": hi,
                    "rows": float(m.mean()),
                    "mae": float(errors[m].mean()),
                    "share": float(errors[m].sum() / errors.sum()),
                }
            )
    return out


def moving_rows(vel_true: np.ndarray, vel_pred: np.ndarray, err: np.ndarray) -> dict | None:
    """The rows that end moving, at MOVING m/s or more, as one group.

    Args:
        vel_true: the labels' final CoM velocities (N, 3) [m/s].
        vel_pred: the predicted ones (N, 3) [m/s].
        err: the per-row errors (N,) [mm/s] (mean over axes of the absolute error).

    Returns:
        {"rows", "share", "mae", "median_relative_error", "median_cosine"}: their share of the
        rows and of the error (NaN if the error is zero everywhere), their MAE [mm/s], and the
        medians of |v_pred - v| / |v| and of the cosine between v_pred and v; None without such
        rows.
    """
    speed = np.linalg.norm(vel_true, axis=1)
    m = speed >= MOVING
    if not m.any():
        return None
    pred = np.linalg.norm(vel_pred[m], axis=1)
    cos = (vel_true[m] * vel_pred[m]).sum(1) / speed[m] / np.maximum(pred, 1e-12)
    total = err.sum()
    return {
        "rows": float(m.mean()),
        "share": float(err[m].sum() / total) if total > 0 else float("nan"),
        "mae": float(err[m].mean()),
        "median_relative_error": float(
            np.median(np.linalg.norm(vel_pred[m] - vel_true[m], axis=1) / speed[m])
        ),
        "median_cosine": float(np.median(cos)),
    }


#: the bundle's scene lists ``--split`` reads (train: how well the network fits its own rows)
SPLITS = {"test": "test_scenes", "val": "val_scenes", "train": "train_scenes"}


def anatomy(bundle, data_dir: Path, category: int, mu: float, split: str = "test") -> dict:
    from models.bootstrap import scene_bootstrap
    from models.data import load_category

    d = load_category(data_dir, category)
    chosen = bundle.meta["categories"][str(category)]["split"][SPLITS[split]]
    te = np.flatnonzero(np.isin(d.scene, chosen) & d.feasible)
    _, obj, _, vel = bundle.predict(category, d.x[te])
    obj_true = d.y[te, 0]
    from scipy.stats import spearmanr

    obj_rank = float(spearmanr(obj, obj_true).correlation) if len(te) > 2 else float("nan")
    err = row_abs_error(d.y[te, 4:7], vel)
    scenes = d.scene[te]
    per_scene = sorted(
        ((err[scenes == s].sum(), err[scenes == s].mean()) for s in np.unique(scenes)),
        reverse=True,
    )
    worst_rows = np.sort(err)[::-1][: max(1, len(err) // 10)]
    held = list(CATEGORIES[category].held)
    spec = {**physics_spec(d.feature_names, held, ()), "mu": mu}  # the held stance only
    acc = np.linalg.norm(physics_features(d.x[te], spec)[:, :3], axis=1)
    speed = np.linalg.norm(d.y[te, 4:7], axis=1)
    lo, hi = scene_bootstrap(err, scenes)
    return {
        "rows": len(te),
        "scenes": len(per_scene),
        "mae_vel_mm_s": float(err.mean()),
        "mae_vel_ci90": [lo, hi],
        "median_row_mm_s": float(np.median(err)),
        "median_scene_mm_s": float(np.median([m for _, m in per_scene])),
        "share_worst_10pct_rows": float(worst_rows.sum() / err.sum()),
        "share_worst_2_scenes": float(sum(s for s, _ in per_scene[:2]) / err.sum()),
        "held_contacts": held,
        # the objective: how well it ranks transitions (what the planner's edge cost needs)
        "objective_spearman": obj_rank,
        "objective_median_abs_error": float(np.median(np.abs(obj - obj_true))),
        "objective_median": float(np.median(obj_true)),
        "objective_mae": float(np.mean(np.abs(obj - obj_true))),
        "objective_mean": float(np.mean(obj_true)),
        "by_final_speed": _bands(speed, err, SPEED_BANDS),
        "moving": moving_rows(d.y[te, 4:7], vel, err),
        "by_forced_accel": _bands(acc, err, ACCEL_BANDS),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--model",
        default="default",
        help="a bundle folder, registered model or zoo name (models.resolve)",
    )
    ap.add_argument("--data", help="dataset folder (default: the bundle's dataset version)")
    ap.add_argument("--categories", default="", help="comma-separated (default: all)")
    ap.add_argument("--mu", type=float, default=0.5, help="friction coefficient of the scenes")
    ap.add_argument(
        "--split",
        choices=sorted(SPLITS),
        default="test",
        help="the bundle's scenes to score (train needs the training rows, not the held-out ones)",
    )
    args = ap.parse_args()
    bundle = load_bundle(resolve_model(args.model))
    data = Path(args.data) if args.data else ROOT / "datasets" / bundle.meta["dataset_version"]
    cats = [int(c) for c in args.categories.split(",") if c] or list(bundle.categories)
    out = {}
    print(f"{args.model} on {data}'s {args.split} scenes: velocity error [mm/s]")
    for k in cats:
        a = out[k] = anatomy(bundle, data, k, args.mu, args.split)
        print(
            f"cat {k}: MAE {a['mae_vel_mm_s']:.1f} (90 % {a['mae_vel_ci90'][0]:.1f}-"
            f"{a['mae_vel_ci90'][1]:.1f}, {a['scenes']} scenes); median row "
            f"{a['median_row_mm_s']:.1f}, median scene {a['median_scene_mm_s']:.1f}; worst 10 % "
            f"of rows carry {a['share_worst_10pct_rows']:.0%}, the 2 worst scenes "
            f"{a['share_worst_2_scenes']:.0%}",
            flush=True,
        )
        print(
            f"    objective: Spearman {a['objective_spearman']:.3f}, median abs error "
            f"{a['objective_median_abs_error']:.2f} (median {a['objective_median']:.2f}), MAE "
            f"{a['objective_mae']:.1f} (mean {a['objective_mean']:.1f})"
        )
        for name, unit, bands in (
            ("final speed", "m/s", a["by_final_speed"]),
            (f"forced accel of {'+'.join(a['held_contacts'])}", "m/s^2", a["by_forced_accel"]),
        ):
            cells = "; ".join(
                f"{b['lo']:g}-{b['hi']:g}: {b['rows']:.0%} rows, MAE {b['mae']:.1f}, "
                f"{b['share']:.0%} of error"
                for b in bands
            )
            print(f"    {name} [{unit}]: {cells}")
        if (mv := a["moving"]) is not None:
            print(
                f"    ending at >= {MOVING:g} m/s: {mv['rows']:.0%} rows, MAE {mv['mae']:.1f}, "
                f"{mv['share']:.0%} of error; median relative error "
                f"{mv['median_relative_error']:.2f}, median cosine {mv['median_cosine']:.3f}"
            )
    print(
        json.dumps({"model": args.model, "data": str(data), "split": args.split, "categories": out})
    )


if __name__ == "__main__":
    main()
