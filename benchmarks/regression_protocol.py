"""How the regressor's test error depends on the evaluation protocol and on the scene count.

    python benchmarks/regression_protocol.py [--data datasets/v3] [--categories 0,1,...,9]
        [--curve 1,7] [--fractions 0.125,0.25,0.5,1.0] [--max-epochs 100]

Trains the regressor of each category with the project's own code (TransitionDataModule,
TransitionNet, `fit_network`; conf/train/default.yaml, the paper's mlp3x256) three ways:

- **scene split** (the project's protocol): train, validation and test scenes are
  disjoint, so every test row comes from a scene the network never saw;
- **row split** (the paper's "tested with another 1000 data", read as a random split): the same
  fractions over rows, so test rows have near neighbours from their own scene in training;
- a **learning curve over scenes** for the `--curve` categories: training on a fraction of the
  training scenes (same validation and test scenes) shows how the held-out error scales with
  the number of scenes, i.e. what generating more data would buy.

Prints MAE of the final CoM [mm] and velocity [mm/s] on the test rows, and ends with one JSON
line. No MLflow run is written; nothing here is a registered model.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np
from hydra import compose, initialize_config_dir
from hydra.utils import instantiate

from models.data import load_category, split_by_scene
from models.metrics import regressor_metrics
from models.nets import MLPSpec
from models.training import data_module, fit_exported

ROOT = Path(__file__).resolve().parents[1]


def fit_mae(data, split, cfg, spec: MLPSpec) -> dict:
    """Train the regressor on ``split`` and return its test metrics (exported numpy network)."""
    dm = data_module(data, split, "regressor", spec, cfg)
    net, epochs = fit_exported(spec, dm, "regressor", cfg, int(cfg.seed))
    rows = dm.rows(2)
    m = regressor_metrics(data.y[rows], net(data.x[rows]))
    return {
        "train_rows": len(dm.rows(0)),
        "train_scenes": len(np.unique(data.scene[dm.rows(0)])),
        "test_rows": len(rows),
        "epochs": epochs,
        "mae_com_mm": m["mae_com_mm"],
        "mae_vel_mm_s": m["mae_com_vel_mm_s"],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(ROOT / "datasets" / "v3"))
    ap.add_argument("--categories", default="0,1,2,3,4,5,6,7,8,9")
    ap.add_argument("--curve", default="1,7")
    ap.add_argument("--fractions", default="0.125,0.25,0.5,1.0")
    ap.add_argument("--max-epochs", type=int, default=100)
    ap.add_argument("--splits", default="scene,row", help="scene, row or both")
    ap.add_argument("overrides", nargs="*", help="Hydra overrides of conf/train.yaml")
    args = ap.parse_args()
    import torch

    torch.set_num_threads(2)
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("train", overrides=[f"max_epochs={args.max_epochs}", *args.overrides])
    spec = instantiate(cfg.arch)
    fractions = tuple(cfg.train.split)
    out: dict = {"protocol": {}, "curve": {}}
    t0 = time.perf_counter()
    for k in (int(c) for c in args.categories.split(",") if c):
        data = load_category(args.data, k)
        groups = {"scene": data.scene, "row": np.arange(len(data.x))}
        res = {}
        for name in args.splits.split(","):
            r = fit_mae(data, split_by_scene(groups[name], fractions, 0), cfg, spec)
            res[f"{name}_split"] = r
            print(
                f"cat {k} {name} split: CoM {r['mae_com_mm']:.1f} mm, "
                f"vel {r['mae_vel_mm_s']:.1f} mm/s",
                flush=True,
            )
        out["protocol"][k] = res
    for k in (int(c) for c in args.curve.split(",") if c):
        data = load_category(args.data, k)
        tr, va, te = split_by_scene(data.scene, fractions, 0)
        scenes = np.unique(data.scene[tr])
        rng = np.random.default_rng(0)
        rng.shuffle(scenes)
        out["curve"][k] = []
        for f in (float(v) for v in args.fractions.split(",")):
            keep = scenes[: max(1, round(f * len(scenes)))]
            r = fit_mae(data, (tr[np.isin(data.scene[tr], keep)], va, te), cfg, spec)
            out["curve"][k].append({"fraction": f, **r})
            print(
                f"cat {k} curve: {r['train_scenes']} training scenes ({r['train_rows']} rows): "
                f"CoM {r['mae_com_mm']:.1f} mm, vel {r['mae_vel_mm_s']:.1f} mm/s",
                flush=True,
            )
        pts = out["curve"][k]
        if len(pts) >= 2:  # MAE ~ scenes^-a: the exponent from the end points
            a = np.log(pts[0]["mae_vel_mm_s"] / pts[-1]["mae_vel_mm_s"]) / np.log(
                pts[-1]["train_scenes"] / pts[0]["train_scenes"]
            )
            out["curve"][f"{k}_vel_exponent"] = float(a)
    out["data"] = str(args.data)
    out["overrides"] = list(args.overrides)
    out["wall_s"] = time.perf_counter() - t0
    print(json.dumps(out))


if __name__ == "__main__":
    main()
