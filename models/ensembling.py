"""Ensembles: bundles whose every task is the average of the members' networks.

An ensemble bundle is an ordinary bundle folder (``planner.bundle``) whose category entries hold
``members`` (one classifier and regressor per member bundle) instead of one pair; the planner's
:class:`planner.bundle.ModelBundle` averages their predictions (``predict``) and reports their
spread (``spread``, the members' standard deviation: the ensemble's own uncertainty). Members
must have been trained on the same build with the same scene split, so that the ensemble's
validation and test scenes are every member's.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from models.bundling import HEADLINE, calibrate_thresholds, summarize
from models.metrics import ThresholdRule
from planner.bundle import BUNDLE_FILE, BUNDLE_SCHEMA, load_bundle
from planner.errors import DyncontactError
from planner.optimizer import OBJECTIVE_UNITS


class EnsembleError(DyncontactError):
    """The member bundles cannot form one ensemble (other categories, features, scenes, build)."""


def _members(paths: list[Path]) -> list[dict]:
    if len(paths) < 2:
        raise EnsembleError(f"an ensemble needs at least two member bundles, got {len(paths)}")
    metas = []
    for p in paths:
        load_bundle(p)  # a member the planner would refuse is refused here
        meta = json.loads((p / BUNDLE_FILE).read_text())
        if any("members" in c for c in meta["categories"].values()):
            raise EnsembleError(f"{p / BUNDLE_FILE}: is an ensemble itself; list its members")
        metas.append(meta)
    first, where = metas[0], paths[0] / BUNDLE_FILE
    for p, meta in zip(paths[1:], metas[1:], strict=True):
        here = p / BUNDLE_FILE
        if sorted(meta["categories"]) != sorted(first["categories"]):
            raise EnsembleError(
                f"{here}: categories {sorted(meta['categories'])}, {where}: "
                f"{sorted(first['categories'])}; members must cover the same categories"
            )
        if meta.get("dataset_build") != first.get("dataset_build"):
            raise EnsembleError(
                f"{here}: dataset_build {meta.get('dataset_build')}, {where}: "
                f"{first.get('dataset_build')}; members must be trained on the same build"
            )
        for k, c in meta["categories"].items():
            ref = first["categories"][k]
            for key in ("feature_names", "split"):
                if c.get(key) != ref.get(key):
                    raise EnsembleError(
                        f"{here}: categories.{k}.{key} differs from {where}'s; an ensemble's "
                        "members must share their features and their train/val/test scenes"
                    )
    return metas


def build_ensemble(
    members: list[str | Path], name: str, out: str | Path, description: str = ""
) -> Path:
    """Write the ensemble bundle of ``members`` (bundle folders) to ``out``, weight files
    prefixed ``m<i>_``; thresholds and test metrics are added by :func:`make_ensemble`.

    Raises:
        EnsembleError: fewer than two members, or members that differ in categories, features,
            scene split or build.
    """
    paths = [Path(m) for m in members]
    metas = _members(paths)
    out = Path(out)
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    cats = {}
    for k, ref in metas[0]["categories"].items():
        entry = {key: ref[key] for key in ("feature_names", "split", "dataset_version")}
        entry["build"] = ref.get("build")
        entry["members"] = []
        for i, (p, meta) in enumerate(zip(paths, metas, strict=True)):
            member = {"source": meta.get("name", p.name)}
            for kind in ("classifier", "regressor"):
                spec = dict(meta["categories"][k][kind])
                spec["file"] = f"m{i}_{spec['file']}"
                shutil.copy(p / meta["categories"][k][kind]["file"], out / spec["file"])
                member[kind] = spec
            entry["members"].append(member)
        cats[k] = entry
    meta = {
        "schema": BUNDLE_SCHEMA,
        "name": name,
        "description": description,
        "dataset_version": metas[0].get("dataset_version"),
        "dataset_build": metas[0].get("dataset_build"),
        "objective_units": OBJECTIVE_UNITS,
        "members": [
            {"name": m.get("name", p.name), "folder": str(p), "description": m.get("description")}
            for p, m in zip(paths, metas, strict=True)
        ],
        "categories": cats,
    }
    (out / BUNDLE_FILE).write_text(json.dumps(meta, indent=1))
    return out


def make_ensemble(
    members: list[str | Path],
    name: str,
    out: str | Path,
    data: str | Path,
    rule: ThresholdRule | None = None,
    description: str = "",
) -> dict:
    """Build the ensemble, choose its thresholds on the validation scenes of ``data`` (the
    build the members trained on) and store its test metrics there.

    Returns:
        {"bundle": folder, "thresholds": {category: entry}, "metrics": summary}.
    """
    from models.provenance import check_same_build
    from models.reporting import evaluate

    folder = build_ensemble(members, name, out, description)
    meta_path = folder / BUNDLE_FILE
    thresholds = {}
    if rule is not None:  # None: no thresholds (0.5 is used)
        build = json.loads(meta_path.read_text()).get("dataset_build") or {}
        check_same_build(build, data, "choosing the thresholds")
        thresholds = calibrate_thresholds(folder, data, rule)
    rows = evaluate(load_bundle(folder), data, "test")
    per_cat = {
        str(r["category"]): {m: float(r[m.removeprefix("test_")]) for m in HEADLINE} for r in rows
    }
    meta = json.loads(meta_path.read_text())
    meta["metrics"] = summarize(per_cat)
    meta["category_metrics"] = per_cat
    meta_path.write_text(json.dumps(meta, indent=1))
    return {"bundle": folder, "thresholds": thresholds, "metrics": meta["metrics"]}
