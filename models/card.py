"""The model card of a zoo entry (``models/zoo/<name>/README.md``), written when it is published.

The card has the form researchers know from public model hubs: YAML front matter (library,
tags, datasets, metrics), then model details (architecture, inputs and outputs, training data,
storage, latency), intended use, per-category evaluation on the held-out test scenes at the
planner's thresholds and limitations. Every figure comes from the bundle's ``bundle.json`` and
the scores publishing computed, so a card never disagrees with its entry.
"""

from __future__ import annotations

import json
from pathlib import Path

from planner.tables import markdown

CARD_FILE = "README.md"
#: the evaluation table's columns: a zoo entry's per-category scores and the stored threshold's
#: test scores (``at_*``)
CARD_COLUMNS = (
    ("cat", "cat"),
    ("n", "rows"),
    ("base_rate", "feasible base rate", ".1%"),
    ("threshold", "threshold", ".3f"),
    ("at_recall", "feasible passed", ".1%"),
    ("at_infeasible_recall", "infeasible rejected", ".1%"),
    ("balanced_accuracy", "bal. acc.", ".3f"),
    ("roc_auc", "ROC-AUC", ".3f"),
    ("mae_com_mm", "CoM MAE mm", ".1f"),
    ("mae_com_vel_mm_s", "vel MAE mm/s", ".1f"),
    ("median_ae_objective", "obj. median abs. err.", ".3g"),
    ("spearman_objective", "obj. Spearman", ".3f"),
)


def _arch(meta: dict) -> str:
    cat = next(iter(meta["categories"].values()))
    if "members" in cat:
        names = sorted({m["regressor"]["arch"]["name"] for m in cat["members"]})
        return (
            f"ensemble of {len(cat['members'])} ({', '.join(names)}); its spread is its uncertainty"
        )
    a = cat["regressor"]["arch"]
    blocks = f", {a['blocks']} residual blocks" if a.get("residual") else ""
    return f"{a['name']} (hidden {a['hidden']}{blocks}), one classifier and one regressor"


def _build_file(version: str | None, sha: str | None) -> str:
    """Names the reference build of other BLAS kernels (datasets/<version>/_manifest-<kernels>
    .json, which no build overwrites) whose canonical hash is ``sha``: "the build of <file>, ",
    else "" (the pinned kernels' build, ``_manifest.json``)."""
    from models.provenance import canonical_sha256
    from models.zoo_index import REPO

    for path in sorted((REPO / "datasets" / str(version)).glob("_manifest-*.json")):
        if sha and canonical_sha256(json.loads(path.read_bytes())) == sha:
            return f"the build of `{path.relative_to(REPO).as_posix()}`, "
    return ""


def card_text(meta: dict, entry: dict) -> str:
    """The card of a bundle (its ``bundle.json`` as ``meta``) and its zoo ``entry`` (with
    ``held_out``, ``validation`` and ``inference_us_per_sample`` from publishing)."""
    name, test = entry["name"], entry.get("held_out", {})
    build = meta.get("dataset_build") or {}
    storage = meta.get("storage", {}).get("categories", {})
    rows = []
    for k, s in sorted(test.get("categories", {}).items(), key=lambda kv: int(kv[0])):
        th = meta["categories"][str(k)].get("threshold") or {}
        at = th.get("test_at_threshold") or {}
        rows.append(
            {"cat": k, **s, "threshold": th.get("value"), **{f"at_{q}": v for q, v in at.items()}}
        )
    t = entry.get("inference_us_per_sample") or {}
    dtypes = sorted({c["dtype"] for c in storage.values()}) or ["float32"]
    flips = max((c.get("verdict_flips") or 0.0 for c in storage.values()), default=0.0)
    change = max((c.get("mae_relative_change") or 0.0 for c in storage.values()), default=0.0)
    lines = [
        "---",
        "library_name: dyncontact",
        "tags: [robotics, humanoid, contact-planning, centroidal-dynamics]",
        f"datasets: [dyncontact-{meta.get('dataset_version')}]",
        "metrics: [balanced_accuracy, roc_auc, mae]",
        "---",
        "",
        f"# {name} (version {entry['version']})",
        "",
        f"{entry.get('description', '').strip()}",
        "",
        "## Model details",
        "",
        f"- Architecture: per transition category, {_arch(meta)} (numpy inference).",
        "- Inputs: the category's canonical features (contact poses, CoM and its velocity; "
        "`planner.transitions.categories.feature_names`). Outputs: the probability that the "
        "transition is dynamically feasible, its objective, the final CoM [m] and velocity "
        "[m/s] in the canonical frame.",
        f"- Training data: dataset {meta.get('dataset_version')} (datasets/README.md), "
        f"{_build_file(meta.get('dataset_version'), build.get('manifest_sha256'))}"
        f"{build.get('manifest_rows', 0):,} rows, manifest sha256 "
        f"`{str(build.get('manifest_sha256'))[:16]}`, split by scene (80/10/10).",
        f"- Weights: {'/'.join(dtypes)}; against full precision on the held-out rows, at most "
        f"{flips:.2%} of verdicts flip and each MAE moves by at most {change:.2%}.",
        f"- Latency: {t.get('batch1', float('nan')):.1f} us per query at batch 1, "
        f"{t.get('batch64', float('nan')):.2f} us per sample at batch 64 (numpy, one thread, "
        "measured when published; benchmarks/inference.py).",
        "",
        "## Intended use",
        "",
        "The dynamics oracle of the learned contact planner: `python planner/run.py "
        f"planner=learned model={name}`. It prices and screens contact transitions; the "
        "planner confirms the whole sequence with the centroidal optimizer.",
        "",
        f"## Evaluation: {test.get('data', 'n/a')}, test scenes",
        "",
        markdown(rows, CARD_COLUMNS).rstrip("\n"),
        "",
        "Thresholds are the planner's operating point, chosen on validation scenes "
        "(conf/threshold/default.yaml). The objective is heavy-tailed: its median absolute "
        "error and rank correlation describe typical transitions; `models/report.py` gives "
        "the paper's MAE beside them.",
        "",
        "## Limitations",
        "",
        "Trained on random tilted-surface scenes of the paper's humanoid, with dt 0.2 s and "
        "the default friction and step limits; other robots, timings or terrain types need "
        "new data. Categories with few infeasible rows carry a default threshold.",
        "",
    ]
    return "\n".join(lines)


def write_card(bundle_dir: str | Path, meta: dict, entry: dict) -> Path:
    """Write the card into the bundle folder; returns its path."""
    path = Path(bundle_dir) / CARD_FILE
    path.write_text(card_text(meta, entry))
    return path
