"""Regressor recipes and seed ensembles compared on the zoo's own validation scenes.

    python benchmarks/regression_recipes.py [--data datasets/v4] [--categories 0,3,9]
        [--seeds 3] [--recipe "base:" --recipe "l1:train.loss=l1" ...] [OVERRIDES ...]

Trains the regressor of each category with the project's own code (`load_split`, the zoo's
scene split of conf/train/default.yaml; `fit_network`; the exported numpy network the planner
runs) once per recipe and seed. A recipe is ``name:override override ...`` (Hydra overrides of
conf/train.yaml on top of the shared OVERRIDES). Per recipe it prints, on the validation scenes
(what a choice may use) and on the test scenes (reported, never used to choose):

- the MAE of the final CoM [mm] and velocity [mm/s] of each seed's network, and their mean;
- the MAE of the **ensemble**: the mean of the seeds' predictions;
- how well the ensemble's spread ranks its own errors: the Spearman correlation between the
  seeds' standard deviation of the predicted CoM and the ensemble's CoM error, per row.

No MLflow run is written; nothing here is a registered model. Ends with one JSON line.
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
from hydra import compose, initialize_config_dir
from hydra.utils import instantiate

from models.metrics import regressor_metrics
from models.training import data_module, fit_exported, load_split

ROOT = Path(__file__).resolve().parents[1]


def _mae(y: np.ndarray, pred: np.ndarray) -> tuple[float, float]:
    """(CoM MAE [mm], velocity MAE [mm/s]) as models/report.py scores them (per-axis mean)."""
    m = regressor_metrics(y, pred)
    return m["mae_com_mm"], m["mae_com_vel_mm_s"]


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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(ROOT / "datasets" / "v4"))
    ap.add_argument("--categories", default="0,3,9")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--recipe", action="append", default=None, help="name:override override ...")
    ap.add_argument("overrides", nargs="*", help="Hydra overrides shared by every recipe")
    args = ap.parse_args()
    import torch

    torch.set_num_threads(1)
    recipes = parse_recipes(args.recipe or ["base:"])
    out: dict = {"data": str(args.data), "seeds": args.seeds, "overrides": args.overrides}
    t0 = time.perf_counter()
    for k in (int(c) for c in args.categories.split(",") if c):
        out[k] = {}
        for name, ov in recipes:
            with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
                cfg = compose(
                    "train",
                    overrides=[f"data={args.data}", f"category={k}", *args.overrides, *ov],
                )
            t = time.perf_counter()
            r = score_recipe(cfg, args.seeds)
            r["overrides"], r["wall_s"] = ov, time.perf_counter() - t
            out[k][name] = r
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
    out["wall_s"] = time.perf_counter() - t0
    print(json.dumps(out))


if __name__ == "__main__":
    main()
