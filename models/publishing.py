"""Publishing a zoo entry: a bundle folder's file list with sha256 and, given the dataset, its
per-category held-out and validation scores and inference time (the leaderboard's figures)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from datagen.verify import sha256
from planner.bundle import BUNDLE_FILE

#: storage precisions of a published bundle's weights, most compact first
DTYPES = ("float16", "float32")
#: what float16 may change, on the held-out rows, before a category keeps float32: the share
#: of verdicts that flip at its threshold, and the relative change of each regression MAE
FLOAT16_TOLERANCE = {"verdict_flips": 1e-3, "mae_relative_change": 0.01}


def index_entry(
    bundle_dir: str | Path,
    name: str,
    version: int,
    description: str,
    url_prefix: str | None = None,
    data_dir: str | Path | None = None,
) -> dict:
    """A zoo.yaml entry for a bundle folder (file list with sha256), for publishing; a folder
    under the repository's models/zoo/ is the entry's ``bundled`` folder (it ships in git).

    With ``data_dir`` the entry also gets the bundle's per-category scores on its held-out
    (test) and validation scenes of that dataset, and its inference time per sample at batch 1
    and 64 measured here (:func:`models.timing.inference_us_per_sample`), and the bundle folder
    its model card (:mod:`models.card`), whose checksum the entry lists with the other files.
    """
    bundle_dir = Path(bundle_dir)
    meta = json.loads((bundle_dir / BUNDLE_FILE).read_text())
    out = {
        "name": name,
        "version": version,
        "description": description or meta.get("description", ""),  # default: the bundle's
        "dataset_version": meta.get("dataset_version"),
        **_bundled(bundle_dir),
        "metrics": {k: round(float(v), 5) for k, v in meta.get("metrics", {}).items()},
    }
    if data_dir is not None:
        from models.card import write_card

        out.update(scored_entry(bundle_dir, data_dir))
        write_card(bundle_dir, meta, out)  # before the checksums: the card is one of the files
    files = []
    for p in sorted(bundle_dir.iterdir()):
        if p.is_file():
            entry = {"name": p.name, "sha256": sha256(p)}
            if url_prefix:
                entry["url"] = f"{url_prefix.rstrip('/')}/{p.name}"
            files.append(entry)
    return {**out, "files": files}


def _bundled(bundle_dir: Path) -> dict:
    """``{"bundled": <path from the repository root>}`` for a folder under models/zoo/, else {}."""
    from models.zoo_index import REPO

    try:
        rel = bundle_dir.resolve().relative_to(REPO)
    except ValueError:
        return {}
    return {"bundled": rel.as_posix()} if rel.parts[:2] == ("models", "zoo") else {}


def compact(bundle_dir: str | Path, data_dir: str | Path, dtype: str = "float16") -> dict:
    """Store a bundle's weights as ``dtype``, in place, where that measurably loses nothing.

    Each category's networks are cast to ``dtype`` and scored against their current weights on
    every row of ``data_dir`` (the held-out rows): verdicts at the category's threshold, the
    objective's, final CoM's and velocity's MAE on the feasible rows. A category whose verdicts
    flip or whose MAEs move beyond :data:`FLOAT16_TOLERANCE` keeps float32. ``bundle.json``
    records, beside its other fields, ``storage``: the dtype and the agreement per category. A
    bundle that has the record is already stored so, against its full precision: it is kept.

    Returns:
        The ``storage`` record.

    Raises:
        UnknownChoiceError: ``dtype`` is not one of :data:`DTYPES`.
    """
    from models.data import NoShardsError, load_category
    from planner.bundle import load_bundle
    from planner.errors import UnknownChoiceError

    if dtype not in DTYPES:
        raise UnknownChoiceError("weight dtype", dtype, DTYPES)
    bundle_dir = Path(bundle_dir)
    stored = json.loads((bundle_dir / BUNDLE_FILE).read_text()).get("storage")
    if stored is not None:  # cast again, its weights would be compared with themselves
        return stored
    full, cast = load_bundle(bundle_dir), load_bundle(bundle_dir)
    for nets in cast.ensembles.values():
        for net in nets:
            net.weights.update(
                {k: w.astype(dtype).astype(np.float32) for k, w in net.weights.items()}
            )
    record = {"tolerance": FLOAT16_TOLERANCE, "data": str(data_dir), "categories": {}}
    for k in full.categories:
        try:
            data = load_category(data_dir, k)
        except NoShardsError:
            agree = {"reason": f"no rows of category {k} in {data_dir}"}
        else:
            agree = _agreement(full, cast, k, data)
        ok = "reason" not in agree and all(
            agree[q] <= FLOAT16_TOLERANCE[q] for q in FLOAT16_TOLERANCE
        )
        stored = dtype if ok or dtype == "float32" else "float32"
        record["categories"][str(k)] = {"dtype": stored, **agree}
        for nets in full.ensembles[(k, "classifier")], full.ensembles[(k, "regressor")]:
            for net in nets:
                arrays = {n: w.astype(stored) for n, w in net.weights.items()}
                np.savez(bundle_dir / net.spec["file"], **arrays)
    meta_path = bundle_dir / BUNDLE_FILE
    meta = json.loads(meta_path.read_text())
    meta["storage"] = record
    meta_path.write_text(json.dumps(meta, indent=1))
    return record


def _agreement(full, cast, k: int, data) -> dict:
    """How far the cast bundle's answers on category ``k``'s rows are from the full one's."""
    t = full.threshold(k)
    (p, *reg), (p2, *reg2) = full.predict(k, data.x), cast.predict(k, data.x)
    f = data.feasible
    out = {"rows": len(f), "verdict_flips": float(np.mean((p >= t) != (p2 >= t)))}
    out["max_abs_probability_change"] = float(np.max(np.abs(p - p2)))
    change = 0.0
    for name, a, b, y in zip(
        ("objective", "com", "com_vel"),
        reg,
        reg2,
        (data.y[:, :1], data.y[:, 1:4], data.y[:, 4:7]),
        strict=True,
    ):
        a, b = np.reshape(a, (len(f), -1))[f], np.reshape(b, (len(f), -1))[f]
        mae_a, mae_b = np.mean(np.abs(a - y[f])), np.mean(np.abs(b - y[f]))
        out[f"mae_{name}"] = [float(mae_a), float(mae_b)]
        change = max(change, abs(mae_b - mae_a) / max(mae_a, 1e-12))
    out["mae_relative_change"] = float(change)
    return out


def scored_entry(bundle_dir: str | Path, data_dir: str | Path) -> dict:
    """``held_out``, ``validation`` and ``inference_us_per_sample`` of a zoo entry."""
    from models.leaderboard import table_scores
    from models.provenance import data_provenance
    from models.scores import evaluate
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

    from models.zoo_index import ZooIndexError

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
            kept["description"] = old["description"]  # none given or in the bundle: the index's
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
