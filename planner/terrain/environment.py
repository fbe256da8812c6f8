"""Environments: surfaces, a start stance and a goal region; YAML/JSON files that round-trip."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import yaml

from planner.atomic import write_text
from planner.contact import Contact, Stance
from planner.errors import DyncontactError, TerrainError
from planner.terrain.surface import Surface

SCHEMA = "dyncontact.env/1"
#: YAML's safe loader, in C when libyaml is there (same types, faster)
LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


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
        source: the file it was read from (None for a generated scene); errors name it.
    """

    name: str
    surfaces: tuple[Surface, ...]
    start: Stance
    goal: GoalRegion
    meta: Mapping = field(default_factory=dict)
    source: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "surfaces", tuple(self.surfaces))
        ids = [str(s.id) for s in self.surfaces]  # as text: 1 and "1" name one surface in a plan
        dup = sorted({i for i in ids if ids.count(i) > 1})
        if dup:
            raise TerrainError(f"duplicate surface ids {dup}", source=self.source or self.name)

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
        """Validate and build an environment from its file mapping.

        Raises:
            TerrainError: naming ``source`` (the file), the field or surface and the fault; no
                other exception type leaves this method for any input.
        """
        if not isinstance(d, Mapping):  # e.g. an empty file (None) or a list
            raise TerrainError(
                f"an environment must be a mapping, got {type(d).__name__}",
                source=source or "<environment>",
            )
        name = d.get("name")
        src = source or (name if isinstance(name, str) else "<environment>")
        for key in ("surfaces", "start", "goal"):
            if key not in d:
                raise TerrainError(f"missing top-level field {key!r}", source=src)
        surfaces_in = d["surfaces"]
        if not isinstance(surfaces_in, Sequence) or isinstance(surfaces_in, str) or not surfaces_in:
            raise TerrainError(
                f"'surfaces' must be a non-empty list, got {surfaces_in!r}", source=src
            )
        surfaces = tuple(Surface.from_dict(s, source=src) for s in surfaces_in)
        start = _start_from(d["start"], surfaces, src)
        goal = _goal_from(d["goal"], src)
        meta = d.get("meta") or {}
        if not isinstance(meta, Mapping):
            raise TerrainError(f"'meta' must be a mapping, got {meta!r}", source=src)
        if name is not None and not isinstance(name, str):
            raise TerrainError(f"'name' must be a string, got {name!r}", source=src)
        return cls(name or Path(src).stem, surfaces, start, goal, dict(meta), source)

    def save(self, path: str | Path) -> Path:
        """Write YAML (``.yaml``/``.yml``) or JSON (``.json``); floats are written exactly."""
        path = Path(path)
        data = self.to_dict()
        if path.suffix in (".yaml", ".yml"):
            text = yaml.safe_dump(data, sort_keys=False)
        elif path.suffix == ".json":
            text = json.dumps(data, indent=1)
        else:
            raise TerrainError(
                f"unknown file type {path.suffix!r}; valid: .yaml, .yml, .json", source=str(path)
            )
        return write_text(path, text)

    @classmethod
    def load(cls, path: str | Path) -> Environment:
        """Read and validate an environment file; errors name the file, surface and fault."""
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise TerrainError(f"cannot read: {exc.strerror}", source=str(path)) from exc
        except UnicodeDecodeError as exc:
            raise TerrainError(
                f"not UTF-8 text: {exc.reason} at byte {exc.start}", source=str(path)
            ) from None
        try:
            data = json.loads(text) if path.suffix == ".json" else yaml.load(text, Loader=LOADER)
        except (yaml.YAMLError, ValueError, RecursionError) as exc:
            # ValueError: JSON syntax, or a YAML scalar out of range (a timestamp 2001-02-30);
            # RecursionError: nesting deeper than the parser's stack
            raise TerrainError(
                f"not valid {path.suffix[1:].upper()}: {exc}", source=str(path)
            ) from exc
        return cls.from_dict(data, source=str(path))

    def contact_on(self, effector: str, position, rpy, surface_id) -> Contact:
        """A contact carrying its surface's friction coefficient."""
        return Contact(effector, position, rpy, surface_id, self.surface(surface_id).mu)


def _start_from(items, surfaces: Sequence[Surface], src: str) -> Stance:
    """The start stance of a file: a list of contacts, each on a surface of the file."""
    if not isinstance(items, Sequence) or isinstance(items, str):
        raise TerrainError(f"'start' must be a list of contacts, got {items!r}", source=src)
    ids = {s.id for s in surfaces}
    for i, c in enumerate(items):
        if not isinstance(c, Mapping):
            raise TerrainError(f"start contact {i} must be a mapping, got {c!r}", source=src)
        missing = [k for k in ("effector", "position", "rpy") if k not in c]
        if missing:
            raise TerrainError(f"start contact {i}: missing fields {missing}", source=src)
        sid = c.get("surface")
        if sid is not None and (not isinstance(sid, (int, str)) or sid not in ids):
            raise TerrainError(
                f"start contact {i} ({c['effector']!r}): surface {sid!r} is not in the file; "
                f"ids: {sorted(ids, key=str)}",
                source=src,
            )
    try:
        return Stance.from_list(list(items))
    except (DyncontactError, TypeError, ValueError) as exc:
        raise TerrainError(f"bad start stance: {exc}", source=src) from exc


def _goal_from(goal, src: str) -> GoalRegion:
    """The goal disc of a file: ``center`` (2 finite numbers [m]) and ``radius`` (> 0 [m])."""
    if not isinstance(goal, Mapping) or "center" not in goal:
        raise TerrainError(f"'goal' must be a mapping with a 'center', got {goal!r}", source=src)
    center, radius = goal["center"], goal.get("radius", 0.25)
    try:
        c = np.asarray(center, dtype=float).reshape(-1)
        r = float(radius)
    except (TypeError, ValueError, OverflowError):
        raise TerrainError(
            f"goal center {center!r} or radius {radius!r} is not numeric", source=src
        ) from None
    if c.shape not in ((2,), (3,)) or not np.all(np.isfinite(c)):
        raise TerrainError(f"goal center must be 2 finite numbers [m], got {center!r}", source=src)
    if not (np.isfinite(r) and r > 0):
        raise TerrainError(f"goal radius must be finite and > 0 [m], got {radius!r}", source=src)
    return GoalRegion((float(c[0]), float(c[1])), r)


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
