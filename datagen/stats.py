"""``python datagen/stats.py datasets/<version>``: per-category summary of a dataset version.

``python datagen/stats.py --verify datasets/<version>`` checks every shard against the manifest
(sha256, rows) and reads it (datagen.verify.verify_version); it names every bad file and exits
with status 1 when there is one.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq

from datagen.layout import MANIFEST
from datagen.shards import DatasetVersion
from datagen.verify import read_manifest, verify_version
from planner.tables import markdown


def summarize(version_dir: str | Path) -> list[dict]:
    """Per-category rows, feasible fraction, shards, solve time, mean objective and final CoM
    speed of the feasible rows, read from the shards."""
    p = Path(version_dir)
    store = DatasetVersion(p.parent, p.name)
    out = []
    for k in store.categories():
        shards = store.shards(k, current=True)
        if not shards:
            continue
        t = pq.read_table(
            [s.path for s in shards],
            columns=["feasible", "solve_ms", "iterations", "scene_seed", "objective", "com_vel"],
        )
        ms = t.column("solve_ms").to_numpy()
        feas = t.column("feasible").to_numpy(zero_copy_only=False).astype(bool)
        vels = [v for v, f in zip(t.column("com_vel").to_pylist(), feas, strict=True) if f]
        vel = np.array(vels or [[0.0] * 3])
        speed = np.linalg.norm(vel, axis=1)  # final CoM speed of the feasible rows [m/s]
        obj = t.column("objective").to_pandas().to_numpy(dtype=float, na_value=np.nan)[feas]
        out.append(
            {
                "category": k,
                "rows": int(t.num_rows),
                # steering rows that runs of other categories kept here (keep_steering)
                "from_other_runs": sum(s.rows for s in shards if s.source != k),
                "shards": len(shards),
                "feasible_fraction": float(np.mean(t.column("feasible").to_numpy())),
                "scenes": len(set(t.column("scene_seed").to_pylist())),
                "solve_ms_median": float(np.median(ms)),
                "solve_ms_p90": float(np.percentile(ms, 90)),
                "iterations_median": float(np.median(t.column("iterations").to_numpy())),
                "objective_mean": float(np.mean(obj)) if len(obj) else float("nan"),
                "final_speed_median": float(np.median(speed)),
                "final_speed_p90": float(np.percentile(speed, 90)),
            }
        )
    return out


#: the summary's columns: key, header, number format
COLUMNS = [
    ("category", "cat"),
    ("rows", "rows"),
    ("from_other_runs", "others"),
    ("shards", "shards"),
    ("feasible_fraction", "feasible", ".1%"),
    ("scenes", "scenes"),
    ("solve_ms_median", "ms/solve", ".1f"),
    ("solve_ms_p90", "p90 ms", ".1f"),
    ("iterations_median", "iters", ".0f"),
    ("objective_mean", "mean obj", ".2f"),
    ("final_speed_median", "spd med", ".3f"),
    ("final_speed_p90", "spd p90", ".3f"),
]


def format_table(rows: list[dict]) -> str:
    """The per-category summary as a Markdown table, a legend and the total below it."""
    total = sum(r["rows"] for r in rows)
    return (
        markdown(rows, COLUMNS)
        + "\n(mean obj: the feasible rows' objective; spd med, p90: their final CoM speed [m/s])"
        + f"\ntotal {total} rows in {len(rows)} categories"
    )


def verify(version_dir: str | Path) -> int:
    """Print what :func:`datagen.verify.verify_version` finds; 0 when nothing, else 1."""
    problems = verify_version(version_dir)
    for file, why in problems:
        print(f"BAD {Path(version_dir) / file}: {why}", file=sys.stderr)
    if problems:
        bad = len({f for f, _ in problems})
        print(f"{version_dir}: {bad} bad file(s); see datasets/README.md", file=sys.stderr)
        return 1
    if not (Path(version_dir) / MANIFEST).exists():
        print(f"{version_dir}: no shards yet")
        return 0
    m = read_manifest(Path(version_dir))
    shards = sum(len(c["shards"]) for c in m["categories"].values())
    print(
        f"{version_dir}: {shards} shards in {len(m['categories'])} categories, {m['rows']} rows: "
        f"every shard readable, valid and as in {MANIFEST} (sha256, rows)"
    )
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("version_dir", help="a dataset version folder, e.g. datasets/v4")
    ap.add_argument("--verify", action="store_true", help="check the shards against the manifest")
    args = ap.parse_args(argv)
    if not Path(args.version_dir).is_dir():
        print(f"error: {args.version_dir} is not a dataset version folder", file=sys.stderr)
        return 2
    if args.verify:
        return verify(args.version_dir)
    print(format_table(summarize(args.version_dir)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
