"""The classifier's skill and the regressor's error on the transitions the learned planner asks
about, on held-out scenes (hard ones included), beside the held-out-scene figures.

    python -m studies.planner_states [--model default]
        [--scene tilted_random_v4,steep_slope,rubble_field] [--seeds 10] [--seed-offset 10000]
        [--search-s 2] [--per-category 60] [--threshold P] [--data DIR] [--save q.npz]
        [--compare NAME,...] [--queries q.npz]

The Fig. 9 table scores a model on held-out rows of a dataset, whose states come from the data
generator's walks. What the planner needs is skill on the transitions it evaluates itself. This
runs the learned planner (the model as its oracle, the default planner parameters) for
``--search-s`` on ``--seeds`` seeds of each ``--scene`` (names of conf/env: ``tilted_random_v4``
has tiles tilted up to the foot's 35 deg limit, ``steep_slope`` is the paper's 30 deg slope at
the friction coefficient of conf/env/steep_slope.yaml, 0.5; each scene's mu is printed) and
records every transition batch the oracle evaluates. Seeds are held out: they run from
``--seed-offset``, and a seed in any scored bundle's stored training or validation split is
skipped (why this makes them held out: studies/queries.py). It then draws up to
``--per-category`` queries per scene and category (seeded), labels each with the centroidal
optimizer (a real solve of exactly that query), and prints:

- per scene and category, and pooled over the scenes: the planner's queries, those labelled,
  the optimizer-feasible base rate, and the classifier's accuracy, balanced accuracy, ROC-AUC
  and infeasible recall at its threshold (each category's stored in the bundle, 0.5 where none;
  ``--threshold`` overrides it for the planner and the scores); a score that needs a class the
  rows lack is n/a with the reason. The pooled row mixes the scenes as labelled (up to
  ``--per-category`` each), not in the planner's proportions.
- per category (all scenes): accuracy at the same threshold, the regressor's MAE of the final
  CoM [mm] and velocity [mm/s] on the optimizer-feasible queries, and the median initial and
  final CoM speeds [m/s]; beside them the same MAEs and speeds on the dataset's held-out scenes
  (each model's own dataset version, or ``--data``).

``--compare`` scores more models (bundle folders or registered names) on the same labelled
queries and prints each one's per-query velocity error minus the first model's, with a 90 %
interval that resamples the planner's scenes; ``--save`` keeps the labelled queries (with each
query's scene name and seed) and ``--queries`` scores on saved ones without planning again (a
file without scene names needs the one ``--scene`` it was planned on). The tables are Markdown;
the last line is one JSON object. The scores are studies/query_scores.py's.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np

from models.resolve import resolve_model
from planner.bundle import load_bundle
from planner.errors import ConfigError
from planner.optimizer import CentroidalOptimizer
from planner.oracles.learned import bundle_thresholds
from planner.robot import Robot
from planner.tables import markdown
from studies.queries import (
    env_config,
    held_out_seeds,
    label_queries,
    load_queries,
    planner_queries,
    trained_scenes,
)
from studies.query_scores import classifier_scores, held_out, paired_differences, score

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_SCENES = "tilted_random_v4,steep_slope,rubble_field"


def _held_out_dir(bundle) -> Path:
    """The bundle's dataset version folder, or its committed held-out rows
    (``datasets/<version>-heldout``) where a fresh clone has no training shards."""
    full = ROOT / "datasets" / bundle.meta["dataset_version"]
    heldout = full.with_name(full.name + "-heldout")
    return full if any(full.glob("category=*/*.parquet")) or not heldout.is_dir() else heldout


def parse_args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="default")
    ap.add_argument("--compare", default="", help="more models scored on the same queries")
    ap.add_argument("--scene", default=DEFAULT_SCENES, help="comma list of conf/env names")
    ap.add_argument("--seeds", type=int, default=10, help="seeds per scene")
    ap.add_argument("--seed-offset", type=int, default=10_000, help="the first scene seed")
    ap.add_argument("--search-s", type=float, default=2.0)
    ap.add_argument("--per-category", type=int, default=60, help="labelled per scene, category")
    ap.add_argument("--threshold", type=float, help="feasibility threshold of every category")
    ap.add_argument(
        "--data", help="dataset of the held-out figures (default: each model's own version)"
    )
    ap.add_argument("--save", help="write the labelled queries to this .npz (see label_queries)")
    ap.add_argument("--queries", help="score on labelled queries saved by --save instead")
    args = ap.parse_args()
    args.scenes = [s.strip() for s in args.scene.split(",") if s.strip()]
    if not args.scenes:
        raise ConfigError(f"--scene: no scene name in {args.scene!r}")
    if args.threshold is not None and not 0.0 <= args.threshold <= 1.0:
        raise ConfigError(f"--threshold must lie in [0, 1], got {args.threshold}")
    return args


def labelled_queries(args: argparse.Namespace, models: dict) -> tuple[dict, dict]:
    """(the queries saved with ``--queries``, else those of planning runs, labelled and saved
    with ``--save``; the seeds: ``planned`` on every scene, ``skipped`` as a scored model's
    training or validation scenes, ``refused`` {scene: {seed: why}} by the planner)."""
    if args.queries:
        return load_queries(args.queries, args.scenes), {}
    for s in args.scenes:  # an unknown name fails before any planning
        env_config(s)
    exclude = trained_scenes(models.values())
    seeds, skipped = held_out_seeds(args.seeds, args.seed_offset, exclude)
    if skipped:
        print(f"seeds {skipped} skipped: training or validation scenes of a scored model")
    robot = Robot()
    opt = CentroidalOptimizer(robot)
    bundle, queries, mu, refused = models[args.model], [], {}, {}
    for s in args.scenes:
        q, mu[s], refused[s] = planner_queries(
            bundle, s, seeds, args.search_s, robot, opt, args.threshold
        )
        queries += q
    rng = np.random.default_rng(0)
    labelled = label_queries(queries, opt, args.per_category, rng, mu, args.scenes)
    if args.save:
        np.savez_compressed(args.save, **labelled)
    return labelled, {"planned": seeds, "skipped": skipped, "refused": refused}


#: per category: the planner-query figures, then the held-out ones (keys ``held_*``)
SCORE_COLUMNS = [
    ("cat", "cat"),
    ("queries", "planner queries"),
    ("labelled", "labelled"),
    ("accuracy", "acc", ".1%"),
    ("mae_com_mm", "CoM mm", ".1f"),
    ("mae_vel_mm_s", "vel mm/s", ".1f"),
    ("speed0_median", "speed0", ".2f"),
    ("speed_final_median", "speed1", ".2f"),
    ("held_mae_com_mm", "held-out CoM mm", ".1f"),
    ("held_mae_vel_mm_s", "held-out vel mm/s", ".1f"),
    ("held_speed0_median", "held-out speed0", ".2f"),
    ("held_speed_final_median", "held-out speed1", ".2f"),
]
PAIRED_COLUMNS = [
    ("cat", "cat"),
    ("mean", "mean", "+.1f"),
    ("interval", "interval"),
    ("scenes", "scenes"),
]
CLASSIFIER_COLUMNS = [
    ("scene", "scene"),
    ("mu", "mu"),
    ("cat", "cat"),
    ("queries", "queries"),
    ("labelled", "labelled"),
    ("feasible_rate", "feasible", ".1%"),
    ("accuracy", "acc", ".1%"),
    ("balanced_accuracy", "bal acc", ".3f"),
    ("roc_auc", "ROC-AUC", ".3f"),
    ("infeasible_recall", "infeasible recall", ".1%"),
    ("threshold", "threshold", ".3f"),
]


def print_tables(scores: dict, held: dict, dirs: dict, paired: dict) -> None:
    """Per model: the planner-query figures beside the held-out ones; then the paired
    differences against the first model."""
    for name, planner in scores.items():
        rows = [
            {"cat": cat, **r, **{f"held_{k}": v for k, v in held[name].get(cat, {}).items()}}
            for cat, r in planner.items()
        ]
        note = f"{name}: on the planner's queries, then on {dirs[name]}'s held-out scenes"
        print(markdown(rows, SCORE_COLUMNS, note), flush=True)
    for name, by_cat in paired.items():
        if not by_cat:
            print(f"{name}: no paired figures (queries saved without their scene seeds)")
            continue
        rows = [
            {"cat": cat, **d, "interval": f"{d['lo']:+.1f} to {d['hi']:+.1f}"}
            for cat, d in by_cat.items()
        ]
        note = (
            f"{name} minus {next(iter(scores))}: vel mm/s on the same queries, 90 % scene interval"
        )
        print(markdown(rows, PAIRED_COLUMNS, note))


def print_classifier(name: str, cl: dict, mu: dict[str, str]) -> None:
    """The classifier table of :func:`classifier_scores`: per scene and category, then pooled;
    a score that needs a class the rows lack is n/a with the reason."""
    scored = [(s, mu.get(s, "?"), c, r) for s, by in cl["scenes"].items() for c, r in by.items()]
    scored += [("all", "-", c, r) for c, r in cl["pooled"].items()]
    rows = [
        {
            "scene": s,
            "mu": m,
            "cat": cat,
            **{k: f"n/a ({r['na']})" if v is None and k != "queries" else v for k, v in r.items()},
        }
        for s, m, cat, r in scored
    ]
    note = f"{name}: classifier on the planner's queries, at its threshold (feasible: base rate)"
    print(markdown(rows, CLASSIFIER_COLUMNS, note), flush=True)


def main() -> None:
    args = parse_args()
    t0 = time.perf_counter()
    refs = [args.model] + [m for m in args.compare.split(",") if m and m != args.model]
    folders = {m: resolve_model(m) for m in refs}  # resolved once: a registry lookup costs
    models = {m: load_bundle(folder) for m, folder in folders.items()}
    labelled, seeds = labelled_queries(args, models)
    thresholds = {
        n: bundle_thresholds(b)
        if args.threshold is None
        else dict.fromkeys(bundle_thresholds(b), args.threshold)
        for n, b in models.items()
    }
    scores = {n: score(b, labelled, thresholds[n]) for n, b in models.items()}
    classifier = {n: classifier_scores(b, labelled, thresholds[n]) for n, b in models.items()}
    dirs = {n: Path(args.data) if args.data else _held_out_dir(b) for n, b in models.items()}
    held = {n: held_out(b, dirs[n]) if dirs[n].is_dir() else {} for n, b in models.items()}
    paired = paired_differences(scores, labelled, args.model)
    mu = dict(zip(labelled["scenes"].tolist(), labelled["scene_mu"].tolist(), strict=True))
    print_tables(scores, held, dirs, paired)
    for name, cl in classifier.items():
        print_classifier(name, cl, mu)
    for sc in scores.values():
        for r in sc.values():
            r.pop("_vel_err")
    summary = {
        "model": args.model,
        "model_dir": str(folders[args.model]),  # what the reference named at run time
        "scene": args.scene,
        "seeds": args.seeds,
        "search_s": args.search_s,
        "planner": scores[args.model],
        "compare": {k: v for k, v in scores.items() if k != args.model},
        "held_out": held,
        "paired_vel_difference": paired,
        "wall_s": time.perf_counter() - t0,
        "scenes": labelled["scenes"].tolist(),
        "scene_mu": mu,
        "seed_offset": args.seed_offset,
        "planner_seeds": seeds,
        "thresholds": thresholds[args.model],
        "classifier": classifier[args.model],
        "compare_classifier": {k: v for k, v in classifier.items() if k != args.model},
    }
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
