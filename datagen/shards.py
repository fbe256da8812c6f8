"""A dataset version on disk: Hive-style Parquet shards per category plus a manifest
(datagen.layout says where each file is).

Shards are written to a temporary file and renamed, so a stopped run never leaves a partial
shard. Each shard records the range of work units it holds, which is what resuming relies on;
the manifest is a summary rebuilt from the shards under the version lock, in the same hold as
the rename (several categories may be generated at once into one version), so that a reader
holding the lock never sees a shard the manifest does not list. A run killed between the rename
and the manifest leaves a stale manifest, which the next run rebuilds
(:meth:`DatasetVersion.recover`).
"""

from __future__ import annotations

import fcntl
import json
from collections.abc import Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import pyarrow.parquet as pq

from datagen import blas, layout
from datagen.errors import ConfigMismatchError, DatasetError
from datagen.lock import writer_lock
from datagen.schema import (
    DATASET_SCHEMA,
    read_metadata,
    rows_to_table,
    shard_metadata,
    with_labels_sha256,
)
from datagen.validate import validate_values
from datagen.verify import sha256, verify_category
from planner.atomic import atomic_path, write_text


@dataclass(frozen=True)
class ShardInfo:
    path: Path
    category: int
    rows: int
    feasible: int
    units: tuple[int, int]
    source: int  # the category whose run wrote it (itself, or a run keeping steering rows)
    faults: tuple = ()  # its units' faults (datagen.faults.UnitFault as JSON)
    labels_sha256: str | None = None  # datagen.schema.labels_sha256 (v4 on)
    blas_kernel: str | None = None  # the BLAS kernels of its rows (datagen.blas.kernel)


def flatten(d: Mapping, prefix: str = "") -> dict[str, object]:
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, Mapping):
            out.update(flatten(v, key + "."))
        else:
            out[key] = v
    return out


#: Generator-config keys that do not bind a version: how a verdict is reached (the momentum
#: certificate, compiled solvers: the same rows bit for bit, docs/optimizer.md,
#: tests/test_compiled.py) and which class reads the walk's parameters (v4's shards name its
#: earlier module), not which rows are written. Each shard records the value it was written with.
NON_BINDING = ("optimizer.momentum_certificate", "optimizer.jit", "datagen._target_")


def config_differences(old: Mapping, new: Mapping) -> dict[str, tuple[object, object]]:
    """Flattened keys whose values differ between two generator configs (``NON_BINDING``
    keys excepted)."""
    a, b = flatten(old), flatten(new)
    keys = sorted((set(a) | set(b)) - set(NON_BINDING))
    return {k: (a.get(k), b.get(k)) for k in keys if a.get(k) != b.get(k)}


class DatasetVersion:
    """One version folder of a dataset.

    Args:
        root: the datasets folder (``out_dir``).
        version: version name, e.g. ``v4``.
    """

    def __init__(self, root: str | Path, version: str):
        self.root = Path(root)
        self.version = version
        self.dir = self.root / version
        self.manifest_path = self.dir / layout.MANIFEST

    def category_dir(self, category: int) -> Path:
        """The folder a run writes ``category``'s shards to."""
        return layout.category_dir(self.dir, category)

    @contextmanager
    def lock(self):
        self.dir.mkdir(parents=True, exist_ok=True)
        with open(self.dir / ".lock", "w") as f:
            fcntl.flock(f, fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(f, fcntl.LOCK_UN)

    # -- reading --------------------------------------------------------------------------------
    def shards(self, category: int, *, current: bool = False) -> list[ShardInfo]:
        """Complete shards of a category, in order; a corrupt shard raises naming the file.

        Args:
            current: verify the category as every reader of the rows does
                (:func:`datagen.verify.verify_category`: the current format, valid values, the
                manifest's sha256 and rows); the resume path and the manifest's rebuild count
                shards without it (the config check already refuses another generator config).
        """
        if current:
            verify_category(self.dir, category)
        out = []
        for path in layout.shard_files(self.dir, category):
            try:
                f = pq.ParquetFile(path)
                meta = read_metadata(f.schema_arrow)
                feas = pq.read_table(path, columns=["feasible"]).column(0)
            except Exception as exc:  # report which file is broken
                raise DatasetError(f"{path}: unreadable shard ({exc})") from exc
            out.append(
                ShardInfo(
                    path,
                    category,
                    f.metadata.num_rows,
                    int(sum(feas.to_pylist())),
                    meta["units"],
                    meta["source"],
                    tuple(meta["faults"]),
                    meta["labels_sha256"],
                    meta["blas_kernel"],
                )
            )
        return out

    def categories(self) -> list[int]:
        return layout.categories(self.dir)

    def stored_config(self) -> dict | None:
        """The generator config this version is bound to (None for a new version)."""
        if self.manifest_path.exists():
            return json.loads(self.manifest_path.read_text())["config"]
        for path in layout.shard_files(self.dir):
            return read_metadata(pq.ParquetFile(path).schema_arrow)["config"]
        return None

    def check_config(self, config: Mapping) -> None:
        """Refuse a run whose generator config differs from the version's."""
        stored = self.stored_config()
        if stored is None:
            return
        diff = config_differences(stored, json.loads(json.dumps(config)))
        if diff:
            raise ConfigMismatchError(str(self.dir), diff)

    # -- writing --------------------------------------------------------------------------------
    def write_shard(
        self,
        category: int,
        rows: Sequence[Mapping],
        *,
        input_size: int,
        feature_names: Sequence[str],
        config: Mapping,
        units: tuple[int, int],
        source: int | None = None,
        faults: Sequence[Mapping] = (),
        blas_kernel: str | None = None,
    ) -> Path:
        """Atomically write the next shard of ``category`` and refresh the manifest.

        ``blas_kernel``: the BLAS kernels its rows were computed with (the work units' own,
        which may run elsewhere); this process's (:func:`datagen.blas.kernel`) if not given.

        The shard number is chosen under the version lock, so runs of other categories that add
        their steering rows here (``source``) never race the category's own run for a name.

        Raises:
            ShardError: a row holds a non-finite input or feasible label
                (:func:`datagen.validate.validate_values`); nothing is written.
        """
        d = self.category_dir(category)
        d.mkdir(parents=True, exist_ok=True)
        meta = shard_metadata(
            category=category,
            version=self.version,
            feature_names=feature_names,
            config=config,
            units=units,
            source=source,
            faults=faults,
            blas_kernel=blas_kernel or blas.kernel(),
        )
        table = with_labels_sha256(rows_to_table(rows, input_size, meta))
        with self.lock():
            taken = [int(p.stem.split("-")[1]) for p in d.glob("part-*.parquet")]
            path = d / f"part-{max(taken, default=-1) + 1:05d}.parquet"
            validate_values(table, path)
            with atomic_path(path) as tmp:
                pq.write_table(table, tmp, compression="zstd")
            self._rebuild_manifest(config)
        return path

    def drop_unfinished_side_shards(self, source: int, from_unit: int) -> list[Path]:
        """Delete the steering-row shards that ``source``'s run wrote into other categories for
        units >= ``from_unit``: a run stopped before its own shard of those units landed, and
        resuming redoes them."""
        gone = []
        with self.lock():
            for k in self.categories():
                if k == source:
                    continue
                for s in self.shards(k):
                    if s.source == source and s.units[0] >= from_unit:
                        s.path.unlink()
                        gone.append(s.path)
            if gone:
                self._rebuild_manifest()
        return gone

    def write_manifest(self, config: Mapping | None = None) -> dict:
        """Rebuild the manifest from the shards on disk (under the version lock)."""
        with self.lock():
            return self._rebuild_manifest(config)

    def _rebuild_manifest(self, config: Mapping | None = None) -> dict:
        """:meth:`write_manifest`, for a caller holding the version lock."""
        cats = {}
        total = 0
        for k in self.categories():
            shards = self.shards(k)
            rows = sum(s.rows for s in shards)
            feas = sum(s.feasible for s in shards)
            total += rows
            cats[str(k)] = {
                "rows": rows,
                "rows_from_other_runs": sum(s.rows for s in shards if s.source != k),
                "feasible_fraction": feas / rows if rows else None,
                "shards": [
                    {
                        "file": str(s.path.relative_to(self.dir)),
                        "rows": s.rows,
                        "feasible": s.feasible,
                        "units": list(s.units),
                        "source_category": s.source,
                        "sha256": sha256(s.path),
                        **({"labels_sha256": s.labels_sha256} if s.labels_sha256 else {}),
                        **({"faults": list(s.faults)} if s.faults else {}),
                        **({"blas_kernel": s.blas_kernel} if s.blas_kernel else {}),
                    }
                    for s in shards
                ],
            }
        config = config if config is not None else self.stored_config()
        manifest = {
            "schema": DATASET_SCHEMA,
            "version": self.version,
            "rows": total,
            "categories": cats,
            "config": config,
        }
        split_rows: dict[str, int] = {}
        for entry in (e for c in cats.values() for e in c["shards"]):
            if (split := layout.split_of(entry["file"])) is not None:
                split_rows[split] = split_rows.get(split, 0) + entry["rows"]
        if split_rows:  # held-out rows: the rows of each split folder
            order = sorted(split_rows, key=layout.split_rank)
            manifest["splits"] = {k: {"rows": split_rows[k]} for k in order}
        write_text(self.manifest_path, json.dumps(manifest, indent=1, sort_keys=False))
        return manifest

    def writer(self, category: int):
        """The category's writer lock for a run (:func:`datagen.lock.writer_lock`): a second
        concurrent run of the same category and version fails at once, naming the lock, instead
        of racing for shard numbers; a lock left by a killed run is taken over."""
        lock = self.dir / f".writer-category={category}.lock"  # beside the DVC-tracked folder
        return writer_lock(lock, category, self.version)

    def recover(self) -> list[str]:
        """Undo what a killed run left (call under :meth:`writer`): its temporary files, in any
        category (a live writer's exist only while it holds the version lock), and a manifest
        that does not list exactly the shards on disk. Returns what was done."""
        done = []
        with self.lock():
            for pattern in layout.TEMPORARY_GLOBS:
                for p in self.dir.glob(pattern):
                    p.unlink()
                    done.append(f"removed {p.relative_to(self.dir)}")
            if self._manifest_is_stale():
                self._rebuild_manifest()
                done.append(f"rebuilt {layout.MANIFEST}, which did not list the shards on disk")
        return done

    def _manifest_is_stale(self) -> bool:
        on_disk = {str(p.relative_to(self.dir)) for p in layout.shard_files(self.dir)}
        if not self.manifest_path.exists():
            return bool(on_disk)
        manifest = json.loads(self.manifest_path.read_text())
        listed = {s["file"] for c in manifest["categories"].values() for s in c["shards"]}
        return listed != on_disk
