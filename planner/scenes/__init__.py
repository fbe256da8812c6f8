"""Scene generators of the paper's experiments (section VIII) and of its training data (Fig. 3)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from planner.errors import UnknownChoiceError
from planner.scenes.mesh import mesh_scene
from planner.scenes.rubble import rubble_corridor, rubble_field, rubble_gaps
from planner.scenes.steep_slope import steep_slope
from planner.scenes.stepping_stones import stepping_stones
from planner.scenes.tilted_random import tilted_random
from planner.scenes.wide_gap import wide_gap
from planner.terrain import Environment

SCENES: dict[str, Callable[..., Environment]] = {
    "wide_gap": wide_gap,
    "steep_slope": steep_slope,
    "rubble_field": rubble_field,
    "rubble_corridor": rubble_corridor,
    "rubble_gaps": rubble_gaps,
    "stepping_stones": stepping_stones,
    "tilted_random": tilted_random,
    "mesh": mesh_scene,
}


def make_scene(name: str, **kwargs) -> Environment:
    """Build a named scene, or load an environment file when ``name`` is a .yaml/.json path."""
    if name.endswith((".yaml", ".yml", ".json")) or Path(name).is_file():
        return Environment.load(name)
    if name not in SCENES:
        raise UnknownChoiceError("scene", name, SCENES)
    return SCENES[name](**kwargs)


__all__ = ["SCENES", "make_scene", *SCENES]
