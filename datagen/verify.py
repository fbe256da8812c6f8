"""A dataset version checked against its manifest, and compared with another row for row.

The manifest (``_manifest.json``) lists every shard with its row count and sha256.
:func:`verify_version` (what ``python datagen/stats.py --verify`` runs) names every file that
disagrees: a shard that is missing, truncated or altered (sha256, row count), unreadable or
invalid (:func:`datagen.validate.validate_shard`), a shard file the manifest does not list (an
extra one), and a temporary file a stopped run left. :func:`verify_category` is the loaders'
check of one category.

The row key (:func:`keyed_rows`) is ``(category, source category, unit, index)``: the folder a
row is in, the category whose run produced it (``dyncontact.source_category``), its work unit,
and its place among the rows that unit left in that folder, in shard order. A unit is a function
of its seed, so two builds of one version with the same seed have the same keys and rows,
however often they were stopped and resumed.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterator
from pathlib import Path

import pyarrow.parquet as pq

from datagen.errors import DatasetError, ShardError, VerifyError
from datagen.layout import MANIFEST, TEMPORARY_GLOBS, category_of, shard_files
from datagen.schema import DATASET_SCHEMA, read_metadata
from datagen.validate import validate_shard


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def read_manifest(version_dir: Path) -> dict:
    """The manifest of a version folder.

    Raises:
        VerifyError: it is missing, unreadable, or of another dataset schema.
    """
    path = Path(version_dir) / MANIFEST
    try:
        manifest = json.loads(path.read_text())
    except FileNotFoundError:
        raise VerifyError(version_dir, [(MANIFEST, "missing")]) from None
    except (OSError, ValueError) as exc:
        raise VerifyError(version_dir, [(MANIFEST, f"unreadable ({exc})")]) from None
    if manifest.get("schema") != DATASET_SCHEMA:
        why = f"schema {manifest.get('schema')!r}, expected {DATASET_SCHEMA!r}"
        raise VerifyError(version_dir, [(MANIFEST, why)])
    return manifest


def listed_shards(manifest: dict) -> dict[str, tuple[int, dict]]:
    """``file -> (category, entry)`` of every shard the manifest lists."""
    return {
        s["file"]: (int(k), s) for k, cat in manifest["categories"].items() for s in cat["shards"]
    }


def shard_problems(
    version_dir: Path, file: str, category: int, entry: dict | None, content: bool = True
) -> list[str]:
    """What is wrong with one shard file against its manifest entry (None: not listed), and
    with ``content`` what :func:`datagen.validate.validate_shard` finds."""
    path = Path(version_dir) / file
    if entry is None:
        return ["not in the manifest (an extra shard)"]
    if not path.exists():
        return ["listed in the manifest but missing"]
    out = []
    digest = sha256(path)
    if digest != entry["sha256"]:
        out.append(
            f"sha256 {digest[:12]}... differs from the manifest's {entry['sha256'][:12]}... "
            "(truncated or altered)"
        )
    try:
        if content:
            validate_shard(path, category)
        rows = pq.ParquetFile(path).metadata.num_rows
        if rows != entry["rows"]:
            out.append(f"{rows} rows, the manifest says {entry['rows']}")
    except DatasetError as exc:
        out.append(str(exc).removeprefix(f"{path}: "))
    return out


def verify_version(version_dir: Path | str) -> list[tuple[str, str]]:
    """Every file of a version that disagrees with its manifest, as ``(file, why)``; empty when
    the version is sound (see the module doc)."""
    d = Path(version_dir)
    on_disk = {str(p.relative_to(d)) for p in shard_files(d)}
    if not on_disk and not (d / MANIFEST).exists():
        return []  # a version without a shard yet: nothing to disagree
    try:
        manifest = read_manifest(d)
    except VerifyError as exc:
        return exc.problems
    listed = listed_shards(manifest)
    problems = []
    for file in sorted(on_disk | set(listed)):
        category = listed[file][0] if file in listed else category_of(file)
        entry = listed[file][1] if file in listed else None
        problems += [(file, why) for why in shard_problems(d, file, category, entry)]
    for pattern in TEMPORARY_GLOBS:
        problems += [
            (str(p.relative_to(d)), "temporary file of a stopped run") for p in d.glob(pattern)
        ]
    total = sum(e["rows"] for _, e in listed.values())
    if manifest.get("rows") != total:
        problems.append((MANIFEST, f"rows {manifest.get('rows')}, its shards hold {total}"))
    return problems


def verify_category(version_dir: Path | str, category: int) -> list[Path]:
    """The loaders' check: every shard of ``category`` is valid and agrees with the manifest.

    Returns:
        The category's shard files, in order.

    Raises:
        ShardError: a shard is unreadable or invalid (names it, the field and the value).
        VerifyError: the manifest is missing, or a shard is missing from it, extra, truncated
            or altered (names every such file).
    """
    d = Path(version_dir)
    files = shard_files(d, category)
    for path in files:
        validate_shard(path, category)
    listed = {f: e for f, (k, e) in listed_shards(read_manifest(d)).items() if k == category}
    names = {str(p.relative_to(d)) for p in files} | set(listed)
    problems = [
        (f, why)
        for f in sorted(names)
        for why in shard_problems(d, f, category, listed.get(f), content=False)
    ]
    if problems:
        raise VerifyError(d, problems)
    return files


def keyed_rows(version_dir: Path | str, drop=("solve_ms",)) -> dict[tuple, dict]:
    """Every row of a version by its row key (module doc), without the ``drop`` columns (the
    solve time is the one column that differs between two builds)."""
    out: dict[tuple, dict] = {}
    count: dict[tuple, int] = {}  # rows seen so far per (category, source, unit)
    for meta, rows in _shard_rows(Path(version_dir), drop):
        for row in rows:
            prefix = (meta["category"], meta["source"], row["unit"])
            count[prefix] = count.get(prefix, -1) + 1
            out[(*prefix, count[prefix])] = row
    return out


def _shard_rows(d: Path, drop) -> Iterator[tuple[dict, list[dict]]]:
    for path in shard_files(d):
        try:
            t = pq.read_table(path)
        except Exception as exc:
            raise ShardError(path, "file", f"unreadable ({exc})", "a Parquet shard") from None
        meta = read_metadata(t.schema)
        yield meta, t.drop([c for c in drop if c in t.column_names]).to_pylist()
