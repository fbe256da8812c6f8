"""``python models/report.py model=NAME data=datasets/v1``: the Fig. 9 table of a model."""

from __future__ import annotations

import hydra
from omegaconf import DictConfig

from planner.cli import call_or_exit


def report(cfg: DictConfig) -> dict:
    """Evaluate one model (or several with ``compare``); write markdown and CSV."""
    from pathlib import Path

    from models.registry import resolve_bundle
    from models.reporting import compare_markdown, evaluate, markdown, write
    from planner.bundle import load_bundle

    comp = cfg.compare
    if comp and not isinstance(comp, str):  # compare=[a,b] given as a list
        comp = ",".join(str(c) for c in comp)
    refs = [r.strip() for r in str(comp).split(",")] if comp else [str(cfg.model_ref)]
    bundles = {ref: load_bundle(resolve_bundle(ref, cfg.mlflow.tracking_uri)) for ref in refs}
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


@hydra.main(version_base="1.3", config_path="../conf", config_name="report")
def main(cfg: DictConfig) -> None:
    res = call_or_exit(report, cfg)
    print(res["text"])
    print("written: " + ", ".join(res["files"]))


if __name__ == "__main__":
    import sys

    from planner.cli import model_as_reference

    sys.argv = model_as_reference(sys.argv)  # model=NAME is a registered model here
    # compare=NAME1,NAME2 is one value (Hydra would read the comma as a sweep or a list)
    sys.argv = [
        f"compare='{a[8:]}'"
        if a.startswith("compare=") and "," in a and not a[8:].startswith(("'", '"', "["))
        else a
        for a in sys.argv
    ]
    main()
