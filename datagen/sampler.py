"""The exploration parameters of a work unit (datagen.collect), one field per key of
conf/datagen/default.yaml; v4's additions (conf/datagen/v4.yaml) default to v3's behaviour, so
that v3's bound config, which predates them, still resumes and re-runs.

``datagen.collect.SamplerConfig`` is the same class (the ``_target_`` v3's config names).
"""

from __future__ import annotations

from dataclasses import dataclass

from planner.conf import yaml_defaults


@dataclass(frozen=True)
@yaml_defaults("datagen/default.yaml")
class SamplerConfig:
    """Exploration parameters of a work unit; the defaults, and what each one does, are in
    conf/datagen/default.yaml."""

    rows_per_unit: int
    max_solves_per_unit: int
    targets_per_state: int
    random_expand: float
    max_com_speed: float
    scene_tries: int
    dedupe: bool
    steer_patience: int | None
    keep_steering: bool
    walk_before_palms: int
    # (lo, hi) [m/s]: each scene's start state moves at a uniform speed in [lo, hi] in a uniform
    # horizontal direction; (0, 0), dataset v3's (its bound config predates the key), starts at
    # rest. conf/datagen/v4.yaml sets it.
    start_com_speed: tuple[float, float] = (0.0, 0.0)
    # palm-move categories (4, 5, 6, 8, 9): once a scene's walk holds the category's palms, it
    # first makes a random 0..N foot steps with them held, so that the feet reach stances only
    # the palms make feasible (0, dataset v3's, solves targets at once). conf/datagen/v4.yaml.
    walk_with_palms: int = 0
    # probability that a state's targets are solved from it in motion: its CoM velocity redrawn
    # as the start's (start_com_speed), the rows and children then start from that state
    # (0, v3's: never). conf/datagen/v4.yaml.
    target_motion: float = 0.0
