"""A work unit's objects: the per-process robot and optimizer, and its scenes, built from the
version's bound generator config."""

from __future__ import annotations

import json
from collections.abc import Mapping

from hydra.utils import get_method, instantiate

from planner.optimizer import OBJECTIVE_UNITS
from planner.terrain import Environment

#: The optimizer's fixed formulation, recorded in a version's generator config beside its
#: options (datagen.run.generator_config) and dropped before the optimizer is built: the
#: objective's units, which readers check (datagen.schema.require_current), and its lifted wrench
#: sums; both are keys of v4's bound config.
OPTIMIZER_FORMULATION = {"objective_units": OBJECTIVE_UNITS, "lift_wrench": True}

_PROCESS_CACHE: dict[str, tuple] = {}


def robot_and_optimizer(cfg: dict):
    """Per-process robot and optimizer: the NLP is built once per worker, not per unit."""
    key = json.dumps([cfg["robot"], cfg["optimizer"]], sort_keys=True)
    if key not in _PROCESS_CACHE:
        robot = instantiate(cfg["robot"])
        opt_cfg = {k: v for k, v in cfg["optimizer"].items() if k not in OPTIMIZER_FORMULATION}
        _PROCESS_CACHE[key] = (robot, instantiate(opt_cfg, robot=robot))
    return _PROCESS_CACHE[key]


def build_scene(env_cfg: Mapping, seed: int) -> Environment:
    """``instantiate(env_cfg, seed=seed)`` without Hydra's per-call config handling (a unit draws
    a scene for every redraw): the bound config is plain JSON, and with arguments that are
    scalars or lists of scalars (dataset v4's ``wall_distance``) the target's call is the same
    (Hydra would pass a list as a ListConfig of the same values); other configs, and any with
    Hydra's own keys (``_args_``, ``_partial_``, ...), still go through Hydra."""
    kwargs = {k: v for k, v in env_cfg.items() if k != "_target_"}
    hydra_keys = any(k.startswith("_") for k in kwargs)  # _args_, _partial_, _convert_, ...
    if "_target_" not in env_cfg or hydra_keys or not all(map(_plain, kwargs.values())):
        return instantiate(env_cfg, seed=seed)
    return get_method(env_cfg["_target_"])(**{**kwargs, "seed": seed})


def _plain(v) -> bool:
    """A scalar, or a list of scalars: an argument Hydra passes through unchanged in value."""
    if isinstance(v, (list, tuple)):
        return all(isinstance(x, (bool, int, float, str)) or x is None for x in v)
    return not isinstance(v, Mapping)
