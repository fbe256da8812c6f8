"""Shared test problems: the standard problems of :mod:`planner.problems` (the benchmarks use
them too).
"""

from planner.problems import (
    HALF_WIDTH,
    flat_env,
    flat_stance,
    foot,
    mirror_contact,
    mirror_problem,
    nominal_com,
    slope_stance,
    step,
    tilted_rpy,
    transform_contact,
    transform_problem,
    wall_palm,
)

__all__ = [
    "HALF_WIDTH",
    "flat_env",
    "flat_stance",
    "foot",
    "mirror_contact",
    "mirror_problem",
    "nominal_com",
    "slope_stance",
    "step",
    "tilted_rpy",
    "transform_contact",
    "transform_problem",
    "wall_palm",
]


def write_bundle_json(folder, ops, n_in: int, name: str, files: tuple[str, str], **inputs):
    """A one-category bundle.json (category 0) in ``folder``: classifier and regressor with the
    layer ``ops``, ``n_in`` standardised inputs (zero mean, unit std, plus ``inputs`` in the
    input spec) and the weight ``files`` (classifier, regressor) the caller saved there."""
    import json

    net = {
        "input": {"mean": [0.0] * n_in, "std": [1.0] * n_in, **inputs},
        "layers": ops,
        "output": {"offset": [0.0] * 7, "scale": [1.0] * 7},
    }
    meta = {
        "schema": "dyncontact.bundle/1",
        "name": name,
        "objective_units": "si",
        "categories": {
            "0": {"classifier": {**net, "file": files[0]}, "regressor": {**net, "file": files[1]}}
        },
    }
    (folder / "bundle.json").write_text(json.dumps(meta))
