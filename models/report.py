"""``python models/report.py model=NAME data=datasets/v3``: the Fig. 9 table of a model.

``python models/report.py compare=NAME1,NAME2`` puts models side by side. Each NAME is what
:func:`models.resolve.resolve_model` accepts: a bundle folder, a registered model or a zoo name.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence

import hydra
from omegaconf import DictConfig, ListConfig

from planner.cli import call_or_exit


def model_refs(cfg: DictConfig) -> list[str]:
    """The models to report: ``compare`` (a list, or one comma-separated string) if set, else
    ``model``."""
    comp = cfg.compare
    if not comp:
        return [str(cfg.model)]
    items = comp if isinstance(comp, ListConfig | list | tuple) else str(comp).split(",")
    return [str(r).strip() for r in items if str(r).strip()]


def report(cfg: DictConfig) -> dict:
    """Evaluate one model (or several with ``compare``); write markdown and CSV."""
    from pathlib import Path

    from models.reporting import compare_markdown, evaluate, markdown, write
    from models.resolve import resolve_model
    from planner.bundle import load_bundle

    refs = model_refs(cfg)
    bundles = {ref: load_bundle(resolve_model(ref, cfg.mlflow.tracking_uri)) for ref in refs}
    # split=unseen in a comparison: rows that none of the models trained on, the same for all
    others = list(bundles.values()) if cfg.split == "unseen" else []
    tables = {ref: evaluate(b, cfg.data, cfg.split, unseen_by=others) for ref, b in bundles.items()}
    if len(refs) == 1:
        title = f"{refs[0]} on {cfg.data} ({cfg.split} split)"
        md, cs = write(tables[refs[0]], cfg.out, title)
        return {
            "text": markdown(tables[refs[0]], title),
            "files": [str(md), str(cs)],
            "rows": tables[refs[0]],
        }
    text = compare_markdown(tables)
    out = Path(str(cfg.out)).with_suffix(".compare.md")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text + "\n")
    return {"text": text, "files": [str(out)], "rows": tables}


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
