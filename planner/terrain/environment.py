"""Environments: surfaces, a start stance and a goal region; YAML/JSON files that round-trip."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import yaml

from planner.contact import Contact, Stance
from planner.errors import DyncontactError, TerrainError
from planner.terrain.surface import Surface

SCHEMA = "dyncontact.env/1"


@dataclass(frozen=True)
class GoalRegion:
    """A disc on the XY plane: the goal is reached when the mean feet position is inside it.

    Attributes:
        center: (x, y) [m] in the world frame.
        radius: [m].
    """

    center: tuple[float, float]
    radius: float = 0.25

    def contains(self, xy: np.ndarray) -> np.ndarray | bool:
        """Whether points (..., 2 or 3) lie inside the disc (z ignored)."""
        p = np.asarray(xy, dtype=float)[..., :2]
        return np.linalg.norm(p - np.asarray(self.center), axis=-1) <= self.radius

    def to_dict(self) -> dict:
        return {"center": [float(c) for c in self.center], "radius": float(self.radius)}


@dataclass(frozen=True, eq=False)
class Environment:
    """A scene: convex polygonal surfaces, the robot's start stance and the goal region.

    Attributes:
        name: scene name (``wide_gap``, ``rubble_field``, ...).
        surfaces: the polygons; ids are unique.
        start: start stance (contacts lie on the surfaces).
        goal: goal region of the mean feet position.
        meta: generator parameters (seed, dimensions) kept for provenance.
    """

    name: str
    surfaces: tuple[Surface, ...]
    start: Stance
    goal: GoalRegion
    meta: Mapping = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "surfaces", tuple(self.surfaces))
        ids = [s.id for s in self.surfaces]
        dup = sorted({str(i) for i in ids if ids.count(i) > 1})
        if dup:
            raise TerrainError(f"duplicate surface ids {dup}", source=self.name)

    # -- lookup ---------------------------------------------------------------------------------
    def surface(self, surface_id) -> Surface:
        for s in self.surfaces:
            if s.id == surface_id:
                return s
        raise TerrainError(
            f"no surface with id {surface_id!r}; ids: {[s.id for s in self.surfaces]}",
            source=self.name,
        )

    def of_kind(self, kind: str) -> tuple[Surface, ...]:
        return tuple(s for s in self.surfaces if s.kind == kind)

    @property
    def ground(self) -> tuple[Surface, ...]:
        return self.of_kind("ground")

    @property
    def walls(self) -> tuple[Surface, ...]:
        return self.of_kind("wall")

    @cached_property
    def queries(self):
        """Vectorised geometric queries (:class:`planner.terrain.queries.TerrainQueries`)."""
        from planner.terrain.queries import TerrainQueries

        return TerrainQueries(self.surfaces)

    def start_com(self, com_height: float) -> np.ndarray:
        """Nominal start CoM [m]: ``com_height`` above the start stance's mean feet position."""
        return self.start.feet_mean() + np.array([0.0, 0.0, com_height])

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Axis-aligned bounding box (min, max) of all vertices [m]."""
        v = np.concatenate([s.vertices for s in self.surfaces])
        return v.min(axis=0), v.max(axis=0)

    # -- serialisation --------------------------------------------------------------------------
    def to_dict(self) -> dict:
        return {
            "schema": SCHEMA,
            "name": self.name,
            "surfaces": [s.to_dict() for s in self.surfaces],
            "start": self.start.to_list(),
            "goal": self.goal.to_dict(),
            "meta": _plain(self.meta),
        }

    @classmethod
    def from_dict(cls, d: Mapping, source: str | None = None) -> Environment:
        if not isinstance(d, Mapping):  # e.g. an empty file (None) or a list
            raise TerrainError(
                f"an environment must be a mapping, got {type(d).__name__}",
                source=source or "<environment>",
            )
        src = source or str(d.get("name", "<environment>"))
        for key in ("surfaces", "start", "goal"):
            if key not in d:
                raise TerrainError(f"missing top-level field {key!r}", source=src)
        if not isinstance(d["surfaces"], Sequence) or not d["surfaces"]:
            raise TerrainError("'surfaces' must be a non-empty list", source=src)
        surfaces = tuple(Surface.from_dict(s, source=src) for s in d["surfaces"])
        try:
            start = Stance.from_list(d["start"])
            goal = GoalRegion(
                tuple(float(c) for c in d["goal"]["center"][:2]),
                float(d["goal"].get("radius", 0.25)),
            )
        except (DyncontactError, KeyError, TypeError, ValueError) as exc:
            raise TerrainError(f"bad start or goal: {exc}", source=src) from exc
        return cls(
            str(d.get("name", Path(src).stem)), surfaces, start, goal, dict(d.get("meta", {}))
        )

    def save(self, path: str | Path) -> Path:
        """Write YAML (``.yaml``/``.yml``) or JSON (``.json``); floats are written exactly."""
        path = Path(path)
        data = self.to_dict()
        tmp = path.with_suffix(path.suffix + ".tmp")
        if path.suffix in (".yaml", ".yml"):
            tmp.write_text(yaml.safe_dump(data, sort_keys=False))
        elif path.suffix == ".json":
            tmp.write_text(json.dumps(data, indent=1))
        else:
            raise TerrainError(
                f"unknown file type {path.suffix!r}; valid: .yaml, .yml, .json", source=str(path)
            )
        tmp.replace(path)
        return path

    @classmethod
    def load(cls, path: str | Path) -> Environment:
        """Read and validate an environment file; errors name the file, surface and fault."""
        path = Path(path)
        try:
            text = path.read_text()
        except OSError as exc:
            raise TerrainError(f"cannot read: {exc.strerror}", source=str(path)) from exc
        try:
            data = json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)
        except (json.JSONDecodeError, yaml.YAMLError) as exc:
            raise TerrainError(
                f"not valid {path.suffix[1:].upper()}: {exc}", source=str(path)
            ) from exc
        return cls.from_dict(data, source=str(path))

    def contact_on(self, effector: str, position, rpy, surface_id) -> Contact:
        """A contact carrying its surface's friction coefficient."""
        return Contact(effector, position, rpy, surface_id, self.surface(surface_id).mu)


def _plain(obj):
    """Convert numpy scalars/arrays inside ``obj`` to plain Python for YAML/JSON."""
    if isinstance(obj, Mapping):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    return obj
