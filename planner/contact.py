"""Contacts and stances: end-effector poses on terrain surfaces, in the world frame."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field

import numpy as np

from planner.errors import DyncontactError
from planner.geometry import mean_yaw, rpy_to_matrix, wrap_angle
from planner.robot import EFFECTORS, FEET, PALMS, check_effector


@dataclass(frozen=True)
class Contact:
    """One end-effector in contact.

    Attributes:
        effector: one of ``planner.robot.EFFECTORS``.
        position: contact frame origin in the world frame [m], shape (3,).
        rpy: contact frame orientation (roll, pitch, yaw) [rad]; R = Rz Ry Rx, z along the normal.
        surface: id of the terrain surface the contact lies on.
        mu: friction coefficient of that surface (copied so a contact is self-contained).
    """

    effector: str
    position: np.ndarray
    rpy: np.ndarray
    surface: int | str | None = None
    mu: float = 0.5
    # derived from rpy once: the optimizer's assembly and checks read it for every solve
    _rotation: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        check_effector(self.effector)
        pos = np.asarray(self.position, dtype=float).reshape(3)
        rpy = wrap_angle(np.asarray(self.rpy, dtype=float).reshape(3))
        if not (np.all(np.isfinite(pos)) and np.all(np.isfinite(rpy))):
            raise DyncontactError(f"contact {self.effector}: non-finite pose {pos}, {rpy}")
        pos.setflags(write=False)
        rpy.setflags(write=False)
        object.__setattr__(self, "position", pos)
        object.__setattr__(self, "rpy", rpy)
        rot = rpy_to_matrix(rpy)
        rot.setflags(write=False)
        object.__setattr__(self, "_rotation", rot)

    @property
    def rotation(self) -> np.ndarray:
        """World-from-contact rotation matrix (3, 3), read-only."""
        return self._rotation

    @property
    def normal(self) -> np.ndarray:
        """Contact normal (z axis of the contact frame) in the world frame."""
        return self.rotation[:, 2]

    @property
    def yaw(self) -> float:
        return float(self.rpy[2])

    def pose6(self) -> np.ndarray:
        """(x, y, z, roll, pitch, yaw) as one vector."""
        return np.concatenate([self.position, self.rpy])

    def to_dict(self) -> dict:
        return {
            "effector": self.effector,
            "position": [float(v) for v in self.position],
            "rpy": [float(v) for v in self.rpy],
            "surface": self.surface,
            "mu": float(self.mu),
        }

    @classmethod
    def from_dict(cls, d: Mapping) -> Contact:
        return cls(
            d["effector"], d["position"], d["rpy"], d.get("surface"), float(d.get("mu", 0.5))
        )


@dataclass(frozen=True)
class Stance(Mapping):
    """A set of contacts, at most one per end-effector; both feet are always present.

    Behaves as a read-only mapping effector name -> Contact, iterated in ``EFFECTORS`` order.
    """

    contacts: tuple[Contact, ...] = field(default=())

    def __post_init__(self) -> None:
        by = {}
        for c in self.contacts:
            if c.effector in by:
                raise DyncontactError(f"stance has two contacts for {c.effector}")
            by[c.effector] = c
        missing = [f for f in FEET if f not in by]
        if missing:
            raise DyncontactError(f"stance needs both feet; missing {missing}")
        object.__setattr__(self, "contacts", tuple(by[e] for e in EFFECTORS if e in by))

    @classmethod
    def of(cls, *contacts: Contact) -> Stance:
        return cls(tuple(contacts))

    def __getitem__(self, effector: str) -> Contact:
        for c in self.contacts:
            if c.effector == effector:
                return c
        raise KeyError(effector)

    def __iter__(self) -> Iterator[str]:
        return (c.effector for c in self.contacts)

    def __len__(self) -> int:
        return len(self.contacts)

    def __hash__(self) -> int:
        return hash(
            tuple((c.effector, c.position.tobytes(), c.rpy.tobytes()) for c in self.contacts)
        )

    @property
    def effectors(self) -> tuple[str, ...]:
        return tuple(c.effector for c in self.contacts)

    @property
    def palms(self) -> tuple[str, ...]:
        return tuple(e for e in self.effectors if e in PALMS)

    def with_contact(self, contact: Contact) -> Stance:
        """Copy with ``contact`` added or replacing the one of the same end-effector."""
        rest = tuple(c for c in self.contacts if c.effector != contact.effector)
        return Stance((*rest, contact))

    def without(self, effector: str) -> Stance:
        """Copy with the contact of ``effector`` (a palm) removed."""
        if effector in FEET:
            raise DyncontactError(f"cannot break a foot contact ({effector}): feet always stay")
        return Stance(tuple(c for c in self.contacts if c.effector != effector))

    def feet_mean(self) -> np.ndarray:
        """Mean position of the two feet [m]."""
        return 0.5 * (self["left_foot"].position + self["right_foot"].position)

    def feet_yaw(self) -> float:
        """Mean feet yaw [rad], averaged on the circle."""
        return float(mean_yaw(self["left_foot"].yaw, self["right_foot"].yaw))

    def mean_position(self) -> np.ndarray:
        """Mean position of all contacting end-effectors [m]."""
        return np.mean([c.position for c in self.contacts], axis=0)

    def to_list(self) -> list[dict]:
        return [c.to_dict() for c in self.contacts]

    @classmethod
    def from_list(cls, items: list[Mapping]) -> Stance:
        return cls(tuple(Contact.from_dict(d) for d in items))
