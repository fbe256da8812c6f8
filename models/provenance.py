"""Which build of a dataset a model was trained on: recorded per category when it trains, and
checked to be one build for every category when a bundle is assembled.

A dataset version names a generator (``v4``), not a build: v4 was built at n = 6,000 and grown
to 12,000 and 24,000 in place, and each zoo version is trained on one of those. The manifest
(``datasets/<version>/manifest.json``) lists every shard with its sha256, so its hash names the
build, and the hash of one category's entry names the rows that category trained on.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from planner.errors import DyncontactError

MANIFEST = "manifest.json"


def data_provenance(data_dir: str | Path, category: int) -> dict:
    """The build ``data_dir`` holds, as a category's training record.

    Returns:
        {"manifest_sha256", "category_sha256", "manifest_rows", "category_rows"}: the sha256 of
        the manifest file, of its entry for ``category`` (canonical JSON), and their row counts;
        every value None where the folder has no manifest (or it lists no such category).
    """
    path = Path(data_dir) / MANIFEST
    out = dict.fromkeys(("manifest_sha256", "category_sha256", "manifest_rows", "category_rows"))
    if not path.is_file():
        return out
    raw = path.read_bytes()
    try:
        manifest = json.loads(raw)
    except json.JSONDecodeError as exc:
        raise DyncontactError(f"{path}: not a JSON manifest ({exc})") from exc
    out["manifest_sha256"] = hashlib.sha256(raw).hexdigest()
    out["manifest_rows"] = manifest.get("rows")
    entry = manifest.get("categories", {}).get(str(category))
    if entry is not None:
        canonical = json.dumps(entry, sort_keys=True, separators=(",", ":")).encode()
        out["category_sha256"] = hashlib.sha256(canonical).hexdigest()
        out["category_rows"] = entry.get("rows")
    return out


def common_build(records: dict[int, dict | None]) -> dict:
    """The one build a bundle's categories were trained on.

    Args:
        records: {category: its ``data_provenance`` record, or None for a run trained before
            the record existed}.

    Returns:
        {"manifest_sha256", "manifest_rows", "unrecorded"}: the shared manifest hash (None if no
        category recorded one) and the categories without a record.

    Raises:
        DyncontactError: two categories were trained on different builds; the message lists
            the categories of each build and the fix.
    """
    builds: dict[str, list[int]] = {}
    rows: dict[str, int | None] = {}
    unrecorded = []
    for k, rec in sorted(records.items()):
        sha = (rec or {}).get("manifest_sha256")
        if sha is None:
            unrecorded.append(k)
            continue
        builds.setdefault(sha, []).append(k)
        rows[sha] = rec.get("manifest_rows")
    if len(builds) > 1:
        listed = "; ".join(
            f"categories {', '.join(map(str, ks))}: manifest {sha[:12]} ({rows[sha]} rows)"
            for sha, ks in builds.items()
        )
        raise DyncontactError(
            f"the category runs were trained on different builds of the dataset ({listed}); "
            "retrain the categories of the older build on the current one "
            "(python models/train.py category=K arch=... data=...), then register again"
        )
    sha = next(iter(builds), None)
    return {
        "manifest_sha256": sha,
        "manifest_rows": rows.get(sha) if sha else None,
        "unrecorded": unrecorded,
    }
