"""The regressor's test error against the evaluation protocol, the scene count, the training
recipe and seed ensembles.

    python -m studies.regression protocol [--data datasets/v4] [--categories 0,1,...,9]
        [--curve 1,7] [--fractions 0.125,0.25,0.5,1.0] [--max-epochs 100]
        [--splits scene,row] [OVERRIDES ...]
    python -m studies.regression recipes [--data datasets/v4] [--categories 0,3,9] [--seeds 3]
        [--recipe "base:" --recipe "l1:train.loss=l1" ...] [OVERRIDES ...]

Both train the regressor of each category with the project's own code (the data module and
``fit_exported`` of models/fit.py: the exported numpy network the planner runs; conf/
train.yaml with the Hydra OVERRIDES) and score the MAE of the final CoM [mm] and velocity
[mm/s] (per-axis mean, as models/report.py). No MLflow run is written; nothing here is a
registered model. Each ends with one JSON line.

``protocol`` trains each category three ways:

- **scene split** (the project's protocol): train, validation and test scenes are disjoint, so
  every test row comes from a scene the network never saw;
- **row split** (the paper's "tested with another 1000 data", read as a random split): the same
  fractions over rows, so test rows have near neighbours from their own scene in training;
- a **learning curve over scenes** for the ``--curve`` categories: training on a fraction of
  the training scenes (same validation and test scenes) shows how the held-out error scales
  with the number of scenes, i.e. what generating more data would buy.

``recipes`` trains once per recipe and seed on the zoo's scene split (``load_split``). A recipe
is ``name:override override ...`` (Hydra overrides on top of the shared OVERRIDES). Per recipe,
on the validation scenes (what a choice may use) and on the test scenes (reported, never used
to choose): each seed's MAEs and their mean; the MAEs of the **ensemble** (the mean of the
seeds' predictions); and how well the ensemble's spread ranks its own errors, the Spearman
correlation between the seeds' standard deviation of the predicted CoM and the ensemble's CoM
error per row.
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np
from hydra.utils import instantiate

from models.data import load_category, split_by_scene
from models.fit import data_module, fit_exported, load_split
from models.metrics import regressor_metrics
from planner.experiments.configs import compose

ROOT = Path(__file__).resolve().parents[1]


def _mae(y: np.ndarray, pred: np.ndarray) -> tuple[float, float]:
    """(CoM MAE [mm], velocity MAE [mm/s])."""
    m = regressor_metrics(y, pred)
    return m["mae_com_mm"], m["mae_com_vel_mm_s"]


def fit_mae(data, split, cfg, spec) -> dict:
    """Train the regressor on ``split`` (seed ``cfg.seed``) and return its test figures."""
    dm = data_module(data, split, "regressor", spec, cfg)
    net, epochs = fit_exported(spec, dm, "regressor", cfg, int(cfg.seed))
    rows = dm.rows(2)
    com, vel = _mae(data.y[rows], net(data.x[rows]))
    return {
        "train_rows": len(dm.rows(0)),
        "train_scenes": len(np.unique(data.scene[dm.rows(0)])),
        "test_rows": len(rows),
        "epochs": epochs,
        "mae_com_mm": com,
        "mae_vel_mm_s": vel,
    }


def protocol(args: argparse.Namespace) -> dict:
    """Scene split against row split per category, and the learning curves (module doc)."""
    cfg = compose("train", [f"max_epochs={args.max_epochs}", *args.overrides])
    spec = instantiate(cfg.arch)
    fractions = tuple(cfg.train.split)
    out: dict = {"protocol": {}, "curve": {}}
    for k in (int(c) for c in args.categories.split(",") if c):
        data = load_category(args.data, k)
        groups = {"scene": data.scene, "row": np.arange(len(data.x))}
        out["protocol"][k] = {}
        for name in args.splits.split(","):
            r = fit_mae(data, split_by_scene(groups[name], fractions, 0), cfg, spec)
            out["protocol"][k][f"{name}_split"] = r
            print(
                f"cat {k} {name} split: CoM {r['mae_com_mm']:.1f} mm, "
                f"vel {r['mae_vel_mm_s']:.1f} mm/s",
                flush=True,
            )
    for k in (int(c) for c in args.curve.split(",") if c):
        out["curve"].update(curve(args, load_category(args.data, k), k, cfg, spec, fractions))
    return out


def curve(args, data, k: int, cfg, spec, fractions) -> dict:
    """``{k: points, "<k>_vel_exponent": a}``: the test MAEs trained on growing shares of the
    training scenes, and the exponent of MAE ~ scenes^-a from the end points."""
    tr, va, te = split_by_scene(data.scene, fractions, 0)
    scenes = np.unique(data.scene[tr])
    np.random.default_rng(0).shuffle(scenes)
    pts = []
    for f in (float(v) for v in args.fractions.split(",")):
        keep = scenes[: max(1, round(f * len(scenes)))]
        r = fit_mae(data, (tr[np.isin(data.scene[tr], keep)], va, te), cfg, spec)
        pts.append({"fraction": f, **r})
        print(
            f"cat {k} curve: {r['train_scenes']} training scenes ({r['train_rows']} rows): "
            f"CoM {r['mae_com_mm']:.1f} mm, vel {r['mae_vel_mm_s']:.1f} mm/s",
            flush=True,
        )
    out: dict = {k: pts}
    if len(pts) >= 2:
        a = np.log(pts[0]["mae_vel_mm_s"] / pts[-1]["mae_vel_mm_s"]) / np.log(
            pts[-1]["train_scenes"] / pts[0]["train_scenes"]
        )
        out[f"{k}_vel_exponent"] = float(a)
    return out


def prepare(cfg):
    """(architecture, the category's rows, the regressor's data module) of ``cfg``: the zoo's
    split, loaded once and shared by every seed of a recipe."""
    spec = instantiate(cfg.arch)
    data, split = load_split(cfg)
    return spec, data, data_module(data, split, "regressor", spec, cfg)


def fit_seed(cfg, seed: int, prepared=None):
    """The exported regressor of ``cfg.category`` trained with ``seed``, its rows and data
    module (``prepared``: :func:`prepare`'s result, else loaded here)."""
    spec, data, dm = prepared or prepare(cfg)
    net, epochs = fit_exported(spec, dm, "regressor", cfg, seed)
    return net, data, dm, epochs


def score_recipe(cfg, seeds: int) -> dict:
    """Single-seed and ensemble MAEs of one recipe on the validation and test rows."""
    from scipy.stats import spearmanr

    prepared = prepare(cfg)
    _, data, dm = prepared
    rows = {part: dm.rows(part) for part in (1, 2)}
    preds, epochs = {1: [], 2: []}, []
    for s in range(seeds):
        net, _, _, ep = fit_seed(cfg, int(cfg.seed) + s, prepared)
        epochs.append(ep)
        for part in (1, 2):
            preds[part].append(net(data.x[rows[part]]))
    out: dict = {"epochs": epochs, "train_rows": len(dm.rows(0))}
    for part, name in ((1, "val"), (2, "test")):
        y = data.y[rows[part]]
        singles = [_mae(y, p) for p in preds[part]]
        stack = np.stack(preds[part])
        ens = stack.mean(axis=0)
        ens_com, ens_vel = _mae(y, ens)
        spread = np.linalg.norm(stack[:, :, 1:4].std(axis=0), axis=1)
        err = np.linalg.norm(ens[:, 1:4] - y[:, 1:4], axis=1)
        rho = float(spearmanr(spread, err).statistic) if seeds > 1 and len(y) > 2 else np.nan
        out[name] = {
            "rows": len(y),
            "single_com_mm": [s[0] for s in singles],
            "single_vel_mm_s": [s[1] for s in singles],
            "mean_single_com_mm": float(np.mean([s[0] for s in singles])),
            "mean_single_vel_mm_s": float(np.mean([s[1] for s in singles])),
            "ensemble_com_mm": ens_com,
            "ensemble_vel_mm_s": ens_vel,
            "spread_error_spearman": rho,
        }
    return out


def parse_recipes(specs: list[str]) -> list[tuple[str, list[str]]]:
    """``name:override override ...`` -> (name, overrides); a spec without a name and colon,
    or a name given twice, is an error that names it (a silent default run would be mislabelled).
    """
    out: list[tuple[str, list[str]]] = []
    for spec in specs:
        name, colon, ov = spec.partition(":")
        if not colon or not name.strip():
            raise SystemExit(f"--recipe {spec!r}: expected 'name:override override ...'")
        if name in (n for n, _ in out):
            raise SystemExit(f"--recipe {spec!r}: recipe name {name!r} given twice")
        out.append((name, shlex.split(ov)))
    return out


def recipes(args: argparse.Namespace) -> dict:
    """Every recipe of ``--recipe`` on every category (module doc)."""
    out: dict = {"seeds": args.seeds}
    for k in (int(c) for c in args.categories.split(",") if c):
        out[k] = {}
        for name, ov in parse_recipes(args.recipe or ["base:"]):
            cfg = compose("train", [f"data={args.data}", f"category={k}", *args.overrides, *ov])
            t = time.perf_counter()
            r = out[k][name] = score_recipe(cfg, args.seeds)
            r["overrides"], r["wall_s"] = ov, time.perf_counter() - t
            v, te = r["val"], r["test"]
            print(
                f"cat {k} {name:>12}: val CoM {v['mean_single_com_mm']:.1f} -> ensemble "
                f"{v['ensemble_com_mm']:.1f} mm, vel {v['mean_single_vel_mm_s']:.1f} -> "
                f"{v['ensemble_vel_mm_s']:.1f} mm/s (spread rho {v['spread_error_spearman']:.2f}); "
                f"test CoM {te['mean_single_com_mm']:.1f} -> {te['ensemble_com_mm']:.1f} mm, vel "
                f"{te['mean_single_vel_mm_s']:.1f} -> {te['ensemble_vel_mm_s']:.1f} mm/s; "
                f"epochs {r['epochs']}, {r['wall_s']:.0f} s",
                flush=True,
            )
    return out


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="study", required=True)
    p = sub.add_parser("protocol", help="scene against row split; learning curve over scenes")
    p.add_argument("--categories", default="0,1,2,3,4,5,6,7,8,9")
    p.add_argument("--curve", default="1,7")
    p.add_argument("--fractions", default="0.125,0.25,0.5,1.0")
    p.add_argument("--max-epochs", type=int, default=100)
    p.add_argument("--splits", default="scene,row", help="scene, row or both")
    r = sub.add_parser("recipes", help="training recipes and seed ensembles on the zoo's split")
    r.add_argument("--categories", default="0,3,9")
    r.add_argument("--seeds", type=int, default=3)
    r.add_argument("--recipe", action="append", default=None, help="name:override override ...")
    for q in (p, r):
        q.add_argument("--data", default=str(ROOT / "datasets" / "v4"))
        q.add_argument("overrides", nargs="*", help="Hydra overrides of conf/train.yaml")
    return ap.parse_args(argv)


def main() -> None:
    args = parse_args()
    import torch

    torch.set_num_threads(2 if args.study == "protocol" else 1)
    t0 = time.perf_counter()
    out = (protocol if args.study == "protocol" else recipes)(args)
    out.update(data=str(args.data), overrides=list(args.overrides))
    out["wall_s"] = time.perf_counter() - t0
    print(json.dumps(out))


if __name__ == "__main__":
    main()
