"""A bundle's regression scores on the test scenes of any dataset folder, such as a partial
rebuild that a learning-curve run (``models/train.py train.max_rows=N``) is scored on.

    python -m studies.score_rows --model default --data datasets/v4 --categories 2,3
        [--max-rows N]

``--max-rows N`` keeps the first whole scenes up to N rows, as ``train.max_rows=N`` does, so a
learning-curve run and the bundle are scored on the same test rows.
"""

from __future__ import annotations

import argparse

from models.data import first_scenes, load_category, split_by_scene
from models.resolve import resolve_model
from models.scores import category_row
from planner.bundle import load_bundle


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default="default")
    ap.add_argument("--data", default="datasets/v4")
    ap.add_argument("--categories", default="0,1,2,3,4,5,6,7,8,9")
    ap.add_argument("--max-rows", type=int, default=None)
    a = ap.parse_args()
    bundle = load_bundle(resolve_model(a.model, None))
    for c in map(int, a.categories.split(",")):
        d = load_category(a.data, c)
        if a.max_rows is not None:
            d = d.subset(first_scenes(d.scene, a.max_rows))
        train, _, test = split_by_scene(d.scene, version=d.version)
        m = category_row(bundle, d, test)
        print(
            f"category {c}: {int(d.feasible[test].sum())} feasible test rows ({len(train)} "
            f"training rows here): CoM MAE {m['mae_com_mm']:.1f} mm, velocity MAE "
            f"{m['mae_com_vel_mm_s']:.1f} mm/s"
        )


if __name__ == "__main__":
    main()
