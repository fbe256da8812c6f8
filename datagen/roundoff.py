"""A rebuild on other BLAS kernels against the committed build: the same rows within round-off.

Where the pinned kernels cannot run (a CPU without AVX-512, another architecture: datagen.blas),
a rebuild gives every row of the committed build with other last bits, so no shard's
``labels_sha256`` matches. What can still be checked is what the committed files say: every
shard's rows and feasible count (the manifest) and, where the values themselves are committed,
the held-out rows (``datasets/<version>-heldout``, the validation and test scenes), column by
column: integers, strings and verdicts equal, floating-point values within :data:`RTOL` /
:data:`ATOL`. Measured between the SkylakeX and Haswell kernels on 192 held-out rows: 1.1e-16 in
the features, 1.1e-14 relative in the objective, 6e-16 in CoM and velocity (datasets/README.md).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from datagen import layout
from datagen.split import PARTS, scene_parts
from datagen.verify import listed_shards

#: tolerances of the floating-point columns, far above round-off and far below a label's meaning
RTOL, ATOL = 1e-9, 1e-12
#: columns a rebuild need not repeat: timings, and the solver's own counters
FREE = ("solve_ms", "iterations", "status")


def shard_counts(manifest: dict) -> dict[str, tuple[int, int]]:
    """``{file: (rows, feasible)}`` of every shard a manifest lists."""
    return {f: (e["rows"], e["feasible"]) for f, (_, e) in listed_shards(manifest).items()}


def _floats(col: pa.ChunkedArray) -> np.ndarray | None:
    """A float column as one array (lists stacked; nulls as NaN), None if it is not floats."""
    t = col.type
    inner = t.value_type if pa.types.is_list(t) or pa.types.is_fixed_size_list(t) else t
    if not pa.types.is_floating(inner):
        return None
    values = [np.nan if v is None else v for v in col.to_pylist()]
    if inner is not t:
        width = max((len(v) for v in values if isinstance(v, list)), default=0)
        values = [v if isinstance(v, list) else [np.nan] * width for v in values]
    return np.asarray(values, dtype=float)


def table_problems(new: pa.Table, old: pa.Table, name: str) -> list[str]:
    """Where ``new`` differs from ``old`` by more than round-off, one line per column."""
    if new.num_rows != old.num_rows:
        return [f"{name}: {new.num_rows} held-out rows != committed {old.num_rows}"]
    out = []
    for c in old.column_names:
        if c in FREE:
            continue
        if c not in new.column_names:
            out.append(f"{name}: column {c} missing")
            continue
        a, b = _floats(new.column(c)), _floats(old.column(c))
        if a is None or b is None:
            if new.column(c).to_pylist() != old.column(c).to_pylist():
                out.append(f"{name}: column {c} differs")
        elif a.shape != b.shape or not np.allclose(a, b, rtol=RTOL, atol=ATOL, equal_nan=True):
            worst = np.nanmax(np.abs(a - b)) if a.shape == b.shape else "shape"
            out.append(f"{name}: column {c} beyond round-off (largest difference {worst})")
    return out


def roundoff_problems(version_dir: Path, committed: dict, heldout_dir: Path) -> tuple[list, int]:
    """Problems of a rebuild against the committed build at round-off, and held-out rows compared.

    Args:
        version_dir: the rebuilt version (its manifest rebuilt from its shards).
        committed: the manifest committed in git.
        heldout_dir: the committed held-out rows of that version (with ``_heldout.json``).
    """
    current = json.loads((version_dir / layout.MANIFEST).read_text())
    a, b = shard_counts(current), shard_counts(committed)
    problems = [
        f"{f}: rows, feasible {a.get(f)} != committed {b[f]}" for f in sorted(b) if a.get(f) != b[f]
    ]
    problems += [f"{f}: not in the committed manifest" for f in sorted(set(a) - set(b))]
    info_path = heldout_dir / layout.HELDOUT_INFO
    if not info_path.exists():
        why = f"no {layout.HELDOUT_INFO} (no committed rows to compare)"
        return [*problems, f"{heldout_dir}: {why}"], 0
    split = json.loads(info_path.read_text())["split"]
    compared = 0
    for path in layout.shard_files(heldout_dir):
        name = str(path.relative_to(heldout_dir))
        src = layout.category_dir(version_dir, layout.category_of(path)) / path.name
        if not src.exists():
            problems.append(f"{name}: the rebuild has no such shard")
            continue
        t = pq.read_table(src)
        parts = scene_parts(t.column("scene_seed").to_numpy(), split["fractions"], split["seed"])
        old = pq.read_table(path)
        new = t.filter(parts == PARTS.index(layout.split_of(path)))
        problems += table_problems(new, old, name)
        compared += old.num_rows
    return problems, compared
