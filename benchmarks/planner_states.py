"""Model error on the transitions the learned planner queries, beside the held-out-scene figures.

    python benchmarks/planner_states.py [--model models/zoo/cdyn-mlp3x256] [--scene tilted_random]
        [--seeds 10] [--search-s 2] [--per-category 60] [--data datasets/v1] [--save q.npz]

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
scenes (``--data``). The last line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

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

    def __init__(self, bundle, threshold: float = 0.5):
        super().__init__(bundle, threshold)
        self.batches = []

    def evaluate(self, batch):
        self.batches.append(batch)
        return super().evaluate(batch)


def planner_queries(bundle, scene: str, seeds: int, search_s: float, robot: Robot, opt) -> list:
    """(category, stance, move, com, com_vel, x, mirrored) of every transition evaluated."""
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
                for r, x in zip(rows, X, strict=True):
                    q = (int(cat), b.stance, b.moves[int(r)], b.com, b.com_vel, x, mirrored[r])
                    out.append(q)
    return out


def label_queries(queries, bundle, opt, per_category: int, rng, save: dict | None = None) -> dict:
    """Per category: the model against optimizer labels of a sample of the queries.

    With ``save`` (a dict), the labelled queries go into it as arrays per category:
    ``x{k}``, ``feasible{k}``, ``com{k}`` and ``com_vel{k}`` (canonical frame, NaN if infeasible).
    """
    by_cat: dict[int, list] = {}
    for q in queries:
        by_cat.setdefault(q[0], []).append(q)
    out = {}
    for cat in sorted(by_cat):
        pool = by_cat[cat]
        pick = rng.choice(len(pool), size=min(per_category, len(pool)), replace=False)
        feas, pred_feas, err_com, err_vel, v0, v1 = [], [], [], [], [], []
        xs, labels = [], []
        for i in pick:
            _, stance, move, com, com_vel, x, mirrored = pool[int(i)]
            res = opt.solve_transition(stance, move, com, com_vel)
            prob, _, com_c, vel_c = bundle.predict(cat, x[None, :])
            feas.append(bool(res.feasible))
            pred_feas.append(bool(prob[0] >= 0.5))
            v0.append(float(np.linalg.norm(com_vel)))
            xs.append(x)
            labels.append(np.full(6, np.nan))
            if res.feasible:
                # the label in the canonical frame of x (the same mapping as the data generator)
                mirrored = bool(mirrored)
                origin, yaw = stance.feet_mean(), stance.feet_yaw()
                com_label = poses_to_canonical(
                    np.asarray(res.com), np.zeros(3), origin, yaw, mirrored
                )[0, :3]
                vel_label = vectors_to_canonical(np.asarray(res.com_vel), yaw, mirrored)[0]
                labels[-1] = np.concatenate([com_label, vel_label])
                err_com.append(np.abs(com_c[0] - com_label).mean())
                err_vel.append(np.abs(vel_c[0] - vel_label).mean())
                v1.append(float(np.linalg.norm(res.com_vel)))
        feas, pred_feas = np.array(feas), np.array(pred_feas)
        if save is not None:
            lab = np.array(labels)
            save.update({f"x{cat}": np.array(xs), f"feasible{cat}": feas})
            save.update({f"com{cat}": lab[:, :3], f"com_vel{cat}": lab[:, 3:]})
        out[cat] = {
            "queries": len(pool),
            "labelled": len(pick),
            "optimizer_feasible": float(feas.mean()),
            "accuracy": float((feas == pred_feas).mean()),
            "mae_com_mm": 1e3 * float(np.mean(err_com)) if err_com else None,
            "mae_vel_mm_s": 1e3 * float(np.mean(err_vel)) if err_vel else None,
            "speed0_median": float(np.median(v0)),
            "speed_final_median": float(np.median(v1)) if v1 else None,
        }
    return out


def held_out(bundle, data: Path) -> dict:
    """MAE and speeds on the dataset's held-out scenes (models.data's split), per category."""
    from models.data import load_category, split_by_scene

    out = {}
    for cat in bundle.categories:
        d = load_category(data, cat)
        te = split_by_scene(d.scene, (0.8, 0.1, 0.1), 0)[2]
        te = te[d.feasible[te]]
        _, _, com, vel = bundle.predict(cat, d.x[te])
        out[cat] = {
            "mae_com_mm": 1e3 * float(np.abs(com - d.y[te, 1:4]).mean()),
            "mae_vel_mm_s": 1e3 * float(np.abs(vel - d.y[te, 4:7]).mean()),
            "speed0_median": float(np.median(np.linalg.norm(d.x[te, -3:], axis=1))),
            "speed_final_median": float(np.median(np.linalg.norm(d.y[te, 4:7], axis=1))),
        }
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=str(ROOT / "models" / "zoo" / "cdyn-mlp3x256"))
    ap.add_argument("--scene", default="tilted_random")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--search-s", type=float, default=2.0)
    ap.add_argument("--per-category", type=int, default=60)
    ap.add_argument("--data", default=str(ROOT / "datasets" / "v1"))
    ap.add_argument("--save", help="write the labelled queries to this .npz (see label_queries)")
    args = ap.parse_args()
    t0 = time.perf_counter()
    robot = Robot()
    opt = CentroidalOptimizer(robot)
    bundle = load_bundle(args.model)
    queries = planner_queries(bundle, args.scene, args.seeds, args.search_s, robot, opt)
    saved: dict = {}
    rng = np.random.default_rng(0)
    planner = label_queries(queries, bundle, opt, args.per_category, rng, saved)
    if args.save:
        np.savez_compressed(args.save, **saved)
    data = held_out(bundle, Path(args.data)) if Path(args.data).is_dir() else {}
    print(
        "cat | planner queries | labelled | acc | CoM mm | vel mm/s | speed0 | speed1 || "
        "held-out CoM mm | vel mm/s | speed0 | speed1"
    )
    fmt = lambda v, f: "-" if v is None else format(v, f)  # noqa: E731
    for cat, r in planner.items():
        h = data.get(cat, {})
        print(
            f"{cat} | {r['queries']} | {r['labelled']} | {r['accuracy']:.1%} | "
            f"{fmt(r['mae_com_mm'], '.1f')} | {fmt(r['mae_vel_mm_s'], '.1f')} | "
            f"{r['speed0_median']:.2f} | {fmt(r['speed_final_median'], '.2f')} || "
            f"{fmt(h.get('mae_com_mm'), '.1f')} | {fmt(h.get('mae_vel_mm_s'), '.1f')} | "
            f"{fmt(h.get('speed0_median'), '.2f')} | {fmt(h.get('speed_final_median'), '.2f')}",
            flush=True,
        )
    summary = {
        "model": args.model,
        "scene": args.scene,
        "seeds": args.seeds,
        "search_s": args.search_s,
        "planner": planner,
        "held_out": data,
        "wall_s": time.perf_counter() - t0,
    }
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
