"""The shard schema: columns and self-describing Parquet metadata.

The names of ``x``'s entries are :func:`planner.transitions.categories.feature_names`.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping, Sequence

import numpy as np
import pyarrow as pa

SHARD_SCHEMA = "dyncontact.shard/1"
DATASET_SCHEMA = "dyncontact.dataset/1"
#: the current dataset version and the command that gets it (named in the refusal of others)
CURRENT_VERSION = "v4"
REBUILD_COMMAND = "make data"


def arrow_schema(input_size: int) -> pa.Schema:
    """Arrow schema of one category's shards (``x`` has the category's input size)."""
    vec3 = pa.list_(pa.float64(), 3)
    pose6 = pa.list_(pa.float64(), 6)
    return pa.schema(
        [
            pa.field("x", pa.list_(pa.float32(), input_size), nullable=False),
            pa.field("feasible", pa.bool_(), nullable=False),
            pa.field("objective", pa.float64()),
            pa.field("com", vec3),
            pa.field("com_vel", vec3),
            # provenance: the world-frame problem the optimizer solved, and how it went
            pa.field("mirrored", pa.bool_()),
            pa.field("stance_effectors", pa.list_(pa.string())),
            pa.field("stance_world", pa.list_(pose6)),
            pa.field("move_effector", pa.string()),
            pa.field("new_pose_world", pose6),
            pa.field("com0_world", vec3),
            pa.field("com_vel0_world", vec3),
            pa.field("com_world", vec3),
            pa.field("com_vel_world", vec3),
            pa.field("scene_seed", pa.int64()),
            pa.field("unit", pa.int64()),
            pa.field("status", pa.string()),
            pa.field("iterations", pa.int32()),
            pa.field("solve_ms", pa.float32()),
        ]
    )


def shard_metadata(
    *,
    category: int,
    version: str,
    feature_names: Sequence[str],
    config: Mapping,
    units: tuple[int, int],
    source: int | None = None,
    faults: Sequence[Mapping] = (),
    blas_kernel: str | None = None,
) -> dict[bytes, bytes]:
    """Parquet key-value metadata: every shard says what it is and how it was made.

    ``source`` is the category whose run (and work units ``units``) produced the rows: the
    shard's own category, or another one whose steering solves landed here (keep_steering).
    ``faults`` are the units' faults (:class:`datagen.faults.UnitFault` as JSON), written only
    when there are some. ``blas_kernel`` is the BLAS kernels the rows were computed with
    (:func:`datagen.blas.kernel`): rows of other kernels differ in their last bits.
    """
    meta = {
        "dyncontact.schema": SHARD_SCHEMA,
        "dyncontact.category": str(category),
        "dyncontact.version": version,
        "dyncontact.feature_names": json.dumps(list(feature_names)),
        "dyncontact.generator_config": json.dumps(config, sort_keys=True),
        "dyncontact.units": json.dumps(list(units)),
        "dyncontact.source_category": str(category if source is None else source),
    }
    if faults:
        meta["dyncontact.faults"] = json.dumps(list(faults), sort_keys=True)
    if blas_kernel:
        meta["dyncontact.blas_kernel"] = blas_kernel
    return {k.encode(): v.encode() for k, v in meta.items()}


#: columns that differ between two builds of the same rows (timings): not in the labels' hash
UNHASHED_COLUMNS = ("solve_ms",)
LABELS_KEY = b"dyncontact.labels_sha256"


def labels_sha256(table: pa.Table) -> str:
    """sha256 of a shard's row values without its timings (:data:`UNHASHED_COLUMNS`).

    A rebuild of a version gives the same rows, labels included, but other solve times, so its
    files differ from the published ones; this hash, which the manifest records per shard, does
    not. It hashes the values (column names, then each column as JSON), not a file or buffer
    layout, so a table read back from Parquet or cut from a larger one hashes as its rows do.
    """
    h = hashlib.sha256()
    for name in table.column_names:
        if name not in UNHASHED_COLUMNS:
            h.update(json.dumps([name, table.column(name).to_pylist()]).encode())
    return h.hexdigest()


def with_labels_sha256(table: pa.Table) -> pa.Table:
    """``table`` with :func:`labels_sha256` of its rows in its metadata."""
    meta = {**(table.schema.metadata or {}), LABELS_KEY: labels_sha256(table).encode()}
    return table.replace_schema_metadata(meta)


def with_shared_x(table: pa.Table) -> pa.Table:
    """``table`` with ``x`` as a variable-length list of the same float32 values, the one type
    that the rows of every category share (a fixed-size list has the category's size in its
    type, so the categories of a version do not load as one table)."""
    i = table.schema.get_field_index("x")
    field = table.schema.field(i)
    if not pa.types.is_fixed_size_list(field.type):
        return table
    shared = pa.list_(field.type.value_field)
    out = table.set_column(i, field.with_type(shared), table.column(i).cast(shared))
    return out.replace_schema_metadata(table.schema.metadata)


def read_metadata(schema: pa.Schema) -> dict:
    """Decode :func:`shard_metadata` from a Parquet file's schema."""
    raw = {k.decode(): v.decode() for k, v in (schema.metadata or {}).items()}
    if raw.get("dyncontact.schema") != SHARD_SCHEMA:
        raise ValueError(f"not a dyncontact shard (schema {raw.get('dyncontact.schema')!r})")
    return {
        "category": int(raw["dyncontact.category"]),
        "version": raw["dyncontact.version"],
        "feature_names": json.loads(raw["dyncontact.feature_names"]),
        "config": json.loads(raw["dyncontact.generator_config"]),
        "units": tuple(json.loads(raw["dyncontact.units"])),
        # a shard that does not say holds its own category's rows
        "source": int(raw.get("dyncontact.source_category", raw["dyncontact.category"])),
        "faults": json.loads(raw.get("dyncontact.faults", "[]")),
        # None where the shard does not record them
        "labels_sha256": raw.get(LABELS_KEY.decode()),
        "blas_kernel": raw.get("dyncontact.blas_kernel"),
    }


def require_current(meta: Mapping, shard: object) -> None:
    """Refuse a shard of a retired dataset, naming the shard, its version, the current version
    and the command that gets it.

    A current shard records the optimizer's objective units in its generator config
    (``optimizer.objective_units``, always ``planner.optimizer.OBJECTIVE_UNITS``: other units,
    or none, are another objective than the optimizer's) and every parameter of the walk
    (conf/datagen/v4.yaml: dataset v3's walk has no moving starts nor held palms walk).

    Args:
        meta: :func:`read_metadata` of the shard.
        shard: the shard's path, for the message.
    """
    from datagen.errors import DatasetError
    from planner.conf import defaults
    from planner.optimizer import OBJECTIVE_UNITS

    config = meta.get("config") or {}
    units = (config.get("optimizer") or {}).get("objective_units")
    missing = sorted(set(defaults("datagen/v4.yaml")) - set(config.get("datagen") or {}))
    if units != OBJECTIVE_UNITS:
        why = f"optimizer objective_units {units!r}, current {OBJECTIVE_UNITS!r}"
    elif missing:
        why = f"its walk has no {', '.join(missing)}"
    else:
        return
    raise DatasetError(
        f"{shard}: dataset {meta.get('version')!r} is a retired format ({why}); the current "
        f"dataset is {CURRENT_VERSION}: get it with `{REBUILD_COMMAND}`"
    )


def rows_to_table(rows: Sequence[Mapping], input_size: int, meta: dict[bytes, bytes]) -> pa.Table:
    """Build a shard table from row dicts (keys = column names)."""
    schema = arrow_schema(input_size)
    cols = {}
    for field in schema:
        vals = [r.get(field.name) for r in rows]
        if field.name == "x":
            arr = np.asarray(vals, dtype=np.float32).reshape(len(rows), input_size)
            cols["x"] = pa.FixedSizeListArray.from_arrays(pa.array(arr.ravel()), input_size)
        else:
            vals = [v.tolist() if isinstance(v, np.ndarray) else v for v in vals]
            cols[field.name] = pa.array(vals, type=field.type)
    return pa.table(cols, schema=schema.with_metadata(meta))
