"""Where the files of a dataset version are: Parquet shards in Hive-style folders, metadata
whose names start with ``_``.

A version holds ``category=<k>/part-<nnnnn>.parquet``; held-out rows sit one folder per split
above that, ``split=<val|test>/category=<k>/part-<nnnnn>.parquet``, so that each row carries
its split. Beside the shards are ``_manifest.json`` (and, for held-out rows, ``_heldout.json``).
pyarrow, pandas and Spark skip files whose names start with ``_`` or ``.`` (the writers' locks
and temporary files), so ``pyarrow.dataset.dataset(<version>, partitioning="hive")`` reads every
row, with ``category`` (and ``split``) as columns.
"""

from __future__ import annotations

from pathlib import Path

MANIFEST = "_manifest.json"
HELDOUT_INFO = "_heldout.json"
#: the held-out parts of the split (datagen.split.PARTS), one folder each, in reading order
SPLITS = ("val", "test")
#: temporary files of a write in progress (planner.atomic): none is left once a run has ended
TEMPORARY_GLOBS = (
    "category=*/.part-*.tmp",
    "split=*/category=*/.part-*.tmp",
    f".{MANIFEST}.*.tmp",
    f".{HELDOUT_INFO}.*.tmp",
)
_SHARD_GLOBS = ("category=*/part-*.parquet", "split=*/category=*/part-*.parquet")


def category_dir(base: Path | str, category: int, split: str | None = None) -> Path:
    """The folder of ``category``'s shards in a version (or in its ``split``)."""
    base = Path(base) if split is None else Path(base) / f"split={split}"
    return base / f"category={category}"


def _value(folder: str, key: str) -> str | None:
    name, _, value = folder.partition("=")
    return value if name == key else None


def category_of(file: Path | str) -> int:
    """The category of a shard file, from its ``category=<k>`` folder."""
    return int(_value(Path(file).parent.name, "category"))


def split_of(file: Path | str) -> str | None:
    """The split of a shard file, from its ``split=<name>`` folder (None outside one)."""
    return _value(Path(file).parent.parent.name, "split")


def split_rank(split: str | None) -> tuple[int, str]:
    """Sort key of a split: none first, then :data:`SPLITS` in order, then any other."""
    if split is None:
        return -1, ""
    return (SPLITS.index(split) if split in SPLITS else len(SPLITS)), split


def _order(path: Path) -> tuple:
    return category_of(path), split_rank(split_of(path)), path.name


def shard_files(version_dir: Path | str, category: int | None = None) -> list[Path]:
    """The shard files of a version, or of one ``category``: by category, then split (none
    first, then :data:`SPLITS`), then part number."""
    d = Path(version_dir)
    found = [p for pattern in _SHARD_GLOBS for p in d.glob(pattern)]
    if category is not None:
        found = [p for p in found if category_of(p) == category]
    return sorted(found, key=_order)


def categories(version_dir: Path | str) -> list[int]:
    """The categories that have a folder in the version (in any split)."""
    d = Path(version_dir)
    dirs = [*d.glob("category=*"), *d.glob("split=*/category=*")]
    return sorted({int(_value(p.name, "category")) for p in dirs if p.is_dir()})
