"""Publishing a zoo entry: a bundle folder's file list with sha256 and, given the dataset, its
per-category held-out and validation scores and inference time (the leaderboard's figures)."""

from __future__ import annotations

import json
from pathlib import Path

from datagen.verify import sha256
from planner.bundle import BUNDLE_FILE


def index_entry(
    bundle_dir: str | Path,
    name: str,
    version: int,
    description: str,
    url_prefix: str | None = None,
    data_dir: str | Path | None = None,
) -> dict:
    """A zoo.yaml entry for a bundle folder (file list with sha256), for publishing.

    With ``data_dir`` the entry also gets the bundle's per-category scores on its held-out
    (test) and validation scenes of that dataset, and its inference time per sample at batch 1
    and 64 measured here (:func:`models.timing.inference_us_per_sample`).
    """
    bundle_dir = Path(bundle_dir)
    meta = json.loads((bundle_dir / BUNDLE_FILE).read_text())
    files = []
    for p in sorted(bundle_dir.iterdir()):
        if p.is_file():
            entry = {"name": p.name, "sha256": sha256(p)}
            if url_prefix:
                entry["url"] = f"{url_prefix.rstrip('/')}/{p.name}"
            files.append(entry)
    out = {
        "name": name,
        "version": version,
        "description": description,
        "dataset_version": meta.get("dataset_version"),
        "metrics": {k: round(float(v), 5) for k, v in meta.get("metrics", {}).items()},
    }
    if data_dir is not None:
        out.update(scored_entry(bundle_dir, data_dir))
    return {**out, "files": files}


def scored_entry(bundle_dir: str | Path, data_dir: str | Path) -> dict:
    """``held_out``, ``validation`` and ``inference_us_per_sample`` of a zoo entry."""
    from models.leaderboard import table_scores
    from models.provenance import data_provenance
    from models.reporting import evaluate
    from models.timing import inference_us_per_sample
    from planner.bundle import load_bundle

    bundle = load_bundle(bundle_dir)
    # which rows scored it: `zoo.py rank` compares only entries scored on the same ones
    rows = data_provenance(data_dir, 0)
    out = {}
    for key, split in (("held_out", "test"), ("validation", "val")):
        # every row of the data's scenes of that side: comparable across builds' bundles
        scores = table_scores(evaluate(bundle, data_dir, split, by_hash=True))
        out[key] = {
            "split": split,
            "data": str(data_dir),
            "manifest_sha256": rows["manifest_sha256"],
            "manifest_rows": rows["manifest_rows"],
            "categories": scores,
        }
    out["inference_us_per_sample"] = inference_us_per_sample(bundle)
    return out


#: keys of an index entry that publishing does not produce and ``write_entry`` keeps
KEPT_KEYS = ("bundled",)


def write_entry(index_path: str | Path, entry: dict) -> str:
    """Put ``entry`` into the zoo index at ``index_path`` in place of the entry of its name
    (keeping that entry's ``KEPT_KEYS``, e.g. where a bundled model lives, and its description
    where ``entry`` has none), or after the last entry; the rest of the file (comments, other
    entries) is kept as written. Returns "replaced" or "added".

    Raises:
        ZooIndexError: the index has no ``models:`` list to write into.
    """
    import re

    import yaml

    from models.hub import ZooIndexError

    path = Path(index_path)
    text = path.read_text()
    if not re.search(r"^models:\s*$", text, flags=re.M):
        raise ZooIndexError(f"{path}: no top-level 'models:' list to write {entry['name']!r} into")
    old = next(
        (m for m in (yaml.safe_load(text) or {}).get("models", []) if m["name"] == entry["name"]),
        None,
    )
    if old is not None:
        kept = {k: old[k] for k in KEPT_KEYS if k in old}
        if not entry.get("description") and old.get("description"):
            kept["description"] = old["description"]  # no --description: the published one
        head = ("name", "version", "description", "dataset_version")
        entry = {
            **{k: kept.get(k, entry[k]) for k in head if k in entry},
            **{k: v for k, v in kept.items() if k not in head},
            **{k: v for k, v in entry.items() if k not in head},
        }
    block = yaml.safe_dump([entry], sort_keys=False, width=100)
    span = re.search(
        rf"^- name: {re.escape(entry['name'])}\n.*?(?=^- name: |^\S|\Z)", text, flags=re.S | re.M
    )
    if span is not None:
        text = text[: span.start()] + block + text[span.end() :]
    else:
        text = text.rstrip("\n") + "\n" + block
    tmp = path.with_name(path.name + ".part")
    tmp.write_text(text)
    tmp.replace(path)  # a reader sees the old index or the new one
    return "replaced" if span is not None else "added"
