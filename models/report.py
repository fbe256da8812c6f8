"""``python models/report.py model=NAME data=datasets/v4-heldout``: the Fig. 9 table of a model.

``python models/report.py compare=NAME1,NAME2`` puts models side by side. Each NAME is what
:func:`models.resolve.resolve_model` accepts: a bundle folder, a registered model or a zoo name.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

import hydra
from omegaconf import DictConfig, ListConfig

from planner.cli import call_or_exit
from planner.errors import UnknownChoiceError

#: which model the others of ``compare=`` are paired against
REFERENCES = ("first", "best_val")


def model_refs(cfg: DictConfig) -> list[str]:
    """The models to report: ``compare`` (a list, or one comma-separated string) if set, else
    ``model``."""
    comp = cfg.compare
    if not comp:
        return [str(cfg.model)]
    items = comp if isinstance(comp, ListConfig | list | tuple) else str(comp).split(",")
    return [str(r).strip() for r in items if str(r).strip()]


def report(cfg: DictConfig) -> dict:
    """Evaluate one model (or several with ``compare``); write markdown, CSV and calibration
    PNGs."""
    from models.resolve import resolve_model
    from models.scores import evaluate, markdown, write
    from planner.bundle import load_bundle

    refs = model_refs(cfg)
    bundles = {ref: load_bundle(resolve_model(ref, cfg.mlflow.tracking_uri)) for ref in refs}
    # split=unseen in a comparison: rows that none of the models trained on, the same for all
    others = list(bundles.values()) if cfg.split == "unseen" else []
    tables = {
        ref: evaluate(b, cfg.data, cfg.split, unseen_by=others, threshold=cfg.fixed_threshold)
        for ref, b in bundles.items()
    }
    if len(refs) == 1:
        title = f"{refs[0]} on {cfg.data} ({cfg.split} split)"
        files = write(tables[refs[0]], cfg.out, title)
        return {
            "text": markdown(tables[refs[0]], title),
            "files": [str(f) for f in files],
            "rows": tables[refs[0]],
        }
    return compare(cfg, bundles, tables, others)


def compare(cfg: DictConfig, bundles: dict, tables: dict, others: list) -> dict:
    """The comparison of ``compare=``: per-model calibration PNGs and ``<out>.compare.md``
    with paired differences from the reference (``reference``: ``first``, or ``best_val``: the
    best of the models on their validation scenes, by :mod:`models.leaderboard`'s rule)."""
    import re
    from pathlib import Path

    from models.comparison import compare_markdown
    from models.leaderboard import rank, table_scores
    from models.plots import reliability_png
    from models.scores import CI_LEVEL, calibration_curves, evaluate, output

    out = Path(str(cfg.out))
    out.parent.mkdir(parents=True, exist_ok=True)
    refs, files = list(tables), []
    if cfg.reference not in REFERENCES:
        raise UnknownChoiceError("reference", cfg.reference, REFERENCES)
    reference, note = refs[0], "the first model named"
    if cfg.reference == "best_val":
        val = {
            r: table_scores(
                evaluate(b, cfg.data, "val", unseen_by=others, threshold=cfg.fixed_threshold)
            )
            for r, b in bundles.items()
        }
        reference, note = rank(val)[0], "the best on validation scenes"
    for ref, rows in tables.items():
        png = output(out, f".{re.sub(r'[^A-Za-z0-9_.-]+', '_', ref)}.calibration.png")
        files.append(str(reliability_png(calibration_curves(rows), png, f"calibration: {ref}")))
    title = f"### {', '.join(refs)} on {cfg.data} ({cfg.split} split)"
    title += f"; reference {reference}: {note}"
    body = compare_markdown(
        tables, reference, int(cfg.bootstrap.draws), int(cfg.bootstrap.seed), CI_LEVEL
    )
    text = title + "\n\n" + body
    md = output(out, ".compare.md")
    md.write_text(text + "\n")
    return {"text": text, "files": [str(md), *files], "rows": tables, "reference": reference}


def compare_as_list(argv: Sequence[str]) -> list[str]:
    """``compare=A,B`` as the Hydra list ``compare=[A,B]``.

    Hydra reads an unquoted comma as a sweep and refuses it outside ``-m``; the command line
    keeps the plain spelling. Quoted values and lists are left as they are.
    """
    out = []
    for a in argv:
        key, _, value = a.partition("=")
        if key == "compare" and "," in value and not value.startswith(("'", '"', "[")):
            a = f"compare=[{value}]"
        out.append(a)
    return out


@hydra.main(version_base="1.3", config_path="../conf", config_name="report")
def main(cfg: DictConfig) -> None:
    res = call_or_exit(report, cfg)
    print(res["text"])
    print("written: " + ", ".join(res["files"]))


if __name__ == "__main__":
    sys.argv = compare_as_list(sys.argv)
    main()
