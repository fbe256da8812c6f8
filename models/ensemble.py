"""``python models/ensemble.py name=NAME members=[DIR,DIR,...] out=DIR``: average bundles.

An ensemble bundle is an ordinary bundle folder (``planner.bundle``) whose category entries hold
``members`` (one classifier and regressor per member bundle) instead of one pair; the planner's
:class:`planner.bundle.ModelBundle` averages their predictions (``predict``) and reports their
spread (``spread``, the members' standard deviation: the ensemble's own uncertainty). Members
must have been trained on the same build with the same scene split, so that the ensemble's
validation and test scenes are every member's. The command writes one, chooses its feasibility
thresholds on that build's validation scenes and, with ``register=true``, registers it in
MLflow like ``models/register.py`` does.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import hydra
from omegaconf import DictConfig

from models.export import HEADLINE, calibrate_thresholds, summarize
from models.metrics import ThresholdRule
from planner.bundle import BUNDLE_FILE, BUNDLE_SCHEMA, load_bundle
from planner.cli import call_or_exit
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
    from models.scores import evaluate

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


def ensemble(cfg: DictConfig) -> dict:
    """Build (and register) the ensemble; returns its folder, thresholds, metrics, version."""
    from models.metrics import ThresholdRule
    from models.tracking import register_bundle

    res = make_ensemble(
        list(cfg.members),
        cfg.name,
        cfg.out,
        cfg.data,
        ThresholdRule.from_config(cfg.get("threshold")),
        cfg.description,
    )
    res["version"] = None
    if cfg.register:
        tags = {"dataset": cfg.data, "architecture": "ensemble"}
        mv = register_bundle(
            res["bundle"], cfg.name, cfg.alias, cfg.mlflow.tracking_uri, cfg.mlflow.experiment, tags
        )
        res["version"] = mv.version
    return res


@hydra.main(version_base="1.3", config_path="../conf", config_name="ensemble")
def main(cfg: DictConfig) -> None:
    res = call_or_exit(ensemble, cfg)
    where = "" if res["version"] is None else f", registered as {cfg.name} version {res['version']}"
    print(f"ensemble {cfg.name} of {len(cfg.members)} members in {res['bundle']}{where}")
    for k, v in res["metrics"].items():
        print(f"  {k}: {v:.4g}")
    for k, t in res["thresholds"].items():
        print(f"  category {k}: threshold {t['value']:.3f}" + ("" if t["chosen"] else " (default)"))


if __name__ == "__main__":
    main()
