"""Training step time of the zoo's architectures: AdamW's per-tensor loop against its fused form.

    python benchmarks/training.py [--archs mlp3x256,resmlp,mlp4x512] [--steps 300] [--repeats 3]
        [--data datasets/v4-heldout] [--category 0]

For each architecture (conf/arch/<name>.yaml) and task it builds the training module
(models.module.TransitionNet, conf/train/default.yaml's settings) twice, with ``fused_adam``
false and true, and runs ``--steps`` optimizer steps of each on the same batches: the first
training batches of ``--category``'s rows in ``--data`` (the committed held-out rows by
default, all of them standing in for training rows), encoded for the architecture by the data
module training builds (models.fit.data_module). The two
alternate ``--repeats`` times in this process, so that both see the same load. A step is the
forward pass, the loss, the backward pass and the optimizer step, one torch thread;
Lightning's own per-step work and data loading are not in it. It prints the
median and p90 time per step and per optimizer step [ms] and the ratio loop / fused, and ends
with one JSON line.
"""

from __future__ import annotations

import argparse
import json
import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import itertools
import time

import numpy as np
import torch
from omegaconf import OmegaConf

from models.data import load_category
from models.fit import data_module
from models.module import MODULE_KEYS, TransitionNet
from models.nets import MLPSpec
from planner.conf import defaults

TASKS = ("classifier", "regressor")


def step_times(arch: str, task: str, fused: bool, batches, seed: int = 0) -> tuple[np.ndarray, ...]:
    """(step [s], optimizer step [s]) of each batch, for a fresh module of ``arch``."""
    spec = {k: v for k, v in defaults(f"arch/{arch}.yaml").items() if k != "_target_"}
    train = defaults("train/default.yaml")
    args = {k: train[k] for k in MODULE_KEYS} | {"fused_adam": fused}
    torch.manual_seed(seed)
    n_in = batches[0][0].shape[1]
    module = TransitionNet(spec, n_in, task, **args)
    opt = module.build_optimizer()
    step, opt_step = np.empty(len(batches)), np.empty(len(batches))
    for i, (x, y) in enumerate(batches):
        t0 = time.perf_counter()
        opt.zero_grad()
        module.criterion(module(x), y).backward()
        t1 = time.perf_counter()
        opt.step()
        t2 = time.perf_counter()
        step[i], opt_step[i] = t2 - t0, t2 - t1
    return step, opt_step


def real_batches(cfg, data, split, arch: str, task: str, steps: int) -> list:
    """The first ``steps`` training batches of ``task`` (cycled where the split holds fewer),
    encoded for ``arch`` by the data module training builds."""
    spec = MLPSpec(**{k: v for k, v in defaults(f"arch/{arch}.yaml").items() if k != "_target_"})
    dm = data_module(data, split, task, spec, cfg)
    return list(itertools.islice(itertools.cycle(dm.train_dataloader()), steps))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--archs", default="mlp3x256,resmlp,mlp4x512")
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--data", default="datasets/v4-heldout", help="a version folder")
    ap.add_argument("--category", type=int, default=0, help="whose training batches")
    args = ap.parse_args()
    torch.set_num_threads(1)
    train = defaults("train/default.yaml")
    cfg = OmegaConf.create({"train": train})
    data = load_category(args.data, args.category)
    rows = np.arange(len(data.scene))
    split = (rows, rows, rows)  # every row a training row: a timing, not a fit
    batch = int(train["batch_size"])
    summary = {
        "steps": args.steps,
        "repeats": args.repeats,
        "batch_size": batch,
        "data": args.data,
        "category": args.category,
        "archs": {},
    }
    for arch in args.archs.split(","):
        row = {}
        for task in TASKS:
            batches = real_batches(cfg, data, split, arch, task, args.steps)
            n_in = batches[0][0].shape[1]
            t = {False: ([], []), True: ([], [])}
            for _ in range(args.repeats):
                for fused in (False, True):
                    s, o = step_times(arch, task, fused, batches)
                    t[fused][0].append(s[10:])  # the first steps allocate the optimizer state
                    t[fused][1].append(o[10:])
            fig = {}
            for fused, name in ((False, "loop"), (True, "fused")):
                s, o = np.concatenate(t[fused][0]), np.concatenate(t[fused][1])
                fig[f"{name}_step_ms_median"] = 1e3 * float(np.median(s))
                fig[f"{name}_step_ms_p90"] = 1e3 * float(np.quantile(s, 0.9))
                fig[f"{name}_optimizer_ms_median"] = 1e3 * float(np.median(o))
            fig["step_ratio"] = fig["loop_step_ms_median"] / fig["fused_step_ms_median"]
            row[task] = fig
            print(
                f"{arch:>14} {task:>10} (inputs {n_in}): step median "
                f"{fig['loop_step_ms_median']:.2f} ms loop, {fig['fused_step_ms_median']:.2f} ms "
                f"fused (p90 {fig['loop_step_ms_p90']:.2f} / {fig['fused_step_ms_p90']:.2f}); "
                f"optimizer {fig['loop_optimizer_ms_median']:.2f} / "
                f"{fig['fused_optimizer_ms_median']:.2f} ms; loop / fused x{fig['step_ratio']:.2f}",
                flush=True,
            )
        summary["archs"][arch] = row
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
