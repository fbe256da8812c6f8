"""How much a transition's final CoM velocity label moves when its problem moves a little.

    python -m studies.label_sensitivity [--data datasets/v4-heldout] [--categories 2,9]
        [--rows 40] [--delta 0.005] [--dvel 0.02] [--model default]

A regressor's held-out error on the rows that end in motion is 100+ mm/s. Whether that is label
noise, a label that jumps between nearby problems (a rough function no network can interpolate
at this data density), or a smooth label that the networks do not generalise to new scenes is
decided here by re-solving labelled rows. For each category, ``--rows`` feasible rows of the
model's validation scenes that end moving (at ``MOVING`` m/s or more) and as many that end near
rest are rebuilt from their provenance columns (``datagen.rows.row_problem``) and solved with
the default optimizer, then solved again with one input perturbed:

- ``new``: the new contact moved ``--delta`` [m] along its own surface (random direction);
- ``held``: one held contact moved the same way (it stays on its surface);
- ``com0``: the initial CoM moved ``--delta`` [m] (random direction);
- ``vel0``: the initial CoM velocity changed by ``--dvel`` [m/s] (random horizontal direction).

Printed per group: ``repro``, the re-solve's distance to the stored label, and for each
perturbation the median, p90 and mean change of the final velocity [mm/s] (mean over axes, as
the MAE), and the share of perturbed solves that failed (dropped from the change, counted in
``failed``). Ends with one JSON line.
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np
import pyarrow.parquet as pq

from datagen.layout import shard_files
from datagen.rows import row_problem
from models.metrics import MOVING
from models.resolve import resolve_model
from planner.bundle import load_bundle
from planner.contact import Contact, Stance
from planner.optimizer import CentroidalOptimizer
from planner.robot import Robot

ROOT = Path(__file__).resolve().parents[1]
KINDS = ("new", "held", "com0", "vel0")


def along_surface(c: Contact, d: float, angle: float) -> Contact:
    """``c`` moved ``d`` [m] in its own plane, at ``angle`` [rad] from its frame's x axis."""
    r = c.rotation
    step = d * (np.cos(angle) * r[:, 0] + np.sin(angle) * r[:, 1])
    return Contact(c.effector, c.position + step, c.rpy, c.surface, c.mu)


def perturbed(row: dict, delta: float, dvel: float, rng: np.random.Generator) -> dict:
    """The row's problem (stance, move, com0 [m], com_vel0 [m/s]) and one perturbed copy per
    ``KINDS`` entry (``new`` only where the move makes a contact, ``held`` where one is held)."""
    stance, (eff, new), com0, vel0 = row_problem(row)
    out = {"base": (stance, (eff, new), com0, vel0)}
    if new is not None:
        out["new"] = (
            stance,
            (eff, along_surface(new, delta, rng.uniform(0, 2 * np.pi))),
            com0,
            vel0,
        )
    held = [c for c in stance.contacts if c.effector != eff]
    if held:
        pick = held[int(rng.integers(len(held)))]
        moved = along_surface(pick, delta, rng.uniform(0, 2 * np.pi))
        st = Stance(tuple(moved if c is pick else c for c in stance.contacts))
        out["held"] = (st, (eff, new), com0, vel0)
    d3 = rng.normal(size=3)
    out["com0"] = (stance, (eff, new), com0 + delta * d3 / np.linalg.norm(d3), vel0)
    dh = np.r_[rng.normal(size=2), 0.0]
    out["vel0"] = (stance, (eff, new), com0, vel0 + dvel * dh / np.linalg.norm(dh))
    return out


def _stats(v: list[float]) -> dict:
    a = np.asarray(v, dtype=float)
    ok = a[np.isfinite(a)]
    if not len(ok):
        return {"n": len(a), "failed": float(len(a) > 0)}
    return {
        "n": len(a),
        "median": float(np.median(ok)),
        "p90": float(np.percentile(ok, 90)),
        "mean": float(ok.mean()),
        "failed": float(1 - len(ok) / len(a)),
    }


def sensitivity(
    rows: list[dict],
    delta: float,
    dvel: float,
    seed: int = 0,
    opt: CentroidalOptimizer | None = None,
) -> dict:
    """Per ``KINDS`` entry, the change of the final velocity [mm/s] under its perturbation, and
    ``repro``: the unperturbed re-solve against the stored label [mm/s]. ``opt``: the default
    optimizer if None (pass one to reuse its builds across calls)."""
    opt = opt or CentroidalOptimizer(Robot())
    rng = np.random.default_rng(seed)
    changes: dict[str, list[float]] = {k: [] for k in ("repro", *KINDS)}
    for row in rows:
        probs = perturbed(row, delta, dvel, rng)
        base = opt.solve_transition(*probs.pop("base"))
        if not base.feasible:  # counted: the stored label is not reproduced
            changes["repro"].append(np.nan)
            continue
        vb = np.asarray(base.com_vel)
        changes["repro"].append(1e3 * float(np.abs(vb - row["com_vel_world"]).mean()))
        for kind, prob in probs.items():
            res = opt.solve_transition(*prob)
            d = 1e3 * float(np.abs(np.asarray(res.com_vel) - vb).mean()) if res.feasible else np.nan
            changes[kind].append(d)
    return {k: _stats(v) for k, v in changes.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(ROOT / "datasets" / "v4-heldout"))
    ap.add_argument("--categories", default="2,9")
    ap.add_argument("--rows", type=int, default=40, help="rows per group and category")
    ap.add_argument("--delta", type=float, default=0.005, help="position perturbation [m]")
    ap.add_argument("--dvel", type=float, default=0.02, help="velocity perturbation [m/s]")
    ap.add_argument("--model", default="default", help="whose validation scenes (models.resolve)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    bundle = load_bundle(resolve_model(args.model))
    opt = CentroidalOptimizer(Robot())
    out = {}
    for k in [int(c) for c in args.categories.split(",") if c]:
        val = set(bundle.meta["categories"][str(k)]["split"]["val_scenes"])
        table = pq.read_table(shard_files(args.data, k)).to_pylist()
        rows = [r for r in table if r["feasible"] and r["scene_seed"] in val]
        speed = np.array([np.linalg.norm(r["com_vel_world"]) for r in rows])
        rng = np.random.default_rng(args.seed)
        out[k] = {}
        for group, idx in (("moving", speed >= MOVING), ("rest", speed < MOVING)):
            pool = np.flatnonzero(idx)
            pick = rng.choice(pool, size=min(args.rows, len(pool)), replace=False)
            res = out[k][group] = sensitivity(
                [rows[i] for i in pick], args.delta, args.dvel, opt=opt
            )
            cells = "; ".join(
                f"{kind} {s['median']:.1f} / {s['p90']:.1f} / {s['mean']:.1f}"
                + (f" ({s['failed']:.0%} failed)" if s["failed"] else "")
                for kind, s in res.items()
                if "median" in s
            )
            print(
                f"cat {k} {group} ({len(pick)} rows): median / p90 / mean mm/s: {cells}", flush=True
            )
    print(
        json.dumps(
            {"data": args.data, "delta_m": args.delta, "dvel_m_s": args.dvel, "categories": out}
        )
    )


if __name__ == "__main__":
    main()
