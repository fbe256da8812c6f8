"""Model error on the transitions the learned planner queries, beside the held-out-scene figures.

    python benchmarks/planner_states.py [--model default] [--scene tilted_random]
        [--seeds 10] [--search-s 2] [--per-category 60] [--data DIR] [--save q.npz]
        [--compare NAME,...] [--queries q.npz]

The Fig. 9 table scores a model on held-out rows of a dataset, whose states come from the data
generator's walks. What the planner needs is accuracy on the transitions it evaluates itself.
This runs the learned planner (the model as its oracle, the default planner parameters) on
``--scene`` seeds for ``--search-s`` each and records every transition batch the oracle
evaluates: the expanded states, with the CoM states the network predicted for them, and all
their candidate moves. It then draws up to ``--per-category`` of those queries per category
(seeded), labels each with the centroidal optimizer (a real solve of exactly that query), and
prints per category: the classifier's accuracy against the optimizer, the regressor's MAE of the
final CoM [mm] and velocity [mm/s] on the optimizer-feasible queries, and the median initial
and final CoM speeds [m/s]; beside them the same MAEs and speeds on the dataset's held-out
scenes (each model's own dataset version, or ``--data``). ``--compare`` scores more models
(bundle folders or registered names) on the same labelled queries and prints each one's
per-query velocity error minus the first model's, with a 90 % interval that resamples the
planner's scenes; ``--save`` keeps the labelled queries and ``--queries`` scores on saved ones
without planning again. The last line is one JSON object.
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
from planner.contact_planner import ContactPlanner, PlannerParams
from planner.optimizer import CentroidalOptimizer
from planner.oracles.learned import LearnedOracle
from planner.robot import Robot
from planner.scenes import make_scene
from planner.transitions import TransitionModel, encode_batch
from planner.transitions.categories import poses_to_canonical, vectors_to_canonical

ROOT = Path(__file__).resolve().parents[1]


class RecordingOracle(LearnedOracle):
    """The learned oracle, keeping every batch it evaluates."""

    def __init__(self, bundle, threshold: float | None = None):
        super().__init__(bundle, threshold)
        self.batches = []

    def evaluate(self, batch):
        self.batches.append(batch)
        return super().evaluate(batch)


def planner_queries(bundle, scene: str, seeds: int, search_s: float, robot: Robot, opt) -> list:
    """(category, stance, move, com, com_vel, x, mirrored, seed) of every transition evaluated."""
    out = []
    for seed in range(seeds):
        env = make_scene(scene, seed=seed)
        tm = TransitionModel.from_config(env, robot, "paper60")
        oracle = RecordingOracle(bundle)
        planner = ContactPlanner(env, robot, tm, oracle, PlannerParams(), opt, seed=seed)
        res = planner.search(search_s)
        print(
            f"{scene} seed {seed}: {res.expansions} expansions, {oracle.calls} queries, "
            f"{len(res.solutions)} solutions",
            flush=True,
        )
        for b in oracle.batches:
            _, mirrored, groups = encode_batch(b.stance, b.moves, b.com, b.com_vel)
            for cat, (rows, X) in groups.items():
                out += [
                    (int(cat), b.stance, b.moves[int(r)], b.com, b.com_vel, x, mirrored[r], seed)
                    for r, x in zip(rows, X, strict=True)
                ]
    return out


def label_queries(queries, opt, per_category: int, rng) -> dict[str, np.ndarray]:
    """Optimizer labels of up to ``per_category`` queries per category, as arrays per category
    ``k``: ``x{k}`` (features), ``feasible{k}``, ``com{k}`` and ``com_vel{k}`` (final CoM state in
    the canonical frame of ``x``, NaN where infeasible), ``seed{k}`` (the scene seed the query came
    from) and ``queries{k}`` (how many there were)."""
    by_cat: dict[int, list] = {}
    for q in queries:
        by_cat.setdefault(q[0], []).append(q)
    out: dict[str, np.ndarray] = {}
    for cat in sorted(by_cat):
        pool = by_cat[cat]
        pick = rng.choice(len(pool), size=min(per_category, len(pool)), replace=False)
        xs, feas, labels, seeds = [], [], [], []
        for i in pick:
            _, stance, move, com, com_vel, x, mirrored, seed = pool[int(i)]
            seeds.append(seed)
            res = opt.solve_transition(stance, move, com, com_vel)
            xs.append(x)
            feas.append(bool(res.feasible))
            labels.append(np.full(6, np.nan))
            if res.feasible:  # the label as the data generator writes it (datagen/walk.py)
                origin, yaw, m = stance.feet_mean(), stance.feet_yaw(), bool(mirrored)
                com_c = poses_to_canonical(np.asarray(res.com), np.zeros(3), origin, yaw, m)
                labels[-1] = np.concatenate(
                    [com_c[0, :3], vectors_to_canonical(np.asarray(res.com_vel), yaw, m)[0]]
                )
        lab = np.array(labels)
        out.update({f"x{cat}": np.array(xs), f"feasible{cat}": np.array(feas)})
        out.update({f"com{cat}": lab[:, :3], f"com_vel{cat}": lab[:, 3:]})
        out[f"queries{cat}"] = np.array(len(pool))
        out[f"seed{cat}"] = np.array(seeds)
    return out


def score(bundle, labelled: dict[str, np.ndarray]) -> dict:
    """Per category: the bundle's accuracy and regression MAEs on labelled queries."""
    out = {}
    cats = sorted(int(k[1:]) for k in labelled if k.startswith("x") and k[1:].isdigit())
    for cat in cats:
        x, feas = labelled[f"x{cat}"], labelled[f"feasible{cat}"].astype(bool)
        prob, _, com, vel = bundle.predict(cat, x)
        f = feas
        err = 1e3 * np.abs(vel[f] - labelled[f"com_vel{cat}"][f]).mean(axis=1)
        out[cat] = {
            "_vel_err": err,  # per optimizer-feasible query [mm/s], for paired comparisons
            "queries": int(labelled[f"queries{cat}"]),
            "labelled": len(x),
            "optimizer_feasible": float(f.mean()),
            "accuracy": float(((np.asarray(prob) >= 0.5) == f).mean()),
            "mae_com_mm": 1e3 * float(np.abs(com[f] - labelled[f"com{cat}"][f]).mean())
            if f.any()
            else None,
            "mae_vel_mm_s": 1e3 * float(np.abs(vel[f] - labelled[f"com_vel{cat}"][f]).mean())
            if f.any()
            else None,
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
    scene are correlated). Needs queries saved with their scene seed (``seed{k}``)."""
    from models.bootstrap import scene_bootstrap

    out: dict = {}
    for name, sc in scores.items():
        if name == base:
            continue
        out[name] = {}
        for cat, r in sc.items():
            key = f"seed{cat}"
            if key not in labelled or not len(r["_vel_err"]):
                continue
            scenes = labelled[key][labelled[f"feasible{cat}"].astype(bool)]
            d = r["_vel_err"] - scores[base][cat]["_vel_err"]
            lo, hi = scene_bootstrap(d, scenes)
            n = len(np.unique(scenes))
            out[name][cat] = {"mean": float(d.mean()), "lo": lo, "hi": hi, "scenes": n}
    return out


def held_out(bundle, data: Path) -> dict:
    """Per category: the Fig. 9 MAEs on the bundle's own held-out scenes (the split stored in the
    bundle, as models/report.py uses it) and the median CoM speeds there."""
    from models.data import NoShardsError, load_category
    from models.metrics import regressor_metrics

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


def _bundle(ref: str):
    """The bundle a model reference names (a folder, a registered model or a zoo name)."""
    return load_bundle(resolve_model(ref))


def parse_args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="default")
    ap.add_argument("--compare", default="", help="more models scored on the same queries")
    ap.add_argument("--scene", default="tilted_random")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--search-s", type=float, default=2.0)
    ap.add_argument("--per-category", type=int, default=60)
    ap.add_argument(
        "--data", help="dataset of the held-out figures (default: each model's own version)"
    )
    ap.add_argument("--save", help="write the labelled queries to this .npz (see label_queries)")
    ap.add_argument("--queries", help="score on labelled queries saved by --save instead")
    return ap.parse_args()


def labelled_queries(args: argparse.Namespace, bundle) -> dict[str, np.ndarray]:
    """The queries saved with ``--queries``, else those of planning runs, labelled (and saved
    with ``--save``)."""
    if args.queries:
        with np.load(args.queries) as z:
            return {k: z[k] for k in z.files}
    robot = Robot()
    opt = CentroidalOptimizer(robot)
    queries = planner_queries(bundle, args.scene, args.seeds, args.search_s, robot, opt)
    labelled = label_queries(queries, opt, args.per_category, np.random.default_rng(0))
    if args.save:
        np.savez_compressed(args.save, **labelled)
    return labelled


def print_tables(scores: dict, held: dict, dirs: dict, paired: dict) -> None:
    """Per model: the planner-query figures beside the held-out ones; then the paired
    differences against the first model."""
    fmt = lambda v, f: "-" if v is None else format(v, f)  # noqa: E731
    for name, planner in scores.items():
        print(f"{name}: on the planner's queries || on {dirs[name]}'s held-out scenes")
        print(
            "cat | planner queries | labelled | acc | CoM mm | vel mm/s | speed0 | speed1 || "
            "CoM mm | vel mm/s | speed0 | speed1"
        )
        for cat, r in planner.items():
            h = held[name].get(cat, {})
            print(
                f"{cat} | {r['queries']} | {r['labelled']} | {r['accuracy']:.1%} | "
                f"{fmt(r['mae_com_mm'], '.1f')} | {fmt(r['mae_vel_mm_s'], '.1f')} | "
                f"{r['speed0_median']:.2f} | {fmt(r['speed_final_median'], '.2f')} || "
                f"{fmt(h.get('mae_com_mm'), '.1f')} | {fmt(h.get('mae_vel_mm_s'), '.1f')} | "
                f"{fmt(h.get('speed0_median'), '.2f')} | {fmt(h.get('speed_final_median'), '.2f')}",
                flush=True,
            )
    for name, rows in paired.items():
        if not rows:
            print(f"{name}: no paired figures (queries saved without their scene seeds)")
            continue
        print(
            f"{name} minus {next(iter(scores))}: vel mm/s on the same queries, 90 % scene interval"
        )
        print("cat | mean | interval | scenes")
        for cat, d in rows.items():
            print(f"{cat} | {d['mean']:+.1f} | {d['lo']:+.1f} to {d['hi']:+.1f} | {d['scenes']}")


def main() -> None:
    args = parse_args()
    t0 = time.perf_counter()
    bundle = _bundle(args.model)
    labelled = labelled_queries(args, bundle)
    models = {args.model: bundle, **{m: _bundle(m) for m in args.compare.split(",") if m}}
    scores = {name: score(b, labelled) for name, b in models.items()}
    dirs = {
        n: Path(args.data) if args.data else ROOT / "datasets" / b.meta["dataset_version"]
        for n, b in models.items()
    }
    held = {n: held_out(b, dirs[n]) if dirs[n].is_dir() else {} for n, b in models.items()}
    paired = paired_differences(scores, labelled, args.model)
    print_tables(scores, held, dirs, paired)
    for sc in scores.values():
        for r in sc.values():
            r.pop("_vel_err")
    summary = {
        "model": args.model,
        "scene": args.scene,
        "seeds": args.seeds,
        "search_s": args.search_s,
        "planner": scores[args.model],
        "compare": {k: v for k, v in scores.items() if k != args.model},
        "held_out": held,
        "paired_vel_difference": paired,
        "wall_s": time.perf_counter() - t0,
    }
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
