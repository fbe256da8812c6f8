"""Foot step sets: discrete (dx, dy, dyaw) of the moving foot from the stance foot (Fig. 2).

A step set is written for the *left* foot moving, in the frame of the right (stance) foot:
x forward, y left, yaw about z. Steps of the right foot are the mirror image (dy -> -dy,
dyaw -> -dyaw). Files (conf/transitions/*.yaml) give the set as a union of grids
``{dx: [...], dy: [...], dyaw_deg: [...]}`` (Cartesian products) and/or an explicit ``steps`` list
of ``[dx, dy, dyaw_deg]`` triples.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from planner.errors import ConfigError


@dataclass(frozen=True)
class StepSet:
    """A discrete foot transition set.

    Attributes:
        name: label (``paper38``, ``paper60``, ``large_step``).
        steps_left: (N, 3) rows (dx [m], dy [m], dyaw [rad]) of the left foot in the right foot's
            frame.
    """

    name: str
    steps_left: np.ndarray

    def __post_init__(self) -> None:
        s = np.asarray(self.steps_left, dtype=float).reshape(-1, 3)
        if len(s) == 0:
            raise ConfigError(f"step set {self.name!r} is empty")
        if np.any(s[:, 1] <= 0):
            raise ConfigError(f"step set {self.name!r}: the left foot must step left (dy > 0)")
        s.setflags(write=False)
        object.__setattr__(self, "steps_left", s)

    def __len__(self) -> int:
        return len(self.steps_left)

    def for_foot(self, foot: str) -> np.ndarray:
        """(N, 3) steps of ``foot`` in the other foot's frame (mirrored for the right foot)."""
        if foot == "left_foot":
            return self.steps_left
        if foot == "right_foot":
            return self.steps_left * np.array([1.0, -1.0, -1.0])
        raise ConfigError(f"steps exist for feet only, got {foot!r}")

    @property
    def max_reach(self) -> float:
        """Largest horizontal distance [m] of a step from the stance foot."""
        return float(np.max(np.hypot(self.steps_left[:, 0], self.steps_left[:, 1])))

    @classmethod
    def from_config(cls, cfg: Mapping) -> StepSet:
        """Build from a mapping with ``name`` and ``grids`` and/or ``steps`` (yaw in degrees)."""
        rows: list[tuple[float, float, float]] = []
        for g in cfg.get("grids", None) or []:
            try:
                rows += list(itertools.product(g["dx"], g["dy"], g["dyaw_deg"]))
            except KeyError as exc:
                raise ConfigError(f"step grid needs dx, dy, dyaw_deg; missing {exc}") from exc
        for r in cfg.get("steps", None) or []:
            if len(r) != 3:
                raise ConfigError(f"a step is [dx, dy, dyaw_deg], got {list(r)!r}")
            rows.append(tuple(r))
        arr = np.array(rows, dtype=float).reshape(-1, 3)
        arr = np.unique(arr, axis=0)  # a union: drop duplicates, deterministic order
        arr[:, 2] = np.deg2rad(arr[:, 2])
        return cls(str(cfg.get("name", "steps")), arr)


def load_step_set(source: str | Path | Mapping | Sequence) -> StepSet:
    """A StepSet from a config mapping, a YAML path or a name in conf/transitions/."""
    if isinstance(source, Mapping):
        return StepSet.from_config(source)
    path = Path(source)
    if not path.suffix:
        path = Path(__file__).resolve().parents[2] / "conf" / "transitions" / f"{source}.yaml"
    if not path.is_file():
        raise ConfigError(f"no step set file {path}")
    return StepSet.from_config(yaml.safe_load(path.read_text()))
