"""``python datagen/sample.py datasets/v3 /tmp/v3-sample --rows 300``: a small real subset.

Takes whole scenes (in unit order) of every category until ``--rows`` rows, so that a split by
scene still works on the sample, and writes them with the original schema and metadata, and a
manifest of its own (which the loaders verify).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from datagen.shards import DatasetVersion


def sample(src: str | Path, dst: str | Path, rows: int) -> dict[int, int]:
    src, dst = Path(src), Path(dst)
    store = DatasetVersion(src.parent, src.name)
    out = {}
    for k in store.categories():
        shards = store.shards(k, current=True)
        if not shards:
            continue
        t = pq.read_table(store.category_dir(k))
        meta = pq.ParquetFile(shards[0].path).schema_arrow.metadata
        keep, n = [], 0
        for seed in dict.fromkeys(t.column("scene_seed").to_pylist()):  # first-seen order
            if n >= rows:
                break
            keep.append(seed)
            n += int(pc.sum(pc.equal(t.column("scene_seed"), seed)).as_py())
        sub = t.filter(pc.is_in(t.column("scene_seed"), value_set=pa.array(keep, pa.int64())))
        d = dst / f"category={k}"
        d.mkdir(parents=True, exist_ok=True)
        pq.write_table(
            sub.replace_schema_metadata(meta), d / "part-00000.parquet", compression="zstd"
        )
        out[k] = sub.num_rows
    DatasetVersion(dst.parent, dst.name).write_manifest(store.stored_config())
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("src")
    ap.add_argument("dst")
    ap.add_argument("--rows", type=int, default=300)
    args = ap.parse_args(argv)
    for k, n in sample(args.src, args.dst, args.rows).items():
        print(f"category {k}: {n} rows")
    return 0


if __name__ == "__main__":
    sys.exit(main())
