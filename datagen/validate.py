"""Validation of one shard's content, shared by the writer and every reader.

A shard is refused, naming the file, the field and the value, when it is not a Parquet file of
the current format (datagen.schema.require_current), belongs to another category, lacks a
column, has an input ``x`` of another size (or other feature names) than its category's, or
holds a non-finite input or label: ``x`` must be finite in every row, and ``objective``,
``com`` and ``com_vel`` finite in every feasible row (they are null in infeasible rows).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from datagen.errors import ShardError
from datagen.schema import SHARD_SCHEMA, arrow_schema, read_metadata, require_current
from planner.transitions import FEATURE_DIMS
from planner.transitions.categories import feature_names

#: every column of the current shard format (datagen.schema.arrow_schema)
COLUMNS = tuple(arrow_schema(1).names)
LABELS = ("objective", "com", "com_vel")
_EXPECTED = "a finite value in every feasible row (null in infeasible ones)"


def validate_shard(path: Path | str, category: int) -> dict:
    """Check a shard file of ``category`` completely; returns its metadata.

    Raises:
        ShardError: the first problem found (file, field, value and what was expected).
        DatasetError: a retired dataset format (:func:`datagen.schema.require_current`).
    """
    path = Path(path)
    try:
        f = pq.ParquetFile(path)
        schema = f.schema_arrow
    except Exception as exc:
        raise ShardError(path, "file", f"unreadable ({exc})", "a Parquet shard") from None
    meta = _metadata(path, schema)
    require_current(meta, path)
    if meta["category"] != category:
        raise ShardError(
            path, "dyncontact.category", meta["category"], f"{category} (its folder's)"
        )
    missing = [c for c in COLUMNS if c not in schema.names]
    if missing:
        raise ShardError(path, "columns", f"missing {missing}", f"all of {list(COLUMNS)}")
    x_type = schema.field("x").type
    shared = pa.types.is_list(x_type)  # held-out rows: datagen.schema.with_shared_x
    if not shared:
        _check_size(path, category, getattr(x_type, "list_size", None))
    if meta["feature_names"] != feature_names(category):
        raise ShardError(
            path, "dyncontact.feature_names", "not the category's", str(feature_names(category))
        )
    try:
        table = f.read(columns=["x", "feasible", *LABELS])
    except Exception as exc:
        raise ShardError(path, "file", f"unreadable ({exc})", "a Parquet shard") from None
    if shared and table.num_rows:
        sizes = sorted(set(pc.list_value_length(table.column("x")).to_pylist()), key=str)
        _check_size(path, category, sizes[0] if len(sizes) == 1 else sizes)
    validate_values(table, path)
    return meta


def _check_size(path: Path, category: int, size) -> None:
    """Refuse an input ``x`` of another size than the category's (of a variable-length ``x``:
    the sizes of its rows)."""
    if size != FEATURE_DIMS[category]:
        raise ShardError(
            path, "x", f"of size {size}", f"{FEATURE_DIMS[category]} for category {category}"
        )


def _metadata(path: Path, schema: pa.Schema) -> dict:
    found = (schema.metadata or {}).get(b"dyncontact.schema", b"").decode() or None
    if found != SHARD_SCHEMA:
        raise ShardError(path, "dyncontact.schema", repr(found), repr(SHARD_SCHEMA))
    try:
        return read_metadata(schema)
    except (KeyError, ValueError, TypeError, json.JSONDecodeError) as exc:
        raise ShardError(path, "metadata", f"malformed ({exc!r})", "shard_metadata()") from None


def validate_values(table: pa.Table, path: Path | str) -> None:
    """Refuse non-finite inputs, and missing or non-finite labels of feasible rows.

    Args:
        table: rows with at least ``x``, ``feasible`` and the label columns.
        path: the shard the rows are (to be) in, for the message.
    """
    feasible = table.column("feasible")
    if feasible.null_count:
        raise ShardError(path, "feasible", "null", "true or false in every row")
    feas = feasible.to_numpy(zero_copy_only=False).astype(bool)
    x_bad = _nonfinite_rows(table.column("x"))
    if x_bad.any():
        i = int(np.flatnonzero(x_bad)[0])
        raise ShardError(path, "x", f"non-finite in row {i}", "finite inputs in every row")
    for name in LABELS:
        col = table.column(name)
        null = col.is_null().to_numpy(zero_copy_only=False)
        bad = _nonfinite_rows(col) | (feas & null)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            value = "null" if null[i] else str(col[i].as_py())
            raise ShardError(
                path, name, f"{value} in row {i} (feasible={bool(feas[i])})", _EXPECTED
            )


def _nonfinite_rows(col: pa.ChunkedArray) -> np.ndarray:
    """Rows of a float or list-of-float column holding a NaN or inf (nulls are not)."""
    arr = col.combine_chunks()
    n = len(arr)
    if pa.types.is_list(arr.type) or pa.types.is_fixed_size_list(arr.type):
        values = pc.list_flatten(arr)
        parents = pc.list_parent_indices(arr).to_numpy()
    else:
        values, parents = arr, np.arange(n)
    ok = pc.fill_null(pc.is_finite(values), True).to_numpy(zero_copy_only=False)
    out = np.zeros(n, dtype=bool)
    out[parents[~ok]] = True
    return out
