"""Which build of a dataset a model was trained on: recorded per category when it trains, and
checked to be one build for every category when a bundle is assembled.

A dataset version names a generator (``v4``), not a build: v4 was built at n = 6,000 and grown
to 12,000, 24,000 and 48,000 in place, and each zoo version is trained on one of those. The
manifest (``datasets/<version>/_manifest.json``) lists every shard with its sha256, so its hash
names the build, and the hash of one category's entry names the rows that category trained on.
Both are hashes of canonical JSON, so re-indenting a manifest changes neither.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from datagen.layout import MANIFEST
from planner.errors import DyncontactError

FIELDS = ("manifest_sha256", "category_sha256", "manifest_rows", "category_rows")


class MixedBuildsError(DyncontactError):
    """The category runs of one bundle were trained on different builds of the data (or some
    recorded none), or its thresholds would be chosen on another build."""


def canonical_sha256(obj) -> str:
    return hashlib.sha256(
        json.dumps(obj, sort_keys=True, separators=(",", ":")).encode()
    ).hexdigest()


def data_provenance(data_dir: str | Path, category: int) -> dict:
    """The build ``data_dir`` holds, as a category's training record.

    Returns:
        {"manifest_sha256", "category_sha256", "manifest_rows", "category_rows"}: the sha256 of
        the manifest and of its entry for ``category`` (canonical JSON), and their row counts.
        All four are None where the folder has no manifest; the two ``category_*`` ones are
        None where the manifest lists no such category.

    Raises:
        DyncontactError: the manifest is not a JSON object with a ``categories`` object (the
            message names the file).
    """
    path = Path(data_dir) / MANIFEST
    out = dict.fromkeys(FIELDS)
    if not path.is_file():
        return out
    try:
        manifest = json.loads(path.read_bytes())
    except json.JSONDecodeError as exc:
        raise DyncontactError(f"{path}: not a JSON manifest ({exc})") from exc
    cats = manifest.get("categories") if isinstance(manifest, dict) else None
    if not isinstance(cats, dict):
        raise DyncontactError(f"{path}: a manifest is a JSON object with a 'categories' object")
    out["manifest_sha256"] = canonical_sha256(manifest)
    out["manifest_rows"] = manifest.get("rows")
    entry = cats.get(str(category))
    if isinstance(entry, dict):
        out["category_sha256"] = canonical_sha256(entry)
        out["category_rows"] = entry.get("rows")
    return out


def common_build(records: dict[int, dict | None]) -> dict:
    """The one build a bundle's categories were trained on.

    Args:
        records: {category: its ``data_provenance`` record, or None for a run trained before
            the record existed}.

    Returns:
        {"manifest_sha256", "manifest_rows", "unrecorded"}: the shared manifest hash and rows,
        and the categories without a record (all of them for runs from before the record,
        whose bundle then says nothing about its build).

    Raises:
        MixedBuildsError: two categories were trained on different builds, or some categories
            recorded a build and others none; the message lists the categories of each.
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
    if len(builds) > 1 or (builds and unrecorded):
        listed = [
            f"categories {', '.join(map(str, ks))}: manifest {sha[:12]} "
            f"({'rows unknown' if rows[sha] is None else f'{rows[sha]} rows'})"
            for sha, ks in builds.items()
        ]
        if unrecorded:
            listed.append(f"categories {', '.join(map(str, unrecorded))}: no build recorded")
        raise MixedBuildsError(
            f"the category runs were trained on different builds of the data ({'; '.join(listed)})"
            "; retrain the categories so that every one trains on the same build "
            "(python models/train.py category=K arch=... data=...), then register again"
        )
    sha = next(iter(builds), None)
    return {
        "manifest_sha256": sha,
        "manifest_rows": rows.get(sha) if sha else None,
        "unrecorded": unrecorded,
    }


def check_same_build(build: dict, data_dir: str | Path, what: str) -> None:
    """Raise MixedBuildsError if ``data_dir`` holds another build than ``build`` (a
    ``common_build`` result); a bundle without a recorded build, or data without a manifest,
    passes. ``what`` says what the data is for (in the message)."""
    want = build.get("manifest_sha256")
    have = data_provenance(data_dir, 0)["manifest_sha256"]
    if want is not None and have is not None and have != want:
        raise MixedBuildsError(
            f"{data_dir}: manifest {have[:12]}, but the runs trained on manifest {want[:12]}; "
            f"{what} must use the build the networks trained on (point data= at it)"
        )


def check_resumed_build(run_id: str, provenance: dict, data, folder: str | Path) -> None:
    """Raise MixedBuildsError if the run being resumed started on another build of ``data``
    (its ``data.manifest_sha256`` tag) than the one loaded now."""
    import mlflow
    from mlflow import MlflowClient

    client = MlflowClient(tracking_uri=mlflow.get_tracking_uri())  # the active run's store
    then = client.get_run(run_id).data.tags.get("data.manifest_sha256")
    now = provenance.get("manifest_sha256")
    if then is not None and now is not None and then != now:
        raise MixedBuildsError(
            f"run {run_id} started on manifest {then[:12]} of {data}, which now holds manifest "
            f"{now[:12]}: the data changed under a killed run; remove {folder} to train afresh"
        )
