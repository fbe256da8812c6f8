"""``python datagen/heldout.py datasets/v4 datasets/v4-heldout``: v4's validation and test rows.

Keeps, shard by shard, the rows of the scenes that :func:`datagen.split.scene_parts` puts on the
validation or test side, one folder per split (``split=val``, ``split=test``: datagen.layout),
with each shard's metadata; ``x`` is stored as a variable-length list (the same values) so that
every category's rows share one schema and load as one table. It writes a manifest of its own
(which the loaders verify) and ``_heldout.json`` (the source version, its manifest's sha256, the
split). The reports then run on a fresh clone that has these rows in git and not the training
rows. The fractions and the split seed default to conf/train/default.yaml's, so the rows are
those a training run holds out.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pyarrow.parquet as pq

from datagen import layout
from datagen.errors import DatasetError
from datagen.schema import with_labels_sha256, with_shared_x
from datagen.shards import DatasetVersion
from datagen.split import PARTS, scene_parts
from datagen.verify import sha256
from planner.atomic import atomic_path, write_text
from planner.conf import defaults


def train_split() -> tuple[tuple[float, ...], int]:
    """The split fractions and seed of conf/train/default.yaml."""
    train = defaults("train/default.yaml")
    return tuple(float(f) for f in train["split"]), int(train["split_seed"])


def export_heldout(src: str | Path, dst: str | Path, fractions=None, seed=None) -> dict[int, int]:
    """Write the validation and test rows of version ``src`` to ``dst``; rows per category.

    Raises:
        DatasetError: ``src`` has no manifest or a shard that disagrees with it (named).
    """
    src, dst = Path(src), Path(dst)
    f0, s0 = train_split()
    fractions, seed = tuple(fractions or f0), s0 if seed is None else int(seed)
    store = DatasetVersion(src.parent, src.name)
    if not store.manifest_path.exists():
        raise DatasetError(f"{src}: no {layout.MANIFEST} (build the version first: make data)")
    out = DatasetVersion(dst.parent, dst.name)
    for old in layout.shard_files(out.dir):  # a previous export's shards
        old.unlink()
    rows = {}
    for k in store.categories():
        rows[k] = 0
        for shard in store.shards(k, current=True):
            t = pq.read_table(shard.path)
            parts = scene_parts(t.column("scene_seed").to_numpy(), fractions, seed)
            for split in layout.SPLITS:
                keep = t.filter(parts == PARTS.index(split))
                if keep.num_rows == 0:
                    continue
                keep = keep.replace_schema_metadata(t.schema.metadata)
                keep = with_labels_sha256(with_shared_x(keep))
                path = layout.category_dir(out.dir, k, split) / shard.path.name
                with atomic_path(path) as tmp:
                    pq.write_table(keep, tmp, compression="zstd")
                rows[k] += keep.num_rows
    out.write_manifest(store.stored_config())
    info = {
        "source": src.name,
        "source_manifest_sha256": sha256(store.manifest_path),
        "split": {"fractions": list(fractions), "seed": seed, "parts": list(layout.SPLITS)},
        "rows": {str(k): n for k, n in rows.items()},
    }
    write_text(out.dir / layout.HELDOUT_INFO, json.dumps(info, indent=1) + "\n")
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("src", help="the full version, e.g. datasets/v4")
    ap.add_argument("dst", help="where its held-out rows go, e.g. datasets/v4-heldout")
    ap.add_argument("--fractions", type=float, nargs=3, default=None, help="train val test")
    ap.add_argument("--split-seed", type=int, default=None)
    args = ap.parse_args(argv)
    try:
        rows = export_heldout(args.src, args.dst, args.fractions, args.split_seed)
    except DatasetError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    for k, n in rows.items():
        print(f"category {k}: {n} held-out rows")
    return 0


if __name__ == "__main__":
    sys.exit(main())
